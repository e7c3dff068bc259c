#include "tests/regression/regression_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <boost/math/distributions/students_t.hpp>
#include <toml++/toml.h>

#include "lib/harness/build_identity.hpp"
#include "lib/harness/sweep.hpp"

namespace sphconv::regression {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string sci(double v) {
  std::ostringstream s;
  s << std::scientific << std::setprecision(12) << v;
  return s.str();
}

std::string short_sci(double v) {
  std::ostringstream s;
  s << std::scientific << std::setprecision(1) << v;
  return s.str();
}

// Doubles are stored as strings with 17 significant digits: round trip exact.
std::string exact(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}
double parse_exact(const toml::node_view<const toml::node>& n, const std::string& file, const std::string& key) {
  if (auto s = n.value<std::string>()) return std::stod(*s);
  if (auto d = n.value<double>()) return *d;
  throw std::runtime_error(file + ": " + key + ": missing or not a number");
}

double relative_deviation(double expected, double observed) {
  if (expected == observed) return 0.0;
  if (!std::isfinite(expected) || !std::isfinite(observed)) return std::numeric_limits<double>::infinity();
  return std::abs(observed - expected) / std::max(std::abs(expected), std::abs(observed));
}

}  // namespace

double PointValues::axis(const std::string& against) const {
  // The sweep's own mapping of rate axes, so that both always agree.
  PointOutcome o;
  o.h = h, o.eps = eps, o.kappa_prime = kappa_prime, o.cfl = cfl;
  return o.axis(against);
}

std::vector<Entry> load_set(const std::string& set_file) {
  const toml::table t = toml::parse_file(set_file);
  std::vector<Entry> set;
  const toml::array* a = t["study"].as_array();
  if (!a) throw std::runtime_error(set_file + ": expected [[study]] entries");
  for (const auto& node : *a) {
    const toml::table& s = *node.as_table();
    Entry e;
    e.name = s["name"].value_or(std::string{});
    e.points = static_cast<int>(s["points"].value_or(0));
    e.covers = s["covers"].value_or(std::string{});
    if (e.name.empty() || e.points < 3)
      throw std::runtime_error(set_file + ": every [[study]] needs a name and points >= 3 (a fitted rate with a CI)");
    set.push_back(e);
  }
  return set;
}

Measurement measure(const std::string& source_dir, const Entry& e, int jobs) {
  const std::string file = source_dir + "/studies/" + e.name + ".toml";
  const Study study = load_study(file);
  if (static_cast<std::size_t>(e.points) > study.point_count())
    throw std::runtime_error(file + ": the regression set asks for " + std::to_string(e.points) +
                             " points; the study has " + std::to_string(study.point_count()));
  Measurement m;
  m.name = e.name;
  {
    std::ostringstream text;
    text << toml::toml_formatter{toml::parse_file(file)};
    m.definition = hex64(fnv1a64(text.str()));
  }
  SweepOptions opt;
  opt.jobs = jobs;
  opt.first_points = e.points;
  opt.keep_particles = false;
  const SweepOutcome o = run_sweep(study, opt);
  const std::vector<SweepPoint> points = sweep_points(study);
  for (std::size_t i = 0; i < o.points.size(); ++i) {
    const PointOutcome& p = o.points[i];
    PointValues v;
    v.index = static_cast<int>(i);
    v.h = p.h, v.eps = p.eps, v.kappa_prime = p.kappa_prime, v.cfl = p.cfl;
    v.status = p.failed ? "failed" : p.stable ? "ok" : "unstable";
    v.unstable_step = p.unstable_step;
    if (p.result) {
      const RunResult& r = *p.result;
      v.particles = static_cast<long>(r.particles);
      v.steps = r.steps;
      if (r.errors) {
        v.errors["L1"] = r.errors->l1;
        v.errors["L2"] = r.errors->l2;
        // Not L∞ at the particles: where a particle sits on a shock to within
        // round-off, the exact value there picks a side by round-off, and L∞
        // jumps by the shock height (1.196 against 0.740 between -O2 and
        // -O3 -march=native builds on burgers-sine-shock-fixed).
        v.errors["L1_loc"] = r.errors->l1_loc;
        const std::vector<double>& ps = points[i].scene.errors.p;
        for (std::size_t j = 0; j < ps.size() && j < r.lp_loc.size(); ++j)
          if (ps[j] != 1.0) v.errors["L" + exact(ps[j]) + "_loc"] = r.lp_loc[j];
        if (std::isfinite(r.l1_loc_spacetime)) v.errors["L1_loc_spacetime"] = r.l1_loc_spacetime;
      }
    }
    m.points.push_back(v);
  }
  for (const Rate& r : o.rates) m.rates.push_back({r.norm, r.against, r.slope, r.ci95, r.fitted});
  return m;
}

void write_baseline(const std::string& file, const Measurement& m, const Provenance& p) {
  toml::table t;
  t.insert("study", m.name);
  t.insert("definition", m.definition);
  t.insert("commit", p.commit);
  t.insert("compiler", p.compiler);
  t.insert("date", p.date);
  t.insert("command", p.command);
  toml::array points;
  for (const PointValues& v : m.points) {
    toml::table pt;
    pt.insert("index", v.index);
    pt.insert("h", exact(v.h));
    pt.insert("eps", exact(v.eps));
    pt.insert("kappa_prime", exact(v.kappa_prime));
    pt.insert("cfl", exact(v.cfl));
    pt.insert("status", v.status);
    pt.insert("unstable_step", static_cast<std::int64_t>(v.unstable_step));
    pt.insert("particles", static_cast<std::int64_t>(v.particles));
    pt.insert("steps", static_cast<std::int64_t>(v.steps));
    toml::table errors;
    for (const auto& [k, e] : v.errors) errors.insert(k, exact(e));
    pt.insert("errors", errors);
    points.push_back(pt);
  }
  t.insert("point", points);
  toml::array rates;
  for (const RateValues& r : m.rates) {
    toml::table rt;
    rt.insert("norm", r.norm);
    rt.insert("against", r.against);
    rt.insert("slope", exact(r.slope));
    rt.insert("ci95", exact(r.ci95));
    rt.insert("fitted", r.fitted);
    rates.push_back(rt);
  }
  t.insert("rate", rates);
  std::ofstream f(file);
  f << "# Regression baseline of studies/" << m.name << ".toml (first " << m.points.size()
    << " points), written by scripts/make-baselines: do not edit by hand.\n"
    << "# Numbers are strings of 17 significant digits (exact round trip). Tolerances: tolerances.toml.\n"
    << toml::toml_formatter{t} << "\n";
  if (!f) throw std::runtime_error(file + ": cannot write");
}

Measurement read_baseline(const std::string& file, Provenance* p) {
  const toml::table t = toml::parse_file(file);
  Measurement m;
  m.name = t["study"].value_or(std::string{});
  m.definition = t["definition"].value_or(std::string{});
  if (p) {
    p->commit = t["commit"].value_or(std::string{});
    p->compiler = t["compiler"].value_or(std::string{});
    p->date = t["date"].value_or(std::string{});
    p->command = t["command"].value_or(std::string{});
  }
  if (const toml::array* a = t["point"].as_array())
    for (const auto& node : *a) {
      const toml::table& pt = *node.as_table();
      PointValues v;
      v.index = static_cast<int>(pt["index"].value_or(0));
      v.h = parse_exact(pt["h"], file, "h");
      v.eps = parse_exact(pt["eps"], file, "eps");
      v.kappa_prime = parse_exact(pt["kappa_prime"], file, "kappa_prime");
      v.cfl = parse_exact(pt["cfl"], file, "cfl");
      v.status = pt["status"].value_or(std::string{});
      v.unstable_step = pt["unstable_step"].value_or(-1L);
      v.particles = pt["particles"].value_or(0L);
      v.steps = pt["steps"].value_or(0L);
      if (const toml::table* e = pt["errors"].as_table())
        for (const auto& [k, node2] : *e) v.errors[std::string(k.str())] = std::stod(node2.value_or(std::string{"nan"}));
      m.points.push_back(v);
    }
  if (const toml::array* a = t["rate"].as_array())
    for (const auto& node : *a) {
      const toml::table& rt = *node.as_table();
      RateValues r;
      r.norm = rt["norm"].value_or(std::string{});
      r.against = rt["against"].value_or(std::string{});
      r.slope = parse_exact(rt["slope"], file, "slope");
      r.ci95 = parse_exact(rt["ci95"], file, "ci95");
      r.fitted = static_cast<int>(rt["fitted"].value_or(0));
      m.rates.push_back(r);
    }
  return m;
}

Tolerance load_tolerance(const std::string& tolerances_file, const std::string& name) {
  const toml::table t = toml::parse_file(tolerances_file);
  Tolerance tol;
  const auto rtol = t["study"][name]["error_rtol"].value<double>();
  const auto fallback = t["default"]["error_rtol"].value<double>();
  if (!rtol && !fallback) throw std::runtime_error(tolerances_file + ": [default] error_rtol: missing");
  tol.error_rtol = rtol ? *rtol : *fallback;
  return tol;
}

RateTolerance rate_tolerance(const std::vector<double>& x, double rtol) {
  const std::size_t n = x.size();
  RateTolerance r;
  if (n < 2) return r;
  std::vector<double> lx(n);
  for (std::size_t i = 0; i < n; ++i) lx[i] = std::log(x[i]);
  double mean = 0.0;
  for (double v : lx) mean += v / static_cast<double>(n);
  double sxx = 0.0, sabs = 0.0, amax = 0.0;
  for (double v : lx) sxx += (v - mean) * (v - mean), sabs += std::abs(v - mean), amax = std::max(amax, std::abs(v - mean));
  if (!(sxx > 0.0)) return r;
  const double delta = std::log1p(rtol);
  // The bound is attained (every error at ± its tolerance, signs as x − x̄),
  // so the fit's own round-off (~1e-15) is allowed for on top.
  constexpr double kFitRoundoff = 1e-12;
  r.slope = delta * sabs / sxx + kFitRoundoff;
  if (n >= 3) {
    const boost::math::students_t t(static_cast<double>(n - 2));
    const double t975 = boost::math::quantile(t, 0.975);
    const double residual_change = std::sqrt(static_cast<double>(n)) * (2.0 * delta + r.slope * amax);
    r.ci95 = t975 * residual_change / std::sqrt(static_cast<double>(n - 2) * sxx) + kFitRoundoff;
  }
  return r;
}

Comparison compare(const Measurement& expected, const Measurement& observed, const Tolerance& tolerance) {
  Comparison c;
  const auto line = [&](bool ok, const std::string& what, const std::string& exp, const std::string& obs,
                        const std::string& detail) {
    ++c.values;
    if (!ok) ++c.failures;
    c.lines.push_back((ok ? "  ok    " : "  FAIL  ") + what + ": expected " + exp + ", observed " + obs +
                      (detail.empty() ? "" : " (" + detail + ")"));
  };
  if (expected.definition != observed.definition)
    line(false, "study definition", expected.definition, observed.definition,
         "studies/" + expected.name + ".toml changed since the baseline: if intended, rerun scripts/make-baselines");
  line(expected.points.size() == observed.points.size(), "points", std::to_string(expected.points.size()),
       std::to_string(observed.points.size()), "");
  const std::size_t n = std::min(expected.points.size(), observed.points.size());
  for (std::size_t i = 0; i < n; ++i) {
    const PointValues& e = expected.points[i];
    const PointValues& o = observed.points[i];
    std::ostringstream label;
    label << "point " << i << " (h = " << std::setprecision(6) << e.h << ") ";
    const std::string at = label.str();
    line(e.h == o.h && e.eps == o.eps && e.kappa_prime == o.kappa_prime &&
             (e.cfl == o.cfl || (std::isnan(e.cfl) && std::isnan(o.cfl))),
         at + "h, eps, kappa_prime, cfl", exact(e.h) + ", " + exact(e.eps) + ", " + exact(e.kappa_prime) + ", " + exact(e.cfl),
         exact(o.h) + ", " + exact(o.eps) + ", " + exact(o.kappa_prime) + ", " + exact(o.cfl), "exact");
    line(e.status == o.status && e.unstable_step == o.unstable_step, at + "status", e.status, o.status, "exact");
    line(e.particles == o.particles, at + "N", std::to_string(e.particles), std::to_string(o.particles), "exact");
    line(e.steps == o.steps, at + "steps", std::to_string(e.steps), std::to_string(o.steps), "exact");
    for (const auto& [key, ev] : e.errors) {
      const auto it = o.errors.find(key);
      const double ov = it == o.errors.end() ? kNaN : it->second;
      const double dev = relative_deviation(ev, ov);
      if (std::isfinite(dev)) c.max_error_deviation = std::max(c.max_error_deviation, dev);
      line(dev <= tolerance.error_rtol, at + key, sci(ev), sci(ov),
           "rel. dev " + short_sci(dev) + ", tol " + short_sci(tolerance.error_rtol));
    }
  }
  for (const RateValues& e : expected.rates) {
    const auto it = std::find_if(observed.rates.begin(), observed.rates.end(),
                                 [&](const RateValues& r) { return r.norm == e.norm && r.against == e.against; });
    const std::string what = "rate of " + e.norm + " in " + e.against;
    if (it == observed.rates.end()) {
      line(false, what, "a fitted rate", "none", "");
      continue;
    }
    // The fitted points' axis values: the expected run's stable points (what the fit used).
    std::vector<double> x;
    for (std::size_t i = 0; i < n; ++i)
      if (expected.points[i].status == "ok") x.push_back(expected.points[i].axis(e.against));
    const RateTolerance rt = rate_tolerance(x, tolerance.error_rtol);
    const auto fmt = [](const RateValues& r) {
      std::ostringstream s;
      s << std::fixed << std::setprecision(10) << r.slope << " ± " << r.ci95 << " over " << r.fitted << " points";
      return s.str();
    };
    const bool ok = e.fitted == it->fitted && std::abs(e.slope - it->slope) <= rt.slope &&
                    std::abs(e.ci95 - it->ci95) <= rt.ci95;
    line(ok, what, fmt(e), fmt(*it),
         "|Δslope| " + short_sci(std::abs(e.slope - it->slope)) + " ≤ " + short_sci(rt.slope) + ", |Δci95| " +
             short_sci(std::abs(e.ci95 - it->ci95)) + " ≤ " + short_sci(rt.ci95));
  }
  return c;
}

std::string Comparison::report() const {
  std::ostringstream s;
  s << failures << " of " << values << " values outside their tolerance; every value, expected against observed:\n";
  for (const auto& l : lines) s << l << "\n";
  return s.str();
}

}  // namespace sphconv::regression
