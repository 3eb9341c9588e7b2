#pragma once
// Turns reduced frames into PNG files on the writer pool (frame_image -> to_rgb8 -> PNG in
// memory -> atomic file write), so encoding overlaps with the daemon receiving later frames.
// Results come back through a queue that the daemon's loop drains on its own thread, where
// the log line and the live-tap publication happen (ZeroMQ sockets are single-threaded).
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "compositor/float_tile.hpp"
#include "compositor/font.hpp"
#include "compositor/frame_key.hpp"
#include "compositor/png_writer.hpp"
#include "compositor/writer_pool.hpp"
#include "proto/messages.hpp"

namespace helio {

struct FrameJob {
  FrameKey key;
  std::shared_ptr<const proto::SessionBegin> session;
  std::string path;                         // the PNG to write
  FloatTile composite;                      // the region's reduced frame
  std::optional<proto::FrameOverlay> overlay;  // absent: it never came (the PNG says so)
  bool missing_overlay = false;             // set by the writer from the above, for the log
  double sim_time = 0.0;
  std::vector<std::uint32_t> missing_ranks;
  std::uint32_t tiles = 0;                  // tiles that arrived
  std::uint64_t bytes = 0;                  // wire bytes received for it
  double composite_ms = 0.0;                // local reduce + tree
  std::uint64_t tree_bytes = 0;             // bytes the root received in the tree
  std::string reason;                       // why it was reduced: complete, timed out, ...
};

struct FrameDone {
  FrameJob job;                     // composite and overlay released
  std::vector<std::uint8_t> png;    // the encoded file (for the live tap)
  double encode_ms = 0.0;           // background, canvas, overlay, 8-bit, PNG encode
  double write_ms = 0.0;            // atomic file write
  std::string error;                // empty on success; why the frame was not written
  std::string overlay_error;        // the overlay was invalid and not drawn
  bool folder_recreated = false;    // the renders folder had gone and was made again
};

class FrameWriter {
 public:
  // png_threads: PngOptions::threads for each frame's encoding.
  FrameWriter(int workers, std::size_t queue_capacity, int png_threads = PngOptions{}.threads);
  ~FrameWriter();  // writes everything still queued
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Waits while the queue is full (that bounds the frames held in memory).
  void submit(FrameJob job);
  // Frames finished since the last call, in completion order.
  std::vector<FrameDone> drain();
  // Frames submitted and not yet drained.
  std::size_t pending() const;
  // Lets the queue empty and joins the workers; drain() afterwards returns the rest.
  void finish();

 private:
  FrameDone run(FrameJob job, int worker);

  PngOptions png_;
  std::vector<std::unique_ptr<Font>> fonts_;  // one per worker: a Font is not thread-safe
  mutable std::mutex mutex_;
  std::vector<FrameDone> done_;
  std::size_t submitted_ = 0, drained_ = 0;
  WriterPool pool_;  // last: its destructor drains while the members above still exist
};

}  // namespace helio
