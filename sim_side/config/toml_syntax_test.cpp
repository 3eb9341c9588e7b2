#include "sim_side/config/toml_syntax.hpp"

#include <gtest/gtest.h>

#include <string>

namespace helio {
namespace {

// The table a line is in, counted the way a user reads the file: the second [[render.scene]]
// is render.scene[1]; keys before any header are at the root.
TEST(TomlSyntax, NamesTheKeyInItsTable) {
  const std::string text = "a = 1\n[[render.scene]]\nfield = \"N\"\n[[render.scene]]\nmin = yes\n";
  const TomlSyntaxError e = explain_toml_syntax_error(text, "[error] toml::parse_value: bad format: unknown value appeared", 5, 7);
  EXPECT_EQ(e.key, "render.scene[1].min");
  EXPECT_EQ(e.line, 5);
  EXPECT_EQ(e.column, 7);
  EXPECT_NE(e.message.find("got yes"), std::string::npos) << e.message;
  EXPECT_EQ(explain_toml_syntax_error("b = yes\n", "bad format: unknown value appeared", 1, 5).key, "b");
}

// Whatever toml11 says and wherever it says it, the answer is a message, never a throw: a line
// past the end, an empty text, line numbers in the message too long to be numbers.
TEST(TomlSyntax, NeverThrowsOnOddInput) {
  const std::string what = "[error] toml::x: value (\"k\") already exists\n 99999999999999999999 | k = 1\n 0 | \n";
  for (const std::string& text : {std::string(), std::string("k = 1\nk = 2"), std::string("[")}) {
    for (int line : {0, 1, 2, 1000}) {
      const TomlSyntaxError e = explain_toml_syntax_error(text, what, line, 1);
      EXPECT_FALSE(e.message.empty());
    }
  }
  EXPECT_FALSE(explain_toml_syntax_error("x", "", 1, 1).message.empty());
}

}  // namespace
}  // namespace helio
