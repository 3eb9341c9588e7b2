// Links the installed heliograph the way a simulation would: loads a configuration and
// constructs the Renderer with the embedded compositor (the OpenCL, ZeroMQ and MPI parts of
// libheliograph.so).
#include <mpi.h>

#include <cstdio>

#include "embedded/embedded_compositor.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/renderer.hpp"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  const helio::LoadResult r = helio::load_config_string(
      "[grid]\nresolution = [8, 8]\nextent = [[0.0, 1.0], [0.0, 1.0]]\n"
      "[render]\nenable = false\ninterval = 1\n[[render.scene]]\nfield = \"Bmag\"\n",
      "consumer");
  int rc = r.ok() && r.config.render.scenes.size() == 1 ? 0 : 1;
  {
    helio::CellBox box;
    box.n = {8, 8, 1};
    helio::Renderer renderer(r.config, {box}, MPI_COMM_WORLD, helio::with_embedded_compositor());
    if (renderer.active()) rc = 1;  // enable = false: nothing to do
  }
  std::printf("consumer: config ok=%d, renderer constructed\n", r.ok());
  MPI_Finalize();
  return rc;
}
