#pragma once
// Host values in the form the kernels take them: the argument structs of kernels/*_params.h
// filled from the host's double-precision types, and LUTs as float4 arrays.
#include <cstddef>
#include <span>
#include <vector>

#include "kernels/lut_params.h"
#include "sim_side/geometry/vec3.hpp"
#include "sim_side/render/transfer_function.hpp"

namespace helio {

// The kernels' Normalization (lut.cl) for a LUT of `n_lut` entries.
kernel_abi::Normalization normalization_arg(const ValueNormalization& n, std::size_t n_lut);

// A vector as three floats of an argument struct.
void put3(kernel_abi::helio_f32* dst, const Vec3& v);

// RGBA per entry, 4 floats each; `opaque` writes alpha 1 (line colours).
std::vector<float> lut_floats(std::span<const Rgba> lut, bool opaque = false);

}  // namespace helio
