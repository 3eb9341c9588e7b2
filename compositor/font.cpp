#include "compositor/font.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H
#include FT_BBOX_H
#include FT_BITMAP_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

extern const unsigned char helio_font_dejavu_sans[];
extern const std::size_t helio_font_dejavu_sans_size;

namespace helio {
namespace {

struct LibraryDeleter {
  void operator()(FT_Library lib) const { FT_Done_FreeType(lib); }
};
struct FaceDeleter {
  void operator()(FT_Face face) const { FT_Done_Face(face); }
};

// Decodes UTF-8; malformed or overlong sequences and surrogates become U+FFFD.
std::vector<char32_t> decode_utf8(std::string_view s) {
  std::vector<char32_t> out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    int extra = 0;
    char32_t cp = 0, min = 0;
    if (b0 < 0x80) {
      cp = b0;
    } else if ((b0 & 0xE0) == 0xC0) {
      extra = 1, cp = b0 & 0x1F, min = 0x80;
    } else if ((b0 & 0xF0) == 0xE0) {
      extra = 2, cp = b0 & 0x0F, min = 0x800;
    } else if ((b0 & 0xF8) == 0xF0) {
      extra = 3, cp = b0 & 0x07, min = 0x10000;
    } else {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    int k = 1;
    for (; k <= extra; ++k) {
      if (i + k >= s.size()) break;
      const auto b = static_cast<unsigned char>(s[i + k]);
      if ((b & 0xC0) != 0x80) break;
      cp = (cp << 6) | (b & 0x3F);
    }
    if (k <= extra || cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
      out.push_back(0xFFFD);
      i += k;  // resynchronise after the bytes that did belong to the sequence
      continue;
    }
    out.push_back(cp);
    i += extra + 1;
  }
  return out;
}

FT_Fixed to_fixed(double v) { return static_cast<FT_Fixed>(std::lround(v * 65536.0)); }

}  // namespace

struct Font::FreeType {
  std::unique_ptr<FT_LibraryRec_, LibraryDeleter> library;
  std::unique_ptr<FT_FaceRec_, FaceDeleter> face;  // after library: destroyed first
  std::vector<std::uint8_t> scratch;               // glyph bitmap, reused

  // Pen positions in font units along the baseline, and the glyph indices.
  struct Placed {
    FT_UInt glyph;
    FT_Pos pen;
  };
  std::vector<Placed> layout(std::string_view utf8, FT_Pos& advance) {
    FT_Face f = face.get();
    std::vector<Placed> out;
    FT_Pos pen = 0;
    FT_UInt previous = 0;
    const bool kerning = FT_HAS_KERNING(f);
    for (char32_t cp : decode_utf8(utf8)) {
      const FT_UInt g = FT_Get_Char_Index(f, cp);
      if (kerning && previous && g) {
        FT_Vector k{};
        if (FT_Get_Kerning(f, previous, g, FT_KERNING_UNSCALED, &k) == 0) pen += k.x;
      }
      out.push_back({g, pen});
      if (FT_Load_Glyph(f, g, FT_LOAD_NO_SCALE) == 0) pen += f->glyph->advance.x;
      previous = g;
    }
    advance = pen;
    return out;
  }
};

Font::Font() : ft_(std::make_unique<FreeType>()) {
  FT_Library lib = nullptr;
  if (FT_Error e = FT_Init_FreeType(&lib); e != 0) {
    error_ = "FreeType initialisation failed (error " + std::to_string(e) + ")";
    return;
  }
  ft_->library.reset(lib);
  FT_Face face = nullptr;
  if (FT_Error e = FT_New_Memory_Face(lib, helio_font_dejavu_sans,
                                      static_cast<FT_Long>(helio_font_dejavu_sans_size), 0, &face);
      e != 0) {
    error_ = "the embedded DejaVu Sans could not be loaded (FreeType error " + std::to_string(e) + ")";
    return;
  }
  ft_->face.reset(face);
  if (!FT_IS_SCALABLE(face) || face->units_per_EM == 0) error_ = "the embedded font is not scalable";
}

Font::~Font() = default;

TextMetrics Font::measure(std::string_view utf8, float size_px) {
  TextMetrics m;
  if (!ok() || !(size_px > 0)) return m;
  FT_Face f = ft_->face.get();
  FT_Pos advance = 0;
  const auto placed = ft_->layout(utf8, advance);
  const double scale = static_cast<double>(size_px) / f->units_per_EM;
  bool any = false;
  FT_BBox all{};
  for (const auto& p : placed) {
    if (FT_Load_Glyph(f, p.glyph, FT_LOAD_NO_SCALE) != 0) continue;
    if (f->glyph->format != FT_GLYPH_FORMAT_OUTLINE || f->glyph->outline.n_points == 0) continue;
    FT_BBox b;
    FT_Outline_Get_BBox(&f->glyph->outline, &b);
    b.xMin += p.pen;
    b.xMax += p.pen;
    if (!any) {
      all = b;
      any = true;
    } else {
      all.xMin = std::min(all.xMin, b.xMin);
      all.yMin = std::min(all.yMin, b.yMin);
      all.xMax = std::max(all.xMax, b.xMax);
      all.yMax = std::max(all.yMax, b.yMax);
    }
  }
  if (any) {
    // Font units are y up; the box is reported y down.
    m.ink = {static_cast<float>(all.xMin * scale), static_cast<float>(-all.yMax * scale),
             static_cast<float>(all.xMax * scale), static_cast<float>(-all.yMin * scale)};
  }
  m.advance = static_cast<float>(advance * scale);
  return m;
}

void Font::rasterize(std::string_view utf8, float size_px, float origin_x, float origin_y,
                     float angle_deg, const PixelBox& clip,
                     const std::function<void(const GlyphCoverage&)>& sink) {
  if (!ok() || !(size_px > 0) || clip.x1 <= clip.x0 || clip.y1 <= clip.y0) return;
  FT_Face f = ft_->face.get();
  FT_Pos advance = 0;
  const auto placed = ft_->layout(utf8, advance);
  const double scale = static_cast<double>(size_px) / f->units_per_EM;
  const double a = static_cast<double>(angle_deg) * (std::numbers::pi / 180.0);
  const double c = std::cos(a), s = std::sin(a);
  // Font units (y up) -> 26.6 pixels (y up), scaled and rotated counter-clockwise.
  FT_Matrix m;
  m.xx = to_fixed(64.0 * scale * c);
  m.xy = to_fixed(-64.0 * scale * s);
  m.yx = to_fixed(64.0 * scale * s);
  m.yy = to_fixed(64.0 * scale * c);
  // Frame coordinates are y down; the outline lives in y up = -frame y.
  const double ox = origin_x, oy_up = -static_cast<double>(origin_y);
  for (const auto& p : placed) {
    if (FT_Load_Glyph(f, p.glyph, FT_LOAD_NO_SCALE) != 0) continue;
    FT_GlyphSlot slot = f->glyph;
    if (slot->format != FT_GLYPH_FORMAT_OUTLINE || slot->outline.n_points == 0) continue;
    FT_Outline* outline = &slot->outline;
    FT_Outline_Translate(outline, p.pen, 0);
    FT_Outline_Transform(outline, &m);
    // Glyph outlines stay small after the transform; the (possibly huge) origin is applied in
    // floating point and only the offset to the clipped bitmap goes into 26.6.
    FT_BBox cb;
    FT_Outline_Get_CBox(outline, &cb);
    const double left = ox + cb.xMin / 64.0, right = ox + cb.xMax / 64.0;
    const double top = -(oy_up + cb.yMax / 64.0), bottom = -(oy_up + cb.yMin / 64.0);
    const double c0 = std::max<double>(std::floor(left), clip.x0);
    const double c1 = std::min<double>(std::ceil(right), clip.x1);
    const double r0 = std::max<double>(std::floor(top), clip.y0);
    const double r1 = std::min<double>(std::ceil(bottom), clip.y1);
    if (c1 <= c0 || r1 <= r0) continue;
    const int x0 = static_cast<int>(c0), y0 = static_cast<int>(r0);
    const int w = static_cast<int>(c1 - c0), h = static_cast<int>(r1 - r0);
    // Put the bitmap's lower-left corner, frame point (x0, y0 + h), at the outline origin.
    const double dx = ox - x0, dy = oy_up + (y0 + h);
    FT_Outline_Translate(outline, static_cast<FT_Pos>(std::lround(dx * 64.0)),
                         static_cast<FT_Pos>(std::lround(dy * 64.0)));
    ft_->scratch.assign(static_cast<std::size_t>(w) * h, 0);
    FT_Bitmap bitmap;
    FT_Bitmap_Init(&bitmap);
    bitmap.rows = static_cast<unsigned>(h);
    bitmap.width = static_cast<unsigned>(w);
    bitmap.pitch = w;
    bitmap.buffer = ft_->scratch.data();
    bitmap.num_grays = 256;
    bitmap.pixel_mode = FT_PIXEL_MODE_GRAY;
    if (FT_Outline_Get_Bitmap(ft_->library.get(), outline, &bitmap) != 0) continue;
    sink(GlyphCoverage{x0, y0, w, h, ft_->scratch.data()});
  }
}

}  // namespace helio
