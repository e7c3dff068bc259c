// Reading a Spec's parameters with checks: every key is read at most once and
// finish() rejects the keys the kind does not take, so a misspelt parameter is
// an error that names it, never a silently used default.
#pragma once

#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "reference/catalogue.hpp"

namespace sphconv::reference {

class ParamReader {
 public:
  explicit ParamReader(const Params& p) : p_(p) {}

  bool has(const std::string& key) const { return p_.count(key) > 0; }

  double number(const std::string& key) const;                  // required
  double number(const std::string& key, double fallback) const;
  // A number that must be > 0.
  double positive(const std::string& key, double fallback) const;
  std::vector<double> vector(const std::string& key) const;    // required
  // A vector of exactly n entries; a number is accepted when n == 1.
  std::vector<double> vector(const std::string& key, int n) const;
  std::vector<double> vector(const std::string& key, int n,
                             const std::vector<double>& fallback) const;
  std::string string(const std::string& key,
                     const std::string& fallback) const;

  template <int dim>
  std::array<double, dim> point(const std::string& key,
                                const std::array<double, dim>& fallback) const {
    const auto v = vector(key, dim, std::vector<double>(fallback.begin(), fallback.end()));
    std::array<double, dim> out{};
    for (int i = 0; i < dim; ++i) out[i] = v[i];
    return out;
  }
  // A unit vector (normalised; zero or non-finite is an error); the first
  // axis unless `fallback` says otherwise.
  template <int dim>
  std::array<double, dim> direction(const std::string& key) const {
    std::array<double, dim> e{};
    e[0] = 1.0;
    return direction<dim>(key, e);
  }
  template <int dim>
  std::array<double, dim> direction(const std::string& key, const std::array<double, dim>& fallback) const {
    auto n = point<dim>(key, fallback);
    double s = 0.0;
    for (double v : n) s += v * v;
    if (!(s > 0.0) || !std::isfinite(s)) throw ParameterError(key, "a nonzero finite vector");
    for (double& v : n) v /= std::sqrt(s);
    return n;
  }

  // Throws ParameterError for the first key never read.
  void finish() const;

 private:
  const Value& get(const std::string& key) const;
  const Params& p_;
  mutable std::set<std::string> used_;
};

}  // namespace sphconv::reference
