#include "tap/sse_event.hpp"

namespace helio {
namespace {

// Appends "<field>: <line>\n" for every line of `text`.
void append_lines(std::string& out, const char* field, const std::string& text) {
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = text.find_first_of("\r\n", begin);
    out += field;
    out += ": ";
    out.append(text, begin, end == std::string::npos ? std::string::npos : end - begin);
    out += '\n';
    if (end == std::string::npos) return;
    begin = end + (text.compare(end, 2, "\r\n") == 0 ? 2 : 1);
  }
}

}  // namespace

std::string format_sse_event(const std::string& name, std::uint64_t id, const std::string& data) {
  std::string clean_name;
  for (char c : name)
    if (c != '\r' && c != '\n') clean_name += c;
  std::string out = "id: " + std::to_string(id) + "\n";
  if (!clean_name.empty()) out += "event: " + clean_name + "\n";
  append_lines(out, "data", data);
  out += '\n';
  return out;
}

std::string format_sse_comment(const std::string& text) {
  std::string out;
  append_lines(out, "", text);  // ": text" lines
  out += '\n';
  return out;
}

std::string format_sse_retry(unsigned milliseconds) { return "retry: " + std::to_string(milliseconds) + "\n\n"; }

}  // namespace helio
