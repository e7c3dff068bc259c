// What a run will cost, estimated from the scene alone before anything is
// built, so that a scene that would run for hours (t_end = 1e308, τ = 5e-324,
// a velocity of 1e200, a disc of radius 1e6, data with 1e9 jumps) is refused
// in milliseconds with a message instead of hanging (docs/cli.md, "Limits").
//
// The estimate is an order of magnitude, not a prediction:
//   N          particles: the lattice cells inside Ω (|Ω| / h^d)
//   neighbours ω_d (ε/h)^d, the lattice cells in the support
//   τ          the fixed τ, or cfl / ((2/ε) ∫|∇ζ| · sup|V| · sup|f'|) with
//              sup|V| and the data range sampled on a grid: the CFL bound of
//              (46) with Σ_l Γ_kl replaced by its integral
//   steps      t_end / τ
//   quadrature the cells' pieces between the data's breaks (counted along one
//              line per axis), 4·21^d Gauss–Kronrod points a piece, each
//              point costing one evaluation (m edge tests in a cell cut by an
//              m-gon), for the initial values and again for the error norms
//   work       N × neighbours × steps + the quadrature + the polygon clipping
#pragma once

#include <string>

#include "lib/method/pair_storage.hpp"
#include "lib/harness/scene.hpp"

namespace sphconv {

struct WorkEstimate {
  double particles = 0.0;
  double neighbours = 0.0;  // mean, per particle
  double pairs = 0.0;       // stored pairs, N × neighbours / 2
  double tau = 0.0;
  double max_speed = 0.0, max_df = 0.0;  // sup|V| and sup|f'| over the sampled data (CFL steps)
  double steps = 0.0;
  double pair_work = 0.0;        // N × neighbours × steps
  double quadrature_work = 0.0;  // evaluations × their cost
  double setup_work = 0.0;       // building the particle set (polygon clipping)
  double work() const { return pair_work + quadrature_work + setup_work; }
};

WorkEstimate estimate_work(const Scene& scene);
// Only its sizes (particles, neighbours, pairs), which need no field: what
// the choice of pair storage and of threads look at.
WorkEstimate estimate_size(const Scene& scene);

// How the scene's run will hold its pairs ([discretization] pairs, [limits]
// max_pair_memory, lib/method/pair_storage.hpp), from the estimate.
PairStorage pair_storage_of(const Scene& scene, const WorkEstimate& estimate);

// The threads of a run's pair loops when the user gave none: `available`,
// unless the scene has fewer than kPairsForThreads pairs, then one.  A
// small run's step is tens of microseconds, less than the fork and join of
// a parallel region; on a busy machine the waiting thread spins at the
// barrier and a 4 s sweep of 1D points took 4 minutes.  The results are
// the same bits for any number of threads (tests/lib/pair_storage_test.cpp).
inline constexpr double kPairsForThreads = 5e4;
int default_threads(const Scene& scene, int available);

// Throws SceneError, naming the key that drives it and how to raise the
// limit, if the estimate exceeds scene.limits.
void check_work(const Scene& scene);

}  // namespace sphconv
