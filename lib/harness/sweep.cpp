// Study files, their points and running them (resumable, in parallel); the
// tables are written by lib/harness/sweep_output.cpp.
#include "lib/harness/sweep.hpp"

#include "lib/harness/atomic_file.hpp"
#include "lib/harness/build_identity.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <omp.h>

#include <boost/math/distributions/students_t.hpp>
#include <gsl/gsl_fit.h>

#include "lib/method/domain.hpp"
#include "lib/harness/work_estimate.hpp"
#include "lib/method/solver.hpp"
#include "lib/harness/sweep_progress.hpp"

namespace sphconv {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string exact_number(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

[[noreturn]] void sweep_fail(const std::string& file, const toml::node* n, const std::string& key,
                             const std::string& expected) {
  std::string line = n ? line_of(n) : "";
  throw SceneError(file + ":" + (line.empty() ? " " : line + ": ") + "[sweep] " + key + ": " +
                   (n ? "expected " : "missing; expected ") + expected);
}

double sweep_number(const toml::table& t, const std::string& file, const std::string& key,
                    std::optional<double> fallback, const std::string& expected) {
  const toml::node* n = t.get(key);
  if (!n) {
    if (fallback) return *fallback;
    sweep_fail(file, t.source().begin.line ? &t : nullptr, key, expected);
  }
  std::string why;
  const auto v = n->is_number() ? exact_finite_number(*n, &why) : std::nullopt;
  if (!v) sweep_fail(file, n, key, expected + (why.empty() ? "" : "; " + why));
  return *v;
}

std::vector<double> positive_list(const toml::table& t, const std::string& file, const std::string& key,
                                  const std::string& expected, bool any_finite = false) {
  const toml::node* n = t.get(key);
  if (!n || !n->is_array() || n->as_array()->empty()) sweep_fail(file, n ? n : &t, key, expected);
  std::vector<double> v;
  for (const auto& e : *n->as_array()) {
    std::string why;
    const auto x = e.is_number() ? exact_finite_number(e, &why) : std::nullopt;
    if (!x || !(any_finite || *x > 0.0)) sweep_fail(file, n, key, expected + (why.empty() ? "" : "; " + why));
    v.push_back(*x);
  }
  return v;
}

bool is_one_parameter(const std::string& r) { return r == "eps-alone" || r == "kappa-alone" || r == "cfl-alone"; }

// A map axis: one of the derived parameters, or a dotted scene key.
bool is_derived_axis(const std::string& a) {
  return a == "cfl" || a == "eps_over_h" || a == "h_over_eps2" || a == "kappa_over_eps" || a == "eps_over_sqrt_tau";
}
// The axes that set ε from h (at most one of them in a map).
bool sets_eps(const std::string& a) { return a == "eps_over_h" || a == "h_over_eps2" || a == "discretization.eps"; }
// The axes that set the time step (at most one of them in a map).
bool sets_time_step(const std::string& a) {
  return a == "cfl" || a == "eps_over_sqrt_tau" || a == "discretization.tau" || a == "discretization.cfl";
}

// The point's record: its resolved scene (the fingerprint a rerun compares)
// and the numbers the tables need, written atomically when the point ends.
toml::table point_record(const SweepPoint& pt, const PointOutcome& o) {
  toml::table t;
  t.insert("fingerprint", pt.fingerprint);
  t.insert("binary", o.binary);
  if (o.origin)
    t.insert("origin", toml::table{{"date", o.origin->date},
                                   {"host", o.origin->host},
                                   {"git_commit", o.origin->git_commit},
                                   {"git_dirty", o.origin->git_dirty},
                                   {"command_line", o.origin->command_line}});
  t.insert("h", o.h);
  t.insert("eps", o.eps);
  t.insert("kappa_prime", o.kappa_prime);
  t.insert("cfl", o.cfl);
  t.insert("tau_fixed", o.tau_fixed);
  t.insert("scheme", o.scheme);
  t.insert("stable", o.stable);
  t.insert("unstable_step", static_cast<int64_t>(o.unstable_step));
  t.insert("reason", o.reason);
  if (o.result) {
    const auto& r = *o.result;
    t.insert("N", static_cast<int64_t>(r.particles));
    if (std::isfinite(r.eps_min)) {
      t.insert("eps_min", r.eps_min);
      t.insert("eps_mean", r.eps_mean);
      t.insert("eps_max", r.eps_max);
      t.insert("eps_clamped", static_cast<int64_t>(r.eps_clamped));
    }
    t.insert("mean_neighbours", r.mean_neighbours);
    t.insert("min_neighbours", static_cast<int64_t>(r.min_neighbours));
    t.insert("max_neighbours", static_cast<int64_t>(r.max_neighbours));
    t.insert("steps", static_cast<int64_t>(r.steps));
    t.insert("tau_min", r.tau_min);
    t.insert("tau_max", r.tau_max);
    t.insert("cfl_number_max", r.cfl_max);
    t.insert("wall_seconds", r.wall_seconds);
    t.insert("cpu_seconds", r.cpu_seconds);
    t.insert("setup_seconds", r.setup_seconds);
    t.insert("initial_average_seconds", r.initial_average_seconds);
    t.insert("stepping_seconds", r.stepping_seconds);
    t.insert("norms_seconds", r.norms_seconds);
    t.insert("mass_initial", r.mass_initial);
    t.insert("mass_final", r.mass_final);
    t.insert("max_principle_violation", r.max_principle_violation);
    t.insert("max_principle_step_violation", r.max_principle_step_violation);
    if (std::isfinite(r.convex_step_violation)) t.insert("convex_step_violation", r.convex_step_violation);
    t.insert("boundary_outflow", r.boundary_outflow);
    t.insert("equilibrium_defect", r.equilibrium_defect);
    t.insert("boundary_terms", static_cast<int64_t>(r.boundary_terms));
    t.insert("quadrature_loss", r.quadrature_loss);
    t.insert("w_ratio_min", r.w_ratio_min);
    t.insert("w_ratio_max", r.w_ratio_max);
    t.insert("admissible_bound", r.admissible_bound);
    t.insert("data_lo", r.data_lo);
    t.insert("data_hi", r.data_hi);
    t.insert("u_min", r.u_min);
    t.insert("u_max", r.u_max);
    if (r.errors) {
      t.insert("L1", r.errors->l1);
      t.insert("L2", r.errors->l2);
      t.insert("Linf", r.errors->linf);
      t.insert("L1_loc", r.errors->l1_loc);
      if (std::isfinite(r.l1_loc_spacetime)) t.insert("L1_loc_spacetime", r.l1_loc_spacetime);
      t.insert("loc_distance", r.errors->loc_distance);
    }
  }
  return t;
}

// A finished record of this point (its fingerprint matches), or nullopt.  A
// record from another binary comes back with stale = true.
std::optional<PointOutcome> read_point_record(const std::filesystem::path& file, const SweepPoint& pt,
                                              const std::string& binary) {
  if (!std::filesystem::exists(file)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto body = unseal_record(text);
  if (!body) return std::nullopt;  // truncated or damaged: rerun
  toml::table t;
  try {
    t = toml::parse(*body, file.string());
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (t["fingerprint"].value_or(std::string()) != pt.fingerprint) return std::nullopt;
  PointOutcome o;
  o.binary = t["binary"].value_or(std::string());
  o.stale = o.binary != binary;
  if (const auto* origin = t["origin"].as_table()) {
    const auto text = [&](const char* key) { return (*origin)[key].value_or(std::string("unknown")); };
    o.origin = PointOrigin{text("date"), text("host"), text("git_commit"), text("git_dirty"), text("command_line")};
  }
  o.h = t["h"].value_or(kNaN);
  o.eps = t["eps"].value_or(kNaN);
  o.kappa_prime = t["kappa_prime"].value_or(kNaN);
  o.cfl = t["cfl"].value_or(kNaN);
  o.tau_fixed = t["tau_fixed"].value_or(kNaN);
  o.scheme = t["scheme"].value_or(std::string("sph"));  // records from before the field ran SPH
  o.stable = t["stable"].value_or(false);
  o.unstable_step = static_cast<long>(t["unstable_step"].value_or(int64_t{-1}));
  o.reason = t["reason"].value_or(std::string());
  o.reused = true;
  if (t.contains("N")) {
    RunResult r;
    r.particles = static_cast<std::size_t>(t["N"].value_or(int64_t{0}));
    r.eps_min = t["eps_min"].value_or(kNaN);  // absent: a fixed ε
    r.eps_mean = t["eps_mean"].value_or(kNaN);
    r.eps_max = t["eps_max"].value_or(kNaN);
    r.eps_clamped = static_cast<long>(t["eps_clamped"].value_or(int64_t{0}));
    r.mean_neighbours = t["mean_neighbours"].value_or(kNaN);
    r.min_neighbours = static_cast<long>(t["min_neighbours"].value_or(int64_t{0}));
    r.max_neighbours = static_cast<long>(t["max_neighbours"].value_or(int64_t{0}));
    r.steps = static_cast<long>(t["steps"].value_or(int64_t{0}));
    r.tau_min = t["tau_min"].value_or(kNaN);
    r.tau_max = t["tau_max"].value_or(kNaN);
    r.cfl_max = t["cfl_number_max"].value_or(kNaN);
    r.wall_seconds = t["wall_seconds"].value_or(kNaN);
    r.cpu_seconds = t["cpu_seconds"].value_or(kNaN);
    r.setup_seconds = t["setup_seconds"].value_or(kNaN);
    r.initial_average_seconds = t["initial_average_seconds"].value_or(kNaN);
    r.stepping_seconds = t["stepping_seconds"].value_or(kNaN);
    r.norms_seconds = t["norms_seconds"].value_or(kNaN);
    r.mass_initial = t["mass_initial"].value_or(kNaN);
    r.mass_final = t["mass_final"].value_or(kNaN);
    r.max_principle_violation = t["max_principle_violation"].value_or(kNaN);
    r.max_principle_step_violation = t["max_principle_step_violation"].value_or(kNaN);
    r.convex_step_violation = t["convex_step_violation"].value_or(kNaN);  // absent: nothing moved
    r.boundary_outflow = t["boundary_outflow"].value_or(kNaN);
    r.equilibrium_defect = t["equilibrium_defect"].value_or(kNaN);
    r.boundary_terms = static_cast<std::size_t>(t["boundary_terms"].value_or(int64_t{0}));
    r.quadrature_loss = t["quadrature_loss"].value_or(kNaN);
    r.w_ratio_min = t["w_ratio_min"].value_or(kNaN);
    r.w_ratio_max = t["w_ratio_max"].value_or(kNaN);
    r.admissible_bound = t["admissible_bound"].value_or(kNaN);
    r.data_lo = t["data_lo"].value_or(kNaN);
    r.data_hi = t["data_hi"].value_or(kNaN);
    r.u_min = t["u_min"].value_or(kNaN);
    r.u_max = t["u_max"].value_or(kNaN);
    if (t.contains("L1")) {
      ErrorNorms e;
      e.l1 = t["L1"].value_or(kNaN);
      e.l2 = t["L2"].value_or(kNaN);
      e.linf = t["Linf"].value_or(kNaN);
      e.l1_loc = t["L1_loc"].value_or(kNaN);
      e.loc_distance = t["loc_distance"].value_or(kNaN);
      r.l1_loc_spacetime = t["L1_loc_spacetime"].value_or(kNaN);
      r.errors = e;
    }
    o.result = r;
  }
  return o;
}



constexpr std::string_view kSeal = "record_checksum = \"fnv1a64:";

}  // namespace

std::string sealed_record(const std::string& text) {
  std::string body = text;
  if (!body.empty() && body.back() != '\n') body += '\n';
  return body + std::string(kSeal) + hex64(fnv1a64(body)) + "\"\n";
}

std::optional<std::string> unseal_record(const std::string& text) {
  // The seal is the last line, and it alone: 16 hex digits, a quote, a newline.
  const std::size_t line = text.rfind(kSeal);
  if (line == std::string::npos || (line > 0 && text[line - 1] != '\n')) return std::nullopt;
  const std::string rest = text.substr(line + kSeal.size());
  if (rest.size() != 16 + 2 || rest.substr(16) != "\"\n") return std::nullopt;
  const std::string body = text.substr(0, line);
  if (hex64(fnv1a64(body)) != rest.substr(0, 16)) return std::nullopt;
  return body;
}

int SweepOutcome::failed_points() const {
  return static_cast<int>(std::count_if(points.begin(), points.end(), [](const PointOutcome& p) { return p.failed; }));
}

double class_excess(const RunResult& r) {
  return std::isfinite(r.convex_step_violation) ? r.convex_step_violation : r.max_principle_violation;
}

std::string stability_class(const PointOutcome& p) {
  if (p.failed) return "failed";
  if (!p.stable || !p.result) return "blown-up";
  const auto& r = *p.result;
  double range = std::max(1.0, r.data_hi - r.data_lo);
  // Moving particles: u itself spans more than the data (it follows
  // w(0)/w(t)), and its round-off with it.
  if (std::isfinite(r.convex_step_violation)) range = std::max(range, r.u_max - r.u_min);
  return class_excess(r) <= kExcessRoundOff * range ? "bounded" : "violating";
}

std::vector<std::string> Study::rate_axes() const {
  if (regime == "h-alone") return {"h"};
  if (along_h()) return {"h", "eps"};
  return {};
}

std::string Study::swept_axis() const {
  if (along_h()) return "h";
  if (is_map()) return "map";
  if (regime == "eps-alone") return "eps";
  if (regime == "kappa-alone") return {"kappa_ratio"};
  return {"cfl"};
}

double PointOutcome::axis(const std::string& name) const {
  if (name == "h") return h;
  if (name == "eps") return eps;
  if (name == "kappa_ratio") return kappa_prime / eps;
  if (name == "cfl") return cfl;
  return kNaN;
}

double PointOutcome::regime_eps() const { return variable_smoothing() ? result->eps_min : eps; }

double PointOutcome::tau() const {
  if (std::isfinite(tau_fixed) && tau_fixed > 0.0) return tau_fixed;
  return result ? result->tau_min : kNaN;
}

void fit_log_slope(const std::vector<double>& x, const std::vector<double>& e, double& slope, double& ci,
                   int* used) {
  std::vector<double> X, Y;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::isfinite(e[i]) && e[i] > 0.0 && std::isfinite(x[i]) && x[i] > 0.0) {
      X.push_back(std::log(x[i]));
      Y.push_back(std::log(e[i]));
    }
  slope = ci = kNaN;
  const std::size_t n = X.size();
  if (used) *used = static_cast<int>(n);
  if (n < 2) return;
  // GSL's unweighted least squares; cov11 is the slope's variance estimated
  // from the residuals, SSR / ((n − 2) Sxx) (NaN for n = 2: no residual).
  double c0 = 0, c1 = 0, cov00 = 0, cov01 = 0, cov11 = 0, ssr = 0;
  const double first = X.front();
  if (std::all_of(X.begin(), X.end(), [&](double v) { return v == first; })) return;  // one abscissa: no slope
  gsl_fit_linear(X.data(), 1, Y.data(), 1, n, &c0, &c1, &cov00, &cov01, &cov11, &ssr);
  slope = c1;
  if (n < 3) return;
  const boost::math::students_t t(static_cast<double>(n - 2));
  ci = boost::math::quantile(boost::math::complement(t, 0.025)) * std::sqrt(cov11);
}

Study parse_study(toml::table table, const std::string& file) {
  Study s;
  s.file = file;
  toml::node* sw = table.get("sweep");
  if (!sw || !sw->is_table()) throw SceneError(file + ": [sweep]: missing; a study file is a scene plus a [sweep] table");
  // Moved, not copied: a toml++ copy drops the source lines the messages cite.
  const toml::table t = std::move(*sw->as_table());
  table.erase("sweep");
  static const std::set<std::string> keys{"regime", "h",     "values", "eps0",         "h0",   "alpha",
                                          "kappa_ratio", "tau0", "gamma", "quick_points", "norm", "title",
                                          "spacetime_t0", "spacetime_snapshots", "x", "x_values", "y", "y_values"};
  for (const auto& [k, v] : t)
    if (!keys.count(std::string(k.str())))
      throw SceneError(file + ":" + line_of(&v) + ": [sweep] " + std::string(k.str()) +
                       ": unknown key (this section takes: regime h values eps0 h0 alpha kappa_ratio tau0 gamma "
                       "quick_points norm title spacetime_t0 spacetime_snapshots x x_values y y_values)");
  s.regime = t["regime"].value_or(std::string());
  if (!s.along_h() && !is_one_parameter(s.regime) && !s.is_map())
    sweep_fail(file, t.get("regime"), "regime",
               "\"theory\", \"fixed-neighbours\", \"h-alone\", \"eps-alone\", \"kappa-alone\", \"cfl-alone\" or \"map\"");
  for (const char* k : {"x", "x_values", "y", "y_values"})
    if (!s.is_map() && t.contains(k)) sweep_fail(file, t.get(k), k, std::string("no ") + k + " (it is for regime = \"map\")");
  // The base scene: the fixed parameters of one-parameter sweeps (checked
  // on the table as read, so that its messages cite the file's lines).
  const Scene base = parse_scene(std::move(table), file);
  s.scene_table = base.resolved;
  s.scheme = scheme_label(base);
  const bool fv = base.scheme_method == "fv";
  // A finite-volume scene has no ε: only the regimes that leave ε alone.
  if (fv && s.regime != "h-alone" && s.regime != "cfl-alone" && !s.is_map())
    sweep_fail(file, t.get("regime"), "regime",
               "\"h-alone\", \"cfl-alone\" or \"map\" for a [scheme] method = \"fv\" scene (the others set ε), got \"" +
                   s.regime + "\"");
  if (s.regime == "h-alone" || fv)
    for (const char* k : {"eps0", "h0", "alpha", "kappa_ratio", "tau0", "gamma"})
      if (t.contains(k))
        sweep_fail(file, t.get(k), k,
                   std::string("no ") + k + (fv ? " for a [scheme] method = \"fv\" scene (it has no ε)"
                                                : " in regime h-alone (ε, κ' and τ are the scene's)"));
  if (s.regime == "h-alone") {
    if (t.contains("values")) sweep_fail(file, t.get("values"), "values", "no values along h (they are for *-alone)");
    s.h = positive_list(t, file, "h", "a non-empty array of spacings > 0");
    s.h0 = s.h.front();
    s.eps0 = base.discretization.eps;
    s.kappa_ratio = base.discretization.eps > 0.0 ? base.discretization.kappa_prime / base.discretization.eps : 0.0;
  } else if (fv && !s.is_map()) {  // cfl-alone
    if (t.contains("h")) sweep_fail(file, t.get("h"), "h", "no h in a one-parameter sweep (h is the scene's discretization.h)");
    s.values = positive_list(t, file, "values", "a non-empty array of CFL numbers > 0");
    s.h0 = base.discretization.h;
  } else if (s.along_h()) {
    if (t.contains("values")) sweep_fail(file, t.get("values"), "values", "no values along h (they are for *-alone)");
    s.h = positive_list(t, file, "h", "a non-empty array of spacings > 0");
    s.eps0 = sweep_number(t, file, "eps0", std::nullopt, "a number > 0 (ε at h0)");
    if (!(s.eps0 > 0.0)) sweep_fail(file, t.get("eps0"), "eps0", "a number > 0 (ε at h0)");
    s.h0 = sweep_number(t, file, "h0", s.h.front(), "a number > 0");
    if (!(s.h0 > 0.0)) sweep_fail(file, t.get("h0"), "h0", "a number > 0");
    if (s.regime == "theory") {
      s.alpha = sweep_number(t, file, "alpha", std::nullopt, "a number in (0, 1/2) (ε = ε0 (h/h0)^α)");
      if (!(s.alpha > 0.0 && s.alpha < 0.5))
        sweep_fail(file, t.get("alpha"), "alpha", "a number in (0, 1/2), so that h/ε² → 0");
    } else {
      if (t.contains("alpha")) sweep_fail(file, t.get("alpha"), "alpha", "no alpha in the fixed-neighbours regime (α = 1)");
      s.alpha = 1.0;
    }
  } else if (s.is_map()) {
    for (const char* k : {"h", "h0", "alpha", "values", "eps0", "spacetime_t0", "spacetime_snapshots"})
      if (t.contains(k)) sweep_fail(file, t.get(k), k, std::string("no ") + k + " in a map (its points are x_values × y_values)");
    const std::string axis_kinds =
        "\"cfl\", \"eps_over_h\", \"h_over_eps2\", \"kappa_over_eps\", \"eps_over_sqrt_tau\" or a numeric scene key "
        "\"section.key\"";
    for (const char* k : {"x", "y"}) {
      const auto name = t[k].value<std::string>();
      if (!name || name->empty() || (!is_derived_axis(*name) && name->find('.') == std::string::npos))
        sweep_fail(file, t.get(k), k, axis_kinds);
      (std::string(k) == "x" ? s.map_x : s.map_y) = *name;
    }
    if (s.map_x == s.map_y) sweep_fail(file, t.get("y"), "y", "an axis other than x");
    if (sets_eps(s.map_x) && sets_eps(s.map_y))
      sweep_fail(file, t.get("y"), "y", "an axis that does not set ε (x = \"" + s.map_x + "\" sets it)");
    if (sets_time_step(s.map_x) && sets_time_step(s.map_y))
      sweep_fail(file, t.get("y"), "y", "an axis that does not set the time step (x = \"" + s.map_x + "\" sets it)");
    if (fv)
      for (const char* k : {"x", "y"}) {
        const std::string& a = std::string(k) == "x" ? s.map_x : s.map_y;
        if (a == "eps_over_h" || a == "h_over_eps2" || a == "kappa_over_eps" || a == "eps_over_sqrt_tau")
          sweep_fail(file, t.get(k), k, "an axis that does not set ε, κ' or ε/√τ (a [scheme] method = \"fv\" scene has no ε)");
      }
    // The derived axes are positive; a scene key's values are checked by the
    // scene itself (every point is parsed below).
    s.map_x_values = positive_list(t, file, "x_values", is_derived_axis(s.map_x) ? "a non-empty array of numbers > 0 (the x axis)" : "a non-empty array of numbers (the x axis)", !is_derived_axis(s.map_x));
    s.map_y_values = positive_list(t, file, "y_values", is_derived_axis(s.map_y) ? "a non-empty array of numbers > 0 (the y axis)" : "a non-empty array of numbers (the y axis)", !is_derived_axis(s.map_y));
    s.h0 = base.discretization.h;
    s.eps0 = base.discretization.eps;
  } else {
    for (const char* k : {"h", "h0", "alpha"})
      if (t.contains(k))
        sweep_fail(file, t.get(k), k, std::string("no ") + k + " in a one-parameter sweep (h is the scene's discretization.h)");
    const std::string what = s.regime == "eps-alone"     ? "support radii ε ≥ h"
                             : s.regime == "kappa-alone" ? "ratios κ'/ε > 0"
                                                         : "CFL numbers > 0";
    s.values = positive_list(t, file, "values", "a non-empty array of " + what);
    s.h0 = base.discretization.h;
    s.eps0 = sweep_number(t, file, "eps0", s.regime == "eps-alone" ? s.values.front() : base.discretization.eps,
                          "a number > 0 (the ε of the time-step schedule)");
    if (!(s.eps0 > 0.0)) sweep_fail(file, t.get("eps0"), "eps0", "a number > 0");
  }
  if (s.regime == "h-alone" || fv) {
    // κ' is the scene's (checked above: no kappa_ratio, no schedule).
  } else if (s.regime == "kappa-alone" || (s.is_map() && (s.map_x == "kappa_over_eps" || s.map_y == "kappa_over_eps"))) {
    if (t.contains("kappa_ratio")) sweep_fail(file, t.get("kappa_ratio"), "kappa_ratio", "no kappa_ratio: values are κ'/ε");
  } else {
    s.kappa_ratio = sweep_number(t, file, "kappa_ratio", 0.0, "a number >= 0 (κ' = kappa_ratio ε)");
    if (!(s.kappa_ratio >= 0.0)) sweep_fail(file, t.get("kappa_ratio"), "kappa_ratio", "a number >= 0");
    if (s.kappa_ratio > 0.0 && base.domain.periodic)
      sweep_fail(file, t.get("kappa_ratio"), "kappa_ratio", "0 on a periodic domain (κ' is a boundary layer width)");
  }
  if (!fv && s.regime != "h-alone" && (t.contains("tau0") || t.contains("gamma"))) {
    if (s.regime == "cfl-alone" || (s.is_map() && (sets_time_step(s.map_x) || sets_time_step(s.map_y))))
      sweep_fail(file, t.get("tau0") ? t.get("tau0") : t.get("gamma"), "tau0",
                 "no time-step schedule in a sweep of the CFL number or of the time step");
    TauSchedule sc;
    sc.tau0 = sweep_number(t, file, "tau0", std::nullopt, "a number > 0 (τ = tau0 (ε/eps0)^gamma)");
    if (!(sc.tau0 > 0.0)) sweep_fail(file, t.get("tau0"), "tau0", "a number > 0");
    sc.gamma = sweep_number(t, file, "gamma", std::nullopt, "a number >= 0 (τ = tau0 (ε/eps0)^gamma)");
    if (!(sc.gamma >= 0.0)) sweep_fail(file, t.get("gamma"), "gamma", "a number >= 0");
    s.schedule = sc;
  }
  const double q = sweep_number(t, file, "quick_points", 3.0, "an integer >= 1");
  if (!(q >= 1.0) || q != std::floor(q)) sweep_fail(file, t.get("quick_points"), "quick_points", "an integer >= 1");
  s.quick_points = static_cast<int>(q);
  if (t.contains("spacetime_snapshots") || t.contains("spacetime_t0")) {
    const double n = sweep_number(t, file, "spacetime_snapshots", std::nullopt, "an integer >= 1");
    if (!(n >= 1.0) || n != std::floor(n)) sweep_fail(file, t.get("spacetime_snapshots"), "spacetime_snapshots", "an integer >= 1");
    s.spacetime_snapshots = static_cast<int>(n);
    s.spacetime_t0 = sweep_number(t, file, "spacetime_t0", std::nullopt, "a number in [0, t_end)");
    if (!(s.spacetime_t0 >= 0.0 && s.spacetime_t0 < base.t_end))
      sweep_fail(file, t.get("spacetime_t0"), "spacetime_t0", "a number in [0, t_end)");
    if (!base.exact) sweep_fail(file, t.get("spacetime_t0"), "spacetime_t0", "a scene with an [exact] solution");
  }
  s.norm = t["norm"].value_or(std::string("L1"));
  if (s.norm != "L1" && s.norm != "L2" && s.norm != "L1_loc" && !(s.norm == "L1_loc_spacetime" && s.spacetime_snapshots))
    sweep_fail(file, t.get("norm"), "norm",
               "\"L1\", \"L2\", \"L1_loc\" or (with spacetime_snapshots) \"L1_loc_spacetime\"");
  s.title = t["title"].value_or(std::string());
  // Every point must be a valid scene: check them all before anything runs.
  sweep_points(s);
  return s;
}

Study load_study(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_study(read_scene_table(path, overrides), path);
}

std::vector<SweepPoint> sweep_points(const Study& s) {
  std::vector<SweepPoint> pts;
  const Scene base = parse_scene(s.scene_table, s.file);
  for (std::size_t i = 0; i < s.point_count(); ++i) {
    SweepPoint p;
    p.index = static_cast<int>(i);
    double h = base.discretization.h, eps = base.discretization.eps, ratio = s.kappa_ratio;
    std::optional<double> cfl;
    // h alone (regime h-alone, and every finite-volume sweep): ε and κ' are
    // the scene's, not set by the point.
    const bool h_only = s.regime == "h-alone" || base.scheme_method == "fv";
    if (s.regime == "h-alone") {
      h = s.h[i];
    } else if (s.regime == "cfl-alone") {
      cfl = s.values[i];
    } else if (s.along_h()) {
      h = s.h[i];
      eps = s.eps0 * std::pow(h / s.h0, s.alpha);
    } else if (s.regime == "eps-alone") {
      eps = s.values[i];
    } else if (s.regime == "kappa-alone") {
      ratio = s.values[i];
    } else if (s.regime == "cfl-alone") {
      cfl = s.values[i];
    }
    // A map: scene keys first (discretization.h among them), then ε from
    // ε/h or h/ε², then κ' from κ'/ε, then a fixed τ from ε/√τ.
    std::vector<std::string> keys_set;
    std::optional<double> eps_over_h, h_over_eps2, eps_over_sqrt_tau, tau;
    if (s.is_map()) {
      for (const auto& [axis, value] : {std::pair{s.map_x, s.map_x_of(i)}, std::pair{s.map_y, s.map_y_of(i)}}) {
        if (axis == "cfl" || axis == "discretization.cfl") cfl = value;
        else if (axis == "eps_over_h") eps_over_h = value;
        else if (axis == "h_over_eps2") h_over_eps2 = value;
        else if (axis == "kappa_over_eps") ratio = value;
        else if (axis == "eps_over_sqrt_tau") eps_over_sqrt_tau = value;
        else if (axis == "discretization.tau") tau = value;
        else if (axis == "discretization.h") h = value;
        else if (axis == "discretization.eps") eps = value;
        else keys_set.push_back(axis + "=" + exact_number(value));
      }
      if (eps_over_h) eps = *eps_over_h * h;
      if (h_over_eps2) eps = std::sqrt(h / *h_over_eps2);
      // A fixed τ, not the CFL step: τ = (ε/value)², so ε/√τ is the axis value.
      if (eps_over_sqrt_tau) tau = (eps / *eps_over_sqrt_tau) * (eps / *eps_over_sqrt_tau);
    }
    p.sets = {"discretization.h=" + exact_number(h)};
    // A variable smoothing length takes n_sph, not eps: the ε of the regime
    // as the lattice's n_sph = ω_d (ε/h)^d, ε_k = (n_sph w_k/ω_d)^{1/d}.
    const bool variable = base.discretization.smoothing != "fixed";
    if (!h_only)
      p.sets.insert(p.sets.end(),
                    {variable ? "discretization.n_sph=" +
                                    exact_number(unit_ball_volume(base.dimension) * std::pow(eps / h, base.dimension))
                              : "discretization.eps=" + exact_number(eps),
                     "discretization.kappa_prime=" + exact_number(ratio * eps)});
    p.sets.insert(p.sets.end(), keys_set.begin(), keys_set.end());
    toml::table t = s.scene_table;
    if (auto* d = t["discretization"].as_table()) {
      if (!h_only) d->erase(base.discretization.smoothing != "fixed" ? "eps" : "n_sph");
      if (s.schedule || cfl || tau) d->erase("tau"), d->erase("cfl");
    }
    if (tau) p.sets.push_back("discretization.tau=" + exact_number(*tau));
    if (s.schedule)
      p.sets.push_back("discretization.tau=" + exact_number(s.schedule->tau0 * std::pow(eps / s.eps0, s.schedule->gamma)));
    if (cfl) p.sets.push_back("discretization.cfl=" + exact_number(*cfl));
    for (const auto& a : p.sets) apply_override(t, a, s.file);
    std::ostringstream fp;
    {  // [limits] (--max-work, --max-steps) do not change a point's numbers
      toml::table numbers = t;
      numbers.erase("limits");
      fp << numbers;
    }
    // Snapshots: times t0 + j (T − t0)/n, j = 0..n−1 (t0 = 0 is no snapshot: the error there is that of the data).
    for (int j = 0; j < s.spacetime_snapshots; ++j)
      p.run_options.snapshot_times.push_back(s.spacetime_t0 + j * (base.t_end - s.spacetime_t0) / s.spacetime_snapshots);
    if (s.spacetime_snapshots) fp << "\n# spacetime t0 = " << exact_number(s.spacetime_t0) << ", snapshots = " << s.spacetime_snapshots;
    p.fingerprint = fp.str();
    p.scene = parse_scene(std::move(t), s.file);
    pts.push_back(std::move(p));
  }
  return pts;
}

SweepOutcome run_sweep(const Study& study, const SweepOptions& opt) {
  auto points = sweep_points(study);
  if (opt.first_points >= 0 && static_cast<std::size_t>(opt.first_points) < points.size())
    points.resize(static_cast<std::size_t>(opt.first_points));
  SweepOutcome out;
  out.points.resize(points.size());
  std::filesystem::path dir;
  if (!opt.out_dir.empty()) {
    dir = opt.out_dir;
    if (!opt.collect_only) std::filesystem::create_directories(dir / "points");
    // Records of points the study no longer has (a shorter h list) would be
    // taken for its output by the plots: remove them on a full run.
    if (!opt.collect_only && opt.only_point < 0 && opt.first_points < 0)
      for (const auto& e : std::filesystem::directory_iterator(dir / "points")) {
        const std::string n = e.path().filename().string();
        std::size_t used = 0;
        if (n.rfind("point-", 0) != 0) continue;
        try {
          const unsigned long i = std::stoul(n.substr(6), &used);
          if (i >= points.size()) std::filesystem::remove(e.path());
        } catch (const std::exception&) {
        }
      }
  }
  // Progress: the time left by lib/harness/sweep_progress.hpp, from the work each
  // point is estimated to cost and the rate measured in this run.
  std::vector<PointWork> work(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) work[i] = point_work(points[i].scene);
  const int jobs = std::max(1, std::min<int>(opt.jobs, static_cast<int>(points.size())));
  SweepProgress tracker(work, jobs);
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [&start] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  double last_print = -1.0;
  std::size_t last_width = 0;
  std::atomic<std::size_t> next{0};
  std::mutex io;
  std::vector<int> missing;
  int stale = 0;
  const std::string binary = opt.binary.empty() ? binary_identity() : opt.binary;
  out.binary = binary;
  out.reuse_stale = opt.reuse_stale;
  out.command_line = opt.command_line;
  // "[3 of 7 done] point 5 of 7: step 400 (42 %), ~12 s left" ("> 12 s"
  // while the estimate is a lower bound); "error norms" once the point has
  // reached t_end.  Points are numbered 0 … n−1, as
  // their records DIR/points/point-I.
  std::size_t shown_point = 0;
  long shown_steps = 0;
  std::string shown_status;
  // status: what the point is doing instead of its t/t_end (a blow-up).
  auto print_progress = [&](std::size_t i, long steps, bool force, const std::string& status = "") {  // io held
    const double now = seconds();
    shown_point = i, shown_steps = steps, shown_status = status;
    if (!force && now - last_print < 0.25) return;
    last_print = now;
    std::ostringstream line;
    line << "[" << tracker.finished() << " of " << points.size() << " done] point " << i << " of " << points.size()
         << ": step " << steps;
    const double f = tracker.fraction(i);
    if (!status.empty())
      line << ", " << status;
    else if (f >= 1.0)
      line << ", error norms";
    else
      line << " (" << static_cast<int>(100.0 * f) << " %)";
    if (const auto left = tracker.time_left(now); left && now > 1.0)
      line << (left->lower_bound ? ", > " : ", ~") << std::fixed << std::setprecision(left->seconds < 10.0 ? 1 : 0)
           << left->seconds << " s left";
    const std::string text = line.str();
    // Spaces over what a longer previous line left behind.
    std::cerr << "\r" << text << std::string(last_width > text.size() ? last_width - text.size() : 0, ' ') << std::flush;
    last_width = text.size();
  };
  // Largest points first: the last point to start is then a small one, so
  // --jobs J keeps J cores busy to the end (in study order the largest point
  // came last and ran alone).
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return work[a].pair_work > work[b].pair_work; });
  // --jobs and --threads share the cores: each point's pair loops get
  // cores / jobs threads unless --threads says otherwise.
  const int threads = opt.threads > 0 ? opt.threads : std::max(1, omp_get_num_procs() / jobs);
  auto worker = [&] {
    for (std::size_t n; (n = next++) < points.size();) {
      const std::size_t i = order[n];
      const auto& pt = points[i];
      const auto stem = dir.empty() ? std::filesystem::path() : dir / "points" / ("point-" + std::to_string(i));
      if (opt.only_point >= 0 && static_cast<int>(i) != opt.only_point) {
        std::lock_guard lock(io);
        tracker.skip(i);  // not run here
        continue;
      }
      if (!dir.empty())
        if (auto old = read_point_record(stem.string() + ".toml", pt, binary)) {
          if (!old->stale || opt.reuse_stale) {
            out.points[i] = *old;
            out.points[i].fingerprint = pt.fingerprint;
            if (study.is_map()) out.points[i].map_x = study.map_x_of(i), out.points[i].map_y = study.map_y_of(i);
            std::lock_guard lock(io);
            tracker.skip(i);  // not part of this run's rate
            continue;
          }
          std::lock_guard lock(io);
          ++stale;  // another binary's numbers: rerun (or, under --collect, missing)
        }
      if (opt.collect_only) {
        std::lock_guard lock(io);
        tracker.skip(i);
        missing.push_back(static_cast<int>(i));
        continue;
      }
      PointOutcome o;
      o.binary = binary;
      o.origin = point_origin(opt.command_line);
      o.fingerprint = pt.fingerprint;
      const auto& z = pt.scene.discretization;
      o.h = z.h;
      o.eps = z.eps;
      o.kappa_prime = z.kappa_prime;
      o.cfl = z.tau > 0.0 ? kNaN : z.cfl;
      o.tau_fixed = z.tau > 0.0 ? z.tau : kNaN;
      if (study.is_map()) o.map_x = study.map_x_of(i), o.map_y = study.map_y_of(i);
      o.scheme = scheme_label(pt.scene);
      if (pt.scene.scheme_method == "fv") o.eps = o.kappa_prime = kNaN;  // no ε: empty columns
      Progress progress;
      if (opt.progress) {
        std::lock_guard lock(io);
        tracker.start(i, seconds());
        progress = [&, i](double t, double t_end, long steps) {
          std::lock_guard lock(io);
          tracker.step(i, t_end > 0.0 ? t / t_end : 1.0, seconds());
          print_progress(i, steps, false);
        };
      }
      try {
        RunOptions run_options = pt.run_options;
        run_options.threads = opt.threads > 0 ? opt.threads : default_threads(pt.scene, threads);
        o.result = run_scene(pt.scene, run_options, progress);
        if (!stem.empty() && opt.keep_particles) write_file_atomically(stem.string() + ".particles.csv", particles_csv(*o.result));
        o.result->x.clear(), o.result->w.clear(), o.result->u.clear(), o.result->u_exact.clear();
      } catch (const BlowUp& e) {
        o.stable = false;
        o.unstable_step = e.step;
        o.reason = e.what();
      } catch (const SceneError&) {
        throw;
      } catch (const std::exception& e) {
        o.stable = false;
        o.failed = true;
        o.reason = e.what();
      }
      std::lock_guard lock(io);
      if (!stem.empty() && !o.failed) {
        std::ostringstream text;
        text << point_record(pt, o) << "\n";
        write_file_atomically(stem.string() + ".toml", sealed_record(text.str()));
      }
      const bool completed = o.stable && !o.failed;
      out.points[i] = std::move(o);
      if (opt.progress) {
        tracker.finish(i, seconds(), completed);
        const auto& p = out.points[i];
        print_progress(i, p.result ? p.result->steps : std::max(0L, p.unstable_step), true,
                       p.failed ? "failed" : !p.stable ? "blew up" : "");
      }
    }
  };
  out.jobs = jobs;
  // The line is redrawn every half second between a point's steps, so that
  // its time left counts down through long setups and error norms too.
  std::condition_variable tick;
  bool stop_ticking = false;
  std::thread ticker;
  if (opt.progress)
    ticker = std::thread([&] {
      std::unique_lock lock(io);
      while (!tick.wait_for(lock, std::chrono::milliseconds(500), [&] { return stop_ticking; }))
        if (last_print >= 0.0) print_progress(shown_point, shown_steps, true, shown_status);
    });
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (ticker.joinable()) {
    {
      std::lock_guard lock(io);
      stop_ticking = true;
    }
    tick.notify_all();
    ticker.join();
  }
  if (opt.progress) std::cerr << "\r" << std::string(last_width, ' ') << "\r" << std::flush;
  if (!missing.empty()) {
    std::sort(missing.begin(), missing.end());
    std::string m = "no finished record for point(s)";
    for (int i : missing) m += " " + std::to_string(i);
    m += " in " + opt.out_dir + "/points (run them with --point I)";
    if (stale)
      m += "; " + std::to_string(stale) + " of them written by another binary (--reuse-stale accepts them, and says so in provenance.json)";
    throw MissingPoints(m);
  }
  if (opt.only_point >= 0) return out;

  std::vector<std::string> norms{"L1", "L2", "L1_loc"};
  if (study.spacetime_snapshots) norms.push_back("L1_loc_spacetime");
  for (const auto& norm : norms)
    for (const auto& against : study.rate_axes()) {
      Rate r;
      r.norm = norm;
      r.against = against;
      std::vector<double> x, e;
      for (const auto& p : out.points) {
        x.push_back(p.axis(against));
        double v = kNaN;
        if (p.stable && p.result && p.result->errors) {
          const auto& n = *p.result->errors;
          v = r.norm == "L1" ? n.l1 : r.norm == "L2" ? n.l2 : r.norm == "L1_loc" ? n.l1_loc : p.result->l1_loc_spacetime;
          if (at_round_off(v)) v = kNaN;
        }
        e.push_back(v);
      }
      r.successive.push_back(kNaN);
      for (std::size_t i = 1; i < x.size(); ++i)
        r.successive.push_back(std::log(e[i] / e[i - 1]) / std::log(x[i] / x[i - 1]));
      fit_log_slope(x, e, r.slope, r.ci95, &r.fitted);
      out.rates.push_back(r);
    }
  return out;
}

Study default_study() {
  static const char* text = R"toml(
dimension = 1
t_end = 0.5

[domain]
shape = "interval"
lo = [0.0]
hi = [1.0]
periodic = true

[model]
flux = "linear"
velocity = [1.0]

[initial]
kind = "sine"

[discretization]
h = 0.01
eps = 0.1
cfl = 0.5
kernel = "wendland-c2"
numerical_flux = "godunov"

[exact]
kind = "linear-advection"

[sweep]
title = "1D periodic linear advection of sin 2πx, t = 0.5 (embedded default)"
regime = "theory"
h = [0.01, 0.005, 0.0025, 0.00125, 0.000625]
eps0 = 0.1
alpha = 0.4
)toml";
  return parse_study(toml::parse(text), "<embedded default study>");
}

}  // namespace sphconv
