#pragma once
// A TOML syntax error in this project's words. toml11 says what its parser met ("bad format:
// unknown value appeared", "an invalid key appeared"); a user needs the key or table involved
// and what to write instead. Made from toml11's message, its line and column, and the text.
#include <string>
#include <string_view>

namespace helio {

struct TomlSyntaxError {
  int line = 0, column = 0;  // 1-based; 0 when unknown
  std::string key;           // the key or table involved ("render.enable", "render"); may be empty
  std::string message;       // what is wrong and the fix
};

// `what`: toml11's exception text; line and column: its location.
TomlSyntaxError explain_toml_syntax_error(std::string_view text, const std::string& what, int line, int column);

}  // namespace helio
