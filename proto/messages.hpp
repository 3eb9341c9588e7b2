#pragma once
// The versioned wire messages between the simulation and the compositor, and their
// encoders and decoders. proto/README.md specifies the byte layout; this header is the
// C++ view of it.
//
// Every message is one fixed 56-byte header {magic "HLIO", version, type, total length,
// CRC32C, 32-byte session token, session id} and a body. The session id lives in the header
// only: encoders take it from the struct's session_id field, decoders fill that field from
// the header.
//
// Decoding never throws, never reads outside the buffer, rejects anything the spec rejects
// with a typed error, and checks the token before it allocates anything sized by the
// message. A message that encodes successfully always decodes back to an equal struct.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "proto/display_list.hpp"
#include "proto/tile.hpp"

namespace helio::proto {

inline constexpr std::uint16_t kProtocolVersion = 5;  // 2: span tiles; 3: no scene LUT; 4: answers; 5: frame ranges
inline constexpr std::size_t kHeaderSize = 56;
inline constexpr std::size_t kTokenSize = 32;

// Limits a decoder enforces (an encoder refuses to produce anything beyond them).
inline constexpr std::uint32_t kMaxScenes = 256;
inline constexpr std::uint32_t kMaxStringBytes = 4096;
inline constexpr std::uint32_t kMaxLutEntries = 65536;     // the cap on gradient colours
inline constexpr std::uint32_t kMaxDisplayItems = 100000;
inline constexpr std::uint32_t kMaxPolylinePoints = 1000000;  // per polyline
inline constexpr std::uint32_t kMaxSimRanks = 1u << 24;
inline constexpr double kMaxFrameTimeout = 86400.0;         // seconds
// kMaxCanvasSide (proto/tile.hpp) bounds every width and height.

// The shared secret of a session: the compositor draws it, writes it to its contact file,
// and rejects every message whose header carries another one. See proto/token.hpp.
using SessionToken = std::array<std::uint8_t, kTokenSize>;

enum class MessageType : std::uint16_t {
  session_begin = 1,
  tile = 2,
  frame_overlay = 3,
  session_end = 4,
};
const char* to_string(MessageType type);

// How the compositor merges the tiles of one frame.
enum class CompositeMode : std::uint8_t {
  ordered = 0,  // front-to-back "over" in the tiles' order_position (rgba8 / rgba16f tiles)
  abuffer = 1,  // per-pixel merge by fragment depth (abuffer / abuffer16f tiles; the dome)
};
const char* to_string(CompositeMode mode);

struct Rgb {
  float r = 0, g = 0, b = 0;  // each in [0, 1]
  bool operator==(const Rgb&) const = default;
};

// What the compositor needs to know about one scene of the [render] table.
struct SceneInfo {
  std::string prefix;    // output file name prefix; no '/', '\\' or NUL
  std::string label;     // colorbar label / PNG metadata
  std::string field;     // the field expression as written
  double min = 0.0, max = 1.0;  // finite; as configured (0 and 1 for ends taken from the data:
                                // each frame's FrameOverlay carries the range it maps)
  bool log = false;
  std::string colormap;  // canonical colormap name
  bool operator==(const SceneInfo&) const = default;
};

// First message of a session; the compositor creates the session's state from it.
// The protocol version travels in every header, not here.
struct SessionBegin {
  std::uint64_t session_id = 0;
  std::string simulation_name;
  std::string output_folder;  // non-empty, no NUL; where the PNGs go
  std::uint32_t sim_ranks = 1;  // 1..kMaxSimRanks
  CompositeMode composite_mode = CompositeMode::ordered;
  // ordered: rgba8 or rgba16f; abuffer: abuffer or abuffer16f. Every tile of the session uses it.
  PixelEncoding wire_encoding = PixelEncoding::rgba8;
  // The render region (what tiles cover: Tile::canvas_width/height equal these) ...
  std::uint32_t region_width = 0, region_height = 0;
  // ... sits at (region_x, region_y) in the written canvas (which adds e.g. an outside
  // colorbar). region_x + region_width <= canvas_width, likewise for y.
  std::uint32_t canvas_width = 0, canvas_height = 0;
  std::uint32_t region_x = 0, region_y = 0;
  Rgb background;               // applied once at the root
  double frame_timeout_s = 30;  // (0, kMaxFrameTimeout]
  std::vector<SceneInfo> scenes;  // at most kMaxScenes
  bool operator==(const SessionBegin&) const = default;
};

// The per-frame overlay of one scene; also tells the compositor how many tiles make the frame.
struct FrameOverlay {
  std::uint64_t session_id = 0;
  std::uint64_t cycle = 0;
  std::uint32_t scene_index = 0;
  double sim_time = 0.0;             // finite
  std::uint32_t expected_tiles = 0;  // tiles that make this frame; 0 = one per sim rank
  // The values this frame's colours map (an automatic range changes from frame to frame; the
  // session's SceneInfo holds only the configured one). Finite.
  double range_min = 0.0, range_max = 1.0;
  DisplayList overlay;               // in canvas pixels (see SessionBegin)
  bool operator==(const FrameOverlay&) const = default;
};

struct SessionEnd {
  std::uint64_t session_id = 0;
  std::uint64_t last_cycle = 0;
  std::uint64_t frames_sent = 0;     // frames whose tiles this side sent
  std::uint64_t frames_dropped = 0;  // frames the simulation side dropped (e.g. send queue full)
  bool operator==(const SessionEnd&) const = default;
};

// Tile (proto/tile.hpp) is the fourth message.
using Message = std::variant<SessionBegin, Tile, FrameOverlay, SessionEnd>;

enum class DecodeErrorKind : std::uint8_t {
  truncated,        // shorter than the header
  bad_magic,        // does not start with "HLIO"
  foreign_version,  // another protocol version; the message names both
  length_mismatch,  // header's total length != bytes received
  wrong_token,      // token differs from the session's
  crc_mismatch,
  unknown_type,
  malformed,        // body ends early, has trailing bytes, a bool not 0/1
  limit_exceeded,   // a count or string length above its limit
  bad_enum,         // a value outside a known enum
  not_finite,       // NaN or infinity where a finite value is required
  bad_value,        // a value out of its range (colour outside [0, 1], zero size, ...)
  bad_canvas,       // canvas / region sizes
  box_outside_canvas,
  payload_size,     // tile payload != area * bytes per pixel
  bad_display_list,
  bad_string,       // not UTF-8, or a NUL / path separator where forbidden
};
const char* to_string(DecodeErrorKind kind);

struct DecodeError {
  DecodeErrorKind kind = DecodeErrorKind::malformed;
  std::string message;  // names the message type and the field
};

using DecodeResult = std::variant<DecodeError, SessionBegin, Tile, FrameOverlay, SessionEnd>;

// Checks everything in order (see proto/README.md) and returns the message or the first error.
DecodeResult decode(std::span<const std::uint8_t> bytes, const SessionToken& expected_token);

struct Header {
  std::uint16_t version = 0;
  MessageType type = MessageType::session_begin;  // may hold an unknown value
  std::uint32_t total_length = 0;
  std::uint32_t crc = 0;
  SessionToken token{};
  std::uint64_t session_id = 0;
};

struct PeekResult {
  Header header;
  bool ok = false;
  DecodeError error;  // when !ok: truncated, bad_magic, foreign_version or length_mismatch
};

// Reads the header without checking token, CRC, type or body (cheap routing / logging).
PeekResult peek_header(std::span<const std::uint8_t> bytes);

struct EncodeResult {
  std::vector<std::uint8_t> bytes;  // empty on error
  std::string error;                // empty on success; names the field that is invalid
  bool ok() const { return error.empty(); }
};

// Each encoder validates its input with the same rules the decoder applies.
EncodeResult encode(const SessionBegin& msg, const SessionToken& token);
EncodeResult encode(const Tile& msg, const SessionToken& token);
EncodeResult encode(const FrameOverlay& msg, const SessionToken& token);
EncodeResult encode(const SessionEnd& msg, const SessionToken& token);
EncodeResult encode(const Message& msg, const SessionToken& token);

// Bytes of a tile message before its payload (header + fixed tile fields).
inline constexpr std::size_t kTileFixedSize = kHeaderSize + 57;

// The largest legal tile message of a session whose tiles cover `width` x `height` pixels in
// `encoding`: a tile covering all of it. Anything longer cannot be a valid tile of that session.
inline std::uint64_t largest_tile_message(std::uint32_t width, std::uint32_t height, PixelEncoding encoding) {
  return kTileFixedSize + std::uint64_t{width} * height * bytes_per_pixel(encoding);
}

}  // namespace helio::proto
