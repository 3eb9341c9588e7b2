#include "proto/tap_header.hpp"

#include <gtest/gtest.h>

namespace helio::proto {
namespace {

TapHeader sample() {
  TapHeader h;
  h.session = 77;
  h.cycle = 12345678901ull;
  h.time = 3.25;
  h.scene = 2;
  h.prefix = "Bx_";
  h.field = "B\"x\" \\ θ\n";
  h.width = 640;
  h.height = 480;
  h.composite_ms = 1.5;
  h.encode_ms = 0.125;
  h.missing_ranks = {3, 17};
  h.bytes = 98765;
  h.seq = 41;
  return h;
}

// The keys the live-tap contract names, spelled out (not produced by to_json itself).
TEST(TapHeader, JsonHasTheDocumentedKeys) {
  const std::string j = to_json(sample());
  for (const char* key : {"\"session\": 77", "\"cycle\": 12345678901", "\"time\": 3.25", "\"scene\": 2",
                          "\"prefix\": \"Bx_\"", "\"width\": 640", "\"height\": 480",
                          "\"composite_ms\": 1.5", "\"encode_ms\": 0.125",
                          "\"missing_ranks\": [3, 17]", "\"bytes\": 98765", "\"seq\": 41"})
    EXPECT_NE(j.find(key), std::string::npos) << key << " in " << j;
  EXPECT_NE(j.find(R"("field": "B\"x\" \\ θ\n")"), std::string::npos) << j;
}

TEST(TapHeader, RoundTrips) {
  const TapHeaderParse p = parse_tap_header(to_json(sample()));
  ASSERT_TRUE(p.ok()) << p.error;
  EXPECT_EQ(p.header, sample());
}

TEST(TapHeader, UnknownKeysAreSkippedAndEscapesDecoded) {
  const TapHeaderParse p = parse_tap_header(
      R"({"extra": {"a": [1, {"b": null}], "c": true}, "prefix": "\u00e9\/x", "cycle": 5, "missing_ranks": []})");
  ASSERT_TRUE(p.ok()) << p.error;
  EXPECT_EQ(p.header.prefix, "\xc3\xa9/x");
  EXPECT_EQ(p.header.cycle, 5u);
  EXPECT_TRUE(p.header.missing_ranks.empty());
}

TEST(TapHeader, MalformedInputIsAnErrorNotACrash) {
  for (const char* bad : {"", "[1]", "{\"cycle\": -1}", "{\"cycle\": 1.5}", "{\"prefix\": 3}",
                          "{\"cycle\": 1", "{\"cycle\": 1} x", "{\"missing_ranks\": [1,}",
                          "{\"a\": [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]}",
                          "{\"prefix\": \"\\u12\"}"}) {
    const TapHeaderParse p = parse_tap_header(bad);
    EXPECT_FALSE(p.ok()) << bad;
  }
}

}  // namespace
}  // namespace helio::proto
