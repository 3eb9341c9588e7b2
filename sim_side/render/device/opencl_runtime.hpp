#pragma once
// The OpenCL device a rank renders on and the programs built for it. One runtime per process
// (the Renderer owns it); cl:: wrappers release every handle.
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "sim_side/render/device/opencl.hpp"

namespace helio {

struct OpenClError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// `[render] device`: "auto" (first GPU, else CPU), "cpu", "gpu", or "<platform>:<device>".
struct DeviceRequest {
  enum class Kind { automatic, cpu, gpu, indexed } kind = Kind::automatic;
  int platform = -1, device = -1;  // for Kind::indexed
};

// Parses a device string; returns false and fills `error` on a malformed one.
bool parse_device_request(std::string_view text, DeviceRequest* out, std::string* error);

struct OpenClRuntime {
  cl::Platform platform;
  cl::Device device;
  cl::Context context;
  cl::CommandQueue queue;
  std::string description;  // "PoCL / pthread-skylake (CPU, 2 compute units, OpenCL 3.0 ...)"
  // The device works in host memory (a CPU device, an integrated GPU): a buffer can wrap host
  // data in place (CL_MEM_USE_HOST_PTR) instead of holding a copy of it.
  bool host_memory = false;
  std::string note;  // "" or why a compute-unit limit asked of open_opencl did not apply

  // Builds kernels/<name>.cl (embedded) with `options` once, then returns the cached program.
  // A compile failure throws OpenClError carrying the compiler log.
  const cl::Program& program(std::string_view name, const std::string& options = "");
  // Builds `source` uncached; the same error reporting as program(). Its #include lines are
  // not expanded: start from kernel_program_source() for code that uses an embedded file.
  cl::Program build_source(std::string_view name, const std::string& source, const std::string& options = "");

 private:
  std::map<std::pair<std::string, std::string>, cl::Program> programs_;
};

// Opens the device named by `setting` (HELIO_OPENCL_DEVICE overrides it when set). With several
// GPUs on a node, ranks spread over them by `node_local_rank`. `compute_units` > 0 asks for a
// sub-device of that many compute units (on PoCL's CPU device, worker threads), so that a
// renderer sharing cores with the simulation takes only those; a device that cannot be
// partitioned that way is used whole and `note` says so. Throws OpenClError naming what was
// asked for and what exists when nothing matches.
std::unique_ptr<OpenClRuntime> open_opencl(const std::string& setting, int node_local_rank = 0,
                                           int compute_units = 0);

// Build options that make float division correctly rounded where the device can: the ray-box
// slab times then equal the IEEE quotient everywhere (the block partition needs only
// determinism, but this keeps kernels and host mirrors in step).
std::string exact_division_options(const cl::Device& device);

// Every platform and device, one line each (for error messages and `helio-config devices`).
std::string list_opencl_devices();

// The source of embedded kernel `name` with its #include lines expanded, as program() builds
// it (for tests that append a probe kernel to a library file).
std::string kernel_program_source(std::string_view name);

}  // namespace helio
