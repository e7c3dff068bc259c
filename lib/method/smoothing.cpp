#include "lib/method/smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "lib/method/neighbours.hpp"

namespace sphconv {

double unit_ball_volume(int dim) {
  constexpr double pi = std::numbers::pi;
  return dim == 1 ? 2.0 : dim == 2 ? pi : 4.0 * pi / 3.0;
}

Smoothing smoothing_from_name(const std::string& name) {
  if (name == "fixed") return Smoothing::fixed;
  if (name == "symmetric") return Smoothing::symmetric;
  if (name == "gather") return Smoothing::gather;
  if (name == "scatter") return Smoothing::scatter;
  throw std::invalid_argument("unknown smoothing \"" + name + "\" (fixed | symmetric | gather | scatter)");
}

std::string smoothing_name(Smoothing s) {
  switch (s) {
    case Smoothing::fixed: return "fixed";
    case Smoothing::symmetric: return "symmetric";
    case Smoothing::gather: return "gather";
    case Smoothing::scatter: return "scatter";
  }
  return "";
}

SmoothingRule smoothing_rule_from_name(const std::string& name) {
  if (name == "neighbours") return SmoothingRule::neighbours;
  if (name == "weights") return SmoothingRule::weights;
  throw std::invalid_argument("unknown smoothing_rule \"" + name + "\" (neighbours | weights)");
}

std::string smoothing_rule_name(SmoothingRule r) { return r == SmoothingRule::neighbours ? "neighbours" : "weights"; }

template <int dim>
double reference_smoothing_length(const std::vector<double>& w, double n_sph) {
  double sum = 0.0;
  for (double v : w) sum += v;
  const double mean = w.empty() ? 0.0 : sum / static_cast<double>(w.size());
  return std::pow(n_sph * mean / unit_ball_volume(dim), 1.0 / dim);
}

template <int dim>
std::size_t smoothing_lengths(SmoothingRule rule, const PeriodicBox<dim>& box, const std::vector<Vec<dim>>& x,
                              const std::vector<double>& w, double n_sph, double bound, std::vector<double>& eps) {
  const std::size_t n = w.size();
  eps.resize(n);
  if (n == 0) return 0;
  const double eps0 = reference_smoothing_length<dim>(w, n_sph);
  const double lo = eps0 / bound, hi = eps0 * bound;
  std::size_t clamped = 0;
  if (rule == SmoothingRule::weights) {
    const double omega = unit_ball_volume(dim);
    for (std::size_t k = 0; k < n; ++k) eps[k] = std::pow(n_sph * w[k] / omega, 1.0 / dim);
  } else {
    // The distances to the neighbours within b ε_0, per particle (CSR).
    const CellList<dim> cells(box, hi);
    PairList<dim> pairs;
    cells.find_pairs(x, pairs);
    std::vector<std::size_t> start(n + 1, 0);
    for (std::size_t p = 0; p < pairs.size(); ++p) ++start[pairs.k[p] + 1], ++start[pairs.l[p] + 1];
    for (std::size_t k = 0; k < n; ++k) start[k + 1] += start[k];
    std::vector<double> r(start[n]);
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t p = 0; p < pairs.size(); ++p) r[fill[pairs.k[p]]++] = pairs.r[p], r[fill[pairs.l[p]]++] = pairs.r[p];
    const auto N = static_cast<std::size_t>(std::max(1L, std::lround(n_sph - 1.0)));
    for (std::size_t k = 0; k < n; ++k) {
      double* b = r.data() + start[k];
      const std::size_t m = start[k + 1] - start[k];
      if (m < N + 1) {  // fewer than N + 1 particles within b ε_0: ε_k is at least b ε_0
        eps[k] = hi;
        ++clamped;
        continue;
      }
      // r_(N+1) at b[N], r_(N) the largest of b[0..N).
      std::nth_element(b, b + N, b + m);
      const double r_next = b[N];
      const double r_nth = *std::max_element(b, b + N);
      eps[k] = 0.5 * (r_nth + r_next);
    }
  }
  for (double& e : eps)
    if (e < lo || e > hi) e = std::clamp(e, lo, hi), ++clamped;
  return clamped;
}

template double reference_smoothing_length<1>(const std::vector<double>&, double);
template std::size_t smoothing_lengths<1>(SmoothingRule, const PeriodicBox<1>&, const std::vector<Vec<1>>&,
                                          const std::vector<double>&, double, double, std::vector<double>&);
template double reference_smoothing_length<2>(const std::vector<double>&, double);
template std::size_t smoothing_lengths<2>(SmoothingRule, const PeriodicBox<2>&, const std::vector<Vec<2>>&,
                                          const std::vector<double>&, double, double, std::vector<double>&);
template double reference_smoothing_length<3>(const std::vector<double>&, double);
template std::size_t smoothing_lengths<3>(SmoothingRule, const PeriodicBox<3>&, const std::vector<Vec<3>>&,
                                          const std::vector<double>&, double, double, std::vector<double>&);

}  // namespace sphconv
