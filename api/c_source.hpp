#pragma once
// The FieldSource behind a helio_source: answers each request from the arrays the caller
// handed over for that block, else from its callbacks. Problems met while answering (an
// array or a callback that could not provide a field) are kept for the caller to read.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "api/array_layout.hpp"
#include "heliograph.h"
#include "sim_side/config/field_request.hpp"
#include "sim_side/field/field_source.hpp"

namespace helio::api {

// The renderer's blocks as its sources see them: helio_relayout replaces them and counts up
// the generation, which retires the arrays handed over for the old blocks.
struct SourceLayout {
  std::vector<CellBox> boxes;
  std::uint64_t generation = 0;
};

class CSource final : public FieldSource {
 public:
  CSource(std::shared_ptr<const SourceLayout> layout, int dim, Engine engine);

  // Why the array cannot be used ("" when it was taken).
  std::string add_array(int block, const char* field, const helio_array& array);
  void clear() { arrays_.clear(); }
  void set_callbacks(helio_moment_fn moment, helio_vector_fn vector, void* user);

  bool moment(const FieldRequest& request, const BlockView& out) override;
  bool vector_component(VectorField field, int component, const BlockView& out) override;

  // What went wrong since the last call, one line each; cleared by it.
  std::vector<std::string> take_problems();

 private:
  struct Entry {
    int block = 0;
    FieldRequest field;
    ArrayLayout layout;
    std::uint64_t generation = 0;  // the layout it was checked against
  };
  int block_of(const CellBox& box) const;
  const Entry* find(int block, const FieldRequest& field);
  bool from_arrays(const FieldRequest& field, const BlockView& out);
  static helio_view view_of(const BlockView& out, int block);

  std::shared_ptr<const SourceLayout> layout_;
  int dim_;
  Engine engine_;
  std::vector<Entry> arrays_;
  helio_moment_fn moment_fn_ = nullptr;
  helio_vector_fn vector_fn_ = nullptr;
  void* user_ = nullptr;
  std::vector<std::string> problems_;
};

}  // namespace helio::api
