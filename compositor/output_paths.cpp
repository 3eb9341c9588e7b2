#include "compositor/output_paths.hpp"

#include <cstdio>
#include <filesystem>

namespace helio {

namespace fs = std::filesystem;

RendersFolder renders_folder(const std::string& output_root, const std::string& session_folder,
                             const std::string& simulation_name) {
  RendersFolder r;
  if (simulation_name.empty() || simulation_name == "." || simulation_name == ".." ||
      simulation_name.find_first_of("/\\") != std::string::npos) {
    r.error = "simulation name \"" + simulation_name +
              "\" cannot be a folder name (empty, '.', '..' or with a path separator)";
    return r;
  }
  if (session_folder.empty()) {
    r.error = "the session's output folder is empty";
    return r;
  }
  const fs::path folder(session_folder);
  fs::path base;
  if (output_root.empty()) {
    base = folder;
  } else {
    std::error_code ec;
    const fs::path root = fs::absolute(output_root, ec).lexically_normal();
    base = (folder.is_absolute() ? folder : root / folder).lexically_normal();
    // Lexical containment: `base` relative to `root` must not start with "..".
    const fs::path rel = base.lexically_relative(root);
    if (rel.empty() || *rel.begin() == "..") {
      r.error = "output folder \"" + session_folder + "\" lies outside the output root \"" + output_root + "\"";
      return r;
    }
  }
  r.path = (base / simulation_name / "renders").string();
  return r;
}

std::string frame_file_name(const std::string& prefix, std::uint64_t cycle) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%08llu", static_cast<unsigned long long>(cycle));
  return prefix + digits + ".png";
}

}  // namespace helio
