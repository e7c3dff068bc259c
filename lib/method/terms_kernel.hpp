// The flux kernel of F(u, x, t) = Σ_j V_j(x, t) f_j(u) with two or more terms
// (lib/method/term_sum_flux.hpp): the pair terms and one-sided terms carry J
// directions s_j = V_j·n each (PairTerms::s and OneSidedTerms::s with stride J,
// filled by the solver from SolverConfig::terms).  Stored pairs only; no
// finite volumes.
#pragma once

#include <memory>
#include <vector>

#include "lib/method/flux_kernel.hpp"

namespace sphconv {

std::unique_ptr<FluxKernel> make_terms_kernel(const std::vector<TermFluxChoice>& terms, NumericalFluxKind kind);

}  // namespace sphconv
