#pragma once
// When to render: every `interval` steps, or every `interval_time` of simulation time,
// falling back on the [output] cadence. The decision depends only on (step, time), which
// every rank has, so all ranks render the same steps.
#include <cstdint>
#include <string>

#include "sim_side/config/config.hpp"

namespace helio {

struct Cadence {
  std::uint64_t interval = 0;   // > 0: step cadence
  double interval_time = -1.0;  // > 0: time cadence
  bool active() const { return interval > 0 || interval_time > 0; }
};

// Resolves the cadence. `warning` receives a message when rendering is enabled but no
// cadence exists anywhere (rendering then stays off).
Cadence resolve_cadence(const Config& config, std::string* warning);

// Tracks time-cadence frames: due() is true when `time` has reached the next multiple of
// interval_time (the first frame at the first call). Step cadence: step % interval == 0.
class CadenceClock {
 public:
  explicit CadenceClock(Cadence c) : cadence_(c) {}
  bool due(std::uint64_t step, double time);  // advances the clock when it returns true

 private:
  Cadence cadence_;
  double next_time_ = 0.0;
  bool started_ = false;
};

}  // namespace helio
