#pragma once
// A FieldSource that forwards to another and adds up the wall and thread CPU time spent
// inside it, so that the time render() holds the step can be told apart from the
// simulation's own time filling heliograph's buffers (RendererStats::source_ms).
#include <chrono>
#include <ctime>

#include "sim_side/field/field_source.hpp"

namespace helio {

// CPU time of the calling thread, ms: what it computed, without the time it waited or was
// descheduled (on a CPU device the background render's threads compete for the same cores).
inline double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

class TimedSource final : public FieldSource {
 public:
  explicit TimedSource(FieldSource& inner) : inner_(inner) {}
  bool moment(const FieldRequest& request, const BlockView& out) override {
    return timed([&] { return inner_.moment(request, out); });
  }
  bool vector_component(VectorField field, int component, const BlockView& out) override {
    return timed([&] { return inner_.vector_component(field, component, out); });
  }
  double ms() const { return ms_; }
  double cpu_ms() const { return cpu_ms_; }

 private:
  template <class Call>
  bool timed(Call call) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_ms();
    const bool ok = call();
    ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    cpu_ms_ += thread_cpu_ms() - c0;
    return ok;
  }
  FieldSource& inner_;
  double ms_ = 0.0, cpu_ms_ = 0.0;
};

}  // namespace helio
