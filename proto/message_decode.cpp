// Decoders of the wire messages. Order of checks (proto/README.md, "What a decoder rejects"):
// header (size, magic, version, length, token, CRC, type), then the body field by field with
// every count bounded by its limit and by the bytes left before anything is allocated, then
// the content rules shared with the encoders.
#include <string>

#include "proto/crc32c.hpp"
#include "proto/le_bytes.hpp"
#include "proto/message_checks.hpp"
#include "proto/messages.hpp"
#include "proto/token.hpp"

namespace helio::proto {
namespace {

constexpr std::size_t kCrcOffset = 12;

DecodeError err(DecodeErrorKind kind, std::string message) { return {kind, std::move(message)}; }

// Minimum encoded sizes of repeated elements: a count is refused when that many elements
// could not fit in the bytes left, so no allocation exceeds a small multiple of the message.
constexpr std::size_t kSceneMinBytes = 8 + 8 + 1 + 4 * 4;  // min, max, log, four strings
constexpr std::size_t kRgbaBytes = 16, kPointBytes = 8;
constexpr std::size_t kItemMinBytes = 1 + 16 + 1 + 4;  // an empty gradient is the smallest

class BodyParser {
 public:
  BodyParser(std::span<const std::uint8_t> body, std::string what) : r_(body), what_(std::move(what)) {}

  bool ok() const { return !error_; }
  LeReader& reader() { return r_; }

  // Fixed-size fields follow: fail unless n bytes are left.
  bool need(std::size_t n, const char* field) {
    if (ok() && r_.remaining() < n)
      fail(DecodeErrorKind::malformed, std::string("body ends inside ") + field + " (" +
                                           std::to_string(r_.remaining()) + " bytes left, " +
                                           std::to_string(n) + " needed)");
    return ok();
  }
  bool boolean(bool& out, const std::string& field) {
    if (!need(1, field.c_str())) return false;
    const std::uint8_t v = r_.u8();
    if (v > 1) fail(DecodeErrorKind::malformed, field + " is " + std::to_string(v) + ", not 0 or 1");
    out = v == 1;
    return ok();
  }
  bool str(std::string& out, const std::string& field) {
    std::uint32_t n = 0;
    if (!count(n, kMaxStringBytes, 1, field + " length")) return false;
    r_.chars(out, n);
    return ok();
  }
  // A u32 element count: within `limit`, and n * min_bytes must fit in what is left.
  bool count(std::uint32_t& n, std::uint32_t limit, std::size_t min_bytes, const std::string& field) {
    if (!need(4, field.c_str())) return false;
    n = r_.u32();
    if (n > limit)
      fail(DecodeErrorKind::limit_exceeded,
           field + " " + std::to_string(n) + " is above the limit " + std::to_string(limit));
    else if (std::uint64_t{n} * min_bytes > r_.remaining())
      fail(DecodeErrorKind::malformed, field + " " + std::to_string(n) + " needs at least " +
                                           std::to_string(std::uint64_t{n} * min_bytes) +
                                           " bytes, " + std::to_string(r_.remaining()) + " left");
    return ok();
  }
  void fail(DecodeErrorKind kind, const std::string& message) {
    if (!error_) error_ = err(kind, what_ + ": " + message);
  }
  // Everything read and nothing left over.
  std::optional<DecodeError> finish() {
    if (!error_ && r_.failed()) fail(DecodeErrorKind::malformed, "body ends early");
    if (!error_ && r_.remaining() != 0)
      fail(DecodeErrorKind::malformed, std::to_string(r_.remaining()) + " bytes after the body");
    return error_;
  }

 private:
  LeReader r_;
  std::string what_;
  std::optional<DecodeError> error_;
};

Rgba get_rgba(LeReader& r) {
  Rgba c;
  c.r = r.f32();
  c.g = r.f32();
  c.b = r.f32();
  c.a = r.f32();
  return c;
}

template <class M>
DecodeResult checked(M msg, BodyParser& p) {
  if (auto e = p.finish()) return *e;
  if (auto e = check_message(msg)) return *e;
  return msg;
}

DecodeResult parse_session_begin(std::span<const std::uint8_t> body, std::uint64_t session) {
  BodyParser p(body, "session begin");
  LeReader& r = p.reader();
  SessionBegin m;
  m.session_id = session;
  if (!p.need(4 + 1 + 1 + 6 * 4 + 3 * 4 + 8, "the fixed fields")) return *p.finish();
  m.sim_ranks = r.u32();
  m.composite_mode = static_cast<CompositeMode>(r.u8());
  m.wire_encoding = static_cast<PixelEncoding>(r.u8());
  m.region_width = r.u32();
  m.region_height = r.u32();
  m.canvas_width = r.u32();
  m.canvas_height = r.u32();
  m.region_x = r.u32();
  m.region_y = r.u32();
  m.background.r = r.f32();
  m.background.g = r.f32();
  m.background.b = r.f32();
  m.frame_timeout_s = r.f64();
  p.str(m.simulation_name, "simulation name");
  p.str(m.output_folder, "output folder");
  std::uint32_t scenes = 0;
  if (p.count(scenes, kMaxScenes, kSceneMinBytes, "scene count")) m.scenes.reserve(scenes);
  for (std::uint32_t i = 0; i < scenes && p.ok(); ++i) {
    const std::string at = "scene " + std::to_string(i) + " ";
    SceneInfo s;
    if (!p.need(16, (at + "min/max").c_str())) break;
    s.min = r.f64();
    s.max = r.f64();
    p.boolean(s.log, at + "log flag");
    p.str(s.prefix, at + "prefix");
    p.str(s.label, at + "label");
    p.str(s.field, at + "field");
    p.str(s.colormap, at + "colormap");
    m.scenes.push_back(std::move(s));
  }
  return checked(std::move(m), p);
}

DecodeResult parse_tile(std::span<const std::uint8_t> body, std::uint64_t session) {
  BodyParser p(body, "tile");
  LeReader& r = p.reader();
  Tile t;
  t.session_id = session;
  if (!p.need(kTileFixedSize - kHeaderSize, "the fixed fields")) return *p.finish();
  t.cycle = r.u64();
  t.scene_index = r.u32();
  t.sim_time = r.f64();
  t.sim_rank = r.u32();
  t.order_position = r.u32();
  t.canvas_width = r.u32();
  t.canvas_height = r.u32();
  t.box.x0 = r.u32();
  t.box.y0 = r.u32();
  t.box.width = r.u32();
  t.box.height = r.u32();
  t.encoding = static_cast<PixelEncoding>(r.u8());
  const std::uint32_t payload = r.u32();
  if (payload != r.remaining()) {
    p.fail(DecodeErrorKind::malformed, "payload length field says " + std::to_string(payload) +
                                           " bytes, " + std::to_string(r.remaining()) + " follow");
    return *p.finish();
  }
  // Header rules first (canvas, encoding, box, payload = area * pixel size), so a bad tile
  // is refused before its payload is copied. validate() sees no pixels yet, so for a
  // non-empty box it reports a payload_size error that the announced length may answer; a
  // span payload (no larger than the message) is checked once copied, by checked() below.
  if (auto e = check_message(t)) {
    const std::size_t bpp = bytes_per_pixel(t.encoding);  // box is inside the canvas here
    const bool answered = is_span_encoding(t.encoding) || t.box.area() * bpp == payload;
    if (e->kind != DecodeErrorKind::payload_size || !answered) return *e;
  } else if (payload != 0) {  // an empty box passed: it must come without payload
    return err(DecodeErrorKind::payload_size,
               describe(t) + ": " + std::to_string(payload) + " payload bytes for an empty box");
  }
  t.pixels.resize(payload);
  r.bytes(t.pixels.data(), payload);
  return checked(std::move(t), p);
}

DecodeResult parse_frame_overlay(std::span<const std::uint8_t> body, std::uint64_t session) {
  BodyParser p(body, "frame overlay");
  LeReader& r = p.reader();
  FrameOverlay m;
  m.session_id = session;
  if (!p.need(8 + 4 + 8 + 4 + 8 + 8, "the fixed fields")) return *p.finish();
  m.cycle = r.u64();
  m.scene_index = r.u32();
  m.sim_time = r.f64();
  m.expected_tiles = r.u32();
  m.range_min = r.f64();
  m.range_max = r.f64();
  std::uint32_t items = 0;
  if (p.count(items, kMaxDisplayItems, kItemMinBytes, "display item count"))
    m.overlay.items.reserve(items);
  for (std::uint32_t i = 0; i < items && p.ok(); ++i) {
    const std::string at = "display item " + std::to_string(i) + " ";
    if (!p.need(1, (at + "kind").c_str())) break;
    const std::uint8_t kind = r.u8();
    switch (kind) {
      case 0: {
        Polyline l;
        if (!p.need(4 + 16, (at + "polyline").c_str())) break;
        l.width = r.f32();
        l.color = get_rgba(r);
        p.boolean(l.closed, at + "closed flag");
        std::uint32_t n = 0;
        if (p.count(n, kMaxPolylinePoints, kPointBytes, at + "point count")) {
          l.points.resize(n);
          for (Point& q : l.points) {
            q.x = r.f32();
            q.y = r.f32();
          }
        }
        m.overlay.items.emplace_back(std::move(l));
        break;
      }
      case 1: {
        FilledRect f;
        if (!p.need(16 + 16, (at + "rectangle").c_str())) break;
        f.x0 = r.f32();
        f.y0 = r.f32();
        f.x1 = r.f32();
        f.y1 = r.f32();
        f.color = get_rgba(r);
        m.overlay.items.emplace_back(f);
        break;
      }
      case 2: {
        Gradient g;
        if (!p.need(16, (at + "gradient").c_str())) break;
        g.x0 = r.f32();
        g.y0 = r.f32();
        g.x1 = r.f32();
        g.y1 = r.f32();
        p.boolean(g.vertical, at + "vertical flag");
        std::uint32_t n = 0;
        if (p.count(n, kMaxLutEntries, kRgbaBytes, at + "colour count")) {
          g.colors.resize(n);
          for (Rgba& c : g.colors) c = get_rgba(r);
        }
        m.overlay.items.emplace_back(std::move(g));
        break;
      }
      case 3: {
        Text t;
        if (!p.need(16 + 1 + 16, (at + "text").c_str())) break;
        t.x = r.f32();
        t.y = r.f32();
        t.size_px = r.f32();
        t.angle_deg = r.f32();
        t.anchor = static_cast<Anchor>(r.u8());
        t.color = get_rgba(r);
        p.str(t.utf8, at + "string");
        m.overlay.items.emplace_back(std::move(t));
        break;
      }
      default:
        p.fail(DecodeErrorKind::bad_enum, at + "has unknown kind " + std::to_string(kind));
    }
  }
  return checked(std::move(m), p);
}

DecodeResult parse_session_end(std::span<const std::uint8_t> body, std::uint64_t session) {
  BodyParser p(body, "session end");
  LeReader& r = p.reader();
  SessionEnd m;
  m.session_id = session;
  if (!p.need(24, "the counts")) return *p.finish();
  m.last_cycle = r.u64();
  m.frames_sent = r.u64();
  m.frames_dropped = r.u64();
  return checked(m, p);
}

}  // namespace

PeekResult peek_header(std::span<const std::uint8_t> b) {
  PeekResult out;
  auto fail = [&](DecodeErrorKind kind, std::string message) {
    out.error = err(kind, std::move(message));
    return out;
  };
  // Magic, version and type sit in the first 8 bytes in every protocol version, so a
  // foreign version is recognized as such even when the rest of its header differs.
  if (b.size() < 4) return fail(DecodeErrorKind::truncated, "message of " + std::to_string(b.size()) + " bytes, shorter than the magic");
  if (b[0] != 'H' || b[1] != 'L' || b[2] != 'I' || b[3] != 'O')
    return fail(DecodeErrorKind::bad_magic, "message does not start with \"HLIO\"");
  if (b.size() < 8) return fail(DecodeErrorKind::truncated, "message of " + std::to_string(b.size()) + " bytes, shorter than the version and type");
  LeReader r(b.subspan(4));
  Header& h = out.header;
  h.version = r.u16();
  h.type = static_cast<MessageType>(r.u16());
  if (h.version != kProtocolVersion)
    return fail(DecodeErrorKind::foreign_version,
                "message has protocol version " + std::to_string(h.version) +
                    ", this build speaks version " + std::to_string(kProtocolVersion));
  if (b.size() < kHeaderSize)
    return fail(DecodeErrorKind::truncated, "message of " + std::to_string(b.size()) +
                                                " bytes, shorter than the " +
                                                std::to_string(kHeaderSize) + "-byte header");
  h.total_length = r.u32();
  h.crc = r.u32();
  r.bytes(h.token.data(), h.token.size());
  h.session_id = r.u64();
  if (h.total_length > b.size())
    return fail(DecodeErrorKind::truncated, "header announces " + std::to_string(h.total_length) +
                                                " bytes, only " + std::to_string(b.size()) +
                                                " arrived");
  if (h.total_length != b.size())
    return fail(DecodeErrorKind::length_mismatch,
                "header announces " + std::to_string(h.total_length) + " bytes, " +
                    std::to_string(b.size()) + " arrived");
  out.ok = true;
  return out;
}

DecodeResult decode(std::span<const std::uint8_t> b, const SessionToken& expected_token) {
  const PeekResult peek = peek_header(b);
  if (!peek.ok) return peek.error;
  const Header& h = peek.header;
  if (!tokens_equal(h.token, expected_token))
    return err(DecodeErrorKind::wrong_token, std::string(to_string(h.type)) +
                                                 " message carries a wrong session token");
  const std::uint8_t zero[4] = {0, 0, 0, 0};
  std::uint32_t crc = crc32c(b.first(kCrcOffset));
  crc = crc32c_extend(crc, zero);
  crc = crc32c_extend(crc, b.subspan(kCrcOffset + 4));
  if (crc != h.crc)
    return err(DecodeErrorKind::crc_mismatch, std::string(to_string(h.type)) +
                                                  " message fails its CRC32C check (corrupted)");
  const auto body = b.subspan(kHeaderSize);
  switch (h.type) {
    case MessageType::session_begin: return parse_session_begin(body, h.session_id);
    case MessageType::tile: return parse_tile(body, h.session_id);
    case MessageType::frame_overlay: return parse_frame_overlay(body, h.session_id);
    case MessageType::session_end: return parse_session_end(body, h.session_id);
  }
  return err(DecodeErrorKind::unknown_type,
             "unknown message type " + std::to_string(static_cast<unsigned>(h.type)));
}

}  // namespace helio::proto
