// libFuzzer entry point for the message decoder (CMake option HELIO_FUZZ, clang only).
// Each input is decoded twice: as it is (header checks), and with the sample token written
// in and length and CRC resealed, so mutations reach the body parser instead of dying at
// the CRC. Whatever decodes must re-encode to the same bytes; anything else is a bug.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "proto/fuzz/reseal.hpp"
#include "proto/fuzz/sample_messages.hpp"
#include "proto/messages.hpp"

namespace {

void check(const std::vector<std::uint8_t>& bytes, const helio::proto::SessionToken& token) {
  using namespace helio::proto;
  const DecodeResult r = decode(bytes, token);
  if (const auto* e = std::get_if<DecodeError>(&r)) {
    if (e->message.empty()) std::abort();  // every rejection must say why
    return;
  }
  const EncodeResult again = std::visit(
      [&](const auto& m) -> EncodeResult {
        if constexpr (std::is_same_v<std::decay_t<decltype(m)>, DecodeError>) return {};
        else return encode(m, token);
      },
      r);
  if (!again.ok() || again.bytes != bytes) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace helio::proto;
  const SessionToken token = samples::token();
  std::vector<std::uint8_t> bytes(data, data + size);
  check(bytes, token);
  if (bytes.size() >= kHeaderSize) {
    for (std::size_t i = 0; i < kTokenSize; ++i) bytes[16 + i] = token[i];
    reseal(bytes);
    check(bytes, token);
  }
  return 0;
}
