#include "tap/tap_feed.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace helio {
namespace {

using std::chrono::milliseconds;

proto::TapHeader header(std::uint64_t cycle, std::uint64_t seq, std::vector<std::uint32_t> missing = {}) {
  proto::TapHeader h;
  h.cycle = cycle;
  h.seq = seq;
  h.composite_ms = 1.5;
  h.encode_ms = 4.25;
  h.missing_ranks = std::move(missing);
  return h;
}

FeedSettings settings() {
  FeedSettings s;
  s.instance = "t1";
  s.endpoint = "tcp://127.0.0.1:5701";
  s.quiet_after_s = 5;
  return s;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(TapFeed, AFrameBecomesAnEventWithItsDetails) {
  TapFeed feed(settings());
  feed.add_frame("N_", header(42, 1, {3}), std::vector<std::uint8_t>(9, 1), 5000);
  const FeedWait w = feed.wait_events(0, milliseconds(0));
  ASSERT_EQ(w.events.size(), 1u);
  EXPECT_FALSE(w.resync);
  EXPECT_EQ(w.last_id, w.events[0].id);
  const FeedEvent& e = w.events[0];
  EXPECT_EQ(e.name, "frame");
  for (const char* part : {"\"cycle\": 42", "\"prefix\": \"N_\"", "\"png_bytes\": 9", "\"received_ms\": 5000",
                           "\"missing_ranks\": [3]", "\"composite_ms\": 1.5", "\"encode_ms\": 4.25",
                           "\"url\": \"/frame/1.png?i=t1\"", "\"kept\": [1]", "\"incomplete\": 1"})
    EXPECT_TRUE(contains(e.data, part)) << part << " in " << e.data;
  ASSERT_NE(feed.frame(1), nullptr);
  EXPECT_EQ(feed.frame(1)->png.size(), 9u);
  EXPECT_EQ(feed.status().link, TapLink::connected) << "a frame proves the link";
}

TEST(TapFeed, GapsInTheTapsNumberingCountAsLost) {
  TapFeed feed(settings());
  feed.add_frame("N_", header(1, 7), {}, 1);  // a late subscriber starts anywhere: not a loss
  feed.add_frame("N_", header(2, 8), {}, 2);
  feed.add_frame("N_", header(3, 11), {}, 3);  // 9 and 10 lost
  EXPECT_EQ(feed.status().lost, 2u);
  feed.add_frame("N_", header(4, 1), {}, 4);  // a new compositor numbers from 1
  EXPECT_EQ(feed.status().lost, 2u);
  feed.set_link(TapLink::disconnected, 5);
  feed.add_frame("N_", header(5, 30), {}, 6);  // whoever answers after a reconnect starts anew
  EXPECT_EQ(feed.status().lost, 2u);
  feed.add_frame("N_", header(6, 32), {}, 7);
  EXPECT_EQ(feed.status().lost, 3u);
  EXPECT_TRUE(contains(feed.state_json(8), "\"lost\": 1}")) << "the point after the gap says so";

  FeedSettings some = settings();
  some.count_lost = false;  // --scene: the gaps are the other scenes' frames
  TapFeed filtered(some);
  filtered.add_frame("N_", header(1, 1), {}, 1);
  filtered.add_frame("N_", header(2, 4), {}, 2);
  EXPECT_EQ(filtered.status().lost, 0u);
}

TEST(TapFeed, LinkChangesAndQuietAreStatusEvents) {
  TapFeed feed(settings());
  feed.set_link(TapLink::waiting, 0);  // no change, no event
  EXPECT_TRUE(feed.wait_events(0, milliseconds(0)).events.empty());
  feed.set_link(TapLink::connected, 1000);
  feed.tick(5999);  // 4.999 s of the 5 allowed
  FeedWait w = feed.wait_events(0, milliseconds(0));
  ASSERT_EQ(w.events.size(), 1u);
  EXPECT_EQ(w.events[0].name, "status");
  EXPECT_TRUE(contains(w.events[0].data, "\"link\": \"connected\"")) << w.events[0].data;
  EXPECT_FALSE(feed.status().quiet);
  feed.tick(6000);
  EXPECT_TRUE(feed.status().quiet);
  w = feed.wait_events(w.last_id, milliseconds(0));
  ASSERT_EQ(w.events.size(), 1u);
  EXPECT_TRUE(contains(w.events[0].data, "\"quiet\": true")) << w.events[0].data;
  feed.tick(9000);  // already said
  EXPECT_TRUE(feed.wait_events(w.last_id, milliseconds(0)).events.empty());
  feed.add_frame("N_", header(1, 1), {}, 9500);
  EXPECT_FALSE(feed.status().quiet);
  feed.set_link(TapLink::disconnected, 9600);
  EXPECT_EQ(feed.status().link, TapLink::disconnected);
  EXPECT_EQ(feed.status().link_since_ms, 9600);
  feed.tick(100000);  // a stopped compositor is not "quiet"
  EXPECT_FALSE(feed.status().quiet);
}

TEST(TapFeed, AStreamThatFellBehindResyncs) {
  FeedSettings s = settings();
  s.event_backlog = 4;
  TapFeed feed(s);
  for (std::uint64_t c = 0; c < 10; ++c) feed.add_frame("N_", header(c, c + 1), {}, 1);
  FeedWait w = feed.wait_events(2, milliseconds(0));
  EXPECT_TRUE(w.resync);
  EXPECT_EQ(w.last_id, 10u);
  w = feed.wait_events(6, milliseconds(0));  // 7..10 still held
  EXPECT_FALSE(w.resync);
  ASSERT_EQ(w.events.size(), 4u);
  EXPECT_EQ(w.events.front().id, 7u);
  EXPECT_TRUE(feed.wait_events(99, milliseconds(0)).resync) << "an id this feed never gave out";
}

TEST(TapFeed, WaitingEndsWhenAFrameArrives) {
  TapFeed feed(settings());
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_TRUE(feed.wait_events(0, milliseconds(30)).events.empty());
  EXPECT_GE(std::chrono::steady_clock::now() - t0, milliseconds(25)) << "waits when nothing happens";
  std::thread producer([&] {
    std::this_thread::sleep_for(milliseconds(50));
    feed.add_frame("N_", header(1, 1), {}, 1);
  });
  const auto t1 = std::chrono::steady_clock::now();
  const FeedWait w = feed.wait_events(0, std::chrono::seconds(20));
  const auto waited = std::chrono::steady_clock::now() - t1;
  producer.join();
  EXPECT_EQ(w.events.size(), 1u);
  EXPECT_LT(waited, std::chrono::seconds(10)) << "woken by the frame, not by the timeout";
}

TEST(TapFeed, StateHoldsScenesPointsAndLimits) {
  FeedSettings s = settings();
  s.limits.frames_per_scene = 2;
  s.timing_points = 3;
  TapFeed feed(s);
  for (std::uint64_t c = 0; c < 4; ++c) {
    feed.add_frame("N_", header(c, 2 * c + 1), std::vector<std::uint8_t>(3), 100 + c);
    feed.add_frame("B_", header(c, 2 * c + 2), std::vector<std::uint8_t>(4), 100 + c);
  }
  const std::string j = feed.state_json(777);
  for (const char* part : {"\"instance\": \"t1\"", "\"endpoint\": \"tcp://127.0.0.1:5701\"",
                           "\"frames_per_scene\": 2", "\"kept_bytes\": 14", "\"now_ms\": 777", "\"frames\": 8"})
    EXPECT_TRUE(contains(j, part)) << part << " in " << j;
  // Two frames per scene kept (ids 5..8), three points (frames 6..8).
  for (int id = 1; id <= 8; ++id) EXPECT_EQ(contains(j, "\"id\": " + std::to_string(id) + ","), id >= 5) << id;
  for (int id = 1; id <= 8; ++id) EXPECT_EQ(contains(j, "\"frame_id\": " + std::to_string(id) + ","), id >= 6) << id;
}

// A stream starts from a state and goes on after the last event that state includes.
TEST(TapFeed, StateSaysWhichEventsItIncludes) {
  TapFeed feed(settings());
  feed.add_frame("N_", header(1, 1), {}, 1);
  feed.add_frame("N_", header(2, 2), {}, 2);
  std::uint64_t last = 0;
  const std::string j = feed.state_json(3, &last);
  EXPECT_EQ(last, feed.wait_events(0, milliseconds(0)).last_id);
  EXPECT_TRUE(contains(j, "\"cycle\": 2"));
  EXPECT_TRUE(feed.wait_events(last, milliseconds(0)).events.empty());
  feed.add_frame("N_", header(3, 3), {}, 4);
  const FeedWait w = feed.wait_events(last, milliseconds(0));
  ASSERT_EQ(w.events.size(), 1u);
  EXPECT_TRUE(contains(w.events[0].data, "\"cycle\": 3"));
}

}  // namespace
}  // namespace helio
