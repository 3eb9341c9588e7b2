#pragma once
// What the double-precision march references (volume_reference, dome_reference and, for its
// sampling and clipping, tube_reference) have in common: the scene fields of a march, the
// clamped cell lookup and trilinear sample of the global array, the ray/box clip, the exact
// first lattice index, one sample composited front to back, and the 8-bit store over the
// background. One copy, so the references cannot drift apart in these rules.
#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "sim_side/config/config.hpp"
#include "sim_side/geometry/box.hpp"
#include "sim_side/geometry/vec3.hpp"
#include "sim_side/color/colormap.hpp"
#include "sim_side/render/transfer_function.hpp"

namespace helio::reference {

// The scene of a march over the global field; each reference adds its own fields.
struct MarchRefScene {
  std::span<const float> values;           // the global field, cell-centred, x1 fastest
  std::array<std::int64_t, 3> cells{1, 1, 1};
  Box domain;                              // world box of the grid
  Box region;                              // render region (inside the domain)
  int samples = 400;
  double step_size = 0.0;
  double early_term_alpha = 0.99;
  const Colormap* colormap = nullptr;
  std::vector<AlphaPoint> ramp;
  double min = 0.0, max = 1.0;
  bool log = false;
  std::array<double, 3> background{0, 0, 0};
  bool preintegrate = false;  // segments between the lattice points (march_segments)
  // Headlight shading (kernels/shade.cl's contract): the volume reference lights each sample.
  bool shading = false;
  double ambient = 0.1, diffuse = 0.7, specular = 0.2, shininess = 10.0;
};

// A march's image before and after the background; each reference adds its own per-pixel data.
struct MarchRefPixels {
  std::vector<double> rgba;             // premultiplied, before the background; 4 per pixel
  std::vector<std::uint8_t> rgb8;       // over the background, rounded to 8 bits; 3 per pixel
  std::vector<std::uint8_t> ambiguous;  // the reference's tie flags per pixel
  void assign(std::size_t pixels);      // zeroed, for `pixels` pixels
};

struct RefRay {
  Vec3 o, d;  // d unit
};

// The cell (i, j, k) of the global array, indices clamped at the boundary as the halo fill does.
double cell(std::span<const float> values, const std::array<std::int64_t, 3>& cells, std::int64_t i,
            std::int64_t j, std::int64_t k);

// A world point in code coordinates (cell units) of the grid on `domain`.
Vec3 code_point(const Box& domain, const std::array<std::int64_t, 3>& cells, const Vec3& p);

// Trilinear between cell centres at code point x. v is the weighted sum; false when a corner
// is not finite (the marches then skip the sample).
bool trilinear(std::span<const float> values, const std::array<std::int64_t, 3>& cells, const Vec3& x, double& v);

// Entry and exit of the ray in the closed box, t >= 0; false when it misses.
bool clip(const RefRay& r, const Box& b, double& t0, double& t1);

// The least k with k * ds >= t0, found exactly (ceil of the quotient may be off by one).
std::int64_t first_lattice_index(double t0, double ds);

// Opacity is relative to ds0 = domain diagonal / 400: the exponent for a step ds.
double opacity_exponent(const MarchRefScene& sc, double ds);

// Composites the sample value v front to back into (C, A) with the exact transfer function
// (colormap evaluate, ramp_alpha, corrected_alpha; no LUT). Returns the weight it added.
// `facing` >= 0: the colour lit by the scene's shading terms with c = facing,
// min(1, rgb (ambient + diffuse c) + specular c^shininess).
double add_sample(const MarchRefScene& sc, const ValueNormalization& norm, double r_step, double v, double (&C)[3],
                  double& A, double facing = -1.0);

// Pre-integrated: the segment of length L along which the normalized value runs linearly from
// tf to tb, integrated from the exact transfer function (extinction ln(1 - alpha) per ds0, a
// midpoint rule of at most 1/2048 of the value range per part: converged far below an LSB),
// composited into (C, A). A negative end (a non-finite value) gives nothing. The alpha added.
double add_segment(const MarchRefScene& sc, double tf, double tb, double L, double (&C)[3], double& A);

// The pre-integrated march of [t0, stop): segments between the lattice points t_k = k ds,
// the first and last cut at t0 and stop; position(t) is the normalized value at t, or -1
// where it is not finite. Counts the segments in `taken`; sets `tie_flag` where a float
// march may stop a segment sooner (alpha within rounding below early_term_alpha). Returns
// true when it ended early.
bool march_segments(const MarchRefScene& sc, double ds, double t0, double stop,
                    const std::function<double(double)>& position, double (&C)[3], double& A, std::int64_t& taken,
                    std::uint8_t& flags, std::uint8_t tie_flag);

// [0, 1] to 8 bits, rounded; below 0 (or NaN) is 0, 1 and above is 255.
std::uint8_t to8(double v);

// Pixel p: the premultiplied colour and its 8-bit value over the background, and its flags.
void store_pixel(MarchRefPixels& img, std::size_t p, const double (&C)[3], double A,
                 const std::array<double, 3>& background, std::uint8_t flags);

// row(worker, j) for every image row j, rows dealt round-robin to `workers` threads.
int row_workers();  // threads to use: the CI machine has 2 cores
void for_each_row(int rows, int workers, const std::function<void(int, int)>& row);

}  // namespace helio::reference
