// The benchmark behind `sphconv bench`: full steps of the scheme (the pair
// loop of (35) with both incremental coefficients, the CFL sums, the update,
// and for moving particles the motion, the re-sort and the neighbour search)
// on periodic lattices, against a plain cell-list loop doing the same work,
// one JSON object per configuration (docs/performance.md).
#pragma once

#include <string>

namespace sphconv {

struct BenchConfig {
  int dimension = 2;
  long particles = 160000;     // N (rounded to a lattice)
  double eps_over_h = 3.5;
  std::string flux = "burgers";
  std::string numerical_flux = "godunov";
  std::string data = "random";  // random (u uniform in [0, 1]) | smooth (a sine wave)
  bool moving = false;          // advect the particles: pairs rebuilt every step
  bool shuffled = false;        // hand the particles over in random order
  std::string pairs = "stored"; // stored | on-the-fly | lattice
  int threads = 1;
  int repeats = 7;              // steps timed; the median is reported
  bool plain = true;            // also time the plain loop
  // Static particles only: also time the same steps with the geometry rebuilt
  // every step (SolverConfig::rebuild_every_step), and report the ratio.
  bool compare_rebuild = false;
  // With threads > 1: also time the same steps on one thread, a second solver
  // from the same particles stepped in turn with the first (one step each,
  // alternately first), so that both see the same minute of a shared
  // machine (a one-thread step after a 30 ms pause, so that the pool's
  // workers have stopped spinning); report the speed-up and whether the two
  // give the same bits.
  bool compare_threads = false;
};

// One JSON object (a single line): N, mean neighbours, median seconds per
// step (wall and CPU of all threads), unordered pairs per second, bytes per
// particle (resident memory of the solver), a checksum of the right-hand
// side, and the plain loop's figures and the ratio (with compare_rebuild,
// also the forced-rebuild figures and static / forced-rebuild time per step;
// with compare_threads, the one-thread figures, the speed-up and the bitwise
// check).
std::string run_pair_loop_benchmark(const BenchConfig& config);

}  // namespace sphconv
