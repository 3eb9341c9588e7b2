#include "api/array_layout.hpp"

namespace helio::api {
namespace {

// Appended, not "[" + std::to_string(a): GCC 12 warns (falsely) that the prefix insertion
// overflows.
std::string axis_text(int a) {
  std::string s = "[";
  s += std::to_string(a);
  s += "]";
  return s;
}

template <class T>
void copy_typed(const T* src, const ArrayLayout& a, const std::array<std::int64_t, 3>& off, const BlockView& v,
                bool add) {
  for (std::int64_t k = 0; k < v.box.n[2]; ++k)
    for (std::int64_t j = 0; j < v.box.n[1]; ++j) {
      const T* row = src + (a.ghost[1] + off[1] + j) * a.stride[1] + (a.ghost[2] + off[2] + k) * a.stride[2] +
                     (a.ghost[0] + off[0]) * a.stride[0];
      float* out = &v.at(0, j, k);
      const std::ptrdiff_t s = static_cast<std::ptrdiff_t>(a.stride[0]);
      if (add)
        for (std::int64_t i = 0; i < v.box.n[0]; ++i) out[i * v.stride[0]] += static_cast<float>(row[i * s]);
      else
        for (std::int64_t i = 0; i < v.box.n[0]; ++i) out[i * v.stride[0]] = static_cast<float>(row[i * s]);
    }
}

}  // namespace

std::string resolve_layout(const helio_array& a, const CellBox& box, int dim, ArrayLayout* out) {
  if (!a.data) return "data is NULL";
  if (a.type != HELIO_FLOAT32 && a.type != HELIO_FLOAT64)
    return "type is " + std::to_string(a.type) + ", not HELIO_FLOAT32 (1) or HELIO_FLOAT64 (2)";
  if (a.order != HELIO_ORDER_C && a.order != HELIO_ORDER_FORTRAN)
    return "order is " + std::to_string(a.order) + ", not HELIO_ORDER_C (0) or HELIO_ORDER_FORTRAN (1)";
  ArrayLayout l;
  l.data = a.data;
  l.f64 = a.type == HELIO_FLOAT64;
  for (int ax = 0; ax < 3; ++ax) {
    if (a.dims[ax] < 1) return "dims" + axis_text(ax) + " is " + std::to_string(a.dims[ax]) + " (at least 1)";
    if (a.ghost[ax] < 0) return "ghost" + axis_text(ax) + " is " + std::to_string(a.ghost[ax]) + " (at least 0)";
    if (ax >= dim && a.ghost[ax] != 0)
      return "ghost" + axis_text(ax) + " is " + std::to_string(a.ghost[ax]) + " on an axis a " + std::to_string(dim) +
             "D grid does not have (0 there)";
    if (a.ghost[ax] + box.n[ax] > a.dims[ax])
      return "dims" + axis_text(ax) + " = " + std::to_string(a.dims[ax]) + " is smaller than ghost" + axis_text(ax) +
             " + the block's " + std::to_string(box.n[ax]) + " cells = " + std::to_string(a.ghost[ax] + box.n[ax]);
    l.ghost[ax] = a.ghost[ax];
  }
  const bool given = a.stride[0] != 0 || a.stride[1] != 0 || a.stride[2] != 0;
  if (given) {
    for (int ax = 0; ax < 3; ++ax) {
      if (a.stride[ax] < 1 && box.n[ax] > 1)
        return "stride" + axis_text(ax) + " is " + std::to_string(a.stride[ax]) + " (at least 1, or all three 0)";
      l.stride[ax] = a.stride[ax];
    }
  } else if (a.order == HELIO_ORDER_FORTRAN) {
    l.stride = {1, a.dims[0], a.dims[0] * a.dims[1]};
  } else {
    l.stride = {a.dims[1] * a.dims[2], a.dims[2], 1};
  }
  *out = l;
  return "";
}

void copy_block(const ArrayLayout& a, const CellBox& box, const BlockView& view, bool add) {
  const std::array<std::int64_t, 3> off{view.box.lo[0] - box.lo[0], view.box.lo[1] - box.lo[1],
                                        view.box.lo[2] - box.lo[2]};
  if (a.f64)
    copy_typed(static_cast<const double*>(a.data), a, off, view, add);
  else
    copy_typed(static_cast<const float*>(a.data), a, off, view, add);
}

}  // namespace helio::api
