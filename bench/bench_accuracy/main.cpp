// bench-accuracy: speed against accuracy of the volume renderer, one CSV per knob.
//
//   bench-accuracy [--quick] [--out DIR] [--only samples,n_lut,early_term,wire,preintegrate] [--device SPEC]
//
// Writes DIR/accuracy_<sweep>.csv (default DIR: bench/results): per knob value, the frame's
// milliseconds and its 8-bit error (RMSE and max, in LSB) against the double-precision
// reference renderer (tests/reference/volume_reference), either dense (4096 samples per
// diagonal) or on the point's own lattice (the knob's error alone). Progress goes to stderr.
// --quick: a 128^3 field, 256^2 images, a few points per knob.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "bench/bench_accuracy/sweeps.hpp"

namespace {

using namespace helio::bench;

SweepPlan quick_plan() {
  SweepPlan p;
  p.field_n = 128;
  p.sample_sizes = {256};
  p.samples = {50, 200, 800};
  p.preintegrate_samples = {50, 100, 200, 400, 800};
  p.preintegrate_size = 256;
  p.knob_size = 256;
  p.n_luts = {16, 256, 4096};
  p.early_terms = {0.9, 0.99, 1.0};
  p.real_slabs = {1, 8, 64};
  p.emulated_slabs = {16, 256, 4096};
  p.check_slabs = {16};
  p.emulated_size = 64;
  p.pattern_n = 32;
  p.max_full_reference = 128;
  return p;
}

int usage() {
  std::fprintf(stderr,
               "usage: bench-accuracy [--quick] [--out DIR] [--only samples,n_lut,early_term,wire,preintegrate] [--device SPEC]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string out = "bench/results", device = "auto";
  std::set<std::string> only;
  const std::set<std::string> known{"samples", "n_lut", "early_term", "wire", "preintegrate"};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) {
      quick = true;
    } else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out = argv[++i];
    } else if (!std::strcmp(argv[i], "--device") && i + 1 < argc) {
      device = argv[++i];
    } else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) {
      std::stringstream ss(argv[++i]);
      for (std::string s; std::getline(ss, s, ',');) {
        if (!known.count(s)) {
          std::fprintf(stderr, "bench-accuracy: --only: unknown sweep \"%s\"\n", s.c_str());
          return usage();
        }
        only.insert(s);
      }
    } else {
      return usage();
    }
  }
  if (only.empty()) only = known;
  try {
    std::filesystem::create_directories(out);
    auto rt = helio::open_opencl(device);
    std::fprintf(stderr, "bench-accuracy: device %s\n", rt->description.c_str());
    const SweepPlan plan = quick ? quick_plan() : SweepPlan{};
    const auto t0 = std::chrono::steady_clock::now();
    const AnalyticField field = structured_field(plan.field_n);
    std::fprintf(stderr, "bench-accuracy: %lld^3 field in %.1f s\n", static_cast<long long>(plan.field_n),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    KernelRunner runner(*rt);
    ReferenceCache refs;
    const AnalyticField turbulent = only.count("preintegrate") ? turbulent_field(plan.field_n) : AnalyticField{};
    SweepContext cx{plan, runner, refs, field, out, &turbulent};
    if (only.count("samples")) sweep_samples(cx);
    if (only.count("n_lut")) sweep_lut(cx);
    if (only.count("early_term")) sweep_early_term(cx);
    if (only.count("wire")) sweep_wire(cx);
    if (only.count("preintegrate")) sweep_preintegrate(cx);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench-accuracy: %s\n", e.what());
    return 1;
  }
  return 0;
}
