// Real polynomials p(u) = Σ c_i u^i for reference/'s polynomial flux: values,
// derivatives, and the real roots and extrema on an interval by recursive
// isolation — the roots of p' split [a, b] into pieces on which p is
// monotone, so each sign change of p on a piece is one root, found by
// bracketing (reference/roots.hpp).  No eigenvalues (lib/ solves the same
// problem by a companion matrix, so the two do not share a method).
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "reference/roots.hpp"

namespace sphconv::reference {

class Polynomial {
 public:
  explicit Polynomial(std::vector<double> c) : c_(std::move(c)) {
    while (!c_.empty() && c_.back() == 0.0) c_.pop_back();
  }
  int degree() const { return static_cast<int>(c_.size()) - 1; }  // −1 for p = 0
  double operator()(double u) const {
    double r = 0.0;
    for (std::size_t i = c_.size(); i-- > 0;) r = r * u + c_[i];
    return r;
  }
  Polynomial derivative() const {
    std::vector<double> d;
    for (std::size_t i = 1; i < c_.size(); ++i) d.push_back(static_cast<double>(i) * c_[i]);
    return Polynomial(std::move(d));
  }
  // The roots in (a, b) where p changes sign, sorted.
  std::vector<double> roots_in(double a, double b) const {
    std::vector<double> out;
    if (degree() < 1 || !(a < b)) return out;
    std::vector<double> x{a};
    for (double r : derivative().roots_in(a, b)) x.push_back(r);
    x.push_back(b);
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
      const double p0 = (*this)(x[i]), p1 = (*this)(x[i + 1]);
      if (p0 == 0.0 && i > 0) out.push_back(x[i]);
      else if (p0 != 0.0 && p1 != 0.0 && (p0 > 0) != (p1 > 0))
        out.push_back(bracketed_root(*this, x[i], x[i + 1], p0, p1));
    }
    return out;
  }
  // min and max of p over [a, b]: the ends and the roots of p' between.
  std::pair<double, double> range(double a, double b) const {
    double lo = std::min((*this)(a), (*this)(b)), hi = std::max((*this)(a), (*this)(b));
    for (double r : derivative().roots_in(a, b)) lo = std::min(lo, (*this)(r)), hi = std::max(hi, (*this)(r));
    return {lo, hi};
  }

 private:
  std::vector<double> c_;
};

}  // namespace sphconv::reference
