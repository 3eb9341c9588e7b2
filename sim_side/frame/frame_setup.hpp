#pragma once
// The geometry of a frame, resolved once: every renderer, the overlay builder, helio-preview
// and the test harnesses take a FrameSetup and none of them rebuilds any part of it.
//
// frame_kind(config) holds what a run decides once (the mode, whether frames are dome masters,
// how tiles composite, which annotations apply); resolve_frame_setup(config, time) adds what
// a frame at sim time `time` needs: the region, the moving view's offset, and the camera
// (orthographic, perspective or dome) as a volume or dome view, or the 2D slice view. Every
// check a configuration can fail that needs no field data runs here and names its TOML key:
// the region, the moving view, the camera, the dome and slice parameters, the image size,
// the ray step and the kernels' lattice limit. The configuration checker can therefore run
// the same code as the Renderer.
#include <optional>
#include <string>
#include <vector>

#include "proto/messages.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/geometry/box.hpp"
#include "sim_side/geometry/dome_view.hpp"
#include "sim_side/geometry/metric.hpp"
#include "sim_side/geometry/render_mode.hpp"
#include "sim_side/geometry/slice_view.hpp"
#include "sim_side/geometry/volume_view.hpp"

namespace helio {

struct FrameKind {
  RenderMode mode = RenderMode::none;
  std::string inactive;  // mode none: why the grid is not rendered
  // A fisheye dome master: the 3D dome camera, or [render.dome] on a 2D grid. The one
  // definition: [render.dome] on a 3D grid and the camera's dome mode on a 2D one do not count.
  bool dome = false;
  proto::CompositeMode composite = proto::CompositeMode::ordered;  // abuffer: merged by depth
  bool axes = false;              // [render] axes, and not a dome master
  bool colorbar_outside = false;  // [render] colorbar_outside, and not a dome master
};

FrameKind frame_kind(const Config& config);

struct FrameSetup {
  FrameKind kind;
  MetricGeometry geometry;
  Box domain;            // the grid's physical box
  Box region;            // [render.extent] resolved, before the moving view
  Vec3 pan{0.0, 0.0, 0.0};  // the moving view's offset at this frame's time
  double time = 0.0;
  // Exactly one of these, by kind: the 3D march (orthographic or perspective camera, region
  // moved by pan), the 3D dome, or the 2D slice (its window already moved).
  std::optional<VolumeView> volume;
  std::optional<DomeView> dome;
  std::optional<SliceView> slice;
  std::vector<Diagnostic> warnings;  // keys that do not apply in this mode (ignored)
};

struct FrameSetupResult {
  FrameSetup setup;
  std::optional<Diagnostic> error;  // nothing of the frame can be drawn; names the key
};

// The frame at sim time `time`. Mode none is no error: setup.kind.inactive says why.
FrameSetupResult resolve_frame_setup(const Config& config, double time);

// The run's config with render.fit_frame applied: a 2D slice's frame (not a dome master's)
// shrunk within width x height to the aspect of what it draws, so the window is not widened
// into empty canvas. Anything else, or a region that does not resolve (reported later by
// resolve_frame_setup), comes back as it was. *note says what changed, if anything.
Config with_fitted_frame(Config config, std::string* note = nullptr);

}  // namespace helio
