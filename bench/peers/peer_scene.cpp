#include "bench/peers/peer_scene.hpp"

#include <cmath>
#include <numbers>
#include <cstdio>
#include <memory>

#include "sim_side/render/transfer_function.hpp"

namespace helio::bench {

double PeerScene::diagonal() const {
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                   (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

double PeerScene::ds0() const { return reference_step(diagonal()); }

std::vector<float> peer_field(const PeerScene& s) {
  const std::int64_t n = s.cells;
  std::vector<float> v(static_cast<std::size_t>(n * n * n));
  auto centre = [&](int a, std::int64_t i) { return s.lo[a] + (i + 0.5) * (s.hi[a] - s.lo[a]) / n; };
  for (std::int64_t k = 0; k < n; ++k)
    for (std::int64_t j = 0; j < n; ++j)
      for (std::int64_t i = 0; i < n; ++i) {
        double f = s.constant_value;
        if (s.kind == PeerFieldKind::blobs) {
          const double x = centre(0, i), y = centre(1, j), z = centre(2, k);
          auto d2 = [&](double cx, double cy, double cz) {
            return (x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz);
          };
          const double r1 = std::sqrt(d2(-0.3, -0.2, 0.0));
          const double blobs = 0.95 * std::exp(-r1 * r1 / (0.28 * 0.28)) + 0.85 * std::exp(-d2(0.3, 0.2, -0.2) / 0.04) +
                               0.7 * std::exp(-d2(0.0, 0.4, 0.4) / (0.16 * 0.16));
          // A shell about 3 cells thick around the first blob: structure at the grid scale, as a
          // simulation's current sheets have, which the sampling has to resolve.
          const double u = (r1 - 0.5) / 0.012;
          const double shell = 0.6 * std::exp(-u * u);
          const double ripple = 0.85 + 0.15 * std::cos(8.0 * std::numbers::pi * x) * std::cos(6.0 * std::numbers::pi * y);
          f = blobs * ripple + shell;
        }
        v[static_cast<std::size_t>(i + n * (j + n * k))] = static_cast<float>(f);
      }
  return v;
}

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

void triple(std::FILE* f, const char* key, const std::array<double, 3>& v, bool comma = true) {
  std::fprintf(f, "  \"%s\": [%.17g, %.17g, %.17g]%s\n", key, v[0], v[1], v[2], comma ? "," : "");
}

}  // namespace

bool write_scene_json(const PeerScene& s, const Colormap& map, const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "w"));
  if (!f) {
    std::fprintf(stderr, "bench-peers: cannot write %s\n", path.c_str());
    return false;
  }
  std::FILE* o = f.get();
  std::fprintf(o, "{\n  \"field\": \"%s\",\n  \"cells\": %lld,\n  \"width\": %d,\n  \"height\": %d,\n",
               s.kind == PeerFieldKind::blobs ? "blobs" : "constant", static_cast<long long>(s.cells), s.image, s.image);
  triple(o, "lo", s.lo);
  triple(o, "hi", s.hi);
  triple(o, "eye", s.eye);
  triple(o, "look_at", s.look_at);
  triple(o, "up", s.up);
  std::fprintf(o, "  \"ortho_height\": %.17g,\n  \"ds0\": %.17g,\n  \"min\": %.17g,\n  \"max\": %.17g,\n", s.ortho_height,
               s.ds0(), s.min, s.max);
  triple(o, "background", s.background);
  std::fprintf(o, "  \"colormap_name\": \"%s\",\n  \"colormap\": [", s.colormap.c_str());
  for (std::size_t i = 0; i < map.entries.size(); ++i)
    std::fprintf(o, "%s[%.9g, %.9g, %.9g]", i ? ", " : "", map.entries[i].r, map.entries[i].g, map.entries[i].b);
  std::fprintf(o, "],\n  \"ramp\": [");
  for (std::size_t i = 0; i < s.ramp.size(); ++i)
    std::fprintf(o, "%s[%.17g, %.17g]", i ? ", " : "", s.ramp[i].position, s.ramp[i].alpha);
  std::fprintf(o, "]");
  if (s.kind == PeerFieldKind::constant) {
    const std::array<double, 3> px = constant_field_pixel(s, map);
    std::fprintf(o, ",\n  \"constant_pixel\": [%.17g, %.17g, %.17g]", px[0], px[1], px[2]);
  }
  std::fprintf(o, "\n}\n");
  if (std::ferror(o)) {
    std::fprintf(stderr, "bench-peers: error writing %s\n", path.c_str());
    return false;
  }
  return true;
}

std::array<double, 3> constant_field_pixel(const PeerScene& s, const Colormap& map) {
  const double t = normalize_value(s.constant_value, s.min, s.max, false);
  const Rgb c = evaluate(map, t);
  const double a = ramp_alpha(s.ramp, t);
  const double T = std::pow(1.0 - a, (s.hi[2] - s.lo[2]) / s.ds0());
  return {c.r * (1 - T) + T * s.background[0], c.g * (1 - T) + T * s.background[1], c.b * (1 - T) + T * s.background[2]};
}

}  // namespace helio::bench
