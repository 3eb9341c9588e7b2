// Moments from species fluids against textbook values: dust of density n moving at v has
// energy density m n Gamma, momentum density m n Gamma v and stress m n Gamma v v; a gas at
// rest has energy density m n (1 + theta / (Gamma_ad - 1)) and pressure m n theta.
#include "examples/fluid_moments.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace helio::demo {
namespace {

// Uniform species fluids on a few cells.
class Uniform final : public BlockFields {
 public:
  struct Species {
    double n;
    std::array<double, 3> v;
    double theta;
  };
  Uniform(std::vector<Species> s, double alpha = 1.0)
      : BlockFields(make_cells(), 0.0), s_(std::move(s)), alpha_(cells().size(), alpha) {}

  const Array& density(int s) override {
    return kept(key("n", s), 1, [&](std::vector<Array>& out) { out[0].assign(cells().size(), s_[idx(s)].n); })[0];
  }
  const Array& velocity(int s, int c) override {
    return kept(key("v", s), 3, [&](std::vector<Array>& out) {
      for (int a = 0; a < 3; ++a) out[static_cast<std::size_t>(a)].assign(cells().size(), s_[idx(s)].v[static_cast<std::size_t>(a)]);
    })[static_cast<std::size_t>(c - 1)];
  }
  double temperature(int s) const override { return s_[idx(s)].theta; }
  const Array* field(VectorField, int) override { return nullptr; }
  const Array* lapse() override { return &alpha_; }

 private:
  static std::size_t idx(int s) { return static_cast<std::size_t>(s); }
  static Cells make_cells() {
    Cells c;
    c.x = {std::vector<double>{0.0, 1.0, 2.0}, std::vector<double>{0.0}, std::vector<double>{0.0}};
    return c;
  }
  std::vector<Species> s_;
  Array alpha_;
};

FieldRequest request(Quantity q, std::array<int, 2> index = {-1, -1}, std::vector<int> species = {}) {
  FieldRequest r;
  r.quantity = q;
  r.index = index;
  r.species = std::move(species);
  return r;
}

double moment(Uniform& f, const std::vector<SpeciesParams>& sp, const FieldRequest& r, Engine e = Engine::srpic) {
  Array out;
  EXPECT_TRUE(fluid_moment(r, f, sp, e, out)) << to_string(r);
  EXPECT_EQ(out.size(), 3u);
  return out.empty() ? NAN : out[1];
}

// Species 1: electrons, n = 2 at v = 0.6 along x (Gamma = 1.25), cold. Species 2: mass 2,
// charge +1, n = 1 at v = 0.8 along y, cold. Species 3: massless, n = 5.
const std::vector<SpeciesParams> kSpecies = {{1.0, -1.0}, {2.0, 1.0}, {0.0, 0.0}};
Uniform mixture() { return Uniform({{2.0, {0.6, 0.0, 0.0}, 0.0}, {1.0, {0.0, 0.8, 0.0}, 0.0}, {5.0, {0.0, 0.0, 0.0}, 0.0}}); }

TEST(FluidMoments, CountsMassAndCharge) {
  Uniform f = mixture();
  EXPECT_DOUBLE_EQ(moment(f, kSpecies, request(Quantity::N)), 3.0);  // massive species only
  EXPECT_DOUBLE_EQ(moment(f, kSpecies, request(Quantity::N, {-1, -1}, {3})), 5.0);
  EXPECT_DOUBLE_EQ(moment(f, kSpecies, request(Quantity::N, {-1, -1}, {1, 3})), 7.0);
  EXPECT_DOUBLE_EQ(moment(f, kSpecies, request(Quantity::Nppc)), 3.0 * kParticlesPerCell);
  EXPECT_DOUBLE_EQ(moment(f, kSpecies, request(Quantity::Rho)), 2.0 + 2.0);
  EXPECT_DOUBLE_EQ(moment(f, kSpecies, request(Quantity::Rho, {-1, -1}, {2})), 2.0);
  EXPECT_DOUBLE_EQ(moment(f, kSpecies, request(Quantity::Charge)), -2.0 + 1.0);
}

TEST(FluidMoments, VelocityIsRhoWeighted) {
  Uniform f = mixture();
  EXPECT_DOUBLE_EQ(moment(f, kSpecies, request(Quantity::V, {1, -1})), (2.0 * 0.6) / 4.0);
  EXPECT_DOUBLE_EQ(moment(f, kSpecies, request(Quantity::V, {2, -1})), (2.0 * 0.8) / 4.0);
  EXPECT_DOUBLE_EQ(moment(f, kSpecies, request(Quantity::V, {1, -1}, {1})), 0.6);
  Array out;
  EXPECT_FALSE(fluid_moment(request(Quantity::V, {0, -1}), f, kSpecies, Engine::srpic, out));  // Vt is grpic only
}

TEST(FluidMoments, GrpicVelocityIsTheFourVelocity) {
  Uniform f({{2.0, {0.6, 0.0, 0.0}, 0.0}}, 0.5);
  const std::vector<SpeciesParams> one = {{1.0, -1.0}};
  EXPECT_NEAR(moment(f, one, request(Quantity::V, {1, -1}), Engine::grpic), 1.25 * 0.6, 1e-12);  // Gamma v
  EXPECT_NEAR(moment(f, one, request(Quantity::V, {0, -1}), Engine::grpic), 1.25 / 0.5, 1e-12);  // Gamma / alpha
}

TEST(FluidMoments, StressOfDust) {
  Uniform f = mixture();
  // Species 1 alone: m n Gamma (1, v) (1, v).
  const auto t = [&](int a, int b) { return moment(f, kSpecies, request(Quantity::T, {a, b}, {1})); };
  EXPECT_NEAR(t(0, 0), 2.0 * 1.25, 1e-12);
  EXPECT_NEAR(t(0, 1), 2.0 * 1.25 * 0.6, 1e-12);
  EXPECT_NEAR(t(1, 0), 2.0 * 1.25 * 0.6, 1e-12);
  EXPECT_NEAR(t(1, 1), 2.0 * 1.25 * 0.36, 1e-12);
  EXPECT_NEAR(t(2, 2), 0.0, 1e-12);
  EXPECT_NEAR(t(1, 2), 0.0, 1e-12);
  // Both massive species: species 2 has Gamma = 1 / 0.6, m n = 2.
  const double g2 = 1.0 / 0.6;
  EXPECT_NEAR(moment(f, kSpecies, request(Quantity::T, {0, 0})), 2.5 + 2.0 * g2, 1e-12);
  EXPECT_NEAR(moment(f, kSpecies, request(Quantity::T, {0, 2})), 2.0 * g2 * 0.8, 1e-12);
  EXPECT_NEAR(moment(f, kSpecies, request(Quantity::T, {2, 2})), 2.0 * g2 * 0.64, 1e-12);
}

TEST(FluidMoments, StressOfAGasAtRest) {
  Uniform f({{3.0, {0.0, 0.0, 0.0}, 0.2}});
  const std::vector<SpeciesParams> one = {{2.0, 1.0}};
  const double mn = 6.0, p = mn * 0.2;
  EXPECT_NEAR(moment(f, one, request(Quantity::T, {0, 0})), mn + p / (5.0 / 3.0 - 1.0), 1e-12);
  EXPECT_NEAR(moment(f, one, request(Quantity::T, {1, 1})), p, 1e-12);
  EXPECT_NEAR(moment(f, one, request(Quantity::T, {3, 3})), p, 1e-12);
  EXPECT_NEAR(moment(f, one, request(Quantity::T, {0, 3})), 0.0, 1e-12);
}

TEST(FluidMoments, RejectsWhatIsNoMomentAndBadSpecies) {
  Uniform f = mixture();
  Array out;
  EXPECT_FALSE(fluid_moment(request(Quantity::B, {1, -1}), f, kSpecies, Engine::srpic, out));
  EXPECT_FALSE(fluid_moment(request(Quantity::Vmag), f, kSpecies, Engine::srpic, out));  // heliograph builds it
  EXPECT_FALSE(fluid_moment(request(Quantity::N, {-1, -1}, {4}), f, kSpecies, Engine::srpic, out));
  EXPECT_FALSE(fluid_moment(request(Quantity::N, {-1, -1}, {0}), f, kSpecies, Engine::srpic, out));
}

}  // namespace
}  // namespace helio::demo
