// The named initial data and exact solutions, built from parameter maps.
//
// lib/ reads a scene's [initial] and [exact] tables into Spec values and asks
// this catalogue for the fields; reference/ validates the parameters and
// reports a bad one by ParameterError, which lib/ turns into a message naming
// the scene file and line.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "reference/field.hpp"

namespace sphconv::reference {

using Value = std::variant<double, std::vector<double>, std::string>;
using Params = std::map<std::string, Value>;

// A kind name and its parameters, e.g. {"riemann", {{"u_left", 1.0}, ...}}.
struct Spec {
  std::string kind;
  Params params;
};

// A bad or missing parameter: which key, and what was expected.
class ParameterError : public std::runtime_error {
 public:
  ParameterError(std::string key, const std::string& expected)
      : std::runtime_error(key + ": expected " + expected),
        key_(std::move(key)),
        expected_(expected) {}
  const std::string& key() const { return key_; }
  const std::string& expected() const { return expected_; }

 private:
  std::string key_;
  std::string expected_;
};

// What an exact solution may need to know of the problem it solves, as the
// scene states it.  The flux is reference/'s own implementation of the flux the
// scene names (F(u, x, t) = V(x, t) f(u)); it is not lib/'s.
struct Problem {
  Spec flux;                     // [model] flux = f's name, params e.g. {"a"}
  std::vector<double> velocity;  // [model] velocity: constant V of F = V f(u)
  Spec velocity_field;           // [model] velocity_field: V(x, t), kind "" if constant
  Spec advection;                // [model] advection a(x, t), kind "none" if none
  Spec source;                   // [model] source S(u, x, t), kind "none" if none
  Spec initial;                  // [initial]
  Spec boundary;                 // [boundary] data: kind "problem", "exact-trace", ...
  Spec domain;                   // [domain] shape and its parameters (lo, hi, center, radius, vertices)
  bool periodic = false;
  // [[model.terms]] when there are two or more (F = Σ_j V_j f_j(u)); empty
  // for one term, which is flux, velocity and velocity_field above.
  struct Term {
    Spec flux;
    std::vector<double> velocity;  // constant V_j
    Spec velocity_field;           // V_j(x, t), kind "" if constant
  };
  std::vector<Term> terms;
  // The scene's t_end (0: not known).  Solutions exact only up to some time
  // refuse a scene that runs past it when they are built.
  double t_end = 0.0;
};

struct ParameterDoc {
  std::string name;
  std::string default_value;  // empty: required
  std::string doc;
};

struct CatalogueEntry {
  std::string name;
  std::vector<int> dimensions;
  std::string doc;
  std::vector<ParameterDoc> parameters;
};

// The initial data u0 as a field (t is ignored).
template <int dim>
std::unique_ptr<Field<dim>> make_initial(const Spec& initial);

// The exact entropy solution named by `exact` for `problem`.
template <int dim>
std::unique_ptr<Field<dim>> make_exact(const Spec& exact,
                                       const Problem& problem);

std::vector<CatalogueEntry> initial_catalogue();
std::vector<CatalogueEntry> exact_catalogue();
// reference/'s own fluxes f (linear, burgers, cubic, buckley-leverett).
std::vector<CatalogueEntry> flux_catalogue();

}  // namespace sphconv::reference
