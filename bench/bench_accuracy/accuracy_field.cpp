#include "bench/bench_accuracy/accuracy_field.hpp"

#include <algorithm>
#include <numbers>
#include <cmath>
#include <random>
#include <thread>

namespace helio::bench {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// Fills values[] from f(u, v, w) at cell centres (u, v, w in [0, 1]), one z range per thread.
void fill(AnalyticField& g, const std::function<double(double, double, double)>& f) {
  const auto& n = g.cells;
  g.values.assign(static_cast<std::size_t>(n[0] * n[1] * n[2]), 0.0f);
  const int threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 2u));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (std::int64_t k = t; k < n[2]; k += threads)
        for (std::int64_t j = 0; j < n[1]; ++j)
          for (std::int64_t i = 0; i < n[0]; ++i)
            g.values[static_cast<std::size_t>(i + n[0] * (j + n[1] * k))] = static_cast<float>(
                f((i + 0.5) / n[0], (j + 0.5) / n[1], (k + 0.5) / n[2]));
    });
  for (auto& th : pool) th.join();
}

double blob(double u, double v, double w, double cx, double cy, double cz, double r) {
  const double du = u - cx, dv = v - cy, dw = w - cz;
  return std::exp(-(du * du + dv * dv + dw * dw) / (r * r));
}

}  // namespace

AnalyticField structured_field(std::int64_t n) {
  AnalyticField g;
  g.name = "structured" + std::to_string(n);
  g.cells = {n, n, n};
  g.world = {{-1, -1, -1}, {1, 1, 1}};
  fill(g, [](double u, double v, double w) {
    const double blobs = blob(u, v, w, 0.35, 0.4, 0.5, 0.15) + 0.8 * blob(u, v, w, 0.65, 0.6, 0.42, 0.11) +
                         0.6 * blob(u, v, w, 0.5, 0.72, 0.7, 0.08);
    const double du = u - 0.5, dv = v - 0.5, dw = w - 0.5;
    const double r = std::sqrt(du * du + dv * dv + dw * dw);
    const double shell = 0.5 * std::exp(-((r - 0.36) / 0.02) * ((r - 0.36) / 0.02));
    const double ripple = 1.0 + 0.2 * std::sin(kTwoPi * 12 * u) * std::sin(kTwoPi * 10 * v + 1.0) *
                                    std::sin(kTwoPi * 11 * w + 2.0);
    return (blobs + shell) * ripple;
  });
  return g;
}

AnalyticField turbulent_field(std::int64_t n) {
  AnalyticField g;
  g.name = "turbulent" + std::to_string(n);
  g.cells = {n, n, n};
  g.world = {{-1, -1, -1}, {1, 1, 1}};
  struct Mode {
    double kx, ky, kz, amp, phase;
  };
  std::vector<Mode> modes;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> wave(-8, 8);
  std::uniform_real_distribution<double> phase(0.0, kTwoPi);
  double norm2 = 0;
  while (modes.size() < 48) {
    const int a = wave(rng), b = wave(rng), c = wave(rng);
    const double k = std::sqrt(static_cast<double>(a * a + b * b + c * c));
    if (k < 1.0) continue;
    const double amp = std::pow(k, -11.0 / 6.0);
    modes.push_back({kTwoPi * a, kTwoPi * b, kTwoPi * c, amp, phase(rng)});
    norm2 += 0.5 * amp * amp;
  }
  const double scale = 0.18 / std::sqrt(norm2);  // rms 0.18 about 0.5
  fill(g, [&](double u, double v, double w) {
    double s = 0.5;
    for (const Mode& m : modes) s += scale * m.amp * std::cos(m.kx * u + m.ky * v + m.kz * w + m.phase);
    return s;
  });
  return g;
}

AnalyticField extruded_pattern(std::int64_t n) {
  AnalyticField g;
  g.name = "extruded" + std::to_string(n);
  g.cells = {n, n, 1};
  g.world = {{-1, -1, -1}, {1, 1, 1}};
  fill(g, [](double u, double v, double) {
    // Values from about 0.15 to 1: every ray has some opacity, the ramp is crossed smoothly.
    return 0.575 + 0.3 * std::sin(kTwoPi * 2 * u + 0.4) * std::cos(kTwoPi * 1.5 * v) + 0.125 * std::cos(kTwoPi * 5 * (u + v));
  });
  return g;
}

ScalarBlock block_of(const AnalyticField& field, const CellBox& box, std::int64_t cells_z) {
  ScalarBlock b(box, 3);
  const auto e = b.extent();
  const bool extruded = field.cells[2] == 1;
  for (std::int64_t k = 0; k < e[2]; ++k) {
    const std::int64_t gk = extruded ? 0 : std::clamp<std::int64_t>(box.lo[2] + k - 1, 0, cells_z - 1);
    for (std::int64_t j = 0; j < e[1]; ++j) {
      const std::int64_t gj = std::clamp<std::int64_t>(box.lo[1] + j - 1, 0, field.cells[1] - 1);
      for (std::int64_t i = 0; i < e[0]; ++i) {
        const std::int64_t gi = std::clamp<std::int64_t>(box.lo[0] + i - 1, 0, field.cells[0] - 1);
        b.data[static_cast<std::size_t>(i + e[0] * (j + e[1] * k))] = field.at(gi, gj, gk);
      }
    }
  }
  return b;
}

std::vector<CellBox> z_slabs(std::int64_t cells_x, std::int64_t cells_y, std::int64_t cells_z, int n_slabs) {
  std::vector<CellBox> boxes;
  for (int s = 0; s < n_slabs; ++s) {
    const std::int64_t z0 = cells_z * s / n_slabs, z1 = cells_z * (s + 1) / n_slabs;
    boxes.push_back(CellBox{{0, 0, z0}, {cells_x, cells_y, z1 - z0}});
  }
  return boxes;
}

}  // namespace helio::bench
