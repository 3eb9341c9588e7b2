#pragma once
// Automatic colour ranges: what a scene's ends not fixed in the file become, frame by frame.
// The renderer reduces the data's range over every rank on the time step (render() scans the
// scene's active cells and adds one small reduction per call, two with percentiles) and this
// decides, from that and the scene's policy, the range the frame maps, its colorbar shows and
// its PNG records. Pure: the same on every rank, so every rank maps a frame alike.
#include <optional>

#include "sim_side/config/config.hpp"
#include "sim_side/field/global_range.hpp"

namespace helio {

// What a scene carries from frame to frame: the data range its policy holds (grow: the union
// so far; first: the first frame's; frame: the last), unset before any usable value.
struct AutoRangeState {
  std::optional<ValueRange> held;
};

// What this frame's data must give: nothing (both ends fixed, or `first` once held), the range
// of its values, or, with percentiles, a histogram as well.
enum class RangeNeed { none, extremes, percentiles };
RangeNeed range_need(const SceneConfig& scene, const AutoRangeState& state);

// The range the frame maps. `data`: this frame's global data range (its percentile ends when
// the scene asks for them; positive values only for a log scene), unset when the frame has no
// usable value or was not asked for one. Fixed ends stay as given; an empty or reversed result
// (a constant field, an automatic end beyond a fixed one) is widened so that min < max always,
// log scenes keep min > 0, and the policy's state is updated.
ValueRange resolve_range(const SceneConfig& scene, const std::optional<ValueRange>& data, AutoRangeState& state);

// The field lines' automatic colour range (render.fieldlines min >= max) in a scene's terms,
// for range_need / resolve_range.
inline SceneConfig line_range_scene(const FieldLinesConfig& lines) {
  SceneConfig s;
  s.auto_min = s.auto_max = true;
  s.log = lines.log;
  s.range_policy = lines.range_policy;
  return s;
}

// The scene as a frame that maps `range` shows it (its colorbar, its PNG's min and max).
inline SceneConfig with_range(SceneConfig scene, const ValueRange& range) {
  scene.min = range.lo;
  scene.max = range.hi;
  return scene;
}

}  // namespace helio
