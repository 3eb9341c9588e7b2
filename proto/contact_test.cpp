#include "proto/contact.hpp"

#include <gtest/gtest.h>

namespace helio::proto {
namespace {

TEST(Contact, RoundTripsThroughItsText) {
  ContactInfo c;
  c.endpoints = {"tcp://127.0.0.1:5700", "tcp://127.0.0.1:5701"};
  c.token_hex = std::string(64, 'a');
  c.tap = "tcp://127.0.0.1:5710";
  c.pid = 4242;
  const ContactReadResult r = parse_contact(format_contact(c), "x");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.info, c);
  EXPECT_EQ(format_contact(c).find("curve_public"), std::string::npos) << "absent without CURVE";
  c.curve_public = "rq:rM>}U?@Lns47E1%kR.o@n%FcmmsL/@{H8]yf7";
  const ContactReadResult curve = parse_contact(format_contact(c), "x");
  ASSERT_TRUE(curve.ok()) << curve.error;
  EXPECT_EQ(curve.info, c);
}

TEST(Contact, ErrorsNameTheFileAndLine) {
  const ContactReadResult r = parse_contact("# c\nendpoints = [\"tcp://a:1\"\n", "run/compositor.contact");
  EXPECT_NE(r.error.find("run/compositor.contact:2"), std::string::npos) << r.error;
  EXPECT_NE(parse_contact("endpoints = []\n", "f").error.find("no token"), std::string::npos);
  EXPECT_NE(parse_contact("token = \"ab\"\n", "f").error.find("no endpoints"), std::string::npos);
  EXPECT_NE(parse_contact("pid = x\nendpoints=[]\ntoken=\"\"\n", "f").error.find("pid"), std::string::npos);
}

TEST(Contact, SkipsKeysOfLaterVersions) {
  const ContactReadResult r =
      parse_contact("endpoints = [\"e\"]\ntoken = \"t\"\nfuture = 3\nlater = 2.5 # x\nflag = true\n", "f");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.info.endpoints, std::vector<std::string>{"e"});
}

TEST(Contact, MissingFileIsAnError) {
  EXPECT_NE(read_contact_file("/nonexistent/compositor.contact").error.find("/nonexistent/compositor.contact"),
            std::string::npos);
}

}  // namespace
}  // namespace helio::proto
