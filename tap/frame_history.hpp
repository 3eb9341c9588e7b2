#pragma once
// The frames helio-tap keeps in memory for its web page: the last few of each scene, within
// bounds fixed at start: at most `frames_per_scene` per scene, `max_scenes` scenes and
// `max_bytes` of PNG data in all. The newest frame is always kept, so PNG memory never
// exceeds max_bytes plus one frame. Not thread-safe (TapFeed guards it).
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "proto/tap_header.hpp"

namespace helio {

struct KeptFrame {
  std::uint64_t id = 0;  // the tap's own number, from 1 in arrival order
  proto::TapHeader header;
  std::vector<std::uint8_t> png;
  std::int64_t received_ms = 0;  // Unix time in ms when the tap got it
};

struct HistoryLimits {
  std::size_t frames_per_scene = 16;
  std::size_t max_scenes = 64;
  std::size_t max_bytes = std::size_t{256} << 20;
};

// Why `limits` cannot be used; empty when they can.
std::string check_history_limits(const HistoryLimits& limits);

class FrameHistory {
 public:
  using FramePtr = std::shared_ptr<const KeptFrame>;  // shared: a reply may outlive eviction
  struct Scene {
    std::string prefix;
    std::vector<FramePtr> frames;  // oldest first: by cycle within a session, sessions in arrival order
  };

  explicit FrameHistory(const HistoryLimits& limits) : limits_(limits) {}

  // Keeps the frame under its scene (the tap topic `prefix`), then drops the oldest frames
  // (or, past max_scenes, the scene updated longest ago) until the limits hold again.
  FramePtr add(const std::string& prefix, proto::TapHeader header, std::vector<std::uint8_t> png, std::int64_t received_ms);

  FramePtr find(std::uint64_t id) const;  // null when not (or no longer) kept
  FramePtr latest(const std::string& prefix) const;  // that scene's newest; null when none
  std::vector<std::uint64_t> ids(const std::string& prefix) const;  // that scene's, oldest first
  // Ordered by the scene index of each scene's newest frame, then by prefix.
  std::vector<Scene> scenes() const;

  std::size_t bytes() const { return bytes_; }
  std::size_t frame_count() const { return frames_; }
  const HistoryLimits& limits() const { return limits_; }

 private:
  void drop_oldest(const KeptFrame* keep);
  void drop_scene(std::map<std::string, std::vector<FramePtr>>::iterator it);

  HistoryLimits limits_;
  std::map<std::string, std::vector<FramePtr>> scenes_;  // oldest first in each
  std::size_t bytes_ = 0, frames_ = 0;
  std::uint64_t next_id_ = 1;
};

}  // namespace helio
