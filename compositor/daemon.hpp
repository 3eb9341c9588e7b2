#pragma once
// The compositor daemon's loop, shared by helio-compositor (one MPI job of K ranks) and the
// embedded mode (a thread of simulation rank 0, inproc endpoints, MPI_COMM_SELF).
//
// Each rank binds one ROUTER socket (a sender can be answered: proto/answer.hpp) and
// alternates, on its one thread, between reading ZeroMQ (short polls) and MPI progress, so neither starves: tiles of the rank's run are collected
// (frame_assembler), the root decides when a frame is reduced (complete, timed out, too many
// in flight, session end, shutdown) and tells every rank in order (group_channel), each rank
// reduces its run and the tree brings the frame to the root (tree_reduce), and the root's
// writer pool composes, encodes and writes it (frame_writer) while the loop goes on. Finished
// frames are logged and published on the live tap from the loop thread.
#include <atomic>
#include <cstddef>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <mpi.h>
#include <optional>
#include <string>

#include <zmq.hpp>

#include "compositor/curve_gate.hpp"
#include "compositor/png_writer.hpp"
#include "compositor/tree_reduce.hpp"
#include "proto/messages.hpp"

namespace helio {

struct CompositorOptions {
  std::string listen = "tcp://127.0.0.1:5700";  // rank c: see endpoint_for_rank
  std::string tap;                              // live-tap PUB endpoint on the root; "" = none
  std::optional<double> frame_timeout_s;        // overrides each session's own timeout
  std::string contact_path = "compositor.contact";  // written by the root; "" = none
  std::string output_root;                      // "" = working folder, unconfined
  bool insecure = false;                        // allow non-loopback addresses without CURVE
  // A log line per written frame; otherwise only a session's first frame and the unusual ones
  // (incomplete, written early, failed), the rest summed into a line every summary_every_s.
  bool verbose = false;
  double summary_every_s = 10.0;
  std::optional<CurveServerKeys> curve;         // CURVE on the listening sockets (--curve-secret)
  // Limits that keep a rank's memory bounded whatever senders do; each refusal or early write
  // is logged (rate-limited) and counted, and the counts end the "stopped" line.
  // Per session; beyond it its oldest is written as is. No count by default: memory is bounded
  // by max_fragment_bytes, and a count cut frames whose slow ranks were only starting up.
  std::size_t max_frames_in_flight = std::numeric_limits<std::size_t>::max();
  std::size_t max_sessions = 16;                // open sessions; a begin beyond them is refused
  std::uint64_t max_fragment_bytes = std::uint64_t{4} << 30;  // decoded pieces held (a quarter for
                                                // unknown sessions; helio-compositor's default is
                                                // default_fragment_bytes()); beyond it the biggest
                                                // session's oldest frame goes first
  int writer_threads = 2;
  int png_threads = PngOptions{}.threads;       // per frame being encoded (png_writer.hpp)
  std::size_t writer_queue = 4;                 // frames waiting for a writer
  TreeEncoding tree_encoding = TreeEncoding::float32;
  std::size_t max_message_bytes = std::size_t{1} << 30;  // larger ZeroMQ messages are dropped
  int receive_queue = 1000;                     // messages ZeroMQ queues per connection
  double end_grace_s = 2.0;                     // after SessionEnd, how long stragglers may come
  // After `stop`, how long to keep receiving until every open session has ended and its frames
  // are written (0: stop at once). The embedded mode sets it: its senders are the simulation's
  // own ranks, whose last tiles may still be on the way when rank 0 asks it to stop.
  double stop_drain_s = 0;
  std::optional<proto::SessionToken> token;     // embedded mode passes its own; else drawn here
  std::FILE* log = stderr;
};

// "" or why the options cannot work (a non-loopback address neither encrypted nor allowed by
// `insecure`, a bad endpoint, a zero limit), in words for the user.
// helio-compositor's default for max_fragment_bytes: an eighth of the machine's memory, within
// [256 MiB, 4 GiB] (the group shares its nodes with the simulation).
std::uint64_t default_fragment_bytes();

std::string check_options(const CompositorOptions& options);

// Runs until `stop` becomes true or the root tells the group to stop, writing every frame in
// flight before returning. Collective over `comm` (every rank calls it). With MPI_COMM_SELF
// or MPI_COMM_NULL it makes no MPI calls at all, so the embedded mode may run it on any thread.
// Returns 0 after a clean stop, 1 when the group could not start (the reason is logged).
int run_compositor(const CompositorOptions& options, MPI_Comm comm, zmq::context_t& context,
                   const std::atomic<bool>& stop);

}  // namespace helio
