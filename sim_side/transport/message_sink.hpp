#pragma once
// Where the simulation side's encoded wire messages go: the compositor group's K ranks.
// Implementations must never block the caller (the render thread): a message that cannot be
// queued is dropped and reported by returning false.
#include <cstdint>
#include <vector>

#include "proto/messages.hpp"

namespace helio {

class MessageSink {
 public:
  virtual ~MessageSink() = default;
  // Called before each frame: (re)connects when the compositor appeared or was restarted.
  // Returns true when the sink is connected to a compositor group (possibly a new one, in
  // which case `*reconnected` is set and the session must be announced again).
  virtual bool ready(bool* reconnected) = 0;
  virtual int compositor_ranks() const = 0;
  virtual const proto::SessionToken& token() const = 0;
  virtual bool send(int compositor_rank, std::vector<std::uint8_t> message) = 0;
  // Collective over the simulation ranks, after the session's last message: a sink that owns
  // a compositor (the embedded one) lets it write what is in flight and stops it.
  virtual void close() {}
};

}  // namespace helio
