#pragma once
// build_tile (tile_builder.hpp) with the encoding done on the device (kernels/encode.cl):
// the kernel's float footprint stays where it was written and only the wire's bytes come
// back, a quarter (rgba8) or half (rgba16f) of the floats' - on a GPU the read-back, on a CPU
// device the host's single-threaded quantizer, is what it saves. The pixels are build_tile's
// byte for byte; the box is the bounding box of the pixels whose encoded bytes are not all
// zero, so it can be tighter where a float encodes to zero (a negative or a NaN, or an
// 8-bit value under half a step): those pixels are transparent either way.
#include <cstdint>

#include "proto/tile.hpp"
#include "sim_side/render/device/device_buffer.hpp"
#include "sim_side/render/device/opencl_runtime.hpp"

namespace helio {

// `rgba`: 4 floats per pixel, row-major over `footprint`; `scratch` holds the encoded bytes
// (grown as needed, kept for the next call). A device that is not little-endian gets the
// host path (the floats mapped, build_tile); an encoding that is not rgba8 or rgba16f throws
// std::invalid_argument (build_tile's rules).
proto::Tile build_tile_on_device(OpenClRuntime& rt, const cl::Buffer& rgba, const proto::PixelBox& footprint,
                                 std::uint32_t canvas_width, std::uint32_t canvas_height,
                                 proto::PixelEncoding encoding, DeviceBuffer& scratch);

// The tile of a footprint already in the wire's codes (`px`: footprint.area() pixels of
// bytes_per_pixel(encoding), row-major), its box tightened as above; for kernels that write
// the codes themselves.
proto::Tile tile_from_codes(const std::uint8_t* px, const proto::PixelBox& footprint, std::uint32_t canvas_width,
                            std::uint32_t canvas_height, proto::PixelEncoding encoding);

}  // namespace helio
