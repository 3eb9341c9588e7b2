#pragma once
// Polar axes of a meridional (spherical / Kerr-Schild) slice, drawn in the world plane
// X = r sin(theta), Z = r cos(theta) through the frame's window (slice_view.hpp), with the
// centre moved by the moving view's pan:
//  - the spine: the outer arc r = r_hi and, when r_lo > 0, the inner arc r = r_lo, over
//    [theta_lo, theta_hi], and the radial edges at theta_lo and theta_hi (with mirror, the same
//    reflected to X < 0: the full disk or annulus, with no edge along the symmetry axis, which
//    the data runs across);
//  - R: nice values in [0, r_hi]. On the half disk, along the symmetry axis X = 0 (the data's
//    left edge, up to the aspect widening): ticks at Z = +-R pointing left, labels and the name
//    "r" (reading upwards) in the left margin. On the mirrored disk, whose data lies on both
//    sides of that axis, on a ruler of its own below the disk (under the bottom theta label):
//    ticks at X = +-R from the centre, labels below them, the name "r" at its right end;
//  - the Theta axis along the outer arc: ticks pointing outwards at multiples of pi / d
//    (d a power of two, at most axis_ticks intervals over [theta_lo, theta_hi]), labelled as pi
//    fractions with the Greek letter ("0", "π/4", "π/2", "3π/4", "π"), each label placed
//    radially outside its tick; mirrored ticks on the left half repeat the labels (theta is
//    measured from +Z on both sides); its name "θ" outside the arc between the first two ticks.
#include "proto/display_list.hpp"
#include "sim_side/overlay/axes_style.hpp"
#include "sim_side/overlay/canvas_layout.hpp"
#include "sim_side/geometry/region.hpp"

namespace helio {

struct PolarFrame {
  Window window;                     // the frame's (X, Z) window
  double r_lo = 0, r_hi = 1;         // radial extent of the region
  double theta_lo = 0, theta_hi = 0; // polar extent (radians, within [0, pi])
  bool mirror = true;
  std::array<double, 2> centre{0.0, 0.0};  // (X, Z) of r = 0: the moving view's pan
};

// The half disk (no mirror) keeps its R labels and name in a wider left margin.
AxesMargins polar_axes_margins(const AnnotationStyle& style, bool mirror);

// "0", "π/4", "π/2", "3π/4", "π", "5π/4"...: k pi / d reduced (d a power of two).
std::string pi_fraction_label(int k, int d);

void append_polar_axes(proto::DisplayList& out, const CanvasLayout& layout, const PolarFrame& frame,
                       const AxesSpec& spec);

}  // namespace helio
