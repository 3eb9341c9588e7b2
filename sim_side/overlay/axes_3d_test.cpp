#include "sim_side/overlay/axes_3d.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace helio {
namespace {


Camera camera_from(CameraMode mode, const Vec3& eye, const Box& box, int w = 200, int h = 200,
                   std::optional<double> ortho_height = std::nullopt, const Vec3& up = {0, 0, 1}) {
  CameraConfig c;
  c.mode = mode;
  c.position = eye;
  c.up = up;
  c.ortho_height = ortho_height;
  c.fov = 50;
  const CameraBuild b = make_camera(c, box, w, h);
  EXPECT_FALSE(b.error) << (b.error ? b.error->message : "");
  return b.camera;
}

// Which corners (bit a set: hi on axis a) an edge joins.
std::pair<int, int> corners_of(const BoxEdge& e, const Box& box) {
  auto code = [&](const Vec3& p) {
    int c = 0;
    for (int a = 0; a < 3; ++a) c |= (p[a] == box.hi[a] ? 1 : 0) << a;
    return c;
  };
  return {code(e.a), code(e.b)};
}

// Independent of the face test: the outline of a convex box's projection is the convex hull of
// its projected corners. Returns, per axis, the hull edge along that axis whose midpoint is
// nearest the bottom-left corner, as the pair of corner codes (or {-1, -1}).
std::array<std::pair<int, int>, 3> hull_choice(const Camera& cam, const Box& box) {
  struct P {
    double x, y;
    int code;
  };
  std::vector<P> pts;
  for (int c = 0; c < 8; ++c) {
    const Vec3 w{(c & 1) ? box.hi[0] : box.lo[0], (c & 2) ? box.hi[1] : box.lo[1], (c & 4) ? box.hi[2] : box.lo[2]};
    const Projection p = project(cam, w);
    pts.push_back({p.px, p.py, c});
  }
  std::sort(pts.begin(), pts.end(), [](const P& a, const P& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  auto cross = [](const P& o, const P& a, const P& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
  std::vector<P> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = hull.size();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const P& p = pass == 0 ? pts[i] : pts[pts.size() - 1 - i];
      while (hull.size() >= base + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 1e-9) hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();
  }
  std::array<std::pair<int, int>, 3> best{{{-1, -1}, {-1, -1}, {-1, -1}}};
  std::array<double, 3> dist{1e300, 1e300, 1e300};
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const P& a = hull[i];
    const P& b = hull[(i + 1) % hull.size()];
    const int diff = a.code ^ b.code;
    if (diff != 1 && diff != 2 && diff != 4) continue;  // a hull diagonal, not a box edge
    const int axis = diff == 1 ? 0 : diff == 2 ? 1 : 2;
    const double d = std::hypot(0.5 * (a.x + b.x), 0.5 * (a.y + b.y) - cam.height);
    if (d < dist[static_cast<std::size_t>(axis)]) {
      dist[static_cast<std::size_t>(axis)] = d;
      best[static_cast<std::size_t>(axis)] = {std::min(a.code, b.code), std::max(a.code, b.code)};
    }
  }
  return best;
}

const Box kCube{{-1, -1, -1}, {1, 1, 1}};

TEST(Axes3d, DefaultViewAnnotatesTheLowerLeftOutline) {
  // Eye along (1, 1, 1), up z: the outline is a hexagon. By hand (right = (-1, 1, 0) / sqrt 2,
  // up = (-1, -1, 2) / sqrt 6): the z edge at x = hi, y = lo is its left side, the y edge at
  // x = hi, z = lo its lower left side, the x edge at y = hi, z = lo its lower right side.
  CameraConfig c;
  const Camera cam = make_camera(c, kCube, 200, 200).camera;
  const auto e = annotated_edges(cam, kCube);
  ASSERT_TRUE(e[0] && e[1] && e[2]);
  EXPECT_EQ(corners_of(*e[2], kCube), std::make_pair(0b001, 0b101));  // x hi, y lo
  EXPECT_EQ(corners_of(*e[1], kCube), std::make_pair(0b001, 0b011));  // x hi, z lo
  EXPECT_EQ(corners_of(*e[0], kCube), std::make_pair(0b010, 0b011));  // y hi, z lo
}

TEST(Axes3d, TheZEdgeFollowsTheCameraAroundTheBox) {
  // Turning the eye by 90 degrees about z turns the chosen vertical edge with it.
  const std::vector<std::pair<int, int>> expected{{0b001, 0b101}, {0b011, 0b111}, {0b010, 0b110}, {0b000, 0b100}};
  for (int q = 0; q < 4; ++q) {
    const double phi = std::numbers::pi / 4 + q * std::numbers::pi / 2;
    for (CameraMode mode : {CameraMode::orthographic, CameraMode::perspective}) {
      const Camera cam = camera_from(mode, {6 * std::cos(phi), 6 * std::sin(phi), 4.0}, kCube);
      const auto e = annotated_edges(cam, kCube);
      ASSERT_TRUE(e[2]) << q;
      EXPECT_EQ(corners_of(*e[2], kCube), expected[static_cast<std::size_t>(q)]) << "quarter " << q;
    }
  }
}

TEST(Axes3d, ChoiceMatchesTheConvexHullOfTheProjectedCorners) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Box box{{0, -2, 1}, {3, 1, 2.5}};
  int compared = 0;
  for (int i = 0; i < 200; ++i) {
    Vec3 d{U(rng), U(rng), U(rng)};
    if (norm(d) < 0.3 || std::fabs(d[0]) < 0.08 || std::fabs(d[1]) < 0.08 || std::fabs(d[2]) < 0.08) continue;
    d = normalized(d);
    const CameraMode mode = i % 2 ? CameraMode::perspective : CameraMode::orthographic;
    const Vec3 up = std::fabs(d[2]) > 0.9 ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
    const Camera cam = camera_from(mode, box_center(box) + 12.0 * d, box, 160, 120, std::nullopt, up);
    const auto got = annotated_edges(cam, box);
    const auto want = hull_choice(cam, box);
    for (int a = 0; a < 3; ++a) {
      ASSERT_TRUE(got[static_cast<std::size_t>(a)]) << "view " << i << " axis " << a;
      EXPECT_EQ(corners_of(*got[static_cast<std::size_t>(a)], box), want[static_cast<std::size_t>(a)])
          << "view " << i << " axis " << a;
      ++compared;
    }
  }
  EXPECT_GT(compared, 300);
}

TEST(Axes3d, NoEdgesWhenSeenEndOnOrFromInside) {
  // Straight down z: the vertical edges are points; x and y still have outline edges.
  const Camera down = camera_from(CameraMode::orthographic, {0, 0, 10}, kCube, 200, 200, std::nullopt, {0, 1, 0});
  const auto e = annotated_edges(down, kCube);
  EXPECT_FALSE(e[2]);
  EXPECT_TRUE(e[0] && e[1]);
  const Camera inside = camera_from(CameraMode::perspective, {0.1, 0.2, 0.3}, kCube);
  const auto none = annotated_edges(inside, kCube);
  EXPECT_FALSE(none[0] || none[1] || none[2]);
}

TEST(Axes3d, TicksOnAKnownTopView) {
  // Box [0, 10]^3 seen straight down from above, up +y: right = +x, 10 px per unit, the box's
  // centre (5, 5) at the image centre (100, 100). The x edge nearest the bottom-left is y = 0
  // (the bottom side, at row 150), the y edge x = 0 (the left side, at column 50).
  const Box box{{0, 0, 0}, {10, 10, 10}};
  CanvasOptions o;
  o.colorbar = false;
  const CanvasLayout l = layout_canvas(200, 200, o);
  const Camera cam = camera_from(CameraMode::orthographic, {5, 5, 50}, box, 200, 200, 20.0, {0, 1, 0});
  proto::DisplayList list;
  AxesSpec spec;
  append_3d_axes(list, l, cam, box, spec);
  int x_labels = 0, y_labels = 0;
  const float out = 0.5f * l.style.line_px + l.style.tick_px + l.style.gap_px;
  for (const auto& item : list.items) {
    const auto* t = std::get_if<proto::Text>(&item);
    if (!t || t->size_px != l.style.tick_font_px) continue;
    const double v = std::stod(t->utf8);
    if (t->angle_deg == 0.0f) {  // along the bottom edge: x values 0, 2, ..., 10
      ++x_labels;
      EXPECT_NEAR(t->x, 50 + 10 * v, 1e-3) << t->utf8;
      EXPECT_NEAR(t->y, 150 + out, 1e-3);
      EXPECT_EQ(t->anchor, proto::Anchor::top);
    } else {  // along the left edge, reading upwards
      ++y_labels;
      EXPECT_EQ(t->angle_deg, 90.0f);
      EXPECT_NEAR(t->x, 50 - out, 1e-3);
      EXPECT_NEAR(t->y, 150 - 10 * v, 1e-3) << t->utf8;
      EXPECT_EQ(t->anchor, proto::Anchor::bottom);
    }
  }
  EXPECT_EQ(x_labels, 6);
  EXPECT_EQ(y_labels, 6);
  // The names at the edges' middles, beyond the labels.
  bool saw_x = false, saw_y = false;
  for (const auto& item : list.items)
    if (const auto* t = std::get_if<proto::Text>(&item)) {
      if (t->utf8 == "x") {
        saw_x = true;
        EXPECT_NEAR(t->x, 100, 1e-3);
        EXPECT_GT(t->y, 150 + out);
      }
      if (t->utf8 == "y") {
        saw_y = true;
        EXPECT_NEAR(t->y, 100, 1e-3);
        EXPECT_LT(t->x, 50 - out);
      }
      EXPECT_NE(t->utf8, "z");  // z is seen end-on
    }
  EXPECT_TRUE(saw_x && saw_y);
}

TEST(Axes3d, LabelsNeverReadUpsideDown) {
  for (int q = 0; q < 8; ++q) {
    const double phi = q * std::numbers::pi / 4 + 0.3;
    const Camera cam = camera_from(CameraMode::orthographic, {5 * std::cos(phi), 5 * std::sin(phi), -3.0}, kCube);
    CanvasOptions o;
    const CanvasLayout l = layout_canvas(200, 200, o);
    proto::DisplayList list;
    append_3d_axes(list, l, cam, kCube, AxesSpec{});
    int n = 0;
    for (const auto& item : list.items)
      if (const auto* t = std::get_if<proto::Text>(&item)) {
        ++n;
        EXPECT_GT(t->angle_deg, -90.0f);
        EXPECT_LE(t->angle_deg, 90.0f);
      }
    EXPECT_GT(n, 6);
  }
}

}  // namespace
}  // namespace helio
