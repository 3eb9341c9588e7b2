#pragma once
// One point of an accuracy sweep: a field, a transfer function, a camera and the knobs, and
// the two ways to render it: the OpenCL renderer over a split into blocks, composited as the
// compositor daemon does (decode, visibility order, ordered over-reduction, background, 8 bits),
// and the double-precision CPU reference (tests/reference/volume_reference) over the global
// array, optionally on a regular subset of the pixels.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "bench/bench_accuracy/accuracy_field.hpp"
#include "compositor/float_tile.hpp"
#include "compositor/image.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/render/volume_renderer.hpp"
#include "tests/reference/volume_reference.hpp"

namespace helio::bench {

struct TransferFunction {
  std::string name;  // "faint", "medium", "dense": the series label
  std::string colormap = "viridis";
  std::vector<AlphaPoint> ramp;
};
TransferFunction faint_tf();
TransferFunction medium_tf();
TransferFunction dense_tf();
// A narrow band of high opacity over a faint floor (an iso-surface of sorts): what a
// point-sampled march steps over between samples on a dense field.
TransferFunction steep_tf();

struct AccuracyScene {
  const AnalyticField* field = nullptr;
  std::int64_t cells_z = 0;  // the renderer's grid along z (0: the field's own)
  TransferFunction tf;
  CameraConfig camera;  // orthographic (the pixel subset of the reference relies on it)
  int size = 512;       // square image
  int samples = 400;
  double step_size = 0.0;
  double early_term_alpha = 1.0;
  int n_lut = 4096;
  WireFormat wire = WireFormat::rgba8;  // one block: the same single rounding as the PNG
  bool skip_empty = true;
  bool preintegrate = false;

  MetricGeometry grid() const;
  VolumeView view() const;
};

// A camera looking down -z at the box [-1, 1]^3, framing it exactly: every ray crosses the
// whole depth, so a split along z puts all its slabs on every ray. The eye's plane sits a
// fraction `lattice_offset` of a step `ds` off the lattice, so no sample lands on a slab face.
CameraConfig view_down_z(double ds, double lattice_offset);

struct KernelResult {
  Rgb8Image image;
  double render_ms = 0;      // best frame: every block's upload, bricks, march, read-back, quantization
  double composite_ms = 0;   // decode + ordered reduction + background + 8 bits
  std::size_t wire_bytes = 0;  // payload bytes of all tiles
  double mean_alpha = 0;     // over the pixels the volume covers (alpha >= 1/255): how opaque it is
};

// Reuses one renderer (kernels, device buffers) for a whole run.
class KernelRunner {
 public:
  explicit KernelRunner(OpenClRuntime& rt) : renderer_(rt) {}
  // The scene over `boxes` (global cell boxes of the renderer's grid). The render is timed
  // over at least `min_frames` frames, more while they take under `min_seconds` in total
  // (at most 5); the best frame counts.
  KernelResult render(const AccuracyScene& scene, const std::vector<CellBox>& boxes, int min_frames = 1,
                      double min_seconds = 0.4);
  // One block's tile decoded to float (one frame): the emulated wire benchmark composites it
  // with itself.
  struct OneTile {
    FloatTile tile;
    double render_ms = 0;
    std::size_t wire_bytes = 0;
  };
  OneTile render_tile(const AccuracyScene& scene, const CellBox& box);

 private:
  VolumeRenderer renderer_;
};

// The compositor's ordered reduction of decoded float tiles, then background and 8 bits.
Rgb8Image finish(FloatTile composite, int size, double* mean_alpha);

// Reference images, kept for the whole run: sweeps share them (same scene, same lattice).
class ReferenceCache {
 public:
  struct Entry {
    reference::VolumeRefImage image;  // (size / stride)^2 pixels
    int stride = 1;                   // reference pixel (i, j) is image pixel (stride i + o, stride j + o)
    double seconds = 0;               // time it took
    int samples = 0;
  };
  // The reference of `scene` at `samples` lattice steps per diagonal (or the scene's
  // step_size when set), without early termination (it stops once 1e-6 of the light is left),
  // every `stride`-th pixel along each axis; `preintegrated`: segments integrated between the
  // lattice points (at a fine step: the continuous integral, the box's faces cut exactly).
  const Entry& get(const AccuracyScene& scene, int samples, int stride, bool preintegrated = false);

 private:
  std::map<std::string, Entry> cache_;
};

}  // namespace helio::bench
