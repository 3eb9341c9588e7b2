#pragma once
// What a march renderer keeps for pre-integration (preintegration.hpp): the tables of the
// last few transfer functions and steps (the scenes of a run take turns on one renderer, and
// a table costs tens of ms to build), the device buffers holding the one in use, and the
// march kernel's builds (MarchBuilds: each compiled on first use, so a run without
// pre-integration never compiles that one).
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "sim_side/render/device/device_buffer.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"
#include "sim_side/geometry/box.hpp"
#include "sim_side/render/preintegration.hpp"

namespace helio {

// The three buffer arguments the pre-integrated kernels take, and 1 / ds0 for their parameters.
struct PreintegrationArgs {
  const cl::Buffer* table = nullptr;
  const cl::Buffer* lut = nullptr;
  const cl::Buffer* interval_log = nullptr;
  float inv_ds0 = 0.0f;
  // Sets kernel arguments first .. first + 2; without pre-integration (null buffers) binds
  // `unused` in their place, which the point-sampled build never reads.
  void set_args(cl::Kernel& kernel, cl_uint first, const cl::Buffer& unused) const;
};

class PreintegrationCache {
 public:
  // The table of `reference_lut` for steps ds (ds0 from `domain`, as frame_lut takes it),
  // built if new and uploaded if the device holds another.
  PreintegrationArgs bind(OpenClRuntime& rt, std::span<const Rgba> reference_lut, double ds, const Box& domain);
  std::size_t device_bytes() const { return table_.bytes + lut_.bytes + interval_log_.bytes; }

 private:
  std::vector<PreintegratedTf> tables_;
  const PreintegratedTf* on_device_ = nullptr;
  DeviceBuffer table_, lut_, interval_log_;
};

// Kernel `kernel` of program `program` in the builds a frame can ask for, each built at its
// first use: point-sampled (built at once), pre-integrated (-DHELIO_PREINTEGRATE=1), shaded
// (-DHELIO_SHADE=1; the raymarch only, never with pre-integration), and with the brick walk
// (-DHELIO_BRICK_WALK=1; the raymarch's point march with tubes, raymarch.cl; pre-integrated
// builds walk anyway, so `walk` adds nothing to them).
class MarchBuilds {
 public:
  MarchBuilds(OpenClRuntime& rt, const char* program, const char* kernel);
  cl::Kernel& get(bool preintegrate, bool shade = false, bool walk = false);
  cl::Kernel& point() { return *builds_[0]; }

 private:
  OpenClRuntime* rt_;
  const char* program_;
  const char* kernel_;
  std::array<std::optional<cl::Kernel>, 8> builds_;  // by preintegrate | shade << 1 | walk << 2
};

}  // namespace helio
