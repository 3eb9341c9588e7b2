#include "io/endpoints.hpp"

#include <gtest/gtest.h>

namespace helio {
namespace {

TEST(Endpoints, RankCListensOnBasePortPlusC) {
  EXPECT_EQ(endpoint_for_rank("tcp://127.0.0.1:5700", 0).endpoint, "tcp://127.0.0.1:5700");
  EXPECT_EQ(endpoint_for_rank("tcp://127.0.0.1:5700", 3).endpoint, "tcp://127.0.0.1:5703");
  EXPECT_EQ(endpoint_for_rank("inproc://helio", 0).endpoint, "inproc://helio");
  EXPECT_EQ(endpoint_for_rank("inproc://helio", 2).endpoint, "inproc://helio-2");
  EXPECT_EQ(endpoint_for_rank("ipc:///tmp/h", 1).endpoint, "ipc:///tmp/h-1");
}

TEST(Endpoints, BadEndpointsAreErrorsNamingThem) {
  for (const char* bad : {"127.0.0.1:5700", "tcp://127.0.0.1", "tcp://:5700", "tcp://h:port",
                          "tcp://h:70000", "tcp://h:0", "udp://h:1"}) {
    const RankEndpoint r = endpoint_for_rank(bad, 0);
    EXPECT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error.find(bad), std::string::npos) << r.error;
  }
  EXPECT_FALSE(endpoint_for_rank("tcp://127.0.0.1:65535", 1).ok());
}

TEST(Endpoints, OnlyLocalAddressesCountAsLoopback) {
  for (const char* local : {"tcp://127.0.0.1:1", "tcp://127.9.8.7:1", "tcp://localhost:1",
                            "tcp://[::1]:1", "ipc:///tmp/x", "inproc://x"})
    EXPECT_TRUE(is_loopback(local)) << local;
  for (const char* remote : {"tcp://*:1", "tcp://0.0.0.0:1", "tcp://10.0.0.1:1", "tcp://eth0:1",
                             "tcp://127.0.0.1.evil.com:1", "tcp://1270.0.0.1:1", "tcp://127.0.0:1",
                             "tcp://[::]:1"})
    EXPECT_FALSE(is_loopback(remote)) << remote;
}

}  // namespace
}  // namespace helio
