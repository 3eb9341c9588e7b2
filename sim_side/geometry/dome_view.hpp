#pragma once
// What a 3D dome frame marches, besides the data: the fisheye camera, the render region, the
// global domain and the [render.volume] settings. The march is sim_side/render/dome_renderer.hpp.
#include <cstdint>
#include <optional>

#include "sim_side/config/config.hpp"
#include "sim_side/geometry/box.hpp"
#include "sim_side/geometry/dome_camera.hpp"
#include "sim_side/geometry/metric.hpp"

namespace helio {

struct DomeView {
  DomeCamera camera;
  Box region;  // resolved (clamped, panned) render region
  Box domain;  // the global box: ds0 = its diagonal / 400
  int samples = 400;
  double step_size = 0.0;
  double early_term_alpha = 1.0 - 1.0 / 510.0;  // early_term_threshold(0.99), as a run marches
  bool preintegrate = false;  // segments from a pre-integrated table (dome_renderer.hpp)
  bool skip_empty = true;     // empty-space skipping (the result does not depend on it)
};

DomeView make_dome_view(const RenderConfig& render, const DomeCamera& camera, const Box& region, const Box& domain);

// The lattice step ds of the view; not finite or <= 0 for an unusable view.
double dome_step(const DomeView& view);

// Rays take the lattice indices k < clip_steps: exactly `samples` when ds comes from the clip
// radius (so no float rounding decides whether t_k lands on the radius), else the first k
// with k * ds >= clip_radius (in double); without a clip, no limit (INT_MAX).
std::int64_t clip_steps(const DomeView& view, double ds);

// What makes the view unrenderable on `grid`, naming the key at fault: a grid that is not 3D
// minkowski, an image that is not square or too large, an empty region, a step that is not
// finite and > 0 or too fine for the kernel's float lattice.
std::optional<Diagnostic> dome_view_error(const DomeView& view, const MetricGeometry& grid);

}  // namespace helio
