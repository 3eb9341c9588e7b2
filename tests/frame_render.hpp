#pragma once
// A whole written frame from a TOML configuration, as a run and its compositor make it: the
// field split into blocks, each rendered by the mode's renderer (slice, volume ray-march or
// dome), the tiles composited (visibility order, or merged by depth for the dome), then the
// region placed on the canvas over the background with the run's own overlay (axes, colorbar,
// time label) drawn by the compositor's rasterizer.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "compositor/abuffer_merge.hpp"
#include "compositor/frame_image.hpp"
#include "compositor/ordered_reduce.hpp"
#include "compositor/tile_decode.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/frame/frame_order.hpp"
#include "sim_side/frame/frame_setup.hpp"
#include "sim_side/overlay/frame_overlay.hpp"
#include "sim_side/color/colormap.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/render/scene_renderer.hpp"
#include "sim_side/render/transfer_function.hpp"
#include "tests/render_harness.hpp"

namespace helio::test {

inline OpenClRuntime& frame_runtime() {
  static std::unique_ptr<OpenClRuntime> rt = open_opencl("auto");
  return *rt;
}

inline Config load_config(const std::string& text) {
  LoadResult r = load_config_string(text, "frame_render");
  for (const Diagnostic& d : r.diagnostics)
    if (d.severity == Severity::error) ADD_FAILURE() << format(d, "frame_render");
  return r.config;
}

struct FullFrame {
  CanvasLayout layout;
  proto::DisplayList overlay;
  RgbImage with_overlay, without_overlay;  // float canvas, before 8-bit rounding
  Rgb8Image image;                         // with_overlay, as written
};

inline FullFrame render_full_frame(const Config& cfg, const GlobalField& field, const std::vector<CellBox>& boxes,
                                   double time = 0.0) {
  FullFrame out;
  const RenderConfig& r = cfg.render;
  const FrameSetupResult fs = resolve_frame_setup(cfg, time);
  EXPECT_FALSE(fs.error.has_value()) << (fs.error ? fs.error->key + ": " + fs.error->message : "");
  const FrameSetup& frame = fs.setup;
  const SceneConfig& scene = r.scenes.at(0);
  const Colormap* map = find_colormap(scene.colormap);
  EXPECT_NE(map, nullptr);
  const std::vector<ScalarBlock> blocks = make_blocks(field, boxes);
  std::vector<const ScalarBlock*> ptrs;
  for (const ScalarBlock& b : blocks) ptrs.push_back(&b);
  const FrameOrder order = frame_order(frame, boxes);
  EXPECT_TRUE(order.error.empty()) << order.error;
  const ValueNormalization norm = make_normalization(scene.min, scene.max, scene.log);
  const std::vector<Rgba> lut = frame.kind.mode == RenderMode::volume ? build_lut(*map, scene.alpha, r.n_lut)
                                                                      : build_slice_lut(*map, r.n_lut);
  const std::unique_ptr<SceneRenderer> renderer = make_scene_renderer(frame.kind, frame_runtime());
  SceneOutput f =
      renderer->render({.frame = frame, .blocks = ptrs, .lut = lut, .norm = norm, .wire = r.wire,
                        .order = order.position});

  FloatTile composite;
  if (frame.kind.composite == proto::CompositeMode::abuffer) {
    std::vector<FragmentTile> frags;
    for (const proto::Tile& t : f.tiles) {
      DecodedFragments d = decode_fragments(t);
      EXPECT_FALSE(d.error) << d.error.message;
      frags.push_back(std::move(d.tile));
    }
    composite = merge_abuffer(frags);
  } else {
    std::vector<proto::Tile> sorted = f.tiles;
    std::sort(sorted.begin(), sorted.end(),
              [](const proto::Tile& a, const proto::Tile& b) { return a.order_position < b.order_position; });
    std::vector<FloatTile> floats;
    for (const proto::Tile& t : sorted) floats.push_back(to_float_tile(t).tile);
    composite = ordered_reduce(std::move(floats));
  }

  out.layout = frame_canvas_layout(cfg);
  const FrameOverlayBuild o = build_frame_overlay(frame, r, out.layout, scene, colorbar_colors(scene, r.n_lut));
  EXPECT_TRUE(o.warning.empty()) << o.warning;
  out.overlay = o.list;
  proto::SessionBegin s;
  s.region_width = static_cast<std::uint32_t>(r.width);
  s.region_height = static_cast<std::uint32_t>(r.height);
  s.canvas_width = static_cast<std::uint32_t>(out.layout.width);
  s.canvas_height = static_cast<std::uint32_t>(out.layout.height);
  s.region_x = static_cast<std::uint32_t>(out.layout.region.x);
  s.region_y = static_cast<std::uint32_t>(out.layout.region.y);
  s.background = {static_cast<float>(r.background[0]), static_cast<float>(r.background[1]),
                  static_cast<float>(r.background[2])};
  Font font;
  EXPECT_TRUE(font.ok()) << font.error();
  std::string err;
  out.with_overlay = compose_frame(composite, s, &out.overlay, font, &err);
  EXPECT_TRUE(err.empty()) << err;
  out.without_overlay = compose_frame(composite, s, nullptr, font, &err);
  out.image = to_rgb8(out.with_overlay);
  dump_frame(out.image);
  return out;
}

}  // namespace helio::test
