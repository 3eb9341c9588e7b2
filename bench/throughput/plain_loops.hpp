#pragma once
// The practical limit the renderers are measured against: plain OpenMP loops over the same
// field and the same rays or pixels, compiled -O3 -march=native -fopenmp (bench/CMakeLists.txt),
// without anything heliograph needs for exact, decomposition-independent images. This file
// includes no heliograph header, so its -march=native code shares no inline function with the
// library's.
#include <cstdint>
#include <vector>

namespace helio::bench {

// A block of cell-centred values with one ghost layer: (n0 + 2) x (n1 + 2) x (n2 + 2), x
// fastest; a 2D block stores (n0 + 2) x (n1 + 2).
struct PlainField {
  const float* data = nullptr;
  int n[3] = {0, 0, 1};  // active cells
};

// One ray in code coordinates (cell i covers [i, i + 1)): sample k sits at o + (k ds) d.
struct PlainRay {
  float o[3], d[3];
  int k0, k1;  // samples [k0, k1)
};

struct PlainLut {
  const float* rgba = nullptr;  // n entries of straight RGBA
  int n = 0;
  float offset = 0.0f, scale = 1.0f;  // t = (v - offset) * scale, clamped to [0, 1]
};

// Sum of the trilinear samples along every ray (out: one float per ray). Returns the samples.
double plain_trilinear(const PlainField& f, const std::vector<PlainRay>& rays, float ds, std::vector<float>& out);

// The same samples through the LUT, composited front to back, ending a ray once its alpha
// reaches early_term (out: premultiplied RGBA per ray). Returns the samples actually taken.
double plain_march(const PlainField& f, const std::vector<PlainRay>& rays, float ds, const PlainLut& lut,
                   float early_term, std::vector<float>& out);

// A flat 2D slice: pixel (i, j) samples code (c0 + (i + 0.5 - w / 2) s0, c1 - (j + 0.5 - h / 2) s1),
// bilinear with clamped indices, through the LUT at alpha 1 (out: premultiplied RGBA, w x h).
void plain_slice(const PlainField& f, int w, int h, const float c[2], const float s[2], const PlainLut& lut,
                 std::vector<float>& out);

}  // namespace helio::bench
