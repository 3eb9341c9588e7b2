#pragma once
// The connections of N emulated simulation ranks to a compositor group of K ranks. A real
// simulation rank opens one DEALER socket per compositor rank but puts its tiles on one of them
// (the rank that owns its place in the visibility order); here each emulated rank gets its own
// DEALER socket to that one compositor rank, created on first use, so the compositor sees N
// separate connections carrying the same traffic. `pool` < N shares sockets between ranks
// (rank r uses socket r mod pool of its destination) for runs where N sockets are too many.
// Queues are unbounded: the caller's window of frames in flight bounds what waits in them.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <zmq.hpp>

namespace helio::loadgen {

class RankSockets {
 public:
  RankSockets(std::vector<std::string> endpoints, std::uint32_t ranks, std::uint32_t pool);
  std::uint32_t compositors() const { return static_cast<std::uint32_t>(endpoints_.size()); }
  std::size_t sockets() const { return sockets_.size(); }
  // Sends one message from `sim_rank` to `compositor`; false when ZeroMQ refuses it.
  bool send(std::uint32_t sim_rank, std::uint32_t compositor, const std::vector<std::uint8_t>& bytes);

 private:
  std::vector<std::string> endpoints_;
  std::uint32_t pool_;
  zmq::context_t context_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::unique_ptr<zmq::socket_t>> sockets_;  // (slot, compositor)
};

}  // namespace helio::loadgen
