#pragma once
// Fulldome rendering of 3D Cartesian (minkowski) blocks (kernels/dome.cl), the eye anywhere,
// inside the box included.
//
// Per pixel of a block's footprint (dome_footprint.hpp) that lies in the disk:
//  - the fisheye ray of dome_camera.hpp, from the eye;
//  - global sampling: the lattice t_k = k * ds along the ray, the same on every block, with
//    ds = step_size when > 0, else clip_radius / samples (samples count steps across the clip
//    radius), or (region diagonal) / samples without a clip. A block takes the k with t_k in
//    its half-open [t_enter, t_exit) of (block box ∩ region) and k below the clip index
//    (clip_steps), so each sample is taken exactly once over all blocks;
//  - each sample: trilinear value, the scene's LUT corrected once per frame for ds (opacity
//    relative to ds0 = domain diagonal / 400), premultiplied front-to-back "over"; a sample
//    touching a non-finite cell is transparent; the march stops once the block's own alpha
//    reaches early_term_alpha;
//  - pre-integration (optional, [render.volume] preintegrate): segments between the samples
//    from a (front, back) table instead of one LUT lookup per sample, as in the volume
//    march (volume_renderer.hpp), over [t_enter, min(t_exit, clip radius));
//  - empty-space skipping (DomeView::skip_empty): the bricks whose footprint maps to alpha 0
//    (brick_classification.hpp, as in the volume march) are crossed without sampling, a cube
//    of them at a time (with tubes, the runs between their events in such bricks are left
//    out; pre-integrated segments with tubes are all marched); the fragment does not change
//    by a bit;
//  - the fragment: the block's premultiplied RGBA and its entry depth t_enter.
// One proto::Tile per block in a fragment encoding (abuffer or abuffer16f), cropped to the footprint's pixels that
// are not transparent. Blocks never overlap, so along a ray their intervals are disjoint and
// sorting fragments by entry depth gives the front-to-back order: the compositor merges them
// per pixel (compositor/abuffer_merge.hpp) and no visibility order between ranks is needed.
// Field-line tubes are events at the lattice samples as in the volume march
// (volume_tubes.hpp), their pixel the fisheye's radial one. The dome draws no spine (the box
// surrounds the eye).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "proto/tile.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/field/block.hpp"
#include "sim_side/geometry/dome_view.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/render/brick_classification.hpp"
#include "sim_side/render/device/device_buffer.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/render/device/work_groups.hpp"
#include "sim_side/render/preintegration_cache.hpp"
#include "sim_side/render/transfer_function.hpp"
#include "sim_side/render/volume_tubes.hpp"

namespace helio {

struct DomeFrame {
  std::vector<proto::Tile> tiles;     // one per block, in the order given, abuffer encoding
  std::int64_t non_finite_cells = 0;  // NaN / Inf active cells over all blocks
  std::string error;                  // non-empty: nothing was rendered; names the key at fault
  bool ok() const { return error.empty(); }
};

class DomeRenderer {
 public:
  // Builds kernels/dome.cl (cached by the runtime); throws OpenClError on failure.
  explicit DomeRenderer(OpenClRuntime& runtime);

  // `blocks`: the local blocks (dim 3, ghosts filled); `reference_lut`: the scene's LUT at the
  // reference step (build_lut); `wire`: rgba8 gives abuffer tiles, rgba16f abuffer16f (the
  // 8-bit colour error adds up over the blocks along a ray, see tests/dome_seamless_test.cpp).
  // The tiles carry canvas, box, encoding and pixels, order position 0; the caller fills the
  // frame and sender fields. A view dome_view_error refuses, or a LUT of fewer than 2
  // entries, gives `error`; OpenCL failures throw.
  // `tubes`: field-line tubes drawn in the march as in the volume renderer (volume_tubes.hpp),
  // their radius and fringe in the fisheye's radial pixels (2 half_fov / width radians).
  DomeFrame render(const DomeView& view, const MetricGeometry& grid, std::span<const ScalarBlock* const> blocks,
                   std::span<const Rgba> reference_lut, const ValueNormalization& normalization,
                   WireFormat wire = WireFormat::rgba8, const VolumeTubes* tubes = nullptr);

  // Bytes of the OpenCL buffers kept for the next frame (each grown to the largest size used).
  std::size_t device_bytes() const {
    return field_.bytes + lut_.bytes + out_.bytes + depth_.bytes + bricks_.bytes + tube_segs_.bytes +
           tube_offsets_.bytes + tube_items_.bytes + tube_strength_.bytes + tube_lut_.bytes +
           preintegration_.device_bytes() + helio::device_bytes(classify_);
  }

 private:
  OpenClRuntime* rt_;
  MarchBuilds march_;  // point-sampled and pre-integrated
  WorkGroup2D group_;
  BrickClassifier classify_;  // the device's classification passes, where the host does not classify
  std::vector<std::uint8_t> scan_first_;  // per block: its last range allowed no transparent brick
  int host_threads_ = 1;                  // threads of the host scan and classification (a CPU device's)
  DeviceBuffer field_, lut_, out_, depth_, bricks_;
  DeviceBuffer tube_segs_, tube_offsets_, tube_items_, tube_strength_, tube_lut_;
  PreintegrationCache preintegration_;
};

}  // namespace helio
