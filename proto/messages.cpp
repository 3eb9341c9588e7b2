#include "proto/messages.hpp"

namespace helio::proto {

const char* to_string(MessageType type) {
  switch (type) {
    case MessageType::session_begin: return "session begin";
    case MessageType::tile: return "tile";
    case MessageType::frame_overlay: return "frame overlay";
    case MessageType::session_end: return "session end";
  }
  return "unknown-type";
}

const char* to_string(CompositeMode mode) {
  switch (mode) {
    case CompositeMode::ordered: return "ordered";
    case CompositeMode::abuffer: return "abuffer";
  }
  return "unknown";
}

const char* to_string(DecodeErrorKind kind) {
  switch (kind) {
    case DecodeErrorKind::truncated: return "truncated";
    case DecodeErrorKind::bad_magic: return "bad_magic";
    case DecodeErrorKind::foreign_version: return "foreign_version";
    case DecodeErrorKind::length_mismatch: return "length_mismatch";
    case DecodeErrorKind::wrong_token: return "wrong_token";
    case DecodeErrorKind::crc_mismatch: return "crc_mismatch";
    case DecodeErrorKind::unknown_type: return "unknown_type";
    case DecodeErrorKind::malformed: return "malformed";
    case DecodeErrorKind::limit_exceeded: return "limit_exceeded";
    case DecodeErrorKind::bad_enum: return "bad_enum";
    case DecodeErrorKind::not_finite: return "not_finite";
    case DecodeErrorKind::bad_value: return "bad_value";
    case DecodeErrorKind::bad_canvas: return "bad_canvas";
    case DecodeErrorKind::box_outside_canvas: return "box_outside_canvas";
    case DecodeErrorKind::payload_size: return "payload_size";
    case DecodeErrorKind::bad_display_list: return "bad_display_list";
    case DecodeErrorKind::bad_string: return "bad_string";
  }
  return "unknown";
}

}  // namespace helio::proto
