#include "lib/method/polynomial_flux.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>

namespace sphconv {

namespace {

double horner(const std::vector<double>& a, double x) {
  double r = 0.0;
  for (std::size_t i = a.size(); i-- > 0;) r = r * x + a[i];
  return r;
}

// Newton on p from x while |p| decreases (at most 8 steps): a simple root is
// then exact to an ulp or two; a multiple root keeps the solver's value.
double polish(const std::vector<double>& a, const std::vector<double>& da, double x) {
  double px = horner(a, x);
  for (int it = 0; it < 8 && px != 0.0; ++it) {
    const double dpx = horner(da, x);
    if (dpx == 0.0) break;
    const double y = x - px / dpx, py = horner(a, y);
    if (!(std::abs(py) < std::abs(px))) break;
    x = y, px = py;
  }
  return x;
}

}  // namespace

PolynomialFlux::Points real_polynomial_roots(std::vector<double> a) {
  while (!a.empty() && a.back() == 0.0) a.pop_back();
  PolynomialFlux::Points out;
  if (a.size() <= 1) return out;  // a constant: no roots (or p = 0: every point, no extremum)
  if (a.size() > static_cast<std::size_t>(PolynomialFlux::kMaxDegree))
    throw std::invalid_argument("real_polynomial_roots: degree above 7");
  std::vector<double> da(a.size() - 1);
  for (std::size_t i = 1; i < a.size(); ++i) da[i - 1] = static_cast<double>(i) * a[i];
  if (a.size() == 2) {
    out.push_back(-a[0] / a[1]);
    return out;
  }
  const std::size_t n = a.size() - 1;
  std::vector<double> z(2 * n);
  gsl_poly_complex_workspace* w = gsl_poly_complex_workspace_alloc(a.size());
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  const int status = gsl_poly_complex_solve(a.data(), a.size(), w, z.data());
  gsl_set_error_handler(old);
  gsl_poly_complex_workspace_free(w);
  if (status != GSL_SUCCESS) throw std::runtime_error("real_polynomial_roots: the QR iteration did not converge");
  for (std::size_t i = 0; i < n; ++i) {
    const double re = z[2 * i], im = z[2 * i + 1];
    if (std::abs(im) <= 1e-6 * (1.0 + std::hypot(re, im))) out.push_back(polish(a, da, re));
  }
  std::sort(out.begin(), out.end());
  return out;
}

PolynomialFlux::PolynomialFlux(const std::vector<double>& coefficients) {
  if (coefficients.empty() || coefficients.size() > static_cast<std::size_t>(kMaxDegree + 1))
    throw std::invalid_argument("polynomial: 1 to " + std::to_string(kMaxDegree + 1) + " coefficients");
  for (double x : coefficients)
    if (!std::isfinite(x)) throw std::invalid_argument("polynomial: finite coefficients");
  n = 0;
  for (std::size_t i = 0; i < coefficients.size(); ++i) {
    c[i] = coefficients[i];
    if (c[i] != 0.0) n = static_cast<int>(i);
  }
  std::vector<double> d1, d2;
  for (int i = 1; i <= n; ++i) d1.push_back(static_cast<double>(i) * c[i]);
  for (int i = 2; i <= n; ++i) d2.push_back(static_cast<double>(i) * static_cast<double>(i - 1) * c[i]);
  for (std::size_t i = 0; i < d1.size(); ++i) d[i] = d1[i];
  for (double r : real_polynomial_roots(d1)) critical_.push_back(r);
  for (double r : real_polynomial_roots(d2)) inflections_.push_back(r);
}

}  // namespace sphconv
