#pragma once
// Writing JSON text by hand: a quoted, escaped string and a number that stays valid JSON.
// Shared by the live-tap header and the tap's web page feed, which both emit small objects.
#include <string>

namespace helio::proto {

// Appends `s` as a JSON string literal (quotes, backslashes and control characters escaped;
// UTF-8 passes through unchanged).
void append_json_string(std::string& out, const std::string& s);

// Shortest round-tripping form of `v`; "null" for NaN and infinities, which JSON lacks.
std::string json_number(double v);

}  // namespace helio::proto
