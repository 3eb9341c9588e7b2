// A footprint of premultiplied float RGBA encoded for the wire on the device (host side:
// sim_side/render/device_tile_builder.cpp), so only the wire's bytes come back; the codes
// are wire_codes.cl's.
#include "wire_codes.cl"

__kernel void encode_rgba8(__global const float4* in, __global uchar4* out, uint n) {
  uint i = get_global_id(0);
  if (i >= n) return;
  int4 c = helio_code8(in[i]);
  c.xyz = min(c.xyz, (int3)(c.w));
  out[i] = convert_uchar4(c);
}

__kernel void encode_rgba16f(__global const float4* in, __global ushort* out, uint n) {
  uint i = get_global_id(0);
  if (i >= n) return;
  float4 u = helio_unit4(in[i]);
  __private ushort h[4];
  vstore_half4_rte(u, 0, (__private half*)h);
  // Non-negative halves order like their bit patterns.
  out[4 * i + 0] = min(h[0], h[3]);
  out[4 * i + 1] = min(h[1], h[3]);
  out[4 * i + 2] = min(h[2], h[3]);
  out[4 * i + 3] = h[3];
}
