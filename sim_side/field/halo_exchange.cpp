#include "sim_side/field/halo_exchange.hpp"

#include "sim_side/field/timed_source.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace helio {
namespace {

std::array<std::int64_t, 3> clamp_cell(std::array<std::int64_t, 3> c, const CellBox& g) {
  for (int a = 0; a < 3; ++a) c[a] = std::clamp(c[a], g.lo[a], g.lo[a] + g.n[a] - 1);
  return c;
}

CellBox grow(const CellBox& b, int dim) {
  CellBox r = b;
  for (int a = 0; a < dim; ++a) {
    r.lo[a] -= 1;
    r.n[a] += 2;
  }
  return r;
}

// Ghost cells of `blk` whose clamped cell lies in `region` (the region widened to the grown
// box wherever it touches the global boundary: clamping maps those ghosts onto it), as runs
// along x: f(j, k, i0, i1) for the cells (i0 .. i1-1, j, k).
template <class F>
void for_each_ghost_run(const ScalarBlock& blk, const CellBox& region, const CellBox& global, F&& f) {
  const CellBox g = grow(blk.box, blk.dim);
  CellBox pre = region;
  for (int a = 0; a < 3; ++a) {
    std::int64_t lo = region.lo[a], hi = region.lo[a] + region.n[a];
    if (lo == global.lo[a]) lo = std::min(lo, g.lo[a]);
    if (hi == global.lo[a] + global.n[a]) hi = std::max(hi, g.lo[a] + g.n[a]);
    pre.lo[a] = lo;
    pre.n[a] = hi - lo;
  }
  // Only the ghosts: a row of the box's own cells is crossed by its two end cells alone (a
  // block's region covers its whole grown box, so visiting every cell cost a pass over it).
  const CellBox r = intersect(pre, g);
  const CellBox& b = blk.box;
  for (std::int64_t k = r.lo[2]; k < r.lo[2] + r.n[2]; ++k)
    for (std::int64_t j = r.lo[1]; j < r.lo[1] + r.n[1]; ++j) {
      const bool inside = j >= b.lo[1] && j < b.lo[1] + b.n[1] && k >= b.lo[2] && k < b.lo[2] + b.n[2];
      const std::int64_t i0 = r.lo[0], i1 = r.lo[0] + r.n[0];
      if (!inside) {
        if (i0 < i1) f(j, k, i0, i1);
        continue;
      }
      if (i0 < std::min(i1, b.lo[0])) f(j, k, i0, std::min(i1, b.lo[0]));
      if (std::max(i0, b.lo[0] + b.n[0]) < i1) f(j, k, std::max(i0, b.lo[0] + b.n[0]), i1);
    }
}

std::vector<ScalarBlock*> pointers(std::vector<ScalarBlock>& blocks) {
  std::vector<ScalarBlock*> out;
  for (ScalarBlock& b : blocks) out.push_back(&b);
  return out;
}

std::map<int, int> local_positions(const std::vector<int>& mine) {  // global block index -> position
  std::map<int, int> local_of;
  for (std::size_t i = 0; i < mine.size(); ++i) local_of[mine[i]] = static_cast<int>(i);
  return local_of;
}

}  // namespace

HaloExchange::HaloExchange(std::vector<CellBox> local, const CellBox& global, int dim, MPI_Comm comm)
    : global_(global), dim_(dim), comm_(comm) {
  int nranks = 1;
  if (comm_ != MPI_COMM_NULL) {
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &nranks);
  }
  // Every rank learns every box: counts first, then the boxes as 6 int64 each.
  std::vector<int> counts(nranks, static_cast<int>(local.size()));
  std::vector<std::int64_t> mine_flat;
  for (const CellBox& b : local) {
    mine_flat.insert(mine_flat.end(), b.lo.begin(), b.lo.end());
    mine_flat.insert(mine_flat.end(), b.n.begin(), b.n.end());
  }
  std::vector<std::int64_t> flat = mine_flat;
  if (comm_ != MPI_COMM_NULL) {
    int my = static_cast<int>(local.size());
    MPI_Allgather(&my, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
    std::vector<int> sizes(nranks), displs(nranks);
    int total = 0;
    for (int r = 0; r < nranks; ++r) {
      sizes[r] = counts[r] * 6;
      displs[r] = total;
      total += sizes[r];
    }
    flat.resize(total);
    MPI_Allgatherv(mine_flat.data(), static_cast<int>(mine_flat.size()), MPI_INT64_T, flat.data(), sizes.data(),
                   displs.data(), MPI_INT64_T, comm_);
  }
  for (int r = 0, at = 0; r < nranks; ++r) {
    for (int i = 0; i < counts[r]; ++i, at += 6) {
      CellBox b;
      std::copy_n(flat.begin() + at, 3, b.lo.begin());
      std::copy_n(flat.begin() + at + 3, 3, b.n.begin());
      if (r == rank_) mine_.push_back(static_cast<int>(all_.size()));
      all_.push_back(b);
      owner_.push_back(r);
    }
  }
  // Every (destination block, source block) pair whose cells some ghost reads. All ranks
  // build the same list in the same order, so messages need no extra headers.
  for (int d = 0; d < static_cast<int>(all_.size()); ++d) {
    const CellBox need = intersect(grow(all_[d], dim_), global_);
    for (int s = 0; s < static_cast<int>(all_.size()); ++s) {
      const CellBox region = intersect(need, all_[s]);
      if (region.cells() == 0) continue;
      copies_.push_back({d, s, region});
    }
  }
  // Keep only the pairs this rank takes part in.
  std::erase_if(copies_, [&](const Copy& c) { return owner_[c.dst_block] != rank_ && owner_[c.src_block] != rank_; });
}

template <class F>
void HaloExchange::waited(F&& wait) const {
  const double c0 = thread_cpu_ms();
  wait();
  wait_cpu_ms_ += thread_cpu_ms() - c0;
}

bool HaloExchange::all(bool mine) const {
  if (comm_ == MPI_COMM_NULL) return mine;
  int in = mine ? 1 : 0, out = 0;
  waited([&] { MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LAND, comm_); });
  return out != 0;
}

std::uint32_t HaloExchange::any_bits(std::uint32_t mine) const {
  if (comm_ == MPI_COMM_NULL) return mine;
  std::uint32_t out = 0;
  waited([&] { MPI_Allreduce(&mine, &out, 1, MPI_UINT32_T, MPI_BOR, comm_); });
  return out;
}

void HaloExchange::min_in_place(std::span<double> values) const {
  if (comm_ == MPI_COMM_NULL || values.empty()) return;
  waited([&] {
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_MIN, comm_);
  });
}

void HaloExchange::sum_in_place(std::span<std::uint64_t> values) const {
  if (comm_ == MPI_COMM_NULL || values.empty()) return;
  waited([&] {
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_UINT64_T, MPI_SUM, comm_);
  });
}

void HaloExchange::fill(std::vector<ScalarBlock>& blocks) const { apply(blocks, exchange(blocks)); }

void HaloExchange::fill(const std::vector<ScalarBlock*>& blocks) const { apply(blocks, exchange(blocks)); }

HaloExchange::Received HaloExchange::exchange(std::vector<ScalarBlock>& blocks) const {
  return exchange(pointers(blocks));
}

void HaloExchange::apply(std::vector<ScalarBlock>& blocks, const Received& received) const {
  apply(pointers(blocks), received);
}

HaloExchange::Received HaloExchange::exchange(const std::vector<ScalarBlock*>& blocks) const {
  if (blocks.size() != mine_.size()) throw std::invalid_argument("HaloExchange::exchange: block count differs");
  const std::map<int, int> local_of = local_positions(mine_);
  // Pack what other ranks need from us, one buffer per peer, in copies_ order, row by row.
  std::map<int, std::vector<float>> send;
  Received recv;
  for (const Copy& c : copies_) {
    const int dst_owner = owner_[c.dst_block], src_owner = owner_[c.src_block];
    if (src_owner == rank_ && dst_owner != rank_) {
      const ScalarBlock& src = *blocks[local_of.at(c.src_block)];
      auto& buf = send[dst_owner];
      const CellBox& reg = c.region;
      std::size_t at = buf.size();
      buf.resize(at + static_cast<std::size_t>(reg.cells()));
      for (std::int64_t k = reg.lo[2]; k < reg.lo[2] + reg.n[2]; ++k)
        for (std::int64_t j = reg.lo[1]; j < reg.lo[1] + reg.n[1]; ++j, at += static_cast<std::size_t>(reg.n[0])) {
          const float* row = src.data.data() + src.index({reg.lo[0], j, k});
          std::copy(row, row + reg.n[0], buf.begin() + static_cast<std::ptrdiff_t>(at));
        }
    } else if (dst_owner == rank_ && src_owner != rank_) {
      auto& buf = recv.from[src_owner];
      buf.resize(buf.size() + static_cast<std::size_t>(c.region.cells()));
    }
  }
  std::vector<MPI_Request> reqs;
  constexpr int kTag = 7301;
  for (auto& [peer, buf] : recv.from) {
    reqs.emplace_back();
    MPI_Irecv(buf.data(), static_cast<int>(buf.size()), MPI_FLOAT, peer, kTag, comm_, &reqs.back());
  }
  for (auto& [peer, buf] : send) {
    reqs.emplace_back();
    MPI_Isend(buf.data(), static_cast<int>(buf.size()), MPI_FLOAT, peer, kTag, comm_, &reqs.back());
  }
  if (!reqs.empty()) waited([&] { MPI_Waitall(static_cast<int>(reqs.size()), reqs.data(), MPI_STATUSES_IGNORE); });
  return recv;
}

void HaloExchange::apply(const std::vector<ScalarBlock*>& blocks, const Received& received) const {
  if (blocks.size() != mine_.size()) throw std::invalid_argument("HaloExchange::apply: block count differs");
  const std::map<int, int> local_of = local_positions(mine_);
  // Each ghost cell takes the value of its clamped cell, from whichever region holds it.
  std::map<int, std::size_t> recv_at;
  for (const Copy& c : copies_) {
    if (owner_[c.dst_block] != rank_) continue;
    ScalarBlock& dst = *blocks[local_of.at(c.dst_block)];
    const bool remote = owner_[c.src_block] != rank_;
    const float* remote_vals = nullptr;
    if (remote) {
      const std::vector<float>& from = received.from.at(owner_[c.src_block]);
      std::size_t& at = recv_at[owner_[c.src_block]];
      if (at + static_cast<std::size_t>(c.region.cells()) > from.size())
        throw std::invalid_argument("HaloExchange::apply: fewer values received than the ghosts read");
      remote_vals = from.data() + at;
      at += static_cast<std::size_t>(c.region.cells());
    }
    const ScalarBlock* src = remote ? nullptr : blocks[local_of.at(c.src_block)];
    // Run by run: the clamped source row is found once, then each cell clamps only x.
    const std::int64_t x_lo = global_.lo[0], x_hi = global_.lo[0] + global_.n[0] - 1;
    const CellBox& reg = c.region;
    for_each_ghost_run(dst, reg, global_, [&](std::int64_t j, std::int64_t k, std::int64_t i0, std::int64_t i1) {
      const auto s = clamp_cell({reg.lo[0], j, k}, global_);  // the row; its x is the region's first
      float* out = &dst.at({i0, j, k});
      const float* row = remote ? remote_vals + reg.n[0] * ((s[1] - reg.lo[1]) + reg.n[1] * (s[2] - reg.lo[2]))
                                : src->data.data() + src->index(s);
      for (std::int64_t i = i0; i < i1; ++i) out[i - i0] = row[std::clamp(i, x_lo, x_hi) - reg.lo[0]];
    });
  }
}

}  // namespace helio
