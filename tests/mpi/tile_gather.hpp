#pragma once
// Test-only: gathers every rank's tiles on rank 0 over MPI, standing in for the ZeroMQ path
// so the MPI render tests check the renderers and the halo exchange on their own.
#include <mpi.h>

#include <cstring>
#include <vector>

#include "proto/tile.hpp"

namespace helio::test {

inline std::vector<proto::Tile> gather_tiles(const std::vector<proto::Tile>& mine, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  // Header as 8 uint64 + pixel bytes, one message per tile, counted first.
  std::vector<std::uint8_t> buf;
  for (const proto::Tile& t : mine) {
    const std::uint64_t h[8] = {t.order_position, t.canvas_width, t.canvas_height, t.box.x0, t.box.y0,
                                t.box.width, t.box.height, static_cast<std::uint64_t>(t.encoding)};
    const std::uint64_t n = t.pixels.size();
    const auto* hp = reinterpret_cast<const std::uint8_t*>(h);
    buf.insert(buf.end(), hp, hp + sizeof h);
    buf.insert(buf.end(), reinterpret_cast<const std::uint8_t*>(&n), reinterpret_cast<const std::uint8_t*>(&n) + 8);
    buf.insert(buf.end(), t.pixels.begin(), t.pixels.end());
  }
  int bytes = static_cast<int>(buf.size());
  std::vector<int> sizes(size), displs(size);
  MPI_Gather(&bytes, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, comm);
  int total = 0;
  for (int r = 0; r < size; ++r) {
    displs[r] = total;
    total += sizes[r];
  }
  std::vector<std::uint8_t> all(rank == 0 ? total : 0);
  MPI_Gatherv(buf.data(), bytes, MPI_BYTE, all.data(), sizes.data(), displs.data(), MPI_BYTE, 0, comm);
  std::vector<proto::Tile> out;
  for (std::size_t at = 0; at < all.size();) {
    std::uint64_t h[8], n = 0;
    std::memcpy(h, all.data() + at, sizeof h);
    std::memcpy(&n, all.data() + at + sizeof h, 8);
    at += sizeof h + 8;
    proto::Tile t;
    t.order_position = static_cast<std::uint32_t>(h[0]);
    t.canvas_width = static_cast<std::uint32_t>(h[1]);
    t.canvas_height = static_cast<std::uint32_t>(h[2]);
    t.box = {static_cast<std::uint32_t>(h[3]), static_cast<std::uint32_t>(h[4]), static_cast<std::uint32_t>(h[5]),
             static_cast<std::uint32_t>(h[6])};
    t.encoding = static_cast<proto::PixelEncoding>(h[7]);
    t.pixels.assign(all.begin() + static_cast<std::ptrdiff_t>(at), all.begin() + static_cast<std::ptrdiff_t>(at + n));
    at += n;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace helio::test
