#include "compositor/abuffer_merge.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "compositor/over.hpp"
#include "proto/abuffer_codec.hpp"
#include "proto/routing.hpp"

namespace helio {
namespace {

DecodedFragments failure(proto::TileErrorKind kind, std::string message) {
  return {FragmentTile{}, proto::TileError{kind, std::move(message)}};
}

bool empty_fragment(const float* c) { return c[0] == 0.0f && c[1] == 0.0f && c[2] == 0.0f && c[3] == 0.0f; }

struct Entry {
  float depth;
  std::uint32_t order, rank;
  const float* rgba;
};

}  // namespace

DecodedFragments decode_fragments(const proto::Tile& wire) {
  if (proto::TileError e = proto::validate(wire)) return {FragmentTile{}, std::move(e)};
  if (!proto::is_fragment_encoding(wire.encoding))
    return failure(proto::TileErrorKind::unsupported_encoding,
                   proto::describe(wire) + ": " + proto::to_string(wire.encoding) +
                       " tiles are composited in order, not merged by depth");
  DecodedFragments out;
  out.tile.order_position = wire.order_position;
  out.tile.sim_rank = wire.sim_rank;
  if (wire.box.empty()) return out;
  out.tile.box = wire.box;
  const std::size_t n = static_cast<std::size_t>(wire.box.area());
  const std::size_t bpp = proto::bytes_per_pixel(wire.encoding);
  out.tile.rgba.resize(4 * n);
  out.tile.depth.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    float* c = out.tile.rgba.data() + 4 * i;
    float& d = out.tile.depth[i];
    proto::decode_abuffer_pixel(wire.pixels.data() + bpp * i, wire.encoding, c, &d);
    // rgba16f can carry any half: NaN, infinities and values outside [0, 1] are refused too.
    bool premultiplied = c[0] <= c[3] && c[1] <= c[3] && c[2] <= c[3];
    for (int k = 0; k < 4; ++k) premultiplied = premultiplied && c[k] >= 0.0f && c[k] <= 1.0f;
    const bool depth_ok = empty_fragment(c) || (std::isfinite(d) && d >= 0.0f);
    if (!premultiplied || !depth_ok) {
      const std::size_t x = wire.box.x0 + i % wire.box.width, y = wire.box.y0 + i / wire.box.width;
      return failure(proto::TileErrorKind::bad_pixel,
                     proto::describe(wire) + ": fragment at pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                         ") " +
                         (premultiplied ? "has depth " + std::to_string(d) + " (must be finite and >= 0)"
                                        : std::string("is not premultiplied RGBA in [0, 1]")));
    }
  }
  return out;
}

FloatTile merge_abuffer_rows(std::span<const FragmentTile> tiles, std::uint32_t y0, std::uint32_t y1) {
  proto::PixelBox box;
  for (const FragmentTile& t : tiles) box = union_box(box, t.box);
  if (box.empty()) return {};
  const std::uint64_t top = std::max<std::uint64_t>(box.y0, y0), bottom = std::min<std::uint64_t>(box.y1(), y1);
  if (bottom <= top) return {};
  box.height = static_cast<std::uint32_t>(bottom - top);
  box.y0 = static_cast<std::uint32_t>(top);
  FloatTile out = transparent_tile(box);

  // Per row, the covering tiles' row starts; per pixel, its fragments kept sorted by
  // insertion (a pixel has few, and the per-pixel std::sort dominated the merge).
  struct RowTile {
    const FragmentTile* tile;
    const float* rgba;
    const float* depth;
  };
  std::vector<RowTile> row_tiles;
  std::vector<Entry> frags;
  frags.reserve(tiles.size());
  auto before = [](const Entry& a, const Entry& b) {
    if (a.depth != b.depth) return a.depth < b.depth;
    if (a.order != b.order) return a.order < b.order;
    return a.rank < b.rank;
  };
  for (std::uint32_t y = box.y0; y < box.y1(); ++y) {
    row_tiles.clear();
    for (const FragmentTile& t : tiles) {
      if (t.box.empty() || y < t.box.y0 || y >= t.box.y1()) continue;
      const std::size_t row = std::size_t{y - t.box.y0} * t.box.width;
      row_tiles.push_back({&t, t.rgba.data() + 4 * row, t.depth.data() + row});
    }
    if (row_tiles.empty()) continue;
    for (std::uint32_t x = box.x0; x < box.x1(); ++x) {
      frags.clear();
      for (const RowTile& rt : row_tiles) {
        const FragmentTile& t = *rt.tile;
        if (x < t.box.x0 || x >= t.box.x1()) continue;
        const std::size_t i = x - t.box.x0;
        const float* c = rt.rgba + 4 * i;
        if (empty_fragment(c)) continue;
        const Entry e{rt.depth[i], t.order_position, t.sim_rank, c};
        frags.push_back(e);
        for (std::size_t k = frags.size() - 1; k > 0 && before(e, frags[k - 1]); --k) std::swap(frags[k], frags[k - 1]);
      }
      if (frags.empty()) continue;
      float r = 0, g = 0, bl = 0, a = 0;
      for (const Entry& e : frags) {
        if (a >= 1.0f) break;  // nothing behind an opaque front shows
        const float w = 1.0f - a;
        r += w * e.rgba[0];
        g += w * e.rgba[1];
        bl += w * e.rgba[2];
        a += w * e.rgba[3];
      }
      float* o = out.at(x, y);
      o[0] = r;
      o[1] = g;
      o[2] = bl;
      o[3] = a;
    }
  }
  return out;
}

FloatTile merge_abuffer(std::span<const FragmentTile> tiles) {
  return merge_abuffer_rows(tiles, 0, proto::kMaxCanvasSide);
}

StripMerge merge_strip(std::span<const proto::Tile> tiles, std::uint32_t height, std::uint32_t ranks,
                       std::uint32_t rank) {
  StripMerge out;
  const proto::RowRange rows = proto::strip_rows(height, ranks, rank);
  std::vector<FragmentTile> decoded;
  for (const proto::Tile& t : tiles) {
    DecodedFragments d = decode_fragments(t);
    if (!d.error && !t.box.empty() && (t.box.y0 < rows.y0 || t.box.y1() > rows.y1))
      d.error = {proto::TileErrorKind::box_outside_canvas,
                 proto::describe(t) + ": rows " + std::to_string(t.box.y0) + ".." + std::to_string(t.box.y1()) +
                     " reach outside compositor rank " + std::to_string(rank) + "'s strip " +
                     std::to_string(rows.y0) + ".." + std::to_string(rows.y1)};
    if (d.error) {
      if (!out.error) out.error = std::move(d.error);
      continue;
    }
    decoded.push_back(std::move(d.tile));
  }
  out.tile = merge_abuffer_rows(decoded, rows.y0, rows.y1);
  return out;
}

}  // namespace helio
