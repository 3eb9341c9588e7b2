#include "tests/reference/march_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace helio::reference {

void MarchRefPixels::assign(std::size_t pixels) {
  rgba.assign(4 * pixels, 0.0);
  rgb8.assign(3 * pixels, 0);
  ambiguous.assign(pixels, 0);
}

double cell(std::span<const float> values, const std::array<std::int64_t, 3>& n, std::int64_t i, std::int64_t j,
            std::int64_t k) {
  i = std::clamp<std::int64_t>(i, 0, n[0] - 1);
  j = std::clamp<std::int64_t>(j, 0, n[1] - 1);
  k = std::clamp<std::int64_t>(k, 0, n[2] - 1);
  return values[static_cast<std::size_t>(i + n[0] * (j + n[1] * k))];
}

Vec3 code_point(const Box& domain, const std::array<std::int64_t, 3>& cells, const Vec3& p) {
  Vec3 x;
  for (int a = 0; a < 3; ++a) x[a] = (p[a] - domain.lo[a]) / (domain.hi[a] - domain.lo[a]) * cells[a];
  return x;
}

bool trilinear(std::span<const float> values, const std::array<std::int64_t, 3>& cells, const Vec3& x, double& v) {
  std::array<std::int64_t, 3> i0{};
  std::array<double, 3> f{};
  for (int a = 0; a < 3; ++a) {
    const double g = x[a] - 0.5;  // cell centres sit at half-integers
    const double fl = std::floor(g);
    i0[a] = static_cast<std::int64_t>(fl);
    f[a] = g - fl;
  }
  double acc = 0.0;
  bool finite = true;
  for (int c = 0; c < 8; ++c) {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    const double val = cell(values, cells, i0[0] + dx, i0[1] + dy, i0[2] + dz);
    finite = finite && std::isfinite(val);
    const double w = (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]);
    acc += w * val;
  }
  v = acc;
  return finite;
}

bool clip(const RefRay& r, const Box& b, double& t0, double& t1) {
  t0 = 0.0;
  t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (r.d[a] == 0.0) {
      if (r.o[a] < b.lo[a] || r.o[a] >= b.hi[a]) return false;
      continue;
    }
    const double u = (b.lo[a] - r.o[a]) / r.d[a], v = (b.hi[a] - r.o[a]) / r.d[a];
    t0 = std::max(t0, std::min(u, v));
    t1 = std::min(t1, std::max(u, v));
  }
  return t1 > t0;
}

std::int64_t first_lattice_index(double t0, double ds) {
  auto k = static_cast<std::int64_t>(std::ceil(t0 / ds));
  while (k > 0 && static_cast<double>(k - 1) * ds >= t0) --k;
  while (static_cast<double>(k) * ds < t0) ++k;
  return k;
}

double opacity_exponent(const MarchRefScene& sc, double ds) { return ds / (norm(sc.domain.hi - sc.domain.lo) / 400.0); }

double add_sample(const MarchRefScene& sc, const ValueNormalization& norm, double r_step, double v, double (&C)[3],
                  double& A, double facing) {
  const double tn = normalize(norm, v);
  const Rgb c = evaluate(*sc.colormap, tn);
  const double a = corrected_alpha(ramp_alpha(sc.ramp, tn), r_step);
  const double w = (1.0 - A) * a;
  double rgb[3] = {c.r, c.g, c.b};
  if (facing >= 0.0)
    for (double& x : rgb)
      x = std::min(1.0, x * (sc.ambient + sc.diffuse * facing) + sc.specular * std::pow(facing, sc.shininess));
  C[0] += w * rgb[0];
  C[1] += w * rgb[1];
  C[2] += w * rgb[2];
  A += w;
  return w;
}

double add_segment(const MarchRefScene& sc, double tf, double tb, double L, double (&C)[3], double& A) {
  if (tf < 0.0 || tb < 0.0 || !(L > 0.0)) return 0.0;
  const int parts = 1 + static_cast<int>(std::ceil(2048.0 * std::abs(tb - tf)));
  const double r_part = opacity_exponent(sc, L / parts);
  const double a0 = A;
  for (int m = 0; m < parts; ++m) {
    const double t = tf + (tb - tf) * ((m + 0.5) / parts);
    const Rgb c = evaluate(*sc.colormap, t);
    const double w = (1.0 - A) * corrected_alpha(ramp_alpha(sc.ramp, t), r_part);
    C[0] += w * c.r;
    C[1] += w * c.g;
    C[2] += w * c.b;
    A += w;
  }
  return A - a0;
}

bool march_segments(const MarchRefScene& sc, double ds, double t0, double stop,
                    const std::function<double(double)>& position, double (&C)[3], double& A, std::int64_t& taken,
                    std::uint8_t& flags, std::uint8_t tie_flag) {
  double t_front = t0, x_front = position(t0);
  for (std::int64_t k = first_lattice_index(t0, ds);; ++k) {
    const double t_lattice = static_cast<double>(k) * ds;
    const double t_back = std::min(t_lattice, stop);
    const double x_back = position(t_back);
    ++taken;
    // (Only where stopping a segment sooner loses light: not at early_term_alpha = 1.)
    if (sc.early_term_alpha < 1.0 - 1e-3 && A < sc.early_term_alpha && sc.early_term_alpha - A < 1e-5)
      flags |= tie_flag;
    const double w = add_segment(sc, x_front, x_back, t_back - t_front, C, A);
    if (w > 0.0 && A >= sc.early_term_alpha) {
      if (A - sc.early_term_alpha < 1e-5) flags |= tie_flag;
      return true;
    }
    if (!(t_lattice < stop)) return false;
    t_front = t_back;
    x_front = x_back;
  }
}

std::uint8_t to8(double v) {
  if (!(v > 0.0)) return 0;
  if (v >= 1.0) return 255;
  return static_cast<std::uint8_t>(std::floor(v * 255.0 + 0.5));
}

void store_pixel(MarchRefPixels& img, std::size_t p, const double (&C)[3], double A,
                 const std::array<double, 3>& background, std::uint8_t flags) {
  for (int c = 0; c < 3; ++c) {
    img.rgba[4 * p + c] = C[c];
    img.rgb8[3 * p + c] = to8(C[c] + (1.0 - A) * background[static_cast<std::size_t>(c)]);
  }
  img.rgba[4 * p + 3] = A;
  img.ambiguous[p] = flags;
}

int row_workers() { return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 2u)); }

void for_each_row(int rows, int workers, const std::function<void(int, int)>& row) {
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w)
    pool.emplace_back([&, w] {
      for (int j = w; j < rows; j += workers) row(w, j);
    });
  for (auto& th : pool) th.join();
}

}  // namespace helio::reference
