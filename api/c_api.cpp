// The C API (include/heliograph.h) over helio::Renderer: handles own the C++ objects, and
// every entry point turns exceptions into a status and a message on the handle, so nothing
// thrown ever crosses into C or Fortran.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "api/c_source.hpp"
#include "embedded/embedded_compositor.hpp"
#include "heliograph.h"
#include "sim_side/config/config.hpp"
#include "sim_side/renderer.hpp"

struct helio_config {
  helio::LoadResult load;
  std::string source_name;
};

struct helio_renderer {
  std::unique_ptr<helio::Renderer> renderer;  // null when creation failed
  // This rank's blocks, shared with the sources made for the renderer (which may outlive it).
  std::shared_ptr<helio::api::SourceLayout> layout = std::make_shared<helio::api::SourceLayout>();
  int dim = 3;
  helio::Engine engine = helio::Engine::srpic;
  helio::GridConfig grid;                   // to check the boxes of a relayout
  MPI_Comm comm = MPI_COMM_NULL;            // a duplicate of the caller's, for the C API's own agreements
  std::string message;
  bool finished = false;
  // The caller's log callback is called by the renderer's threads and by helio_render; this
  // keeps those calls one at a time, as the header promises.
  std::shared_ptr<std::mutex> log_mutex = std::make_shared<std::mutex>();
  helio_log_fn log = nullptr;
  void* log_user = nullptr;
};

struct helio_source {
  helio::api::CSource source;
  std::string message;
};

namespace {

int text_out(const std::string& text, char* buffer, std::size_t size, std::size_t* length) {
  if (length) *length = text.size();
  if (buffer && size > 0) {
    const std::size_t n = std::min(text.size(), size - 1);
    std::memcpy(buffer, text.data(), n);
    buffer[n] = '\0';
  }
  return HELIO_OK;
}

int severity_code(helio::Severity s) {
  return s == helio::Severity::info ? HELIO_INFO : s == helio::Severity::warning ? HELIO_WARNING : HELIO_ERROR;
}

// Runs f, mapping what it throws to a status with the text in *message.
template <class F>
int guarded(std::string* message, F&& f) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    if (message) *message = "out of memory";
    return HELIO_ERROR_MEMORY;
  } catch (const std::exception& e) {
    if (message) *message = e.what();
    return HELIO_ERROR_INTERNAL;
  } catch (...) {
    if (message) *message = "unknown exception";
    return HELIO_ERROR_INTERNAL;
  }
}

int load(helio_config** out, const std::string& source_name, const std::function<helio::LoadResult()>& read) {
  if (!out) return HELIO_ERROR_ARGUMENT;
  *out = new (std::nothrow) helio_config;
  if (!*out) return HELIO_ERROR_MEMORY;
  helio_config* c = *out;
  c->source_name = source_name;
  std::string message;
  const int rc = guarded(&message, [&] {
    c->load = read();
    helio::sort_by_line(c->load.diagnostics);
    return c->load.ok() ? HELIO_OK : HELIO_ERROR_CONFIG;
  });
  if (rc != HELIO_OK && rc != HELIO_ERROR_CONFIG) c->load.diagnostics.push_back(helio::error_at("", message));
  return rc;
}

// Why `boxes` cannot be this grid's blocks, or "".
std::string check_boxes(const helio::GridConfig& grid, const helio_box* boxes, int n_boxes) {
  if (n_boxes < 0) return "n_boxes is " + std::to_string(n_boxes);
  if (n_boxes > 0 && !boxes) return "boxes is NULL with n_boxes = " + std::to_string(n_boxes);
  const int dim = grid.dim();
  for (int b = 0; b < n_boxes; ++b)
    for (int a = 0; a < 3; ++a) {
      const std::string where = "box " + std::to_string(b) + " axis " + std::to_string(a + 1) + ": ";
      const std::int64_t lo = boxes[b].lo[a], n = boxes[b].n[a];
      if (a >= dim) {
        if (lo != 0 || n != 1)
          return where + "lo = " + std::to_string(lo) + ", n = " + std::to_string(n) + " on an axis a " +
                 std::to_string(dim) + "D grid does not have (lo = 0, n = 1 there)";
        continue;
      }
      const std::int64_t cells = grid.resolution[static_cast<std::size_t>(a)];
      if (n < 1) return where + "n = " + std::to_string(n) + " (at least 1)";
      if (lo < 0 || lo + n > cells)
        return where + "cells " + std::to_string(lo) + ".." + std::to_string(lo + n - 1) +
               " are outside the grid's 0.." + std::to_string(cells - 1) + " (grid.resolution)";
    }
  return "";
}

std::vector<helio::CellBox> cell_boxes(const helio_box* boxes, int n_boxes) {
  std::vector<helio::CellBox> out;
  for (int b = 0; b < n_boxes; ++b) {
    helio::CellBox box;
    for (std::size_t a = 0; a < 3; ++a) {
      box.lo[a] = boxes[b].lo[a];
      box.n[a] = boxes[b].n[a];
    }
    out.push_back(box);
  }
  return out;
}

// Why this rank cannot make its renderer (with the status), or HELIO_OK.
int check_arguments(const helio_config* config, const helio_box* boxes, int n_boxes, const helio_renderer_options& opt,
                    std::string* message) {
  if (!config) {
    *message = "config is NULL";
    return HELIO_ERROR_ARGUMENT;
  }
  if (!config->load.ok()) {
    *message = "the configuration has errors (helio_config_message lists them)";
    return HELIO_ERROR_CONFIG;
  }
  if (opt.queue_frames < 1) {
    *message = "options.queue_frames is " + std::to_string(opt.queue_frames) + " (at least 1)";
    return HELIO_ERROR_ARGUMENT;
  }
  *message = check_boxes(config->load.config.simulation.grid, boxes, n_boxes);
  return message->empty() ? HELIO_OK : HELIO_ERROR_ARGUMENT;
}

int create(const helio_config* config, MPI_Comm comm, const helio_box* boxes, int n_boxes,
           const helio_renderer_options* options, helio_renderer** out) {
  if (!out) return HELIO_ERROR_ARGUMENT;
  *out = new (std::nothrow) helio_renderer;
  if (!*out) return HELIO_ERROR_MEMORY;
  helio_renderer* h = *out;
  if (comm == MPI_COMM_NULL) {
    h->message = "the communicator is MPI_COMM_NULL";
    return HELIO_ERROR_ARGUMENT;
  }
  helio_renderer_options opt;
  helio_renderer_options_init(&opt);
  if (options) opt = *options;
  // The Renderer's constructor is collective: every rank must know whether any rank cannot
  // make its own before one of them enters it.
  const int mine = check_arguments(config, boxes, n_boxes, opt, &h->message);
  int worst = mine;
  MPI_Allreduce(&mine, &worst, 1, MPI_INT, MPI_MAX, comm);
  if (worst != HELIO_OK) {
    if (mine == HELIO_OK) h->message = "another rank's arguments are wrong (its message says which)";
    return worst;
  }
  const helio::Config& cfg = config->load.config;
  return guarded(&h->message, [&] {
    h->layout->boxes = cell_boxes(boxes, n_boxes);
    h->dim = cfg.simulation.grid.dim();
    h->grid = cfg.simulation.grid;
    MPI_Comm_dup(comm, &h->comm);  // collective, as the Renderer's constructor below
    h->engine = cfg.simulation.engine;
    h->log = opt.log;
    h->log_user = opt.log_user;
    helio::RendererOptions ro = helio::with_embedded_compositor();
    ro.queue_frames = static_cast<std::size_t>(opt.queue_frames);
    if (opt.output_folder) ro.output_folder = opt.output_folder;
    if (opt.log) {
      ro.log = [fn = opt.log, user = opt.log_user, m = h->log_mutex](helio::Severity s, const std::string& line) {
        std::lock_guard<std::mutex> lock(*m);
        fn(user, severity_code(s), line.c_str());
      };
    }
    h->renderer = std::make_unique<helio::Renderer>(cfg, h->layout->boxes, comm, std::move(ro));
    return HELIO_OK;
  });
}

// A line for the caller's log, or stderr the way the renderer writes its own.
void warn(const helio_renderer* h, const std::string& line) {
  if (h->log) {
    std::lock_guard<std::mutex> lock(*h->log_mutex);
    h->log(h->log_user, HELIO_WARNING, line.c_str());
    return;
  }
  std::fprintf(stderr, "heliograph: warning: %s\n", line.c_str());
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  return v[mid];
}

}  // namespace

extern "C" {

int helio_config_load_file(const char* path, helio_config** out) {
  if (!path) return out ? (*out = nullptr, HELIO_ERROR_ARGUMENT) : HELIO_ERROR_ARGUMENT;
  const std::string p = path;
  return load(out, p, [&] { return helio::load_config_file(p); });
}

int helio_config_load_string(const char* toml_text, const char* source_name, helio_config** out) {
  if (!toml_text) return out ? (*out = nullptr, HELIO_ERROR_ARGUMENT) : HELIO_ERROR_ARGUMENT;
  const std::string name = source_name ? source_name : "<string>";
  const std::string text = toml_text;
  return load(out, name, [&] { return helio::load_config_string(text, name); });
}

int helio_config_message(const helio_config* config, char* buffer, size_t size, size_t* length) {
  if (!config) return HELIO_ERROR_ARGUMENT;
  return guarded(nullptr, [&] {
    std::string text;
    for (const helio::Diagnostic& d : config->load.diagnostics) text += helio::format(d, config->source_name) + "\n";
    return text_out(text, buffer, size, length);
  });
}

int helio_config_diagnostic_count(const helio_config* config, int* count) {
  if (!config || !count) return HELIO_ERROR_ARGUMENT;
  *count = static_cast<int>(config->load.diagnostics.size());
  return HELIO_OK;
}

int helio_config_diagnostic(const helio_config* config, int index, int* severity, int* line, char* key,
                            size_t key_size, char* message, size_t message_size) {
  if (!config || index < 0 || index >= static_cast<int>(config->load.diagnostics.size())) return HELIO_ERROR_ARGUMENT;
  const helio::Diagnostic& d = config->load.diagnostics[static_cast<std::size_t>(index)];
  if (severity) *severity = severity_code(d.severity);
  if (line) *line = d.line;
  text_out(d.key, key, key_size, nullptr);
  text_out(d.message, message, message_size, nullptr);
  return HELIO_OK;
}

int helio_config_grid(const helio_config* config, int* dim, int64_t resolution[3], double lo[3], double hi[3]) {
  if (!config || !dim || !resolution || !lo || !hi) return HELIO_ERROR_ARGUMENT;
  const helio::GridConfig& g = config->load.config.simulation.grid;
  *dim = g.dim();
  for (std::size_t a = 0; a < 3; ++a) {
    const bool has = a < g.resolution.size();
    resolution[a] = has ? g.resolution[a] : 1;
    lo[a] = has && a < g.extent.size() ? g.extent[a][0] : 0.0;
    hi[a] = has && a < g.extent.size() ? g.extent[a][1] : 0.0;
  }
  return HELIO_OK;
}

void helio_config_destroy(helio_config* config) { delete config; }

void helio_renderer_options_init(helio_renderer_options* options) {
  if (!options) return;
  options->output_folder = nullptr;
  options->log = nullptr;
  options->log_user = nullptr;
  options->queue_frames = 2;
}

int helio_renderer_create(const helio_config* config, MPI_Comm comm, const helio_box* boxes, int n_boxes,
                          const helio_renderer_options* options, helio_renderer** out) {
  return create(config, comm, boxes, n_boxes, options, out);
}

int helio_renderer_create_f(const helio_config* config, MPI_Fint comm, const helio_box* boxes, int n_boxes,
                            const helio_renderer_options* options, helio_renderer** out) {
  return create(config, MPI_Comm_f2c(comm), boxes, n_boxes, options, out);
}

int helio_renderer_message(const helio_renderer* renderer, char* buffer, size_t size, size_t* length) {
  if (!renderer) return HELIO_ERROR_ARGUMENT;
  return guarded(nullptr, [&] { return text_out(renderer->message, buffer, size, length); });
}

int helio_active(const helio_renderer* renderer, int* active) {
  if (!renderer || !active) return HELIO_ERROR_ARGUMENT;
  *active = renderer->renderer && !renderer->finished && renderer->renderer->active() ? 1 : 0;
  return HELIO_OK;
}

int helio_due(helio_renderer* renderer, uint64_t step, double time, int* due) {
  if (!renderer || !due) return HELIO_ERROR_ARGUMENT;
  *due = 0;
  if (!renderer->renderer || renderer->finished) return HELIO_OK;
  return guarded(&renderer->message, [&] {
    *due = renderer->renderer->due(step, time) ? 1 : 0;
    return HELIO_OK;
  });
}

int helio_render(helio_renderer* renderer, uint64_t step, double time, helio_source* source) {
  if (!renderer) return HELIO_ERROR_ARGUMENT;
  if (!source) {
    // Still collective: the other ranks may have a source, so this rank takes part with none
    // to give (its scenes are skipped everywhere) instead of leaving them waiting.
    renderer->message = "source is NULL";
  }
  if (!renderer->renderer) return HELIO_ERROR_STATE;
  if (renderer->finished) {
    renderer->message = "helio_render after helio_finish";
    return HELIO_ERROR_STATE;
  }
  std::optional<helio::api::CSource> none;
  if (!source) none.emplace(renderer->layout, renderer->dim, renderer->engine);
  helio::api::CSource& src = source ? source->source : *none;
  const int rc = guarded(&renderer->message, [&] {
    renderer->renderer->render(step, time, src);
    return HELIO_OK;
  });
  const std::vector<std::string> problems = src.take_problems();
  if (!source) return HELIO_ERROR_ARGUMENT;
  if (rc != HELIO_OK) return rc;
  source->message.clear();
  for (const std::string& p : problems) {
    warn(renderer, "step " + std::to_string(step) + ": field source: " + p);
    source->message += p + "\n";
  }
  return problems.empty() ? HELIO_OK : HELIO_ERROR_ARGUMENT;
}

int helio_relayout(helio_renderer* renderer, const helio_box* boxes, int n_boxes) {
  if (!renderer) return HELIO_ERROR_ARGUMENT;
  if (!renderer->renderer) return HELIO_ERROR_STATE;
  if (renderer->finished) {
    renderer->message = "helio_relayout after helio_finish";
    return HELIO_ERROR_STATE;
  }
  MPI_Comm comm = renderer->comm;
  std::string why = check_boxes(renderer->grid, boxes, n_boxes);
  // Collective like the creation: every rank learns whether any rank's boxes are wrong.
  const int mine = why.empty() ? HELIO_OK : HELIO_ERROR_ARGUMENT;
  int worst = mine;
  MPI_Allreduce(&mine, &worst, 1, MPI_INT, MPI_MAX, comm);
  if (worst != HELIO_OK) {
    renderer->message = mine == HELIO_OK ? "another rank's boxes are wrong (its message says which)" : why;
    return worst;
  }
  return guarded(&renderer->message, [&] {
    std::vector<helio::CellBox> next = cell_boxes(boxes, n_boxes);
    if (!renderer->renderer->relayout(next)) {
      renderer->message = "the blocks of all ranks do not tile the grid (the log says how); the old blocks stay";
      return HELIO_ERROR_ARGUMENT;
    }
    renderer->layout->boxes = std::move(next);
    ++renderer->layout->generation;
    return HELIO_OK;
  });
}

int helio_finish(helio_renderer* renderer) {
  if (!renderer) return HELIO_ERROR_ARGUMENT;
  if (!renderer->renderer || renderer->finished) return HELIO_OK;
  renderer->finished = true;
  return guarded(&renderer->message, [&] {
    renderer->renderer->finish();
    return HELIO_OK;
  });
}

int helio_stats_get(const helio_renderer* renderer, helio_stats* stats) {
  if (!renderer || !stats) return HELIO_ERROR_ARGUMENT;
  *stats = helio_stats{};
  if (!renderer->renderer) return HELIO_OK;
  return guarded(nullptr, [&] {
    const helio::RendererStats s = renderer->renderer->stats();
    stats->frames_rendered = static_cast<std::int64_t>(s.frames_rendered);
    stats->frames_dropped = static_cast<std::int64_t>(s.frames_dropped);
    stats->frames_rejected = static_cast<std::int64_t>(s.frames_rejected);
    stats->messages_dropped = static_cast<std::int64_t>(s.messages_dropped);
    stats->non_finite = static_cast<std::int64_t>(s.non_finite);
    stats->device_bytes = static_cast<std::int64_t>(s.device_bytes);
    stats->render_calls = static_cast<std::int64_t>(s.blocked_ms.size());
    for (double ms : s.blocked_ms) stats->blocked_ms_total += ms;
    for (double ms : s.source_ms) stats->source_ms_total += ms;
    stats->blocked_ms_median = median(s.blocked_ms);
    stats->render_ms_median = median(s.render_ms);
    return HELIO_OK;
  });
}

void helio_renderer_destroy(helio_renderer* renderer) {
  if (!renderer) return;
  helio_finish(renderer);
  guarded(nullptr, [&] {
    renderer->renderer.reset();
    return HELIO_OK;
  });
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (renderer->comm != MPI_COMM_NULL && !finalized) MPI_Comm_free(&renderer->comm);
  delete renderer;
}

int helio_source_create(helio_renderer* renderer, helio_source** out) {
  if (!out) return HELIO_ERROR_ARGUMENT;
  *out = nullptr;
  if (!renderer) return HELIO_ERROR_ARGUMENT;
  std::string message;
  return guarded(&message, [&] {
    *out = new helio_source{helio::api::CSource(renderer->layout, renderer->dim, renderer->engine), {}};
    return HELIO_OK;
  });
}

int helio_source_add_array(helio_source* source, int block, const char* field, const helio_array* array) {
  if (!source) return HELIO_ERROR_ARGUMENT;
  if (!array) {
    source->message = "array is NULL";
    return HELIO_ERROR_ARGUMENT;
  }
  return guarded(&source->message, [&] {
    source->message = source->source.add_array(block, field, *array);
    return source->message.empty() ? HELIO_OK : HELIO_ERROR_ARGUMENT;
  });
}

int helio_source_clear(helio_source* source) {
  if (!source) return HELIO_ERROR_ARGUMENT;
  source->source.clear();
  return HELIO_OK;
}

int helio_source_set_callbacks(helio_source* source, helio_moment_fn moment, helio_vector_fn vector, void* user) {
  if (!source) return HELIO_ERROR_ARGUMENT;
  source->source.set_callbacks(moment, vector, user);
  return HELIO_OK;
}

int helio_source_message(const helio_source* source, char* buffer, size_t size, size_t* length) {
  if (!source) return HELIO_ERROR_ARGUMENT;
  return guarded(nullptr, [&] { return text_out(source->message, buffer, size, length); });
}

void helio_source_destroy(helio_source* source) { delete source; }

const char* helio_status_name(int status) {
  switch (status) {
    case HELIO_OK: return "HELIO_OK";
    case HELIO_ERROR_CONFIG: return "HELIO_ERROR_CONFIG";
    case HELIO_ERROR_ARGUMENT: return "HELIO_ERROR_ARGUMENT";
    case HELIO_ERROR_STATE: return "HELIO_ERROR_STATE";
    case HELIO_ERROR_MEMORY: return "HELIO_ERROR_MEMORY";
    case HELIO_ERROR_INTERNAL: return "HELIO_ERROR_INTERNAL";
  }
  return "unknown status";
}

}  // extern "C"
