#pragma once
// Test and benchmark support (header only): what Linux's /proc says about a process, for
// the flood and soak checks: resident memory (VmRSS, and VmHWM, its peak), open file
// descriptors (sockets included), and the children of a process (mpiexec's ranks).
#include <dirent.h>
#include <sys/types.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace helio::testing {

// A "Vm...:   1234 kB" field of /proc/<pid>/status in KiB ("self" for this process).
inline std::optional<long> status_kib(const std::string& pid, const std::string& field) {
  std::ifstream in("/proc/" + pid + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field + ":", 0) == 0) return std::strtol(line.c_str() + field.size() + 1, nullptr, 10);
  return std::nullopt;
}
inline std::optional<long> status_kib(pid_t pid, const std::string& field) {
  return status_kib(std::to_string(pid), field);
}

// Entries of /proc/<pid>/fd; -1 when the process is gone.
inline int fd_count(const std::string& pid) {
  DIR* d = ::opendir(("/proc/" + pid + "/fd").c_str());
  if (!d) return -1;
  int n = 0;
  while (const dirent* e = ::readdir(d))
    if (e->d_name[0] != '.') ++n;
  ::closedir(d);
  return n - (pid == "self" ? 1 : 0);  // opendir's own descriptor
}
inline int fd_count(pid_t pid) { return fd_count(std::to_string(pid)); }

// Children of `parent` whose command name (comm, at most 15 characters) starts with `comm`,
// ascending by pid. (Open MPI gives each rank a process group of its own, so the ranks are
// found as mpiexec's children.)
inline std::vector<pid_t> children_of(pid_t parent, const std::string& comm) {
  std::vector<pid_t> out;
  DIR* d = ::opendir("/proc");
  if (!d) return out;
  while (const dirent* e = ::readdir(d)) {
    char* end = nullptr;
    const long pid = std::strtol(e->d_name, &end, 10);
    if (pid <= 0 || *end) continue;
    std::ifstream in(std::string("/proc/") + e->d_name + "/stat");
    std::string stat;
    std::getline(in, stat);
    // pid (comm) state ppid pgrp ...: comm may hold spaces, so split after the last ')'.
    const auto open = stat.find('('), close = stat.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    const std::string name = stat.substr(open + 1, close - open - 1);
    std::istringstream rest(stat.substr(close + 1));
    std::string state;
    long ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent && name.rfind(comm.substr(0, 15), 0) == 0) out.push_back(static_cast<pid_t>(pid));
  }
  ::closedir(d);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace helio::testing
