#pragma once
// A MessageSink that keeps every message with its destination compositor rank, so a test can
// decode what the Renderer would have put on the wire.
#include <cstdint>
#include <mutex>
#include <utility>
#include <vector>

#include "proto/messages.hpp"
#include "sim_side/transport/message_sink.hpp"

namespace helio::test {

struct CollectingSink : MessageSink {
  explicit CollectingSink(int compositors = 1, std::uint8_t token_byte = 3) : ranks(compositors) {
    tok.fill(token_byte);
  }
  bool ready(bool* reconnected) override {
    if (reconnected) *reconnected = false;
    return true;
  }
  int compositor_ranks() const override { return ranks; }
  const proto::SessionToken& token() const override { return tok; }
  bool send(int k, std::vector<std::uint8_t> msg) override {
    std::lock_guard lock(m);
    sent.emplace_back(k, std::move(msg));
    return true;
  }

  int ranks;
  proto::SessionToken tok{};
  std::mutex m;
  std::vector<std::pair<int, std::vector<std::uint8_t>>> sent;  // (compositor rank, bytes)
};

}  // namespace helio::test
