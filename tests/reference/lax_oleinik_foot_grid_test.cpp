// The foot grid of periodic Lax–Oleinik solutions (lax_oleinik.hpp): every
// evaluation searches only the bracket that the feet of its grid cell's
// neighbours give.  It must find the foot the search of the whole range
// finds, in smooth parts, in fans, next to shocks and periods away, and the
// value there must be Burgers' (x − y*)/t.  (Exactly at a shock the two
// minima tie, and either foot is right: those points are left out.)
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "reference/flux.hpp"
#include "reference/initial_fields.hpp"
#include "reference/lax_oleinik.hpp"

namespace sphconv::reference {
namespace {

struct Data {
  const char* name;
  std::shared_ptr<const Profile> u0;
  double umin, umax;
};

// Returns how many of the points the table of the characteristic map
// answered, and how many the branch between the shocks.
std::pair<int, int> expect_whole_range_feet(const Data& d, double t) {
  const LaxOleinikProfile u(d.u0, make_flux({"burgers", {}}), d.umin, d.umax, 1.0, 0.0);
  u.prepare(t);  // the grid of t, as the cell quadrature asks for it
  const double inf = std::numeric_limits<double>::infinity();
  const auto shocks = u.breaks(0.0, 1.0, t);
  std::vector<double> xs;
  for (int i = 0; i <= 4000; ++i) xs.push_back(-2.5 + 5.0 * i / 4000);
  // Next to each shock of the first period, on both sides.
  for (double s : shocks)
    for (double dx : {-1e-9, -1e-12, 1e-12, 1e-9}) xs.push_back(s + dx);
  xs.push_back(37.25);  // periods away
  int compared = 0, on_table = 0, on_branch = 0;
  for (double x : xs) {
    const double r = x - std::floor(x);
    bool at_shock = false;
    for (double s : shocks) at_shock = at_shock || std::abs(r - s) < 1e-14;
    if (at_shock) continue;
    const double y_grid = u.foot(x, t), y_all = u.foot(x, t, -inf, inf);
    EXPECT_NEAR(y_grid, y_all, 1e-13 * (1 + std::abs(y_all))) << d.name << " x = " << x << ", t = " << t;
    const auto path = u.foot_path(x, t);
    if (path != LaxOleinikProfile::FootPath::search) {
      // The table's or the branch's root is the same root, to rounding (a
      // few ulps of y).
      EXPECT_NEAR(y_grid, y_all, 8e-16 * (1 + std::abs(y_all)))
          << d.name << " x = " << x << ", t = " << t << (path == LaxOleinikProfile::FootPath::table ? ", table" : ", branch");
      on_table += path == LaxOleinikProfile::FootPath::table;
      on_branch += path == LaxOleinikProfile::FootPath::branch;
    }
    // A foot at a jump of u0 stands δ = 1e-12 (1 + |y|) off it
    // (lax_oleinik.cpp), where (x − y)/t is off by δ/t: not compared.
    if (d.u0->breaks(y_all - 1e-10, y_all + 1e-10, 0.0).empty()) {
      EXPECT_NEAR(u.value(x, t), (x - y_all) / t, 1e-12) << d.name << " x = " << x << ", t = " << t;
    }
    ++compared;
  }
  EXPECT_GE(compared, 3990);  // all but the few points at a shock
  return {on_table, on_branch};
}

TEST(LaxOleinikFootGrid, FindsTheWholeRangesFootEverywhere) {
  const Data sine{"sine", std::make_shared<SineProfile>(1.0, 0.5), -0.5, 1.5};
  const Data square{"square",
                    std::make_shared<PeriodicProfile>(
                        std::make_shared<PiecewiseConstantProfile>(std::vector<double>{0.25, 0.75},
                                                                   std::vector<double>{0.0, 1.0, 0.0}),
                        0.0, 1.0),
                    0.0, 1.0};
  // Sine: smooth (the shock forms at t = 1/(2π)), one shock, and later;
  // square: fan and shock apart (t = 0.4), the fan caught by the shock (1.3).
  for (double t : {0.05, 0.4, 1.3}) {
    const auto [table, branch] = expect_whole_range_feet(sine, t);
    expect_whole_range_feet(square, t);
    // Before the shock every point is on the table; after it, all but those
    // whose bracket meets the shock's fold (a few grid cells of 256), which
    // are on their branch but for the points at the shock.
    EXPECT_GE(table, t < 0.1 ? 4000 : 3600) << "t = " << t;
    if (t > 0.1) {
      EXPECT_GT(branch, 20) << "t = " << t;
      EXPECT_GE(table + branch, 4000) << "t = " << t;
    }
  }
}

// Just after a shock forms, the fold of the characteristic map is narrow
// and the foot map next to it steep, so one grid cell spans a wide range of
// feet: eight samples of the cell stepped over the fold, and x within
// 1.5e-7 of the shock took the wrong root (u off by up to the jump).  The
// table now samples at the whole-range search's density at least, and
// leaves to the search the cells whose secants are nearly flat (a fold
// narrower than the samples).  (Found by an adversarial check; the shocks
// are too young for breaks() to list.)  Where the shock is younger still
// (1e-5 and 1e-6 of its age, the last two cases) the fold is narrower than
// the search's own samples and the search of the grid's bracket may take
// the other branch within 1e-8 of the shock, as it did before the table:
// there only the table and the branch are checked, and must not answer
// wrongly.
TEST(LaxOleinikFootGrid, JustAfterAShockFormsItsFoldIsSampled) {
  const auto burgers = make_flux({"burgers", {}});
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    double offset, t, x_shock;
    bool search_checked;
  };
  // sin 2πx + offset: the shock forms at t = 1/(2π) at x = 1/2 and moves
  // at the offset's speed.
  for (const Case& c : {Case{0.0, 0.15917085858620453, 0.5, true}, Case{0.5, 0.15917085858620453, 0.5795853831, true},
                        Case{0.37, 0.15916022332949084, 0.5588892826, false},
                        Case{0.5, 0.15915805829809376, 0.5795790291, false}}) {
    const LaxOleinikProfile u(std::make_shared<SineProfile>(1.0, c.offset), burgers, c.offset - 1.0, c.offset + 1.0,
                              1.0, 0.0);
    u.prepare(c.t);
    for (int i = -400; i <= 400; ++i) {
      const double x = c.x_shock + 5e-10 * i;
      const bool searched = u.foot_path(x, c.t) == LaxOleinikProfile::FootPath::search;
      if (searched && !c.search_checked) continue;
      const double y = u.foot(x, c.t), y_all = u.foot(x, c.t, -inf, inf);
      // Next to the fold φ' is small and the root ill-conditioned (the two
      // searches differ there by ~1e-13); the other branch is ~1e-3 away.
      // Either foot is right only at the shock itself, where G_x ties.
      if (std::abs(y - y_all) > 1e-9) {
        double gap = 0.0;
        u.foot(x, c.t, -inf, inf, &gap);
        EXPECT_LT(std::abs(gap), 1e-13) << "offset " << c.offset << " t " << c.t << " x = " << x << ": foot " << y
                                        << ", the whole range's " << y_all << (searched ? " (search)" : " (table or branch)");
      }
    }
  }
}

// Where the table must not answer: x whose bracket holds a shock (its
// absorbed feet, where the characteristic map folds), a fan (an increasing
// jump of u0: one foot for many x) or a break of u0.  Next to a shock (not
// at it) the branch does; at fans and breaks neither.
TEST(LaxOleinikFootGrid, TheTableStaysAwayFromShocksAndTheBranchFromFansAndBreaks) {
  const auto burgers = make_flux({"burgers", {}});
  const LaxOleinikProfile sine(std::make_shared<SineProfile>(1.0, 0.5), burgers, -0.5, 1.5, 1.0, 0.0);
  for (double t : {0.4, 1.3}) {
    sine.prepare(t);
    const auto shocks = sine.breaks(0.0, 1.0, t);
    ASSERT_EQ(shocks.size(), 1u) << "t = " << t;
    using Path = LaxOleinikProfile::FootPath;
    for (double dx : {-1e-3, -1e-9, 1e-9, 1e-3})
      for (double period : {0.0, -2.0, 3.0})
        EXPECT_EQ(sine.foot_path(shocks[0] + dx + period, t), Path::branch) << "t = " << t << " dx = " << dx;
    EXPECT_EQ(sine.foot_path(shocks[0], t), Path::search) << "t = " << t;  // at the shock
    EXPECT_EQ(sine.foot_path(shocks[0] + 0.5, t), Path::table) << "t = " << t;  // half a period away
  }
  // Square wave 0 | 1 | 0 (jumps up at 0.25, down at 0.75): at t = 0.4 the
  // fan from 0.25 covers (0.25, 0.65) and the shock from 0.75 is at 0.95.
  const LaxOleinikProfile square(
      std::make_shared<PeriodicProfile>(
          std::make_shared<PiecewiseConstantProfile>(std::vector<double>{0.25, 0.75}, std::vector<double>{0.0, 1.0, 0.0}),
          0.0, 1.0),
      burgers, 0.0, 1.0, 1.0, 0.0);
  square.prepare(0.4);
  for (double x : {0.3, 0.45, 0.6, 0.95, 0.25})
    EXPECT_EQ(square.foot_path(x, 0.4), LaxOleinikProfile::FootPath::search) << "x = " << x;
  // Not prepared: no table at that time.
  EXPECT_EQ(sine.foot_path(0.0, 0.7), LaxOleinikProfile::FootPath::search);
}

}  // namespace
}  // namespace sphconv::reference
