// The critical CFL number by bisection (lib/harness/critical_cfl.hpp): the bracket
// is tight to the digits asked, its ends really pass and fail when run
// again, and on the lattice — where the paper proves the maximum principle
// for cfl ≤ 1 — the bounded critical CFL is at least 1.
#include <gtest/gtest.h>

#include "lib/harness/critical_cfl.hpp"
#include "lib/harness/run.hpp"
#include "lib/method/solver.hpp"
#include "lib/harness/sweep.hpp"
#include "tests/lib/scene_runs.hpp"

namespace sphconv {
namespace {

Scene advection(const std::string& particles) {
  return parse_scene(toml::parse(test_scenes::periodic_sine_advection(0.5, 0.5, particles)), "<critical cfl>");
}

std::string class_at(Scene s, double cfl) {
  s.discretization.cfl = cfl;
  PointOutcome o;
  try {
    o.result = run_scene(s, RunOptions{});
  } catch (const BlowUp& e) {
    o.stable = false, o.unstable_step = e.step;
  }
  return stability_class(o);
}

TEST(CriticalCfl, OnTheLatticeTheBoundedCflIsAtLeastOneAndTheBracketIsTight) {
  const Scene s = advection("lattice");
  const CriticalCflResult r = find_critical_cfl(s, 0.1, 8.0, 2);
  ASSERT_TRUE(r.bounded.pass && r.bounded.fail);
  EXPECT_GE(*r.bounded.pass, 1.0);  // (75 i) is proved for cfl ≤ 1
  EXPECT_LT(*r.bounded.pass, *r.bounded.fail);
  EXPECT_LE(*r.bounded.fail / *r.bounded.pass, 1.01 + 1e-12);
  // The bracket's ends, run again: one passes, the other fails.
  EXPECT_EQ(class_at(s, *r.bounded.pass), "bounded");
  EXPECT_NE(class_at(s, *r.bounded.fail), "bounded");
  // The stable bound is never below the bounded one.
  ASSERT_TRUE(r.stable.pass);
  EXPECT_GE(*r.stable.pass, *r.bounded.pass);
}

TEST(CriticalCfl, JitteredParticlesViolateAtTheLowEndAndBlowUpBeyondASharpCfl) {
  const Scene s = advection("jittered");
  const CriticalCflResult r = find_critical_cfl(s, 0.1, 8.0, 2);
  EXPECT_FALSE(r.bounded.pass);  // violating already at cfl 0.1: (75 i) is not proved off the lattice
  ASSERT_TRUE(r.bounded.fail);
  EXPECT_EQ(*r.bounded.fail, 0.1);
  ASSERT_TRUE(r.stable.pass && r.stable.fail);
  EXPECT_EQ(class_at(s, *r.stable.fail), "blown-up");
  EXPECT_NE(class_at(s, *r.stable.pass), "blown-up");
  EXPECT_THROW(find_critical_cfl(s, 2.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace sphconv
