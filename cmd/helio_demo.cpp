// helio-demo: an MPI mini-simulation that renders with heliograph while it runs.
//   mpirun -n 4 helio-demo FILE.toml [--replay FILE.npy|GLOB] [--steps N]
//   helio-demo --check FILE.toml      check the [render] and [demo] tables, run nothing
// It reads the simulation TOML (heliograph's tables plus its own [demo] table), splits the
// grid over its ranks, advances t = step * dt and hands heliograph analytic fields of the
// chosen problem (or a replayed .npy array) whenever a frame is due.
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "embedded/embedded_compositor.hpp"
#include "examples/demo_options.hpp"
#include "examples/demo_run.hpp"
#include "examples/replay_source.hpp"
#include "sim_side/config/config.hpp"

namespace {

constexpr const char* kUsage =
    "usage: helio-demo FILE.toml [--replay FILE.npy|GLOB] [--steps N]\n"
    "       helio-demo --check FILE.toml\n"
    "  FILE.toml   the simulation configuration: [simulation], [grid], [render] and [demo]\n"
    "  --replay    render a .npy array (a glob: one file per step) instead of the analytic problem\n"
    "  --steps N   time steps after the initial state (overrides [demo] steps)\n"
    "  --check     report problems in FILE.toml and exit (1 on any error)\n";

struct Args {
  std::string file, replay;
  long long steps = -1;
  bool check = false;
  std::string error;
};

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    const auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc) {
        a.error = std::string(name) + " needs a value";
        return "";
      }
      return argv[++i];
    };
    if (s == "--replay") {
      a.replay = value("--replay");
    } else if (s == "--steps") {
      const std::string v = value("--steps");
      char* end = nullptr;
      a.steps = std::strtoll(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || a.steps < 0) a.error = "--steps needs an integer >= 0, got \"" + v + "\"";
    } else if (s == "--check") {
      a.check = true;
    } else if (s == "-h" || s == "--help") {
      a.error = "help";
    } else if (!s.empty() && s[0] == '-') {
      a.error = "unknown option " + s;
    } else if (a.file.empty()) {
      a.file = s;
    } else {
      a.error = "more than one configuration file given";
    }
    if (!a.error.empty()) break;
  }
  if (a.error.empty() && a.file.empty()) a.error = "no configuration file given";
  return a;
}

// Prints (rank 0) and counts errors.
int report(const std::vector<helio::Diagnostic>& diagnostics, const std::string& file, bool print) {
  int errors = 0;
  for (const helio::Diagnostic& d : diagnostics) {
    if (print) std::fprintf(stderr, "%s\n", helio::format(d, file).c_str());
    errors += d.severity == helio::Severity::error;
  }
  return errors;
}

int run(int argc, char** argv, int rank) {
  const Args args = parse_args(argc, argv);
  if (!args.error.empty()) {
    if (rank == 0) {
      if (args.error != "help") std::fprintf(stderr, "helio-demo: %s\n", args.error.c_str());
      std::fputs(kUsage, args.error == "help" ? stdout : stderr);
    }
    return args.error == "help" ? 0 : 2;
  }
  const bool root = rank == 0;
  const helio::LoadResult config = helio::load_config_file(args.file);
  int errors = report(config.diagnostics, args.file, root);
  if (errors) {
    if (root) std::fprintf(stderr, "helio-demo: %s: the configuration has errors\n", args.file.c_str());
    return 1;
  }
  helio::demo::DemoLoad demo = helio::demo::load_demo_file(args.file, config.config.simulation);
  errors = report(demo.diagnostics, args.file, root);
  if (errors) return 1;
  helio::demo::DemoOptions& opt = demo.options;
  if (!args.replay.empty()) opt.replay = args.replay;
  if (args.steps >= 0) {
    opt.steps = args.steps;
    opt.steps_given = true;
  }
  if (args.check) {
    if (!opt.replay.empty() || !opt.replay_vector.empty()) {
      std::optional<helio::Diagnostic> why;
      if (!helio::demo::ReplaySource::open(opt, config.config.simulation.grid, &why)) {
        report({*why}, args.file, root);
        return 1;
      }
    }
    if (root)
      std::printf("%s: demo ok: problem %s, %lld steps of dt = %g%s\n", args.file.c_str(),
                  helio::demo::problem_name(opt.problem), static_cast<long long>(opt.steps), opt.dt,
                  opt.replay.empty() ? "" : (", replay " + opt.replay).c_str());
    return 0;
  }

  // Links the embedded mode, so a run without an endpoint needs no second job.
  helio::RendererOptions ropt = helio::with_embedded_compositor();
  helio::demo::DemoHooks hooks;
  hooks.note = [&](const helio::Diagnostic& d) { report({d}, args.file, root); };
  hooks.progress = [&](const helio::demo::DemoProgress& p) {
    if (!root) return;
    if (p.render_calls != 1 && p.render_calls % 5 != 0 && p.step != p.steps) return;
    std::printf("helio-demo: step %llu/%llu t=%g frames queued %llu (scene frames rendered %llu)\n",
                static_cast<unsigned long long>(p.step), static_cast<unsigned long long>(p.steps), p.time,
                static_cast<unsigned long long>(p.render_calls), static_cast<unsigned long long>(p.frames_rendered));
    std::fflush(stdout);
  };
  const helio::demo::DemoResult result = helio::demo::run_demo(config.config, opt, MPI_COMM_WORLD, ropt, hooks);
  if (result.error) {
    report({*result.error}, args.file, root);
    return 1;
  }
  if (root && !result.renderer_active)
    std::printf("helio-demo: rendering is inactive for this configuration (see heliograph's messages)\n");
  const std::string line = helio::demo::summary_line(result.stats, MPI_COMM_WORLD);
  const std::string timing = helio::demo::timing_line(result, MPI_COMM_WORLD);
  if (root) {
    std::printf("%s\n%s\n", line.c_str(), timing.c_str());
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const int rc = run(argc, argv, rank);
  MPI_Finalize();
  return rc;
}
