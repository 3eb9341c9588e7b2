#pragma once
// The live tap: root's ZeroMQ PUB socket on which every finished frame is published as
// [topic = scene prefix][JSON header (tap_header.hpp)][PNG bytes]. PUB never blocks the
// daemon: a subscriber that falls behind loses frames (past the high-water mark), and
// frames published before anyone subscribes are gone, as with any PUB socket.
#include <cstdint>
#include <string>
#include <vector>

#include <zmq.hpp>

#include "proto/tap_header.hpp"

namespace helio {

class LiveTap {
 public:
  // Binds `endpoint`; throws zmq::error_t when that fails (the daemon reports it at start).
  LiveTap(zmq::context_t& context, const std::string& endpoint);

  // Numbers the frame (header.seq: published + dropped + 1, so subscribers can count what
  // they lost) and queues it. Returns false when it was not queued (high-water mark reached).
  bool publish(proto::TapHeader header, const std::vector<std::uint8_t>& png);

  const std::string& endpoint() const { return endpoint_; }
  std::uint64_t published() const { return published_; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  zmq::socket_t socket_;
  std::string endpoint_;
  std::uint64_t published_ = 0, dropped_ = 0;
};

}  // namespace helio
