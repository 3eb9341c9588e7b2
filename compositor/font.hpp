#pragma once
// Overlay text with the embedded DejaVu Sans (FreeType): measuring for anchoring, and
// anti-aliased rasterization at any pixel size and rotation. Glyphs are scaled from font
// units by our own transform, unhinted, so sizes need not be integers and a string's width
// scales exactly with its size. One line of text; a Font is not thread-safe (one per thread).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace helio {

// Axis-aligned box in pixels; for TextMetrics relative to the pen origin (the left end of the
// baseline), y down, so ink above the baseline has negative y.
struct TextBox {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return !(x1 > x0 && y1 > y0); }
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
};

struct TextMetrics {
  TextBox ink;        // union of the glyphs' exact outline bounds; empty for blank text
  float advance = 0;  // where the pen ends up, including kerning
};

// Half-open pixel rectangle [x0, x1) x [y0, y1).
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// One rasterized glyph, already clipped: `coverage` holds width * height bytes (0 = none,
// 255 = full), row-major, whose top-left pixel is frame pixel (x0, y0).
struct GlyphCoverage {
  int x0 = 0, y0 = 0, width = 0, height = 0;
  const std::uint8_t* coverage = nullptr;
};

class Font {
 public:
  Font();  // loads the embedded DejaVu Sans; check ok()
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  // Unrotated layout of `utf8` at `size_px` (the em size). Invalid UTF-8 bytes count as U+FFFD.
  TextMetrics measure(std::string_view utf8, float size_px);

  // Draws the text with its pen origin at frame point (origin_x, origin_y), rotated
  // counter-clockwise on screen by angle_deg about that origin. Only the parts inside `clip`
  // are rasterized; each glyph's coverage goes to `sink`.
  void rasterize(std::string_view utf8, float size_px, float origin_x, float origin_y,
                 float angle_deg, const PixelBox& clip,
                 const std::function<void(const GlyphCoverage&)>& sink);

 private:
  struct FreeType;
  std::unique_ptr<FreeType> ft_;
  std::string error_;
};

}  // namespace helio
