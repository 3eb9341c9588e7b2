#ifndef HELIO_KERNELS_ABI_TYPES_H
#define HELIO_KERNELS_ABI_TYPES_H
// The kernel argument structs (*_params.h) are shared by the OpenCL C kernels and the C++
// host: one definition each, so neither side mirrors the other by hand. They hold only the
// 4-byte scalars below, so both compilers lay them out without padding. In C++ the structs
// live in helio::kernel_abi.
#ifdef __OPENCL_VERSION__
typedef float helio_f32;
typedef int helio_i32;
#define HELIO_ABI_BEGIN
#define HELIO_ABI_END
#else
#include <cstdint>
namespace helio::kernel_abi {
using helio_f32 = float;
using helio_i32 = std::int32_t;
static_assert(sizeof(helio_f32) == 4 && sizeof(helio_i32) == 4);
}  // namespace helio::kernel_abi
#define HELIO_ABI_BEGIN namespace helio::kernel_abi {
#define HELIO_ABI_END }
#endif
#endif
