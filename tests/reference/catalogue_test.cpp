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
    if (e.name == "piecewise-constant")
      p = {{"points", std::vector<double>{0.0}}, {"values", std::vector<double>{1.0, 0.0}}};
    if (e.name == "quadrants") p["center"] = std::vector<double>{0.5, 0.5};
    for (int dim : e.dimensions) {
      if (dim == 1) { EXPECT_NO_THROW(make_initial<1>({e.name, p})) << e.name; }
      if (dim == 2) { EXPECT_NO_THROW(make_initial<2>({e.name, p})) << e.name; }
      if (dim == 3) { EXPECT_NO_THROW(make_initial<3>({e.name, p})) << e.name; }
    }
  }
}

}  // namespace
}  // namespace sphconv::reference

namespace sphconv::reference {
namespace {

// A problem each documented exact kind accepts (the kinds' docs say which).
Problem problem_for(const std::string& kind, int dim = 1) {
  Problem p;
  const std::vector<double> lo(dim, 0.0), hi(dim, 1.0);
  p.domain = {dim == 1 ? "interval" : "box", {{"lo", lo}, {"hi", hi}}};
  p.flux = {"burgers", {}};
  p.initial = {"sine", {}};
  if (kind == "linear-advection") p.flux = {"linear", {}};
  if (kind == "riemann") p.initial = {"riemann", {{"u_left", 1.0}, {"u_right", 0.0}}};
  if (kind == "boundary-riemann") {
    p.initial = {"constant", {{"value", 0.0}}};
    p.velocity.assign(dim, 0.0);
    p.velocity[0] = 1.0;
  }
  if (kind == "burgers-linear-profile") p.initial = {"affine", {}};
  if (kind == "diagonal")
    p.initial = {"quadrants", {{"ne", 0.0}, {"nw", -0.5}, {"sw", 1.0}, {"se", 0.5},
                               {"center", std::vector<double>{0.5, 0.5}}}};
  if (kind == "diagonal-lax-oleinik") {  // the whole plane's solution: exact trace on the walls
    p.initial = {"sine-product", {{"offset", 0.5}}};
    p.boundary = {"exact-trace", {}};
  }
  if (kind == "radial-linear" || kind == "radial") {  // outflow: any domain
    p.flux = {"linear", {}};
    p.velocity_field = {kind, {{"center", std::vector<double>(dim, 0.5)}, {"scale", 1.0}}};
    if (kind == "radial") p.initial = {"gaussian", {}};
  }
  if (kind == "rotating-translation" || kind == "rotating-plane-wave") {
    const std::string f = kind == "rotating-translation" ? "linear" : "burgers";
    std::vector<double> e0(dim, 0.0), e1(dim, 0.0);
    e0[0] = 1.0, e1[1 % dim] = 1.0;
    p.terms = {{{f, {}}, {}, {"rotating", {{"omega", 0.5}, {"velocity", e0}}}},
               {{f, {}}, {}, {"rotating", {{"omega", 0.5}, {"velocity", e1}}}}};
  }
  if (kind == "sine-advection") {  // a compressive a, F = V_0 u along x_0
    p.flux = {"linear", {}};
    p.velocity.assign(dim, 0.0);
    p.velocity[0] = 1.0;
    p.advection = {"sine", {{"amplitude", 0.5}}};
    p.periodic = true;
  }
  if (kind == "rotation") {
    p.velocity.assign(dim, 0.0);
    p.advection = {"rotation", {}};
    p.initial = dim == 2 ? Spec{"slotted-disc", {}} : Spec{"gaussian", {}};
  }
  return p;
}

TEST(Catalogue, EveryDocumentedExactKindBuilds) {
  for (const auto& e : exact_catalogue()) {
    Params params;
    if (e.name == "boundary-riemann") params = {{"b_left", 1.0}};
    for (int dim : e.dimensions) {
      const Problem p = problem_for(e.name, dim);
      if (dim == 1) { EXPECT_NO_THROW(make_exact<1>({e.name, params}, p)) << e.name; }
      if (dim == 2) { EXPECT_NO_THROW(make_exact<2>({e.name, params}, p)) << e.name; }
      if (dim == 3) { EXPECT_NO_THROW(make_exact<3>({e.name, params}, p)) << e.name; }
    }
  }
}

TEST(Catalogue, ExactKindsRejectUnknownKeysAndMismatchedProblems) {
  try {
    make_exact<1>({"riemann", {{"speed", 1.0}}}, problem_for("riemann"));
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.key(), "speed");
  }
  // Lax–Oleinik needs a convex flux on the data's range: u³ on [−1, 1] is not.
  Problem p = problem_for("lax-oleinik");
  p.flux = {"cubic", {}};
  EXPECT_THROW(make_exact<1>({"lax-oleinik", {}}, p), ParameterError);
  EXPECT_THROW(make_exact<1>({"no-such", {}}, p), ParameterError);
  EXPECT_EQ(flux_catalogue().size(), 7u);  // linear, burgers, cubic, buckley-leverett, polynomial, sine, cosine
}

}  // namespace
}  // namespace sphconv::reference
