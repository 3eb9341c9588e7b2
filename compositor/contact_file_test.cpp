#include "compositor/contact_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include "tests/support/temp_dir.hpp"

namespace helio {
namespace {

ContactInfo sample() {
  ContactInfo c;
  c.endpoints = {"tcp://127.0.0.1:5700", "tcp://127.0.0.1:5701"};
  c.token_hex = std::string(64, 'a');
  c.tap = "tcp://127.0.0.1:5710";
  c.pid = 4242;
  return c;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The file must not be readable by anyone else even when the umask would allow it.
TEST(ContactFile, IsCreatedWithMode0600WhateverTheUmask) {
  testing::TempDir dir;
  ASSERT_TRUE(dir.ok());
  const mode_t old = ::umask(0);
  const std::string err = write_contact_file(dir.file("compositor.contact"), sample());
  ::umask(old);
  ASSERT_EQ(err, "");
  struct stat st {};
  ASSERT_EQ(::stat(dir.file("compositor.contact").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"compositor.contact"}) << "no temporary left";
}

// The content is the TOML the simulation side parses: each key on its own line, with values
// exactly as given, and it reads back to the same record.
TEST(ContactFile, ContentHasEveryFieldAndReadsBack) {
  testing::TempDir dir;
  ASSERT_TRUE(dir.ok());
  ASSERT_EQ(write_contact_file(dir.file("c"), sample()), "");
  const std::string text = slurp(dir.file("c"));
  EXPECT_NE(text.find("\nendpoints = [\"tcp://127.0.0.1:5700\", \"tcp://127.0.0.1:5701\"]\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\ntoken = \"" + std::string(64, 'a') + "\"\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\ntap = \"tcp://127.0.0.1:5710\"\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\npid = 4242\n"), std::string::npos) << text;
  const ContactReadResult back = read_contact_file(dir.file("c"));
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_EQ(back.info, sample());
}

// Rewriting replaces the old content in one step (no merge with the previous file).
TEST(ContactFile, RewriteReplacesTheContent) {
  testing::TempDir dir;
  ASSERT_TRUE(dir.ok());
  ASSERT_EQ(write_contact_file(dir.file("c"), sample()), "");
  ContactInfo other = sample();
  other.endpoints = {"tcp://127.0.0.1:6000"};
  other.tap.clear();
  ASSERT_EQ(write_contact_file(dir.file("c"), other), "");
  const ContactReadResult back = read_contact_file(dir.file("c"));
  ASSERT_TRUE(back.ok()) << back.error;
  EXPECT_EQ(back.info, other);
}

TEST(ContactFile, ParseErrorsNameTheLine) {
  const ContactReadResult bad = parse_contact("token = \"ab\"\nendpoints = [\"x\"\n", "f.contact");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error.find("f.contact:2:"), std::string::npos) << bad.error;
  const ContactReadResult no_token = parse_contact("endpoints = []\n", "f.contact");
  EXPECT_NE(no_token.error.find("no token"), std::string::npos) << no_token.error;
}

TEST(ContactFile, MissingFolderIsAnErrorNamingThePath) {
  const std::string err = write_contact_file("/nonexistent-helio-dir/compositor.contact", sample());
  EXPECT_NE(err.find("/nonexistent-helio-dir/compositor.contact"), std::string::npos) << err;
}

}  // namespace
}  // namespace helio
