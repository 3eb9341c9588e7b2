#include "compositor/group_channel.hpp"

namespace helio {

// Wire form: three 64-bit words {kind << 32 | scene, session, cycle}.

GroupChannel::GroupChannel(MPI_Comm comm, int tag) : comm_(comm), tag_(tag) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

GroupChannel::~GroupChannel() { flush(); }

void GroupChannel::send(int to, GroupKind kind, const FrameKey& key) {
  Outgoing& o = outgoing_.emplace_back();
  o.words[0] = std::uint64_t{static_cast<std::uint32_t>(kind)} << 32 | key.scene;
  o.words[1] = key.session;
  o.words[2] = key.cycle;
  MPI_Isend(o.words, 3, MPI_UINT64_T, to, tag_, comm_, &o.request);
  progress();
}

void GroupChannel::send_to_all_but_me(GroupKind kind, const FrameKey& key) {
  for (int r = 0; r < size_; ++r)
    if (r != rank_) send(r, kind, key);
}

std::optional<GroupMessage> GroupChannel::poll() {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, tag_, comm_, &flag, &status);
  if (!flag) return std::nullopt;
  std::uint64_t words[3] = {};
  MPI_Recv(words, 3, MPI_UINT64_T, status.MPI_SOURCE, tag_, comm_, MPI_STATUS_IGNORE);
  GroupMessage m;
  m.kind = static_cast<GroupKind>(words[0] >> 32);
  m.key.scene = static_cast<std::uint32_t>(words[0] & 0xffffffffu);
  m.key.session = words[1];
  m.key.cycle = words[2];
  m.from = status.MPI_SOURCE;
  return m;
}

void GroupChannel::progress() {
  // Completed sends leave from the front; later ones usually complete later.
  while (!outgoing_.empty()) {
    int done = 0;
    MPI_Test(&outgoing_.front().request, &done, MPI_STATUS_IGNORE);
    if (!done) break;
    outgoing_.pop_front();
  }
}

void GroupChannel::flush() {
  for (Outgoing& o : outgoing_) MPI_Wait(&o.request, MPI_STATUS_IGNORE);
  outgoing_.clear();
}

}  // namespace helio
