#include "compositor/frame_assembler.hpp"

#include <gtest/gtest.h>

namespace helio {
namespace {

using namespace std::chrono_literals;

const Clock::time_point t0 = Clock::time_point{} + 1000s;

SessionShape shape(std::uint32_t ranks, std::uint32_t scenes = 2, Clock::duration timeout = 2s) {
  SessionShape s;
  s.sim_ranks = ranks;
  s.region_width = 8;
  s.region_height = 6;
  s.encoding = proto::PixelEncoding::rgba8;
  s.scenes = scenes;
  s.frame_timeout = timeout;
  return s;
}

proto::Tile header(std::uint64_t session, std::uint64_t cycle, std::uint32_t scene,
                   std::uint32_t sim_rank, std::uint32_t position) {
  proto::Tile t;
  t.session_id = session;
  t.cycle = cycle;
  t.scene_index = scene;
  t.sim_rank = sim_rank;
  t.order_position = position;
  t.canvas_width = 8;
  t.canvas_height = 6;
  t.sim_time = 0.5;
  return t;
}

// A one-pixel tile whose alpha identifies it, so tests can see which tile was kept.
FloatTile marked(float alpha) {
  FloatTile t = transparent_tile({1, 1, 1, 1});
  t.rgba = {0, 0, 0, alpha};
  return t;
}

proto::FrameOverlay overlay(std::uint64_t session, std::uint64_t cycle, std::uint32_t scene) {
  proto::FrameOverlay o;
  o.session_id = session;
  o.cycle = cycle;
  o.scene_index = scene;
  o.sim_time = 1.25;
  return o;
}

AssemblerLimits limits(std::uint32_t rank, std::uint32_t k) {
  AssemblerLimits l;
  l.rank = rank;
  l.compositors = k;
  l.max_held = 3;
  l.hold_for = 5s;
  return l;
}

// 5 positions on 2 ranks: rank 1 owns positions 3 and 4. Its run is complete exactly when
// both arrived (in any order), and position 1 is refused as another rank's.
TEST(FrameAssembler, RunCompletenessFollowsTheOwnedPositions) {
  FrameAssembler a(limits(1, 2));
  a.begin_session(7, shape(5), t0);
  AddOutcome first = a.add_tile(header(7, 10, 0, 4, 4), marked(0.4f), 100, t0);
  EXPECT_EQ(first.verdict, Verdict::accepted);
  EXPECT_TRUE(first.frame_created);
  EXPECT_FALSE(first.run_completed);
  EXPECT_FALSE(a.run_complete({7, 10, 0}));
  AddOutcome other = a.add_tile(header(7, 10, 0, 1, 1), marked(0.1f), 100, t0);
  EXPECT_EQ(other.verdict, Verdict::not_mine);
  EXPECT_NE(other.message.find("compositor rank 0"), std::string::npos) << other.message;
  AddOutcome second = a.add_tile(header(7, 10, 0, 3, 3), marked(0.3f), 50, t0 + 1ms);
  EXPECT_EQ(second.verdict, Verdict::accepted);
  EXPECT_FALSE(second.frame_created);
  EXPECT_TRUE(second.run_completed);
  EXPECT_TRUE(a.run_complete({7, 10, 0}));

  // Taken in visibility order (position 3 first), although position 4 arrived first.
  AssembledFrame f = a.take({7, 10, 0});
  ASSERT_TRUE(f.known);
  ASSERT_EQ(f.tiles.size(), 2u);
  EXPECT_FLOAT_EQ(f.tiles[0].rgba[3], 0.3f);
  EXPECT_FLOAT_EQ(f.tiles[1].rgba[3], 0.4f);
  EXPECT_EQ(f.sim_ranks, (std::vector<std::uint32_t>{3, 4}));
  EXPECT_EQ(f.run_size, 2u);
  EXPECT_EQ(f.bytes, 150u);
  EXPECT_EQ(a.frame_count(), 0u);
}

// The root's frame is ready only with its own run, the overlay and a completion report from
// every other rank that owns positions.
TEST(FrameAssembler, RootReadinessNeedsOverlayAndEveryRank) {
  FrameAssembler a(limits(0, 3));
  a.begin_session(1, shape(6), t0);  // runs [0,2) [2,4) [4,6)
  const FrameKey k{1, 3, 1};
  a.add_tile(header(1, 3, 1, 0, 0), {}, 10, t0);
  a.add_tile(header(1, 3, 1, 1, 1), {}, 10, t0);
  EXPECT_TRUE(a.run_complete(k));
  EXPECT_FALSE(a.ready(k)) << "no overlay yet";
  EXPECT_EQ(a.add_overlay(overlay(1, 3, 1), t0).verdict, Verdict::accepted);
  EXPECT_FALSE(a.ready(k)) << "ranks 1 and 2 have not reported";
  a.note_remote(k, 1, true, t0);
  a.note_remote(k, 2, false, t0);
  EXPECT_FALSE(a.ready(k)) << "rank 2 only saw the frame";
  a.note_remote(k, 2, true, t0);
  EXPECT_TRUE(a.ready(k));
  EXPECT_EQ(a.ready_frames(), std::vector<FrameKey>{k});
  AssembledFrame f = a.take(k);
  ASSERT_TRUE(f.overlay.has_value());
  EXPECT_DOUBLE_EQ(f.sim_time, 1.25) << "the overlay's time wins over the tiles'";
}

// More compositor ranks than simulation ranks: ranks without positions are not waited for.
TEST(FrameAssembler, RanksWithEmptyRunsAreNotAwaited) {
  FrameAssembler a(limits(0, 4));
  a.begin_session(1, shape(2), t0);  // positions 0 -> rank 0, 1 -> rank 2
  const FrameKey k{1, 0, 0};
  a.add_tile(header(1, 0, 0, 0, 0), {}, 10, t0);
  a.add_overlay(overlay(1, 0, 0), t0);
  EXPECT_FALSE(a.ready(k));
  a.note_remote(k, 2, true, t0);
  EXPECT_TRUE(a.ready(k));
}

// A frame becomes overdue exactly at first sign + the session's timeout; a report from
// another rank counts as the first sign; the end of the session pulls deadlines in.
TEST(FrameAssembler, TimeoutsStartAtTheFirstSign) {
  FrameAssembler a(limits(0, 2));
  a.begin_session(1, shape(4, 2, 2s), t0);
  a.add_tile(header(1, 5, 0, 0, 0), {}, 10, t0);
  a.note_remote({1, 6, 0}, 1, false, t0 + 1s);
  EXPECT_TRUE(a.overdue(t0 + 1999ms).empty());
  EXPECT_EQ(a.overdue(t0 + 2s), (std::vector<FrameKey>{FrameKey{1, 5, 0}}));
  EXPECT_EQ(a.overdue(t0 + 3s), (std::vector<FrameKey>{{1, 5, 0}, {1, 6, 0}})) << "oldest first";

  ASSERT_TRUE(a.end_session(1, t0 + 1s, 100ms));
  EXPECT_EQ(a.overdue(t0 + 1100ms).size(), 2u);
  EXPECT_EQ(a.add_tile(header(1, 7, 0, 0, 0), {}, 1, t0 + 1050ms).verdict, Verdict::accepted)
      << "a slower rank's straggler within the grace after the end is still taken";
  EXPECT_EQ(a.overdue(t0 + 1100ms).size(), 3u) << "... but due by the end of the grace";
  EXPECT_EQ(a.add_tile(header(1, 8, 0, 0, 0), {}, 1, t0 + 1100ms).verdict, Verdict::ended)
      << "no new frames once the grace is over";
  EXPECT_EQ(a.add_tile(header(1, 5, 0, 1, 1), {}, 1, t0 + 1s).verdict, Verdict::accepted)
      << "frames still held may complete";
}

// Duplicates are refused and the first copy is the one kept; the same simulation rank cannot
// fill two positions; a second overlay is refused.
TEST(FrameAssembler, DuplicatesAreRefused) {
  FrameAssembler a(limits(0, 1));
  a.begin_session(1, shape(3), t0);
  EXPECT_EQ(a.add_tile(header(1, 0, 0, 2, 1), marked(0.2f), 10, t0).verdict, Verdict::accepted);
  EXPECT_EQ(a.add_tile(header(1, 0, 0, 2, 1), marked(0.9f), 10, t0).verdict, Verdict::duplicate);
  EXPECT_EQ(a.add_tile(header(1, 0, 0, 0, 1), marked(0.9f), 10, t0).verdict, Verdict::duplicate);
  EXPECT_EQ(a.add_tile(header(1, 0, 0, 2, 0), marked(0.9f), 10, t0).verdict, Verdict::duplicate);
  EXPECT_EQ(a.add_overlay(overlay(1, 0, 0), t0).verdict, Verdict::accepted);
  EXPECT_EQ(a.add_overlay(overlay(1, 0, 0), t0).verdict, Verdict::duplicate);
  AssembledFrame f = a.take({1, 0, 0});
  ASSERT_EQ(f.tiles.size(), 1u);
  EXPECT_FLOAT_EQ(f.tiles[0].rgba[3], 0.2f);
  EXPECT_EQ(f.bytes, 10u);
  // And once written, the frame's stragglers are late, not a new frame.
  AddOutcome late = a.add_tile(header(1, 0, 0, 1, 2), {}, 10, t0);
  EXPECT_EQ(late.verdict, Verdict::late);
  EXPECT_EQ(a.frame_count(), 0u);
}

// Pieces of an unknown session wait (bounded) and join their frame when the session begins.
TEST(FrameAssembler, UnknownSessionPiecesAreHeldThenReplayed) {
  FrameAssembler a(limits(0, 1));  // a hold of 3 pieces
  EXPECT_EQ(a.add_tile(header(9, 1, 0, 0, 0), marked(0.5f), 10, t0).verdict, Verdict::held);
  EXPECT_EQ(a.add_overlay(overlay(9, 1, 0), t0).verdict, Verdict::held);
  EXPECT_EQ(a.add_tile(header(8, 1, 0, 0, 0), {}, 10, t0).verdict, Verdict::held);
  EXPECT_EQ(a.frame_count(), 0u);
  EXPECT_EQ(a.held_count(), 3u);

  const std::vector<AddOutcome> replayed = a.begin_session(9, shape(1), t0 + 1s);
  ASSERT_EQ(replayed.size(), 2u);
  EXPECT_TRUE(replayed[0].run_completed);
  EXPECT_EQ(a.held_count(), 1u) << "session 8's tile still waits";
  EXPECT_TRUE(a.ready({9, 1, 0}));
  AssembledFrame f = a.take({9, 1, 0});
  ASSERT_EQ(f.tiles.size(), 1u);
  EXPECT_FLOAT_EQ(f.tiles[0].rgba[3], 0.5f);

  EXPECT_EQ(a.expire_held(t0 + 4999ms), 0u);
  EXPECT_EQ(a.expire_held(t0 + 5s), 1u);
  EXPECT_EQ(a.held_count(), 0u);
  EXPECT_TRUE(a.begin_session(8, shape(2), t0 + 6s).empty()) << "expired pieces are gone";
}

// A full hold drops its oldest pieces for a new one: pieces of sessions that never begin
// (a flood) give way to those of a session whose begin is on its way, which arrive last.
TEST(FrameAssembler, AFullHoldDropsItsOldestPieces) {
  FrameAssembler a(limits(0, 1));  // a hold of 3 pieces
  for (std::uint64_t c = 1; c <= 3; ++c) EXPECT_EQ(a.add_tile(header(7, c, 0, 0, 0), {}, 10, t0).verdict, Verdict::held);
  const AddOutcome late_comer = a.add_tile(header(9, 1, 0, 0, 0), marked(0.5f), 10, t0 + 1ms);
  EXPECT_EQ(late_comer.verdict, Verdict::held);
  EXPECT_EQ(late_comer.evicted, 1u);
  const AddOutcome overlay_too = a.add_overlay(overlay(9, 1, 0), t0 + 2ms);
  EXPECT_EQ(overlay_too.verdict, Verdict::held);
  EXPECT_EQ(overlay_too.evicted, 1u);
  EXPECT_EQ(a.held_count(), 3u);
  const std::vector<AddOutcome> replayed = a.begin_session(9, shape(1), t0 + 3ms);
  ASSERT_EQ(replayed.size(), 2u) << "session 9's tile and overlay were kept";
  EXPECT_TRUE(replayed[0].run_completed);
  EXPECT_EQ(a.held_count(), 1u) << "the newest of session 7's three";
}

// The root may hear from another rank about a session before its own SessionBegin arrives:
// the report is held and counts once the session begins.
TEST(FrameAssembler, RemoteReportsBeforeTheSessionAreHeld) {
  FrameAssembler a(limits(0, 2));
  a.note_remote({9, 1, 0}, 1, true, t0);
  EXPECT_EQ(a.held_count(), 1u);
  a.begin_session(9, shape(2), t0 + 1s);  // runs [0,1) and [1,2)
  a.add_tile(header(9, 1, 0, 0, 0), {}, 1, t0 + 1s);
  a.add_overlay(overlay(9, 1, 0), t0 + 1s);
  EXPECT_TRUE(a.ready({9, 1, 0})) << "rank 1's report must not be lost";
  EXPECT_EQ(a.held_count(), 0u);
}

// Headers that contradict their session are refused and nothing is stored.
TEST(FrameAssembler, MismatchesWithTheSessionAreRefused) {
  FrameAssembler a(limits(0, 1));
  a.begin_session(1, shape(2, 1), t0);
  proto::Tile canvas = header(1, 0, 0, 0, 0);
  canvas.canvas_width = 9;
  proto::Tile encoding = header(1, 0, 0, 0, 0);
  encoding.encoding = proto::PixelEncoding::rgba16f;
  proto::Tile spans = header(1, 0, 0, 0, 0);  // row spans of the other pixel format
  spans.encoding = proto::PixelEncoding::rgba16f_spans;
  for (const proto::Tile& t : {canvas, encoding, spans, header(1, 0, 1, 0, 0), header(1, 0, 0, 2, 0),
                               header(1, 0, 0, 0, 2)}) {
    const AddOutcome o = a.add_tile(t, {}, 1, t0);
    EXPECT_EQ(o.verdict, Verdict::mismatch) << o.message;
    EXPECT_FALSE(o.message.empty());
  }
  EXPECT_EQ(a.add_overlay(overlay(1, 0, 3), t0).verdict, Verdict::mismatch);
  EXPECT_EQ(a.frame_count(), 0u);
  // The session names the pixel format; a tile may carry it densely or in row spans.
  proto::Tile own_spans = header(1, 0, 0, 0, 0);
  own_spans.encoding = proto::PixelEncoding::rgba8_spans;
  EXPECT_EQ(a.add_tile(own_spans, {}, 1, t0).verdict, Verdict::accepted);
}

// An ended session with no frames left is retired: its later pieces are refused as ended
// rather than held as if the session might still begin.
TEST(FrameAssembler, RetiredSessionsRefuseLatePieces) {
  FrameAssembler a(limits(0, 1));
  a.begin_session(1, shape(1), t0);
  a.add_tile(header(1, 0, 0, 0, 0), {}, 1, t0);
  a.end_session(1, t0, 1s);
  EXPECT_TRUE(a.retire_ended_sessions().empty()) << "a frame is still held";
  a.take({1, 0, 0});
  EXPECT_EQ(a.retire_ended_sessions(), std::vector<std::uint64_t>{1});
  EXPECT_FALSE(a.has_session(1));
  EXPECT_EQ(a.add_tile(header(1, 1, 0, 0, 0), {}, 1, t0).verdict, Verdict::ended);
  EXPECT_EQ(a.held_count(), 0u);
  EXPECT_TRUE(a.begin_session(1, shape(1), t0).empty());
  EXPECT_FALSE(a.has_session(1)) << "an ended session id is not reused";
}

// A-buffer (dome) session, 3 simulation ranks on 2 compositor ranks over 6 rows: each
// compositor rank takes one strip tile from every simulation rank (rank 1 owns rows 3..6),
// so its run is complete with all three; a tile reaching into rank 0's rows is refused, and
// the frame comes out as fragments in position order.
TEST(FrameAssembler, AbufferSessionsTakeEveryRanksStripTile) {
  FrameAssembler a(limits(1, 2));
  SessionShape s = shape(3);
  s.mode = proto::CompositeMode::abuffer;
  s.encoding = proto::PixelEncoding::abuffer;
  a.begin_session(4, s, t0);
  auto tile = [](std::uint32_t rank, std::uint32_t y0, std::uint32_t h) {
    proto::Tile t = header(4, 2, 0, rank, 2 - rank);
    t.encoding = proto::PixelEncoding::abuffer;
    t.box = {0, y0, 8, h};
    return t;
  };
  auto frags = [](proto::PixelBox box, float depth) {
    FragmentTile f;
    f.box = box;
    f.rgba.assign(4 * box.area(), 0.25f);
    f.depth.assign(box.area(), depth);
    return f;
  };
  EXPECT_EQ(a.add_fragments(tile(0, 3, 3), frags({0, 3, 8, 3}, 1.0f), 10, t0).verdict, Verdict::accepted);
  const AddOutcome wrong = a.add_fragments(tile(1, 2, 2), frags({0, 2, 8, 2}, 2.0f), 10, t0);
  EXPECT_EQ(wrong.verdict, Verdict::not_mine);
  EXPECT_NE(wrong.message.find("strip 3..6"), std::string::npos) << wrong.message;
  EXPECT_EQ(a.add_fragments(tile(1, 4, 1), frags({0, 4, 8, 1}, 2.0f), 10, t0).verdict, Verdict::accepted);
  EXPECT_FALSE(a.run_complete({4, 2, 0}));
  const AddOutcome last = a.add_fragments(tile(2, 0, 0), FragmentTile{}, 10, t0);  // misses the strip
  EXPECT_EQ(last.verdict, Verdict::accepted);
  EXPECT_TRUE(last.run_completed);

  AssembledFrame f = a.take({4, 2, 0});
  EXPECT_TRUE(f.tiles.empty());
  ASSERT_EQ(f.fragments.size(), 3u);
  EXPECT_EQ(f.run_size, 3u);
  EXPECT_EQ(f.fragments[0].sim_rank, 2u);  // position 0
  EXPECT_EQ(f.fragments[1].box.y0, 4u);
  EXPECT_EQ(f.fragments[2].order_position, 2u);
  EXPECT_FLOAT_EQ(f.fragments[2].depth[0], 1.0f);
  EXPECT_EQ(f.sim_ranks, (std::vector<std::uint32_t>{0, 1, 2}));
}

}  // namespace
}  // namespace helio

namespace helio {
namespace {

// A tile of w x h transparent pixels at the origin: 16 w h bytes once decoded.
FloatTile sized(std::uint32_t w, std::uint32_t h) { return transparent_tile({0, 0, w, h}); }

// Memory counts each piece's decoded floats while it waits, per session and in the hold,
// and gives it back when the frame is taken or the held piece expires or is replayed.
TEST(FrameAssemblerMemory, CountsWhatWaitsAndReleasesIt) {
  AssemblerLimits l = limits(0, 1);
  l.max_held = 100;
  FrameAssembler a(l);
  a.begin_session(7, shape(3), t0);
  EXPECT_EQ(a.memory_bytes(), 0u);
  a.add_tile(header(7, 1, 0, 0, 0), sized(4, 2), 0, t0);
  a.add_tile(header(7, 1, 0, 1, 1), sized(2, 2), 0, t0);
  a.add_tile(header(7, 2, 0, 0, 0), sized(8, 6), 0, t0);
  EXPECT_EQ(a.session_bytes(7), 16u * (8 + 4 + 48));
  const proto::FrameOverlay o = overlay(7, 1, 0);
  a.add_overlay(o, t0);
  EXPECT_EQ(a.session_bytes(7), 16u * 60 + piece_bytes(o));
  EXPECT_EQ(a.memory_bytes(), a.session_bytes(7));

  EXPECT_EQ(a.add_tile(header(9, 1, 0, 0, 0), sized(3, 1), 0, t0).verdict, Verdict::held);
  EXPECT_EQ(a.held_bytes(), 48u);
  EXPECT_EQ(a.memory_bytes(), a.session_bytes(7) + 48);

  a.take({7, 1, 0});
  EXPECT_EQ(a.session_bytes(7), 16u * 48);
  a.take({7, 2, 0});
  EXPECT_EQ(a.session_bytes(7), 0u);
  a.begin_session(9, shape(3), t0);  // the held tile moves into its frame
  EXPECT_EQ(a.held_bytes(), 0u);
  EXPECT_EQ(a.session_bytes(9), 48u);
  a.take({9, 1, 0});
  a.add_tile(header(11, 1, 0, 0, 0), sized(1, 1), 0, t0);
  EXPECT_EQ(a.held_bytes(), 16u);
  EXPECT_EQ(a.expire_held(t0 + 10s), 1u);
  EXPECT_EQ(a.memory_bytes(), 0u);
}

// The hold is bounded by bytes as well as by count; a fragment piece counts its depth too.
TEST(FrameAssemblerMemory, HoldIsBoundedInBytes) {
  AssemblerLimits l = limits(0, 1);
  l.max_held = 100;
  l.max_held_bytes = 1000;
  FrameAssembler a(l);
  EXPECT_EQ(a.add_tile(header(5, 1, 0, 0, 0), sized(6, 6), 0, t0).verdict, Verdict::held);  // 576 B
  EXPECT_TRUE(a.hold_has_room(1000 - 576));
  EXPECT_FALSE(a.hold_has_room(1000 - 575));
  // A second one fits only without the first, which goes; one larger than the hold alone
  // is refused.
  const AddOutcome second = a.add_tile(header(5, 2, 0, 0, 0), sized(6, 6), 0, t0);
  EXPECT_EQ(second.verdict, Verdict::held);
  EXPECT_EQ(second.evicted, 1u);
  EXPECT_EQ(a.held_count(), 1u);
  EXPECT_EQ(a.held_bytes(), 576u);
  EXPECT_TRUE(a.hold_can_fit(1000));
  EXPECT_FALSE(a.hold_can_fit(1001));
  const AddOutcome full = a.add_tile(header(5, 4, 0, 0, 0), sized(8, 8), 0, t0);  // 1024 B
  EXPECT_EQ(full.verdict, Verdict::hold_full);
  EXPECT_NE(full.message.find("larger than the hold"), std::string::npos) << full.message;
  EXPECT_EQ(a.held_count(), 1u);

  FragmentTile f;
  f.box = {0, 0, 2, 3};
  f.rgba.assign(24, 0.0f);
  f.depth.assign(6, 1.0f);
  EXPECT_EQ(piece_bytes(f), 120u);
  proto::Tile wire = header(5, 3, 0, 0, 0);
  wire.box = {0, 0, 2, 3};
  wire.encoding = proto::PixelEncoding::abuffer;
  EXPECT_EQ(decoded_bytes(wire), 120u);
  wire.encoding = proto::PixelEncoding::rgba16f;
  EXPECT_EQ(decoded_bytes(wire), 96u);
}

// When memory runs short the victim is the oldest frame of the session holding the most,
// whatever the order frames arrived in: a session flooding the compositor pays first.
TEST(FrameAssemblerMemory, VictimIsTheBiggestSessionsOldestFrame) {
  FrameAssembler a(limits(0, 1));
  EXPECT_FALSE(a.memory_victim());
  a.begin_session(1, shape(2), t0);
  a.begin_session(2, shape(2), t0);
  a.add_tile(header(1, 10, 0, 0, 0), sized(8, 6), 0, t0);  // session 1's oldest, the biggest frame
  a.add_tile(header(2, 20, 0, 0, 0), sized(4, 6), 0, t0 + 1ms);
  a.add_tile(header(2, 21, 0, 0, 0), sized(4, 6), 0, t0 + 2ms);
  a.add_tile(header(2, 22, 0, 0, 0), sized(4, 6), 0, t0 + 3ms);
  ASSERT_TRUE(a.memory_victim());
  EXPECT_EQ(*a.memory_victim(), (FrameKey{2, 20, 0}));  // session 2 holds 72 pixels, session 1 48
  a.take({2, 20, 0});
  a.take({2, 21, 0});
  EXPECT_EQ(*a.memory_victim(), (FrameKey{1, 10, 0}));
  a.note_remote({1, 11, 0}, 0, true, t0);  // a frame with nothing in memory is never a victim
  a.take({1, 10, 0});
  EXPECT_EQ(*a.memory_victim(), (FrameKey{2, 22, 0}));
}

}  // namespace
}  // namespace helio
