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
template std::vector<Vec<1>> kernel_gradient_sums(const PairGeometry<1>&, const std::vector<double>&);
template std::vector<Vec<2>> kernel_gradient_sums(const PairGeometry<2>&, const std::vector<double>&);
template std::vector<Vec<3>> kernel_gradient_sums(const PairGeometry<3>&, const std::vector<double>&);

}  // namespace sphconv
