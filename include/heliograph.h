/* heliograph's C API: the same renderer as helio::Renderer, for C and (through the
 * `heliograph` Fortran module, api/heliograph.f90) Fortran simulation codes.
 *
 *   helio_config* cfg;   helio_config_load_file("run.toml", &cfg);
 *   helio_renderer* r;   helio_renderer_create(cfg, MPI_COMM_WORLD, &box, 1, NULL, &r);
 *   helio_source* src;   helio_source_create(r, &src);
 *   helio_source_add_array(src, 0, "N", &density);        (and/or helio_source_set_callbacks)
 *   each step:           helio_due(r, step, t, &due); if (due) helio_render(r, step, t, src);
 *   at the end:          helio_finish(r); helio_source_destroy(src); helio_renderer_destroy(r);
 *                        helio_config_destroy(cfg);
 *
 * Rules every call keeps:
 *  - It returns a helio_status and never throws, aborts or exits. A failure's text is kept
 *    by the handle it concerns (helio_config_message, helio_renderer_message,
 *    helio_source_message). The handle-making calls set *out even when they fail (NULL only
 *    for HELIO_ERROR_MEMORY or a NULL `out`), so the text can be read; destroy it after.
 *  - A rendering problem never stops the simulation: a bad scene is skipped with a warning,
 *    an unreachable compositor drops frames, a device error leaves the renderer inactive.
 *  - helio_renderer_create, helio_render, helio_relayout and helio_finish are collective over
 *    the communicator: every rank calls them, in the same order.
 *  - Threads: one renderer and its sources are used from one thread at a time (the thread
 *    that makes MPI calls; MPI_THREAD_FUNNELED is enough). The field callbacks run on that
 *    thread, inside helio_render. The log callback may also run on heliograph's background
 *    threads, never two calls at once.
 *  - Strings passed in are copied; strings given out are NUL-terminated copies into the
 *    caller's buffer (helio_text below).
 */
#ifndef HELIOGRAPH_H
#define HELIOGRAPH_H

#include <mpi.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HELIO_API_VERSION 1

typedef enum helio_status {
  HELIO_OK = 0,
  HELIO_ERROR_CONFIG = 1,   /* the configuration has errors: helio_config_message lists them */
  HELIO_ERROR_ARGUMENT = 2, /* a NULL handle, a bad box, block index, field name or array layout */
  HELIO_ERROR_STATE = 3,    /* the call does not fit the handle's state (after helio_finish, ...) */
  HELIO_ERROR_MEMORY = 4,   /* out of memory */
  HELIO_ERROR_INTERNAL = 5  /* anything else; the handle's message says what */
} helio_status;

typedef enum helio_severity { HELIO_INFO = 0, HELIO_WARNING = 1, HELIO_ERROR = 2 } helio_severity;

typedef struct helio_config helio_config;
typedef struct helio_renderer helio_renderer;
typedef struct helio_source helio_source;

/* Text out: copies at most size - 1 bytes and a NUL into buffer (buffer may be NULL when
 * size is 0); *length (if not NULL) gets the whole text's length, so a caller can size a
 * buffer and ask again. */

/* ---- Configuration ---------------------------------------------------------------------- */

/* Loads the whole simulation TOML (its [render] table is what heliograph reads). Returns
 * HELIO_OK, or HELIO_ERROR_CONFIG with the reasons in the handle; warnings come either way. */
int helio_config_load_file(const char* path, helio_config** out);
int helio_config_load_string(const char* toml_text, const char* source_name, helio_config** out);
/* Every diagnostic, one per line, as helio-config prints them ("run.toml:12: error: render.width: ..."). */
int helio_config_message(const helio_config* config, char* buffer, size_t size, size_t* length);
int helio_config_diagnostic_count(const helio_config* config, int* count);
/* Diagnostic `index` (0-based): its severity, its TOML line (0 when it has none), its key
 * ("render.scene[1].field") and its message. Any output pointer may be NULL. */
int helio_config_diagnostic(const helio_config* config, int index, int* severity, int* line, char* key,
                            size_t key_size, char* message, size_t message_size);
/* The grid the configuration describes ([grid]): its dimension, cells per axis and physical
 * extent [lo, hi] per axis (r and theta for spherical grids); 1 cell and [0, 0] on the axes it
 * lacks. A code may build its grid from this, or check its own against it. */
int helio_config_grid(const helio_config* config, int* dim, int64_t resolution[3], double lo[3], double hi[3]);
void helio_config_destroy(helio_config* config);

/* ---- Renderer --------------------------------------------------------------------------- */

/* A block of the global grid in global cell indices: lo is its first cell per axis, n its
 * active cells per axis (1 on the axes a 2D grid does not have). Axes in the grid's order
 * (x1, x2, x3), whatever the order of the caller's arrays. */
typedef struct helio_box {
  int64_t lo[3];
  int64_t n[3];
} helio_box;

typedef void (*helio_log_fn)(void* user, int severity, const char* line);

typedef struct helio_renderer_options {
  /* Where the embedded compositor writes; NULL or "": the current directory. */
  const char* output_folder;
  /* Receives every log line; NULL: stderr ("heliograph: warning: ..."), info lines from rank 0 only. */
  helio_log_fn log;
  void* log_user;
  /* Frames that may wait for the background render (at least 1). */
  int queue_frames;
} helio_renderer_options;

/* Fills the defaults (what a NULL options pointer means). */
void helio_renderer_options_init(helio_renderer_options* options);

/* Collective over comm. The configuration is copied (destroy it when you like). The
 * embedded compositor runs when the configuration asks for it, as it does by default when no
 * external compositor endpoint is configured. A configuration with errors gives
 * HELIO_ERROR_CONFIG; one that cannot render (disabled, no device, ...) gives HELIO_OK and
 * an inactive renderer (helio_active) whose other calls do nothing. */
int helio_renderer_create(const helio_config* config, MPI_Comm comm, const helio_box* boxes, int n_boxes,
                          const helio_renderer_options* options, helio_renderer** out);
/* The same for a Fortran communicator handle (MPI_COMM_WORLD in `use mpi`, comm%MPI_VAL in `use mpi_f08`). */
int helio_renderer_create_f(const helio_config* config, MPI_Fint comm, const helio_box* boxes, int n_boxes,
                            const helio_renderer_options* options, helio_renderer** out);
int helio_renderer_message(const helio_renderer* renderer, char* buffer, size_t size, size_t* length);
/* *active = 0 when nothing will ever be drawn (disabled, no scene, no device, after finish). */
int helio_active(const helio_renderer* renderer, int* active);
/* *due = 1 when step / time is a render step. The same on every rank. */
int helio_due(helio_renderer* renderer, uint64_t step, double time, int* due);
/* Collective. Asks `source` for the fields the due scenes need and returns once they are
 * copied; the rendering runs in the background. HELIO_ERROR_ARGUMENT when a field had to be
 * skipped because of the source (no array or callback provides it, its array was handed over
 * before a relayout, a callback returned 0): the other scenes still rendered, and
 * helio_source_message says which and why. */
int helio_render(helio_renderer* renderer, uint64_t step, double time, helio_source* source);
/* Collective: this rank's blocks after the code rebalanced (load balancing, a moving window).
 * The frames already captured are rendered on the old blocks; later ones on the new, alike
 * seamless. Sources made for the renderer follow the new blocks: arrays handed over for the
 * old ones are not read again (hand them over anew). HELIO_ERROR_ARGUMENT on every rank,
 * the old blocks kept, when some rank's boxes are outside the grid or all of them together
 * do not tile it. */
int helio_relayout(helio_renderer* renderer, const helio_box* boxes, int n_boxes);
/* Collective and idempotent: drains the background render and ends the session (with the
 * embedded compositor: once the last frames are written). */
int helio_finish(helio_renderer* renderer);

typedef struct helio_stats {
  int64_t frames_rendered;  /* scene frames rendered on this rank */
  int64_t frames_dropped;   /* skipped (a queue was full) or not deliverable */
  int64_t frames_rejected;  /* of those, refused by the compositor */
  int64_t messages_dropped; /* tile / overlay messages the transport refused */
  int64_t non_finite;       /* NaN / Inf values met (drawn transparent) */
  int64_t device_bytes;     /* OpenCL buffers kept between frames */
  int64_t render_calls;     /* helio_render calls that rendered something */
  double blocked_ms_total;  /* time helio_render held the caller, all calls */
  double blocked_ms_median; /* its median per call */
  double source_ms_total;   /* of blocked_ms_total, the time in the source (copies, callbacks) */
  double render_ms_median;  /* median per scene frame: capture + background work */
} helio_stats;
int helio_stats_get(const helio_renderer* renderer, helio_stats* stats);
/* Finishes first when helio_finish was not called (so it is collective then). */
void helio_renderer_destroy(helio_renderer* renderer);

/* ---- Field source ----------------------------------------------------------------------- */
/* What heliograph asks for: one scalar at a time on one of the renderer's blocks, into its
 * own buffer. A source answers from arrays handed over (copied at each helio_render, so
 * they must stay valid until then), from callbacks, or both (arrays first). */

typedef enum helio_quantity {
  HELIO_N = 0,      /* number density */
  HELIO_NPPC = 1,   /* particles per cell */
  HELIO_RHO = 2,    /* mass density */
  HELIO_CHARGE = 3, /* charge density */
  HELIO_T = 4,      /* one stress-energy component T^{ij}: index[0], index[1] */
  HELIO_V = 5       /* one bulk-velocity component: index[0] */
} helio_quantity;

typedef enum helio_vector { HELIO_E = 0 /* GR: the displacement D */, HELIO_B = 1, HELIO_J = 2 } helio_vector;

typedef struct helio_moment {
  int quantity;       /* a helio_quantity */
  int index[2];       /* components, 0..3 (t = 0, x1..x3 = 1..3); -1 where unused */
  int n_species;      /* 0: every massive species */
  const int* species; /* 1-based species ids to sum over */
  const char* name;   /* the request as the field grammar writes it ("N_1", "Txy", "Vz_2") */
} helio_moment;

/* Where a callback writes: active cell (i, j, k) of the block (0-based, local) at
 * data[i * stride[0] + j * stride[1] + k * stride[2]]. stride[0] is 1 and each stride is a
 * multiple of the one before, so the view is a section of an x1-fastest (Fortran-ordered)
 * array. The buffer starts at zero: a callback may sum into it. */
typedef struct helio_view {
  float* data;
  int64_t lo[3]; /* the block's first cell, global indices */
  int64_t n[3];  /* its active cells per axis */
  int64_t stride[3];
  int block;     /* which of the renderer's boxes (0-based) */
} helio_view;

/* Return nonzero when the field was written, 0 when the source cannot provide it (the
 * scene is then skipped, with a warning). */
typedef int (*helio_moment_fn)(void* user, const helio_moment* request, const helio_view* out);
typedef int (*helio_vector_fn)(void* user, int field, int component, const helio_view* out);

typedef enum helio_type { HELIO_FLOAT32 = 1, HELIO_FLOAT64 = 2 } helio_type;
typedef enum helio_order {
  HELIO_ORDER_C = 0,      /* row-major: a[i1][i2][i3], x3 fastest (x2 fastest in 2D) */
  HELIO_ORDER_FORTRAN = 1 /* column-major: a(i1, i2, i3), x1 fastest */
} helio_order;

/* One of the caller's arrays for one block. Sizes per grid axis (x1, x2, x3), whatever the
 * memory order: dims is the allocated extent, ghosts included (1 on axes a 2D grid lacks),
 * ghost the cells before the block's first active cell. stride, in elements per step along
 * each axis, may be all 0: then it follows from dims and order. */
typedef struct helio_array {
  const void* data;
  int type;  /* a helio_type */
  int order; /* a helio_order */
  int64_t dims[3];
  int64_t ghost[3];
  int64_t stride[3];
} helio_array;

/* A source for `renderer`'s blocks. */
int helio_source_create(helio_renderer* renderer, helio_source** out);
/* Hands over `array` as field `field` of block `block` (0-based index into the renderer's
 * boxes). `field` is a scalar the field grammar names: a moment ("N", "N_2", "Rho_1", "Txy",
 * "V1_2") or one vector component ("E1", "Bx", "J3"; letters and digits alike). A moment
 * asked for species 1 and 2 is summed from "N_1" and "N_2" when "N_1_2" was not given; one
 * asked for every species is taken from the name without a suffix. Checked here: the name,
 * the block index and that the array covers the block. Adding a field again replaces it. */
int helio_source_add_array(helio_source* source, int block, const char* field, const helio_array* array);
/* Forgets every array (say, before a step whose arrays moved). */
int helio_source_clear(helio_source* source);
/* Either may be NULL. Asked for what no array provides. */
int helio_source_set_callbacks(helio_source* source, helio_moment_fn moment, helio_vector_fn vector, void* user);
int helio_source_message(const helio_source* source, char* buffer, size_t size, size_t* length);
void helio_source_destroy(helio_source* source);

/* A status's name ("HELIO_ERROR_CONFIG"), for messages. */
const char* helio_status_name(int status);

#ifdef __cplusplus
}
#endif

#endif /* HELIOGRAPH_H */
