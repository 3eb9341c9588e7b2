#include "api/c_source.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace helio::api {
namespace {

const CellBox kBox{{0, 0, 0}, {3, 2, 1}};

struct Out {
  std::vector<float> data = std::vector<float>(6, 0.0f);
  BlockView view() { return BlockView{data.data(), kBox, {1, 3, 6}}; }
};

helio_array array_of(const std::vector<double>& v) {
  return helio_array{v.data(), HELIO_FLOAT64, HELIO_ORDER_FORTRAN, {3, 2, 1}, {0, 0, 0}, {0, 0, 0}};
}

FieldRequest request(const char* field) { return *parse_field(field, Engine::srpic).request; }

std::shared_ptr<SourceLayout> layout_of(std::vector<CellBox> boxes) {
  auto l = std::make_shared<SourceLayout>();
  l->boxes = std::move(boxes);
  return l;
}

TEST(CSource, SpeciesAreSummedWhenNoArrayHoldsTheSum) {
  CSource src(layout_of({kBox}), 2, Engine::srpic);
  const std::vector<double> n1(6, 1.0), n2(6, 2.5), n12(6, 7.0);
  ASSERT_EQ(src.add_array(0, "N_1", array_of(n1)), "");
  ASSERT_EQ(src.add_array(0, "N_2", array_of(n2)), "");
  Out o;
  EXPECT_TRUE(src.moment(request("N_1_2"), o.view()));
  EXPECT_EQ(o.data, std::vector<float>(6, 3.5f));
  ASSERT_EQ(src.add_array(0, "N_1_2", array_of(n12)), "");  // the sum given: it is used
  Out p;
  EXPECT_TRUE(src.moment(request("N_1_2"), p.view()));
  EXPECT_EQ(p.data, std::vector<float>(6, 7.0f));
  Out q;  // every species: only an array without suffix answers it
  EXPECT_FALSE(src.moment(request("N"), q.view()));
  EXPECT_FALSE(src.moment(request("N_1_3"), q.view()));  // species 3 missing
  const auto problems = src.take_problems();
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0], "no array or callback provides \"N\"");
  EXPECT_TRUE(src.take_problems().empty());
}

TEST(CSource, VectorNamesTakeLettersOrDigits) {
  CSource src(layout_of({kBox}), 2, Engine::srpic);
  const std::vector<double> bx(6, 4.0), by(6, 5.0);
  ASSERT_EQ(src.add_array(0, "Bx", array_of(bx)), "");
  ASSERT_EQ(src.add_array(0, "B2", array_of(by)), "");
  Out a, b;
  EXPECT_TRUE(src.vector_component(VectorField::B, 1, a.view()));
  EXPECT_TRUE(src.vector_component(VectorField::B, 2, b.view()));
  EXPECT_EQ(a.data, std::vector<float>(6, 4.0f));
  EXPECT_EQ(b.data, std::vector<float>(6, 5.0f));
  Out c;
  EXPECT_FALSE(src.vector_component(VectorField::E, 1, c.view()));
  EXPECT_EQ(src.take_problems().at(0), "no array or callback provides \"Ex\"");
}

TEST(CSource, CallbacksAnswerWhatNoArrayHolds) {
  CSource src(layout_of({kBox, CellBox{{3, 0, 0}, {3, 2, 1}}}), 2, Engine::srpic);
  struct Seen {
    int moments = 0, vectors = 0, block = -1, quantity = -1, n_species = -1;
    std::string name;
  } seen;
  const helio_moment_fn moment = [](void* user, const helio_moment* m, const helio_view* v) -> int {
    auto* s = static_cast<Seen*>(user);
    ++s->moments;
    s->block = v->block;
    s->quantity = m->quantity;
    s->n_species = m->n_species;
    s->name = m->name;
    for (int j = 0; j < v->n[1]; ++j)
      for (int i = 0; i < v->n[0]; ++i) v->data[i * v->stride[0] + j * v->stride[1]] = static_cast<float>(v->lo[0] + i);
    return 1;
  };
  const helio_vector_fn vector = [](void* user, int, int, const helio_view*) -> int {
    ++static_cast<Seen*>(user)->vectors;
    return 0;  // cannot
  };
  src.set_callbacks(moment, vector, &seen);
  std::vector<float> data(6, 0.0f);
  const BlockView second{data.data(), CellBox{{3, 0, 0}, {3, 2, 1}}, {1, 3, 6}};
  EXPECT_TRUE(src.moment(request("Rho_2"), second));
  EXPECT_EQ(seen.block, 1);
  EXPECT_EQ(seen.quantity, HELIO_RHO);
  EXPECT_EQ(seen.n_species, 1);
  EXPECT_EQ(seen.name, "Rho_2");
  EXPECT_EQ(data, (std::vector<float>{3, 4, 5, 3, 4, 5}));
  Out o;
  EXPECT_FALSE(src.vector_component(VectorField::J, 3, o.view()));
  EXPECT_EQ(seen.vectors, 1);
  EXPECT_EQ(src.take_problems().at(0), "the vector callback did not provide \"Jz\"");
}

TEST(CSource, BadArraysAreRefusedWithTheReason) {
  CSource src(layout_of({kBox}), 2, Engine::srpic);
  const std::vector<double> v(6, 0.0);
  EXPECT_EQ(src.add_array(1, "N", array_of(v)), "block 1 is not one of the renderer's 1 block(s) (0-based)");
  EXPECT_NE(src.add_array(0, "Q", array_of(v)).find("field \"Q\""), std::string::npos);
  EXPECT_NE(src.add_array(0, "Bmag", array_of(v)).find("not a scalar a source provides"), std::string::npos);
  helio_array small = array_of(v);
  small.dims[1] = 1;
  EXPECT_EQ(src.add_array(0, "N", small),
            "field \"N\" of block 0: dims[1] = 1 is smaller than ghost[1] + the block's 2 cells = 2");
  EXPECT_EQ(src.add_array(0, "N", array_of(v)), "");
}

TEST(CSource, ArraysOfTheBlocksBeforeARelayoutAreNotRead) {
  auto layout = layout_of({kBox});
  CSource src(layout, 2, Engine::srpic);
  const std::vector<double> n(6, 1.0);
  ASSERT_EQ(src.add_array(0, "N", array_of(n)), "");
  layout->boxes = {kBox};  // the same box, but a new layout: the code said its blocks changed
  ++layout->generation;
  Out o;
  EXPECT_FALSE(src.moment(request("N"), o.view()));
  EXPECT_EQ(src.take_problems().at(0),
            "the array \"N\" of block 0 was handed over before helio_relayout: hand it over again for the new blocks");
  ASSERT_EQ(src.add_array(0, "N", array_of(n)), "");
  EXPECT_TRUE(src.moment(request("N"), o.view()));
  EXPECT_EQ(o.data, std::vector<float>(6, 1.0f));
}

}  // namespace
}  // namespace helio::api
