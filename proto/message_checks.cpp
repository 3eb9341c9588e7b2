#include "proto/message_checks.hpp"

#include <cmath>
#include <string>

namespace helio::proto {
namespace {

DecodeError err(DecodeErrorKind kind, std::string message) { return {kind, std::move(message)}; }

std::optional<DecodeError> check_string(std::string_view s, const std::string& what,
                                        bool file_name_part) {
  if (s.size() > kMaxStringBytes)
    return err(DecodeErrorKind::limit_exceeded, what + " is " + std::to_string(s.size()) +
                                                    " bytes, more than " +
                                                    std::to_string(kMaxStringBytes));
  if (!valid_utf8(s)) return err(DecodeErrorKind::bad_string, what + " is not valid UTF-8");
  if (s.find('\0') != std::string_view::npos)
    return err(DecodeErrorKind::bad_string, what + " contains a NUL byte");
  if (file_name_part && s.find_first_of("/\\") != std::string_view::npos)
    return err(DecodeErrorKind::bad_string, what + " \"" + std::string(s) +
                                                "\" contains a path separator");
  return std::nullopt;
}

std::optional<DecodeError> check_unit_color(float r, float g, float b, const std::string& what) {
  for (float v : {r, g, b}) {
    if (!std::isfinite(v)) return err(DecodeErrorKind::not_finite, what + " is not finite");
    if (v < 0.0f || v > 1.0f) return err(DecodeErrorKind::bad_value, what + " is outside [0, 1]");
  }
  return std::nullopt;
}

std::optional<DecodeError> check_side(std::uint32_t v, const std::string& what) {
  if (v == 0 || v > kMaxCanvasSide)
    return err(DecodeErrorKind::bad_canvas, what + " " + std::to_string(v) + " is not within 1.." +
                                                std::to_string(kMaxCanvasSide));
  return std::nullopt;
}

std::optional<DecodeError> check_scene(const SceneInfo& s, std::size_t i) {
  const std::string at = "session begin: scene " + std::to_string(i) + " ";
  if (auto e = check_string(s.prefix, at + "prefix", true)) return e;
  if (auto e = check_string(s.label, at + "label", false)) return e;
  if (auto e = check_string(s.field, at + "field", false)) return e;
  if (auto e = check_string(s.colormap, at + "colormap", false)) return e;
  if (!std::isfinite(s.min) || !std::isfinite(s.max))
    return err(DecodeErrorKind::not_finite, at + "min/max is not finite");
  return std::nullopt;
}

}  // namespace

std::optional<DecodeError> check_message(const SessionBegin& m) {
  const std::string at = "session begin: ";
  if (m.sim_ranks == 0 || m.sim_ranks > kMaxSimRanks)
    return err(DecodeErrorKind::bad_value, at + "simulation ranks " + std::to_string(m.sim_ranks) +
                                               " not within 1.." + std::to_string(kMaxSimRanks));
  if (m.composite_mode != CompositeMode::ordered && m.composite_mode != CompositeMode::abuffer)
    return err(DecodeErrorKind::bad_enum, at + "unknown composite mode " +
                                              std::to_string(static_cast<int>(m.composite_mode)));
  if (bytes_per_pixel(m.wire_encoding) == 0)
    return err(DecodeErrorKind::bad_enum, at + "unknown wire pixel encoding " +
                                              std::to_string(static_cast<int>(m.wire_encoding)));
  if (is_span_encoding(m.wire_encoding))
    return err(DecodeErrorKind::bad_value, at + "wire encoding " + to_string(m.wire_encoding) +
                                               " is a tile layout; the session names the pixel format (" +
                                               to_string(dense_encoding(m.wire_encoding)) + ")");
  const bool depth = m.wire_encoding == PixelEncoding::abuffer || m.wire_encoding == PixelEncoding::abuffer16f;
  if (depth != (m.composite_mode == CompositeMode::abuffer))
    return err(DecodeErrorKind::bad_value, at + "composite mode " + to_string(m.composite_mode) +
                                               " cannot use wire encoding " +
                                               to_string(m.wire_encoding));
  if (auto e = check_side(m.region_width, at + "region width")) return e;
  if (auto e = check_side(m.region_height, at + "region height")) return e;
  if (auto e = check_side(m.canvas_width, at + "canvas width")) return e;
  if (auto e = check_side(m.canvas_height, at + "canvas height")) return e;
  if (std::uint64_t{m.region_x} + m.region_width > m.canvas_width ||
      std::uint64_t{m.region_y} + m.region_height > m.canvas_height)
    return err(DecodeErrorKind::bad_canvas,
               at + "region " + std::to_string(m.region_width) + "x" +
                   std::to_string(m.region_height) + " at (" + std::to_string(m.region_x) + ", " +
                   std::to_string(m.region_y) + ") does not fit the canvas " +
                   std::to_string(m.canvas_width) + "x" + std::to_string(m.canvas_height));
  if (auto e = check_unit_color(m.background.r, m.background.g, m.background.b, at + "background"))
    return e;
  if (!std::isfinite(m.frame_timeout_s))
    return err(DecodeErrorKind::not_finite, at + "frame timeout is not finite");
  if (m.frame_timeout_s <= 0 || m.frame_timeout_s > kMaxFrameTimeout)
    return err(DecodeErrorKind::bad_value, at + "frame timeout " +
                                               std::to_string(m.frame_timeout_s) +
                                               " s is not within (0, " +
                                               std::to_string(kMaxFrameTimeout) + "]");
  if (auto e = check_string(m.simulation_name, at + "simulation name", false)) return e;
  if (auto e = check_string(m.output_folder, at + "output folder", false)) return e;
  if (m.output_folder.empty()) return err(DecodeErrorKind::bad_string, at + "output folder is empty");
  if (m.scenes.size() > kMaxScenes)
    return err(DecodeErrorKind::limit_exceeded, at + std::to_string(m.scenes.size()) +
                                                    " scenes, more than " +
                                                    std::to_string(kMaxScenes));
  for (std::size_t i = 0; i < m.scenes.size(); ++i)
    if (auto e = check_scene(m.scenes[i], i)) return e;
  return std::nullopt;
}

std::optional<DecodeError> check_message(const Tile& t) {
  if (TileError e = validate(t)) {
    DecodeErrorKind kind = DecodeErrorKind::bad_value;
    switch (e.kind) {
      case TileErrorKind::bad_canvas: kind = DecodeErrorKind::bad_canvas; break;
      case TileErrorKind::bad_encoding: kind = DecodeErrorKind::bad_enum; break;
      case TileErrorKind::box_outside_canvas: kind = DecodeErrorKind::box_outside_canvas; break;
      case TileErrorKind::payload_size: kind = DecodeErrorKind::payload_size; break;
      default: break;
    }
    return err(kind, e.message);
  }
  if (!std::isfinite(t.sim_time))
    return err(DecodeErrorKind::not_finite, describe(t) + ": time is not finite");
  return std::nullopt;
}

std::optional<DecodeError> check_message(const FrameOverlay& m) {
  const std::string at = "frame overlay (scene " + std::to_string(m.scene_index) + ", cycle " +
                         std::to_string(m.cycle) + "): ";
  if (!std::isfinite(m.sim_time)) return err(DecodeErrorKind::not_finite, at + "time is not finite");
  if (!std::isfinite(m.range_min) || !std::isfinite(m.range_max))
    return err(DecodeErrorKind::not_finite, at + "value range is not finite");
  if (m.expected_tiles > kMaxSimRanks)
    return err(DecodeErrorKind::bad_value, at + "expects " + std::to_string(m.expected_tiles) +
                                               " tiles, more than " + std::to_string(kMaxSimRanks));
  const auto& items = m.overlay.items;
  if (items.size() > kMaxDisplayItems)
    return err(DecodeErrorKind::limit_exceeded, at + std::to_string(items.size()) +
                                                    " display items, more than " +
                                                    std::to_string(kMaxDisplayItems));
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string item = at + "display item " + std::to_string(i) + " ";
    if (const auto* p = std::get_if<Polyline>(&items[i]); p && p->points.size() > kMaxPolylinePoints)
      return err(DecodeErrorKind::limit_exceeded, item + "has " + std::to_string(p->points.size()) +
                                                      " points, more than " +
                                                      std::to_string(kMaxPolylinePoints));
    if (const auto* g = std::get_if<Gradient>(&items[i]); g && g->colors.size() > kMaxLutEntries)
      return err(DecodeErrorKind::limit_exceeded, item + "has " + std::to_string(g->colors.size()) +
                                                      " colours, more than " +
                                                      std::to_string(kMaxLutEntries));
    if (const auto* t = std::get_if<Text>(&items[i])) {
      if (static_cast<unsigned>(t->anchor) > static_cast<unsigned>(Anchor::bottom_right))
        return err(DecodeErrorKind::bad_enum, item + "has unknown anchor " +
                                                  std::to_string(static_cast<int>(t->anchor)));
      if (auto e = check_string(t->utf8, item + "text", false)) return e;
    }
  }
  std::string bad = validate(m.overlay);
  if (!bad.empty()) return err(DecodeErrorKind::bad_display_list, at + bad);
  return std::nullopt;
}

std::optional<DecodeError> check_message(const SessionEnd&) {
  return std::nullopt;  // any counts are meaningful
}

}  // namespace helio::proto
