#include "compositor/live_tap.hpp"

namespace helio {

LiveTap::LiveTap(zmq::context_t& context, const std::string& endpoint)
    : socket_(context, zmq::socket_type::pub) {
  socket_.set(zmq::sockopt::sndhwm, 64);  // frames, roughly: three parts each
  socket_.set(zmq::sockopt::linger, 1000);  // let the last frames out at shutdown, briefly
  socket_.bind(endpoint);
  endpoint_ = socket_.get(zmq::sockopt::last_endpoint);
}

bool LiveTap::publish(proto::TapHeader header, const std::vector<std::uint8_t>& png) {
  header.seq = published_ + dropped_ + 1;
  const std::string json = to_json(header);
  try {
    // PUB drops whole messages at the high-water mark; dontwait keeps the loop from blocking.
    auto sent = socket_.send(zmq::buffer(header.prefix), zmq::send_flags::sndmore | zmq::send_flags::dontwait);
    if (!sent) {
      ++dropped_;
      return false;
    }
    socket_.send(zmq::buffer(json), zmq::send_flags::sndmore);
    socket_.send(zmq::buffer(png.data(), png.size()), zmq::send_flags::none);
  } catch (const zmq::error_t&) {
    ++dropped_;
    return false;
  }
  ++published_;
  return true;
}

}  // namespace helio
