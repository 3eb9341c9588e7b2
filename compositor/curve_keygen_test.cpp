#include "compositor/curve_keygen.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "compositor/curve_gate.hpp"
#include "tests/support/daemon_for_tests.hpp"
#include "tests/support/temp_dir.hpp"
#include "proto/curve_keys.hpp"

namespace helio {
namespace {

unsigned mode_of(const std::string& path) {
  struct stat st {};
  EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
  return st.st_mode & 07777u;
}

// The three files, each 0600, each in its format: the compositor's pair (a real pair) with the
// simulation's public key in its allow list, its public key alone, the simulation's pair.
TEST(CurveKeygen, WritesThreePrivateKeyFiles) {
  testing::TempDir tmp;
  ASSERT_TRUE(tmp.ok());
  const std::string dir = tmp.file("keys");
  const KeygenResult r = write_curve_keys(dir, false);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.written, (std::vector<std::string>{dir + "/server.key", dir + "/server.pub", dir + "/client.key"}));
  EXPECT_EQ(mode_of(dir), 0700u);
  for (const std::string& p : r.written) EXPECT_EQ(mode_of(p), 0600u) << p;

  const proto::CurveKeyReadResult server = proto::read_key_file(dir + "/server.key", true);
  const proto::CurveKeyReadResult pub = proto::read_key_file(dir + "/server.pub", false);
  const proto::CurveKeyReadResult client = proto::read_key_file(dir + "/client.key", true);
  ASSERT_TRUE(server.ok()) << server.error;
  ASSERT_TRUE(pub.ok()) << pub.error;
  ASSERT_TRUE(client.ok()) << client.error;
  EXPECT_TRUE(curve_pair_matches(server.keys.public_key, server.keys.secret_key));
  EXPECT_TRUE(curve_pair_matches(client.keys.public_key, client.keys.secret_key));
  EXPECT_FALSE(curve_pair_matches(client.keys.public_key, server.keys.secret_key));
  EXPECT_NE(server.keys.public_key, client.keys.public_key);
  EXPECT_EQ(server.keys.allow, std::vector<std::string>{client.keys.public_key});
  EXPECT_EQ(pub.keys.public_key, server.keys.public_key);
  EXPECT_TRUE(pub.keys.secret_key.empty());
  EXPECT_EQ(testing::slurp(dir + "/server.pub").find(server.keys.secret_key), std::string::npos);
  EXPECT_TRUE(client.keys.allow.empty());

  const CurveServerLoad load = load_curve_server_keys(dir + "/server.key");
  ASSERT_TRUE(load.ok()) << load.error;
  EXPECT_EQ(load.keys.allow, server.keys.allow);
}

TEST(CurveKeygen, RefusesToOverwriteWithoutForce) {
  testing::TempDir tmp;
  ASSERT_TRUE(tmp.ok());
  ASSERT_TRUE(write_curve_keys(tmp.path(), false).ok());
  const std::string before = testing::slurp(tmp.file("client.key"));
  std::filesystem::remove(tmp.file("server.key"));  // one file still there is enough to refuse
  const KeygenResult again = write_curve_keys(tmp.path(), false);
  EXPECT_FALSE(again.ok());
  EXPECT_NE(again.error.find(tmp.file("server.pub") + " already exists"), std::string::npos) << again.error;
  EXPECT_NE(again.error.find("--force"), std::string::npos) << again.error;
  EXPECT_TRUE(again.written.empty());
  EXPECT_FALSE(std::filesystem::exists(tmp.file("server.key")));
  EXPECT_EQ(testing::slurp(tmp.file("client.key")), before);
  const KeygenResult forced = write_curve_keys(tmp.path(), true);
  ASSERT_TRUE(forced.ok()) << forced.error;
  EXPECT_NE(testing::slurp(tmp.file("client.key")), before);
  EXPECT_EQ(mode_of(tmp.file("client.key")), 0600u);
}

TEST(CurveKeygen, ServerKeyLoadRefusesUnsafeOrInconsistentFiles) {
  testing::TempDir tmp;
  ASSERT_TRUE(tmp.ok());
  ASSERT_TRUE(write_curve_keys(tmp.path(), false).ok());
  const std::string path = tmp.file("server.key");
  ASSERT_EQ(::chmod(path.c_str(), 0644), 0);
  const CurveServerLoad open = load_curve_server_keys(path);
  EXPECT_NE(open.error.find("chmod 600 " + path), std::string::npos) << open.error;

  const proto::CurveKeyFile client = proto::read_key_file(tmp.file("client.key"), true).keys;
  proto::CurveKeyFile server = proto::parse_key_file(testing::slurp(path), path, true).keys;
  proto::CurveKeyFile mixed = server;
  mixed.public_key = client.public_key;
  std::filesystem::remove(path);
  std::ofstream(path) << proto::format_key_file(mixed, "x");
  ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
  EXPECT_NE(load_curve_server_keys(path).error.find("is not the one its secret key yields"), std::string::npos);

  server.allow.clear();
  std::ofstream(path) << proto::format_key_file(server, "x");
  EXPECT_NE(load_curve_server_keys(path).error.find("no `allow` list"), std::string::npos);
}

}  // namespace
}  // namespace helio
