#include "compositor/tree_reduce.hpp"

#include <algorithm>
#include <cstring>
#include <iterator>

#include "compositor/over.hpp"
#include "proto/half.hpp"

namespace helio {
namespace {

// Fixed part of a header: x0, y0, width, height, encoding, rank count (u32 each), bytes (u64).
constexpr std::size_t kFixed = 6 * 4 + 8;
constexpr std::uint64_t kChunk = std::uint64_t{1} << 30;

template <class T>
void put(std::vector<std::uint8_t>& out, T v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), p, p + sizeof v);
}

template <class T>
T get(const std::uint8_t*& p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  p += sizeof v;
  return v;
}

// MPI counts are int: large buffers go in pieces.
void send_chunked(const void* data, std::uint64_t size, int to, int tag, MPI_Comm comm) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  for (std::uint64_t off = 0; off < size; off += kChunk)
    MPI_Send(p + off, static_cast<int>(std::min<std::uint64_t>(kChunk, size - off)), MPI_BYTE, to, tag, comm);
}

void recv_chunked(void* data, std::uint64_t size, int from, int tag, MPI_Comm comm) {
  auto* p = static_cast<std::uint8_t*>(data);
  for (std::uint64_t off = 0; off < size; off += kChunk)
    MPI_Recv(p + off, static_cast<int>(std::min<std::uint64_t>(kChunk, size - off)), MPI_BYTE, from, tag, comm,
             MPI_STATUS_IGNORE);
}

// Returns the bytes sent.
std::uint64_t send_part(const TreePart& part, TreeEncoding encoding, int to, int tag, MPI_Comm comm) {
  const std::vector<std::uint8_t> header = pack_header(part, encoding);
  const std::size_t values = part.tile.empty() ? 0 : part.tile.rgba.size();
  // Sizes first, so a receiver that cannot read the header still takes the pixels off the wire.
  const std::uint64_t sizes[2] = {header.size(), values * (encoding == TreeEncoding::half ? 2u : 4u)};
  MPI_Send(sizes, 2, MPI_UINT64_T, to, tag, comm);
  MPI_Send(header.data(), static_cast<int>(header.size()), MPI_BYTE, to, tag, comm);
  if (values == 0) return header.size();
  if (encoding == TreeEncoding::half) {
    std::vector<std::uint16_t> half(values);
    for (std::size_t i = 0; i < values; ++i) half[i] = proto::float_to_half(part.tile.rgba[i]);
    send_chunked(half.data(), values * 2, to, tag, comm);
    return header.size() + values * 2;
  }
  send_chunked(part.tile.rgba.data(), values * sizeof(float), to, tag, comm);
  return header.size() + values * sizeof(float);
}

// Returns "" or what was wrong; the pixels are taken off the wire whatever the header said, so
// the message pattern stays intact even for a bad header (which only a bug can produce).
std::string recv_part(int from, int tag, MPI_Comm comm, TreePart& out, std::uint64_t& received) {
  std::uint64_t sizes[2] = {0, 0};
  MPI_Recv(sizes, 2, MPI_UINT64_T, from, tag, comm, MPI_STATUS_IGNORE);
  std::vector<std::uint8_t> header(sizes[0]);
  MPI_Recv(header.data(), static_cast<int>(header.size()), MPI_BYTE, from, tag, comm, MPI_STATUS_IGNORE);
  received += header.size() + sizes[1];
  PartHeader h;
  std::string error = unpack_header(header.data(), header.size(), h);
  if (error.empty() && payload_bytes(h) != sizes[1])
    error = "tree header announces " + std::to_string(payload_bytes(h)) + " pixel bytes, " +
            std::to_string(sizes[1]) + " follow";
  if (!error.empty()) {
    std::vector<std::uint8_t> discard(sizes[1]);
    recv_chunked(discard.data(), sizes[1], from, tag, comm);
    return error;
  }
  out = TreePart{};
  out.sim_ranks = std::move(h.sim_ranks);
  out.bytes = h.bytes;
  if (h.box.empty()) return {};
  out.tile.box = h.box;
  const std::size_t values = 4 * static_cast<std::size_t>(h.box.area());
  if (h.encoding == TreeEncoding::half) {
    std::vector<std::uint16_t> half(values);
    recv_chunked(half.data(), values * 2, from, tag, comm);
    out.tile.rgba.resize(values);
    for (std::size_t i = 0; i < values; ++i) out.tile.rgba[i] = proto::half_to_float(half[i]);
  } else {
    out.tile.rgba.resize(values);
    recv_chunked(out.tile.rgba.data(), values * sizeof(float), from, tag, comm);
  }
  return {};
}

}  // namespace

const char* to_string(TreeEncoding e) {
  switch (e) {
    case TreeEncoding::float32: return "float32";
    case TreeEncoding::half: return "half";
  }
  return "unknown";
}

std::vector<std::uint8_t> pack_header(const TreePart& part, TreeEncoding encoding) {
  const bool empty = part.tile.empty();
  const proto::PixelBox& b = part.tile.box;
  std::vector<std::uint8_t> out;
  out.reserve(kFixed + 4 * part.sim_ranks.size());
  put<std::uint32_t>(out, empty ? 0 : b.x0);
  put<std::uint32_t>(out, empty ? 0 : b.y0);
  put<std::uint32_t>(out, empty ? 0 : b.width);
  put<std::uint32_t>(out, empty ? 0 : b.height);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(encoding));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(part.sim_ranks.size()));
  put<std::uint64_t>(out, part.bytes);
  for (std::uint32_t r : part.sim_ranks) put(out, r);
  return out;
}

std::string unpack_header(const std::uint8_t* data, std::size_t size, PartHeader& out) {
  out = PartHeader{};
  if (size < kFixed) return "tree header of " + std::to_string(size) + " bytes is shorter than its fixed part";
  const std::uint8_t* p = data;
  out.box.x0 = get<std::uint32_t>(p);
  out.box.y0 = get<std::uint32_t>(p);
  out.box.width = get<std::uint32_t>(p);
  out.box.height = get<std::uint32_t>(p);
  const auto encoding = get<std::uint32_t>(p);
  const auto ranks = get<std::uint32_t>(p);
  out.bytes = get<std::uint64_t>(p);
  if (encoding > 1) return "tree header has unknown pixel encoding " + std::to_string(encoding);
  out.encoding = static_cast<TreeEncoding>(encoding);
  if (size != kFixed + std::size_t{4} * ranks)
    return "tree header is " + std::to_string(size) + " bytes for " + std::to_string(ranks) + " simulation ranks";
  out.sim_ranks.resize(ranks);
  for (std::uint32_t i = 0; i < ranks; ++i) out.sim_ranks[i] = get<std::uint32_t>(p);
  return {};
}

std::uint64_t payload_bytes(const PartHeader& h) {
  if (h.box.empty()) return 0;
  return 4 * h.box.area() * (h.encoding == TreeEncoding::half ? 2 : 4);
}

TreePart combine(TreePart front, TreePart back) {
  TreePart out;
  out.tile = over(std::move(front.tile), std::move(back.tile));
  std::set_union(front.sim_ranks.begin(), front.sim_ranks.end(), back.sim_ranks.begin(),
                 back.sim_ranks.end(), std::back_inserter(out.sim_ranks));
  out.bytes = front.bytes + back.bytes;
  return out;
}

TreeResult tree_reduce(TreePart mine, MPI_Comm comm, int tag, TreeEncoding encoding) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  TreeResult result;
  for (int stride = 1; stride < size; stride *= 2) {
    if (rank % (2 * stride) == 0) {
      if (rank + stride >= size) continue;  // odd one out: carries over to the next round
      TreePart theirs;
      if (std::string e = recv_part(rank + stride, tag, comm, theirs, result.stats.bytes_received); !e.empty()) {
        if (result.error.empty()) result.error = "from compositor rank " + std::to_string(rank + stride) + ": " + e;
        continue;
      }
      mine = combine(std::move(mine), std::move(theirs));
    } else {
      result.stats.bytes_sent += send_part(mine, encoding, rank - stride, tag, comm);
      return result;
    }
  }
  result.part = std::move(mine);
  return result;
}

}  // namespace helio
