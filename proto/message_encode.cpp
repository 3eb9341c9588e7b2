// Encoders of the wire messages; proto/README.md is the layout they follow.
#include <limits>

#include "proto/crc32c.hpp"
#include "proto/le_bytes.hpp"
#include "proto/message_checks.hpp"
#include "proto/messages.hpp"

namespace helio::proto {
namespace {

constexpr std::uint8_t kMagic[4] = {'H', 'L', 'I', 'O'};
constexpr std::size_t kLengthOffset = 8, kCrcOffset = 12;

void put_at(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void begin(std::vector<std::uint8_t>& out, MessageType type, const SessionToken& token,
           std::uint64_t session_id) {
  LeWriter w(out);
  w.bytes(kMagic);
  w.u16(kProtocolVersion);
  w.u16(static_cast<std::uint16_t>(type));
  w.u32(0);  // total length, patched in finish()
  w.u32(0);  // CRC, patched in finish()
  w.bytes(token);
  w.u64(session_id);
}

// Patches length and CRC (computed with the CRC field still zero).
EncodeResult finish(std::vector<std::uint8_t> out) {
  if (out.size() > std::numeric_limits<std::uint32_t>::max())
    return {{}, "message of " + std::to_string(out.size()) + " bytes exceeds the 4 GiB wire limit"};
  put_at(out, kLengthOffset, static_cast<std::uint32_t>(out.size()));
  put_at(out, kCrcOffset, crc32c(out));
  return {std::move(out), {}};
}

void put_rgba(LeWriter& w, const Rgba& c) {
  w.f32(c.r);
  w.f32(c.g);
  w.f32(c.b);
  w.f32(c.a);
}

struct ItemWriter {
  LeWriter& w;
  void operator()(const Polyline& p) {
    w.u8(0);
    w.f32(p.width);
    put_rgba(w, p.color);
    w.boolean(p.closed);
    w.u32(static_cast<std::uint32_t>(p.points.size()));
    for (const Point& q : p.points) {
      w.f32(q.x);
      w.f32(q.y);
    }
  }
  void operator()(const FilledRect& r) {
    w.u8(1);
    for (float v : {r.x0, r.y0, r.x1, r.y1}) w.f32(v);
    put_rgba(w, r.color);
  }
  void operator()(const Gradient& g) {
    w.u8(2);
    for (float v : {g.x0, g.y0, g.x1, g.y1}) w.f32(v);
    w.boolean(g.vertical);
    w.u32(static_cast<std::uint32_t>(g.colors.size()));
    for (const Rgba& c : g.colors) put_rgba(w, c);
  }
  void operator()(const Text& t) {
    w.u8(3);
    for (float v : {t.x, t.y, t.size_px, t.angle_deg}) w.f32(v);
    w.u8(static_cast<std::uint8_t>(t.anchor));
    put_rgba(w, t.color);
    w.str(t.utf8);
  }
};

}  // namespace

EncodeResult encode(const SessionBegin& m, const SessionToken& token) {
  if (auto e = check_message(m)) return {{}, e->message};
  std::vector<std::uint8_t> out;
  begin(out, MessageType::session_begin, token, m.session_id);
  LeWriter w(out);
  w.u32(m.sim_ranks);
  w.u8(static_cast<std::uint8_t>(m.composite_mode));
  w.u8(static_cast<std::uint8_t>(m.wire_encoding));
  for (std::uint32_t v : {m.region_width, m.region_height, m.canvas_width, m.canvas_height,
                          m.region_x, m.region_y})
    w.u32(v);
  w.f32(m.background.r);
  w.f32(m.background.g);
  w.f32(m.background.b);
  w.f64(m.frame_timeout_s);
  w.str(m.simulation_name);
  w.str(m.output_folder);
  w.u32(static_cast<std::uint32_t>(m.scenes.size()));
  for (const SceneInfo& s : m.scenes) {
    w.f64(s.min);
    w.f64(s.max);
    w.boolean(s.log);
    w.str(s.prefix);
    w.str(s.label);
    w.str(s.field);
    w.str(s.colormap);
  }
  return finish(std::move(out));
}

EncodeResult encode(const Tile& t, const SessionToken& token) {
  if (auto e = check_message(t)) return {{}, e->message};
  if (t.pixels.size() > std::numeric_limits<std::uint32_t>::max() - kTileFixedSize)
    return {{}, describe(t) + ": payload exceeds the 4 GiB wire limit"};
  std::vector<std::uint8_t> out;
  out.reserve(kTileFixedSize + t.pixels.size());
  begin(out, MessageType::tile, token, t.session_id);
  LeWriter w(out);
  w.u64(t.cycle);
  w.u32(t.scene_index);
  w.f64(t.sim_time);
  w.u32(t.sim_rank);
  w.u32(t.order_position);
  w.u32(t.canvas_width);
  w.u32(t.canvas_height);
  w.u32(t.box.x0);
  w.u32(t.box.y0);
  w.u32(t.box.width);
  w.u32(t.box.height);
  w.u8(static_cast<std::uint8_t>(t.encoding));
  w.u32(static_cast<std::uint32_t>(t.pixels.size()));
  w.bytes(t.pixels);
  return finish(std::move(out));
}

EncodeResult encode(const FrameOverlay& m, const SessionToken& token) {
  if (auto e = check_message(m)) return {{}, e->message};
  std::vector<std::uint8_t> out;
  begin(out, MessageType::frame_overlay, token, m.session_id);
  LeWriter w(out);
  w.u64(m.cycle);
  w.u32(m.scene_index);
  w.f64(m.sim_time);
  w.u32(m.expected_tiles);
  w.f64(m.range_min);
  w.f64(m.range_max);
  w.u32(static_cast<std::uint32_t>(m.overlay.items.size()));
  for (const Primitive& item : m.overlay.items) std::visit(ItemWriter{w}, item);
  return finish(std::move(out));
}

EncodeResult encode(const SessionEnd& m, const SessionToken& token) {
  std::vector<std::uint8_t> out;
  begin(out, MessageType::session_end, token, m.session_id);
  LeWriter w(out);
  w.u64(m.last_cycle);
  w.u64(m.frames_sent);
  w.u64(m.frames_dropped);
  return finish(std::move(out));
}

EncodeResult encode(const Message& m, const SessionToken& token) {
  return std::visit([&](const auto& msg) { return encode(msg, token); }, m);
}

}  // namespace helio::proto
