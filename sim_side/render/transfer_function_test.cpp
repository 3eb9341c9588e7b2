#include "sim_side/render/transfer_function.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace helio {
namespace {

const double k_nan = std::numeric_limits<double>::quiet_NaN();
const double k_inf = std::numeric_limits<double>::infinity();

const Colormap& map_named(const char* name) {
  const Colormap* m = find_colormap(name);
  EXPECT_NE(m, nullptr) << name;
  return m ? *m : builtin_colormaps().front();
}

TEST(Normalization, LinearIsTheAffineMapOfTheRange) {
  const ValueNormalization n = make_normalization(2.0, 6.0, false);
  EXPECT_DOUBLE_EQ(normalize(n, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(normalize(n, 3.0), 0.25);
  EXPECT_DOUBLE_EQ(normalize(n, 4.5), 0.625);
  EXPECT_DOUBLE_EQ(normalize(n, 6.0), 1.0);
  EXPECT_EQ(normalize(n, 1.0), 0.0);  // clamped below
  EXPECT_EQ(normalize(n, 1e300), 1.0);
  EXPECT_EQ(normalize(n, -2.0), 0.0);
  EXPECT_DOUBLE_EQ(normalize_value(5.0, -5.0, 5.0, false), 1.0);
  EXPECT_DOUBLE_EQ(normalize_value(0.0, -5.0, 5.0, false), 0.5);
}

TEST(Normalization, LogSpacesDecadesEvenly) {
  const ValueNormalization n = make_normalization(0.1, 100.0, true);  // three decades
  EXPECT_NEAR(normalize(n, 0.1), 0.0, 1e-15);
  EXPECT_NEAR(normalize(n, 1.0), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(normalize(n, 10.0), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(normalize(n, 100.0), 1.0, 1e-15);
  EXPECT_NEAR(normalize(n, std::sqrt(10.0)), 0.5, 1e-15);
  EXPECT_EQ(normalize(n, 0.01), 0.0);
  EXPECT_EQ(normalize(n, 1e6), 1.0);
  EXPECT_NEAR(normalize_value(1e3, 1.0, 1e6, true), 0.5, 1e-15);
}

TEST(Normalization, NonFiniteAndNonPositiveValuesNeverGiveNan) {
  for (bool log : {false, true}) {
    const ValueNormalization n = make_normalization(0.5, 8.0, log);
    EXPECT_EQ(normalize(n, k_nan), 0.0) << log;
    EXPECT_EQ(normalize(n, -k_inf), 0.0) << log;
    EXPECT_EQ(normalize(n, k_inf), 1.0) << log;
  }
  const ValueNormalization n = make_normalization(0.5, 8.0, true);
  EXPECT_EQ(normalize(n, 0.0), 0.0);
  EXPECT_EQ(normalize(n, -0.0), 0.0);
  EXPECT_EQ(normalize(n, -3.0), 0.0);
  EXPECT_EQ(normalize(n, std::numeric_limits<double>::denorm_min()), 0.0);
}

TEST(Normalization, DegenerateRangesMapToZeroNotNan) {
  // Config validation rejects these; the mapping must still stay finite.
  const ValueNormalization ranges[] = {
      make_normalization(1.0, 1.0, false), make_normalization(3.0, 1.0, false),
      make_normalization(0.0, 10.0, true), make_normalization(-1.0, 10.0, true),
      make_normalization(k_nan, 1.0, false), make_normalization(0.0, k_inf, false)};
  for (const ValueNormalization& n : ranges) {
    EXPECT_EQ(n.scale, 0.0);
    for (double v : {-k_inf, -1.0, 0.0, 0.5, 1.0, 10.0, k_inf, k_nan}) {
      EXPECT_EQ(normalize(n, v), 0.0) << v;
    }
  }
}

TEST(AlphaRamp, SinglePointIsConstant) {
  const std::vector<AlphaPoint> ramp = {{0.3, 0.4}};
  for (double t : {0.0, 0.2, 0.3, 0.31, 1.0}) EXPECT_DOUBLE_EQ(ramp_alpha(ramp, t), 0.4) << t;
}

TEST(AlphaRamp, LinearBetweenPointsAndClampedOutside) {
  const std::vector<AlphaPoint> ramp = {{0.2, 0.1}, {0.6, 0.5}};
  EXPECT_DOUBLE_EQ(ramp_alpha(ramp, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(ramp_alpha(ramp, 0.2), 0.1);
  EXPECT_NEAR(ramp_alpha(ramp, 0.4), 0.3, 1e-15);
  EXPECT_NEAR(ramp_alpha(ramp, 0.5), 0.4, 1e-15);
  EXPECT_DOUBLE_EQ(ramp_alpha(ramp, 0.6), 0.5);
  EXPECT_DOUBLE_EQ(ramp_alpha(ramp, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(ramp_alpha(ramp, k_nan), 0.1);  // NaN reads as t = 0

  // The reference's example ramp.
  const std::vector<AlphaPoint> example = {{0.0, 0.0}, {0.2, 0.15}, {1.0, 0.6}};
  EXPECT_NEAR(ramp_alpha(example, 0.1), 0.075, 1e-15);
  EXPECT_NEAR(ramp_alpha(example, 0.6), 0.375, 1e-15);
}

TEST(AlphaRamp, DuplicatePositionsMakeAStep) {
  const std::vector<AlphaPoint> ramp = {{0.0, 0.0}, {0.5, 0.0}, {0.5, 0.8}, {1.0, 0.8}};
  EXPECT_EQ(ramp_alpha(ramp, 0.25), 0.0);
  EXPECT_EQ(ramp_alpha(ramp, std::nextafter(0.5, 0.0)), 0.0);
  EXPECT_DOUBLE_EQ(ramp_alpha(ramp, 0.5), 0.8);  // the later point wins at the step
  EXPECT_DOUBLE_EQ(ramp_alpha(ramp, std::nextafter(0.5, 1.0)), 0.8);
  EXPECT_DOUBLE_EQ(ramp_alpha(ramp, 0.9), 0.8);
}

TEST(AlphaRamp, EmptyRampIsOpaque) { EXPECT_EQ(ramp_alpha({}, 0.5), 1.0); }

TEST(OpacityCorrection, ReferenceStepKeepsTheRampAlpha) {
  EXPECT_DOUBLE_EQ(reference_step(400.0 * std::sqrt(3.0)), std::sqrt(3.0));
  for (double a : {1e-9, 0.01, 0.15, 0.5, 0.6, 0.99, 0.999999})
    EXPECT_NEAR(corrected_alpha(a, 1.0), a, 1e-15 * std::max(a, 1e-3)) << a;
}

TEST(OpacityCorrection, TwoHalfStepsEqualOneFullStep) {
  for (double a : {1e-9, 0.01, 0.15, 0.5, 0.6, 0.99, 0.999999}) {
    const double c = corrected_alpha(a, 0.5);
    EXPECT_NEAR(1.0 - (1.0 - c) * (1.0 - c), a, 1e-14) << a;
    // and the other way: one double step = two reference steps
    EXPECT_NEAR(corrected_alpha(a, 2.0), 1.0 - (1.0 - a) * (1.0 - a), 1e-14) << a;
  }
  EXPECT_NEAR(corrected_alpha(0.5, 2.0), 0.75, 1e-15);
  EXPECT_NEAR(corrected_alpha(0.75, 0.5), 0.5, 1e-15);
  // Tiny alphas keep their relative accuracy: 1 - (1 - a)^r ~ r a.
  EXPECT_NEAR(corrected_alpha(1e-12, 3.0), 3e-12, 1e-21);
}

TEST(OpacityCorrection, MonotoneInStepLength) {
  for (double a : {0.001, 0.2, 0.7, 0.99}) {
    double previous = 0.0;
    for (double r = 1.0 / 64.0; r <= 64.0; r *= 2.0) {
      const double c = corrected_alpha(a, r);
      // Strictly increasing until it saturates at 1 in double precision.
      if (previous < 1.0) {
        EXPECT_GT(c, previous) << "a=" << a << " r=" << r;
      } else {
        EXPECT_EQ(c, 1.0) << "a=" << a << " r=" << r;
      }
      EXPECT_LE(c, 1.0);
      previous = c;
    }
  }
  // Fine steps in ds: never decreasing.
  double previous = 0.0;
  for (int i = 1; i <= 10000; ++i) {
    const double c = corrected_alpha(0.4, i * 1e-3);
    EXPECT_GE(c, previous) << i;
    previous = c;
  }
}

TEST(OpacityCorrection, EdgeCasesStayInRange) {
  for (double r : {1e-300, 1e-6, 0.5, 1.0, 7.0, 1e6, 1e300, k_inf}) {
    EXPECT_EQ(corrected_alpha(1.0, r), 1.0) << r;
    EXPECT_EQ(corrected_alpha(0.0, r), 0.0) << r;
    const double c = corrected_alpha(0.3, r);
    EXPECT_GE(c, 0.0) << r;
    EXPECT_LE(c, 1.0) << r;
  }
  EXPECT_EQ(corrected_alpha(0.3, 1e300), 1.0);
  EXPECT_EQ(corrected_alpha(0.3, k_inf), 1.0);
  EXPECT_GT(corrected_alpha(0.3, 1e-300), 0.0);
  EXPECT_NEAR(corrected_alpha(0.3, 1e-300), -std::log(0.7) * 1e-300, 1e-310);
  for (double r : {0.0, -1.0, -k_inf, k_nan}) EXPECT_EQ(corrected_alpha(0.3, r), 0.0) << r;
  EXPECT_EQ(corrected_alpha(k_nan, 1.0), 0.0);
  EXPECT_EQ(corrected_alpha(-0.5, 1.0), 0.0);
  EXPECT_EQ(corrected_alpha(1.5, 1.0), 1.0);
}

TEST(OpacityCorrection, MarchedOpacityDoesNotDependOnTheStep) {
  // A uniform slab of three reference steps, marched with ds0 and with ds0/8 through the LUT:
  // the same total opacity, which is what lets images converge as `samples` grows.
  const std::vector<AlphaPoint> ramp = {{0.0, 0.05}, {1.0, 0.6}};
  const Colormap& map = map_named("viridis");
  const double t = 0.7;
  auto marched = [&](double ratio, int steps) {
    const std::vector<Rgba> lut = build_volume_lut(map, ramp, 256, ratio);
    double transmitted = 1.0;
    for (int i = 0; i < steps; ++i) transmitted *= 1.0 - lookup(lut, t).a;
    return 1.0 - transmitted;
  };
  const double a = ramp_alpha(ramp, t);
  const double expected = 1.0 - std::pow(1.0 - a, 3.0);
  EXPECT_NEAR(marched(1.0, 3), expected, 1e-6);
  EXPECT_NEAR(marched(1.0 / 8.0, 24), expected, 1e-6);
}

TEST(Lut, EndpointsAreTheColormapEndsForEverySize) {
  const std::vector<AlphaPoint> ramp = {{0.0, 0.0}, {0.2, 0.15}, {1.0, 0.6}};
  for (const char* name : {"viridis", "RdBu_r", "cool2warm", "fusion"}) {
    const Colormap& map = map_named(name);
    for (int n : {2, 256, 4096}) {
      SCOPED_TRACE(std::string(name) + " n_lut=" + std::to_string(n));
      const std::vector<Rgba> lut = build_lut(map, ramp, n);
      ASSERT_EQ(lut.size(), static_cast<std::size_t>(n));
      const Rgb lo = map.entries.front();
      const Rgb hi = map.entries.back();
      EXPECT_EQ((Rgba{lo.r, lo.g, lo.b, 0.0f}), lut.front());
      EXPECT_EQ((Rgba{hi.r, hi.g, hi.b, 0.6f}), lut.back());
      for (int k = 0; k < n; k += std::max(1, n / 37)) {
        const double t = static_cast<double>(k) / (n - 1);
        const Rgb c = evaluate(map, t);
        EXPECT_EQ((Rgba{c.r, c.g, c.b, static_cast<float>(ramp_alpha(ramp, t))}), lut[k]) << k;
      }
    }
  }
}

TEST(Lut, TooFewEntriesBecomeTwo) {
  EXPECT_EQ(build_lut(map_named("gray"), {}, 1).size(), 2u);
  EXPECT_EQ(build_lut(map_named("gray"), {}, -5).size(), 2u);
}

TEST(Lut, VolumeLutFoldsTheCorrectionIntoAlphaOnly) {
  const std::vector<AlphaPoint> ramp = {{0.0, 0.0}, {0.3, 0.1}, {1.0, 0.7}};
  const Colormap& map = map_named("inferno");
  const std::vector<Rgba> base = build_lut(map, ramp, 256);
  EXPECT_EQ(build_volume_lut(map, ramp, 256, 1.0), base);
  const double ratio = 0.37;
  const std::vector<Rgba> frame = build_volume_lut(map, ramp, 256, ratio);
  ASSERT_EQ(frame.size(), base.size());
  for (std::size_t k = 0; k < base.size(); ++k) {
    EXPECT_EQ(frame[k].r, base[k].r);
    EXPECT_EQ(frame[k].g, base[k].g);
    EXPECT_EQ(frame[k].b, base[k].b);
    EXPECT_EQ(frame[k].a, static_cast<float>(corrected_alpha(base[k].a, ratio))) << k;
  }
  EXPECT_LT(frame.back().a, base.back().a);  // a shorter step is more transparent
}

TEST(Lut, SliceLutIsOpaqueColormap) {
  const Colormap& map = map_named("cmr.ocean");
  const std::vector<Rgba> lut = build_slice_lut(map, 64);
  ASSERT_EQ(lut.size(), 64u);
  for (std::size_t k = 0; k < lut.size(); ++k) {
    const Rgb c = evaluate(map, static_cast<double>(k) / 63.0);
    EXPECT_EQ((Rgba{c.r, c.g, c.b, 1.0f}), lut[k]) << k;
  }
}

TEST(Lut, LookupInterpolatesBetweenEntries) {
  const std::vector<Rgba> lut = {{0.0f, 1.0f, 0.2f, 0.0f}, {1.0f, 0.0f, 0.4f, 0.5f},
                                 {0.5f, 0.5f, 0.6f, 1.0f}};
  EXPECT_EQ(lookup(lut, 0.0), lut[0]);
  EXPECT_EQ(lookup(lut, 0.5), lut[1]);
  EXPECT_EQ(lookup(lut, 1.0), lut[2]);
  const Rgba q = lookup(lut, 0.125);  // a quarter of the way from entry 0 to entry 1
  EXPECT_FLOAT_EQ(q.r, 0.25f);
  EXPECT_FLOAT_EQ(q.g, 0.75f);
  EXPECT_FLOAT_EQ(q.b, 0.25f);
  EXPECT_FLOAT_EQ(q.a, 0.125f);
  const Rgba m = lookup(lut, 0.75);
  EXPECT_FLOAT_EQ(m.r, 0.75f);
  EXPECT_FLOAT_EQ(m.a, 0.75f);
  EXPECT_EQ(lookup(lut, -1.0), lut[0]);
  EXPECT_EQ(lookup(lut, k_nan), lut[0]);
  EXPECT_EQ(lookup(lut, 2.0), lut[2]);
  EXPECT_EQ(lookup(lut, k_inf), lut[2]);
  EXPECT_EQ(lookup({}, 0.5), Rgba{});
}

TEST(Lut, GraySliceLookupByValueIsAnalytic) {
  // gray is the identity ramp, so colour = normalized value exactly, for any LUT size.
  const Colormap& gray = map_named("gray");
  for (int n : {2, 256, 4096}) {
    const std::vector<Rgba> lut = build_slice_lut(gray, n);
    const ValueNormalization lin = make_normalization(-1.0, 3.0, false);
    const ValueNormalization log = make_normalization(1.0, 1e4, true);
    EXPECT_NEAR(lookup_value(lut, lin, 0.0).r, 0.25, 1e-6) << n;
    EXPECT_NEAR(lookup_value(lut, lin, 2.2).g, 0.8, 1e-6) << n;
    EXPECT_NEAR(lookup_value(lut, log, 10.0).b, 0.25, 1e-6) << n;
    EXPECT_NEAR(lookup_value(lut, log, 1e3).r, 0.75, 1e-6) << n;
    EXPECT_EQ(lookup_value(lut, log, -1.0), lut.front()) << n;
    EXPECT_EQ(lookup_value(lut, log, k_nan), lut.front()) << n;
    EXPECT_EQ(lookup_value(lut, log, k_inf), lut.back()) << n;
    EXPECT_EQ(lookup_value(lut, lin, 0.0).a, 1.0f);
  }
}

}  // namespace
}  // namespace helio
