#pragma once
// A FieldSource that forwards to another and adds up the wall time spent inside it, so that
// the time render() holds the step can be told apart from the simulation's own time filling
// heliograph's buffers (RendererStats::source_ms).
#include <chrono>

#include "sim_side/field/field_source.hpp"

namespace helio {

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

 private:
  template <class Call>
  bool timed(Call call) {
    const auto t0 = std::chrono::steady_clock::now();
    const bool ok = call();
    ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return ok;
  }
  FieldSource& inner_;
  double ms_ = 0.0;
};

}  // namespace helio
