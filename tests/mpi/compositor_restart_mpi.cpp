// Delivery follows the compositor: frames rendered before it starts are dropped (counted), the
// ones after its contact file appears arrive, and after a restart (new token, new contact
// file) the session is announced again and delivery resumes. The compositor runs here as a
// thread of rank 0 on loopback TCP, found only through its contact file, as an external one is.
#include <gtest/gtest.h>
#include <mpi.h>

#include "tests/mpi/mpi_support.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>
#include <zmq.hpp>

#include "compositor/daemon.hpp"
#include "sim_side/config/config.hpp"
#include "sim_side/field/decomposition.hpp"
#include "sim_side/renderer.hpp"

namespace helio {
namespace {

namespace fs = std::filesystem;

using test::world_rank;
using test::world_size;

struct Source : FieldSource {
  bool moment(const FieldRequest&, const BlockView& out) override {
    for (std::int64_t j = 0; j < out.box.n[1]; ++j)
      for (std::int64_t i = 0; i < out.box.n[0]; ++i) out.at(i, j, 0) = static_cast<float>(0.01 * (i + j));
    return true;
  }
  bool vector_component(VectorField, int, const BlockView&) override { return false; }
};

// A compositor thread on rank 0 (the other ranks only take part in the barriers).
struct CompositorThread {
  zmq::context_t ctx{1};
  std::atomic<bool> stop{false};
  std::thread t;
  CompositorThread(const std::string& listen, const std::string& contact) {
    CompositorOptions o;
    o.listen = listen;
    o.contact_path = contact;
    o.frame_timeout_s = 10.0;
    o.log = stdout;
    t = std::thread([this, o] { run_compositor(o, MPI_COMM_SELF, ctx, stop); });
  }
  ~CompositorThread() {
    stop = true;
    t.join();
  }
};

std::string png(const fs::path& out, int cycle) {
  char name[64];
  std::snprintf(name, sizeof name, "N_%08d.png", cycle);
  return (out / "restart" / "renders" / name).string();
}

bool wait_for(const std::string& path, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (fs::exists(path)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

TEST(CompositorRestart, DeliveryResumesWhenTheCompositorStartsLateAndAfterARestart) {
  // Every rank must see the same folder: rank 0 names it.
  std::string dir;
  if (world_rank() == 0) dir = fs::temp_directory_path() / ("helio-restart-" + std::to_string(::getpid()));
  int len = static_cast<int>(dir.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, MPI_COMM_WORLD);
  dir.resize(static_cast<std::size_t>(len));
  MPI_Bcast(dir.data(), len, MPI_CHAR, 0, MPI_COMM_WORLD);
  const fs::path base(dir);
  if (world_rank() == 0) fs::create_directories(base);
  MPI_Barrier(MPI_COMM_WORLD);
  const std::string contact = (base / "compositor.contact").string();
  const int port = 21000 + static_cast<int>(::getpid() % 20000);

  LoadResult lr = load_config_string(R"(
[simulation]
name = "restart"
[grid]
resolution = [16, 12]
extent = [[0.0, 1.0], [0.0, 1.0]]
[render]
enable = true
interval = 1
width = 32
height = 24
[render.compositor]
frame_timeout = 10.0
[[render.scene]]
field = "N"
)", "restart");
  ASSERT_TRUE(lr.ok());
  lr.config.render.compositor.endpoint = contact;
  CellBox global;
  global.n = {16, 12, 1};
  const auto boxes = split_even(global, {world_size(), 1, 1});
  RendererOptions opt;
  opt.output_folder = base.string();
  opt.queue_frames = 16;
  opt.log = [](Severity, const std::string&) {};
  Renderer r(lr.config, {boxes[static_cast<std::size_t>(world_rank())]}, MPI_COMM_WORLD, opt);
  Source src;
  auto frame = [&](int cycle) {
    r.render(static_cast<std::uint64_t>(cycle), 0.1 * cycle, src);
    // The background thread must have sent (or dropped) this frame before the scenario moves
    // on: drops are the point here, so wait for it rather than for a guessed time.
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (r.stats().frames_rendered < static_cast<std::uint64_t>(cycle + 1) && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    MPI_Barrier(MPI_COMM_WORLD);
  };

  frame(0);  // no compositor yet: dropped
  std::unique_ptr<CompositorThread> c;
  if (world_rank() == 0) {
    c = std::make_unique<CompositorThread>("tcp://127.0.0.1:" + std::to_string(port), contact);
    ASSERT_TRUE(wait_for(contact, 10.0));
  }
  MPI_Barrier(MPI_COMM_WORLD);
  frame(1);  // the contact file is there: delivered
  if (world_rank() == 0) {
    EXPECT_TRUE(wait_for(png(base, 1), 15.0)) << png(base, 1);
    c.reset();  // the compositor goes away ...
    fs::remove(contact);
    c = std::make_unique<CompositorThread>("tcp://127.0.0.1:" + std::to_string(port + 1), contact);  // ... and comes back
    ASSERT_TRUE(wait_for(contact, 10.0));
  }
  MPI_Barrier(MPI_COMM_WORLD);
  frame(2);  // a new token and endpoint: the sink reconnects and announces the session again
  if (world_rank() == 0) {
    EXPECT_TRUE(wait_for(png(base, 2), 15.0)) << png(base, 2);
    EXPECT_FALSE(fs::exists(png(base, 0)));  // rendered while nobody listened
  }
  r.finish();
  const RendererStats st = r.stats();
  EXPECT_EQ(st.frames_rendered, 3u);
  EXPECT_EQ(st.frames_dropped, 1u);
  MPI_Barrier(MPI_COMM_WORLD);
  if (world_rank() == 0) {
    c.reset();
    fs::remove_all(base);
  }
}

}  // namespace
}  // namespace helio
