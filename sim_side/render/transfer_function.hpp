#pragma once
// One scene's transfer function, tabulated: a value is normalized to t in [0, 1], and a LUT of
// n_lut entries (entry k at t = k / (n_lut - 1)) gives its straight (not premultiplied) colour
// from the colormap and its alpha from the scene's piecewise-linear opacity ramp.
//
// What a kernel does per sample, and what the CPU reference renderers do with the functions
// below (both must agree, so this is the definition):
//   1. t = normalize(n, v): t = (f(v) - n.offset) * n.scale with f = identity, or log10 when
//      n.log (v <= 0 counts as below min); then t is clamped to [0, 1] with NaN -> 0.
//   2. colour = lookup(lut, t): x = t * (n_lut - 1), i = min(floor(x), n_lut - 2), f = x - i,
//      every channel (r, g, b, a) = lut[i] + (lut[i + 1] - lut[i]) * f, in straight colour.
//   3. The sample is premultiplied (r * a, g * a, b * a, a) and composited front to back.
// The volume LUT already holds the opacity corrected for the frame's step ds, so no sample
// needs a pow (see ARCHITECTURE.md, "Cost of the correction").
#include <span>
#include <vector>

#include "sim_side/color/colormap.hpp"
#include "sim_side/config/config.hpp"

namespace helio {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 0;  // straight colour and alpha
  bool operator==(const Rgba&) const = default;
};

// The value -> t map in the form kernels take as two numbers: t = (f(v) - offset) * scale.
struct ValueNormalization {
  bool log = false;
  double offset = 0.0;  // f(min)
  double scale = 1.0;   // 1 / (f(max) - f(min)); 0 when that range is empty or not finite
};

// Linear: t = (v - min) / (max - min). Log: t = (log10 v - log10 min) / (log10 max - log10 min).
// A range that is empty or not finite (max <= min, or log with min <= 0; config validation
// rejects those) gives scale 0: every value then maps to t = 0 rather than to NaN.
ValueNormalization make_normalization(double min, double max, bool log);

// t in [0, 1], never NaN. NaN, -inf and (with log) v <= 0 map to 0; +inf maps to 1.
double normalize(const ValueNormalization& n, double v);
double normalize_value(double v, double min, double max, bool log);

// Opacity of the ramp at t: linear between neighbouring points; before the first point its
// alpha, after the last the last alpha. Points share a position to make a step; at the step
// itself the later point wins. Empty ramp: 1 (opaque). NaN t reads as 0; result in [0, 1].
double ramp_alpha(std::span<const AlphaPoint> ramp, double t);

// Ramp alphas are the opacity of one reference step ds0 = (global box diagonal) / 400.
constexpr double k_reference_steps_per_diagonal = 400.0;
double reference_step(double global_box_diagonal);

// Opacity of a step of ds = ds_over_ds0 * ds0: 1 - (1 - alpha)^(ds/ds0), so that n steps of
// ds0/n absorb exactly what one step of ds0 does. alpha is clamped to [0, 1] (NaN -> 0);
// ds_over_ds0 <= 0 or NaN means no step (0); alpha = 1 stays 1 for any positive step.
double corrected_alpha(double alpha, double ds_over_ds0);

// The scene's LUT at the reference step (alpha straight from the ramp). n_lut below 2 is
// taken as 2 (config validation requires n_lut > 1).
std::vector<Rgba> build_lut(const Colormap& map, std::span<const AlphaPoint> ramp, int n_lut);

// The same LUT with its alphas corrected for a step ds (one pow per entry).
std::vector<Rgba> correct_opacity(std::vector<Rgba> lut, double ds_over_ds0);

// What a volume frame uploads: build_lut followed by correct_opacity.
std::vector<Rgba> build_volume_lut(const Colormap& map, std::span<const AlphaPoint> ramp,
                                   int n_lut, double ds_over_ds0);

// 2D slices draw one opaque sample per pixel: the colormap with alpha 1, no ramp.
std::vector<Rgba> build_slice_lut(const Colormap& map, int n_lut);

// Step 2 above: the LUT at t (clamped, NaN -> 0). Empty LUT: transparent black.
Rgba lookup(std::span<const Rgba> lut, double t);

// Steps 1 and 2 together.
Rgba lookup_value(std::span<const Rgba> lut, const ValueNormalization& n, double v);

}  // namespace helio
