// sim_side's width table against FreeType's measurement of the embedded font.
#include "sim_side/overlay/text_width.hpp"

#include <gtest/gtest.h>

#include "compositor/font.hpp"

namespace helio {
namespace {

TEST(TextWidth, MatchesTheFontWithinKerning) {
  Font font;
  ASSERT_TRUE(font.ok());
  for (const char* s : {"0123456789", "-1.5e+05", "N / n0", "Heliograph", "|B| (lab)", "T = 12.50", "WAVE"}) {
    const double measured = font.measure(s, 100).advance / 100.0;
    const double estimated = text_width_em(s);
    EXPECT_GE(estimated, measured - 1e-3) << s << ": kerning only narrows";
    EXPECT_NEAR(estimated, measured, 0.25) << s;
  }
  // Every printable ASCII character alone: exact, no kerning in play.
  for (char c = 0x20; c < 0x7F; ++c) {
    const std::string s(1, c);
    EXPECT_NEAR(text_width_em(s), font.measure(s, 2048).advance / 2048.0, 1e-4) << "'" << s << "'";
  }
  // Non-ASCII counts as a full em, more than DejaVu's θ and π need.
  EXPECT_GE(text_width_em("\xCE\xB8\xCF\x80"), font.measure("\xCE\xB8\xCF\x80", 100).advance / 100.0);
}

}  // namespace
}  // namespace helio
