// The pair-loop benchmark behind `sphconv bench`: the hot loop of (35) —
// every pair's E-flux, the scatter of ± the mass flow, and both incremental
// coefficients — timed on periodic lattices, one JSON object per
// configuration.
#pragma once

#include <string>
#include <vector>

namespace sphconv {

struct BenchConfig {
  int dimension = 2;
  double h = 0.005;
  double eps_over_h = 3.0;
  std::string flux = "burgers";
  std::string numerical_flux = "godunov";
  double min_seconds = 0.5;  // repeat the loop for at least this much CPU time
};

// One JSON object (a single line) with N, pairs, repetitions and the
// measured pair interactions per second of CPU time (one thread).
std::string run_pair_loop_benchmark(const BenchConfig& config);

}  // namespace sphconv
