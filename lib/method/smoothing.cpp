#include "lib/method/smoothing.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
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

namespace {

// The neighbours rule: ε_k midway between the N-th and (N+1)-th nearest
// distances, b ε_0 where fewer than N + 1 neighbours lie within b ε_0.
//
// Why in rounds of growing radius: one search within b ε_0 for every
// particle (the rule's definition) costs the pairs within b ε_0, and where
// particles crowd (compression: spacing h/10, b = 10) that is ~100 times the
// pairs the rule needs.  Round j searches radius r_j = 2^j · 2 ε_0/b (the
// last round b ε_0) among the particles not yet resolved and those in the
// cells next to theirs (cells of width ≥ r_j, so every neighbour within r_j
// is among them); a particle with N + 1 neighbours within r_j has its N + 1
// nearest among them.  The distances are those of find_pairs at any radius
// (x_l − x_k, plus the period across a periodic side), so ε_k is bitwise the
// one search within b ε_0 gives (tests/lib/variable_smoothing_test.cpp
// compares it with an O(N²) loop).
template <int dim>
std::size_t neighbours_rule(const PeriodicBox<dim>& box, const std::vector<Vec<dim>>& x, std::size_t N,
                            double lo, double hi, std::vector<double>& eps) {
  const std::size_t n = x.size();
  std::vector<std::uint32_t> open(n);  // the particles not yet resolved
  for (std::size_t k = 0; k < n; ++k) open[k] = static_cast<std::uint32_t>(k);
  std::vector<char> is_open(n, 1);
  std::vector<std::uint32_t> subset;
  std::vector<Vec<dim>> y;
  std::vector<std::size_t> start;
  std::vector<double> r;
  PairList<dim> pairs;
  std::size_t clamped = 0;
  for (double radius = std::min(hi, 2.0 * lo);; radius = std::min(hi, 2.0 * radius)) {
    const bool last = radius >= hi;
    // The cells of width ≥ radius along each axis, and those next to an
    // open particle's cell (periodic axes wrap).
    std::array<long, dim> cells{};
    Vec<dim> width;
    for (int i = 0; i < dim; ++i) {
      const double L = box.hi[i] - box.lo[i];
      cells[i] = std::max(1L, static_cast<long>(std::floor(L / radius)));
      width[i] = L / static_cast<double>(cells[i]);
    }
    const auto index = [&](const Vec<dim>& p) {
      std::array<long, dim> c{};
      for (int i = 0; i < dim; ++i)
        c[i] = std::clamp(static_cast<long>(std::floor((p[i] - box.lo[i]) / width[i])), 0L, cells[i] - 1);
      return c;
    };
    const auto flat = [&](const std::array<long, dim>& c) {
      std::size_t f = 0, stride = 1;
      for (int i = 0; i < dim; ++i) f += static_cast<std::size_t>(c[i]) * stride, stride *= static_cast<std::size_t>(cells[i]);
      return f;
    };
    std::size_t ncells = 1;
    for (int i = 0; i < dim; ++i) ncells *= static_cast<std::size_t>(cells[i]);
    std::vector<char> near(ncells, 0);
    for (std::uint32_t k : open) {
      const auto c = index(x[k]);
      std::array<int, dim> o{};
      o.fill(-1);
      while (true) {
        std::array<long, dim> q{};
        bool inside = true;
        for (int i = 0; i < dim; ++i) {
          q[i] = c[i] + o[i];
          if (q[i] < 0 || q[i] >= cells[i]) {
            if (box.periodic[i]) q[i] = (q[i] + cells[i]) % cells[i];
            else inside = false;
          }
        }
        if (inside) near[flat(q)] = 1;
        int i = 0;
        while (i < dim && ++o[i] == 2) o[i++] = -1;
        if (i == dim) break;
      }
    }
    subset.clear();
    y.clear();
    for (std::size_t k = 0; k < n; ++k)
      if (near[flat(index(x[k]))]) subset.push_back(static_cast<std::uint32_t>(k)), y.push_back(x[k]);
    // The distances from each open particle to the subset within radius (CSR
    // over the subset's indices).
    const CellList<dim> list(box, radius);
    list.find_pairs(y, pairs);
    const std::size_t m = subset.size();
    start.assign(m + 1, 0);
    for (std::size_t p = 0; p < pairs.size(); ++p) ++start[pairs.k[p] + 1], ++start[pairs.l[p] + 1];
    for (std::size_t a = 0; a < m; ++a) start[a + 1] += start[a];
    r.resize(start[m]);
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t p = 0; p < pairs.size(); ++p) r[fill[pairs.k[p]]++] = pairs.r[p], r[fill[pairs.l[p]]++] = pairs.r[p];
    std::vector<std::uint32_t> still;
    for (std::size_t a = 0; a < m; ++a) {
      const std::uint32_t k = subset[a];
      if (!is_open[k]) continue;
      double* b = r.data() + start[a];
      const std::size_t count = start[a + 1] - start[a];
      if (count < N + 1) {
        if (last) {  // fewer than N + 1 particles within b ε_0: ε_k is at least b ε_0
          eps[k] = hi;
          ++clamped;
        } else {
          still.push_back(k);
        }
        continue;
      }
      // r_(N+1) at b[N], r_(N) the largest of b[0..N).
      std::nth_element(b, b + N, b + count);
      const double r_next = b[N];
      const double r_nth = *std::max_element(b, b + N);
      eps[k] = 0.5 * (r_nth + r_next);
      is_open[k] = 0;
    }
    if (last || still.empty()) break;
    open.swap(still);
  }
  return clamped;
}

}  // namespace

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
    const auto N = static_cast<std::size_t>(std::max(1L, std::lround(n_sph - 1.0)));
    clamped += neighbours_rule(box, x, N, lo, hi, eps);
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
