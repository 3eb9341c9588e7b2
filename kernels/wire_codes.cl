// The wire's pixel codes computed on the device: the rules of proto/pixel_codec.cpp to the
// bit, each channel clamped to [0, 1] (NaN -> 0) and no colour above its alpha. Used by
// encode.cl (a float footprint encoded after the fact) and by kernels that write the wire's
// bytes themselves (slice2d.cl), so both give the same bytes.
//  - rgba8: code = floor(v * 255 + 1/2) taken exactly (the host does it in double): the float
//    estimate is corrected by the sign of an fma against the true half-way points.
//  - rgba16f: round to nearest even (vstore_half_rte), the colour capped at alpha's bits.
// Clamped to [0, 1]; fmax returns the other argument of a NaN, so NaN -> 0.
inline float4 helio_unit4(float4 v) { return fmin(fmax(v, (float4)(0.0f)), (float4)(1.0f)); }
inline float helio_unit1(float v) { return fmin(fmax(v, 0.0f), 1.0f); }

// Branch-free and four channels at a time, so the compiler vectorizes it.
inline int4 helio_code8(float4 v) {
  v = helio_unit4(v);
  int4 c = convert_int4_rtz(v * 255.0f + 0.5f);
  float4 cf = convert_float4(c);
  c -= select((int4)(0), (int4)(1), isless(fma(v, (float4)(255.0f), 0.5f - cf), (float4)(0.0f)));  // below c - 1/2
  c += select((int4)(0), (int4)(1), isgreaterequal(fma(v, (float4)(255.0f), -0.5f - cf), (float4)(0.0f)));  // at c + 1/2
  return c;
}

// One channel of helio_code8, for loops that the compiler vectorizes across pixels (a float4
// form inside such a loop keeps LLVM from widening it). The same operations, so the same code.
inline int helio_code8_1(float v) {
  v = helio_unit1(v);
  int c = convert_int_rtz(v * 255.0f + 0.5f);
  float cf = convert_float(c);
  c -= fma(v, 255.0f, 0.5f - cf) < 0.0f ? 1 : 0;
  c += fma(v, 255.0f, -0.5f - cf) >= 0.0f ? 1 : 0;
  return c;
}

// One channel's half bits, round to nearest even.
inline ushort helio_code16_1(float v) {
  ushort h;
  vstore_half_rte(helio_unit1(v), 0, (__private half*)&h);
  return h;
}
