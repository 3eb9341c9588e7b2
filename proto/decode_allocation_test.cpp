// The token is checked before anything sized by the message is allocated. This executable's
// global operator new is replaced by one that, while a probe is active on the calling
// thread, records the largest request: a decode under a wrong token must not ask for more
// than its error message needs, however much payload the message carries or claims.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "proto/fuzz/reseal.hpp"
#include "proto/fuzz/sample_messages.hpp"
#include "proto/messages.hpp"
#include "proto/pixel_codec.hpp"

// GCC pairs the library's inlined `new` with the free() below and warns; the pair is ours.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {

thread_local bool g_probing = false;
thread_local std::size_t g_largest = 0;

}  // namespace

void* operator new(std::size_t n) {
  if (g_probing && n > g_largest) g_largest = n;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace helio::proto {
namespace {

// The largest single allocation decode() makes for `bytes`, and its verdict.
struct Probe {
  std::size_t largest = 0;
  DecodeErrorKind kind = DecodeErrorKind::malformed;
  bool decoded = false;
};
Probe probe_decode(const std::vector<std::uint8_t>& bytes, const SessionToken& token) {
  g_largest = 0;
  g_probing = true;
  Probe p;
  {
    DecodeResult r = decode(bytes, token);
    g_probing = false;
    p.largest = g_largest;
    if (const auto* e = std::get_if<DecodeError>(&r)) p.kind = e->kind;
    else p.decoded = true;
  }
  return p;
}

SessionToken other_token() {
  SessionToken t = samples::token();
  t[31] ^= 1;  // differs in the last byte only: a short-circuit compare would look at all 31 first
  return t;
}

// An error message is a few dozen bytes; anything sized by the payload is megabytes.
constexpr std::size_t kSmall = 512;

TEST(DecodeAllocation, WrongTokenTileAllocatesNothingSizedByItsPayload) {
  Tile t = samples::tile(PixelEncoding::rgba8, {0, 0, 1024, 1024});
  t.canvas_width = t.canvas_height = 1024;
  std::vector<float> rgba(4u * 1024 * 1024, 0.25f);
  ASSERT_TRUE(encode_pixels(rgba.data(), 1024 * 1024, t.encoding, t.pixels));
  const EncodeResult e = encode(t, samples::token());
  ASSERT_TRUE(e.ok()) << e.error;
  ASSERT_GT(e.bytes.size(), 4u << 20);

  const Probe right = probe_decode(e.bytes, samples::token());
  ASSERT_TRUE(right.decoded);
  EXPECT_GE(right.largest, 4u << 20) << "the probe sees the payload copy of an accepted tile";

  const Probe wrong = probe_decode(e.bytes, other_token());
  EXPECT_FALSE(wrong.decoded);
  EXPECT_EQ(wrong.kind, DecodeErrorKind::wrong_token);
  EXPECT_LE(wrong.largest, kSmall);
}

// A short message whose body claims the largest canvas and a 4 GiB payload: under a wrong
// token the claim is never read; under the right one it is refused without being believed.
TEST(DecodeAllocation, ClaimedHugePayloadIsNeverReserved) {
  const EncodeResult e = encode(samples::tile(PixelEncoding::rgba8, {}), samples::token());
  ASSERT_TRUE(e.ok()) << e.error;
  std::vector<std::uint8_t> b = e.bytes;
  ASSERT_EQ(b.size(), kTileFixedSize);
  put_le32(b, 84, kMaxCanvasSide);   // tile canvas
  put_le32(b, 88, kMaxCanvasSide);
  put_le32(b, 100, kMaxCanvasSide);  // box = the whole canvas
  put_le32(b, 104, kMaxCanvasSide);
  put_le32(b, 109, 0xFFFFFFFFu);     // payload bytes
  reseal(b);

  const Probe wrong = probe_decode(b, other_token());
  EXPECT_EQ(wrong.kind, DecodeErrorKind::wrong_token);
  EXPECT_LE(wrong.largest, kSmall);
  const Probe right = probe_decode(b, samples::token());
  EXPECT_FALSE(right.decoded);
  EXPECT_EQ(right.kind, DecodeErrorKind::malformed);
  EXPECT_LE(right.largest, kSmall);
}

// Counts in a session begin and an overlay (scenes, string bytes, display items) are refused
// under a wrong token before any reserve() sized by them.
TEST(DecodeAllocation, WrongTokenCountsAreNotReserved) {
  SessionBegin s = samples::session_begin();
  s.scenes.assign(200, s.scenes.front());
  for (SceneInfo& sc : s.scenes) sc.label.assign(kMaxStringBytes, 'x');
  const EncodeResult big = encode(s, samples::token());
  ASSERT_TRUE(big.ok()) << big.error;
  const Probe right = probe_decode(big.bytes, samples::token());
  ASSERT_TRUE(right.decoded);
  EXPECT_GE(right.largest, std::size_t{kMaxStringBytes});
  const Probe wrong = probe_decode(big.bytes, other_token());
  EXPECT_EQ(wrong.kind, DecodeErrorKind::wrong_token);
  EXPECT_LE(wrong.largest, kSmall);

  FrameOverlay o = samples::frame_overlay();
  o.overlay.items.assign(50000, o.overlay.items.front());
  const EncodeResult many = encode(o, samples::token());
  ASSERT_TRUE(many.ok()) << many.error;
  ASSERT_TRUE(probe_decode(many.bytes, samples::token()).decoded);
  const Probe wrong_overlay = probe_decode(many.bytes, other_token());
  EXPECT_EQ(wrong_overlay.kind, DecodeErrorKind::wrong_token);
  EXPECT_LE(wrong_overlay.largest, kSmall);
}

}  // namespace
}  // namespace helio::proto
