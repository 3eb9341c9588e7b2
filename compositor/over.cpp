#include "compositor/over.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

namespace helio {
namespace {

// Both loops below use this one expression, so every path gives bit-identical results.
inline void over_pixel(const float* f, const float* b, float* out) {
  const float t = 1.0f - f[3];
  for (int c = 0; c < 4; ++c) out[c] = f[c] + t * b[c];
}

// dst := src over dst, on src's box (inside dst's box).
void composite_front_into(const FloatTile& src, FloatTile& dst) {
  const proto::PixelBox& s = src.box;
  for (std::uint32_t y = s.y0; y < s.y1(); ++y) {
    const float* f = src.at(s.x0, y);
    float* d = dst.at(s.x0, y);
    for (std::uint32_t i = 0; i < s.width; ++i) over_pixel(f + 4 * i, d + 4 * i, d + 4 * i);
  }
}

// dst := dst over src, on src's box (inside dst's box).
void composite_back_into(const FloatTile& src, FloatTile& dst) {
  const proto::PixelBox& s = src.box;
  for (std::uint32_t y = s.y0; y < s.y1(); ++y) {
    const float* b = src.at(s.x0, y);
    float* d = dst.at(s.x0, y);
    for (std::uint32_t i = 0; i < s.width; ++i) over_pixel(d + 4 * i, b + 4 * i, d + 4 * i);
  }
}

void copy_into(const FloatTile& src, FloatTile& dst) {
  const proto::PixelBox& s = src.box;
  for (std::uint32_t y = s.y0; y < s.y1(); ++y)
    std::memcpy(dst.at(s.x0, y), src.at(s.x0, y), sizeof(float) * 4 * s.width);
}

}  // namespace

proto::PixelBox union_box(const proto::PixelBox& a, const proto::PixelBox& b) {
  if (a.empty()) return b.empty() ? proto::PixelBox{} : b;
  if (b.empty()) return a;
  const std::uint32_t x0 = std::min(a.x0, b.x0), y0 = std::min(a.y0, b.y0);
  const std::uint64_t x1 = std::max(a.x1(), b.x1()), y1 = std::max(a.y1(), b.y1());
  return {x0, y0, static_cast<std::uint32_t>(x1 - x0), static_cast<std::uint32_t>(y1 - y0)};
}

void over_into(FloatTile& front, const FloatTile& back) {
  if (!back.empty()) composite_back_into(back, front);
}

FloatTile over(const FloatTile& front, const FloatTile& back) {
  if (front.empty()) return back.empty() ? FloatTile{} : back;
  if (back.empty()) return front;
  FloatTile out = transparent_tile(union_box(front.box, back.box));
  copy_into(back, out);
  composite_front_into(front, out);
  return out;
}

FloatTile over(FloatTile&& front, FloatTile&& back) {
  if (front.empty()) return back.empty() ? FloatTile{} : std::move(back);
  if (back.empty()) return std::move(front);
  const proto::PixelBox u = union_box(front.box, back.box);
  if (u == back.box) {
    FloatTile out = std::move(back);
    composite_front_into(front, out);
    return out;
  }
  if (u == front.box) {
    FloatTile out = std::move(front);
    composite_back_into(back, out);
    return out;
  }
  return over(static_cast<const FloatTile&>(front), static_cast<const FloatTile&>(back));
}

}  // namespace helio
