#pragma once
// Test-side description of a volume scene and the two ways to render it: the OpenCL renderer
// over a split into blocks, composited like the daemon (tests/render_harness), and the CPU
// reference over the global array. Shared by the tests/volume_*_test.cpp files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "sim_side/geometry/camera.hpp"
#include "sim_side/color/colormap.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/render/transfer_function.hpp"
#include "sim_side/render/volume_renderer.hpp"
#include "tests/reference/volume_reference.hpp"
#include "tests/render_harness.hpp"
#include "tests/support/march_settings.hpp"
#include "tests/support/ref_diff.hpp"
#include "tests/support/scene_grid.hpp"

namespace helio::test {

// One process-wide device: kernels compile once per test binary.
inline OpenClRuntime& volume_runtime() {
  static std::unique_ptr<OpenClRuntime> rt = open_opencl("auto");
  return *rt;
}

struct VolumeScene : SceneGrid {
  CameraConfig camera;
  int width = 128, height = 128;
  int samples = 400;
  double step_size = 0.0;
  double early_term_alpha = 0.99;
  bool preintegrate = false;
  bool shading = false;  // the volume only: the dome is not shaded
  double ambient = 0.1, diffuse = 0.7, specular = 0.2, shininess = 10.0;
  bool spine = false;
  double spine_width = 2.0;
  std::array<double, 3> background{0, 0, 0};
  std::string colormap = "viridis";
  std::vector<AlphaPoint> ramp{{0.0, 0.0}, {0.1, 0.0}, {1.0, 0.04}};
  double min = 0.0, max = 1.0;
  bool log = false;
  int n_lut = 256;

  Camera resolved_camera() const {
    CameraBuild b = make_camera(camera, region(), width, height);
    EXPECT_FALSE(b.error.has_value()) << (b.error ? b.error->message : "");
    return b.camera;
  }
  VolumeView view() const {
    VolumeView v;
    v.camera = resolved_camera();
    set_march_view(v, *this);
    v.shading = shading;
    v.ambient = ambient;
    v.diffuse = diffuse;
    v.specular = specular;
    v.shininess = shininess;
    v.spine = spine;
    v.spine_width = spine_width;
    v.background = background;
    return v;
  }
};

// Fields in code coordinates (cell units), as make_field passes them.
inline GlobalField gaussian_blobs(std::int64_t n) {
  const double s = static_cast<double>(n);
  return make_field(CellBox{{0, 0, 0}, {n, n, n}}, 3, [s](double x, double y, double z) {
    auto blob = [&](double cx, double cy, double cz, double r, double amp) {
      const double dx = x / s - cx, dy = y / s - cy, dz = z / s - cz;
      return amp * std::exp(-(dx * dx + dy * dy + dz * dz) / (r * r));
    };
    return blob(0.35, 0.4, 0.5, 0.14, 1.0) + blob(0.65, 0.6, 0.4, 0.1, 0.8) + blob(0.5, 0.7, 0.7, 0.08, 0.6);
  });
}

// Two Gaussian blobs (centres a and b in cells, width^2 w2) cut to 0 beyond squared radius r2,
// in an n^3 box that is empty elsewhere: transparent cubes of several bricks a side.
inline GlobalField clipped_blobs(std::int64_t n, std::array<double, 3> a, std::array<double, 3> b, double r2,
                                 double w2) {
  return make_field(CellBox{{0, 0, 0}, {n, n, n}}, 3, [=](double x, double y, double z) {
    const auto blob = [&](const std::array<double, 3>& c) {
      const double d2 = (x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]) + (z - c[2]) * (z - c[2]);
      return d2 < r2 ? std::exp(-d2 / w2) : 0.0;
    };
    return blob(a) + blob(b);
  });
}

// A smooth field filling the whole box, values in [-1, 1].
inline GlobalField fourier_field(std::int64_t n) {
  const double s = static_cast<double>(n);
  constexpr double k = 6.283185307179586;
  return make_field(CellBox{{0, 0, 0}, {n, n, n}}, 3, [s](double x, double y, double z) {
    const double u = x / s, v = y / s, w = z / s;
    return 0.4 * std::sin(k * u + 0.3) * std::cos(k * v) + 0.3 * std::cos(2 * k * w + 1.0) * std::sin(k * u) +
           0.3 * std::sin(k * (u + v + w));
  });
}

struct KernelImage {
  Rgb8Image frame;
  std::vector<proto::Tile> tiles;
  std::int64_t non_finite_cells = 0;
  std::string error;
};

inline std::vector<std::uint32_t> visibility(const VolumeScene& sc, const std::vector<CellBox>& boxes,
                                             const Camera& cam) {
  const Eye eye = cam.mode == CameraMode::perspective ? Eye::perspective(cam.eye) : Eye::orthographic(cam.forward);
  return block_order(sc.grid(), boxes, eye);
}

// The OpenCL renderer over `boxes`, composited as the daemon does.
inline KernelImage render_kernel(const VolumeScene& sc, const std::vector<CellBox>& boxes,
                                 WireFormat wire = WireFormat::rgba8, bool skip_empty = true) {
  VolumeView view = sc.view();
  view.skip_empty = skip_empty;
  const std::vector<ScalarBlock> blocks = make_blocks(sc.field, boxes);
  std::vector<const ScalarBlock*> ptrs;
  for (const ScalarBlock& b : blocks) ptrs.push_back(&b);
  const Colormap* map = find_colormap(sc.colormap);
  EXPECT_NE(map, nullptr);
  const std::vector<Rgba> lut = build_lut(*map, sc.ramp, sc.n_lut);
  VolumeRenderer renderer(volume_runtime());
  VolumeFrame f = renderer.render(view, sc.grid(), ptrs, lut, make_normalization(sc.min, sc.max, sc.log), wire,
                                  visibility(sc, boxes, view.camera));
  KernelImage out;
  out.error = f.error;
  out.non_finite_cells = f.non_finite_cells;
  out.tiles = std::move(f.tiles);
  const std::array<float, 3> bg{static_cast<float>(sc.background[0]), static_cast<float>(sc.background[1]),
                                static_cast<float>(sc.background[2])};
  out.frame = composite(out.tiles, static_cast<std::uint32_t>(sc.width), static_cast<std::uint32_t>(sc.height), bg);
  return out;
}

inline KernelImage render_kernel_whole(const VolumeScene& sc, WireFormat wire = WireFormat::rgba8,
                                       bool skip_empty = true) {
  return render_kernel(sc, {sc.field.box}, wire, skip_empty);
}

// The reference's camera for a resolved one (the tube reference takes it too).
inline reference::VolumeRefCamera ref_camera(const Camera& cam) {
  reference::VolumeRefCamera rc;
  rc.perspective = cam.mode == CameraMode::perspective;
  rc.eye = cam.eye;
  rc.forward = cam.forward;
  rc.right = cam.right;
  rc.up = cam.up;
  rc.ortho_height = cam.ortho_height;
  rc.fov_deg = cam.fov_deg;
  rc.width = cam.width;
  rc.height = cam.height;
  return rc;
}

inline reference::VolumeRefImage render_reference(const VolumeScene& sc) {
  reference::VolumeRefScene rs;
  set_march_reference(rs, sc);
  rs.log = sc.log;
  rs.shading = sc.shading;
  rs.ambient = sc.ambient;
  rs.diffuse = sc.diffuse;
  rs.specular = sc.specular;
  rs.shininess = sc.shininess;
  rs.spine = sc.spine;
  rs.spine_width = sc.spine_width;
  return reference::render_volume_reference(ref_camera(sc.resolved_camera()), rs);
}

// The scene over 2 and 27 blocks against the single block, on the float wire: within an LSB.
// The caller sets early_term_alpha = 1 (a block stops on its own alpha only).
inline void expect_splits_match_one_block(const VolumeScene& sc, const std::string& tag) {
  const KernelImage one = render_kernel_whole(sc, WireFormat::rgba16f);
  ASSERT_TRUE(one.error.empty()) << one.error;
  for (const auto& cuts : {std::array<std::vector<std::int64_t>, 3>{{{20}, {}, {}}},
                           std::array<std::vector<std::int64_t>, 3>{{{11, 30}, {16, 33}, {7, 29}}}}) {
    const KernelImage n = render_kernel(sc, split_at(sc.field.box, cuts), WireFormat::rgba16f);
    ASSERT_TRUE(n.error.empty()) << n.error;
    const ImageDiff d = compare(n.frame, one.frame);
    std::printf("[%s] %zu blocks: %s\n", tag.c_str(), n.tiles.size(), d.summary().c_str());
    EXPECT_LE(d.max_lsb, 1) << tag << ": " << d.summary();
  }
}

inline RefDiff compare_to_reference(const Rgb8Image& k, const reference::VolumeRefImage& r) {
  EXPECT_EQ(k.width, r.width);
  EXPECT_EQ(k.height, r.height);
  return ref_diff(k, r);
}

}  // namespace helio::test
