// helio-preview: draws the frame a run would produce from a simulation TOML alone (no data, no
// ray-march): the region box or slice outline, and the colorbar and time label exactly as the
// Renderer sends them (sim_side/overlay/preview.hpp), into a PNG, with a one-line summary on stdout.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include "compositor/font.hpp"
#include "compositor/image.hpp"
#include "compositor/overlay_raster.hpp"
#include "compositor/png_writer.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/overlay/preview.hpp"
#include "sim_side/geometry/render_mode.hpp"

namespace {

constexpr const char* kUsage =
    "usage: helio-preview [-h] [-o OUT] [-t TIME] [-s SCENE] FILE.toml\n"
    "  -o, --out OUT      output PNG (default: <toml_dir>/<simulation.name>_preview.png)\n"
    "  -t, --time TIME    sim time for the moving view (default 0)\n"
    "  -s, --scene SCENE  scene whose colorbar and label are drawn (default 0; past the last: none)\n";

struct Args {
  std::string toml, out;
  double time = 0.0;
  unsigned long scene = 0;
};

int usage_error(const std::string& what) {
  std::fprintf(stderr, "helio-preview: %s\n%s", what.c_str(), kUsage);
  return 2;
}

bool parse_time(const std::string& s, double& out) {
  errno = 0;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0' && errno == 0 && std::isfinite(out);
}

bool parse_scene(const std::string& s, unsigned long& out) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) return false;
  errno = 0;
  out = std::strtoul(s.c_str(), nullptr, 10);
  return errno == 0;
}

// Returns -1 on success, else the exit code.
int parse_args(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    std::string name = arg, value;
    bool has_value = false;
    if (arg.rfind("--", 0) == 0 && arg.find('=') != std::string::npos) {
      name = arg.substr(0, arg.find('='));
      value = arg.substr(arg.find('=') + 1);
      has_value = true;
    }
    const bool opt_o = name == "-o" || name == "--out", opt_t = name == "-t" || name == "--time",
               opt_s = name == "-s" || name == "--scene";
    if (opt_o || opt_t || opt_s) {
      if (!has_value) {
        if (i + 1 >= argc) return usage_error(name + " needs a value");
        value = argv[++i];
      }
      if (opt_o) {
        if (value.empty()) return usage_error(name + ": the output path is empty");
        a.out = value;
      } else if (opt_t && !parse_time(value, a.time)) {
        return usage_error(name + " " + value + ": not a finite number");
      } else if (opt_s && !parse_scene(value, a.scene)) {
        return usage_error(name + " " + value + ": not a scene index (0, 1, ...)");
      }
      continue;
    }
    if (arg.size() > 1 && arg[0] == '-') return usage_error("unknown option " + arg);
    if (!a.toml.empty()) return usage_error("one FILE.toml only (got " + a.toml + " and " + arg + ")");
    a.toml = arg;
  }
  if (a.toml.empty()) return usage_error("no FILE.toml given");
  return -1;
}

std::string g6(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string region_text(const helio::Box& b, int dim) {
  std::string s = "[";
  for (int a = 0; a < dim; ++a) s += (a ? ",[" : "[") + g6(b.lo[a]) + "," + g6(b.hi[a]) + "]";
  return s + "]";
}

void print_diagnostic(const helio::Diagnostic& d, const std::string& file) {
  std::fprintf(stderr, "%s\n", helio::format(d, file).c_str());
}

std::string default_output(const std::string& toml, const std::string& sim_name) {
  const std::filesystem::path dir = std::filesystem::path(toml).parent_path();
  return ((dir.empty() ? std::filesystem::path(".") : dir) / (sim_name + "_preview.png")).string();
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (const int rc = parse_args(argc, argv, args); rc >= 0) return rc;

  const helio::LoadResult loaded = helio::load_config_file(args.toml);
  for (const helio::Diagnostic& d : loaded.diagnostics)
    if (d.severity != helio::Severity::info) print_diagnostic(d, args.toml);
  if (!loaded.ok()) {
    std::fprintf(stderr, "helio-preview: %s has errors; nothing drawn\n", args.toml.c_str());
    return 1;
  }
  const helio::Config& config = loaded.config;

  const helio::Preview p = helio::build_preview(config, args.scene, args.time);
  for (const helio::Diagnostic& d : p.warnings) print_diagnostic(d, args.toml);
  const char* metric = helio::metric_name(config.simulation.grid.metric);
  if (!p.ok()) {
    print_diagnostic(*p.error, args.toml);
    std::fprintf(stderr, "helio-preview: nothing drawn\n");
    return 1;
  }
  if (p.mode.mode == helio::RenderMode::none) {
    std::fprintf(stderr, "helio-preview: warning: the renderer is inactive for this run (%s); nothing drawn\n",
                 p.inactive.c_str());
    std::printf("helio-preview: mode=none metric=%s region=[] out=none\n", metric);
    return 0;
  }

  const std::string out = args.out.empty() ? default_output(args.toml, config.simulation.name) : args.out;
  const helio::RenderConfig& r = config.render;
  helio::RgbImage canvas(p.layout.width, p.layout.height, static_cast<float>(r.background[0]),
                         static_cast<float>(r.background[1]), static_cast<float>(r.background[2]));
  helio::Font font;
  if (!font.ok()) {
    std::fprintf(stderr, "helio-preview: cannot load the overlay font: %s\n", font.error().c_str());
    return 1;
  }
  for (const helio::proto::DisplayList* list : {&p.context, &p.outline, &p.seeds, &p.overlay}) {
    if (const std::string e = helio::draw_display_list(canvas, *list, font); !e.empty()) {
      std::fprintf(stderr, "helio-preview: internal error, a display list was rejected: %s\n", e.c_str());
      return 1;
    }
  }
  const helio::PngWriteResult w =
      helio::write_png(out, canvas, {{"Software", "helio-preview"}, {"Source", args.toml}});
  if (!w.ok()) {
    std::fprintf(stderr, "helio-preview: %s\n", w.error.c_str());
    return 1;
  }

  std::string line = std::string("helio-preview: mode=") + helio::render_mode_name(p.mode.mode) + " metric=" + metric;
  if (p.camera) {
    const helio::Camera& c = *p.camera;
    line += " eye=(" + g6(c.eye[0]) + ", " + g6(c.eye[1]) + ", " + g6(c.eye[2]) + ")";
    line += " ortho_height=" + g6(c.ortho_height);
    if (c.mode == helio::CameraMode::perspective) line += " fov=" + g6(c.fov_deg);
  }
  if (p.dome_camera) {
    const helio::DomeCamera& c = *p.dome_camera;
    line += " eye=(" + g6(c.eye[0]) + ", " + g6(c.eye[1]) + ", " + g6(c.eye[2]) + ")";
    line += " zenith=(" + g6(c.zenith[0]) + ", " + g6(c.zenith[1]) + ", " + g6(c.zenith[2]) + ")";
    line += " dome_fov=" + g6(c.fov_deg) + " dome_radius=" + g6(c.clip_radius);
  }
  const auto& scenes = config.render.scenes;
  const std::string label = args.scene < scenes.size() ? scenes[args.scene].label : std::string("(none)");
  line += " scene=" + std::to_string(args.scene) + " label=\"" + label + "\"";
  if (p.seed_count > 0) line += " seeds=" + std::to_string(p.seed_count);
  line += " region=" + region_text(p.region, p.dim) + " out=" + out;
  std::printf("%s\n", line.c_str());
  return 0;
}
