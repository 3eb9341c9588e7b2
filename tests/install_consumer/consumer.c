/* A C code's use of the installed heliograph (built by CMake and by the Makefile here). */
#include <heliograph.h>
#include <mpi.h>
#include <stdio.h>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  helio_config* cfg = NULL;
  int rc = helio_config_load_string(
      "[grid]\nresolution = [8, 8]\nextent = [[0.0, 1.0], [0.0, 1.0]]\n"
      "[render]\nenable = false\ninterval = 1\n[[render.scene]]\nfield = \"Bmag\"\n",
      "consumer.c", &cfg);
  int dim = 0, active = 1;
  int64_t res[3];
  double lo[3], hi[3];
  if (rc == HELIO_OK) rc = helio_config_grid(cfg, &dim, res, lo, hi);
  helio_box box = {{0, 0, 0}, {8, 8, 1}};
  helio_renderer* r = NULL;
  if (rc == HELIO_OK) rc = helio_renderer_create(cfg, MPI_COMM_WORLD, &box, 1, NULL, &r);
  if (rc == HELIO_OK) rc = helio_active(r, &active);
  helio_renderer_destroy(r);
  helio_config_destroy(cfg);
  const int ok = rc == HELIO_OK && dim == 2 && res[0] == 8 && active == 0;
  printf("consumer.c: %s (%s)\n", ok ? "ok" : "FAILED", helio_status_name(rc));
  MPI_Finalize();
  return ok ? 0 : 1;
}
