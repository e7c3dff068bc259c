#include "lib/sweep.hpp"

#include <atomic>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <boost/math/distributions/students_t.hpp>

#include "lib/json.hpp"
#include "lib/solver.hpp"

#ifndef SPHCONV_BUILD_INFO
#define SPHCONV_BUILD_INFO "unknown"
#endif
#ifndef SPHCONV_GIT_COMMIT
#define SPHCONV_GIT_COMMIT "unknown"
#endif

namespace sphconv {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(double v, int digits = 4) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string exact_number(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

[[noreturn]] void sweep_fail(const std::string& file, const toml::node* n, const std::string& key,
                             const std::string& expected) {
  std::string line = n && n->source().begin.line ? std::to_string(n->source().begin.line) : "";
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
  if (!n->is_number()) sweep_fail(file, n, key, expected);
  return n->value<double>().value();
}

// Least-squares slope of log e against log x, with the 95% half-width
// t_{0.975, n−2} × its standard error (NaN for fewer than 3 points).
void fit_slope(const std::vector<double>& x, const std::vector<double>& e, double& slope, double& ci) {
  std::vector<double> X, Y;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::isfinite(e[i]) && e[i] > 0.0 && x[i] > 0.0) {
      X.push_back(std::log(x[i]));
      Y.push_back(std::log(e[i]));
    }
  slope = ci = kNaN;
  const std::size_t n = X.size();
  if (n < 2) return;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) mx += X[i] / n, my += Y[i] / n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) sxx += (X[i] - mx) * (X[i] - mx), sxy += (X[i] - mx) * (Y[i] - my);
  if (!(sxx > 0)) return;
  slope = sxy / sxx;
  if (n < 3) return;
  double ssr = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = Y[i] - my - slope * (X[i] - mx);
    ssr += r * r;
  }
  const double se = std::sqrt(ssr / static_cast<double>(n - 2) / sxx);
  const boost::math::students_t t(static_cast<double>(n - 2));
  ci = boost::math::quantile(boost::math::complement(t, 0.025)) * se;
}

double norm_value(const PointOutcome& p, const std::string& norm) {
  if (!p.stable || !p.result || !p.result->errors) return kNaN;
  const auto& e = *p.result->errors;
  if (norm == "L1") return e.l1;
  if (norm == "L2") return e.l2;
  if (norm == "L1_loc") return e.l1_loc;
  return kNaN;
}

const char* kNorms[] = {"L1", "L2", "L1_loc"};

// A finished point, stored so that a rerun can skip it: the assignments that
// made it (its fingerprint) and the numbers the tables need.
toml::table point_record(const SweepPoint& pt, const PointOutcome& o) {
  toml::table t;
  std::string fp;
  for (const auto& s : pt.sets) fp += s + ";";
  t.insert("fingerprint", fp);
  t.insert("h", o.h);
  t.insert("eps", o.eps);
  t.insert("kappa_prime", o.kappa_prime);
  t.insert("stable", o.stable);
  t.insert("reason", o.reason);
  if (o.result) {
    const auto& r = *o.result;
    t.insert("N", static_cast<int64_t>(r.particles));
    t.insert("mean_neighbours", r.mean_neighbours);
    t.insert("steps", static_cast<int64_t>(r.steps));
    t.insert("tau_min", r.tau_min);
    t.insert("tau_max", r.tau_max);
    t.insert("wall_seconds", r.wall_seconds);
    t.insert("cpu_seconds", r.cpu_seconds);
    t.insert("mass_defect", r.mass_final - r.mass_initial);
    t.insert("max_principle_violation", r.max_principle_violation);
    if (r.errors) {
      t.insert("L1", r.errors->l1);
      t.insert("L2", r.errors->l2);
      t.insert("Linf", r.errors->linf);
      t.insert("L1_loc", r.errors->l1_loc);
    }
  }
  return t;
}

std::optional<PointOutcome> read_point_record(const std::filesystem::path& file, const SweepPoint& pt) {
  if (!std::filesystem::exists(file)) return std::nullopt;
  toml::table t;
  try {
    t = toml::parse_file(file.string());
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged record is rerun
  }
  std::string fp;
  for (const auto& s : pt.sets) fp += s + ";";
  if (t["fingerprint"].value_or(std::string()) != fp) return std::nullopt;
  PointOutcome o;
  o.h = t["h"].value_or(kNaN);
  o.eps = t["eps"].value_or(kNaN);
  o.kappa_prime = t["kappa_prime"].value_or(kNaN);
  o.stable = t["stable"].value_or(false);
  o.reason = t["reason"].value_or(std::string());
  if (t.contains("N")) {
    RunResult r;
    r.particles = static_cast<std::size_t>(t["N"].value_or(int64_t{0}));
    r.mean_neighbours = t["mean_neighbours"].value_or(kNaN);
    r.steps = t["steps"].value_or(int64_t{0});
    r.tau_min = t["tau_min"].value_or(kNaN);
    r.tau_max = t["tau_max"].value_or(kNaN);
    r.wall_seconds = t["wall_seconds"].value_or(kNaN);
    r.cpu_seconds = t["cpu_seconds"].value_or(kNaN);
    r.mass_final = t["mass_defect"].value_or(kNaN);
    r.max_principle_violation = t["max_principle_violation"].value_or(kNaN);
    if (t.contains("L1")) {
      ErrorNorms e;
      e.l1 = t["L1"].value_or(kNaN);
      e.l2 = t["L2"].value_or(kNaN);
      e.linf = t["Linf"].value_or(kNaN);
      e.l1_loc = t["L1_loc"].value_or(kNaN);
      r.errors = e;
    }
    o.result = r;
  }
  return o;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  const auto tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

Study parse_study(toml::table table, const std::string& file) {
  Study s;
  s.file = file;
  const toml::node* sw = table.get("sweep");
  if (!sw || !sw->is_table()) throw SceneError(file + ": [sweep]: missing; a study file is a scene plus a [sweep] table");
  const toml::table t = *sw->as_table();
  table.erase("sweep");
  s.scene_table = table;
  for (const auto& [k, v] : t) {
    static const std::set<std::string> keys{"regime", "h", "eps0", "h0", "alpha", "kappa_ratio", "title"};
    if (!keys.count(std::string(k.str())))
      throw SceneError(file + ":" + std::to_string(v.source().begin.line) + ": [sweep] " + std::string(k.str()) +
                       ": unknown key (this section takes: regime h eps0 h0 alpha kappa_ratio title)");
  }
  s.regime = t["regime"].value_or(std::string());
  if (s.regime != "theory" && s.regime != "fixed-neighbours")
    sweep_fail(file, t.get("regime"), "regime", "\"theory\" or \"fixed-neighbours\"");
  const toml::node* hn = t.get("h");
  if (!hn || !hn->is_array() || hn->as_array()->empty()) sweep_fail(file, hn, "h", "a non-empty array of spacings > 0");
  for (const auto& e : *hn->as_array()) {
    if (!e.is_number() || !(e.value<double>().value() > 0.0)) sweep_fail(file, hn, "h", "a non-empty array of spacings > 0");
    s.h.push_back(e.value<double>().value());
  }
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
  s.kappa_ratio = sweep_number(t, file, "kappa_ratio", 0.0, "a number >= 0 (κ' = kappa_ratio ε)");
  if (!(s.kappa_ratio >= 0.0)) sweep_fail(file, t.get("kappa_ratio"), "kappa_ratio", "a number >= 0");
  s.title = t["title"].value_or(std::string());
  // Every point must be a valid scene: check them all before anything runs.
  sweep_points(s);
  return s;
}

Study load_study(const std::string& path, const std::vector<std::string>& overrides) {
  toml::table table;
  try {
    table = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << path << ":" << e.source().begin.line << ": not valid TOML: " << e.description();
    throw SceneError(m.str());
  }
  for (const auto& o : overrides) apply_override(table, o, path);
  return parse_study(std::move(table), path);
}

std::vector<SweepPoint> sweep_points(const Study& s) {
  std::vector<SweepPoint> pts;
  for (std::size_t i = 0; i < s.h.size(); ++i) {
    SweepPoint p;
    p.index = static_cast<int>(i);
    const double h = s.h[i];
    const double eps = s.eps0 * std::pow(h / s.h0, s.alpha);
    p.sets = {"discretization.h=" + exact_number(h), "discretization.eps=" + exact_number(eps),
              "discretization.kappa_prime=" + exact_number(s.kappa_ratio * eps)};
    toml::table t = s.scene_table;
    if (auto* d = t["discretization"].as_table()) d->erase("n_sph");
    for (const auto& a : p.sets) apply_override(t, a, s.file);
    p.scene = parse_scene(std::move(t), s.file);
    pts.push_back(std::move(p));
  }
  return pts;
}

SweepOutcome run_sweep(const Study& study, const SweepOptions& opt) {
  const auto points = sweep_points(study);
  SweepOutcome out;
  out.points.resize(points.size());
  std::filesystem::path dir;
  if (!opt.out_dir.empty()) {
    dir = opt.out_dir;
    std::filesystem::create_directories(dir / "points");
  }
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex io;
  std::vector<int> missing;
  auto worker = [&] {
    for (std::size_t i; (i = next++) < points.size();) {
      const auto& pt = points[i];
      const auto record = dir.empty() ? std::filesystem::path() : dir / "points" / ("point-" + std::to_string(i) + ".toml");
      if (opt.only_point >= 0 && static_cast<int>(i) != opt.only_point) continue;
      if (!dir.empty())
        if (auto old = read_point_record(record, pt)) {
          out.points[i] = *old;
          ++done;
          continue;
        }
      if (opt.collect_only) {
        std::lock_guard lock(io);
        missing.push_back(static_cast<int>(i));
        continue;
      }
      PointOutcome o;
      o.h = pt.scene.discretization.h;
      o.eps = pt.scene.discretization.eps;
      o.kappa_prime = pt.scene.discretization.kappa_prime;
      try {
        o.result = run_scene(pt.scene);
        o.result->x.clear(), o.result->w.clear(), o.result->u.clear(), o.result->u_exact.clear();
      } catch (const BlowUp& e) {
        o.stable = false;
        o.reason = e.what();
      }
      if (!dir.empty()) {
        std::ostringstream text;
        text << point_record(pt, o) << "\n";
        std::lock_guard lock(io);
        write_text(record, text.str());
      }
      out.points[i] = std::move(o);
      const std::size_t d = ++done;
      if (opt.progress) {
        std::lock_guard lock(io);
        std::cerr << "\r[" << d << "/" << points.size() << " points]" << std::flush;
      }
    }
  };
  const int jobs = std::max(1, std::min<int>(opt.jobs, static_cast<int>(points.size())));
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (opt.progress) std::cerr << "\r" << std::string(40, ' ') << "\r";
  if (!missing.empty()) {
    std::string m = "no finished record for point(s)";
    for (int i : missing) m += " " + std::to_string(i);
    throw MissingPoints(m + " in " + opt.out_dir + "/points");
  }

  for (const char* norm : kNorms)
    for (const char* against : {"h", "eps"}) {
      Rate r;
      r.norm = norm;
      r.against = against;
      std::vector<double> x, e;
      for (const auto& p : out.points) {
        x.push_back(std::string(against) == "h" ? p.h : p.eps);
        e.push_back(norm_value(p, norm));
      }
      r.successive.push_back(kNaN);
      for (std::size_t i = 1; i < x.size(); ++i)
        r.successive.push_back(std::log(e[i] / e[i - 1]) / std::log(x[i] / x[i - 1]));
      fit_slope(x, e, r.slope, r.ci95);
      out.rates.push_back(r);
    }
  return out;
}

namespace {
std::string regime_line(const Study& s) {
  std::ostringstream m;
  if (s.regime == "theory")
    m << "regime theory: ε = " << s.eps0 << " (h/" << s.h0 << ")^" << s.alpha << ", h/ε² → 0";
  else
    m << "regime fixed-neighbours: ε = " << s.eps0 << " h/" << s.h0 << " (ε/h = " << s.eps0 / s.h0 << ")";
  m << "; κ' = " << s.kappa_ratio << " ε";
  return m.str();
}
const Rate* find_rate(const SweepOutcome& o, const std::string& norm, const std::string& against) {
  for (const auto& r : o.rates)
    if (r.norm == norm && r.against == against) return &r;
  return nullptr;
}
}  // namespace

std::string sweep_table_markdown(const Study& s, const SweepOutcome& o) {
  std::ostringstream m;
  if (!s.title.empty()) m << "### " << s.title << "\n\n";
  m << regime_line(s) << "\n\n";
  m << "| h | ε | κ' | τ_min | h/ε² | ε/√τ | κ'/ε | N | neighbours | steps | wall s | cpu s | L¹ | rate(h) | rate(ε) | L² | L¹_loc |\n";
  m << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const Rate* rh = find_rate(o, "L1", "h");
  const Rate* re = find_rate(o, "L1", "eps");
  for (std::size_t i = 0; i < o.points.size(); ++i) {
    const auto& p = o.points[i];
    m << "| " << fmt(p.h) << " | " << fmt(p.eps) << " | " << fmt(p.kappa_prime) << " | ";
    if (!p.stable || !p.result) {
      m << "unstable: " << p.reason << " |||||||||||||\n";
      continue;
    }
    const auto& r = *p.result;
    m << fmt(r.tau_min) << " | " << fmt(p.h / (p.eps * p.eps)) << " | " << fmt(p.eps / std::sqrt(r.tau_min)) << " | "
      << fmt(p.kappa_prime / p.eps) << " | " << r.particles << " | " << fmt(r.mean_neighbours, 3) << " | "
      << r.steps << " | " << fmt(r.wall_seconds, 3) << " | " << fmt(r.cpu_seconds, 3) << " | "
      << fmt(norm_value(p, "L1")) << " | " << fmt(rh->successive[i], 3) << " | " << fmt(re->successive[i], 3)
      << " | " << fmt(norm_value(p, "L2")) << " | " << fmt(norm_value(p, "L1_loc")) << " |\n";
  }
  m << "\nleast-squares rates (± 95%):";
  for (const auto& r : o.rates)
    m << " " << r.norm << " vs " << r.against << " " << fmt(r.slope, 3) << " ± " << fmt(r.ci95, 2) << ";";
  m << "\n";
  return m.str();
}

void write_sweep_outputs(const Study& s, const SweepOutcome& o, const std::string& dir_name) {
  const std::filesystem::path dir(dir_name);
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  csv << std::setprecision(10);
  csv << "index,h,eps,kappa_prime,tau_min,tau_max,h_over_eps2,eps_over_sqrt_tau,kappa_over_eps,N,mean_neighbours,steps,"
         "wall_seconds,cpu_seconds,L1,L2,Linf,L1_loc,mass_defect,max_principle_violation,status\n";
  for (std::size_t i = 0; i < o.points.size(); ++i) {
    const auto& p = o.points[i];
    csv << i << "," << p.h << "," << p.eps << "," << p.kappa_prime << ",";
    if (!p.stable || !p.result) {
      std::string reason = p.reason;
      for (char& c : reason) if (c == ',' || c == '"') c = ';';
      csv << ",,,,,,,,,,,,,,,,\"unstable: " << reason << "\"\n";
      continue;
    }
    const auto& r = *p.result;
    const auto& e = r.errors ? *r.errors : ErrorNorms{kNaN, kNaN, kNaN, kNaN, kNaN, 0.0};
    csv << r.tau_min << "," << r.tau_max << "," << p.h / (p.eps * p.eps) << "," << p.eps / std::sqrt(r.tau_min) << ","
        << p.kappa_prime / p.eps << "," << r.particles << "," << r.mean_neighbours << "," << r.steps << ","
        << r.wall_seconds << "," << r.cpu_seconds << "," << e.l1 << "," << e.l2 << "," << e.linf << "," << e.l1_loc
        << "," << (r.mass_final - r.mass_initial) << "," << r.max_principle_violation << ",ok\n";
  }
  write_text(dir / "errors.csv", csv.str());
  std::ostringstream rates;
  rates << std::setprecision(6) << "norm,against,point,rate\n";
  for (const auto& r : o.rates) {
    for (std::size_t i = 1; i < r.successive.size(); ++i)
      rates << r.norm << "," << r.against << "," << i << "," << r.successive[i] << "\n";
    rates << r.norm << "," << r.against << ",lsq," << r.slope << "\n";
    rates << r.norm << "," << r.against << ",lsq_ci95," << r.ci95 << "\n";
  }
  write_text(dir / "rates.csv", rates.str());
  write_text(dir / "table.md", sweep_table_markdown(s, o));
  // booktabs table of the main columns.
  std::ostringstream tex;
  const Rate* rh = find_rate(o, "L1", "h");
  tex << "% " << regime_line(s) << "\n\\begin{tabular}{rrrrrrrr}\n\\toprule\n"
      << "$h$ & $\\varepsilon$ & $h/\\varepsilon^2$ & $N$ & steps & CPU s & $L^1$ error & rate \\\\\n\\midrule\n";
  for (std::size_t i = 0; i < o.points.size(); ++i) {
    const auto& p = o.points[i];
    if (!p.stable || !p.result) {
      tex << fmt(p.h) << " & " << fmt(p.eps) << " & \\multicolumn{6}{l}{unstable} \\\\\n";
      continue;
    }
    tex << fmt(p.h) << " & " << fmt(p.eps) << " & " << fmt(p.h / (p.eps * p.eps)) << " & " << p.result->particles
        << " & " << p.result->steps << " & " << fmt(p.result->cpu_seconds, 3) << " & " << fmt(norm_value(p, "L1"))
        << " & " << fmt(rh->successive[i], 3) << " \\\\\n";
  }
  tex << "\\bottomrule\n\\end{tabular}\n";
  write_text(dir / "table.tex", tex.str());
  JsonObject prov;
  std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  std::ostringstream scene;
  scene << s.scene_table;
  prov.str("study", s.file).str("git_commit", std::string(SPHCONV_GIT_COMMIT) + " (at configure time)").str("build", SPHCONV_BUILD_INFO)
      .integer("threads", 1).str("date", date).str("regime", regime_line(s)).str("scene", scene.str());
  write_text(dir / "provenance.json", prov.dump() + "\n");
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
