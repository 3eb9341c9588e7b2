#include "compositor/frame_writer.hpp"

#include <chrono>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "io/atomic_file.hpp"
#include "compositor/frame_image.hpp"
#include "compositor/image.hpp"
#include "compositor/png_writer.hpp"

namespace helio {
namespace {

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

FrameWriter::FrameWriter(int workers, std::size_t queue_capacity, int png_threads)
    : pool_(std::max(workers, 1), queue_capacity) {
  png_.threads = std::max(png_threads, 1);
  for (int w = 0; w < pool_.workers(); ++w) fonts_.push_back(std::make_unique<Font>());
}

FrameWriter::~FrameWriter() { pool_.shutdown(); }

void FrameWriter::submit(FrameJob job) {
  {
    std::lock_guard lock(mutex_);
    ++submitted_;
  }
  auto shared = std::make_shared<FrameJob>(std::move(job));  // std::function needs copyable
  const bool queued = pool_.submit([this, shared](int worker) {
    FrameDone d = run(std::move(*shared), worker);
    std::lock_guard lock(mutex_);
    done_.push_back(std::move(d));
  });
  if (!queued) {
    FrameDone d;
    d.job = std::move(*shared);
    d.error = "the writer has shut down";
    std::lock_guard lock(mutex_);
    done_.push_back(std::move(d));
  }
}

std::vector<FrameDone> FrameWriter::drain() {
  std::lock_guard lock(mutex_);
  std::vector<FrameDone> out = std::move(done_);
  done_.clear();
  drained_ += out.size();
  return out;
}

std::size_t FrameWriter::pending() const {
  std::lock_guard lock(mutex_);
  return submitted_ - drained_;
}

void FrameWriter::finish() { pool_.shutdown(); }

FrameDone FrameWriter::run(FrameJob job, int worker) {
  FrameDone d;
  const auto t0 = std::chrono::steady_clock::now();
  Font& font = *fonts_[static_cast<std::size_t>(worker)];
  const proto::DisplayList* overlay = job.overlay ? &job.overlay->overlay : nullptr;
  if (overlay && !font.ok()) {
    d.overlay_error = "font: " + font.error();
    overlay = nullptr;
  }
  const RgbImage canvas = compose_frame(job.composite, *job.session, overlay, font, &d.overlay_error);
  const std::vector<PngText> text = frame_text(*job.session, job.key.scene, job.key.cycle, job.sim_time,
                                               job.missing_ranks, !job.overlay.has_value(),
                                               job.overlay ? &*job.overlay : nullptr);
  PngEncodeResult png = encode_png(to_rgb8(canvas), text, png_);
  d.encode_ms = ms_since(t0);
  job.composite = FloatTile{};
  job.missing_overlay = !job.overlay.has_value();
  job.overlay.reset();
  if (!png.ok()) {
    d.error = "cannot encode " + job.path + ": " + png.error;
    d.job = std::move(job);
    return d;
  }
  const auto t1 = std::chrono::steady_clock::now();
  // A renders folder removed while the daemon runs (a clean-up script, a user) is made again,
  // so the session's later frames are not lost; one that cannot be made fails this frame.
  std::string folder_error;
  const std::filesystem::path folder = std::filesystem::path(job.path).parent_path();
  if (std::error_code ec; !folder.empty() && !std::filesystem::is_directory(folder, ec)) {
    std::filesystem::create_directories(folder, ec);
    if (ec) folder_error = " (the folder is missing and cannot be created again: " + ec.message() + ")";
    else d.folder_recreated = true;
  }
  d.error = write_file_atomically(job.path, [&](std::FILE* f) -> std::string {
    if (std::fwrite(png.bytes.data(), 1, png.bytes.size(), f) != png.bytes.size())
      return std::string("short write: ") + std::strerror(errno);
    return {};
  });
  if (!d.error.empty()) d.error += folder_error;
  d.write_ms = ms_since(t1);
  d.png = std::move(png.bytes);
  d.job = std::move(job);
  return d;
}

}  // namespace helio
