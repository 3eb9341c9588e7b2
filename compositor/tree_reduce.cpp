#include "compositor/tree_reduce.hpp"

#include <algorithm>
#include <climits>
#include <cstring>
#include <iterator>

#include "compositor/over.hpp"
#include "proto/half.hpp"

namespace helio {
namespace {

// Fixed part of a packed part: x0, y0, width, height, encoding, rank count (u32 each), bytes (u64).
constexpr std::size_t kFixed = 6 * 4 + 8;
// MPI counts are int: larger messages go in pieces of at most this many bytes.
constexpr std::size_t kChunk = std::size_t{1} << 30;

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

void send_bytes(const std::vector<std::uint8_t>& bytes, int to, int tag, MPI_Comm comm) {
  std::uint64_t size = bytes.size();
  MPI_Send(&size, 1, MPI_UINT64_T, to, tag, comm);
  for (std::size_t off = 0; off < bytes.size(); off += kChunk) {
    const int n = static_cast<int>(std::min(kChunk, bytes.size() - off));
    MPI_Send(bytes.data() + off, n, MPI_BYTE, to, tag, comm);
  }
}

std::vector<std::uint8_t> recv_bytes(int from, int tag, MPI_Comm comm) {
  std::uint64_t size = 0;
  MPI_Recv(&size, 1, MPI_UINT64_T, from, tag, comm, MPI_STATUS_IGNORE);
  std::vector<std::uint8_t> bytes(size);
  for (std::size_t off = 0; off < bytes.size(); off += kChunk) {
    const int n = static_cast<int>(std::min<std::size_t>(kChunk, bytes.size() - off));
    MPI_Recv(bytes.data() + off, n, MPI_BYTE, from, tag, comm, MPI_STATUS_IGNORE);
  }
  return bytes;
}

}  // namespace

const char* to_string(TreeEncoding e) {
  switch (e) {
    case TreeEncoding::float32: return "float32";
    case TreeEncoding::half: return "half";
  }
  return "unknown";
}

std::vector<std::uint8_t> pack_part(const TreePart& part, TreeEncoding encoding) {
  const proto::PixelBox& b = part.tile.box;
  const std::size_t values = part.tile.empty() ? 0 : 4 * static_cast<std::size_t>(b.area());
  std::vector<std::uint8_t> out;
  out.reserve(kFixed + 4 * part.sim_ranks.size() + values * (encoding == TreeEncoding::half ? 2 : 4));
  const bool empty = part.tile.empty();
  put<std::uint32_t>(out, empty ? 0 : b.x0);
  put<std::uint32_t>(out, empty ? 0 : b.y0);
  put<std::uint32_t>(out, empty ? 0 : b.width);
  put<std::uint32_t>(out, empty ? 0 : b.height);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(encoding));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(part.sim_ranks.size()));
  put<std::uint64_t>(out, part.bytes);
  for (std::uint32_t r : part.sim_ranks) put(out, r);
  if (encoding == TreeEncoding::half) {
    for (std::size_t i = 0; i < values; ++i) put(out, proto::float_to_half(part.tile.rgba[i]));
  } else {
    const auto* p = reinterpret_cast<const std::uint8_t*>(part.tile.rgba.data());
    out.insert(out.end(), p, p + values * sizeof(float));
  }
  return out;
}

std::string unpack_part(const std::uint8_t* data, std::size_t size, TreePart& out) {
  out = TreePart{};
  if (size < kFixed) return "tree part of " + std::to_string(size) + " bytes is shorter than its header";
  const std::uint8_t* p = data;
  proto::PixelBox b;
  b.x0 = get<std::uint32_t>(p);
  b.y0 = get<std::uint32_t>(p);
  b.width = get<std::uint32_t>(p);
  b.height = get<std::uint32_t>(p);
  const auto encoding = get<std::uint32_t>(p);
  const auto ranks = get<std::uint32_t>(p);
  out.bytes = get<std::uint64_t>(p);
  if (encoding > 1) return "tree part has unknown pixel encoding " + std::to_string(encoding);
  const std::size_t per_value = encoding == 1 ? 2 : 4;
  const std::size_t values = b.empty() ? 0 : 4 * static_cast<std::size_t>(b.area());
  const std::size_t expect = kFixed + std::size_t{4} * ranks + values * per_value;
  if (size != expect)
    return "tree part is " + std::to_string(size) + " bytes, its header says " + std::to_string(expect);
  out.sim_ranks.resize(ranks);
  for (std::uint32_t i = 0; i < ranks; ++i) out.sim_ranks[i] = get<std::uint32_t>(p);
  if (b.empty()) return {};
  out.tile = transparent_tile(b);
  if (encoding == 1) {
    for (std::size_t i = 0; i < values; ++i) out.tile.rgba[i] = proto::half_to_float(get<std::uint16_t>(p));
  } else {
    std::memcpy(out.tile.rgba.data(), p, values * sizeof(float));
  }
  return {};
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
      const std::vector<std::uint8_t> bytes = recv_bytes(rank + stride, tag, comm);
      result.stats.bytes_received += bytes.size();
      TreePart theirs;
      if (std::string e = unpack_part(bytes.data(), bytes.size(), theirs); !e.empty()) {
        // Keep going so the tree's message pattern stays intact; the frame reports the fault.
        if (result.error.empty()) result.error = "from compositor rank " + std::to_string(rank + stride) + ": " + e;
        continue;
      }
      mine = combine(std::move(mine), std::move(theirs));
    } else {
      const std::vector<std::uint8_t> bytes = pack_part(mine, encoding);
      result.stats.bytes_sent += bytes.size();
      send_bytes(bytes, rank - stride, tag, comm);
      return result;
    }
  }
  result.part = std::move(mine);
  return result;
}

}  // namespace helio
