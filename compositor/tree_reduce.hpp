#pragma once
// The ordered binary tree over MPI that brings one frame from the K compositor ranks to the
// root. Rank c holds the partial composite of its run of the visibility order; runs follow
// rank order front to back, so in round k (stride s = 2^k) rank c with c % 2s == 0 puts its
// part over the part of rank c + s, which sends and is done. After ceil(log2 K) rounds rank 0
// holds the frame. Besides pixels, each part carries which simulation ranks' tiles it holds
// and how many wire bytes they were, so the root can name the missing ranks.
//
// Called by every rank of `comm` for the same frame in the same order (the daemon's root
// decides which frame and tells the others), on the rank's MPI thread.
#include <cstdint>
#include <mpi.h>
#include <string>
#include <vector>

#include "compositor/float_tile.hpp"

namespace helio {

struct TreePart {
  FloatTile tile;                        // premultiplied partial composite
  std::vector<std::uint32_t> sim_ranks;  // ascending
  std::uint64_t bytes = 0;               // wire bytes of the tiles folded in
};

// How pixels travel between compositor ranks: float32 keeps the composite exact; half
// (binary16) halves the bytes at a relative error of 2^-11, far below one 8-bit step.
enum class TreeEncoding : std::uint8_t { float32 = 0, half = 1 };
const char* to_string(TreeEncoding e);

// A part travels as a small header message (box, encoding, simulation ranks, bytes) and then
// its pixels, sent straight from the tile's buffer (float32) or from a binary16 copy (half),
// and received straight into the new tile: a frame costs no serialization copy.
struct PartHeader {
  proto::PixelBox box;  // empty: no pixels follow
  TreeEncoding encoding = TreeEncoding::float32;
  std::vector<std::uint32_t> sim_ranks;
  std::uint64_t bytes = 0;
};
// Header bytes (rank-local byte order: all ranks of one job share it).
std::vector<std::uint8_t> pack_header(const TreePart& part, TreeEncoding encoding);
// Returns "" or why the bytes are not a header.
std::string unpack_header(const std::uint8_t* data, std::size_t size, PartHeader& out);
// Bytes of the pixel message that follows a header.
std::uint64_t payload_bytes(const PartHeader& header);

// "front over back", with the bookkeeping merged.
TreePart combine(TreePart front, TreePart back);

struct TreeStats {
  std::uint64_t bytes_sent = 0;      // by this rank
  std::uint64_t bytes_received = 0;  // by this rank
};

// Returns the whole frame on rank 0; other ranks get an empty part. `tag` separates this
// traffic from the daemon's other messages on `comm`. On a malformed peer message (which
// only a bug can produce) the root's result carries `error`.
struct TreeResult {
  TreePart part;
  TreeStats stats;
  std::string error;
};
TreeResult tree_reduce(TreePart mine, MPI_Comm comm, int tag, TreeEncoding encoding);

}  // namespace helio
