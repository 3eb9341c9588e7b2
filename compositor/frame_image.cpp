#include "compositor/frame_image.hpp"

#include <charconv>
#include <cstring>

#include "compositor/finalize.hpp"
#include "compositor/overlay_raster.hpp"

namespace helio {
namespace {

// Shortest text that reads back to the same double ("2000", "0.1", "1e-30").
std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

RgbImage compose_frame(const FloatTile& composite, const proto::SessionBegin& s,
                       const proto::DisplayList* overlay, Font& font, std::string* overlay_error) {
  const std::array<float, 3> bg{s.background.r, s.background.g, s.background.b};
  const RgbImage region = apply_background(composite, s.region_width, s.region_height, bg);
  RgbImage canvas;
  if (s.canvas_width == s.region_width && s.canvas_height == s.region_height) {
    canvas = region;
  } else {
    canvas = RgbImage(static_cast<int>(s.canvas_width), static_cast<int>(s.canvas_height), bg[0], bg[1], bg[2]);
    const std::size_t row = 3 * std::size_t{s.region_width};
    for (std::uint32_t y = 0; y < s.region_height; ++y)
      std::memcpy(canvas.pixel(static_cast<int>(s.region_x), static_cast<int>(s.region_y + y)),
                  region.rgb.data() + row * y, row * sizeof(float));
  }
  if (overlay) {
    std::string err = draw_display_list(canvas, *overlay, font);
    if (overlay_error) *overlay_error = std::move(err);
  }
  return canvas;
}

std::string rank_list(const std::vector<std::uint32_t>& ranks) {
  constexpr int kMaxEntries = 64;
  std::string out;
  int entries = 0;
  for (std::size_t i = 0; i < ranks.size();) {
    std::size_t j = i;
    while (j + 1 < ranks.size() && ranks[j + 1] == ranks[j] + 1) ++j;
    if (entries == kMaxEntries) {
      out.append(", ... (").append(std::to_string(ranks.size())).append(" ranks)");
      break;
    }
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on `"literal" + std::string`.
    if (entries) out.append(", ");
    out.append(std::to_string(ranks[i]));
    if (j > i) out.append("-").append(std::to_string(ranks[j]));
    ++entries;
    i = j + 1;
  }
  return out;
}

std::string incomplete_note(const std::vector<std::uint32_t>& missing_ranks, bool missing_overlay) {
  std::string note;
  if (!missing_ranks.empty()) note = "missing sim ranks: " + rank_list(missing_ranks);
  if (missing_overlay) note += note.empty() ? "missing overlay" : "; missing overlay";
  return note;
}

std::vector<PngText> frame_text(const proto::SessionBegin& session, std::uint32_t scene,
                                std::uint64_t cycle, double sim_time,
                                const std::vector<std::uint32_t>& missing_ranks, bool missing_overlay,
                                const proto::FrameOverlay* overlay) {
  std::vector<PngText> text;
  text.push_back({"time", shortest(sim_time)});
  text.push_back({"cycle", std::to_string(cycle)});
  if (scene < session.scenes.size()) {
    const proto::SceneInfo& sc = session.scenes[scene];
    text.push_back({"scene", std::to_string(scene)});  // its place in [[render.scene]]: render.py orders panels by it
    text.push_back({"field", sc.field});
    text.push_back({"min", shortest(overlay ? overlay->range_min : sc.min)});
    text.push_back({"max", shortest(overlay ? overlay->range_max : sc.max)});
    text.push_back({"log", sc.log ? "true" : "false"});
    text.push_back({"colormap", sc.colormap});
    if (!sc.label.empty()) text.push_back({"label", sc.label});
  }
  if (!session.simulation_name.empty()) text.push_back({"simulation", session.simulation_name});
  text.push_back({"Software", "heliograph helio-compositor"});
  if (std::string note = incomplete_note(missing_ranks, missing_overlay); !note.empty())
    text.push_back({"incomplete", note});
  return text;
}

}  // namespace helio
