// Parameter checking: every bad key is named.
#include <gtest/gtest.h>

#include "reference/catalogue.hpp"

namespace sphconv::reference {
namespace {

TEST(Catalogue, UnknownKeyIsRejectedByName) {
  try {
    make_initial<1>({"sine", {{"amplitud", 1.0}}});
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.key(), "amplitud");
  }
}

TEST(Catalogue, MissingAndMistypedKeys) {
  EXPECT_THROW(make_initial<1>({"riemann", {{"u_left", 1.0}}}), ParameterError);
  EXPECT_THROW(make_initial<1>({"constant", {{"value", std::string("x")}}}),
               ParameterError);
  EXPECT_THROW(make_initial<2>({"riemann", {{"u_left", 1.0}, {"u_right", 0.0},
                                            {"normal", std::vector<double>{1, 0, 0}}}}),
               ParameterError);
  EXPECT_THROW(make_initial<1>({"no-such-kind", {}}), ParameterError);
}

TEST(Catalogue, EveryDocumentedInitialKindBuildsWithDefaults) {
  for (const auto& e : initial_catalogue()) {
    Params p;
    for (const auto& d : e.parameters)
      if (d.default_value.empty()) p[d.name] = 0.5;
    if (e.name == "riemann") p = {{"u_left", 1.0}, {"u_right", 0.0}};
    for (int dim : e.dimensions) {
      if (dim == 1) { EXPECT_NO_THROW(make_initial<1>({e.name, p})) << e.name; }
      if (dim == 2) { EXPECT_NO_THROW(make_initial<2>({e.name, p})) << e.name; }
      if (dim == 3) { EXPECT_NO_THROW(make_initial<3>({e.name, p})) << e.name; }
    }
  }
}

}  // namespace
}  // namespace sphconv::reference
