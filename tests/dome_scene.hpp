#pragma once
// Test-side description of a dome scene and the ways to render it: the OpenCL dome over a
// split into blocks merged by depth (compositor/abuffer_merge), the same fragments
// composited in the k-d visibility order instead, and the CPU reference over the global array.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "compositor/abuffer_merge.hpp"
#include "compositor/finalize.hpp"
#include "compositor/ordered_reduce.hpp"
#include "proto/abuffer_codec.hpp"
#include "proto/pixel_codec.hpp"
#include "proto/routing.hpp"
#include "proto/tile_crop.hpp"
#include "sim_side/color/colormap.hpp"
#include "sim_side/geometry/dome_camera.hpp"
#include "sim_side/render/dome_renderer.hpp"
#include "sim_side/render/transfer_function.hpp"
#include "tests/reference/dome_reference.hpp"
#include "tests/render_harness.hpp"
#include "tests/support/march_settings.hpp"
#include "tests/support/ref_diff.hpp"
#include "tests/support/scene_grid.hpp"
#include "tests/volume_scene.hpp"

namespace helio::test {

struct DomeScene : SceneGrid {
  CameraConfig camera = [] {
    CameraConfig c;
    c.mode = CameraMode::dome;
    return c;
  }();
  int size = 128;
  int samples = 200;
  double step_size = 0.0;
  double early_term_alpha = 1.0;
  bool preintegrate = false;
  bool skip_empty = true;
  std::array<double, 3> background{0.05, 0.05, 0.1};
  std::string colormap = "plasma";
  std::vector<AlphaPoint> ramp{{0.0, 0.0}, {0.45, 0.0}, {1.0, 0.05}};
  double min = -1.0, max = 1.0;

  DomeCamera resolved_camera() const {
    DomeCameraBuild b = make_dome_camera(camera, domain(), size, size);
    EXPECT_FALSE(b.error.has_value()) << (b.error ? b.error->message : "");
    return b.camera;
  }
  DomeView view() const {
    DomeView v;
    v.camera = resolved_camera();
    set_march_view(v, *this);
    v.skip_empty = skip_empty;
    return v;
  }
  std::array<float, 3> bg() const {
    return {static_cast<float>(background[0]), static_cast<float>(background[1]), static_cast<float>(background[2])};
  }
};

struct DomeImage {
  Rgb8Image frame;
  std::vector<proto::Tile> tiles;
  std::string error;
};

inline std::vector<proto::Tile> render_dome_tiles(const DomeScene& sc, const std::vector<CellBox>& boxes,
                                                  std::string* error, WireFormat wire) {
  const std::vector<ScalarBlock> blocks = make_blocks(sc.field, boxes);
  std::vector<const ScalarBlock*> ptrs;
  for (const ScalarBlock& b : blocks) ptrs.push_back(&b);
  const Colormap* map = find_colormap(sc.colormap);
  EXPECT_NE(map, nullptr);
  DomeRenderer renderer(volume_runtime());
  DomeFrame f = renderer.render(sc.view(), sc.grid(), ptrs, build_lut(*map, sc.ramp, 256),
                                make_normalization(sc.min, sc.max, false), wire);
  *error = f.error;
  for (std::size_t i = 0; i < f.tiles.size(); ++i) {
    f.tiles[i].sim_rank = static_cast<std::uint32_t>(i);
    f.tiles[i].order_position = static_cast<std::uint32_t>(i);
  }
  return std::move(f.tiles);
}

// The A-buffer composite, as the daemon's compositor ranks do it: every tile cut into the
// `strips` image strips, each strip merged by depth, the strips joined, background once.
inline Rgb8Image abuffer_composite(const std::vector<proto::Tile>& tiles, int size, const std::array<float, 3>& bg,
                                   std::uint32_t strips = 1);

// The same fragments (depth dropped) composited with "over" in the k-d visibility order from
// the eye, as an ordered session would.
inline Rgb8Image ordered_composite(const DomeScene& sc, const std::vector<proto::Tile>& tiles,
                                   const std::vector<CellBox>& boxes) {
  const std::vector<std::uint32_t> order = block_order(sc.grid(), boxes, Eye::perspective(sc.resolved_camera().eye));
  std::vector<proto::Tile> colour;
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    proto::Tile t = tiles[i];
    const bool wide = tiles[i].encoding == proto::PixelEncoding::abuffer16f;
    t.encoding = wide ? proto::PixelEncoding::rgba16f : proto::PixelEncoding::rgba8;
    t.order_position = order[i];
    const std::size_t bpp = proto::bytes_per_pixel(tiles[i].encoding), colour_bytes = bpp - 4;
    std::vector<std::uint8_t> px;
    for (std::size_t p = 0; p + bpp <= tiles[i].pixels.size(); p += bpp)
      px.insert(px.end(), tiles[i].pixels.begin() + static_cast<std::ptrdiff_t>(p),
                tiles[i].pixels.begin() + static_cast<std::ptrdiff_t>(p + colour_bytes));
    t.pixels = std::move(px);
    colour.push_back(std::move(t));
  }
  return composite(colour, static_cast<std::uint32_t>(sc.size), static_cast<std::uint32_t>(sc.size), sc.bg());
}

inline DomeImage render_dome(const DomeScene& sc, const std::vector<CellBox>& boxes, std::uint32_t strips = 1,
                             WireFormat wire = WireFormat::rgba8) {
  DomeImage out;
  out.tiles = render_dome_tiles(sc, boxes, &out.error, wire);
  out.frame = abuffer_composite(out.tiles, sc.size, sc.bg(), strips);
  return out;
}

inline reference::DomeRefImage render_dome_reference(const DomeScene& sc) {
  const DomeCamera cam = sc.resolved_camera();
  reference::DomeRefCamera rc;
  rc.eye = cam.eye;
  rc.zenith = cam.zenith;
  rc.right = cam.right;
  rc.up = cam.up;
  rc.fov_deg = sc.camera.dome_fov;
  rc.clip_radius = cam.clip_radius;
  rc.size = sc.size;
  reference::DomeRefScene rs;
  set_march_reference(rs, sc);
  return reference::render_dome_reference(rc, rs);
}

// The kernel frame against the reference, ties left out.
inline RefDiff compare_dome(const Rgb8Image& k, const reference::DomeRefImage& r) {
  EXPECT_EQ(k.width, r.size);
  return ref_diff(k, r);
}

inline Rgb8Image abuffer_composite(const std::vector<proto::Tile>& tiles, int size, const std::array<float, 3>& bg,
                                   std::uint32_t strips) {
  std::vector<FloatTile> parts;
  for (std::uint32_t c = 0; c < strips; ++c) {
    const proto::RowRange rows = proto::strip_rows(static_cast<std::uint32_t>(size), strips, c);
    std::vector<proto::Tile> mine;
    for (const proto::Tile& t : tiles) mine.push_back(proto::crop_rows(t, rows.y0, rows.y1));
    StripMerge m = merge_strip(mine, static_cast<std::uint32_t>(size), strips, c);
    if (m.error) ADD_FAILURE() << m.error.message;
    parts.push_back(std::move(m.tile));
  }
  // Disjoint strips: "over" in any order is their union.
  return to_rgb8(apply_background(ordered_reduce(std::move(parts)), static_cast<std::uint32_t>(size),
                                  static_cast<std::uint32_t>(size), bg));
}

}  // namespace helio::test
