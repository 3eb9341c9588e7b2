#include "bench/loadgen/rank_sockets.hpp"

#include <algorithm>

namespace helio::loadgen {

RankSockets::RankSockets(std::vector<std::string> endpoints, std::uint32_t ranks, std::uint32_t pool)
    : endpoints_(std::move(endpoints)), pool_(std::max<std::uint32_t>(1, std::min(pool, ranks))) {
  // One socket per emulated rank and compositor rank used, plus ZeroMQ's own.
  context_.set(zmq::ctxopt::max_sockets, static_cast<int>(pool_ * endpoints_.size() + 64));
}

bool RankSockets::send(std::uint32_t sim_rank, std::uint32_t compositor, const std::vector<std::uint8_t>& bytes) {
  if (compositor >= endpoints_.size()) return false;
  auto& s = sockets_[{sim_rank % pool_, compositor}];
  if (!s) {
    s = std::make_unique<zmq::socket_t>(context_, zmq::socket_type::dealer);
    s->set(zmq::sockopt::linger, 5000);
    s->set(zmq::sockopt::sndhwm, 0);  // no limit: the window of frames in flight bounds memory
    s->connect(endpoints_[compositor]);
  }
  try {
    return s->send(zmq::buffer(bytes), zmq::send_flags::none).has_value();
  } catch (const zmq::error_t&) {
    return false;
  }
}

}  // namespace helio::loadgen
