// The period budget (reference/period_budget.hpp): a periodic exact solution
// asked for the breaks of an interval of more than 1e6 periods refuses at
// once instead of listing them (or, past 2^52 periods, looping forever).
#include <gtest/gtest.h>

#include <stdexcept>

#include "reference/catalogue.hpp"
#include "reference/period_budget.hpp"

namespace sphconv::reference {
namespace {

TEST(PeriodBudget, APeriodicLaxOleinikSolutionRefusesTooManyPeriods) {
  Problem p;
  p.flux = {"burgers", {}};
  p.velocity = {1.0};
  p.initial = {"sine", {{"offset", 0.5}, {"amplitude", 1.0}, {"period", std::vector<double>{2.0}}}};
  p.domain = {"interval", {{"lo", std::vector<double>{-1.0}}, {"hi", std::vector<double>{1.0}}}};
  p.periodic = true;
  const auto u = make_exact<1>({"lax-oleinik", {}}, p);
  const double t = 0.6;  // after the shock forms: one shock per period
  const Point<1> x0{0.0};
  EXPECT_FALSE(u->breaks(x0, 0, -1.0, 1.0, t).empty());
  EXPECT_NO_THROW(u->breaks(x0, 0, -1e5, 1e5, t));                     // 1e5 periods: listed
  EXPECT_THROW(u->breaks(x0, 0, -1e7, 1e7, t), std::length_error);     // 1e7: refused
  EXPECT_THROW(u->breaks(x0, 0, -1e300, 1e300, t), std::length_error);  // k + 1 == k: refused, not a hang
}

TEST(PeriodBudget, ChecksTheCountAndTheCounter) {
  EXPECT_NO_THROW(check_period_budget(-5e5, 5e5, "x"));
  EXPECT_THROW(check_period_budget(0.0, 1e6 + 1.0, "x"), std::length_error);
  EXPECT_THROW(check_period_budget(0x1p53, 0x1p53 + 2.0, "x"), std::length_error);
}

}  // namespace
}  // namespace sphconv::reference
