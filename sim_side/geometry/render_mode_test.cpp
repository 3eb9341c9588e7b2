#include "sim_side/geometry/render_mode.hpp"

#include <gtest/gtest.h>

namespace helio {
namespace {

TEST(RenderMode, SelectionTable) {
  struct Row {
    int dim;
    Metric metric;
    RenderMode mode;
  };
  const Row table[] = {
      {3, Metric::minkowski, RenderMode::volume},
      {2, Metric::minkowski, RenderMode::flat_slice},
      {2, Metric::spherical, RenderMode::meridional_slice},
      {2, Metric::qspherical, RenderMode::meridional_slice},
      {2, Metric::kerr_schild, RenderMode::meridional_slice},
      {2, Metric::qkerr_schild, RenderMode::meridional_slice},
      {2, Metric::kerr_schild_0, RenderMode::meridional_slice},
      {1, Metric::minkowski, RenderMode::none},
      {1, Metric::spherical, RenderMode::none},
      {1, Metric::kerr_schild, RenderMode::none},
      {3, Metric::spherical, RenderMode::none},
      {3, Metric::qspherical, RenderMode::none},
      {3, Metric::kerr_schild, RenderMode::none},
      {3, Metric::qkerr_schild, RenderMode::none},
      {3, Metric::kerr_schild_0, RenderMode::none},
      {0, Metric::minkowski, RenderMode::none},
      {4, Metric::minkowski, RenderMode::none},
  };
  for (const Row& r : table) {
    const ModeChoice c = choose_render_mode(r.dim, r.metric);
    EXPECT_EQ(c.mode, r.mode) << r.dim << "D " << static_cast<int>(r.metric);
    // One line naming the run, so the info log says why.
    EXPECT_EQ(c.reason.find('\n'), std::string::npos);
    EXPECT_EQ(c.reason.rfind(std::to_string(r.dim) + "D ", 0), 0u) << c.reason;
    if (r.mode == RenderMode::none) {
      EXPECT_NE(c.reason.find("off"), std::string::npos) << c.reason;
    }
  }
  EXPECT_NE(choose_render_mode(3, Metric::spherical).reason.find("3D spherical"), std::string::npos);
}

TEST(RenderMode, FromGridConfig) {
  GridConfig g;
  g.metric = Metric::qkerr_schild;
  g.resolution = {64, 32};
  EXPECT_EQ(choose_render_mode(g).mode, RenderMode::meridional_slice);
  g.resolution = {64};
  EXPECT_EQ(choose_render_mode(g).mode, RenderMode::none);
  EXPECT_STREQ(render_mode_name(RenderMode::flat_slice), "flat slice");
}

}  // namespace
}  // namespace helio
