#pragma once
// What a volume frame marches, besides the data: the resolved camera (its width x height is
// the image), the render region and the global domain, and the [render.volume] and spine
// settings. The ray-march itself is sim_side/render/volume_renderer.hpp.
#include <array>
#include <optional>

#include "sim_side/config/config.hpp"
#include "sim_side/geometry/box.hpp"
#include "sim_side/geometry/camera.hpp"
#include "sim_side/geometry/metric.hpp"

namespace helio {

struct VolumeView {
  Camera camera;  // orthographic or perspective
  Box region;     // resolved (clamped, panned) render region
  Box domain;     // the global box: ds0 = its diagonal / 400
  int samples = 400;
  double step_size = 0.0;
  double early_term_alpha = 1.0 - 1.0 / 510.0;  // early_term_threshold(0.99), as a run marches
  bool preintegrate = false;  // segments from a pre-integrated table (volume_renderer.hpp)
  // Headlight shading (kernels/shade.cl); never with preintegrate (the loader warns).
  bool shading = false;
  double ambient = 0.1, diffuse = 0.7, specular = 0.2, shininess = 10.0;
  bool spine = false;
  double spine_width = 2.0;  // pixels
  std::array<double, 3> background{0.0, 0.0, 0.0};
  bool skip_empty = true;  // empty-space skipping (the result does not depend on it)
};

// The view of a frame from the resolved config.
VolumeView make_volume_view(const RenderConfig& render, const Camera& camera, const Box& region,
                            const Box& domain);

// The lattice step ds of the view (world units); not finite or <= 0 for an unusable view.
double volume_step(const VolumeView& view);

// What makes the view unrenderable on `grid`, naming the key at fault: a grid that is not 3D
// minkowski, a camera that is not orthographic or perspective, an image size out of range, an
// empty region, a step that is not finite and > 0, or one too fine for the kernel's float
// lattice (lattice_limit.hpp). Data-independent, so it is checked when the frame is set up.
std::optional<Diagnostic> volume_view_error(const VolumeView& view, const MetricGeometry& grid);

// The opaque spine colour: white when the background's luminance is below 1/2, else black.
std::array<float, 3> spine_colour(const std::array<double, 3>& background);

}  // namespace helio
