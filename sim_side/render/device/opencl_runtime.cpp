#include "sim_side/render/device/opencl_runtime.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <vector>

#include "kernels/kernel_sources.hpp"

namespace helio {
namespace {

std::string info_string(const cl::Device& d, cl_device_info what) {
  std::string s;
  d.getInfo(what, &s);
  while (!s.empty() && (s.back() == '\0' || s.back() == ' ')) s.pop_back();
  return s;
}

std::string describe(const cl::Platform& p, const cl::Device& d) {
  std::string pname = p.getInfo<CL_PLATFORM_NAME>();
  while (!pname.empty() && pname.back() == '\0') pname.pop_back();
  const cl_device_type type = d.getInfo<CL_DEVICE_TYPE>();
  const char* kind = (type & CL_DEVICE_TYPE_GPU) ? "GPU" : (type & CL_DEVICE_TYPE_CPU) ? "CPU" : "other";
  std::ostringstream o;
  o << pname << " / " << info_string(d, CL_DEVICE_NAME) << " (" << kind << ", "
    << d.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>() << " compute units, " << info_string(d, CL_DEVICE_VERSION) << ")";
  return o.str();
}

std::vector<cl::Platform> platforms() {
  std::vector<cl::Platform> ps;
  try {
    cl::Platform::get(&ps);
  } catch (const cl::Error&) {
    ps.clear();  // no ICD installed, or no platform registered: reported by the caller
  }
  return ps;
}

std::vector<cl::Device> devices_of(const cl::Platform& p, cl_device_type type) {
  std::vector<cl::Device> ds;
  try {
    p.getDevices(type, &ds);
  } catch (const cl::Error&) {
    ds.clear();  // CL_DEVICE_NOT_FOUND is an error code here, not an exception-worthy event
  }
  return ds;
}

// The file name of an embedded source: kernels are registered by stem ("raymarch"), the
// argument headers they share with the host by their whole name ("march_params.h").
std::string file_of(std::string_view name) {
  return name.ends_with(".h") ? std::string(name) : std::string(name) + ".cl";
}

// Expands `#include "name.cl"` and `#include "name.h"` lines from the embedded sources; each
// file at most once.
void expand(std::string_view name, std::set<std::string>& seen, std::string& out) {
  if (!seen.insert(std::string(name)).second) return;
  const std::string_view src = kernel_source(name);
  if (src.empty()) throw OpenClError("no embedded OpenCL source kernels/" + file_of(name));
  std::istringstream in{std::string(src)};
  std::string line;
  int lineno = 0;
  out += "#line 1 \"" + file_of(name) + "\"\n";
  while (std::getline(in, line)) {
    ++lineno;
    const auto pos = line.find("#include \"");
    if (pos != std::string::npos && line.find_first_not_of(" \t") == pos) {
      const auto start = pos + 10;
      const auto end = line.find('"', start);
      const std::string file = end == std::string::npos ? "" : line.substr(start, end - start);
      if (file.ends_with(".cl")) expand(std::string_view(file).substr(0, file.size() - 3), seen, out);
      else if (file.ends_with(".h")) expand(file, seen, out);
      else throw OpenClError("kernels/" + file_of(name) + ": bad #include");
      out += "#line " + std::to_string(lineno + 1) + " \"" + file_of(name) + "\"\n";
      continue;
    }
    out += line;
    out += '\n';
  }
}

}  // namespace

bool parse_device_request(std::string_view text, DeviceRequest* out, std::string* error) {
  DeviceRequest r;
  if (text.empty() || text == "auto") {
    r.kind = DeviceRequest::Kind::automatic;
  } else if (text == "cpu") {
    r.kind = DeviceRequest::Kind::cpu;
  } else if (text == "gpu") {
    r.kind = DeviceRequest::Kind::gpu;
  } else {
    const auto colon = text.find(':');
    auto number = [](std::string_view s, int* v) {
      if (s.empty() || s.size() > 6) return false;
      int x = 0;
      for (char c : s) {
        if (c < '0' || c > '9') return false;
        x = x * 10 + (c - '0');
      }
      *v = x;
      return true;
    };
    if (colon == std::string_view::npos || !number(text.substr(0, colon), &r.platform) ||
        !number(text.substr(colon + 1), &r.device)) {
      if (error)
        *error = "device \"" + std::string(text) +
                 "\" is not one of \"auto\", \"cpu\", \"gpu\" or \"<platform>:<device>\" (e.g. \"0:1\")";
      return false;
    }
    r.kind = DeviceRequest::Kind::indexed;
  }
  *out = r;
  return true;
}

std::string exact_division_options(const cl::Device& device) {
  const cl_device_fp_config fp = device.getInfo<CL_DEVICE_SINGLE_FP_CONFIG>();
  return (fp & CL_FP_CORRECTLY_ROUNDED_DIVIDE_SQRT) ? "-cl-fp32-correctly-rounded-divide-sqrt" : "";
}

std::string list_opencl_devices() {
  std::ostringstream o;
  const auto ps = platforms();
  if (ps.empty()) return "  (no OpenCL platform: is an ICD such as pocl-opencl-icd installed?)\n";
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto ds = devices_of(ps[i], CL_DEVICE_TYPE_ALL);
    for (std::size_t j = 0; j < ds.size(); ++j) o << "  " << i << ":" << j << "  " << describe(ps[i], ds[j]) << "\n";
  }
  return o.str();
}

namespace {

// A sub-device of `n` compute units when `d` has more and can be partitioned by counts;
// otherwise `d`, with `note` saying why when the limit was not met.
cl::Device limit_compute_units(cl::Device d, int n, std::string& note) {
  const cl_uint units = d.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>();
  if (n <= 0 || static_cast<cl_uint>(n) >= units) return d;
  const auto kinds = d.getInfo<CL_DEVICE_PARTITION_PROPERTIES>();
  if (std::find(kinds.begin(), kinds.end(), CL_DEVICE_PARTITION_BY_COUNTS) == kinds.end()) {
    note = "render.device_threads = " + std::to_string(n) + " not applied: the device cannot be partitioned; it uses its " +
           std::to_string(units) + " compute units";
    return d;
  }
  const cl_device_partition_property props[] = {CL_DEVICE_PARTITION_BY_COUNTS, n,
                                                CL_DEVICE_PARTITION_BY_COUNTS_LIST_END, 0};
  std::vector<cl::Device> subs;
  try {
    d.createSubDevices(props, &subs);
  } catch (const cl::Error& e) {
    note = "render.device_threads = " + std::to_string(n) + " not applied: " + e.what() + " (error " +
           std::to_string(e.err()) + ")";
    return d;
  }
  return subs.empty() ? d : subs.front();
}

}  // namespace

std::unique_ptr<OpenClRuntime> open_opencl(const std::string& setting, int node_local_rank, int compute_units) {
  std::string chosen = setting;
  if (const char* env = std::getenv("HELIO_OPENCL_DEVICE"); env && *env) chosen = env;
  DeviceRequest req;
  std::string err;
  if (!parse_device_request(chosen, &req, &err)) throw OpenClError(err);

  const auto ps = platforms();
  std::vector<std::pair<cl::Platform, cl::Device>> gpus, cpus, all;
  for (const auto& p : ps) {
    for (const auto& d : devices_of(p, CL_DEVICE_TYPE_ALL)) {
      const cl_device_type t = d.getInfo<CL_DEVICE_TYPE>();
      all.emplace_back(p, d);
      if (t & CL_DEVICE_TYPE_GPU) gpus.emplace_back(p, d);
      if (t & CL_DEVICE_TYPE_CPU) cpus.emplace_back(p, d);
    }
  }
  const std::pair<cl::Platform, cl::Device>* pick = nullptr;
  std::pair<cl::Platform, cl::Device> indexed;
  const int spread = node_local_rank < 0 ? 0 : node_local_rank;
  switch (req.kind) {
    case DeviceRequest::Kind::automatic:
      if (!gpus.empty()) pick = &gpus[spread % gpus.size()];
      else if (!cpus.empty()) pick = &cpus[0];
      else if (!all.empty()) pick = &all[0];
      break;
    case DeviceRequest::Kind::gpu:
      if (!gpus.empty()) pick = &gpus[spread % gpus.size()];
      break;
    case DeviceRequest::Kind::cpu:
      if (!cpus.empty()) pick = &cpus[0];
      break;
    case DeviceRequest::Kind::indexed:
      if (req.platform < static_cast<int>(ps.size())) {
        const auto ds = devices_of(ps[req.platform], CL_DEVICE_TYPE_ALL);
        if (req.device < static_cast<int>(ds.size())) {
          indexed = {ps[req.platform], ds[req.device]};
          pick = &indexed;
        }
      }
      break;
  }
  if (!pick)
    throw OpenClError("no OpenCL device matches device = \"" + chosen + "\"; available:\n" + list_opencl_devices());

  auto rt = std::make_unique<OpenClRuntime>();
  rt->platform = pick->first;
  rt->device = limit_compute_units(pick->second, compute_units, rt->note);
  try {
    rt->context = cl::Context(rt->device);
    rt->queue = cl::CommandQueue(rt->context, rt->device);
  } catch (const cl::Error& e) {
    throw OpenClError("cannot open OpenCL device " + describe(pick->first, pick->second) + ": " + e.what() +
                      " (error " + std::to_string(e.err()) + ")");
  }
  rt->description = describe(rt->platform, rt->device);
  rt->host_memory = rt->device.getInfo<CL_DEVICE_HOST_UNIFIED_MEMORY>() == CL_TRUE;
  return rt;
}

std::string kernel_program_source(std::string_view name) {
  std::set<std::string> seen;
  std::string source;
  expand(name, seen, source);
  return source;
}

const cl::Program& OpenClRuntime::program(std::string_view name, const std::string& options) {
  const auto key = std::make_pair(std::string(name), options);
  if (auto it = programs_.find(key); it != programs_.end()) return it->second;
  return programs_.emplace(key, build_source(name, kernel_program_source(name), options)).first->second;
}

cl::Program OpenClRuntime::build_source(std::string_view name, const std::string& source,
                                        const std::string& options) {
  cl::Program prog(context, source);
  try {
    prog.build(std::vector<cl::Device>{device}, options.c_str());
  } catch (const cl::Error& e) {
    std::string log;
    try {
      log = prog.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device);
    } catch (const cl::Error&) {
      log = "(no build log)";
    }
    throw OpenClError("OpenCL build of kernels/" + std::string(name) + ".cl failed (" + e.what() + " " +
                      std::to_string(e.err()) + ") on " + description + ":\n" + log);
  }
  return prog;
}

}  // namespace helio
