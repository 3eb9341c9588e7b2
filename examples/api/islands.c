/* A C simulation rendering through heliograph's C API: the demo's magnetic-island chain
 * (examples/islands.cpp; psi = B0 ln(cosh k y + eps cos k x)) computed by this program on its
 * own slab of the grid, handed over through callbacks that write straight into heliograph's
 * buffers. The grid comes from the TOML's [grid] table, so the same file drives helio-demo,
 * and both draw the same frames.
 *
 *   mpiexec -n 2 islands_c examples/api/islands_2d.toml [steps] [dt]
 *
 * The compositor is the configuration's: embedded by default, external when
 * [render.compositor] endpoint or HELIO_COMPOSITOR names one. */
#include <heliograph.h>
#include <math.h>
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct {
  int dim;
  int64_t res[3];
  double lo[3], hi[3];
} Grid;

/* The island chain at one time (the constants are the demo's). */
typedef struct {
  const Grid* grid;
  double k, b0, eps, shift, y_mid;
} Islands;

static Islands islands_at(const Grid* g, double t) {
  const double pi = acos(-1.0), lx = g->hi[0] - g->lo[0], tau = 0.5 * lx;
  Islands s;
  s.grid = g;
  s.k = 4.0 * pi / lx;
  s.b0 = 0.3 / (s.k * s.k);
  s.eps = 0.1 + (0.7 - 0.1) * (1.0 - exp(-t / tau));
  s.shift = 0.5 * (g->lo[0] + g->hi[0]) + 0.25 * t;
  s.y_mid = 0.5 * (g->lo[1] + g->hi[1]);
  return s;
}

/* Cell centre i of an axis, as heliograph places it (exact at both faces). */
static double centre(const Grid* g, int axis, int64_t i) {
  const double u = ((double)i + 0.5) / (double)g->res[axis];
  const double a = g->lo[axis], b = g->hi[axis];
  return u <= 0.5 ? a + (b - a) * u : b - (b - a) * (1.0 - u);
}

/* Calls f on every cell of the view with k x', k y' and d = cosh k y' + eps cos k x'. */
#define FOR_EACH_CELL(s, v, body)                                                         \
  for (int64_t k3 = 0; k3 < (v)->n[2]; ++k3)                                              \
    for (int64_t j = 0; j < (v)->n[1]; ++j)                                               \
      for (int64_t i = 0; i < (v)->n[0]; ++i) {                                           \
        const double kx = (s)->k * (centre((s)->grid, 0, (v)->lo[0] + i) - (s)->shift);   \
        const double ky = (s)->k * (centre((s)->grid, 1, (v)->lo[1] + j) - (s)->y_mid);   \
        const double d = cosh(ky) + (s)->eps * cos(kx);                                   \
        float* out = (v)->data + i * (v)->stride[0] + j * (v)->stride[1] + k3 * (v)->stride[2]; \
        body                                                                              \
      }

/* N: the sheet plus a uniform background. Other moments: not provided. */
static int moment(void* user, const helio_moment* request, const helio_view* v) {
  const Islands* s = (const Islands*)user;
  if (request->quantity != HELIO_N || request->n_species != 0) return 0;
  FOR_EACH_CELL(s, v, { *out = (float)((1.0 - s->eps * s->eps) / (d * d) + 0.2); })
  return 1;
}

/* B = grad psi x z; no E or J here. */
static int vector(void* user, int field, int component, const helio_view* v) {
  const Islands* s = (const Islands*)user;
  if (field != HELIO_B) return 0;
  if (component == 3) return 1; /* the buffer starts at zero */
  FOR_EACH_CELL(s, v, {
    *out = (float)(component == 1 ? s->b0 * s->k * sinh(ky) / d : s->b0 * s->k * s->eps * sin(kx) / d);
  })
  return 1;
}

static void print_config_messages(const helio_config* cfg, int rank) {
  char text[8192];
  size_t length = 0;
  helio_config_message(cfg, text, sizeof text, &length);
  if (rank == 0 && length > 0) fputs(text, stderr);
}

int main(int argc, char** argv) {
  int provided = 0, rank = 0, size = 1;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (argc < 2) {
    if (rank == 0) fprintf(stderr, "usage: islands_c CONFIG.toml [steps=2] [dt=2.0]\n");
    MPI_Finalize();
    return 2;
  }
  const int steps = argc > 2 ? atoi(argv[2]) : 2;
  const double dt = argc > 3 ? atof(argv[3]) : 2.0;

  helio_config* cfg = NULL;
  int rc = helio_config_load_file(argv[1], &cfg);
  print_config_messages(cfg, rank);
  Grid g;
  if (rc == HELIO_OK) rc = helio_config_grid(cfg, &g.dim, g.res, g.lo, g.hi);
  if (rc != HELIO_OK || g.dim < 2) {
    if (rank == 0) fprintf(stderr, "islands_c: %s: %s\n", argv[1], rc != HELIO_OK ? helio_status_name(rc) : "needs a 2D or 3D grid");
    helio_config_destroy(cfg);
    MPI_Finalize();
    return 1;
  }

  /* This rank's slab: a share of the cells along x1. */
  helio_box box = {{0, 0, 0}, {g.res[0], g.res[1], g.res[2]}};
  box.lo[0] = g.res[0] * rank / size;
  box.n[0] = g.res[0] * (rank + 1) / size - box.lo[0];

  helio_renderer_options opt;
  helio_renderer_options_init(&opt);
  opt.queue_frames = 8; /* a short run: keep every frame */
  helio_renderer* r = NULL;
  rc = helio_renderer_create(cfg, MPI_COMM_WORLD, &box, 1, &opt, &r);
  helio_config_destroy(cfg);
  if (rc != HELIO_OK) {
    char text[1024];
    helio_renderer_message(r, text, sizeof text, NULL);
    fprintf(stderr, "islands_c: rank %d: %s: %s\n", rank, helio_status_name(rc), text);
    helio_renderer_destroy(r);
    MPI_Finalize();
    return 1;
  }
  Islands state = islands_at(&g, 0.0);
  helio_source* src = NULL;
  helio_source_create(r, &src);
  helio_source_set_callbacks(src, moment, vector, &state);

  for (int step = 0; step <= steps; ++step) {
    const double t = step * dt;
    int due = 0;
    helio_due(r, (uint64_t)step, t, &due);
    if (!due) continue;
    state = islands_at(&g, t);
    rc = helio_render(r, (uint64_t)step, t, src);
    if (rc != HELIO_OK) {
      char text[1024];
      helio_source_message(src, text, sizeof text, NULL);
      fprintf(stderr, "islands_c: step %d: %s: %s", step, helio_status_name(rc), text);
    }
  }
  helio_finish(r);
  helio_stats stats;
  helio_stats_get(r, &stats);
  if (rank == 0)
    printf("islands_c: frames=%lld dropped=%lld blocked_ms_median=%.2f\n", (long long)stats.frames_rendered,
           (long long)stats.frames_dropped, stats.blocked_ms_median);
  helio_source_destroy(src);
  helio_renderer_destroy(r);
  MPI_Finalize();
  return 0;
}
