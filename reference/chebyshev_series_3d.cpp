// Trivariate Chebyshev series (chebyshev_series_3d.hpp).
#include "reference/chebyshev_series_3d.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>

#include "reference/chebyshev_cell.hpp"
#include "reference/gauss_kronrod_unit.hpp"
#include "reference/level_tangency.hpp"

namespace sphconv::reference::chebyshev {
namespace {

using Tensor = std::vector<double>;  // m³, index (i0 m + i1) m + i2

int at(int m, int i0, int i1, int i2) { return (i0 * m + i1) * m + i2; }

// T_0(x) … T_{m−1}(x).
void t_values(double x, int m, double* out) {
  out[0] = 1.0;
  if (m > 1) out[1] = x;
  for (int k = 2; k < m; ++k) out[k] = 2.0 * x * out[k - 1] - out[k - 2];
}

// new_j = Σ_k a_k S[k m + j] along `axis` of an m³ tensor, the innermost
// loop over contiguous memory in every case.
Tensor along(const Tensor& a, int m, int axis, const std::vector<double>& S) {
  Tensor out(a.size(), 0.0);
  const int mm = m * m;
  if (axis == 0) {
    for (int k = 0; k < m; ++k)
      for (int j = 0; j < m; ++j) {
        const double w = S[k * m + j];
        const double* src = &a[k * mm];
        double* dst = &out[j * mm];
        for (int r = 0; r < mm; ++r) dst[r] += w * src[r];
      }
  } else if (axis == 1) {
    for (int i = 0; i < m; ++i)
      for (int k = 0; k < m; ++k)
        for (int j = 0; j < m; ++j) {
          const double w = S[k * m + j];
          const double* src = &a[at(m, i, k, 0)];
          double* dst = &out[at(m, i, j, 0)];
          for (int r = 0; r < m; ++r) dst[r] += w * src[r];
        }
  } else {
    for (int line = 0; line < mm; ++line) {
      const double* src = &a[line * m];
      double* dst = &out[line * m];
      for (int k = 0; k < m; ++k) {
        const double v = src[k];
        const double* row = &S[k * m];
        for (int j = 0; j < m; ++j) dst[j] += v * row[j];
      }
    }
  }
  return out;
}

// Σ_k a(…k…) v_k along `axis`: an m² array of the other two axes, in order.
std::vector<double> contract(const Tensor& a, int m, int axis, const double* v) {
  std::vector<double> out(m * m, 0.0);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      double s = 0.0;
      for (int k = 0; k < m; ++k)
        s += v[k] * (axis == 0 ? a[at(m, k, i, j)] : axis == 1 ? a[at(m, i, k, j)] : a[at(m, i, j, k)]);
      out[i * m + j] = s;
    }
  return out;
}

// Row k: the coefficients of T_k(±1/2 + s/2) in T_j(s) (exact: the same
// degree), for re-expanding P on a half of an axis.
const std::vector<double>& half_map(int m, int side) {
  static std::mutex lock;
  static std::map<std::pair<int, int>, std::vector<double>> maps;
  const std::lock_guard<std::mutex> guard(lock);
  auto [it, fresh] = maps.try_emplace({m, side});
  if (fresh) {
    const int n = m - 1;
    const std::vector<double>& cs = cos_table(n);
    std::vector<double>& S = it->second;
    S.assign(m * m, 0.0);
    std::vector<double> f(m), t(m);
    for (int k = 0; k < m; ++k) {
      for (int i = 0; i < m; ++i) {
        t_values(0.5 * side + 0.5 * cs[i], m, t.data());
        f[i] = t[k];
      }
      const auto c = coefficients(f);
      for (int j = 0; j < m; ++j) S[k * m + j] = c[j];
    }
  }
  return it->second;
}

// ∂P/∂x_axis, line by line by the recurrence of chebyshev::derivative
// (O(m) a line, where a matrix would be O(m²)).
Tensor derivative_along(const Tensor& a, int m, int axis) {
  Tensor out(a.size(), 0.0);
  const int stride = axis == 0 ? m * m : axis == 1 ? m : 1;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const int base = axis == 0 ? at(m, 0, i, j) : axis == 1 ? at(m, i, 0, j) : at(m, i, j, 0);
      double d2 = 0.0, d1 = 0.0;  // d[k + 2], d[k + 1]
      for (int k = m - 2; k >= 0; --k) {
        const double d0 = d2 + 2.0 * (k + 1) * a[base + (k + 1) * stride];
        out[base + k * stride] = d0;
        d2 = d1;
        d1 = d0;
      }
      out[base] *= 0.5;
    }
  return out;
}

// The univariate series a bivariate one (m², a[k m + l]) leaves when the
// coordinate of `axis` is fixed, t the T_k there.
std::vector<double> fix_axis_2d(const std::vector<double>& a, int m, int axis, const double* t) {
  std::vector<double> out(m, 0.0);
  for (int i = 0; i < m; ++i) {
    const double* row = &a[i * m];
    if (axis == 0) {
      const double ti = t[i];
      for (int j = 0; j < m; ++j) out[j] += row[j] * ti;
    } else {
      double s = 0.0;
      for (int j = 0; j < m; ++j) s += row[j] * t[j];
      out[i] = s;
    }
  }
  return out;
}

constexpr double kTol = 1e-14;  // relative tolerance of each Gauss–Kronrod level
constexpr unsigned kGkDepth = 6;

// ∫|P| over the cube where the piece is simple along (a, e) (header): A is P
// with its axes reordered (b, e, a).
std::optional<double> monotone_piece(const Tensor& A, int m, double scale) {
  std::array<std::vector<double>, 2> face;  // P(x_b, x_e, ±1), [ib m + ie]
  {
    std::vector<double> t(m);
    for (int s = 0; s < 2; ++s) {
      t_values(s ? 1.0 : -1.0, m, t.data());
      face[s] = contract(A, m, 2, t.data());
    }
  }
  // Outer splits: the kink curves leave the square through x_e = ±1.
  std::vector<double> splits{-1.0, 1.0};
  {
    std::vector<double> t(m);
    for (int s = 0; s < 2; ++s)
      for (double e : {-1.0, 1.0}) {
        t_values(e, m, t.data());
        const auto r = roots(fix_axis_2d(face[s], m, 1, t.data()), -1.0, 1.0);
        splits.insert(splits.end(), r.begin(), r.end());
      }
  }
  // And where a face's kink curve is tangent to the lines x_b = const (two
  // inner roots are born: G has a square-root singularity there), unless
  // the face is monotone along x_e and has none.
  for (int s = 0; s < 2; ++s) {
    if (sign_margin(face[s]) > 0.0 || monotone_margin_2d(face[s], m, 1) > 0.0) continue;
    std::vector<double> tb(m);
    auto h = [&](double b, double e) {
      t_values(b, m, tb.data());
      return value(fix_axis_2d(face[s], m, 0, tb.data()), e);
    };
    auto pieces = [](double) { return std::vector<double>{-1.0, 1.0}; };
    const auto r = level_tangencies(h, pieces, -1.0, 1.0, kLevelSamples, kLevelSamples, kLevelNoise * scale);
    splits.insert(splits.end(), r.begin(), r.end());
  }
  std::sort(splits.begin(), splits.end());
  splits.erase(std::unique(splits.begin(), splits.end()), splits.end());

  bool failed = false;
  std::vector<double> tb(m), te(m), slab;
  // ∫ F(x_b, x_e) dx_e at x_b = b, split where a face's kink curve crosses.
  auto G = [&](double b) {
    t_values(b, m, tb.data());
    slab = contract(A, m, 0, tb.data());  // [ie m + ia]
    std::vector<double> inner{-1.0, 1.0};
    for (int s = 0; s < 2; ++s) {
      const auto r = roots(fix_axis_2d(face[s], m, 0, tb.data()), -1.0, 1.0);
      inner.insert(inner.end(), r.begin(), r.end());
    }
    std::sort(inner.begin(), inner.end());
    inner.erase(std::unique(inner.begin(), inner.end()), inner.end());
    // The line along x_a at (b, e): one root at most (P monotone along x_a).
    auto F = [&](double e) {
      t_values(e, m, te.data());
      return monotone_abs_integral(fix_axis_2d(slab, m, 0, te.data()));
    };
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < inner.size(); ++i) {
      const double len = inner[i + 1] - inner[i];
      double err = 0.0, L1 = 0.0;
      sum += gauss_kronrod_unit<15>(F, inner[i], inner[i + 1], kGkDepth, kTol, &err, &L1, kTol * len * 2.0 * scale);
      if (!(err <= 1e2 * kTol * std::max(L1, len * 2.0 * scale))) failed = true;
    }
    return sum;
  };
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < splits.size(); ++i) {
    const double len = splits[i + 1] - splits[i];
    double err = 0.0, L1 = 0.0;
    total += gauss_kronrod_unit<15>(G, splits[i], splits[i + 1], kGkDepth, kTol, &err, &L1, kTol * len * 4.0 * scale);
    if (!(err <= 1e2 * kTol * std::max(L1, len * 4.0 * scale))) return std::nullopt;
  }
  if (failed) return std::nullopt;
  return total;
}

// A reordered so that axes (b, e, a) of P become (0, 1, 2).
Tensor reorder(const Tensor& a, int m, int b, int e, int ax) {
  Tensor out(a.size());
  std::array<int, 3> i{};
  for (i[0] = 0; i[0] < m; ++i[0])
    for (i[1] = 0; i[1] < m; ++i[1])
      for (i[2] = 0; i[2] < m; ++i[2]) out[at(m, i[b], i[e], i[ax])] = a[at(m, i[0], i[1], i[2])];
  return out;
}

}  // namespace

std::vector<double> coefficients_3d(const std::vector<double>& f, int m) {
  Tensor a = f;
  std::vector<double> line(m);
  for (int axis = 0; axis < 3; ++axis)
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        auto idx = [&](int k) { return axis == 0 ? at(m, k, i, j) : axis == 1 ? at(m, i, k, j) : at(m, i, j, k); };
        for (int k = 0; k < m; ++k) line[k] = a[idx(k)];
        const auto c = coefficients(line);
        for (int k = 0; k < m; ++k) a[idx(k)] = c[k];
      }
  return a;
}

double integral_3d(const std::vector<double>& a, int m) {
  double s = 0.0;
  for (int k = 0; k < m; k += 2)
    for (int l = 0; l < m; l += 2)
      for (int q = 0; q < m; q += 2) s += a[at(m, k, l, q)] * t_integral(k) * t_integral(l) * t_integral(q);
  return s;
}

double square_integral_3d(const std::vector<double>& a, int m) {
  // Σ a_klq a_k'l'q' M_kk' M_ll' M_qq', M_kl = ∫ T_k T_l: M along each axis.
  std::vector<double> M(m * m);
  for (int k = 0; k < m; ++k)
    for (int l = 0; l < m; ++l) M[k * m + l] = t_product(k, l);
  const Tensor T = along(along(along(a, m, 0, M), m, 1, M), m, 2, M);
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * T[i];
  return s;
}

std::optional<double> abs_integral_3d(const std::vector<double>& a, int m, double scale, int depth) {
  if (sign_margin(a) > 0.0) return std::abs(integral_3d(a, m));
  // The axis of the largest monotonicity margin first.
  std::array<std::pair<double, int>, 3> margin;
  for (int ax = 0; ax < 3; ++ax) margin[ax] = {sign_margin(derivative_along(a, m, ax)), ax};
  std::sort(margin.begin(), margin.end(), [](auto x, auto y) { return x.first > y.first; });
  for (const auto& [mg, ax] : margin) {
    if (!(mg > 0.0)) break;
    std::vector<double> t(m);
    std::array<std::vector<double>, 2> face;  // the two faces x_ax = ±1, the other axes in order
    for (int s = 0; s < 2; ++s) {
      t_values(s ? 1.0 : -1.0, m, t.data());
      face[s] = contract(a, m, ax, t.data());
    }
    // e: the first of the other two axes along which both faces are of one
    // sign or monotone (no tangency search), else the first.
    int j = 0;
    for (int k = 1; k >= 0; --k) {
      bool simple = true;
      for (const auto& f : face) simple = simple && (sign_margin(f) > 0.0 || monotone_margin_2d(f, m, k) > 0.0);
      if (simple) j = k;
    }
    int others[2], n = 0;
    for (int i = 0; i < 3; ++i)
      if (i != ax) others[n++] = i;
    const int e = others[j], b = others[1 - j];
    if (auto v = monotone_piece(reorder(a, m, b, e, ax), m, scale)) return v;
  }
  if (depth <= 0) return std::nullopt;
  double sum = 0.0;
  for (int s0 : {-1, 1}) {
    const Tensor a0 = along(a, m, 0, half_map(m, s0));
    for (int s1 : {-1, 1}) {
      const Tensor a1 = along(a0, m, 1, half_map(m, s1));
      for (int s2 : {-1, 1}) {
        const auto v = abs_integral_3d(along(a1, m, 2, half_map(m, s2)), m, scale, depth - 1);
        if (!v) return std::nullopt;
        sum += 0.125 * *v;
      }
    }
  }
  return sum;
}

}  // namespace sphconv::reference::chebyshev
