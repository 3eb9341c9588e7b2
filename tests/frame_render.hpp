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
#include "sim_side/colormap.hpp"
#include "sim_side/config.hpp"
#include "sim_side/dome_renderer.hpp"
#include "sim_side/frame_overlay.hpp"
#include "sim_side/metric.hpp"
#include "sim_side/opencl_runtime.hpp"
#include "sim_side/region.hpp"
#include "sim_side/slice_renderer.hpp"
#include "sim_side/slice_view.hpp"
#include "sim_side/transfer_function.hpp"
#include "sim_side/visibility_order.hpp"
#include "sim_side/volume_renderer.hpp"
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
  const MetricBuild mb = make_metric_geometry(cfg.simulation.grid);
  EXPECT_FALSE(mb.error.has_value());
  const MetricGeometry& g = mb.geometry;
  const SceneConfig& scene = r.scenes.at(0);
  const Colormap* map = find_colormap(scene.colormap);
  EXPECT_NE(map, nullptr);
  const std::vector<ScalarBlock> blocks = make_blocks(field, boxes);
  std::vector<const ScalarBlock*> ptrs;
  for (const ScalarBlock& b : blocks) ptrs.push_back(&b);
  std::vector<std::uint32_t> order(blocks.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  const ValueNormalization norm = make_normalization(scene.min, scene.max, scene.log);

  FloatTile composite;
  if (g.dim == 3) {
    const Box domain = domain_box(g);
    const RegionResult region = resolve_region(r.extent, domain, 3);
    const PanResult pan = moving_view_offset(r.moving_view, 3, time);
    const Box moved = box_shifted(region.box, pan.offset);
    if (r.camera.mode == CameraMode::dome) {
      const DomeCameraBuild cam = make_dome_camera(r.camera, domain, r.width, r.height, pan.offset);
      EXPECT_FALSE(cam.error.has_value());
      DomeRenderer renderer(frame_runtime());
      DomeFrame f = renderer.render(make_dome_view(r, cam.camera, moved, domain), g, ptrs,
                                    build_lut(*map, scene.alpha, r.n_lut), norm, r.wire);
      EXPECT_TRUE(f.ok()) << f.error;
      std::vector<FragmentTile> frags;
      for (const proto::Tile& t : f.tiles) {
        DecodedFragments d = decode_fragments(t);
        EXPECT_FALSE(d.error) << d.error.message;
        frags.push_back(std::move(d.tile));
      }
      composite = merge_abuffer(frags);
    } else {
      const CameraBuild cam = make_camera(r.camera, region.box, r.width, r.height, pan.offset);
      EXPECT_FALSE(cam.error.has_value());
      std::vector<Box> world;
      for (const CellBox& c : boxes) {
        Box w;
        for (int a = 0; a < 3; ++a) {
          w.lo[a] = physical_from_code(g, a, static_cast<double>(c.lo[a]));
          w.hi[a] = physical_from_code(g, a, static_cast<double>(c.lo[a] + c.n[a]));
        }
        world.push_back(w);
      }
      const Eye eye = cam.camera.mode == CameraMode::perspective ? Eye::perspective(cam.camera.eye)
                                                                 : Eye::orthographic(cam.camera.forward);
      order = visibility_order(world, eye).position;
      VolumeRenderer renderer(frame_runtime());
      VolumeFrame f = renderer.render(make_volume_view(r, cam.camera, moved, domain), g, ptrs,
                                      build_lut(*map, scene.alpha, r.n_lut), norm, r.wire, order);
      EXPECT_TRUE(f.ok()) << f.error;
      std::vector<proto::Tile> sorted = f.tiles;
      std::sort(sorted.begin(), sorted.end(),
                [](const proto::Tile& a, const proto::Tile& b) { return a.order_position < b.order_position; });
      std::vector<FloatTile> floats;
      for (const proto::Tile& t : sorted) floats.push_back(to_float_tile(t).tile);
      composite = ordered_reduce(std::move(floats));
    }
  } else {
    const SliceViewResult v = resolve_slice_view(r, g, time);
    EXPECT_FALSE(v.error.has_value());
    const SliceRenderResult f =
        render_slice(frame_runtime(), v.view, g, ptrs, build_slice_lut(*map, r.n_lut), norm, r.wire, order);
    std::vector<FloatTile> floats;
    for (const proto::Tile& t : f.tiles) floats.push_back(to_float_tile(t).tile);
    composite = ordered_reduce(std::move(floats));
  }

  out.layout = frame_canvas_layout(cfg);
  const FrameOverlayBuild o = build_frame_overlay(cfg, out.layout, scene, time);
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
