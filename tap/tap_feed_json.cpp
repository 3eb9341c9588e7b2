#include "tap/tap_feed_json.hpp"

#include "proto/json_text.hpp"

namespace helio {
namespace {

std::string str(const std::string& s) {
  std::string out;
  proto::append_json_string(out, s);
  return out;
}

std::string ms(std::int64_t v) { return std::to_string(v); }

}  // namespace

std::string frame_json(const KeptFrame& f, const std::string& prefix, const std::string& instance) {
  const proto::TapHeader& h = f.header;
  std::string out = "{\"id\": " + std::to_string(f.id);
  out += ", \"url\": " + str("/frame/" + std::to_string(f.id) + ".png?i=" + instance);
  out += ", \"prefix\": " + str(prefix);
  out += ", \"session\": " + std::to_string(h.session);
  out += ", \"cycle\": " + std::to_string(h.cycle);
  out += ", \"time\": " + proto::json_number(h.time);
  out += ", \"scene\": " + std::to_string(h.scene);
  out += ", \"field\": " + str(h.field);
  out += ", \"width\": " + std::to_string(h.width);
  out += ", \"height\": " + std::to_string(h.height);
  out += ", \"composite_ms\": " + proto::json_number(h.composite_ms);
  out += ", \"encode_ms\": " + proto::json_number(h.encode_ms);
  out += ", \"missing_ranks\": [";
  for (std::size_t i = 0; i < h.missing_ranks.size(); ++i) out += (i ? ", " : "") + std::to_string(h.missing_ranks[i]);
  out += "], \"bytes\": " + std::to_string(h.bytes);
  out += ", \"seq\": " + std::to_string(h.seq);
  out += ", \"png_bytes\": " + std::to_string(f.png.size());
  out += ", \"received_ms\": " + ms(f.received_ms) + "}";
  return out;
}

std::string timing_json(const TimingPoint& p) {
  return "{\"frame_id\": " + std::to_string(p.frame_id) + ", \"received_ms\": " + ms(p.received_ms) +
         ", \"prefix\": " + str(p.prefix) + ", \"cycle\": " + std::to_string(p.cycle) +
         ", \"composite_ms\": " + proto::json_number(p.composite_ms) + ", \"encode_ms\": " + proto::json_number(p.encode_ms) +
         ", \"missing_ranks\": " + std::to_string(p.missing_ranks) + ", \"lost\": " + std::to_string(p.lost) + "}";
}

std::string status_json(const FeedStatus& s, std::int64_t now_ms) {
  return std::string("{\"link\": \"") + tap_link_name(s.link) + "\", \"link_since_ms\": " + ms(s.link_since_ms) +
         ", \"quiet\": " + (s.quiet ? "true" : "false") + ", \"last_frame_ms\": " + ms(s.last_frame_ms) +
         ", \"frames\": " + std::to_string(s.frames) + ", \"lost\": " + std::to_string(s.lost) +
         ", \"incomplete\": " + std::to_string(s.incomplete) + ", \"now_ms\": " + ms(now_ms) + "}";
}

std::string state_json(const FeedSettings& settings, const FeedStatus& status,
                       const std::vector<FrameHistory::Scene>& scenes, std::size_t kept_bytes,
                       const std::vector<TimingPoint>& points, std::int64_t now_ms) {
  const HistoryLimits& l = settings.limits;
  std::string out = "{\"instance\": " + str(settings.instance) + ", \"endpoint\": " + str(settings.endpoint);
  out += ", \"limits\": {\"frames_per_scene\": " + std::to_string(l.frames_per_scene) +
         ", \"max_scenes\": " + std::to_string(l.max_scenes) + ", \"max_bytes\": " + std::to_string(l.max_bytes) + "}";
  out += ", \"quiet_after_s\": " + proto::json_number(settings.quiet_after_s);
  out += ", \"kept_bytes\": " + std::to_string(kept_bytes);
  out += ", \"status\": " + status_json(status, now_ms);
  out += ", \"scenes\": [";
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    out += (i ? ", " : "") + std::string("{\"prefix\": ") + str(scenes[i].prefix) + ", \"frames\": [";
    for (std::size_t k = 0; k < scenes[i].frames.size(); ++k)
      out += (k ? ", " : "") + frame_json(*scenes[i].frames[k], scenes[i].prefix, settings.instance);
    out += "]}";
  }
  out += "], \"points\": [";
  for (std::size_t i = 0; i < points.size(); ++i) out += (i ? ", " : "") + timing_json(points[i]);
  out += "]}";
  return out;
}

}  // namespace helio
