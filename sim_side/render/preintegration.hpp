#pragma once
// Pre-integrated transfer function (Engel, Kraus and Ertl 2001): instead of one LUT lookup per
// lattice sample, the march composites each ray segment between two samples as a whole, with
// the value taken to run linearly from its front to its back. A table over (front, back)
// holds what such a segment of one full step ds gives, so a feature of the transfer function
// narrower than a step is integrated rather than stepped over (a point-sampled march aliases
// it: the error of a steep ramp on a dense field). The rules both the kernel (kernels/
// preintegrate.cl) and the tests' double reference follow:
//   - opacity is an extinction: where the LUT (linear between entries, as for point samples)
//     gives alpha at the reference step ds0, a length L absorbs 1 - (1 - alpha)^(L / ds0);
//   - a segment of length L from LUT position x_f to x_b (LUT index units) is cut at the LUT
//     entries it crosses into pieces, each as long as its share of |x_b - x_f|. Along a piece
//     alpha is linear, so its transmittance is exact in closed form: exp(r mean ln(1 - alpha))
//     with r = piece length / ds0 (preintegration_mean_log_transmittance); its colour is the
//     mean of its ends. The pieces are composited front to back: premultiplied colour, alpha;
//   - a full step uses the table below, bilinear between its nodes; a step cut by a block
//     face or the end of the region is integrated by the kernel by the same rule at its own
//     length, from the field's value at the face (the same float in both blocks): the two
//     parts add up to the whole step but for what the linear model misses inside it.
#include <span>
#include <vector>

#include "sim_side/render/transfer_function.hpp"

namespace helio {

// The table holds n^2 entries for a LUT of n; above this many entries the LUT is resampled.
constexpr int k_max_preintegrated_entries = 256;

struct PreintegratedTf {
  int n = 0;                 // LUT entries, = table nodes per axis
  std::vector<Rgba> lut;     // the LUT it was made from (straight colour, alpha at ds0)
  // Per LUT interval (n - 1): the mean of ln(1 - alpha) over it, -inf where opaque throughout;
  // the kernel's cut segments take their whole-interval pieces from it.
  std::vector<float> interval_log;
  // Per (front, back) node pair, front fastest: premultiplied r, g, b and alpha of one step.
  std::vector<float> table;
  double ds_over_ds0 = 0.0;
};

// The LUT a pre-integrated march uses: `reference_lut` itself, or resampled (lookup at each
// node) to k_max_preintegrated_entries when it is longer.
std::vector<Rgba> preintegration_lut(std::span<const Rgba> reference_lut);

// The table for steps of ds = ds_over_ds0 * ds0, from
// preintegration_lut(reference_lut). ds_over_ds0 <= 0 gives an all-transparent table.
PreintegratedTf build_preintegrated_tf(std::span<const Rgba> reference_lut, double ds_over_ds0);

// What a segment composites: premultiplied colour and alpha.
struct SegmentRgba {
  double r = 0, g = 0, b = 0, a = 0;
};

// The mean of ln(1 - alpha) over a piece along which alpha runs linearly from a0 to a1 (in
// [0, 1]; -inf when opaque throughout). The kernel has the same function in float.
double preintegration_mean_log_transmittance(double a0, double a1);

// One segment by the rule above, in double: x_f, x_b in LUT index units [0, n - 1], r = L / ds0.
// The table's entries are these at the nodes (computed faster, to rounding); the kernel's cut
// steps do the same in float.
SegmentRgba integrate_segment(std::span<const Rgba> lut, double x_front, double x_back, double r);

}  // namespace helio
