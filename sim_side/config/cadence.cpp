#include "sim_side/config/cadence.hpp"

#include <cmath>

namespace helio {

Cadence resolve_cadence(const Config& config, std::string* warning) {
  const RenderConfig& r = config.render;
  const SimulationConfig& s = config.simulation;
  Cadence c;
  if (r.interval > 0) {
    c.interval = r.interval;
  } else if (r.interval_time > 0) {
    c.interval_time = r.interval_time;
  } else if (s.output_interval > 0) {
    c.interval = s.output_interval;
  } else if (s.output_interval_time > 0) {
    c.interval_time = s.output_interval_time;
  }
  if (r.enable && !c.active() && warning)
    *warning =
        "render.enable is true but no cadence is set (render.interval, render.interval_time, "
        "output.interval, output.interval_time): rendering stays off";
  return c;
}

bool CadenceClock::due(std::uint64_t step, double time) {
  if (cadence_.interval > 0) return step % cadence_.interval == 0;
  if (!(cadence_.interval_time > 0) || !std::isfinite(time)) return false;
  const double dt = cadence_.interval_time;
  // Times accumulate rounding error (t = n * dt in floating point), so a frame is due a hair
  // before its nominal time rather than one step late.
  const double slack = 1e-9 * dt;
  if (started_ && time + slack < next_time_) return false;
  started_ = true;
  next_time_ = (std::floor((time + slack) / dt) + 1.0) * dt;
  return true;
}

}  // namespace helio
