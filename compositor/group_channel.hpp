#pragma once
// The compositor group's small control messages over MPI, separate from the pixel traffic of
// the tree. Ranks report to the root what they hold (a frame seen, its run complete, a stop
// asked for, a drain done); the root tells every rank which frame to reduce next and when to
// drain, end a session or stop. Sends are nonblocking and buffered here, so neither side's
// loop ever waits on the other to post a receive.
#include <cstdint>
#include <deque>
#include <mpi.h>
#include <optional>
#include <vector>

#include "compositor/frame_key.hpp"

namespace helio {

enum class GroupKind : std::uint32_t {
  // rank -> root
  seen = 1,          // first piece of a frame arrived here
  complete = 2,      // this rank holds its whole run of the frame
  stop_request = 3,  // this rank was asked to stop (a signal)
  drained = 4,       // answer to drain: everything queued on this rank's socket is in
  // root -> ranks
  reduce = 10,       // reduce this frame now (all ranks, in the order these arrive)
  end_session = 11,  // the simulation ended this session
  drain = 12,        // read everything waiting on your socket, then answer drained
  stop = 13,         // leave the loop
};

struct GroupMessage {
  GroupKind kind = GroupKind::seen;
  FrameKey key;   // frame or session (key.session) the message is about
  int from = -1;  // filled in on receipt
};

class GroupChannel {
 public:
  // `comm` should be private to the daemon (a dup): the channel owns one tag on it.
  GroupChannel(MPI_Comm comm, int tag);
  ~GroupChannel();  // completes outstanding sends
  GroupChannel(const GroupChannel&) = delete;
  GroupChannel& operator=(const GroupChannel&) = delete;

  void send(int to, GroupKind kind, const FrameKey& key = {});
  void send_to_all_but_me(GroupKind kind, const FrameKey& key = {});
  // Next message that has arrived, if any (MPI_Iprobe; never waits).
  std::optional<GroupMessage> poll();
  // Frees the buffers of completed sends.
  void progress();
  // Waits for every outstanding send.
  void flush();

 private:
  struct Outgoing {
    MPI_Request request = MPI_REQUEST_NULL;
    std::uint64_t words[3] = {};
  };
  MPI_Comm comm_;
  int tag_, rank_ = 0, size_ = 1;
  std::deque<Outgoing> outgoing_;  // deque: elements never move, MPI holds their addresses
};

}  // namespace helio
