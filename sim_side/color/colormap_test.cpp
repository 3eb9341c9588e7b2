#include "sim_side/color/colormap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace helio {
namespace {

using Row = std::array<double, 3>;

// The published table as shipped in data/colormaps, read independently of the generator.
struct CsvTable {
  std::string comment;  // line 1 without the '#'
  std::vector<Row> rows;
};

CsvTable read_csv(const std::string& stem) {
  const std::string path = std::string(HELIO_SOURCE_DIR) + "/data/colormaps/" + stem + ".csv";
  std::ifstream in(path);
  CsvTable table;
  if (!in) {
    ADD_FAILURE() << "cannot open " << path;
    return table;
  }
  std::string line;
  std::getline(in, line);
  EXPECT_TRUE(line.starts_with("#")) << path << ": line 1 is not a comment";
  table.comment = line.substr(1);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream cells(line);
    Row r{};
    cells >> r[0] >> r[1] >> r[2];
    EXPECT_TRUE(static_cast<bool>(cells)) << path << ": bad row '" << line << "'";
    table.rows.push_back(r);
  }
  return table;
}

double channel_error(const Rgb& c, const Row& ref) {
  return std::max({std::abs(c.r - ref[0]), std::abs(c.g - ref[1]), std::abs(c.b - ref[2])});
}

// Piecewise-linear interpolation of a table whose entry i sits at t = i/(N-1).
Row interpolate(const std::vector<Row>& rows, double t) {
  const double x = t * static_cast<double>(rows.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), rows.size() - 2);
  const double f = x - static_cast<double>(i);
  Row r{};
  for (int c = 0; c < 3; ++c) r[c] = rows[i][c] + (rows[i + 1][c] - rows[i][c]) * f;
  return r;
}

// The sixteen names of the reference, in its order.
const std::vector<std::string> k_reference_names = {
    "viridis", "inferno", "plasma", "cool2warm", "gray", "RdBu_r",
    "dusk", "cosmic", "freeze", "apple", "gothic", "sunburst", "voltage", "ocean",
    "fusion", "prinsenvlag"};
const std::vector<std::string> k_cmasher_names(k_reference_names.begin() + 6,
                                               k_reference_names.end());

constexpr double k_tolerance = 0.5 / 255.0;

// The reference's sixteen come first, in its order; a map added as a CSV follows them.
TEST(Colormap, NamesAreTheSixteenOfTheReference) {
  const std::vector<std::string> names = colormap_names();
  ASSERT_GE(names.size(), k_reference_names.size());
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 16), k_reference_names);
  std::string joined;
  for (const std::string& n : names) joined += (joined.empty() ? "" : ", ") + n;
  EXPECT_EQ(colormap_names_joined(), joined);
}

TEST(Colormap, EveryMapMatchesItsFullPublishedTable) {
  std::printf("%-12s %7s %22s\n", "colormap", "entries", "max |error| (1/255)");
  for (const std::string& name : k_reference_names) {
    SCOPED_TRACE(name);
    const CsvTable csv = read_csv(name);
    ASSERT_GE(csv.rows.size(), 2u);
    const Colormap* map = find_colormap(name);
    ASSERT_NE(map, nullptr);
    const double n = static_cast<double>(csv.rows.size() - 1);
    double worst = 0.0;
    for (std::size_t i = 0; i < csv.rows.size(); ++i)
      worst = std::max(worst, channel_error(evaluate(*map, static_cast<double>(i) / n), csv.rows[i]));
    for (std::size_t i = 0; i + 1 < csv.rows.size(); ++i) {
      const double t = (static_cast<double>(i) + 0.5) / n;
      worst = std::max(worst, channel_error(evaluate(*map, t), interpolate(csv.rows, t)));
    }
    std::printf("%-12s %7zu %22.6f\n", name.c_str(), map->entries.size(), worst * 255.0);
    EXPECT_LE(worst, k_tolerance);
  }
}

TEST(Colormap, RdBuReversedMatchesTheElevenColorBrewerAnchors) {
  CsvTable anchors = read_csv("checks/RdBu_anchors");
  ASSERT_EQ(anchors.rows.size(), 11u);
  std::reverse(anchors.rows.begin(), anchors.rows.end());  // ColorBrewer order is red first
  const Colormap* map = find_colormap("RdBu_r");
  ASSERT_NE(map, nullptr);
  double worst = 0.0;
  for (int i = 0; i <= 255; ++i) {
    const double t = i / 255.0;
    worst = std::max(worst, channel_error(evaluate(*map, t), interpolate(anchors.rows, t)));
  }
  std::printf("RdBu_r vs 11 ColorBrewer anchors at i/255: max |error| %.6f /255\n", worst * 255);
  EXPECT_LE(worst, k_tolerance);
  // Dark blue at the low end, the #f7f7f7 anchor at the centre.
  EXPECT_NEAR(evaluate(*map, 0.5).r, 247.0 / 255.0, k_tolerance);
  EXPECT_LT(evaluate(*map, 0.0).r, evaluate(*map, 0.0).b);
}

TEST(Colormap, GrayIsTheIdentityRamp) {
  const Colormap* gray = find_colormap("gray");
  ASSERT_NE(gray, nullptr);
  for (double t : {0.0, 0.001, 0.1234, 0.5, 0.77777, 0.999, 1.0}) {
    const Rgb c = evaluate(*gray, t);
    EXPECT_NEAR(c.r, t, 1e-6);
    EXPECT_NEAR(c.g, t, 1e-6);
    EXPECT_NEAR(c.b, t, 1e-6);
  }
}

TEST(Colormap, CmasherNamesTakeTheOptionalPrefix) {
  for (const std::string& name : k_cmasher_names) {
    const Colormap* bare = find_colormap(name);
    const Colormap* prefixed = find_colormap("cmr." + name);
    ASSERT_NE(bare, nullptr) << name;
    EXPECT_EQ(prefixed, bare) << name;
    EXPECT_EQ(bare->name, name);  // canonical name carries no prefix
    EXPECT_TRUE(bare->cmasher);
  }
  for (std::size_t i = 0; i < 6; ++i) {
    const std::string& name = k_reference_names[i];
    ASSERT_NE(find_colormap(name), nullptr) << name;
    EXPECT_FALSE(find_colormap(name)->cmasher);
    EXPECT_EQ(find_colormap("cmr." + name), nullptr) << "cmr." << name << " is not CMasher's";
  }
}

TEST(Colormap, UnknownNamesReturnNothing) {
  for (const char* name : {"", "cmr.", "rdbu_r", "RDBU_R", "RdBu", "Viridis", "viridis ",
                           " viridis", "cmr.cmr.dusk", "CMR.dusk", "cmr_dusk", "jet", "coolwarm"})
    EXPECT_EQ(find_colormap(name), nullptr) << "'" << name << "'";
}

TEST(Colormap, OutOfRangeAndNanParametersClamp) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const std::string& name : k_reference_names) {
    const Colormap& map = *find_colormap(name);
    const Rgb lo = map.entries.front();
    const Rgb hi = map.entries.back();
    EXPECT_EQ(evaluate(map, -0.5), lo) << name;
    EXPECT_EQ(evaluate(map, -inf), lo) << name;
    EXPECT_EQ(evaluate(map, nan), lo) << name;
    EXPECT_EQ(evaluate(map, 1.5), hi) << name;
    EXPECT_EQ(evaluate(map, inf), hi) << name;
  }
}

TEST(Colormap, SourceAndLicenseComeFromTheCsvComment) {
  for (const Colormap& map : builtin_colormaps()) {
    SCOPED_TRACE(std::string(map.name));
    const CsvTable csv = read_csv(std::string(map.name));
    EXPECT_FALSE(map.source.empty());
    EXPECT_FALSE(map.license.empty());
    EXPECT_NE(csv.comment.find("source: " + std::string(map.source)), std::string::npos);
    EXPECT_NE(csv.comment.find("license: " + std::string(map.license)), std::string::npos);
    if (map.cmasher) {
      EXPECT_NE(map.license.find("BSD-3-Clause"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace helio
