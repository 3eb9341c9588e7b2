// rgba8 against rgba16f tiles as the number of subdomains along each ray grows.
//
// Real: the structured field split into N slabs along the view direction (down -z), each
// slab rendered as its own block and the tiles composited in visibility order, as the daemon
// does. Emulated: a pattern extruded along z, so every one of N equal slabs renders to the
// same tile; one slab is rendered (really: the renderer's own march and quantization, on a
// grid of N cells along z) and its decoded tile is composited with itself log2 N times,
// which is exactly what the ordered binary-tree reduction computes from N identical tiles.
// The lattice step is fixed (4096 steps through the depth) so each of the N slabs takes
// 4096 / N samples, and the emulation is checked against a real split of the same grid.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "bench/bench_accuracy/sweep_csv.hpp"
#include "bench/bench_accuracy/sweeps.hpp"
#include "compositor/ordered_reduce.hpp"

namespace helio::bench {
namespace {

const char* wire_name(WireFormat w) { return w == WireFormat::rgba8 ? "rgba8" : "rgba16f"; }

void log_row(const SweepRow& r) {
  std::fprintf(stderr, "  wire %-8s %-15s %5d slabs: %8.1f ms + %7.1f ms, max %3d LSB, rmse %.3f (%s)\n",
               r.emulated ? "emulated" : "real", r.series.c_str(), r.subdomains, r.kernel.render_ms,
               r.kernel.composite_ms, r.error.max_lsb, r.error.rmse_lsb, r.ref.c_str());
}

void real_slabs(SweepContext& cx, SweepCsv& csv) {
  const double ds = 2.0 * std::sqrt(3.0) / 400.0;  // the default samples over the box diagonal
  for (const TransferFunction& tf : {faint_tf(), dense_tf()}) {
    AccuracyScene sc;
    sc.field = &cx.field;
    sc.tf = tf;
    sc.size = cx.plan.knob_size;
    sc.camera = view_down_z(ds, 0.37);
    const ReferenceCache::Entry& ref = cx.refs.get(sc, sc.samples, cx.plan.stride(sc.size));
    const std::int64_t n = cx.field.cells[0];
    cx.runner.render(sc, z_slabs(n, n, n, 1), 1, 0.0);  // warm-up
    for (WireFormat w : {WireFormat::rgba8, WireFormat::rgba16f}) {
      sc.wire = w;
      for (int slabs : cx.plan.real_slabs) {
        SweepRow row;
        row.sweep = "wire";
        row.series = tf.name + " " + wire_name(w);
        row.value = slabs;
        row.subdomains = slabs;
        row.ref = "lattice";
        row.ref_samples = ref.samples;
        row.ref_stride = ref.stride;
        row.kernel = cx.runner.render(sc, z_slabs(n, n, n, slabs));
        row.error = image_error(row.kernel.image, ref, true);
        csv.write(sc, row);
        log_row(row);
      }
    }
  }
}

void emulated_slabs(SweepContext& cx, SweepCsv& csv) {
  const AnalyticField pattern = extruded_pattern(cx.plan.pattern_n);
  const int depth_steps = 4096;
  const double step = 2.0 / depth_steps;
  const std::int64_t pn = pattern.cells[0];
  for (const TransferFunction& tf : {faint_tf(), dense_tf()}) {
    AccuracyScene sc;
    sc.field = &pattern;
    sc.tf = tf;
    sc.size = cx.plan.emulated_size;
    sc.step_size = step;
    sc.camera = view_down_z(step, 0.3);
    const ReferenceCache::Entry& ref = cx.refs.get(sc, sc.samples, 1);
    for (WireFormat w : {WireFormat::rgba8, WireFormat::rgba16f}) {
      sc.wire = w;
      for (int slabs : cx.plan.emulated_slabs) {
        if (slabs < 1 || (slabs & (slabs - 1)) || slabs > depth_steps)
          throw std::invalid_argument("emulated slab counts are powers of 2 up to 4096");
        sc.cells_z = slabs;
        // The front slab; with the pattern constant along z every slab gives this tile.
        KernelRunner::OneTile one = cx.runner.render_tile(sc, CellBox{{0, 0, slabs - 1}, {pn, pn, 1}});
        const auto t0 = std::chrono::steady_clock::now();
        FloatTile t = std::move(one.tile);
        for (int m = slabs; m > 1; m /= 2) {
          std::vector<FloatTile> pair{t, t};
          t = ordered_reduce(std::move(pair));
        }
        SweepRow row;
        row.sweep = "wire";
        row.series = tf.name + " " + wire_name(w);
        row.value = slabs;
        row.subdomains = slabs;
        row.emulated = true;
        row.kernel.image = finish(std::move(t), sc.size, &row.kernel.mean_alpha);
        row.kernel.composite_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        row.kernel.render_ms = one.render_ms;  // one slab: a rank's own cost
        row.kernel.wire_bytes = one.wire_bytes * static_cast<std::size_t>(slabs);
        row.ref = "lattice";
        row.ref_samples = depth_steps;
        row.ref_stride = ref.stride;
        row.error = image_error(row.kernel.image, ref, true);
        csv.write(sc, row);
        log_row(row);
        for (int check : cx.plan.check_slabs) {
          if (check != slabs) continue;
          // The same N slabs really split and composited: how far the emulation is from it.
          SweepRow c = row;
          c.emulated = false;
          c.ref = "emulation_check";
          c.kernel = cx.runner.render(sc, z_slabs(pn, pn, slabs, slabs), 1, 0.0);
          c.error = image_difference(c.kernel.image, row.kernel.image);
          csv.write(sc, c);
          log_row(c);
        }
      }
    }
  }
}

}  // namespace

void sweep_wire(SweepContext& cx) {
  SweepCsv csv(cx.out_dir + "/accuracy_wire.csv");
  real_slabs(cx, csv);
  emulated_slabs(cx, csv);
}

}  // namespace helio::bench
