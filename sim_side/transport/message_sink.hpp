#pragma once
// Where the simulation side's encoded wire messages go: the compositor group's K ranks.
// Implementations must never block the caller (the render thread): a message that cannot be
// queued is dropped and reported by returning false.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "proto/answer.hpp"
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
  // Why the compositor refuses this sink's messages, as it answered (proto/answer.hpp), or
  // nullopt. A refusal holds until ready() finds another compositor in the contact file, or
  // (a full session table) until ready() retries: it then reports `*reconnected`.
  virtual std::optional<proto::AnswerKind> refusal() const { return std::nullopt; }
  // Whether the compositor answered `accepted` on this connection (to a session begin, or to
  // its first message of an open session).
  virtual bool accepted() const { return false; }
  // Reads the answers that have come, waiting up to `wait` for one while none has (the end of
  // a run: its last frames may be refused after they were sent).
  virtual void listen(std::chrono::milliseconds /*wait*/) {}
  // Messages sent to one compositor rank that it has not yet said it received (its progress
  // answers), the most over the ranks: a slow or broken link shows here before a send fails.
  virtual std::uint64_t backlog() const { return 0; }
  // Where the compositor was found, for messages ("" when it was given, not looked up).
  virtual std::string contact() const { return {}; }
  // Collective over the simulation ranks, after the session's last message: a sink that owns
  // a compositor (the embedded one) lets it write what is in flight and stops it.
  virtual void close() {}
};

}  // namespace helio
