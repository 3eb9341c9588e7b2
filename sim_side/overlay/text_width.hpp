#pragma once
// Width estimates for overlay text, so the simulation side can size margins and shrink long
// labels without a font engine: the compositor draws with DejaVu Sans, whose advance widths
// for printable ASCII are tabulated here. Kerning only ever narrows these strings, so the
// estimate is an upper bound for ASCII; other characters count as one em (wider than most).
#include <string_view>

namespace helio {

// Advance width of `utf8` at a font size of 1 px (in em).
double text_width_em(std::string_view utf8);

}  // namespace helio
