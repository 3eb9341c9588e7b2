#include "tap/tap_options.hpp"

#include <gtest/gtest.h>

namespace helio {
namespace {

TapOptions parse(std::vector<std::string> args) { return parse_tap_options(args); }

TEST(TapOptions, PrintingAndSaving) {
  const TapOptions o = parse({"tcp://127.0.0.1:5701", "--scene", "N_", "--save", "d", "--count", "3", "--timeout", "2.5"});
  ASSERT_TRUE(o.ok()) << o.error;
  EXPECT_EQ(o.endpoint, "tcp://127.0.0.1:5701");
  EXPECT_EQ(o.scene, "N_");
  EXPECT_EQ(o.save, "d");
  EXPECT_EQ(o.count, 3);
  EXPECT_DOUBLE_EQ(o.timeout, 2.5);
  EXPECT_TRUE(o.bind.host.empty()) << "no page without --http";
}

TEST(TapOptions, ThePage) {
  TapOptions o = parse({"tcp://127.0.0.1:5701", "--http", "127.0.0.1:8080", "--keep", "5", "--keep-mib", "3",
                        "--quiet-after", "12"});
  ASSERT_TRUE(o.ok()) << o.error;
  EXPECT_EQ(o.bind.host, "127.0.0.1");
  EXPECT_EQ(o.bind.port, 8080);
  EXPECT_EQ(o.keep.frames_per_scene, 5u);
  EXPECT_EQ(o.keep.max_bytes, std::size_t{3} << 20);
  EXPECT_DOUBLE_EQ(o.quiet_after_s, 12);
  EXPECT_EQ(o.warning, "");

  o = parse({"tcp://127.0.0.1:5701", "--http", "0.0.0.0:8080"});
  EXPECT_FALSE(o.ok());
  EXPECT_NE(o.error.find("--allow-remote"), std::string::npos) << o.error;
  o = parse({"tcp://127.0.0.1:5701", "--http", "0.0.0.0:8080", "--allow-remote"});
  ASSERT_TRUE(o.ok()) << o.error;
  EXPECT_NE(o.warning, "");
}

TEST(TapOptions, MistakesAreNamed) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{}, "no endpoint"},
      {{"a", "b"}, "more than one endpoint"},
      {{"a", "--bogus"}, "--bogus"},
      {{"a", "--count"}, "--count needs a value"},
      {{"a", "--count", "0"}, "--count"},
      {{"a", "--timeout", "-1"}, "--timeout"},
      {{"a", "--keep", "4"}, "--http"},
      {{"a", "--allow-remote"}, "--http"},
      {{"a", "--http", "127.0.0.1:1", "--keep", "0"}, "--keep"},
      {{"a", "--http", "127.0.0.1:1", "--keep", "x"}, "--keep"},
      {{"a", "--http", "127.0.0.1:1", "--keep-mib", "99999999"}, "--keep-mib"},
      {{"a", "--http", "127.0.0.1"}, "--http 127.0.0.1"},
  };
  for (const auto& [args, word] : cases) {
    const TapOptions o = parse(args);
    EXPECT_FALSE(o.ok()) << word;
    EXPECT_NE(o.error.find(word), std::string::npos) << o.error;
  }
  EXPECT_TRUE(parse({"--help"}).help);
}

// An endpoint is a ZeroMQ address: without its transport ZeroMQ says only "Invalid argument".
TEST(TapOptions, EndpointsNeedATransport) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"127.0.0.1:29977", "write tcp://127.0.0.1:29977"},
      {"localhost", "tcp://HOST:PORT"},
      {"http://127.0.0.1:5701", "unknown transport \"http\""},
      {"tcp://", "no address"},
  };
  for (const auto& [endpoint, words] : cases) {
    const TapOptions o = parse({endpoint});
    EXPECT_FALSE(o.ok()) << endpoint;
    EXPECT_NE(o.error.find(words), std::string::npos) << o.error;
  }
  for (const char* fine : {"tcp://127.0.0.1:5701", "ipc:///tmp/tap", "inproc://x"}) EXPECT_TRUE(parse({fine}).ok()) << fine;
  EXPECT_EQ(parse({"tcp://h:1"}).status_every_s, 10);
  EXPECT_EQ(parse({"tcp://h:1", "--status-every", "0"}).status_every_s, 0);
  EXPECT_EQ(parse({"tcp://h:1", "--status-every", "2.5"}).status_every_s, 2.5);
  EXPECT_FALSE(parse({"tcp://h:1", "--status-every", "-1"}).ok());
}

}  // namespace
}  // namespace helio
