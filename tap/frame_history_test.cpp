#include "tap/frame_history.hpp"

#include <gtest/gtest.h>

namespace helio {
namespace {

proto::TapHeader header(std::uint32_t scene, std::uint64_t cycle) {
  proto::TapHeader h;
  h.scene = scene;
  h.cycle = cycle;
  return h;
}

std::vector<std::uint8_t> png(std::size_t n) { return std::vector<std::uint8_t>(n, 7); }

std::vector<std::uint64_t> cycles(const FrameHistory& h, const std::string& prefix) {
  std::vector<std::uint64_t> out;
  for (const FrameHistory::Scene& s : h.scenes())
    if (s.prefix == prefix)
      for (const auto& f : s.frames) out.push_back(f->header.cycle);
  return out;
}

TEST(FrameHistory, KeepsTheLastFramesOfEachScene) {
  HistoryLimits l;
  l.frames_per_scene = 3;
  FrameHistory h(l);
  std::vector<std::uint64_t> ids;
  for (std::uint64_t c = 0; c < 5; ++c) {
    ids.push_back(h.add("N_", header(0, c), png(10), 1000 + c)->id);
    h.add("B_", header(1, c), png(10), 1000 + c);
  }
  EXPECT_EQ(cycles(h, "N_"), (std::vector<std::uint64_t>{2, 3, 4}));
  EXPECT_EQ(cycles(h, "B_"), (std::vector<std::uint64_t>{2, 3, 4}));
  EXPECT_EQ(h.frame_count(), 6u);
  EXPECT_EQ(h.bytes(), 60u);
  for (std::size_t i = 1; i < ids.size(); ++i) EXPECT_GT(ids[i], ids[i - 1]) << "ids grow in arrival order";
  EXPECT_EQ(h.find(ids[0]), nullptr) << "dropped frames are gone";
  ASSERT_NE(h.find(ids[4]), nullptr);
  EXPECT_EQ(h.find(ids[4])->header.cycle, 4u);
  EXPECT_EQ(h.find(ids[4])->received_ms, 1004);
  EXPECT_EQ(h.find(987654), nullptr);
  EXPECT_EQ(h.ids("N_"), (std::vector<std::uint64_t>{ids[2], ids[3], ids[4]}));
  EXPECT_TRUE(h.ids("X_").empty());
}

// The group's writers finish frames out of order (cycle 7 before 6, as the live page's test
// saw): the newest is the highest cycle of the session, not the last to arrive; a new
// session's frames (a restarted run, cycles from 0 again) are newer than all of the old one's.
TEST(FrameHistory, ALateFrameDoesNotPassForTheNewest) {
  FrameHistory h(HistoryLimits{});
  auto at = [](std::uint64_t session, std::uint64_t cycle) {
    proto::TapHeader x = header(0, cycle);
    x.session = session;
    return x;
  };
  for (std::uint64_t c : {5, 7, 6}) h.add("Jz_", at(1, c), png(4), 0);
  EXPECT_EQ(cycles(h, "Jz_"), (std::vector<std::uint64_t>{5, 6, 7}));
  EXPECT_EQ(h.latest("Jz_")->header.cycle, 7u);
  h.add("Jz_", at(2, 0), png(4), 0);
  EXPECT_EQ(cycles(h, "Jz_"), (std::vector<std::uint64_t>{5, 6, 7, 0}));
  EXPECT_EQ(h.latest("Jz_")->header.session, 2u);
  for (std::uint64_t id : h.ids("Jz_")) EXPECT_NE(h.find(id), nullptr) << "every kept frame is found by its id";
}

// A late frame under the byte bound, its scene the only one: the oldest cycles go, and the
// bound holds (it used to skip the scene whose front was the new frame, and loop for ever).
TEST(FrameHistory, ALateFrameUnderTheByteBoundStillEvicts) {
  HistoryLimits l;
  l.max_bytes = 250;
  FrameHistory h(l);
  auto at = [](std::uint64_t cycle) {
    proto::TapHeader x = header(0, cycle);
    x.session = 1;
    return x;
  };
  h.add("N_", at(5), png(100), 0);
  h.add("N_", at(7), png(100), 0);
  const auto late = h.add("N_", at(4), png(100), 0);
  EXPECT_LE(h.bytes(), 250u);
  EXPECT_EQ(cycles(h, "N_"), (std::vector<std::uint64_t>{5, 7})) << "the late frame is the oldest cycle";
  EXPECT_EQ(h.find(late->id), nullptr);
}

TEST(FrameHistory, ByteBoundDropsTheOldestFramesOfAnyScene) {
  HistoryLimits l;
  l.frames_per_scene = 100;
  l.max_bytes = 250;
  FrameHistory h(l);
  h.add("A_", header(0, 1), png(100), 0);
  h.add("B_", header(1, 1), png(100), 0);
  h.add("A_", header(0, 2), png(100), 0);  // 300 > 250: A_'s cycle 1 (the oldest) goes
  EXPECT_EQ(cycles(h, "A_"), (std::vector<std::uint64_t>{2}));
  EXPECT_EQ(cycles(h, "B_"), (std::vector<std::uint64_t>{1}));
  EXPECT_LE(h.bytes(), l.max_bytes);
  h.add("C_", header(2, 1), png(240), 0);  // only this one fits: the others go, this stays
  EXPECT_EQ(h.frame_count(), 1u);
  EXPECT_EQ(cycles(h, "C_"), (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(h.scenes().size(), 1u) << "scenes without frames are forgotten";
  h.add("C_", header(2, 2), png(1000), 0);  // larger than the bound: kept alone (max_bytes + one frame)
  EXPECT_EQ(cycles(h, "C_"), (std::vector<std::uint64_t>{2}));
  EXPECT_EQ(h.bytes(), 1000u);
}

TEST(FrameHistory, SceneBoundForgetsTheSceneQuietLongest) {
  HistoryLimits l;
  l.max_scenes = 2;
  FrameHistory h(l);
  h.add("A_", header(0, 1), png(1), 0);
  h.add("B_", header(1, 1), png(1), 0);
  h.add("A_", header(0, 2), png(1), 0);  // B_ is now the one updated longest ago
  h.add("C_", header(2, 1), png(1), 0);
  std::vector<std::string> names;
  for (const auto& s : h.scenes()) names.push_back(s.prefix);
  EXPECT_EQ(names, (std::vector<std::string>{"A_", "C_"}));
  EXPECT_EQ(h.frame_count(), 3u);
  EXPECT_EQ(h.bytes(), 3u);
}

TEST(FrameHistory, ScenesComeInSceneOrder) {
  FrameHistory h(HistoryLimits{});
  h.add("a_", header(2, 1), png(1), 0);
  h.add("z_", header(0, 1), png(1), 0);
  h.add("m_", header(1, 1), png(1), 0);
  h.add("b_", header(1, 1), png(1), 0);
  std::vector<std::string> names;
  for (const auto& s : h.scenes()) names.push_back(s.prefix);
  EXPECT_EQ(names, (std::vector<std::string>{"z_", "b_", "m_", "a_"}));
}

TEST(FrameHistory, AFrameOutlivesItsEvictionWhileHeld) {
  HistoryLimits l;
  l.frames_per_scene = 1;
  FrameHistory h(l);
  const FrameHistory::FramePtr held = h.add("N_", header(0, 1), png(5), 0);
  h.add("N_", header(0, 2), png(5), 0);
  EXPECT_EQ(h.find(held->id), nullptr);
  EXPECT_EQ(held->png.size(), 5u) << "a reply still sending it keeps its bytes";
}

TEST(FrameHistory, LimitsMustBePositive) {
  EXPECT_EQ(check_history_limits(HistoryLimits{}), "");
  HistoryLimits l;
  l.frames_per_scene = 0;
  EXPECT_NE(check_history_limits(l), "");
  l = HistoryLimits{};
  l.max_scenes = 0;
  EXPECT_NE(check_history_limits(l), "");
  l = HistoryLimits{};
  l.max_bytes = 0;
  EXPECT_NE(check_history_limits(l), "");
}

}  // namespace
}  // namespace helio
