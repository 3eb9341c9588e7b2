#pragma once
// Well-formed UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF): the wire's text
// fields must be, and so must a TOML file.
#include <cstddef>
#include <string_view>

namespace helio::proto {

// How many leading bytes of `s` are well-formed UTF-8: s.size() when all of it is, else the
// offset of the first byte of the first bad sequence.
std::size_t utf8_valid_prefix(std::string_view s);

inline bool valid_utf8(std::string_view s) { return utf8_valid_prefix(s) == s.size(); }

}  // namespace helio::proto
