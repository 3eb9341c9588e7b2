#include "sim_side/config/field_request.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace helio {
namespace {

FieldRequest req(Quantity q, int i = -1, int j = -1, bool magnitude = false,
                 std::vector<int> species = {}) {
  FieldRequest r;
  r.quantity = q;
  r.index = {i, j};
  r.magnitude = magnitude;
  r.species = std::move(species);
  return r;
}

FieldRequest accept(const std::string& field, Engine engine = Engine::srpic) {
  const FieldParse p = parse_field(field, engine);
  EXPECT_TRUE(p.request.has_value()) << field << ": " << p.error;
  EXPECT_TRUE(p.error.empty()) << field;
  return p.request.value_or(FieldRequest{});
}

std::string reject(const std::string& field, Engine engine = Engine::srpic) {
  const FieldParse p = parse_field(field, engine);
  EXPECT_FALSE(p.request.has_value()) << field << " was accepted";
  EXPECT_FALSE(p.error.empty()) << field;
  return p.error;
}

// Component names written out per the grammar: t/0, x/1, y/2, z/3.
struct Component {
  char letter, digit;
  int index;
};
constexpr Component kComponents[] = {{'t', '0', 0}, {'x', '1', 1}, {'y', '2', 2}, {'z', '3', 3}};

TEST(FieldGrammar, ScalarMoments) {
  EXPECT_EQ(accept("N"), req(Quantity::N));
  EXPECT_EQ(accept("Nppc"), req(Quantity::Nppc));
  EXPECT_EQ(accept("Rho"), req(Quantity::Rho));
  EXPECT_EQ(accept("Charge"), req(Quantity::Charge));
}

TEST(FieldGrammar, StressEnergyAllSixteenComponentsInLettersDigitsAndMixed) {
  for (const Component& a : kComponents)
    for (const Component& b : kComponents) {
      const FieldRequest want = req(Quantity::T, a.index, b.index);
      EXPECT_EQ(accept(std::string("T") + a.letter + b.letter), want);
      EXPECT_EQ(accept(std::string("T") + a.digit + b.digit), want);
      EXPECT_EQ(accept(std::string("T") + a.digit + b.letter), want);
    }
  EXPECT_EQ(accept("Txx"), req(Quantity::T, 1, 1));
  EXPECT_EQ(accept("Ttt"), req(Quantity::T, 0, 0));
  EXPECT_EQ(accept("T0x"), req(Quantity::T, 0, 1));
}

TEST(FieldGrammar, BulkVelocityComponents) {
  EXPECT_EQ(accept("Vx"), req(Quantity::V, 1));
  EXPECT_EQ(accept("Vy"), req(Quantity::V, 2));
  EXPECT_EQ(accept("Vz"), req(Quantity::V, 3));
  EXPECT_EQ(accept("V1"), req(Quantity::V, 1));
  EXPECT_EQ(accept("V2"), req(Quantity::V, 2));
  EXPECT_EQ(accept("V3"), req(Quantity::V, 3));
  EXPECT_EQ(accept("Vmag"), req(Quantity::Vmag));
}

TEST(FieldGrammar, TimeVelocityOnlyWithGrpic) {
  EXPECT_EQ(accept("Vt", Engine::grpic), req(Quantity::V, 0));
  EXPECT_EQ(accept("V0", Engine::grpic), req(Quantity::V, 0));
  for (const char* f : {"Vt", "V0"}) {
    const std::string e = reject(f, Engine::srpic);
    EXPECT_NE(e.find(f), std::string::npos) << e;
    EXPECT_NE(e.find("grpic"), std::string::npos) << e;
  }
}

TEST(FieldGrammar, VectorMagnitudesAndComponents) {
  const std::pair<char, Quantity> vectors[] = {
      {'E', Quantity::E}, {'B', Quantity::B}, {'J', Quantity::J}};
  for (const auto& [c, q] : vectors) {
    EXPECT_EQ(accept(std::string(1, c) + "mag"), req(q, -1, -1, true));
    for (const Component& k : kComponents) {
      if (k.index == 0) continue;
      EXPECT_EQ(accept(std::string(1, c) + k.letter), req(q, k.index));
      EXPECT_EQ(accept(std::string(1, c) + k.digit), req(q, k.index));
    }
  }
}

TEST(FieldGrammar, FieldLines) {
  EXPECT_EQ(accept("fieldlines"), req(Quantity::FieldLines));
}

TEST(FieldGrammar, SpeciesSuffixes) {
  EXPECT_EQ(accept("N_1"), req(Quantity::N, -1, -1, false, {1}));
  EXPECT_EQ(accept("Rho_2"), req(Quantity::Rho, -1, -1, false, {2}));
  EXPECT_EQ(accept("Txy_1_2"), req(Quantity::T, 1, 2, false, {1, 2}));
  EXPECT_EQ(accept("V1_3"), req(Quantity::V, 1, -1, false, {3}));
  EXPECT_EQ(accept("Vmag_4"), req(Quantity::Vmag, -1, -1, false, {4}));
  EXPECT_EQ(accept("Nppc_12"), req(Quantity::Nppc, -1, -1, false, {12}));
  EXPECT_EQ(accept("Charge_1_2_3"), req(Quantity::Charge, -1, -1, false, {1, 2, 3}));
  // The order of the ids does not change the request.
  EXPECT_EQ(accept("N_2_1"), accept("N_1_2"));
}

TEST(FieldGrammar, BareVectorIsRejectedWithAHint) {
  for (const char* f : {"E", "B", "J"}) {
    const std::string e = reject(f);
    EXPECT_NE(e.find("component"), std::string::npos) << e;
    EXPECT_NE(e.find(std::string(f) + "mag"), std::string::npos) << e;
  }
  EXPECT_NE(reject("B_1").find("vector"), std::string::npos);
}

TEST(FieldGrammar, SpeciesOnlyOnMoments) {
  for (const char* f : {"Bmag_1", "Ex_1", "J3_2", "fieldlines_1"}) {
    const std::string e = reject(f);
    EXPECT_NE(e.find("species"), std::string::npos) << e;
    EXPECT_NE(e.find(std::string(f).substr(0, std::string(f).find('_'))), std::string::npos) << e;
  }
}

TEST(FieldGrammar, BadSpeciesIdsNameTheBadPart) {
  const std::pair<const char*, const char*> cases[] = {
      {"N_", "\"\""},    {"N_a", "\"a\""},  {"N_0", "\"0\""},     {"N_-1", "\"-1\""},
      {"N_1_", "\"\""},  {"N__1", "\"\""},  {"N_1x", "\"1x\""},   {"N_+2", "\"+2\""},
      {"Txy_1_b", "\"b\""}, {"N_99999999999", "\"99999999999\""}};
  for (const auto& [field, part] : cases) {
    const std::string e = reject(field);
    EXPECT_NE(e.find(part), std::string::npos) << field << ": " << e;
  }
  EXPECT_NE(reject("N_1_1").find("twice"), std::string::npos);
}

TEST(FieldGrammar, UnknownNamesAndGarbage) {
  for (const char* f : {"X", "n", "rho", "Density", "Tx", "Txyz", "Tw0", "T", "V", "Vw", "V12",
                        "Bw", "E0", "Et", "B4", "Emagnitude", "Nmag", "Fieldlines", "N N", " N",
                        "N ", "T_x", "\xf0\x9f\x99\x82", "N\n"}) {
    const std::string e = reject(f);
    const std::string base = std::string(f).substr(0, std::string(f).find('_'));
    EXPECT_NE(e.find(base), std::string::npos) << "error should name \"" << f << "\": " << e;
  }
  EXPECT_FALSE(reject("").empty());
}

TEST(FieldGrammar, MomentAndVectorClassification) {
  for (const char* f : {"N", "Nppc", "Rho", "Charge", "Txy", "Vx", "Vmag"}) {
    EXPECT_TRUE(accept(f).is_moment()) << f;
    EXPECT_FALSE(accept(f).is_vector()) << f;
  }
  for (const char* f : {"Emag", "Bx", "J3"}) {
    EXPECT_TRUE(accept(f).is_vector()) << f;
    EXPECT_FALSE(accept(f).is_moment()) << f;
  }
  EXPECT_FALSE(accept("fieldlines").is_moment());
  EXPECT_FALSE(accept("fieldlines").is_vector());
}

TEST(FieldGrammar, CanonicalText) {
  EXPECT_EQ(to_string(accept("Txy_1_2")), "Txy_1_2");
  EXPECT_EQ(to_string(accept("T0x")), "Ttx");
  EXPECT_EQ(to_string(accept("T33")), "Tzz");
  EXPECT_EQ(to_string(accept("V1_3")), "Vx_3");
  EXPECT_EQ(to_string(accept("V0", Engine::grpic)), "Vt");
  EXPECT_EQ(to_string(accept("B2")), "By");
  EXPECT_EQ(to_string(accept("Bmag")), "Bmag");
  EXPECT_EQ(to_string(accept("Vmag_2")), "Vmag_2");
  EXPECT_EQ(to_string(accept("N_2_1")), "N_1_2");
  EXPECT_EQ(to_string(accept("fieldlines")), "fieldlines");
}

TEST(FieldGrammar, CanonicalTextParsesBackToTheSameRequest) {
  for (const char* f : {"N", "Nppc_3", "Rho_1_2", "Charge", "T01", "Tzy_2", "V3", "Vt", "Vmag",
                        "Emag", "E1", "Bz", "J2", "Jmag", "fieldlines"}) {
    const FieldRequest r = accept(f, Engine::grpic);
    EXPECT_EQ(accept(to_string(r), Engine::grpic), r) << f;
  }
}

}  // namespace
}  // namespace helio
