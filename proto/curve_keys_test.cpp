#include "proto/curve_keys.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "tests/support/temp_dir.hpp"

namespace helio::proto {
namespace {

// Two keys of 40 Z85 characters (not a real pair: the format does not check that).
const std::string kPub = "rq:rM>}U?@Lns47E1%kR.o@n%FcmmsL/@{H8]yf7";
const std::string kSec = "JTKVSB%%)wK0E.X)V>+}o?pNmC{O&4W4b!Ni{Lh6";

void write(const std::string& path, const std::string& text, mode_t mode) {
  std::ofstream(path) << text;
  ASSERT_EQ(::chmod(path.c_str(), mode), 0);
}

TEST(CurveKeys, Z85KeyIsFortyCharactersOfTheAlphabet) {
  EXPECT_TRUE(is_z85_key(kPub));
  EXPECT_TRUE(is_z85_key(kSec));
  EXPECT_FALSE(is_z85_key(kPub.substr(1)));
  EXPECT_FALSE(is_z85_key(kPub + "a"));
  std::string bad = kPub;
  bad[7] = '"';  // not in Z85
  EXPECT_FALSE(is_z85_key(bad));
  bad[7] = '~';
  EXPECT_FALSE(is_z85_key(bad));
}

TEST(CurveKeys, RoundTripsThroughItsText) {
  CurveKeyFile k{kPub, kSec, {kSec, kPub}};
  const std::string text = format_key_file(k, "the compositor's");
  EXPECT_EQ(text.rfind("# heliograph CURVE keys: the compositor's (secret: keep mode 0600)\n", 0), 0u) << text;
  const CurveKeyReadResult r = parse_key_file(text, "k", true);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.keys, k);
  CurveKeyFile pub{kPub, "", {}};
  const std::string pub_text = format_key_file(pub, "the compositor's");
  EXPECT_EQ(pub_text.find("secret"), std::string::npos) << pub_text;
  EXPECT_EQ(parse_key_file(pub_text, "p", false).keys, pub);
}

TEST(CurveKeys, ErrorsNameTheFileLineAndKey) {
  EXPECT_NE(parse_key_file("public = \"short\"\n", "keys/a.key", false).error.find("keys/a.key:1: public must be"),
            std::string::npos);
  EXPECT_NE(parse_key_file("# c\nsecret = \"" + kSec + "\"\n", "f", true).error.find("f: no public key"),
            std::string::npos);
  EXPECT_NE(parse_key_file("public = \"" + kPub + "\"\n", "f", true).error.find("no secret key"), std::string::npos);
  EXPECT_NE(parse_key_file("public = \"" + kPub + "\"\nallow = [\"x\"]\n", "f", false).error.find("f:2: allow"),
            std::string::npos);
  EXPECT_NE(read_key_file("/nonexistent/server.key", true).error.find("/nonexistent/server.key"), std::string::npos);
}

// A file with a secret key that group or others may read is refused, naming it and the fix;
// the same file private to its owner is read, and a public-only file may be readable by all.
TEST(CurveKeys, SecretFileReadableByOthersIsRefused) {
  testing::TempDir dir;
  ASSERT_TRUE(dir.ok());
  const std::string secret = dir.file("client.key"), pub = dir.file("server.pub");
  const std::string secret_text = format_key_file({kPub, kSec, {}}, "the simulation's");
  for (mode_t mode : {0644, 0640, 0604, 0660, 0700 | 0010}) {
    write(secret, secret_text, mode);
    const CurveKeyReadResult r = read_key_file(secret, true);
    EXPECT_FALSE(r.ok()) << std::oct << mode;
    EXPECT_NE(r.error.find("\"" + secret + "\""), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("chmod 600 " + secret), std::string::npos) << r.error;
    EXPECT_TRUE(r.keys.secret_key.empty()) << "no key handed out from a refused file";
  }
  write(secret, secret_text, 0644);
  EXPECT_NE(read_key_file(secret, true).error.find("mode 0644"), std::string::npos);
  write(secret, secret_text, 0600);
  const CurveKeyReadResult ok = read_key_file(secret, true);
  ASSERT_TRUE(ok.ok()) << ok.error;
  EXPECT_EQ(ok.keys.secret_key, kSec);
  write(pub, format_key_file({kPub, "", {}}, "the compositor's"), 0644);
  EXPECT_TRUE(read_key_file(pub, false).ok());
}

}  // namespace
}  // namespace helio::proto
