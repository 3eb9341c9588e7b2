#pragma once
// Benchmark support (header only): a process's resident memory from /proc/<pid>/status, and
// resetting its peak so that one phase of a long-lived process can be measured on its own.
#include <sys/types.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

namespace helio::bench {

struct ProcMemory {
  std::int64_t rss_kib = -1;   // VmRSS: resident now
  std::int64_t peak_kib = -1;  // VmHWM: the most resident since start or the last reset
  bool ok() const { return rss_kib >= 0 && peak_kib >= 0; }
};

inline ProcMemory proc_memory(pid_t pid = ::getpid()) {
  ProcMemory m;
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    long long v = 0;
    if (std::sscanf(line.c_str(), "VmRSS: %lld kB", &v) == 1) m.rss_kib = v;
    else if (std::sscanf(line.c_str(), "VmHWM: %lld kB", &v) == 1) m.peak_kib = v;
  }
  return m;
}

// Sets VmHWM back to the current VmRSS (Linux: "5" to clear_refs); false when not allowed.
inline bool reset_peak(pid_t pid = ::getpid()) {
  std::ofstream out("/proc/" + std::to_string(pid) + "/clear_refs");
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

}  // namespace helio::bench
