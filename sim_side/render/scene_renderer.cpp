#include "sim_side/render/scene_renderer.hpp"

#include <stdexcept>

#include "sim_side/render/dome_renderer.hpp"
#include "sim_side/render/slice_renderer.hpp"
#include "sim_side/render/volume_renderer.hpp"

namespace helio {
namespace {

// The frame's traced lines as the 3D marches draw them (none when the scene draws no lines).
VolumeTubes volume_tubes(const SceneInput& in) {
  VolumeTubes tubes;
  if (!in.lines) return tubes;
  tubes.lines = in.lines->volume_lines.set.lines;
  tubes.style = in.lines->style;
  tubes.radius_px = in.tube_px;
  tubes.volume = !in.lines_only;
  if (!in.lines->style.mono) tubes.strength.assign(in.strength.begin(), in.strength.end());
  return tubes;
}

class VolumeScenes final : public SceneRenderer {
 public:
  explicit VolumeScenes(OpenClRuntime& rt) : march_(rt) {}
  bool draws_lines() const override { return true; }
  FieldLineFrame build_lines(const FrameSetup& f, const CoarseField& coarse, const FieldLinesConfig& config,
                             int n_lut) const override {
    return build_volume_fieldlines(coarse, f.geometry, f.volume->region,
                                   camera_pixel_world(f.volume->camera, f.volume->region), config, n_lut);
  }
  SceneOutput render(const SceneInput& in) override {
    const VolumeTubes tubes = volume_tubes(in);
    VolumeFrame f = march_.render(*in.frame.volume, in.frame.geometry, in.blocks, in.lut, in.norm, in.wire, in.order,
                                  in.lines ? &tubes : nullptr);
    if (!f.ok()) throw std::runtime_error(f.error);
    return {std::move(f.tiles), static_cast<std::uint64_t>(f.non_finite_cells)};
  }
  std::size_t device_bytes() const override { return march_.device_bytes(); }

 private:
  VolumeRenderer march_;
};

// The same tubes under the fisheye: traced from the seed lattice of the dome's pixel.
class DomeScenes final : public SceneRenderer {
 public:
  explicit DomeScenes(OpenClRuntime& rt) : march_(rt) {}
  bool draws_lines() const override { return true; }
  FieldLineFrame build_lines(const FrameSetup& f, const CoarseField& coarse, const FieldLinesConfig& config,
                             int n_lut) const override {
    return build_volume_fieldlines(coarse, f.geometry, f.dome->region, dome_pixel_world(f.dome->camera, f.dome->region),
                                   config, n_lut);
  }
  SceneOutput render(const SceneInput& in) override {
    const VolumeTubes tubes = volume_tubes(in);
    DomeFrame f = march_.render(*in.frame.dome, in.frame.geometry, in.blocks, in.lut, in.norm, in.wire,
                                in.lines ? &tubes : nullptr);
    if (!f.ok()) throw std::runtime_error(f.error);
    // Fragments need no order; the position only breaks depth ties.
    for (std::size_t i = 0; i < f.tiles.size() && i < in.order.size(); ++i) f.tiles[i].order_position = in.order[i];
    return {std::move(f.tiles), static_cast<std::uint64_t>(f.non_finite_cells)};
  }
  std::size_t device_bytes() const override { return march_.device_bytes(); }

 private:
  DomeRenderer march_;
};

class SliceScenes final : public SceneRenderer {
 public:
  explicit SliceScenes(OpenClRuntime& rt) : rt_(rt) {}
  bool draws_lines() const override { return true; }
  FieldLineFrame build_lines(const FrameSetup& f, const CoarseField& coarse, const FieldLinesConfig& config,
                             int n_lut) const override {
    return build_slice_fieldlines(coarse, f.geometry, *f.slice, f.region, config, n_lut);
  }
  SceneOutput render(const SceneInput& in) override {
    SliceLineOverlay lines;
    if (in.lines) {
      lines = in.lines->slice.overlay;
      lines.heatmap = !in.lines_only;
      if (!in.lines->style.mono) lines.strength.assign(in.strength.begin(), in.strength.end());
    }
    SliceRenderResult f = render_slice(rt_, *in.frame.slice, in.frame.geometry, in.blocks, in.lut, in.norm, in.wire,
                                       in.order, in.lines ? &lines : nullptr, &buffers_);
    return {std::move(f.tiles), f.non_finite};
  }
  std::size_t device_bytes() const override { return helio::device_bytes(buffers_); }

 private:
  OpenClRuntime& rt_;
  SliceBuffers buffers_;  // kept from frame to frame
};

}  // namespace

std::unique_ptr<SceneRenderer> make_scene_renderer(const FrameKind& kind, OpenClRuntime& runtime) {
  switch (kind.mode) {
    case RenderMode::volume:
      if (kind.dome) return std::make_unique<DomeScenes>(runtime);
      return std::make_unique<VolumeScenes>(runtime);
    case RenderMode::flat_slice:
    case RenderMode::meridional_slice: return std::make_unique<SliceScenes>(runtime);
    case RenderMode::none: break;
  }
  throw std::invalid_argument("make_scene_renderer: this grid is not rendered");
}

}  // namespace helio
