// The cell quadrature on the run's threads (lib/harness/cell_quadrature.hpp):
// the initial averages and every error norm bitwise the same for 1 and 2
// threads, the other thread's CPU time counted as quadrature, and a failing
// cell reported as a serial loop reports it (the lowest k).
#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

#include "lib/harness/cell_quadrature.hpp"
#include "lib/method/particles.hpp"
#include "lib/method/thread_count.hpp"
#include "reference/field.hpp"

namespace sphconv {
namespace {

// A smooth field with a jump along the circle r = 0.3 about (0.5, 0.5),
// which the engine is told of, so the cells it crosses cost more than the
// others (the threads' blocks then take unequal times).
class DiscJump final : public reference::Field<2> {
 public:
  double operator()(const reference::Point<2>& x, double t) const override {
    const double r = std::hypot(x[0] - 0.5, x[1] - 0.5);
    return std::sin(2 * std::numbers::pi * (x[0] - t)) * std::cos(std::numbers::pi * x[1]) + (r < 0.3 ? 1.0 : 0.0);
  }
  std::vector<double> breaks(const reference::Point<2>& x0, int axis, double a, double b, double) const override {
    std::vector<double> out;
    const int o = 1 - axis;
    const double d = x0[o] - 0.5, q = 0.09 - d * d;
    if (q <= 0) return out;
    for (double s : {-1.0, 1.0}) {
      const double v = 0.5 + s * std::sqrt(q);
      if (v > a && v < b) out.push_back(v);
    }
    return out;
  }
};

// Fails in two places: at once in the top rows (x_1 > 0.9, the last cells),
// and after 0.2 s in one cell of the first row (x_0 in (0.26, 0.30): cell
// 4 of the first block).  With two threads the other thread reaches the top
// rows while the first sleeps, so they fail first in time; a serial loop
// reports cell 4.  The message names the point.
class FailsTwice final : public reference::Field<2> {
 public:
  double operator()(const reference::Point<2>& x, double) const override {
    const auto fail = [&] {
      throw std::runtime_error("no value at x0 = " + std::to_string(x[0]) + ", x1 = " + std::to_string(x[1]));
    };
    if (x[1] > 0.9) fail();
    if (x[1] < 1.0 / 16 && x[0] > 0.26 && x[0] < 0.30) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      fail();
    }
    return x[0];
  }
};

ParticleSet<2> cloud() {
  PeriodicBox<2> box;
  box.periodic.fill(true);
  auto p = make_jittered_lattice(box, 1.0 / 16, 0.3, 11);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 2.0);
  for (double& u : p.u) u = U(rng);
  return p;
}

ErrorNorms norms_with(int threads, const ParticleSet<2>& p, const reference::Field<2>& exact) {
  const ScopedThreadCount thread_count(threads);
  PeriodicBox<2> box;
  box.periodic = {false, true};
  return error_norms(p, exact, 0.1, box, 0.1, {1.0, 3.0});
}

TEST(CellQuadratureThreads, NormsAndAveragesBitwiseTheSameFor1And2Threads) {
  const DiscJump u;
  const ParticleSet<2> p = cloud();
  const ErrorNorms one = norms_with(1, p, u);
  const double workers0 = quadrature_worker_seconds();
  const ErrorNorms two = norms_with(2, p, u);
  EXPECT_GT(one.l1, 0.1);
  EXPECT_EQ(one.l1, two.l1);
  EXPECT_EQ(one.l2, two.l2);
  EXPECT_EQ(one.linf, two.linf);
  EXPECT_EQ(one.l1_loc, two.l1_loc);
  EXPECT_EQ(one.l2_loc, two.l2_loc);
  ASSERT_EQ(one.lp_loc.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(one.lp_loc[i], two.lp_loc[i]) << "p_loc " << i;
  // The second thread's time went to the quadrature's own counter.
  if (omp_get_num_procs() > 1) {
    EXPECT_GT(quadrature_worker_seconds(), workers0);
  }

  ParticleSet<2> a = p, b = p;
  {
    const ScopedThreadCount one_thread(1);
    set_cell_averages(a, u, 0.0);
  }
  {
    const ScopedThreadCount two_threads(2);
    set_cell_averages(b, u, 0.0);
  }
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.size(); ++k) differ += a.u[k] != b.u[k];
  EXPECT_EQ(differ, 0u);
}

TEST(CellQuadratureThreads, AFailingCellIsReportedAsTheSerialLoopReportsIt) {
  const FailsTwice u;
  ParticleSet<2> p = cloud();
  std::string serial, parallel;
  for (int threads : {1, 2}) {
    ParticleSet<2> q = p;
    const ScopedThreadCount thread_count(threads);
    try {
      set_cell_averages(q, u, 0.0);
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      (threads == 1 ? serial : parallel) = e.what();
    }
  }
  EXPECT_NE(serial.find("x1 = 0.0"), std::string::npos) << serial;
  EXPECT_EQ(serial, parallel);
}

}  // namespace
}  // namespace sphconv
