#pragma once
// The JSON helio-tap's page reads: frames, timing points, status, and the whole state a page
// starts from. Field names are the page's contract (tap_page.js); keep them in step.
#include <cstdint>
#include <string>
#include <vector>

#include "tap/frame_history.hpp"
#include "tap/tap_feed.hpp"

namespace helio {

// {"id", "url", "prefix", "session", "cycle", "time", "scene", "field", "width", "height",
//  "composite_ms", "encode_ms", "missing_ranks", "bytes", "seq", "png_bytes", "received_ms"}
std::string frame_json(const KeptFrame& frame, const std::string& prefix, const std::string& instance);
std::string timing_json(const TimingPoint& point);
// {"link", "link_since_ms", "quiet", "last_frame_ms", "frames", "lost", "incomplete", "now_ms"}
std::string status_json(const FeedStatus& status, std::int64_t now_ms);

// {"instance", "endpoint", "limits": {...}, "quiet_after_s", "kept_bytes", "status": {...},
//  "scenes": [{"prefix", "frames": [...]}], "points": [...]}
std::string state_json(const FeedSettings& settings, const FeedStatus& status,
                       const std::vector<FrameHistory::Scene>& scenes, std::size_t kept_bytes,
                       const std::vector<TimingPoint>& points, std::int64_t now_ms);

}  // namespace helio
