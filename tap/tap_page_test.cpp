#include "tap/tap_page.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <regex>
#include <set>

namespace helio {
namespace {

std::string source(const std::string& name) {
  std::ifstream in(std::string(HELIO_SOURCE_DIR) + "/tap/" + name, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(TapPage, EmbedsTheFilesBesideIt) {
  const PageAssets page = tap_page_assets();
  EXPECT_EQ(page.html, source("tap_page.html"));
  EXPECT_EQ(page.script, source("tap_page.js"));
  EXPECT_EQ(page.style, source("tap_page.css"));
  EXPECT_FALSE(page.html.empty());
}

// The page must work without a network beyond the tap: nothing is fetched from elsewhere.
TEST(TapPage, LoadsNothingFromElsewhere) {
  const PageAssets page = tap_page_assets();
  for (std::string_view text : {page.html, page.script, page.style}) {
    const std::string s(text);
    for (const char* outside : {"http:", "https:", "//cdn", "@import", "url(", "fetch(", "XMLHttpRequest", "<iframe"})
      EXPECT_EQ(s.find(outside), std::string::npos) << outside;
  }
  // It asks the tap for its script, style and event stream only.
  const std::string html(page.html), js(page.script);
  EXPECT_NE(html.find("src=\"/page.js\""), std::string::npos);
  EXPECT_NE(html.find("href=\"/page.css\""), std::string::npos);
  EXPECT_NE(js.find("new EventSource('/events')"), std::string::npos);
}

// Every element the script looks up by id exists in the page.
TEST(TapPage, ScriptAndPageAgreeOnElementIds) {
  const std::string html(tap_page_assets().html), js(tap_page_assets().script);
  const std::regex lookup(R"(\$\('([A-Za-z0-9_-]+)'\))");
  std::set<std::string> ids;
  for (auto it = std::sregex_iterator(js.begin(), js.end(), lookup); it != std::sregex_iterator(); ++it)
    ids.insert((*it)[1]);
  EXPECT_GE(ids.size(), 10u) << "the script's lookups were found";
  for (const std::string& id : ids) EXPECT_NE(html.find("id=\"" + id + "\""), std::string::npos) << id;
}

// The page reads the event names and fields the feed writes (tap_feed_json.hpp).
TEST(TapPage, ScriptReadsTheFeedsEvents) {
  const std::string js(tap_page_assets().script);
  for (const char* part : {"on('state'", "on('frame'", "on('status'", "on('clock'", ".composite_ms", ".encode_ms",
                           ".missing_ranks", ".received_ms", ".lost", ".kept", ".link_since_ms", ".frames_per_scene"})
    EXPECT_NE(js.find(part), std::string::npos) << part;
}

}  // namespace
}  // namespace helio
