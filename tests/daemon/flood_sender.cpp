// The flooder of CompositorE2E.FloodLeavesRealFramesIntactAndMemoryBounded: a sender that has
// the token but plays by no rules. For SECONDS, as fast as it can and round robin over the
// group's ranks, it sends valid-looking 64 KiB tiles of sessions that never began, tiles of
// ever new frames of bogus sessions it did begin (each frame waits forever for its second
// rank), tiles under a wrong token, and tiles for the real session (id 4242, as
// e2e_harness.hpp's session_begin) far larger than its canvas. It writes "SENT REFUSED" to REPORT.
//
//   flood_sender CONTACT_FILE REPORT SECONDS
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <zmq.hpp>

#include "compositor/contact_file.hpp"
#include "proto/fuzz/reseal.hpp"
#include "proto/messages.hpp"
#include "proto/pixel_codec.hpp"
#include "proto/token.hpp"

namespace {

using namespace helio;

constexpr std::uint32_t kFloodSide = 128;     // its tiles: 128 x 128 rgba8, 64 KiB each
constexpr std::uint64_t kBogusSessions = 10;  // more than the test's --max-sessions lets in

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: flood_sender CONTACT_FILE REPORT SECONDS\n");
    return 2;
  }
  const ContactReadResult c = read_contact_file(argv[1]);
  const auto token = c.ok() ? proto::token_from_hex(c.info.token_hex) : std::nullopt;
  if (!token) {
    std::fprintf(stderr, "flood_sender: %s: %s\n", argv[1], c.ok() ? "no token" : c.error.c_str());
    return 2;
  }
  const double seconds = std::atof(argv[3]);
  std::uint64_t sent = 0, refused = 0;
  {
    zmq::context_t ctx;
    std::vector<zmq::socket_t> push;
    for (const std::string& e : c.info.endpoints) {
      push.emplace_back(ctx, zmq::socket_type::dealer);
      push.back().set(zmq::sockopt::linger, 0);
      push.back().set(zmq::sockopt::sndhwm, 1000);
      push.back().connect(e);
    }
    auto send = [&](std::size_t rank, const std::vector<std::uint8_t>& m) {
      if (push[rank].send(zmq::buffer(m), zmq::send_flags::dontwait)) ++sent;
      else ++refused;
    };
    proto::SessionBegin bogus;
    bogus.simulation_name = "flood";
    bogus.output_folder = "out";
    bogus.sim_ranks = 2;
    bogus.wire_encoding = proto::PixelEncoding::rgba8;
    bogus.region_width = bogus.canvas_width = bogus.region_height = bogus.canvas_height = kFloodSide;
    proto::SceneInfo scene;
    scene.prefix = "N_";
    scene.field = "N";
    scene.label = "N";
    scene.min = 0.0;
    scene.max = 4.0;
    scene.colormap = "viridis";
    bogus.scenes = {scene};
    for (std::uint64_t i = 0; i < kBogusSessions; ++i) {
      bogus.session_id = 9000 + i;
      const auto b = proto::encode(bogus, *token).bytes;
      for (std::size_t r = 0; r < push.size(); ++r) send(r, b);
    }
    proto::Tile t;
    t.canvas_width = t.canvas_height = kFloodSide;
    t.box = {0, 0, kFloodSide, kFloodSide};
    std::vector<float> grey(4u * kFloodSide * kFloodSide, 0.25f);
    for (std::size_t i = 3; i < grey.size(); i += 4) grey[i] = 0.5f;
    proto::encode_pixels(grey.data(), grey.size() / 4, t.encoding, t.pixels);
    std::vector<std::uint8_t> tile = proto::encode(t, *token).bytes;
    std::vector<std::uint8_t> foreign = tile;
    foreign[20] ^= 0x5a;  // a token byte
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (std::uint64_t i = 0; std::chrono::steady_clock::now() < until; ++i) {
      const std::size_t r = i % push.size();
      const std::uint32_t pos = static_cast<std::uint32_t>(r);  // position r lives on compositor rank r
      proto::put_le32(tile, 76, pos);                           // sim rank
      proto::put_le32(tile, 80, pos);                           // order position
      proto::put_le64(tile, 48, 1000000 + i % 50000);                  // a session that never began
      proto::put_le64(tile, 56, i);                                    // cycle
      proto::reseal(tile);
      send(r, tile);
      proto::put_le64(tile, 48, 9000 + i % kBogusSessions);            // a begun bogus session, a new frame
      proto::reseal(tile);
      send(r, tile);
      proto::put_le64(tile, 48, 4242);                                 // the real session: 64 KiB > its 6 KiB
      proto::reseal(tile);
      send(r, tile);
      send(r, foreign);
    }
  }
  std::ofstream(argv[2]) << sent << " " << refused << "\n";
  return 0;
}
