#pragma once
// The sweeps of bench-accuracy. Each varies one knob of the volume renderer and holds the
// others where they add no error of their own (n_lut 4096, early_term_alpha 1, one block on
// an rgba8 wire: one block's 8-bit tile is rounded once, as the PNG is anyway), except the
// "defaults" series, which keeps every other knob at its default.
#include <cstdint>
#include <string>
#include <vector>

#include "bench/bench_accuracy/accuracy_scene.hpp"

namespace helio::bench {

struct SweepPlan {
  std::int64_t field_n = 256;            // the structured field: field_n^3 cells
  std::vector<int> sample_sizes{512, 1024};
  std::vector<int> samples{50, 100, 200, 400, 800, 1600, 3200};
  std::vector<int> preintegrate_samples{50, 100, 200, 400, 800, 1600};  // on the turbulent field
  int preintegrate_size = 512;
  int dense_samples = 4096;              // the dense reference
  int knob_size = 512;                   // image of the n_lut, early_term and real wire sweeps
  std::vector<int> n_luts{16, 32, 64, 128, 256, 512, 1024, 2048, 4096};
  std::vector<std::string> lut_colormaps{"viridis", "cmr.fusion"};
  std::vector<double> early_terms{0.9, 0.95, 0.98, 0.99, 0.995, 0.999, 1.0};
  std::vector<int> real_slabs{1, 2, 4, 8, 16, 32, 64};
  std::vector<int> emulated_slabs{1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024, 2048, 4096};
  std::vector<int> check_slabs{64};      // emulation against a real split of the extruded field
  int emulated_size = 128;
  std::int64_t pattern_n = 64;
  int max_full_reference = 512;          // larger images: the reference on every 2nd pixel per axis
  int stride(int size) const { return size > max_full_reference ? 2 : 1; }
};


struct SweepContext {
  const SweepPlan& plan;
  KernelRunner& runner;
  ReferenceCache& refs;
  const AnalyticField& field;  // the structured field
  std::string out_dir;         // accuracy_<sweep>.csv go here
  const AnalyticField* turbulent = nullptr;  // the pre-integration sweep's field
};

void sweep_samples(SweepContext& cx);
void sweep_lut(SweepContext& cx);
void sweep_early_term(SweepContext& cx);
void sweep_wire(SweepContext& cx);
void sweep_preintegrate(SweepContext& cx);

}  // namespace helio::bench
