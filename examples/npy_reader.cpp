#include "examples/npy_reader.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <limits>
#include <map>

namespace helio::demo {
namespace {

constexpr std::uint64_t kMaxHeader = 1u << 20;  // numpy itself writes a few hundred bytes

std::uint64_t little_endian(std::string_view b, std::size_t at, std::size_t bytes) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(b[at + i])) << (8 * i);
  return v;
}

std::string shape_text(const std::vector<std::int64_t>& shape, bool tuple) {
  std::string s = tuple ? "(" : "[";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  if (tuple && shape.size() == 1) s += ",";
  return s + (tuple ? ")" : "]");
}

// The header dict: string keys; values are strings, booleans or tuples of integers.
struct DictValue {
  enum Kind { text, boolean, tuple } kind = text;
  std::string s;
  bool b = false;
  std::vector<std::int64_t> ints;
};

class DictParser {
 public:
  explicit DictParser(std::string_view s) : s_(s) {}

  bool parse(std::map<std::string, DictValue>& out) {
    skip();
    if (!eat('{')) return fail("does not start with '{'");
    for (;;) {
      skip();
      if (eat('}')) break;
      std::string key;
      if (!string(key)) return fail("expects a quoted key at offset " + std::to_string(at_));
      skip();
      if (!eat(':')) return fail("expects ':' after '" + key + "'");
      skip();
      DictValue v;
      if (!value(v, key)) return false;
      out[key] = std::move(v);
      skip();
      if (eat(',')) continue;
      skip();
      if (eat('}')) break;
      return fail("expects ',' or '}' after the value of '" + key + "'");
    }
    skip();
    if (at_ != s_.size()) return fail("has text after the closing '}'");
    return true;
  }

  const std::string& error() const { return error_; }

 private:
  bool value(DictValue& v, const std::string& key) {
    if (peek() == '\'' || peek() == '"') {
      v.kind = DictValue::text;
      return string(v.s) || fail("has an unterminated string for '" + key + "'");
    }
    for (const bool b : {true, false})
      if (word(b ? "True" : "False")) {
        v.kind = DictValue::boolean;
        v.b = b;
        return true;
      }
    if (eat('(')) {
      v.kind = DictValue::tuple;
      for (;;) {
        skip();
        if (eat(')')) return true;
        std::int64_t n = 0;
        if (!integer(n)) return fail("has a non-integer entry in '" + key + "'");
        v.ints.push_back(n);
        skip();
        if (eat(',')) continue;
        skip();
        if (eat(')')) return true;
        return fail("has a malformed tuple for '" + key + "'");
      }
    }
    if (peek() == '[') return fail("has a structured dtype for '" + key + "' (only plain float arrays are read)");
    return fail("has a value of unknown form for '" + key + "'");
  }

  bool string(std::string& out) {
    const char q = peek();
    if (q != '\'' && q != '"') return false;
    const std::size_t end = s_.find(q, at_ + 1);
    if (end == std::string_view::npos) return false;
    out = std::string(s_.substr(at_ + 1, end - at_ - 1));
    at_ = end + 1;
    return true;
  }

  bool integer(std::int64_t& out) {
    const std::size_t start = at_;
    std::int64_t v = 0;
    while (at_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[at_]))) {
      const int d = s_[at_] - '0';
      if (v > (std::numeric_limits<std::int64_t>::max() - d) / 10) return false;
      v = v * 10 + d;
      ++at_;
    }
    if (at_ < s_.size() && s_[at_] == 'L') ++at_;  // Python 2 longs
    out = v;
    return at_ > start;
  }

  bool word(std::string_view w) {
    if (s_.substr(at_, w.size()) != w) return false;
    at_ += w.size();
    return true;
  }
  char peek() const { return at_ < s_.size() ? s_[at_] : '\0'; }
  bool eat(char c) {
    if (peek() != c) return false;
    ++at_;
    return true;
  }
  void skip() {
    while (at_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[at_]))) ++at_;
  }
  bool fail(const std::string& why) {
    if (error_.empty()) error_ = why;
    return false;
  }

  std::string_view s_;
  std::size_t at_ = 0;
  std::string error_;
};

}  // namespace

std::uint64_t NpyHeader::data_bytes() const {
  std::uint64_t n = item_size();
  for (std::int64_t d : shape) n *= static_cast<std::uint64_t>(d);
  return n;
}

NpyParse parse_npy_header(std::string_view b, std::uint64_t file_size, const std::string& name) {
  NpyParse out;
  const auto fail = [&](const std::string& why) {
    out.error = name + ": " + why;
    return out;
  };
  if (b.size() < 6 || b.substr(0, 6) != std::string_view("\x93NUMPY", 6))
    return fail("not a .npy file (it does not start with the \\x93NUMPY magic)");
  if (b.size() < 10) return fail("truncated header (" + std::to_string(b.size()) + " bytes)");
  NpyHeader h;
  h.major = static_cast<unsigned char>(b[6]);
  h.minor = static_cast<unsigned char>(b[7]);
  if (h.minor != 0 || h.major < 1 || h.major > 3)
    return fail("unsupported .npy format version " + std::to_string(h.major) + "." + std::to_string(h.minor) +
                " (1.0, 2.0 and 3.0 are read)");
  const std::size_t prefix = h.major == 1 ? 10 : 12;
  if (b.size() < prefix) return fail("truncated header (" + std::to_string(b.size()) + " bytes)");
  const std::uint64_t length = little_endian(b, 8, prefix - 8);
  if (length > kMaxHeader) return fail("header length " + std::to_string(length) + " bytes is implausible");
  if (b.size() < prefix + length)
    return fail("truncated header: it announces " + std::to_string(length) + " bytes, " +
                std::to_string(b.size() - prefix) + " follow");
  h.data_offset = prefix + length;

  DictParser parser(b.substr(prefix, length));
  std::map<std::string, DictValue> dict;
  if (!parser.parse(dict)) return fail("header dict " + parser.error());
  const auto get = [&](const char* key, DictValue::Kind kind) -> const DictValue* {
    auto it = dict.find(key);
    return it != dict.end() && it->second.kind == kind ? &it->second : nullptr;
  };
  const DictValue* descr = get("descr", DictValue::text);
  const DictValue* order = get("fortran_order", DictValue::boolean);
  const DictValue* shape = get("shape", DictValue::tuple);
  if (!descr) return fail("header has no 'descr' string");
  if (!order) return fail("header has no 'fortran_order' True/False");
  if (!shape) return fail("header has no 'shape' tuple");
  if (descr->s == "<f4")
    h.type = NpyType::float32;
  else if (descr->s == "<f8")
    h.type = NpyType::float64;
  else if (descr->s == ">f4" || descr->s == ">f8")
    return fail("dtype '" + descr->s + "' is big-endian; save it little-endian (a.astype('<" + descr->s.substr(1) + "'))");
  else
    return fail("dtype '" + descr->s + "' is not float32 or float64 (expected '<f4' or '<f8')");
  if (order->b) return fail("fortran_order is True; only C-order arrays are read (save np.ascontiguousarray(a))");
  h.shape = shape->ints;
  // A grid has 1 to 3 axes, and read_block indexes at most 3.
  if (h.shape.size() > 3)
    return fail("shape " + shape_text(h.shape, true) + " has " + std::to_string(h.shape.size()) +
                " axes; at most 3 are read (one per grid axis)");
  std::uint64_t elements = 1;
  for (std::int64_t d : h.shape) {
    if (d != 0 && elements > std::numeric_limits<std::uint64_t>::max() / 8 / static_cast<std::uint64_t>(d))
      return fail("shape " + shape_text(h.shape, true) + " is too large");
    elements *= static_cast<std::uint64_t>(d);
  }
  const std::uint64_t have = file_size > h.data_offset ? file_size - h.data_offset : 0;
  if (have < h.data_bytes())
    return fail("truncated data: shape " + shape_text(h.shape, true) + " of " + descr->s + " needs " +
                std::to_string(h.data_bytes()) + " bytes after the header, the file has " + std::to_string(have));
  out.header = std::move(h);
  return out;
}

std::string check_npy_shape(const NpyHeader& h, const std::vector<std::int64_t>& resolution, const std::string& name) {
  if (h.shape == resolution) return "";
  return name + ": shape " + shape_text(h.shape, true) + " does not match [grid] resolution " +
         shape_text(resolution, false) + " (the array is indexed [i1, i2(, i3)] like the grid)";
}

NpyFile::NpyFile(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "rb")) {
  if (!file_) {
    error_ = path + ": cannot open: " + std::strerror(errno);
    return;
  }
  std::uint64_t size = 0;
  if (std::fseek(file_.get(), 0, SEEK_END) == 0) {
    const long end = std::ftell(file_.get());
    size = end > 0 ? static_cast<std::uint64_t>(end) : 0;
  }
  std::rewind(file_.get());
  // The fixed prefix, then as much of the header as it announces (bounded).
  std::string head(12, '\0');
  head.resize(std::fread(head.data(), 1, head.size(), file_.get()));
  std::size_t want = head.size();
  if (head.size() == 12 && head.compare(0, 6, "\x93NUMPY", 6) == 0) {
    const std::size_t prefix = head[6] == 1 ? 10 : 12;
    const std::uint64_t length = little_endian(head, 8, prefix - 8);
    if (length <= kMaxHeader) want = prefix + static_cast<std::size_t>(length);
  }
  if (want > head.size()) {
    std::string more(want - head.size(), '\0');
    more.resize(std::fread(more.data(), 1, more.size(), file_.get()));
    head += more;
  }
  NpyParse p = parse_npy_header(head, size, path);
  if (!p.header) {
    error_ = p.error;
    return;
  }
  header_ = *p.header;
}

bool NpyFile::read_block(const CellBox& box, std::vector<float>& out) {
  if (!error_.empty()) return false;
  const int rank = static_cast<int>(header_.shape.size());
  if (rank > 3) {  // the header check refuses these; the strides below hold three axes
    error_ = path_ + ": more than 3 axes";
    return false;
  }
  for (int a = 0; a < 3; ++a) {
    const std::int64_t len = a < rank ? header_.shape[static_cast<std::size_t>(a)] : 1;
    if (box.lo[a] < 0 || box.n[a] < 1 || box.lo[a] + box.n[a] > len) {
      error_ = path_ + ": block outside the array along axis " + std::to_string(a + 1);
      return false;
    }
  }
  if (rank < 1) {
    error_ = path_ + ": a 0-dimensional array has no cells";
    return false;
  }
  // Element strides of the C-ordered array, axis by axis.
  std::array<std::int64_t, 3> stride{0, 0, 0};
  std::int64_t s = 1;
  for (int a = rank - 1; a >= 0; --a) {
    stride[static_cast<std::size_t>(a)] = s;
    s *= header_.shape[static_cast<std::size_t>(a)];
  }
  const int fast = rank - 1;  // the contiguous axis
  const std::size_t item = header_.item_size();
  const std::int64_t run = box.n[fast];
  std::vector<unsigned char> bytes(static_cast<std::size_t>(run) * item);
  out.assign(static_cast<std::size_t>(box.cells()), 0.0f);
  std::array<std::int64_t, 3> c = box.lo;  // the run's first cell; c[fast] stays box.lo[fast]
  std::array<std::int64_t, 3> step{1, box.n[0], box.n[0] * box.n[1]};  // out strides (x1 fastest)
  const std::int64_t outer = box.cells() / run;
  for (std::int64_t r = 0; r < outer; ++r) {
    // Decompose r over the non-contiguous axes (slowest first in the loop order).
    std::int64_t rest = r;
    for (int a = fast - 1; a >= 0; --a) {
      c[a] = box.lo[a] + rest % box.n[a];
      rest /= box.n[a];
    }
    std::int64_t element = 0;
    for (int a = 0; a < rank; ++a) element += c[a] * stride[static_cast<std::size_t>(a)];
    const auto offset = static_cast<off_t>(header_.data_offset + static_cast<std::uint64_t>(element) * item);
    if (::fseeko(file_.get(), offset, SEEK_SET) != 0 || std::fread(bytes.data(), 1, bytes.size(), file_.get()) != bytes.size()) {
      error_ = path_ + ": read failed at byte " + std::to_string(offset) + (std::ferror(file_.get()) ? ": " + std::string(std::strerror(errno)) : ": unexpected end of file");
      return false;
    }
    std::int64_t base = 0;
    for (int a = 0; a < 3; ++a)
      if (a != fast) base += (c[a] - box.lo[a]) * step[static_cast<std::size_t>(a)];
    const std::string_view view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    for (std::int64_t i = 0; i < run; ++i) {
      float v;
      if (header_.type == NpyType::float32)
        v = std::bit_cast<float>(static_cast<std::uint32_t>(little_endian(view, static_cast<std::size_t>(i) * 4, 4)));
      else
        v = static_cast<float>(std::bit_cast<double>(little_endian(view, static_cast<std::size_t>(i) * 8, 8)));
      out[static_cast<std::size_t>(base + i * step[static_cast<std::size_t>(fast)])] = v;
    }
  }
  return true;
}

}  // namespace helio::demo
