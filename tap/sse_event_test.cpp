#include "tap/sse_event.hpp"

#include <gtest/gtest.h>

#include <map>
#include <vector>

namespace helio {
namespace {

// What a browser's EventSource makes of a stream, per the HTML standard's parsing rules
// (lines end at \n, \r\n or \r; "field: value"; data fields joined with \n; a blank line
// dispatches; lines starting with ':' are comments). Written from the standard, not from
// format_sse_event.
struct Dispatched {
  std::string type = "message", data, id;
};

std::vector<Dispatched> parse_stream(const std::string& s, unsigned* retry = nullptr) {
  std::vector<Dispatched> out;
  Dispatched cur;
  std::string data;
  bool have_data = false;
  std::size_t i = 0;
  while (i < s.size()) {
    std::size_t end = s.find_first_of("\r\n", i);
    if (end == std::string::npos) break;  // an unterminated line is never processed
    const std::string line = s.substr(i, end - i);
    i = end + (s.compare(end, 2, "\r\n") == 0 ? 2 : 1);
    if (line.empty()) {
      if (have_data) {
        cur.data = data;
        out.push_back(cur);
      }
      cur = Dispatched{"message", "", cur.id};  // the last event id persists
      data.clear();
      have_data = false;
      continue;
    }
    if (line[0] == ':') continue;
    const std::size_t colon = line.find(':');
    std::string field = line.substr(0, colon), value;
    if (colon != std::string::npos) {
      value = line.substr(colon + 1);
      if (!value.empty() && value[0] == ' ') value.erase(0, 1);
    }
    if (field == "data") {
      data += (have_data ? "\n" : "") + value;
      have_data = true;
    } else if (field == "event") {
      cur.type = value;
    } else if (field == "id") {
      cur.id = value;
    } else if (field == "retry" && retry) {
      *retry = static_cast<unsigned>(std::stoul(value));
    }
  }
  return out;
}

TEST(SseEvent, OneLineOfData) {
  EXPECT_EQ(format_sse_event("frame", 7, "{\"a\": 1}"), "id: 7\nevent: frame\ndata: {\"a\": 1}\n\n");
}

TEST(SseEvent, BrowsersReadBackWhatWasSent) {
  const std::map<std::string, std::string> cases = {
      {"plain", "plain"},
      {"two\nlines", "two\nlines"},
      {"crlf\r\nline", "crlf\nline"},
      {"cr\ronly", "cr\nonly"},
      {"", ""},
      {"\n", "\n"},
      {"trailing\n", "trailing\n"},
      {": not a comment", ": not a comment"},
      {"data: inside", "data: inside"},
      {"  leading spaces", "  leading spaces"},
  };
  std::string stream;
  std::vector<std::string> expected;
  std::uint64_t id = 1;
  for (const auto& [sent, seen] : cases) {
    stream += format_sse_event("frame", id++, sent);
    expected.push_back(seen);
  }
  const std::vector<Dispatched> got = parse_stream(stream);
  ASSERT_EQ(got.size(), expected.size()) << stream;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].data, expected[i]) << "event " << i;
    EXPECT_EQ(got[i].type, "frame");
    EXPECT_EQ(got[i].id, std::to_string(i + 1));
  }
}

TEST(SseEvent, LineBreaksInTheNameCannotInjectFields) {
  const std::vector<Dispatched> got = parse_stream(format_sse_event("frame\ndata: evil\n", 3, "ok"));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].data, "ok");
  EXPECT_EQ(got[0].type, "framedata: evil");
}

TEST(SseEvent, CommentsAndRetryAreNotEvents) {
  unsigned retry = 0;
  const std::string s = format_sse_retry(2000) + format_sse_comment("keep alive\nsecond line") +
                        format_sse_event("status", 9, "{}");
  const std::vector<Dispatched> got = parse_stream(s, &retry);
  EXPECT_EQ(retry, 2000u);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].type, "status");
  EXPECT_EQ(got[0].data, "{}");
}

}  // namespace
}  // namespace helio
