#pragma once
// The demo's FieldSource for replayed data: [demo] replay (or --replay) names one .npy file
// (the same array every step) or a glob (one file per step, in sorted order; the last file
// holds after they run out). Its array is served for every scalar a scene asks for, whatever
// the quantity, so any moment scene shows it; vector scenes have nothing to read and are
// skipped (heliograph warns), unless [demo] replay_vector = [b1, b2, b3] gives B the same way.
// Every file is opened and checked (magic, version, dtype, order, size, shape against the
// grid) by every rank before the run starts (headers only: a few hundred bytes per file, and
// every rank reaches the same verdict); each rank then reads only its own block.
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "examples/demo_options.hpp"
#include "examples/npy_reader.hpp"
#include "sim_side/field/field_source.hpp"

namespace helio::demo {

struct FileList {
  std::vector<std::string> files;
  std::string error;  // set when nothing matches or the pattern cannot be read
};

// A pattern with any of * ? [ is expanded (sorted); anything else is one path, kept as is.
FileList expand_pattern(const std::string& pattern);

class ReplaySource final : public FieldSource {
 public:
  // Expands the patterns and checks every file; on failure returns null with `error` naming the
  // key (demo.replay or demo.replay_vector[i]) and the file.
  static std::unique_ptr<ReplaySource> open(const DemoOptions& options, const GridConfig& grid,
                                            std::optional<Diagnostic>* error);

  // The longest per-step file list (1: a single array for every step).
  std::size_t files_per_run() const;
  void set_step(std::uint64_t step);

  bool moment(const FieldRequest& request, const BlockView& out) override;
  bool vector_component(VectorField field, int component, const BlockView& out) override;

 private:
  ReplaySource() = default;
  bool serve(const std::vector<std::string>& files, const BlockView& out);

  std::vector<std::string> scalar_;
  std::array<std::vector<std::string>, 3> vector_;
  std::uint64_t step_ = 0;
  std::map<std::string, std::unique_ptr<NpyFile>> open_;  // by path, for the current step
  std::map<std::string, std::vector<float>> read_;          // path + box -> values, this step
  std::string last_error_;
};

}  // namespace helio::demo
