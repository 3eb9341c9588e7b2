#include "proto/messages.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "proto/crc32c.hpp"
#include "proto/fuzz/reseal.hpp"
#include "proto/fuzz/sample_messages.hpp"

namespace helio::proto {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes encoded(const Message& m, const SessionToken& token = samples::token()) {
  EncodeResult r = encode(m, token);
  EXPECT_TRUE(r.ok()) << r.error;
  return r.bytes;
}

DecodeError error_of(const Bytes& b, const SessionToken& token = samples::token()) {
  DecodeResult r = decode(b, token);
  if (const auto* e = std::get_if<DecodeError>(&r)) return *e;
  ADD_FAILURE() << "decoded successfully";
  return {};
}

void put_f32(Bytes& b, std::size_t at, float v) { put_le32(b, at, std::bit_cast<std::uint32_t>(v)); }
void put_f64(Bytes& b, std::size_t at, double v) {
  const auto u = std::bit_cast<std::uint64_t>(v);
  for (int i = 0; i < 8; ++i) b[at + i] = static_cast<std::uint8_t>(u >> (8 * i));
}

// Edits a valid message and reseals it, so the edit reaches the body checks.
Bytes edited(const Message& m, auto edit) {
  Bytes b = encoded(m);
  edit(b);
  reseal(b);
  return b;
}

// Byte offsets of the sample session begin, from the layout in proto/README.md.
constexpr std::size_t kBody = kHeaderSize;
std::size_t scene_count_offset(const SessionBegin& m) {
  return kBody + 50 + 4 + m.simulation_name.size() + 4 + m.output_folder.size();
}
// Frame overlay: items start at kBody + 28; the sample's first item is a polyline.
constexpr std::size_t kOverlayItems = kBody + 44;

TEST(Messages, EveryMessageRoundTrips) {
  for (const auto& [name, msg] : samples::all()) {
    const Bytes b = encoded(msg);
    const DecodeResult r = decode(b, samples::token());
    ASSERT_NE(r.index(), 0u) << name << ": " << std::get<DecodeError>(r).message;
    // DecodeResult's alternatives are DecodeError followed by Message's, in order.
    EXPECT_EQ(r.index(), msg.index() + 1) << name;
    std::visit(
        [&](const auto& want) {
          using T = std::decay_t<decltype(want)>;
          EXPECT_TRUE(std::get<T>(r) == want) << name;
        },
        msg);
    EXPECT_EQ(encoded(msg), b) << name << ": encoding is deterministic";
  }
}

TEST(Messages, RoundTripKeepsEveryField) {
  // Spot-check through the decoded struct, independent of operator==.
  const DecodeResult r = decode(encoded(samples::session_begin()), samples::token());
  const auto& s = std::get<SessionBegin>(r);
  EXPECT_EQ(s.session_id, samples::kSession);
  EXPECT_EQ(s.simulation_name, "tearing-3d Δ");
  EXPECT_EQ(s.wire_encoding, PixelEncoding::rgba16f);
  EXPECT_EQ(s.region_x, 10u);
  EXPECT_EQ(s.region_y, 20u);
  EXPECT_EQ(s.canvas_width, 260u);
  EXPECT_EQ(s.background.g, 0.5f);
  EXPECT_EQ(s.frame_timeout_s, 12.5);
  ASSERT_EQ(s.scenes.size(), 3u);
  EXPECT_EQ(s.scenes[0].label, "ρ / n₀");
  EXPECT_TRUE(s.scenes[0].log);
  EXPECT_EQ(s.scenes[0].min, 1e-3);
  EXPECT_EQ(s.scenes[0].colormap, "viridis");
  EXPECT_EQ(s.scenes[1].colormap, "cmr.iceburn");

  const DecodeResult o = decode(encoded(samples::frame_overlay()), samples::token());
  const auto& f = std::get<FrameOverlay>(o);
  EXPECT_EQ(f.expected_tiles, 9u);
  ASSERT_EQ(f.overlay.items.size(), 5u);
  const auto& line = std::get<Polyline>(f.overlay.items[0]);
  EXPECT_TRUE(line.closed);
  EXPECT_EQ(line.points[2].x, 210.5f);
  EXPECT_EQ(line.color.a, 0.75f);
  EXPECT_EQ(std::get<Gradient>(f.overlay.items[2]).colors.size(), 16u);
  const auto& text = std::get<Text>(f.overlay.items[3]);
  EXPECT_EQ(text.utf8, "ρ / n₀ (log)");
  EXPECT_EQ(text.anchor, Anchor::center);
  EXPECT_EQ(text.angle_deg, 90.0f);
}

// Bytes written by hand from the spec; the CRC is the only computed part.
struct ByteBuilder {
  Bytes b;
  void u8(std::uint8_t v) { b.push_back(v); }
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void header(std::uint16_t type, std::uint32_t length) {
    for (char c : {'H', 'L', 'I', 'O'}) u8(static_cast<std::uint8_t>(c));
    le(5, 2);  // version
    le(type, 2);
    le(length, 4);
    le(0, 4);  // CRC placeholder
    for (std::uint8_t x : samples::token()) u8(x);
    le(samples::kSession, 8);
  }
  Bytes sealed() {
    Bytes out = b;
    const std::uint32_t crc = crc32c(out);
    for (int i = 0; i < 4; ++i) out[12 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
    return out;
  }
};

TEST(Messages, SessionEndLayoutIsPinned) {
  ByteBuilder w;
  w.header(4, 80);
  w.le(4200, 8);
  w.le(35, 8);
  w.le(2, 8);
  const Bytes want = w.sealed();
  ASSERT_EQ(want.size(), 80u);
  EXPECT_EQ(encoded(samples::session_end()), want);
  // Spelled out: magic, version 5, type 4, length 80 (0x50), all little-endian.
  const Bytes head = {'H', 'L', 'I', 'O', 0x05, 0x00, 0x04, 0x00, 0x50, 0x00, 0x00, 0x00};
  EXPECT_TRUE(std::equal(head.begin(), head.end(), want.begin()));
  EXPECT_EQ(want[48], 0xEF);  // session id 0x0123456789ABCDEF, lowest byte first
  EXPECT_EQ(want[55], 0x01);
  EXPECT_EQ(want[56], 0x68);  // 4200 = 0x1068
  EXPECT_EQ(want[57], 0x10);
}

TEST(Messages, TileLayoutIsPinned) {
  Tile t;
  t.session_id = samples::kSession;
  t.cycle = 0x0102030405060708ull;
  t.scene_index = 3;
  t.sim_time = 1.5;  // 0x3FF8000000000000
  t.sim_rank = 0x11;
  t.order_position = 0x22;
  t.canvas_width = 64;
  t.canvas_height = 32;
  t.box = {2, 5, 1, 1};
  t.encoding = PixelEncoding::rgba8;
  t.pixels = {10, 20, 30, 40};
  ByteBuilder w;
  w.header(2, 117);
  w.le(0x0102030405060708ull, 8);
  w.le(3, 4);
  w.le(0x3FF8000000000000ull, 8);
  w.le(0x11, 4);
  w.le(0x22, 4);
  w.le(64, 4);
  w.le(32, 4);
  w.le(2, 4);
  w.le(5, 4);
  w.le(1, 4);
  w.le(1, 4);
  w.u8(0);  // rgba8
  w.le(4, 4);
  for (std::uint8_t x : {10, 20, 30, 40}) w.u8(x);
  const Bytes want = w.sealed();
  ASSERT_EQ(want.size(), 117u);
  EXPECT_EQ(kTileFixedSize, 113u);
  EXPECT_EQ(encoded(t), want);
  const DecodeResult r = decode(want, samples::token());
  ASSERT_TRUE(std::holds_alternative<Tile>(r));
  EXPECT_TRUE(std::get<Tile>(r) == t);
}

TEST(Messages, PeekHeaderReadsRoutingFieldsWithoutTheToken) {
  const Bytes b = encoded(samples::tile(PixelEncoding::rgba8, {1, 1, 2, 2}));
  const PeekResult p = peek_header(b);
  ASSERT_TRUE(p.ok) << p.error.message;
  EXPECT_EQ(p.header.type, MessageType::tile);
  EXPECT_EQ(p.header.session_id, samples::kSession);
  EXPECT_EQ(p.header.token, samples::token());
  EXPECT_EQ(p.header.total_length, b.size());
  EXPECT_EQ(p.header.version, kProtocolVersion);
  EXPECT_FALSE(peek_header(Bytes(b.begin(), b.begin() + 40)).ok);
}

TEST(Messages, TruncationAtEveryOffsetIsTyped) {
  for (const auto& [name, msg] : samples::all()) {
    const Bytes b = encoded(msg);
    for (std::size_t n = 0; n < b.size(); ++n) {
      const DecodeError e = error_of(Bytes(b.begin(), b.begin() + n));
      ASSERT_EQ(e.kind, DecodeErrorKind::truncated) << name << " cut at " << n << ": " << e.message;
      ASSERT_FALSE(e.message.empty());
    }
  }
}

TEST(Messages, RejectsWrongMagic) {
  for (std::size_t i = 0; i < 4; ++i) {
    Bytes b = encoded(samples::session_end());
    b[i] = 'X';
    EXPECT_EQ(error_of(b).kind, DecodeErrorKind::bad_magic) << i;
  }
}

TEST(Messages, ForeignVersionNamesBothVersions) {
  for (std::uint8_t other : {4, 6}) {  // version 4 (no frame ranges) and a future one
    const Bytes b = edited(samples::session_end(), [&](Bytes& x) { x[4] = other; });
    const DecodeError e = error_of(b);
    EXPECT_EQ(e.kind, DecodeErrorKind::foreign_version);
    EXPECT_NE(e.message.find("version " + std::to_string(other)), std::string::npos) << e.message;
    EXPECT_NE(e.message.find("speaks version 5"), std::string::npos) << e.message;
  }
  const Bytes b = edited(samples::session_end(), [](Bytes& x) { x[4] = 6; });
  // A future version with a longer header is still recognized from its first 8 bytes.
  Bytes future(b.begin(), b.begin() + 8);
  EXPECT_EQ(error_of(future).kind, DecodeErrorKind::foreign_version);
}

TEST(Messages, RejectsWrongTokenBeforeLookingAtTheBody) {
  SessionToken other = samples::token();
  other[5] ^= 0x40;
  for (const auto& [name, msg] : samples::all())
    EXPECT_EQ(error_of(encoded(msg), other).kind, DecodeErrorKind::wrong_token) << name;
  // A hostile count (4 billion scenes) under a wrong token is refused as a wrong token.
  const SessionBegin s = samples::session_begin();
  Bytes b = edited(s, [&](Bytes& x) { put_le32(x, scene_count_offset(s), 0xFFFFFFFFu); });
  EXPECT_EQ(error_of(b, other).kind, DecodeErrorKind::wrong_token);
  EXPECT_EQ(error_of(b).kind, DecodeErrorKind::limit_exceeded);
}

TEST(Messages, EveryFlippedByteIsRejected) {
  for (const auto& [name, msg] : samples::all()) {
    const Bytes good = encoded(msg);
    for (std::size_t i = 0; i < good.size(); ++i) {
      Bytes b = good;
      b[i] ^= 0xFF;
      const DecodeErrorKind got = error_of(b).kind;
      if (i >= 8 && i < 12) {  // the announced length: now above or below the real one
        const std::uint32_t announced = b[8] | b[9] << 8 | b[10] << 16 | std::uint32_t{b[11]} << 24;
        ASSERT_EQ(got, announced > b.size() ? DecodeErrorKind::truncated
                                            : DecodeErrorKind::length_mismatch)
            << name << " byte " << i;
        continue;
      }
      DecodeErrorKind want = DecodeErrorKind::crc_mismatch;  // type, CRC field and body
      if (i < 4) want = DecodeErrorKind::bad_magic;
      else if (i < 6) want = DecodeErrorKind::foreign_version;
      else if (i >= 16 && i < 48) want = DecodeErrorKind::wrong_token;
      ASSERT_EQ(got, want) << name << " byte " << i;
    }
  }
}

TEST(Messages, EverySingleBitErrorIsCaughtByTheCrc) {
  const Bytes good = encoded(samples::frame_overlay());
  for (std::size_t i = kHeaderSize; i < good.size(); ++i)
    for (int bit = 0; bit < 8; ++bit) {
      Bytes b = good;
      b[i] ^= static_cast<std::uint8_t>(1u << bit);
      ASSERT_EQ(error_of(b).kind, DecodeErrorKind::crc_mismatch) << i << ":" << bit;
    }
}

TEST(Messages, RejectsLengthFieldAndTrailingBytes) {
  Bytes b = encoded(samples::session_end());
  b.push_back(0);
  EXPECT_EQ(error_of(b).kind, DecodeErrorKind::length_mismatch);  // header says 80, 81 came
  reseal(b);  // now the header agrees, but the body has a stray byte
  EXPECT_EQ(error_of(b).kind, DecodeErrorKind::malformed);
  Bytes small = encoded(samples::session_end());
  put_le32(small, 8, 20);  // announces less than a header
  EXPECT_EQ(error_of(small).kind, DecodeErrorKind::length_mismatch);
}

TEST(Messages, RejectsUnknownTypeAndEnums) {
  EXPECT_EQ(error_of(edited(samples::session_end(), [](Bytes& x) { x[6] = 9; })).kind,
            DecodeErrorKind::unknown_type);
  EXPECT_EQ(error_of(edited(samples::session_begin(), [](Bytes& x) { x[kBody + 4] = 7; })).kind,
            DecodeErrorKind::bad_enum);  // composite mode
  EXPECT_EQ(error_of(edited(samples::session_begin(), [](Bytes& x) { x[kBody + 5] = 6; })).kind,
            DecodeErrorKind::bad_enum);  // wire encoding
  EXPECT_EQ(error_of(edited(samples::session_begin(), [](Bytes& x) { x[kBody + 5] = 5; })).kind,
            DecodeErrorKind::bad_value);  // a span layout is chosen per tile, not for the session
  EXPECT_EQ(error_of(edited(samples::session_begin(), [](Bytes& x) { x[kBody + 5] = 2; })).kind,
            DecodeErrorKind::bad_value);  // abuffer pixels in an ordered session
  const Message tile = samples::tile(PixelEncoding::rgba8, {0, 0, 1, 1});
  EXPECT_EQ(error_of(edited(tile, [](Bytes& x) { x[kBody + 52] = 6; })).kind,
            DecodeErrorKind::bad_enum);
  EXPECT_EQ(error_of(edited(samples::frame_overlay(), [](Bytes& x) { x[kOverlayItems] = 4; })).kind,
            DecodeErrorKind::bad_enum);  // primitive kind
  FrameOverlay one;
  Text t;
  t.utf8 = "x";
  one.overlay.items = {t};
  // Text: kind, 4 floats, then the anchor.
  EXPECT_EQ(error_of(edited(one, [](Bytes& x) { x[kOverlayItems + 17] = 9; })).kind,
            DecodeErrorKind::bad_enum);
  // Polyline closed flag (kind, width, colour, flag) must be 0 or 1.
  EXPECT_EQ(error_of(edited(samples::frame_overlay(), [](Bytes& x) { x[kOverlayItems + 21] = 2; })).kind,
            DecodeErrorKind::malformed);
}

TEST(Messages, RejectsHugeCounts) {
  const SessionBegin s = samples::session_begin();
  const std::size_t scenes = scene_count_offset(s);
  auto with = [&](std::size_t at, std::uint32_t v) {
    return error_of(edited(s, [&](Bytes& x) { put_le32(x, at, v); })).kind;
  };
  EXPECT_EQ(with(scenes, kMaxScenes + 1), DecodeErrorKind::limit_exceeded);
  EXPECT_EQ(with(scenes, 0xFFFFFFFFu), DecodeErrorKind::limit_exceeded);
  EXPECT_EQ(with(scenes, kMaxScenes), DecodeErrorKind::malformed);  // within the limit, but absent
  EXPECT_EQ(with(kBody + 50, kMaxStringBytes + 1), DecodeErrorKind::limit_exceeded);  // name length
  EXPECT_EQ(with(kBody + 50, kMaxStringBytes), DecodeErrorKind::malformed);

  const FrameOverlay o = samples::frame_overlay();
  auto overlay_with = [&](std::size_t at, std::uint32_t v) {
    return error_of(edited(o, [&](Bytes& x) { put_le32(x, at, v); })).kind;
  };
  EXPECT_EQ(overlay_with(kBody + 40, kMaxDisplayItems + 1), DecodeErrorKind::limit_exceeded);
  EXPECT_EQ(overlay_with(kBody + 40, kMaxDisplayItems), DecodeErrorKind::malformed);
  EXPECT_EQ(overlay_with(kOverlayItems + 22, kMaxPolylinePoints + 1), DecodeErrorKind::limit_exceeded);
  EXPECT_EQ(overlay_with(kOverlayItems + 22, kMaxPolylinePoints), DecodeErrorKind::malformed);
  EXPECT_EQ(overlay_with(kBody + 20, kMaxSimRanks + 1), DecodeErrorKind::bad_value);  // expected tiles

  // The encoders refuse the same things.
  SessionBegin many = s;
  many.scenes.resize(kMaxScenes + 1, s.scenes[2]);
  EXPECT_FALSE(encode(many, samples::token()).ok());
  SessionBegin long_name = s;
  long_name.simulation_name.assign(kMaxStringBytes + 1, 'a');
  EXPECT_NE(encode(long_name, samples::token()).error.find("simulation name"), std::string::npos);
}

TEST(Messages, RejectsBoxOutsideCanvasAndWrongPayload) {
  const Tile t = samples::tile(PixelEncoding::rgba8, {5, 6, 7, 3});
  // box.x0 = 194: 194 + 7 > 200.
  EXPECT_EQ(error_of(edited(t, [](Bytes& x) { put_le32(x, kBody + 36, 194); })).kind,
            DecodeErrorKind::box_outside_canvas);
  EXPECT_EQ(error_of(edited(t, [](Bytes& x) { put_le32(x, kBody + 44, 0xFFFFFFF0u); })).kind,
            DecodeErrorKind::box_outside_canvas);
  // Width 6 and the 7-pixel payload: announced length consistent, area wrong.
  EXPECT_EQ(error_of(edited(t, [](Bytes& x) { put_le32(x, kBody + 44, 6); })).kind,
            DecodeErrorKind::payload_size);
  // rgba16f header over an rgba8-sized payload.
  EXPECT_EQ(error_of(edited(t, [](Bytes& x) { x[kBody + 52] = 1; })).kind,
            DecodeErrorKind::payload_size);
  // Payload length field disagreeing with the bytes that follow.
  EXPECT_EQ(error_of(edited(t, [](Bytes& x) { put_le32(x, kBody + 53, 83); })).kind,
            DecodeErrorKind::malformed);
  // An empty box with payload.
  const Tile e = samples::tile(PixelEncoding::rgba8, {0, 0, 0, 0});
  Bytes b = encoded(e);
  b.insert(b.end(), {1, 2, 3, 4});
  put_le32(b, kBody + 53, 4);
  reseal(b);
  EXPECT_EQ(error_of(b).kind, DecodeErrorKind::payload_size);
  EXPECT_EQ(error_of(edited(t, [](Bytes& x) { put_le32(x, kBody + 28, kMaxCanvasSide + 1); })).kind,
            DecodeErrorKind::bad_canvas);

  Tile outside = t;
  outside.box.x0 = 199;
  EXPECT_FALSE(encode(outside, samples::token()).ok());
  Tile short_payload = t;
  short_payload.pixels.pop_back();
  EXPECT_FALSE(encode(short_payload, samples::token()).ok());
}

// A span tile's payload size follows from its run table, so the decoder reads the payload
// before it checks it; a broken table is refused like a wrong payload size.
TEST(Messages, SpanPayloadIsCheckedOnceRead) {
  const Tile t = samples::span_tile(PixelEncoding::rgba8, {20, 30, 9, 5});
  ASSERT_TRUE(std::holds_alternative<Tile>(decode(encoded(t), samples::token())));
  EXPECT_EQ(error_of(edited(t, [](Bytes& x) { x[kTileFixedSize] = 0xFF; })).kind,
            DecodeErrorKind::payload_size);  // row 0 announces 255 runs
  EXPECT_EQ(error_of(edited(t, [](Bytes& x) { x[kTileFixedSize + 2] = 40; })).kind,
            DecodeErrorKind::payload_size);  // its first run starts past the box
  EXPECT_EQ(error_of(edited(t, [](Bytes& x) { x[kBody + 52] = 0; })).kind,
            DecodeErrorKind::payload_size);  // dense rgba8 over the span payload
  Tile broken = t;
  broken.pixels.pop_back();
  EXPECT_NE(encode(broken, samples::token()).error.find("rgba8_spans payload"), std::string::npos);
}

TEST(Messages, RejectsNonFiniteFloats) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const Tile t = samples::tile(PixelEncoding::rgba8, {5, 6, 7, 3});
  EXPECT_EQ(error_of(edited(t, [&](Bytes& x) { put_f64(x, kBody + 12, nan); })).kind,
            DecodeErrorKind::not_finite);
  const SessionBegin s = samples::session_begin();
  EXPECT_EQ(error_of(edited(s, [&](Bytes& x) { put_f32(x, kBody + 34, inf); })).kind,
            DecodeErrorKind::not_finite);  // background green
  EXPECT_EQ(error_of(edited(s, [&](Bytes& x) { put_f64(x, kBody + 42, nan); })).kind,
            DecodeErrorKind::not_finite);  // frame timeout
  EXPECT_EQ(error_of(edited(s, [&](Bytes& x) { put_f64(x, scene_count_offset(s) + 4, nan); })).kind,
            DecodeErrorKind::not_finite);  // scene 0 min
  const FrameOverlay o = samples::frame_overlay();
  EXPECT_EQ(error_of(edited(o, [&](Bytes& x) { put_f64(x, kBody + 12, nan); })).kind,
            DecodeErrorKind::not_finite);
  EXPECT_EQ(error_of(edited(o, [&](Bytes& x) { put_f64(x, kBody + 24, inf); })).kind,
            DecodeErrorKind::not_finite);  // range min
  EXPECT_EQ(error_of(edited(o, [&](Bytes& x) { put_f64(x, kBody + 32, nan); })).kind,
            DecodeErrorKind::not_finite);  // range max
  // Polyline point 0 x: kind, width, colour, closed, count, then the points.
  EXPECT_EQ(error_of(edited(o, [&](Bytes& x) { put_f32(x, kOverlayItems + 26, std::nanf("")); })).kind,
            DecodeErrorKind::bad_display_list);

  SessionBegin bad = s;
  bad.scenes[1].max = nan;
  EXPECT_FALSE(encode(bad, samples::token()).ok());
}

TEST(Messages, RejectsOutOfRangeValues) {
  const SessionBegin s = samples::session_begin();
  auto with32 = [&](std::size_t at, std::uint32_t v) {
    return error_of(edited(s, [&](Bytes& x) { put_le32(x, at, v); })).kind;
  };
  EXPECT_EQ(with32(kBody + 0, 0), DecodeErrorKind::bad_value);         // no ranks
  EXPECT_EQ(with32(kBody + 6, 0), DecodeErrorKind::bad_canvas);        // region width
  EXPECT_EQ(with32(kBody + 22, 61), DecodeErrorKind::bad_canvas);      // region x: 61 + 200 > 260
  EXPECT_EQ(with32(kBody + 18, kMaxCanvasSide + 1), DecodeErrorKind::bad_canvas);  // canvas height
  EXPECT_EQ(with32(kBody + 18, 169), DecodeErrorKind::bad_canvas);     // 20 + 150 > 169
  EXPECT_EQ(error_of(edited(s, [&](Bytes& x) { put_f32(x, kBody + 30, 1.5f); })).kind,
            DecodeErrorKind::bad_value);  // background red above 1
  EXPECT_EQ(error_of(edited(s, [&](Bytes& x) { put_f64(x, kBody + 42, 0.0); })).kind,
            DecodeErrorKind::bad_value);  // zero timeout
  const FrameOverlay o = samples::frame_overlay();
  EXPECT_EQ(error_of(edited(o, [&](Bytes& x) { put_f32(x, kOverlayItems + 1, -1.0f); })).kind,
            DecodeErrorKind::bad_display_list);  // negative line width
}

TEST(Messages, RejectsBadStrings) {
  const SessionBegin s = samples::session_begin();
  // The name's first byte becomes a lone continuation byte.
  EXPECT_EQ(error_of(edited(s, [&](Bytes& x) { x[kBody + 54] = 0x80; })).kind,
            DecodeErrorKind::bad_string);
  EXPECT_EQ(error_of(edited(s, [&](Bytes& x) { x[kBody + 55] = 0; })).kind,
            DecodeErrorKind::bad_string);
  SessionBegin sep = s;
  sep.scenes[1].prefix = "../x_";
  EXPECT_NE(encode(sep, samples::token()).error.find("path separator"), std::string::npos);
  // The same prefix sent anyway: encode a harmless one, then patch a '/' into the bytes.
  SessionBegin same = s;
  same.scenes[1].prefix = "..ax_";
  Bytes b = encoded(same);
  const std::string pattern = "..ax_";
  auto it = std::search(b.begin(), b.end(), pattern.begin(), pattern.end());
  ASSERT_NE(it, b.end());
  it[3] = '/';
  reseal(b);
  EXPECT_EQ(error_of(b).kind, DecodeErrorKind::bad_string);
  SessionBegin nofolder = s;
  nofolder.output_folder.clear();
  EXPECT_FALSE(encode(nofolder, samples::token()).ok());
  for (const char* bad : {"\xC0\x80", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xE2\x82", "\xFF"}) {
    SessionBegin u = s;
    u.scenes[0].label = bad;
    EXPECT_FALSE(encode(u, samples::token()).ok()) << "overlong/surrogate/too big/cut/invalid";
  }
}

TEST(Messages, CompositeModeAndEncodingMustAgree) {
  SessionBegin s = samples::session_begin();
  s.composite_mode = CompositeMode::abuffer;
  EXPECT_NE(encode(s, samples::token()).error.find("abuffer"), std::string::npos);
  s.wire_encoding = PixelEncoding::abuffer;
  EXPECT_TRUE(encode(s, samples::token()).ok());
  s.wire_encoding = PixelEncoding::abuffer16f;
  EXPECT_TRUE(encode(s, samples::token()).ok());
  s.composite_mode = CompositeMode::ordered;
  EXPECT_FALSE(encode(s, samples::token()).ok());
}

}  // namespace
}  // namespace helio::proto
