#include "sim_side/field/field_preparation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace helio {
namespace {

// A source with analytic fields that records what it was asked for.
struct RecordingSource : FieldSource {
  std::multiset<std::string> asked;
  static float value(int which, const CellBox& b, std::int64_t i, std::int64_t j, std::int64_t k) {
    return static_cast<float>(which + 0.5 * (b.lo[0] + i) - 0.25 * (b.lo[1] + j) + 0.125 * (b.lo[2] + k));
  }
  bool moment(const FieldRequest& r, const BlockView& out) override {
    if (r.quantity == Quantity::Charge) return false;  // pretend this code has no charge moment
    asked.insert(to_string(r));
    const int which = r.quantity == Quantity::V ? r.index[0] : 0;
    fill(which, out);
    return true;
  }
  bool vector_component(VectorField f, int c, const BlockView& out) override {
    // Built char by char: GCC 12 warns falsely (-Wrestrict) on string + to_string here.
    const char name[3] = {f == VectorField::B ? 'B' : f == VectorField::E ? 'E' : 'J', static_cast<char>('0' + c), 0};
    asked.insert(name);
    fill(c, out);
    return true;
  }
  static void fill(int which, const BlockView& out) {
    for (std::int64_t k = 0; k < out.box.n[2]; ++k)
      for (std::int64_t j = 0; j < out.box.n[1]; ++j)
        for (std::int64_t i = 0; i < out.box.n[0]; ++i) out.at(i, j, k) = value(which, out.box, i, j, k);
  }
};

CellBox grid() {
  CellBox g;
  g.n = {6, 5, 4};
  return g;
}

std::vector<CellBox> halves() {
  CellBox a = grid(), b = grid();
  a.n[0] = 2;
  b.lo[0] = 2;
  b.n[0] = 4;
  return {a, b};
}

// Blocks built on spare buffers of earlier frames must be what fresh blocks are: zeroed spares
// (the contract) of other sizes give the same bits as fresh blocks, in 3D and 2D, for a plain
// quantity and a magnitude (which takes a scratch buffer from the spares too and gives it back
// zeroed).
TEST(FieldPreparation, SpareBuffersGiveTheSameBlocksAsFreshOnes) {
  for (const int dim : {3, 2}) {
    CellBox g = grid();
    std::vector<CellBox> parts = halves();
    if (dim == 2) {
      g.n[2] = 1;
      for (CellBox& b : parts) b.n[2] = 1;
    }
    HaloExchange halo(parts, g, dim, MPI_COMM_NULL);
    for (const bool magnitude : {false, true}) {
      FieldRequest r;
      r.quantity = Quantity::B;
      r.magnitude = magnitude;
      r.index = {2, -1};
      RecordingSource src;
      std::vector<ScalarBlock> fresh, reused;
      std::string err;
      ASSERT_TRUE(prepare_scalar(r, src, halo, dim, fresh, &err)) << err;
      // Zeroed spares of other sizes (the contract), one larger than a block, one smaller.
      std::vector<std::vector<float>> spare;
      for (std::size_t n : {7u, 500u, 90u}) spare.emplace_back(n, 0.0f);
      ASSERT_TRUE(prepare_scalar(r, src, halo, dim, reused, &err, &spare)) << err;
      ASSERT_EQ(fresh.size(), reused.size());
      for (std::size_t b = 0; b < fresh.size(); ++b) {
        ASSERT_EQ(fresh[b].data.size(), reused[b].data.size());
        for (std::size_t i = 0; i < fresh[b].data.size(); ++i)
          ASSERT_EQ(fresh[b].data[i], reused[b].data[i]) << "dim " << dim << " magnitude " << magnitude << " block " << b
                                                         << " cell " << i;
      }
      // Two of the three went into the blocks; a magnitude's scratch buffer came back, all
      // zeros again (the source wrote its active cells twice).
      ASSERT_EQ(spare.size(), 1u);
      for (std::size_t i = 0; i < spare[0].size(); ++i)
        ASSERT_EQ(spare[0][i], 0.0f) << "dim " << dim << " magnitude " << magnitude << " spare cell " << i;
    }
  }
}

// A source that sums into its buffer (as over species) sees zeros for every request, the
// magnitude's second and third components included, with spare buffers or without.
TEST(FieldPreparation, EveryRequestStartsOnZeros) {
  struct Adding : RecordingSource {
    bool vector_component(VectorField f, int c, const BlockView& out) override {
      for (std::int64_t k = 0; k < out.box.n[2]; ++k)
        for (std::int64_t j = 0; j < out.box.n[1]; ++j)
          for (std::int64_t i = 0; i < out.box.n[0]; ++i) out.at(i, j, k) += value(c, out.box, i, j, k);
      return f == VectorField::B;
    }
  };
  HaloExchange halo(halves(), grid(), 3, MPI_COMM_NULL);
  FieldRequest r;
  r.quantity = Quantity::B;
  r.magnitude = true;
  std::string err;
  RecordingSource assigning;
  std::vector<ScalarBlock> want;
  ASSERT_TRUE(prepare_scalar(r, assigning, halo, 3, want, &err)) << err;
  for (const bool spares : {false, true}) {
    Adding adding;
    std::vector<std::vector<float>> spare(4, std::vector<float>(200, 0.0f));
    std::vector<ScalarBlock> got;
    ASSERT_TRUE(prepare_scalar(r, adding, halo, 3, got, &err, spares ? &spare : nullptr)) << err;
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t b = 0; b < got.size(); ++b) EXPECT_EQ(got[b].data, want[b].data) << "spares " << spares;
  }
}

// A source that writes its buffer and then fails: the scene is refused, and the scratch
// buffer it wrote goes back onto the spares all zeros, so the next frame's request still
// starts on zeros.
TEST(FieldPreparation, AFailedComponentLeavesTheSparesZero) {
  for (const int failing : {2, 3}) {
    struct FailsLate : RecordingSource {
      int failing = 0;
      bool vector_component(VectorField f, int c, const BlockView& out) override {
        RecordingSource::vector_component(f, c, out);
        return c != failing;
      }
    } src;
    src.failing = failing;
    HaloExchange halo({grid()}, grid(), 3, MPI_COMM_NULL);
    FieldRequest r;
    r.quantity = Quantity::B;
    r.magnitude = true;
    std::vector<std::vector<float>> spare(2, std::vector<float>(10, 0.0f));
    std::vector<ScalarBlock> out;
    std::string err;
    EXPECT_FALSE(prepare_scalar(r, src, halo, 3, out, &err, &spare));
    EXPECT_NE(err.find("cannot provide"), std::string::npos) << err;
    ASSERT_EQ(spare.size(), 1u) << "component " << failing;
    for (std::size_t i = 0; i < spare[0].size(); ++i) ASSERT_EQ(spare[0][i], 0.0f) << "component " << failing << " cell " << i;
  }
}

TEST(FieldPreparation, MagnitudeAsksForThreeComponentsAndFillsGhosts) {
  RecordingSource src;
  HaloExchange halo(halves(), grid(), 3, MPI_COMM_NULL);
  std::vector<ScalarBlock> out;
  std::string err;
  FieldRequest r;
  r.quantity = Quantity::B;
  r.magnitude = true;
  ASSERT_TRUE(prepare_scalar(r, src, halo, 3, out, &err)) << err;
  EXPECT_EQ(src.asked, (std::multiset<std::string>{"B1", "B1", "B2", "B2", "B3", "B3"}));
  ASSERT_EQ(out.size(), 2u);
  // A ghost cell of block 0 on the shared face holds block 1's first active cell.
  const std::array<std::int64_t, 3> c{2, 3, 1};
  const CellBox whole = grid();
  auto mag = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    double s = 0;
    for (int w = 1; w <= 3; ++w) s += std::pow(RecordingSource::value(w, whole, i, j, k), 2);
    return std::sqrt(s);
  };
  EXPECT_NEAR(out[0].at(c), mag(2, 3, 1), 1e-5);
  EXPECT_NEAR(out[1].at({1, 3, 1}), mag(1, 3, 1), 1e-5);
}

TEST(FieldPreparation, VmagComesFromTheThreeVelocityComponents) {
  RecordingSource src;
  HaloExchange halo({grid()}, grid(), 3, MPI_COMM_NULL);
  std::vector<ScalarBlock> out;
  std::string err;
  const auto req = parse_field("Vmag_2", Engine::srpic).request;
  ASSERT_TRUE(req);
  ASSERT_TRUE(prepare_scalar(*req, src, halo, 3, out, &err)) << err;
  EXPECT_EQ(src.asked, (std::multiset<std::string>{"Vx_2", "Vy_2", "Vz_2"}));
}

TEST(FieldPreparation, AComponentAsksForOneScalarOnly) {
  RecordingSource src;
  HaloExchange halo({grid()}, grid(), 3, MPI_COMM_NULL);
  std::vector<ScalarBlock> out;
  std::string err;
  const auto req = parse_field("Ez", Engine::srpic).request;
  ASSERT_TRUE(req);
  ASSERT_TRUE(prepare_scalar(*req, src, halo, 3, out, &err)) << err;
  EXPECT_EQ(src.asked, (std::multiset<std::string>{"E3"}));
  EXPECT_FLOAT_EQ(out[0].at({0, 0, 0}), RecordingSource::value(3, grid(), 0, 0, 0));
}

TEST(FieldPreparation, AMissingMomentIsReportedNotThrown) {
  RecordingSource src;
  HaloExchange halo({grid()}, grid(), 3, MPI_COMM_NULL);
  std::vector<ScalarBlock> out;
  std::string err;
  const auto req = parse_field("Charge", Engine::srpic).request;
  ASSERT_TRUE(req);
  EXPECT_FALSE(prepare_scalar(*req, src, halo, 3, out, &err));
  EXPECT_NE(err.find("Charge"), std::string::npos) << err;
}

}  // namespace
}  // namespace helio
