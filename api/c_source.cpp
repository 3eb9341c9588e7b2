#include "api/c_source.hpp"

#include <algorithm>

namespace helio::api {
namespace {

FieldRequest vector_request(VectorField f, int component) {
  FieldRequest r;
  r.quantity = f == VectorField::E ? Quantity::E : f == VectorField::B ? Quantity::B : Quantity::J;
  r.index = {component, -1};
  return r;
}

int quantity_code(Quantity q) {
  switch (q) {
    case Quantity::N: return HELIO_N;
    case Quantity::Nppc: return HELIO_NPPC;
    case Quantity::Rho: return HELIO_RHO;
    case Quantity::Charge: return HELIO_CHARGE;
    case Quantity::T: return HELIO_T;
    default: return HELIO_V;  // the only other moment asked of a source (Vmag is built from V)
  }
}

}  // namespace

CSource::CSource(std::shared_ptr<const SourceLayout> layout, int dim, Engine engine)
    : layout_(std::move(layout)), dim_(dim), engine_(engine) {}

std::string CSource::add_array(int block, const char* field, const helio_array& array) {
  const std::vector<CellBox>& boxes = layout_->boxes;
  if (block < 0 || block >= static_cast<int>(boxes.size()))
    return "block " + std::to_string(block) + " is not one of the renderer's " + std::to_string(boxes.size()) +
           " block(s) (0-based)";
  if (!field) return "the field name is NULL";
  const FieldParse parsed = parse_field(field, engine_);
  if (!parsed.request) return "field \"" + std::string(field) + "\": " + parsed.error;
  FieldRequest r = *parsed.request;
  if (r.quantity == Quantity::Vmag || r.quantity == Quantity::FieldLines || r.magnitude)
    return "field \"" + std::string(field) +
           "\" is not a scalar a source provides (heliograph builds magnitudes from the components)";
  if (r.is_vector()) r.species.clear();
  ArrayLayout layout;
  const std::string why = resolve_layout(array, boxes[static_cast<std::size_t>(block)], dim_, &layout);
  if (!why.empty()) return "field \"" + std::string(field) + "\" of block " + std::to_string(block) + ": " + why;
  for (Entry& e : arrays_)
    if (e.block == block && e.field == r) {
      e.layout = layout;
      e.generation = layout_->generation;
      return "";
    }
  arrays_.push_back(Entry{block, std::move(r), layout, layout_->generation});
  return "";
}

void CSource::set_callbacks(helio_moment_fn moment, helio_vector_fn vector, void* user) {
  moment_fn_ = moment;
  vector_fn_ = vector;
  user_ = user;
}

int CSource::block_of(const CellBox& box) const {
  const std::vector<CellBox>& boxes = layout_->boxes;
  for (std::size_t b = 0; b < boxes.size(); ++b)
    if (intersect(boxes[b], box) == box) return static_cast<int>(b);
  return -1;
}

const CSource::Entry* CSource::find(int block, const FieldRequest& field) {
  for (const Entry& e : arrays_) {
    if (e.block != block || !(e.field == field)) continue;
    if (e.generation == layout_->generation) return &e;
    problems_.push_back("the array \"" + to_string(field) + "\" of block " + std::to_string(block) +
                        " was handed over before helio_relayout: hand it over again for the new blocks");
    return nullptr;
  }
  return nullptr;
}

bool CSource::from_arrays(const FieldRequest& field, const BlockView& out) {
  const int block = block_of(out.box);
  if (block < 0) return false;
  const CellBox& box = layout_->boxes[static_cast<std::size_t>(block)];
  if (const Entry* e = find(block, field)) {
    copy_block(e->layout, box, out, false);
    return true;
  }
  // A moment over several species: the sum of the single-species arrays, when all are there.
  if (field.species.size() < 2) return false;
  std::vector<const Entry*> parts;
  for (int s : field.species) {
    FieldRequest one = field;
    one.species = {s};
    const Entry* e = find(block, one);
    if (!e) return false;
    parts.push_back(e);
  }
  for (const Entry* e : parts) copy_block(e->layout, box, out, true);
  return true;
}

helio_view CSource::view_of(const BlockView& out, int block) {
  helio_view v{};
  v.data = out.data;
  for (int a = 0; a < 3; ++a) {
    v.lo[a] = out.box.lo[a];
    v.n[a] = out.box.n[a];
    v.stride[a] = out.stride[a];
  }
  v.block = block;
  return v;
}

bool CSource::moment(const FieldRequest& request, const BlockView& out) {
  if (from_arrays(request, out)) return true;
  const std::string name = to_string(request);
  if (!moment_fn_) {
    problems_.push_back("no array or callback provides \"" + name + "\"");
    return false;
  }
  helio_moment m{};
  m.quantity = quantity_code(request.quantity);
  m.index[0] = request.index[0];
  m.index[1] = request.index[1];
  m.n_species = static_cast<int>(request.species.size());
  m.species = request.species.empty() ? nullptr : request.species.data();
  m.name = name.c_str();
  const helio_view v = view_of(out, block_of(out.box));
  if (moment_fn_(user_, &m, &v) != 0) return true;
  problems_.push_back("the moment callback did not provide \"" + name + "\"");
  return false;
}

bool CSource::vector_component(VectorField field, int component, const BlockView& out) {
  const FieldRequest r = vector_request(field, component);
  if (from_arrays(r, out)) return true;
  const std::string name = to_string(r);
  if (!vector_fn_) {
    problems_.push_back("no array or callback provides \"" + name + "\"");
    return false;
  }
  const int code = field == VectorField::E ? HELIO_E : field == VectorField::B ? HELIO_B : HELIO_J;
  const helio_view v = view_of(out, block_of(out.box));
  if (vector_fn_(user_, code, component, &v) != 0) return true;
  problems_.push_back("the vector callback did not provide \"" + name + "\"");
  return false;
}

std::vector<std::string> CSource::take_problems() {
  std::vector<std::string> out;
  out.swap(problems_);
  return out;
}

}  // namespace helio::api
