#include "tap/http_bind.hpp"

#include <gtest/gtest.h>

namespace helio {
namespace {

TEST(HttpBind, LoopbackAddresses) {
  HttpBind b = parse_http_bind("127.0.0.1:8080", false);
  ASSERT_TRUE(b.ok()) << b.error;
  EXPECT_EQ(b.host, "127.0.0.1");
  EXPECT_EQ(b.port, 8080);
  EXPECT_TRUE(b.loopback);
  EXPECT_EQ(b.warning, "");
  b = parse_http_bind("[::1]:0", false);
  ASSERT_TRUE(b.ok()) << b.error;
  EXPECT_EQ(b.host, "::1");
  EXPECT_EQ(b.port, 0);
  b = parse_http_bind("localhost:65535", false);
  ASSERT_TRUE(b.ok()) << b.error;
  EXPECT_EQ(b.port, 65535);
}

TEST(HttpBind, OtherAddressesNeedAllowRemoteAndWarn) {
  for (const char* spec : {"0.0.0.0:8080", "[::]:8080", "192.168.1.5:8080", "example.org:80"}) {
    const HttpBind refused = parse_http_bind(spec, false);
    EXPECT_FALSE(refused.ok()) << spec;
    EXPECT_NE(refused.error.find("--allow-remote"), std::string::npos) << refused.error;
    EXPECT_NE(refused.error.find(spec), std::string::npos) << "names the value: " << refused.error;
    const HttpBind allowed = parse_http_bind(spec, true);
    ASSERT_TRUE(allowed.ok()) << allowed.error;
    EXPECT_FALSE(allowed.loopback);
    EXPECT_NE(allowed.warning.find("warning"), std::string::npos) << spec;
  }
  EXPECT_EQ(parse_http_bind("127.0.0.1:8080", true).warning, "") << "loopback needs no warning";
}

TEST(HttpBind, MalformedValuesAreErrors) {
  for (const char* spec : {"", "8080", "127.0.0.1", "127.0.0.1:", ":8080", "127.0.0.1:65536", "127.0.0.1:-1",
                           "127.0.0.1:80x", "::1:8080", "[::1]8080", "[::1", "http://127.0.0.1:8080"}) {
    const HttpBind b = parse_http_bind(spec, true);
    EXPECT_FALSE(b.ok()) << spec;
    EXPECT_EQ(b.error.rfind("--http ", 0), 0u) << b.error;
  }
}

TEST(HttpBind, HostHeaders) {
  for (const char* h : {"localhost", "localhost:1", "127.0.0.1", "127.1.2.3:8080", "[::1]", "[::1]:80"})
    EXPECT_TRUE(is_loopback_host_header(h)) << h;
  for (const char* h : {"", ":80", "example.org", "127.0.0.1.nip.io:80", "[::2]:80", "[::1", "[::1]80", "0.0.0.0:80",
                        "localhost.example"})
    EXPECT_FALSE(is_loopback_host_header(h)) << h;
}

}  // namespace
}  // namespace helio
