// A footprint of premultiplied float RGBA encoded for the wire on the device (host side:
// sim_side/render/device_tile.cpp), so only the wire's bytes come back: the rules of
// proto/pixel_codec.cpp to the bit, each channel clamped to [0, 1] (NaN -> 0) and no colour
// above its alpha.
//  - rgba8: code = floor(v * 255 + 1/2) taken exactly (the host does it in double): the float
//    estimate is corrected by the sign of an fma against the true half-way points.
//  - rgba16f: round to nearest even (vstore_half_rte), the colour capped at alpha's bits.

// Clamped to [0, 1]; fmax returns the other argument of a NaN, so NaN -> 0.
inline float4 helio_unit4(float4 v) { return fmin(fmax(v, (float4)(0.0f)), (float4)(1.0f)); }

// Branch-free and four channels at a time, so the compiler vectorizes it.
inline int4 helio_code8(float4 v) {
  v = helio_unit4(v);
  int4 c = convert_int4_rtz(v * 255.0f + 0.5f);
  float4 cf = convert_float4(c);
  c -= select((int4)(0), (int4)(1), isless(fma(v, (float4)(255.0f), 0.5f - cf), (float4)(0.0f)));  // below c - 1/2
  c += select((int4)(0), (int4)(1), isgreaterequal(fma(v, (float4)(255.0f), -0.5f - cf), (float4)(0.0f)));  // at c + 1/2
  return c;
}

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
