#include "sim_side/frame/frame_setup.hpp"

#include <gtest/gtest.h>

#include <string>

#include "sim_side/frame/frame_order.hpp"

namespace helio {
namespace {

// A run on a 3D box or a 2D plane with `render` appended to its [render] table (and any
// tables after it).
Config config_of(bool three_d, const std::string& render) {
  std::string text = three_d ? "[grid]\nresolution = [16, 16, 16]\nextent = [[-1.0, 1.0], [-1.0, 1.0], [-1.0, 1.0]]\n"
                             : "[grid]\nresolution = [32, 16]\nextent = [[0.0, 2.0], [0.0, 1.0]]\n";
  text += "[render]\nenable = true\ninterval = 1\nwidth = 64\nheight = 64\n" + render +
          "\n[[render.scene]]\nfield = \"N\"\n";
  const LoadResult r = load_config_string(text, "frame_setup_test");
  for (const Diagnostic& d : r.diagnostics)
    if (d.severity == Severity::error) ADD_FAILURE() << format(d, "frame_setup_test");
  return r.config;
}

std::string error_key(const FrameSetupResult& r) { return r.error ? r.error->key : ""; }

TEST(FrameSetup, DomeFrameHasOneDefinition) {
  const FrameKind cam3 = frame_kind(config_of(true, "[render.camera]\nmode = \"dome\""));
  EXPECT_TRUE(cam3.dome);
  EXPECT_EQ(cam3.composite, proto::CompositeMode::abuffer);
  const FrameKind dome2 = frame_kind(config_of(false, "axes = true\n[render.dome]\nenable = true"));
  EXPECT_TRUE(dome2.dome);
  EXPECT_EQ(dome2.composite, proto::CompositeMode::ordered);  // 2D tiles are disjoint
  EXPECT_FALSE(dome2.axes);  // a dome master has no axes
  // [render.dome] belongs to 2D runs: on a 3D grid the frame is an ordinary volume.
  const FrameKind vol = frame_kind(config_of(true, "axes = true\n[render.dome]\nenable = true"));
  EXPECT_FALSE(vol.dome);
  EXPECT_EQ(vol.composite, proto::CompositeMode::ordered);
  EXPECT_TRUE(vol.axes);
}

TEST(FrameSetup, EachKindResolvesItsView) {
  const FrameSetupResult v = resolve_frame_setup(config_of(true, ""), 0.0);
  ASSERT_FALSE(v.error) << error_key(v);
  EXPECT_TRUE(v.setup.volume && !v.setup.dome && !v.setup.slice);
  const FrameSetupResult d = resolve_frame_setup(config_of(true, "[render.camera]\nmode = \"dome\""), 0.0);
  ASSERT_FALSE(d.error) << error_key(d);
  EXPECT_TRUE(d.setup.dome && !d.setup.volume && !d.setup.slice);
  const FrameSetupResult s = resolve_frame_setup(config_of(false, ""), 0.0);
  ASSERT_FALSE(s.error) << error_key(s);
  EXPECT_TRUE(s.setup.slice && !s.setup.volume && !s.setup.dome);
}

TEST(FrameSetup, TheMovingViewMovesTheRegionOnce) {
  const Config c = config_of(true, "[render.moving_view]\nvelocity = [0.5, 0.0, 0.0]\nstart_time = 1.0");
  const FrameSetupResult r = resolve_frame_setup(c, 3.0);
  ASSERT_FALSE(r.error) << error_key(r);
  EXPECT_DOUBLE_EQ(r.setup.pan[0], 1.0);
  EXPECT_DOUBLE_EQ(r.setup.region.lo[0], -1.0);        // the region as configured
  EXPECT_DOUBLE_EQ(r.setup.volume->region.lo[0], 0.0);  // the marched one, moved
}

// Every data-independent mistake is found while setting the frame up, naming its key.
TEST(FrameSetup, ChecksNameTheirKeys) {
  EXPECT_EQ(error_key(resolve_frame_setup(
                config_of(true, "[render.camera]\nmode = \"perspective\"\nposition = [0.0, 0.0, 5.0]\n"
                                "look_at = [0.0, 0.0, 0.0]\nup = [0.0, 0.0, 1.0]"),
                0.0)),
            "render.camera.up");
  EXPECT_EQ(error_key(resolve_frame_setup(
                config_of(false, "[render.dome]\nenable = true\nprojection = \"gnomonic\""), 0.0)),
            "render.dome.fov");
  EXPECT_EQ(error_key(resolve_frame_setup(config_of(true, "[render.volume]\nstep_size = 1e-9"), 0.0)),
            "render.volume.step_size");
  EXPECT_EQ(error_key(resolve_frame_setup(config_of(true, "[render.extent]\nx1 = [5.0, 6.0]"), 0.0)),
            "render.extent.x1");
  EXPECT_EQ(error_key(resolve_frame_setup(
                config_of(true, "[render.camera]\nposition = [0.5, 0.5, 0.5]\nlook_at = [0.5, 0.5, 0.5]"), 0.0)),
            "render.camera.position");
}

TEST(FrameSetup, OrderIsVisibilityForVolumesAndIndexOtherwise) {
  const std::vector<CellBox> boxes = {CellBox{{0, 0, 0}, {8, 16, 16}}, CellBox{{8, 0, 0}, {8, 16, 16}}};
  // The eye on +x: the block at high x is in front.
  const FrameSetupResult v = resolve_frame_setup(
      config_of(true, "[render.camera]\nposition = [5.0, 0.0, 0.0]\nlook_at = [0.0, 0.0, 0.0]\nup = [0.0, 0.0, 1.0]"),
      0.0);
  ASSERT_FALSE(v.error) << error_key(v);
  const FrameOrder o = frame_order(v.setup, boxes);
  ASSERT_TRUE(o.error.empty()) << o.error;
  EXPECT_EQ(o.position, (std::vector<std::uint32_t>{1, 0}));
  const FrameSetupResult d = resolve_frame_setup(config_of(true, "[render.camera]\nmode = \"dome\""), 0.0);
  EXPECT_EQ(frame_order(d.setup, boxes).position, (std::vector<std::uint32_t>{0, 1}));
}

// render.fit_frame shrinks a 2D frame to what the slice draws and leaves everything else.
TEST(FrameSetup, FitFrameShrinksTwoDFramesToWhatTheyDraw) {
  std::string note;
  // The 2 x 1 plane in a 64 x 64 frame: 64 x 32, and the view then needs no widening.
  const Config flat = with_fitted_frame(config_of(false, "fit_frame = true"), &note);
  EXPECT_EQ(flat.render.width, 64);
  EXPECT_EQ(flat.render.height, 32);
  EXPECT_NE(note.find("64 x 32"), std::string::npos) << note;
  const FrameSetupResult fs = resolve_frame_setup(flat, 0.0);
  ASSERT_FALSE(fs.error);
  ASSERT_TRUE(fs.setup.slice);
  EXPECT_DOUBLE_EQ(fs.setup.slice->window.lo[1], 0.0);
  EXPECT_DOUBLE_EQ(fs.setup.slice->window.hi[1], 1.0);
  // A crop narrower than tall shrinks the width instead.
  const Config tall = with_fitted_frame(config_of(false, "fit_frame = true\n[render.extent]\nx1 = [0.0, 0.25]"));
  EXPECT_EQ(tall.render.width, 16);
  EXPECT_EQ(tall.render.height, 64);
  // Off, a dome master, a 3D box: unchanged and nothing said.
  for (const Config& c : {config_of(false, ""), config_of(false, "fit_frame = true\n[render.dome]\nenable = true"),
                          config_of(true, "fit_frame = true")}) {
    note.clear();
    const Config f = with_fitted_frame(c, &note);
    EXPECT_EQ(f.render.width, 64);
    EXPECT_EQ(f.render.height, 64);
    EXPECT_TRUE(note.empty()) << note;
  }
}

// The half disk of a meridional slice is half as wide as tall.
TEST(FrameSetup, FitFrameMakesAHalfDiskHalfAsWide) {
  const std::string text =
      "[grid]\nresolution = [32, 32]\nextent = [[1.0, 20.0], [0.0, 3.141592653589793]]\n"
      "[grid.metric]\nmetric = \"qspherical\"\n"
      "[render]\nenable = true\ninterval = 1\nwidth = 200\nheight = 300\nmirror = false\nfit_frame = true\n"
      "[[render.scene]]\nfield = \"N\"\n";
  const LoadResult r = load_config_string(text, "frame_setup_test");
  for (const Diagnostic& d : r.diagnostics) ASSERT_NE(d.severity, Severity::error) << format(d, "frame_setup_test");
  const Config f = with_fitted_frame(r.config);
  EXPECT_EQ(f.render.width, 150);
  EXPECT_EQ(f.render.height, 300);
  Config mirrored = r.config;
  mirrored.render.mirror = true;  // the full disk: square, within 200 x 300
  const Config g = with_fitted_frame(mirrored);
  EXPECT_EQ(g.render.width, 200);
  EXPECT_EQ(g.render.height, 200);
}

}  // namespace
}  // namespace helio
