#include "embedded/embedded_compositor.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <random>
#include <thread>
#include <zmq.hpp>

#include "compositor/daemon.hpp"
#include "proto/messages.hpp"
#include "proto/token.hpp"
#include "sim_side/transport/zmq_sink.hpp"

namespace helio {
namespace {

// Rank 0 owns the compositor thread; every rank owns a ZmqSink to it. close() is collective:
// all ranks' sockets flush (linger) before rank 0 lets the compositor drain and stop.
class EmbeddedSink final : public MessageSink {
 public:
  EmbeddedSink(MPI_Comm comm, std::filesystem::path dir, const proto::SessionToken& token)
      : comm_(comm), dir_(std::move(dir)), token_(token) {}
  ~EmbeddedSink() override { stop_compositor(); }
  EmbeddedSink(const EmbeddedSink&) = delete;
  EmbeddedSink& operator=(const EmbeddedSink&) = delete;

  void start(const CompositorOptions& options) {
    context_ = std::make_unique<zmq::context_t>(1);
    thread_ = std::thread([this, options] { run_compositor(options, MPI_COMM_SELF, *context_, stop_); });
  }
  void attach(std::unique_ptr<ZmqSink> sink) { sink_ = std::move(sink); }

  bool ready(bool* reconnected) override { return sink_ && sink_->ready(reconnected); }
  int compositor_ranks() const override { return sink_ ? sink_->compositor_ranks() : 0; }
  const proto::SessionToken& token() const override { return token_; }
  bool send(int k, std::vector<std::uint8_t> m) override { return sink_ && sink_->send(k, std::move(m)); }
  std::optional<proto::AnswerKind> refusal() const override { return sink_ ? sink_->refusal() : std::nullopt; }
  bool accepted() const override { return sink_ && sink_->accepted(); }
  void listen(std::chrono::milliseconds wait) override {
    if (sink_) sink_->listen(wait);
  }
  std::uint64_t backlog() const override { return sink_ ? sink_->backlog() : 0; }
  void close() override {
    if (closed_) return;
    closed_ = true;
    sink_.reset();  // waits for this rank's queued messages to leave (linger)
    MPI_Barrier(comm_);
    stop_compositor();
  }

 private:
  void stop_compositor() {
    if (!thread_.joinable()) return;
    stop_ = true;  // the loop drains its socket and writes what is in flight first
    thread_.join();
    context_.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  std::unique_ptr<ZmqSink> sink_;
  MPI_Comm comm_;
  std::filesystem::path dir_;
  proto::SessionToken token_;
  std::unique_ptr<zmq::context_t> context_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  bool closed_ = false;
};

}  // namespace

std::shared_ptr<MessageSink> start_embedded_compositor(const Config& config, MPI_Comm comm, std::string* error) {
  int rank = 0, size = 1, node_size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  MPI_Comm node;
  MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &node_size);
  MPI_Comm_free(&node);
  if (node_size != size) {
    if (error)
      *error = "the embedded compositor needs every simulation rank on one node (" + std::to_string(size) +
               " ranks, " + std::to_string(node_size) + " on rank 0's node): start helio-compositor as its own "
               "job and set render.compositor.endpoint";
    return nullptr;
  }
  // Rank 0 draws the token and a private socket folder; every rank learns both.
  proto::SessionToken token{};
  std::string dir;
  if (rank == 0) {
    token = proto::make_token();
    dir = (std::filesystem::temp_directory_path() /
           ("heliograph-" + std::to_string(::getpid()) + "-" + proto::to_hex(token).substr(0, 8)))
              .string();
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    std::filesystem::permissions(dir, std::filesystem::perms::owner_all, ec);
  }
  MPI_Bcast(token.data(), static_cast<int>(token.size()), MPI_BYTE, 0, comm);
  int len = static_cast<int>(dir.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, comm);
  dir.resize(static_cast<std::size_t>(len));
  MPI_Bcast(dir.data(), len, MPI_CHAR, 0, comm);
  const std::string endpoint = "ipc://" + dir + "/c0";

  CompositorOptions options;
  options.listen = endpoint;
  options.contact_path = "";  // nobody else needs to find it
  options.token = token;
  // Ranks may run ahead of each other by up to their queue of frames (all scenes): keep that
  // many in flight before writing the oldest as it is.
  options.max_frames_in_flight = std::max<std::size_t>(options.max_frames_in_flight, 4 * (config.render.scenes.size() + 1) * 8);
  if (config.render.compositor.frame_timeout > 0) options.frame_timeout_s = config.render.compositor.frame_timeout;
  // At the end every rank's last tiles are owed a frame: wait for them (a frame missing one
  // is written when its timeout passes) rather than writing the last frames incomplete.
  options.stop_drain_s = options.frame_timeout_s.value_or(proto::SessionBegin{}.frame_timeout_s) + options.end_grace_s + 1;
  auto sink = std::make_shared<EmbeddedSink>(comm, dir, token);
  if (rank == 0) sink->start(options);
  MPI_Barrier(comm);  // the compositor is starting before anyone connects (ZeroMQ retries anyway)
  sink->attach(std::make_unique<ZmqSink>(std::vector<std::string>{endpoint}, token));
  return sink;
}

RendererOptions with_embedded_compositor(RendererOptions base) {
  base.embedded_factory = [](const Config& c, MPI_Comm comm, std::string* err) {
    return start_embedded_compositor(c, comm, err);
  };
  return base;
}

}  // namespace helio
