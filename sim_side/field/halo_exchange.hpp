#pragma once
// Fills the one-cell ghost layer of every local block from the neighbouring blocks' active
// cells (over MPI for blocks of other ranks, by copy for blocks of this process), clamping at
// the global boundary. Trilinear / bilinear sampling is then continuous across block faces.
#include <mpi.h>

#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "sim_side/field/block.hpp"

namespace helio {

class HaloExchange {
 public:
  // `local`: this process's blocks (several allowed). `comm` = MPI_COMM_NULL: no MPI, the
  // local blocks are the whole decomposition. The constructor is collective over comm: it
  // gathers every rank's boxes once.
  HaloExchange(std::vector<CellBox> local, const CellBox& global, int dim, MPI_Comm comm);

  // `blocks[i]` is the scalar on local[i] with its active cells filled; fills the ghosts.
  // Collective over comm. fill() = apply(exchange()).
  void fill(const std::vector<ScalarBlock*>& blocks) const;
  void fill(std::vector<ScalarBlock>& blocks) const;  // the same, blocks held by value

  // What the other ranks sent for this rank's ghosts, one buffer per peer rank.
  struct Received {
    std::map<int, std::vector<float>> from;
  };
  // fill()'s MPI half: sends the cells other ranks' ghosts read, receives those this rank's
  // read. Collective over comm; touches no ghost.
  Received exchange(const std::vector<ScalarBlock*>& blocks) const;
  Received exchange(std::vector<ScalarBlock>& blocks) const;
  // fill()'s local half: every ghost from its clamped cell, in `blocks` or in `received`. No
  // MPI, so it may run on another thread (the renderer's background, off the time step).
  void apply(const std::vector<ScalarBlock*>& blocks, const Received& received) const;
  void apply(std::vector<ScalarBlock>& blocks, const Received& received) const;

  // True when `mine` is true on every rank (collective); lets ranks agree before a fill.
  bool all(bool mine) const;
  // The bitwise or of every rank's `mine` (collective): several yes/no facts in one reduction.
  std::uint32_t any_bits(std::uint32_t mine) const;
  // Element-wise minimum / sum over every rank, in place (collective; the same length on each).
  void min_in_place(std::span<double> values) const;
  void sum_in_place(std::span<std::uint64_t> values) const;

  // CPU time the calling thread has spent so far in this exchange's MPI waits (the
  // reductions, the halo's Waitall): Open MPI polls while it waits for the other ranks, so
  // render() reports this apart from its own work.
  double wait_cpu_ms() const { return wait_cpu_ms_; }

  const std::vector<CellBox>& boxes() const { return all_; }         // every block, rank order
  const std::vector<int>& owners() const { return owner_; }      // rank of each block
  const std::vector<int>& local_indices() const { return mine_; }  // indices into boxes()

 private:
  struct Copy {
    int dst_block;  // index into all_
    int src_block;  // index into all_
    CellBox region;     // source cells, inside all_[src_block]
  };
  std::vector<CellBox> all_;
  std::vector<int> owner_;
  std::vector<int> mine_;
  CellBox global_;
  int dim_ = 3;
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0;
  std::vector<Copy> copies_;  // every region a local block's ghosts read, in a fixed order
  mutable double wait_cpu_ms_ = 0.0;  // a tally, not state: the const calls add to it
  // Runs one MPI wait, adding the calling thread's CPU time in it to the tally.
  template <class F>
  void waited(F&& wait) const;
};

}  // namespace helio
