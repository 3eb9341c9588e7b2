#include "compositor/live_tap.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace helio {
namespace {

// A subscriber sees the three documented parts: topic, a header that parses back, the bytes.
// Publishing repeats until the (asynchronous) subscription has reached the publisher.
TEST(LiveTap, PublishesTopicHeaderAndPng) {
  zmq::context_t ctx;
  LiveTap tap(ctx, "inproc://live-tap-test");
  zmq::socket_t sub(ctx, zmq::socket_type::sub);
  sub.set(zmq::sockopt::subscribe, "N_");
  sub.set(zmq::sockopt::rcvtimeo, 20);
  sub.connect("inproc://live-tap-test");

  proto::TapHeader h;
  h.cycle = 9;
  h.prefix = "N_";
  h.missing_ranks = {1};
  const std::vector<std::uint8_t> png{0x89, 'P', 'N', 'G', 0, 1, 2};
  proto::TapHeader other = h;
  other.prefix = "B_";  // filtered out by the subscription

  std::vector<zmq::message_t> parts;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (parts.empty() && std::chrono::steady_clock::now() < deadline) {
    ASSERT_TRUE(tap.publish(other, png));
    ASSERT_TRUE(tap.publish(h, png));
    zmq::message_t m;
    while (sub.recv(m)) {
      parts.push_back(std::move(m));
      if (!parts.back().more()) break;
    }
  }
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0].to_string(), "N_");
  const proto::TapHeaderParse back = proto::parse_tap_header(parts[1].to_string());
  ASSERT_TRUE(back.ok()) << back.error;
  // The tap numbers frames in publishing order; everything else arrives as given.
  EXPECT_GE(back.header.seq, 2u);
  EXPECT_EQ(back.header.seq % 2, 0u) << "h is every second frame published";
  proto::TapHeader numbered = h;
  numbered.seq = back.header.seq;
  EXPECT_EQ(back.header, numbered);
  EXPECT_EQ(std::vector<std::uint8_t>(parts[2].data<std::uint8_t>(), parts[2].data<std::uint8_t>() + parts[2].size()), png);
  EXPECT_GE(tap.published(), 2u);
}

TEST(LiveTap, BindFailureThrows) {
  zmq::context_t ctx;
  LiveTap first(ctx, "inproc://live-tap-twice");
  EXPECT_THROW(LiveTap(ctx, "inproc://live-tap-twice"), zmq::error_t);
}

}  // namespace
}  // namespace helio
