// Inverse of the quasi-spherical polar map theta = Theta(eta) in float, mirroring
// quasi_eta() in sim_side/geometry/metric.hpp (the double-precision definition):
//   Theta(eta) = eta + 2 h eta (pi - 2 eta)(pi - eta) / pi^2,   h in [-1/2, 1].
// The polar quarters are solved on Theta written as eta * ((1 + 2h) - 2h u (3 - 2u)),
// u = eta / pi (no cancellation as eta -> 0), the equatorial band on the odd cubic
// (1 - h) d + 4 h d^3 / pi^2 = theta - pi/2 in d = eta - pi/2 (Cardano gives the exact root,
// Newton polishes it). The reductions theta - pi/2 and pi - theta use pi split into a float
// and its remainder, so they stay exact where Theta is flat (h = 1 at the equator).

#define HELIO_PI_HI 3.14159274101257324f       // float(pi)
#define HELIO_PI_LO (-8.74227766e-8f)          // pi - float(pi)
#define HELIO_HALF_PI_HI 1.57079637050628662f  // float(pi / 2)
#define HELIO_HALF_PI_LO (-4.37113883e-8f)     // pi / 2 - float(pi / 2)
#define HELIO_INV_PI 0.318309886f

inline float helio_theta_polar(float eta, float h) {
  float u = eta * HELIO_INV_PI;
  return eta * ((1.0f + 2.0f * h) - 2.0f * h * u * (3.0f - 2.0f * u));
}

inline float helio_dtheta_polar(float eta, float h) {
  float u = eta * HELIO_INV_PI;
  return (1.0f + 2.0f * h) - 12.0f * h * u * (1.0f - u);
}

// eta in [0, pi/2] with Theta(eta) = theta, for theta <= pi/4.
inline float helio_eta_polar(float theta, float h) {
  // Root of the quadratic part (1 + 2h) eta - 6 h eta^2 / pi, in the cancellation-free form.
  float c1 = 1.0f + 2.0f * h, c2 = -6.0f * h * HELIO_INV_PI;
  float disc = sqrt(fmax(0.0f, c1 * c1 + 4.0f * c2 * theta));
  float x = (c1 + disc) > 0.0f ? 2.0f * theta / (c1 + disc) : theta;
  x = clamp(x, 0.0f, HELIO_HALF_PI_HI);
  for (int k = 0; k < 5; ++k) {
    float f = helio_theta_polar(x, h) - theta;
    float df = helio_dtheta_polar(x, h);
    if (df > 0.0f) x = clamp(x - f / df, 0.0f, HELIO_HALF_PI_HI);
  }
  return x;
}

// d = eta - pi/2 with (1 - h) d + 4 h d^3 / pi^2 = s, |s| <= pi/4.
inline float helio_d_equatorial(float s, float h) {
  if (s == 0.0f) return 0.0f;
  float c3 = 4.0f * h * HELIO_INV_PI * HELIO_INV_PI;
  float d = s / (1.0f - h);
  if (h >= 1e-3f) {
    // d^3 + p d + q = 0 with p >= 0: one real root, d = sign(s) |q| / (A^2 + A B + B^2).
    float p = (1.0f - h) / c3, aq = fabs(s) / c3;
    float A = cbrt(0.5f * aq + sqrt(0.25f * aq * aq + p * p * p / 27.0f));
    float B = p / (3.0f * A);
    d = copysign(aq / (A * A + A * B + B * B), s);
  }
  d = clamp(d, -HELIO_HALF_PI_HI, HELIO_HALF_PI_HI);
  for (int k = 0; k < 3; ++k) {
    float f = (1.0f - h) * d + c3 * d * d * d - s;
    float df = (1.0f - h) + 3.0f * c3 * d * d;
    if (df > 0.0f) d = clamp(d - f / df, -HELIO_HALF_PI_HI, HELIO_HALF_PI_HI);
  }
  return d;
}

// eta in [0, pi] (float(pi) at the south pole) for theta, clamped to [0, pi]; NaN -> 0.
inline float helio_quasi_eta(float theta, float h) {
  if (!(theta > 0.0f)) return 0.0f;
  if (theta >= HELIO_PI_HI) return HELIO_PI_HI;
  if (h == 0.0f) return theta;
  if (theta < 0.25f * HELIO_PI_HI) return helio_eta_polar(theta, h);
  if (theta > 0.75f * HELIO_PI_HI) {
    float t = (HELIO_PI_HI - theta) + HELIO_PI_LO;  // pi - theta; the difference is exact
    return (HELIO_PI_HI - helio_eta_polar(t, h)) + HELIO_PI_LO;
  }
  float s = (theta - HELIO_HALF_PI_HI) - HELIO_HALF_PI_LO;  // theta - pi/2
  return HELIO_HALF_PI_HI + (helio_d_equatorial(s, h) + HELIO_HALF_PI_LO);
}
