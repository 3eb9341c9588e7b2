#pragma once
// Valid messages with rich content (every field set to something non-default, UTF-8 text,
// every primitive and encoding), shared by the proto tests, the seed-corpus tool and the
// fuzzer, so all three exercise the same shapes.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "proto/messages.hpp"
#include "proto/span_codec.hpp"

namespace helio::proto::samples {

// The token the corpus is encoded with and the fuzzer decodes with.
inline SessionToken token() {
  SessionToken t{};
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<std::uint8_t>(0xA0 + 7 * i);
  return t;
}

inline constexpr std::uint64_t kSession = 0x0123456789ABCDEFull;

inline SessionBegin session_begin() {
  SessionBegin m;
  m.session_id = kSession;
  m.simulation_name = "tearing-3d Δ";
  m.output_folder = "/scratch/run42/render";
  m.sim_ranks = 12;
  m.composite_mode = CompositeMode::ordered;
  m.wire_encoding = PixelEncoding::rgba16f;
  m.region_width = 200;
  m.region_height = 150;
  m.canvas_width = 260;
  m.canvas_height = 170;
  m.region_x = 10;
  m.region_y = 20;
  m.background = {0.25f, 0.5f, 1.0f};
  m.frame_timeout_s = 12.5;
  SceneInfo rho;
  rho.prefix = "rho_";
  rho.label = "ρ / n₀";
  rho.field = "Rho";
  rho.min = 1e-3;
  rho.max = 10.0;
  rho.log = true;
  rho.colormap = "viridis";
  SceneInfo bz;
  bz.prefix = "Bz_";
  bz.label = "B_z";
  bz.field = "B3";
  bz.min = -2.0;
  bz.max = 2.0;
  bz.colormap = "cmr.iceburn";
  SceneInfo lines;  // field lines only
  lines.prefix = "lines_";
  lines.label = "";
  lines.field = "fieldlines";
  lines.colormap = "inferno";
  m.scenes = {rho, bz, lines};
  return m;
}

inline Tile tile(PixelEncoding encoding, PixelBox box) {
  Tile t;
  t.session_id = kSession;
  t.cycle = 4200;
  t.scene_index = 1;
  t.sim_time = 12.375;
  t.sim_rank = 7;
  t.order_position = 3;
  t.canvas_width = 200;
  t.canvas_height = 150;
  t.box = box;
  t.encoding = encoding;
  t.pixels.resize(box.empty() ? 0 : box.area() * bytes_per_pixel(encoding));
  for (std::size_t i = 0; i < t.pixels.size(); ++i)
    t.pixels[i] = static_cast<std::uint8_t>((i * 37 + 11) & 0xff);
  return t;
}

// A tile in row spans: `dense` pixels (rgba8 or rgba16f) with holes, an empty row and a
// row full to both edges, so the run table has every shape.
inline Tile span_tile(PixelEncoding dense, PixelBox box) {
  Tile t = tile(dense, box);
  const std::size_t bpp = bytes_per_pixel(dense);
  for (std::size_t i = 0; i < box.area(); ++i) {
    const std::size_t x = i % box.width, y = i / box.width;
    const bool hole = y == 1 || (y != 2 && (x * 7 + y * 3) % 5 < 2);
    if (hole) std::fill_n(t.pixels.begin() + static_cast<std::ptrdiff_t>(bpp * i), bpp, std::uint8_t{0});
  }
  t.pixels = to_spans(t.pixels, box, bpp);
  t.encoding = dense == PixelEncoding::rgba8 ? PixelEncoding::rgba8_spans : PixelEncoding::rgba16f_spans;
  return t;
}

inline FrameOverlay frame_overlay() {
  FrameOverlay m;
  m.session_id = kSession;
  m.cycle = 4200;
  m.scene_index = 2;
  m.sim_time = 12.375;
  m.expected_tiles = 9;
  m.range_min = -0.375;
  m.range_max = 1.5e3;
  Polyline axis;
  axis.points = {{10, 160}, {210, 160}, {210.5f, 20.25f}};
  axis.width = 2;
  axis.color = {1, 1, 1, 0.75f};
  axis.closed = true;
  FilledRect tick{30, 160, 31, 165, {0.9f, 0.8f, 0.7f, 1}};
  Gradient bar;
  bar.x0 = 220;
  bar.y0 = 20;
  bar.x1 = 232;
  bar.y1 = 170;
  bar.vertical = true;
  for (int i = 0; i < 16; ++i) {
    const float s = static_cast<float>(i) / 15.0f;
    bar.colors.push_back({s, 0.5f, 1 - s, 1});
  }
  Text label;
  label.utf8 = "ρ / n₀ (log)";
  label.x = 240;
  label.y = 95;
  label.size_px = 14;
  label.angle_deg = 90;
  label.anchor = Anchor::center;
  label.color = {1, 1, 1, 1};
  Text time;
  time.utf8 = "t = 12.4";
  time.x = 12;
  time.y = 4;
  time.anchor = Anchor::top_left;
  m.overlay.items = {axis, tick, bar, label, time};
  return m;
}

inline SessionEnd session_end() { return {kSession, 4200, 35, 2}; }

// Name (used as the corpus file name) and message.
inline std::vector<std::pair<std::string, Message>> all() {
  FrameOverlay bare = frame_overlay();
  bare.overlay.items.clear();
  bare.expected_tiles = 0;
  SessionBegin dome = session_begin();
  dome.composite_mode = CompositeMode::abuffer;
  dome.wire_encoding = PixelEncoding::abuffer;
  dome.scenes.resize(1);
  return {
      {"session_begin", session_begin()},
      {"session_begin_dome", dome},
      {"tile_rgba8", tile(PixelEncoding::rgba8, {5, 6, 7, 3})},
      {"tile_rgba16f", tile(PixelEncoding::rgba16f, {0, 140, 4, 10})},
      {"tile_abuffer", tile(PixelEncoding::abuffer, {190, 0, 10, 2})},
      {"tile_empty", tile(PixelEncoding::rgba8, {0, 0, 0, 0})},
      {"tile_rgba8_spans", span_tile(PixelEncoding::rgba8, {20, 30, 9, 5})},
      {"tile_rgba16f_spans", span_tile(PixelEncoding::rgba16f, {0, 100, 6, 4})},
      {"frame_overlay", frame_overlay()},
      {"frame_overlay_bare", bare},
      {"session_end", session_end()},
  };
}

}  // namespace helio::proto::samples
