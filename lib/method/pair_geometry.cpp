#include "lib/method/pair_geometry.hpp"

namespace sphconv {

template <int dim>
void build_pair_geometry(const CellList<dim>& cells, const Kernel<dim>& kernel,
                         const std::vector<Vec<dim>>& x, PairGeometry<dim>& out) {
  cells.find_pairs(x, out.list);
  const std::size_t n = out.list.size();
  out.abs_a.resize(n);
  out.n.resize(n);
  out.mid.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    const double r = out.list.r[p];
    // ∇ζ^ε(x_k − x_l) = ζ'(r) (x_k − x_l)/r with ζ' ≤ 0: it points along d = x_l − x_k.
    out.abs_a[p] = kernel.gradient_norm(r);
    out.n[p] = pair_direction(out.list.d[p], r);
    out.mid[p] = cells.box().wrap(x[out.list.k[p]] + 0.5 * out.list.d[p]);
  }
}

template <int dim>
void build_pair_geometry(const CellList<dim>& cells, KernelKind kind, Smoothing smoothing,
                         const std::vector<double>& eps, const std::vector<Vec<dim>>& x, PairGeometry<dim>& out) {
  cells.find_pairs(x, out.list);
  auto& list = out.list;
  const std::size_t n = list.size();
  out.abs_a.resize(n);
  out.n.resize(n);
  out.mid.resize(n);
  const double sigma = kernel_normalisation(kind, dim);
  // Compaction in place: pair p moves to q ≤ p, slab by slab.
  std::size_t q = 0;
  for (std::size_t j = 0; j + 1 < list.slab_start.size(); ++j) {
    const std::size_t begin = list.slab_start[j], end = list.slab_start[j + 1];
    list.slab_start[j] = q;
    for (std::size_t p = begin; p < end; ++p) {
      const auto k = list.k[p], l = list.l[p];
      const double r = list.r[p];
      if (!(r < pair_support(smoothing, eps[k], eps[l]))) continue;
      list.k[q] = k, list.l[q] = l, list.d[q] = list.d[p], list.r[q] = r;
      out.abs_a[q] = pair_gradient_norm<dim>(smoothing, kind, sigma, eps[k], eps[l], r);
      out.n[q] = pair_direction(list.d[p], r);
      out.mid[q] = cells.box().wrap(x[k] + 0.5 * list.d[p]);
      ++q;
    }
  }
  if (!list.slab_start.empty()) list.slab_start.back() = q;
  list.k.resize(q), list.l.resize(q), list.d.resize(q), list.r.resize(q);
  out.abs_a.resize(q), out.n.resize(q), out.mid.resize(q);
}

template <int dim>
std::vector<Vec<dim>> kernel_gradient_sums(const PairGeometry<dim>& pairs, const std::vector<double>& w) {
  std::vector<Vec<dim>> sum(w.size(), Vec<dim>::Zero());
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const auto k = pairs.list.k[p], l = pairs.list.l[p];
    const Vec<dim> a_kl = pairs.abs_a[p] * pairs.n[p];
    sum[k] += w[l] * a_kl;
    sum[l] -= w[k] * a_kl;
  }
  return sum;
}

template void build_pair_geometry(const CellList<1>&, const Kernel<1>&, const std::vector<Vec<1>>&, PairGeometry<1>&);
template void build_pair_geometry(const CellList<2>&, const Kernel<2>&, const std::vector<Vec<2>>&, PairGeometry<2>&);
template void build_pair_geometry(const CellList<3>&, const Kernel<3>&, const std::vector<Vec<3>>&, PairGeometry<3>&);
template void build_pair_geometry(const CellList<1>&, KernelKind, Smoothing, const std::vector<double>&,
                                  const std::vector<Vec<1>>&, PairGeometry<1>&);
template std::vector<Vec<1>> kernel_gradient_sums(const PairGeometry<1>&, const std::vector<double>&);
template void build_pair_geometry(const CellList<2>&, KernelKind, Smoothing, const std::vector<double>&,
                                  const std::vector<Vec<2>>&, PairGeometry<2>&);
template std::vector<Vec<2>> kernel_gradient_sums(const PairGeometry<2>&, const std::vector<double>&);
template void build_pair_geometry(const CellList<3>&, KernelKind, Smoothing, const std::vector<double>&,
                                  const std::vector<Vec<3>>&, PairGeometry<3>&);
template std::vector<Vec<3>> kernel_gradient_sums(const PairGeometry<3>&, const std::vector<double>&);

}  // namespace sphconv
