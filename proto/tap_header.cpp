#include "proto/tap_header.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>

#include "proto/json_text.hpp"

namespace helio::proto {
namespace {

// A small recursive-descent reader, enough for the header: objects, arrays, strings,
// numbers, true / false / null. Depth is bounded so hostile input cannot exhaust the stack.
class Reader {
 public:
  explicit Reader(const std::string& s) : s_(s) {}

  std::string error;

  void space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t')) ++i_;
  }
  bool eat(char c) {
    space();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  bool at_end() {
    space();
    return i_ == s_.size();
  }
  bool fail(const std::string& why) {
    if (error.empty()) error = "tap header: " + why + " at byte " + std::to_string(i_);
    return false;
  }

  bool string(std::string& out) {
    out.clear();
    if (!eat('"')) return fail("expected a string");
    while (i_ < s_.size()) {
      const char c = s_[i_++];
      if (c == '"') return true;
      if (c != '\\') {
        out.push_back(c);
        continue;
      }
      if (i_ >= s_.size()) break;
      const char e = s_[i_++];
      switch (e) {
        case '"': case '\\': case '/': out.push_back(e); break;
        case 'b': out.push_back('\b'); break;
        case 'f': out.push_back('\f'); break;
        case 'n': out.push_back('\n'); break;
        case 'r': out.push_back('\r'); break;
        case 't': out.push_back('\t'); break;
        case 'u': {
          if (i_ + 4 > s_.size()) return fail("short \\u escape");
          unsigned cp = 0;
          auto r = std::from_chars(s_.data() + i_, s_.data() + i_ + 4, cp, 16);
          if (r.ptr != s_.data() + i_ + 4) return fail("bad \\u escape");
          i_ += 4;
          // Basic plane only (what to_json writes); encoded back to UTF-8.
          if (cp < 0x80) {
            out.push_back(static_cast<char>(cp));
          } else if (cp < 0x800) {
            out.push_back(static_cast<char>(0xC0 | cp >> 6));
            out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
          } else {
            out.push_back(static_cast<char>(0xE0 | cp >> 12));
            out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
            out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
          }
          break;
        }
        default: return fail("bad escape");
      }
    }
    return fail("unterminated string");
  }

  bool number(double& out) {
    space();
    const std::size_t b = i_;
    while (i_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[i_])) || s_[i_] == '-' ||
                              s_[i_] == '+' || s_[i_] == '.' || s_[i_] == 'e' || s_[i_] == 'E'))
      ++i_;
    if (b == i_) return fail("expected a number");
    auto r = std::from_chars(s_.data() + b, s_.data() + i_, out);
    if (r.ec != std::errc() || r.ptr != s_.data() + i_) return fail("bad number");
    return true;
  }

  // Skips any value (for unknown keys).
  bool skip(int depth = 0) {
    if (depth > 32) return fail("nesting too deep");
    space();
    if (i_ >= s_.size()) return fail("expected a value");
    const char c = s_[i_];
    if (c == '"') {
      std::string ignored;
      return string(ignored);
    }
    if (c == '{' || c == '[') {
      const char close = c == '{' ? '}' : ']';
      ++i_;
      if (eat(close)) return true;
      do {
        if (c == '{') {
          std::string k;
          if (!string(k) || !eat(':')) return fail("expected a key");
        }
        if (!skip(depth + 1)) return false;
      } while (eat(','));
      return eat(close) || fail("unterminated container");
    }
    for (const char* word : {"true", "false", "null"})
      if (s_.compare(i_, std::char_traits<char>::length(word), word) == 0) {
        i_ += std::char_traits<char>::length(word);
        return true;
      }
    double ignored;
    return number(ignored);
  }

 private:
  const std::string& s_;
  std::size_t i_ = 0;
};

template <class T>
bool whole(double v, T& out) {
  if (!(v >= 0) || v != std::floor(v) || v > 18446744073709549568.0) return false;
  out = static_cast<T>(v);
  return static_cast<double>(out) == v;
}

}  // namespace

std::string to_json(const TapHeader& h) {
  std::string out = "{\"session\": " + std::to_string(h.session);
  out += ", \"cycle\": " + std::to_string(h.cycle);
  out += ", \"time\": " + json_number(h.time);
  out += ", \"scene\": " + std::to_string(h.scene);
  out += ", \"prefix\": ";
  append_json_string(out, h.prefix);
  out += ", \"field\": ";
  append_json_string(out, h.field);
  out += ", \"width\": " + std::to_string(h.width);
  out += ", \"height\": " + std::to_string(h.height);
  out += ", \"composite_ms\": " + json_number(h.composite_ms);
  out += ", \"encode_ms\": " + json_number(h.encode_ms);
  out += ", \"missing_ranks\": [";
  for (std::size_t i = 0; i < h.missing_ranks.size(); ++i)
    out += (i ? ", " : "") + std::to_string(h.missing_ranks[i]);
  out += "], \"bytes\": " + std::to_string(h.bytes);
  out += ", \"seq\": " + std::to_string(h.seq) + "}";
  return out;
}

TapHeaderParse parse_tap_header(const std::string& json) {
  TapHeaderParse r;
  Reader in(json);
  auto fail = [&](const std::string& why) {
    r.error = in.error.empty() ? "tap header: " + why : in.error;
    return r;
  };
  if (!in.eat('{')) return fail("not a JSON object");
  if (!in.eat('}')) {
    do {
      std::string key;
      if (!in.string(key) || !in.eat(':')) return fail("expected \"key\":");
      TapHeader& h = r.header;
      double v = 0;
      auto whole_field = [&](auto& field) {
        return in.number(v) && (whole(v, field) || in.fail(key + " must be a whole number"));
      };
      bool ok = true;
      if (key == "session") ok = whole_field(h.session);
      else if (key == "cycle") ok = whole_field(h.cycle);
      else if (key == "scene") ok = whole_field(h.scene);
      else if (key == "width") ok = whole_field(h.width);
      else if (key == "height") ok = whole_field(h.height);
      else if (key == "bytes") ok = whole_field(h.bytes);
      else if (key == "seq") ok = whole_field(h.seq);
      else if (key == "time") ok = in.number(h.time);
      else if (key == "composite_ms") ok = in.number(h.composite_ms);
      else if (key == "encode_ms") ok = in.number(h.encode_ms);
      else if (key == "prefix") ok = in.string(h.prefix);
      else if (key == "field") ok = in.string(h.field);
      else if (key == "missing_ranks") {
        h.missing_ranks.clear();
        ok = in.eat('[') || in.fail("missing_ranks must be a list");
        if (ok && !in.eat(']')) {
          do {
            std::uint32_t rank = 0;
            ok = whole_field(rank);
            if (ok) h.missing_ranks.push_back(rank);
          } while (ok && in.eat(','));
          ok = ok && (in.eat(']') || in.fail("unterminated missing_ranks"));
        }
      } else {
        ok = in.skip();
      }
      if (!ok) return fail("bad value for " + key);
    } while (in.eat(','));
    if (!in.eat('}')) return fail("expected ',' or '}'");
  }
  if (!in.at_end()) return fail("text after the object");
  return r;
}

}  // namespace helio::proto
