// The samples, n_lut and early_term sweeps: one block, the default orthographic view.
#include <cstdio>

#include "bench/bench_accuracy/sweep_csv.hpp"
#include "bench/bench_accuracy/sweeps.hpp"

namespace helio::bench {
namespace {

AccuracyScene base_scene(const SweepContext& cx, const TransferFunction& tf, int size) {
  AccuracyScene sc;
  sc.field = &cx.field;
  sc.tf = tf;
  sc.size = size;
  return sc;
}

std::vector<CellBox> whole(const AnalyticField& f) { return {CellBox{{0, 0, 0}, f.cells}}; }

// The point against each reference given, one row per reference.
// Frames of the n_lut and early_term sweeps differ little in time: they take the best of two.
void measure(SweepContext& cx, SweepCsv& csv, const AccuracyScene& sc, SweepRow row,
             const std::vector<std::pair<std::string, const ReferenceCache::Entry*>>& refs, int min_frames = 1) {
  row.kernel = cx.runner.render(sc, whole(cx.field), min_frames);
  for (const auto& [name, ref] : refs) {
    row.ref = name;
    row.ref_samples = ref->samples;
    row.ref_stride = ref->stride;
    row.error = image_error(row.kernel.image, *ref, name == "lattice");
    csv.write(sc, row);
  }
  std::fprintf(stderr, "  %-10s %-22s %8g: %9.1f ms, max %3d LSB, rmse %.3f (%s)\n", row.sweep.c_str(),
               row.series.c_str(), row.value, row.kernel.render_ms, row.error.max_lsb, row.error.rmse_lsb,
               row.ref.c_str());
}

// First frame of a size: device buffers and kernels are set up outside the timing.
void warm_up(SweepContext& cx, AccuracyScene sc) {
  sc.samples = 50;
  cx.runner.render(sc, whole(cx.field), 1, 0.0);
}

}  // namespace

void sweep_samples(SweepContext& cx) {
  SweepCsv csv(cx.out_dir + "/accuracy_samples.csv");
  for (int size : cx.plan.sample_sizes) {
    AccuracyScene sc = base_scene(cx, medium_tf(), size);
    warm_up(cx, sc);
    const ReferenceCache::Entry& dense = cx.refs.get(sc, cx.plan.dense_samples, cx.plan.stride(size));
    // The series take turns at each samples value, so that the load of a shared machine
    // drifting during the run falls on all of them alike.
    for (int n : cx.plan.samples) {
      for (const char* series : {"skip", "noskip", "defaults"}) {
        const std::string s = series;
        if (s == "defaults" && size != cx.plan.sample_sizes.front()) continue;
        AccuracyScene p = sc;
        p.samples = n;
        p.skip_empty = s != "noskip";
        if (s == "defaults") {  // every other knob at its default
          const RenderConfig defaults;
          p.n_lut = defaults.n_lut;
          p.early_term_alpha = defaults.volume.early_term_alpha;
          p.wire = defaults.wire;
        }
        SweepRow row;
        row.sweep = "samples";
        row.series = s;
        row.value = n;
        measure(cx, csv, p, row, {{"dense", &dense}});
      }
    }
  }
}

// Point samples against pre-integrated segments on a dense turbulent field with a steep band,
// both against the pre-integrated double reference at dense_samples (the continuous
// integral): the error each reaches and what its frame costs, at every samples value.
void sweep_preintegrate(SweepContext& cx) {
  SweepCsv csv(cx.out_dir + "/accuracy_preintegrate.csv");
  AccuracyScene sc;
  sc.field = cx.turbulent;
  sc.tf = steep_tf();
  sc.size = cx.plan.preintegrate_size;
  sc.n_lut = 256;  // the table's size (a longer LUT is resampled to it)
  warm_up(cx, sc);
  const ReferenceCache::Entry& truth = cx.refs.get(sc, cx.plan.dense_samples, cx.plan.stride(sc.size), true);
  for (int n : cx.plan.preintegrate_samples)
    for (const bool pi : {false, true}) {
      AccuracyScene p = sc;
      p.samples = n;
      p.preintegrate = pi;
      SweepRow row;
      row.sweep = "preintegrate";
      row.series = pi ? "preintegrated" : "point";
      row.value = n;
      measure(cx, csv, p, row, {{"integral", &truth}}, 2);
    }
}

namespace {

// One line of a knob chart: the scene at every value of the knob, against the reference on
// its own lattice (the knob's error alone) and the dense one (everything together).
template <class T, class Set>
void knob_line(SweepContext& cx, SweepCsv& csv, AccuracyScene sc, const char* sweep, const std::string& series,
               const std::vector<T>& values, Set set) {
  warm_up(cx, sc);
  const ReferenceCache::Entry& lattice = cx.refs.get(sc, sc.samples, cx.plan.stride(sc.size));
  const ReferenceCache::Entry& dense = cx.refs.get(sc, cx.plan.dense_samples, cx.plan.stride(sc.size));
  for (const T& v : values) {
    set(sc, v);
    SweepRow row;
    row.sweep = sweep;
    row.series = series;
    row.value = static_cast<double>(v);
    measure(cx, csv, sc, row, {{"lattice", &lattice}, {"dense", &dense}}, 2);
  }
}

}  // namespace

void sweep_lut(SweepContext& cx) {
  SweepCsv csv(cx.out_dir + "/accuracy_lut.csv");
  for (const std::string& map : cx.plan.lut_colormaps) {
    // Dense: the first samples along a ray show the colormap almost directly.
    TransferFunction tf = dense_tf();
    tf.colormap = map;
    knob_line(cx, csv, base_scene(cx, tf, cx.plan.knob_size), "n_lut", map, cx.plan.n_luts,
              [](AccuracyScene& sc, int n) { sc.n_lut = n; });
  }
}

void sweep_early_term(SweepContext& cx) {
  SweepCsv csv(cx.out_dir + "/accuracy_early_term.csv");
  for (const TransferFunction& tf : {medium_tf(), dense_tf()})
    knob_line(cx, csv, base_scene(cx, tf, cx.plan.knob_size), "early_term", tf.name, cx.plan.early_terms,
              [](AccuracyScene& sc, double e) { sc.early_term_alpha = e; });
}

}  // namespace helio::bench
