#include "examples/replay_source.hpp"

#include <glob.h>

#include <algorithm>
#include <cstdio>

#include "examples/staging.hpp"

namespace helio::demo {
namespace {

struct GlobResult {
  glob_t g{};
  int rc = 0;
  explicit GlobResult(const std::string& pattern) { rc = ::glob(pattern.c_str(), 0, nullptr, &g); }
  ~GlobResult() { ::globfree(&g); }
  GlobResult(const GlobResult&) = delete;
  GlobResult& operator=(const GlobResult&) = delete;
};

std::string box_key(const std::string& path, const CellBox& b) {
  std::string k = path;
  for (int a = 0; a < 3; ++a) {
    k += ':';
    k += std::to_string(b.lo[a]);
    k += '+';
    k += std::to_string(b.n[a]);
  }
  return k;
}

}  // namespace

FileList expand_pattern(const std::string& pattern) {
  FileList out;
  if (pattern.find_first_of("*?[") == std::string::npos) {
    out.files.push_back(pattern);
    return out;
  }
  GlobResult g(pattern);
  if (g.rc == GLOB_NOMATCH) {
    out.error = "no file matches \"" + pattern + "\"";
  } else if (g.rc != 0) {
    out.error = "cannot expand \"" + pattern + "\" (" + (g.rc == GLOB_NOSPACE ? "out of memory" : "read error") + ")";
  } else {
    for (std::size_t i = 0; i < g.g.gl_pathc; ++i) out.files.emplace_back(g.g.gl_pathv[i]);
    std::sort(out.files.begin(), out.files.end());
  }
  return out;
}

std::unique_ptr<ReplaySource> ReplaySource::open(const DemoOptions& options, const GridConfig& grid,
                                                 std::optional<Diagnostic>* error) {
  std::unique_ptr<ReplaySource> src(new ReplaySource());
  const auto check = [&](const std::string& pattern, const std::string& key, std::vector<std::string>& files) {
    FileList list = expand_pattern(pattern);
    if (!list.error.empty()) {
      *error = Diagnostic{Severity::error, key, 0, list.error};
      return false;
    }
    for (const std::string& f : list.files) {
      NpyFile file(f);
      std::string why = file.error();
      if (why.empty()) why = check_npy_shape(file.header(), grid.resolution, f);
      if (!why.empty()) {
        *error = Diagnostic{Severity::error, key, 0, why};
        return false;
      }
    }
    files = std::move(list.files);
    return true;
  };
  if (!options.replay.empty() && !check(options.replay, "demo.replay", src->scalar_)) return nullptr;
  for (std::size_t c = 0; c < options.replay_vector.size() && c < 3; ++c)
    if (!check(options.replay_vector[c], "demo.replay_vector[" + std::to_string(c) + "]", src->vector_[c]))
      return nullptr;
  return src;
}

std::size_t ReplaySource::files_per_run() const {
  std::size_t n = scalar_.size();
  for (const auto& v : vector_) n = std::max(n, v.size());
  return n;
}

void ReplaySource::set_step(std::uint64_t step) {
  if (step == step_ && !read_.empty()) return;
  step_ = step;
  read_.clear();
  open_.clear();
}

bool ReplaySource::serve(const std::vector<std::string>& files, const BlockView& out) {
  if (files.empty()) return false;
  const std::string& path = files[std::min<std::size_t>(step_, files.size() - 1)];
  const std::string key = box_key(path, out.box);
  auto it = read_.find(key);
  if (it == read_.end()) {
    auto& file = open_[path];
    if (!file) file = std::make_unique<NpyFile>(path);
    std::vector<float> values;
    if (!file->read_block(out.box, values)) {
      // A file that was fine at the start went bad: report once per step, skip the scene.
      if (file->error() != last_error_) std::fprintf(stderr, "helio-demo: replay: %s\n", file->error().c_str());
      last_error_ = file->error();
      return false;
    }
    it = read_.emplace(key, std::move(values)).first;
  }
  store(it->second, out);
  return true;
}

bool ReplaySource::moment(const FieldRequest&, const BlockView& out) { return serve(scalar_, out); }

bool ReplaySource::vector_component(VectorField field, int component, const BlockView& out) {
  if (field != VectorField::B || component < 1 || component > 3) return false;
  return serve(vector_[static_cast<std::size_t>(component - 1)], out);
}

}  // namespace helio::demo
