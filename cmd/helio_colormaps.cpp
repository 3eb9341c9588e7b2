// helio-colormaps: a chart of every built-in colormap with its name, for a person to look at
// (and the quickest check that colormaps, text and PNG output all work on a machine).
#include <cstdio>
#include <string>

#include "compositor/font.hpp"
#include "compositor/image.hpp"
#include "compositor/overlay_raster.hpp"
#include "compositor/png_writer.hpp"
#include "sim_side/color/colormap.hpp"

int main(int argc, char** argv) {
  if (argc > 2 || (argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help"))) {
    std::fprintf(stderr, "usage: helio-colormaps [OUT.png]   (default: colormaps.png)\n");
    return 2;
  }
  const std::string out = argc == 2 ? argv[1] : "colormaps.png";
  const auto maps = helio::builtin_colormaps();
  constexpr int kRow = 44, kPad = 10, kLabel = 170, kBar = 720;
  const int width = kLabel + kBar + 2 * kPad;
  const int height = static_cast<int>(maps.size()) * kRow + kPad;

  helio::proto::DisplayList list;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const float y0 = kPad + static_cast<float>(m) * kRow;
    helio::proto::Gradient g;
    g.x0 = kPad + kLabel;
    g.x1 = g.x0 + kBar;
    g.y0 = y0;
    g.y1 = y0 + kRow - kPad;
    g.vertical = false;
    for (int i = 0; i < kBar; ++i) {
      const auto c = helio::evaluate(maps[m], (i + 0.5) / kBar);
      g.colors.push_back({c.r, c.g, c.b, 1.0f});
    }
    list.items.emplace_back(std::move(g));
    helio::proto::Text t;
    t.utf8 = std::string(maps[m].cmasher ? "cmr." : "") + std::string(maps[m].name);
    t.x = kPad + kLabel - 12;
    t.y = y0 + (kRow - kPad) / 2.0f;
    t.size_px = 17;
    t.anchor = helio::proto::Anchor::right;
    t.color = {0.1f, 0.1f, 0.1f, 1.0f};
    list.items.emplace_back(std::move(t));
  }
  helio::Font font;
  if (!font.ok()) {
    std::fprintf(stderr, "helio-colormaps: %s\n", font.error().c_str());
    return 1;
  }
  helio::RgbImage frame(width, height, 1.0f, 1.0f, 1.0f);
  if (const std::string err = helio::draw_display_list(frame, list, font); !err.empty()) {
    std::fprintf(stderr, "helio-colormaps: %s\n", err.c_str());
    return 1;
  }
  const auto r = helio::write_png(out, frame, {{"Software", "heliograph helio-colormaps"}});
  if (!r.ok()) {
    std::fprintf(stderr, "helio-colormaps: %s\n", r.error.c_str());
    return 1;
  }
  std::printf("helio-colormaps: wrote %zu maps to %s\n", maps.size(), out.c_str());
  return 0;
}
