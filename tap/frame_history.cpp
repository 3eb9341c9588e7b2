#include "tap/frame_history.hpp"

#include <algorithm>

namespace helio {

std::string check_history_limits(const HistoryLimits& l) {
  if (l.frames_per_scene == 0) return "frames per scene must be at least 1";
  if (l.max_scenes == 0) return "the number of scenes must be at least 1";
  if (l.max_bytes == 0) return "the memory for frames must be more than 0 bytes";
  return "";
}

FrameHistory::FramePtr FrameHistory::add(const std::string& prefix, proto::TapHeader header, std::vector<std::uint8_t> png,
                                         std::int64_t received_ms) {
  auto frame = std::make_shared<KeptFrame>();
  frame->id = next_id_++;
  frame->header = std::move(header);
  frame->png = std::move(png);
  frame->received_ms = received_ms;

  auto it = scenes_.find(prefix);
  if (it == scenes_.end()) {
    while (!scenes_.empty() && scenes_.size() >= limits_.max_scenes) {
      // The scene whose newest frame is oldest has been quiet longest.
      auto stale = std::min_element(scenes_.begin(), scenes_.end(), [](const auto& a, const auto& b) {
        return a.second.back()->id < b.second.back()->id;
      });
      drop_scene(stale);
    }
    it = scenes_.emplace(prefix, std::vector<FramePtr>{}).first;
  }
  // Oldest first by cycle within a session: the group's writers finish frames out of order,
  // and a late frame must not pass for the scene's newest. A new session (a restarted run,
  // whose cycles start again) goes after everything kept.
  auto& list = it->second;
  auto at = list.end();
  while (at != list.begin() && (*(at - 1))->header.session == frame->header.session &&
         (*(at - 1))->header.cycle > frame->header.cycle)
    --at;
  list.insert(at, frame);
  bytes_ += frame->png.size();
  ++frames_;
  if (it->second.size() > limits_.frames_per_scene) {
    bytes_ -= it->second.front()->png.size();
    --frames_;
    it->second.erase(it->second.begin());
  }
  while (bytes_ > limits_.max_bytes && frames_ > 1) drop_oldest(frame.get());
  return frame;
}

void FrameHistory::drop_oldest(const KeptFrame* keep) {
  // Each scene's first frame is its oldest cycle; of those, the one that came first goes.
  // `keep` (the frame just added) is spared only while it is its scene's one frame: a late
  // frame at the front of a longer list is the oldest there and may go, so the loop in add()
  // always finds something to drop while frames_ > 1.
  auto oldest = scenes_.end();
  for (auto it = scenes_.begin(); it != scenes_.end(); ++it) {
    const FramePtr& first = it->second.front();
    if (first.get() == keep && it->second.size() == 1) continue;
    if (oldest == scenes_.end() || first->id < oldest->second.front()->id) oldest = it;
  }
  if (oldest == scenes_.end()) return;
  std::vector<FramePtr>& frames = oldest->second;
  bytes_ -= frames.front()->png.size();
  --frames_;
  frames.erase(frames.begin());
  if (frames.empty()) scenes_.erase(oldest);
}

void FrameHistory::drop_scene(std::map<std::string, std::vector<FramePtr>>::iterator it) {
  for (const FramePtr& f : it->second) bytes_ -= f->png.size();
  frames_ -= it->second.size();
  scenes_.erase(it);
}

FrameHistory::FramePtr FrameHistory::find(std::uint64_t id) const {
  // Linear: a scene's frames are in cycle order, not id order, and it keeps a few.
  for (const auto& [prefix, frames] : scenes_)
    for (const FramePtr& f : frames)
      if (f->id == id) return f;
  return nullptr;
}

FrameHistory::FramePtr FrameHistory::latest(const std::string& prefix) const {
  const auto it = scenes_.find(prefix);
  return it == scenes_.end() || it->second.empty() ? nullptr : it->second.back();
}

std::vector<std::uint64_t> FrameHistory::ids(const std::string& prefix) const {
  std::vector<std::uint64_t> out;
  if (auto it = scenes_.find(prefix); it != scenes_.end())
    for (const FramePtr& f : it->second) out.push_back(f->id);
  return out;
}

std::vector<FrameHistory::Scene> FrameHistory::scenes() const {
  std::vector<Scene> out;
  out.reserve(scenes_.size());
  for (const auto& [prefix, frames] : scenes_) out.push_back({prefix, frames});
  std::stable_sort(out.begin(), out.end(), [](const Scene& a, const Scene& b) {
    return a.frames.back()->header.scene < b.frames.back()->header.scene;
  });  // the map already ordered them by prefix
  return out;
}

}  // namespace helio
