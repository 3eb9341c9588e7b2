#include "sim_side/render/device/kernel_args.hpp"

namespace helio {

kernel_abi::Normalization normalization_arg(const ValueNormalization& n, std::size_t n_lut) {
  return {static_cast<float>(n.offset), static_cast<float>(n.scale), n.log ? 1 : 0, static_cast<int>(n_lut)};
}

void put3(kernel_abi::helio_f32* dst, const Vec3& v) {
  for (int a = 0; a < 3; ++a) dst[a] = static_cast<float>(v[a]);
}

std::vector<float> lut_floats(std::span<const Rgba> lut, bool opaque) {
  std::vector<float> out;
  out.reserve(4 * lut.size());
  for (const Rgba& e : lut) out.insert(out.end(), {e.r, e.g, e.b, opaque ? 1.0f : e.a});
  return out;
}

}  // namespace helio
