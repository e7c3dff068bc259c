// The tables of a sweep: errors.csv (one row per point), rates.csv (the rate
// between successive points), fits.csv (the least-squares rates), table.md,
// table.tex (booktabs, one article column), table-wide.tex (every column, for
// a full-width or landscape table) and provenance.json.  Every row carries the
// regime's quantities h/ε², ε/√τ and κ'/ε, so a reader sees whether they go to 0.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>

#include "lib/harness/atomic_file.hpp"
#include "lib/harness/build_identity.hpp"
#include "lib/harness/json.hpp"
#include "lib/harness/provenance.hpp"
#include "lib/harness/sweep.hpp"


namespace sphconv {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(double v, int digits = 4) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}


// An error value for the tables: "round-off" below kRoundOffError or negative.
std::string fmt_error(double v, int digits = 4) { return at_round_off(v) ? "round-off" : fmt(v, digits); }

const Rate* find_rate(const SweepOutcome& o, const std::string& norm, const std::string& against) {
  for (const auto& r : o.rates)
    if (r.norm == norm && r.against == against) return &r;
  return nullptr;
}

std::string axis_symbol(const std::string& a) {
  if (a == "eps") return "ε";
  if (a == "kappa_ratio") return "κ'/ε";
  return a;
}

double norm_of(const PointOutcome& p, const std::string& norm) {
  if (!p.stable || !p.result || !p.result->errors) return kNaN;
  const auto& e = *p.result->errors;
  if (norm == "L1") return e.l1;
  if (norm == "L2") return e.l2;
  if (norm == "Linf") return e.linf;
  if (norm == "L1_loc_spacetime") return p.result->l1_loc_spacetime;
  return e.l1_loc;
}

// A reason as one CSV field: no comma, quote or newline (the plot scripts
// split errors.csv on commas with awk).
std::string one_line(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '"' || c == '|' || c == '\n') c = ';';
  return s;
}

// A reason in a Markdown table cell: | escaped, newlines as spaces.
std::string markdown_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else out += c == '\n' ? ' ' : c;
  }
  return out;
}

// A map axis in TeX.
std::string tex_axis(const std::string& a) {
  if (a == "cfl") return "CFL";
  if (a == "eps_over_h") return "$\\varepsilon/h$";
  if (a == "kappa_over_eps") return "$\\kappa'/\\varepsilon$";
  std::string key = a.substr(a.rfind('.') + 1);
  for (std::size_t at; (at = key.find('_')) != std::string::npos;) key.replace(at, 1, " ");
  return key;
}

// booktabs.  The narrow table fits one article column: h, ε, h/ε², the
// headline error and its rates in h and in ε (along h), or the swept
// parameter and the error (one-parameter sweeps).  The wide one adds τ,
// ε/√τ, κ'/ε, N, steps and CPU seconds.
std::string sweep_table_tex(const Study& s, const SweepOutcome& o, bool wide) {
  const std::string tex_norm = s.norm == "L1"       ? "$L^1$"
                               : s.norm == "L2"     ? "$L^2$"
                               : s.norm == "L1_loc" ? "$L^1_{\\mathrm{loc}}$"
                                                    : "$L^1(K_\\delta \\times [t_0, T])$";
  const auto axes = s.rate_axes();
  const std::string swept = s.swept_axis();
  struct Column {
    std::string head;
    std::function<std::string(const PointOutcome&, std::size_t)> cell;
  };
  std::vector<Column> point_columns, run_columns;
  point_columns.push_back({"$h$", [](const PointOutcome& p, std::size_t) { return fmt(p.h, 3); }});
  point_columns.push_back({"$\\varepsilon$", [](const PointOutcome& p, std::size_t) { return fmt(p.eps, 3); }});
  if (swept == "kappa_ratio")
    point_columns.push_back({"$\\kappa'/\\varepsilon$", [](const PointOutcome& p, std::size_t) { return fmt(p.kappa_prime / p.eps, 3); }});
  if (swept == "cfl") point_columns.push_back({"CFL", [](const PointOutcome& p, std::size_t) { return fmt(p.cfl, 3); }});
  if (s.is_map()) {
    point_columns.push_back({tex_axis(s.map_x), [](const PointOutcome& p, std::size_t) { return fmt(p.map_x, 3); }});
    point_columns.push_back({tex_axis(s.map_y), [](const PointOutcome& p, std::size_t) { return fmt(p.map_y, 3); }});
    run_columns.push_back({"class", [](const PointOutcome& p, std::size_t) { return stability_class(p); }});
    run_columns.push_back({"excess", [](const PointOutcome& p, std::size_t) { return fmt(class_excess(*p.result), 2); }});
  }
  point_columns.push_back({"$h/\\varepsilon^2$", [](const PointOutcome& p, std::size_t) { return fmt(p.h / (p.regime_eps() * p.regime_eps()), 3); }});
  if (wide) {
    point_columns.push_back({"$\\tau$", [](const PointOutcome& p, std::size_t) { return fmt(p.tau(), 3); }});
    point_columns.push_back({"$\\varepsilon/\\sqrt{\\tau}$", [](const PointOutcome& p, std::size_t) { return fmt(p.eps / std::sqrt(p.tau()), 3); }});
    if (swept != "kappa_ratio")
      point_columns.push_back({"$\\kappa'/\\varepsilon$", [](const PointOutcome& p, std::size_t) { return fmt(p.kappa_prime / p.eps, 3); }});
    run_columns.push_back({"$N$", [](const PointOutcome& p, std::size_t) { return std::to_string(p.result->particles); }});
    run_columns.push_back({"steps", [](const PointOutcome& p, std::size_t) { return std::to_string(p.result->steps); }});
    run_columns.push_back({"CPU s", [](const PointOutcome& p, std::size_t) { return fmt(p.result->cpu_seconds, 3); }});
  }
  run_columns.push_back({tex_norm, [&](const PointOutcome& p, std::size_t) { return fmt_error(norm_of(p, s.norm), 3); }});
  for (const auto& a : axes) {
    const Rate* rate = find_rate(o, s.norm, a);
    run_columns.push_back({a == "h" ? "rate $h$" : "rate $\\varepsilon$",
                           [rate](const PointOutcome&, std::size_t i) { return fmt(rate->successive[i], 3); }});
  }
  const std::size_t columns = point_columns.size() + run_columns.size();
  std::ostringstream tex;
  tex << "% " << regime_line(s) << "\n% " << tex_norm << " error at t_end" << (wide ? "" : "; table-wide.tex has every column")
      << "\n\\begin{tabular}{" << std::string(columns, 'r') << "}\n\\toprule\n";
  for (std::size_t c = 0; c < columns; ++c)
    tex << (c ? " & " : "") << (c < point_columns.size() ? point_columns[c].head : run_columns[c - point_columns.size()].head);
  tex << " \\\\\n\\midrule\n";
  for (std::size_t i = 0; i < o.points.size(); ++i) {
    const auto& p = o.points[i];
    for (std::size_t c = 0; c < point_columns.size(); ++c) tex << (c ? " & " : "") << point_columns[c].cell(p, i);
    if (!p.stable || !p.result) {
      tex << " & \\multicolumn{" << run_columns.size() << "}{l}{"
          << (p.failed ? std::string("failed") : "unstable at step " + std::to_string(p.unstable_step)) << "} \\\\\n";
      continue;
    }
    for (const auto& col : run_columns) tex << " & " << col.cell(p, i);
    tex << " \\\\\n";
  }
  tex << "\\midrule\n\\multicolumn{" << columns << "}{l}{";
  if (axes.empty()) {
    tex << (s.is_map() ? "no rate: a stability map" : "no rate: a one-parameter sweep");
  } else {
    tex << "least squares:";
    for (std::size_t k = 0; k < axes.size(); ++k) {
      const Rate* rate = find_rate(o, s.norm, axes[k]);
      tex << (k ? "," : "") << " " << (axes[k] == "h" ? "$h$" : "$\\varepsilon$") << " " << fmt(rate->slope, 3)
          << " $\\pm$ " << fmt(rate->ci95, 2);
    }
    tex << " (95\\%)";
  }
  tex << "} \\\\\n\\bottomrule\n\\end{tabular}\n";
  // "–" (no value) as the TeX en-dash, so the body is ASCII.
  std::string tex_text = tex.str();
  const auto body = tex_text.find("\\begin");
  for (std::size_t at; (at = tex_text.find("–", body)) != std::string::npos;) tex_text.replace(at, std::string("–").size(), "--");
  return tex_text;
}

}  // namespace

std::string regime_line(const Study& s) {
  std::ostringstream m;
  m << std::setprecision(6);
  if (s.regime == "theory")
    m << "regime theory: ε = " << s.eps0 << " (h/" << s.h0 << ")^" << s.alpha << ", h/ε² → 0";
  else if (s.regime == "fixed-neighbours")
    m << "regime fixed-neighbours: ε = " << s.eps0 << " h/" << s.h0 << " (ε/h = " << s.eps0 / s.h0 << ")";
  else if (s.regime == "h-alone")
    m << "regime h-alone: h swept alone, scheme " << s.scheme
      << (s.scheme == "sph" ? ", ε = " + fmt(s.eps0, 6) + " and κ' those of the scene" : "");
  else if (s.regime == "eps-alone")
    m << "one-parameter sweep eps-alone: ε swept at fixed h = " << s.h0;
  else if (s.regime == "kappa-alone")
    m << "one-parameter sweep kappa-alone: κ'/ε swept at fixed h = " << s.h0 << ", ε = " << s.eps0;
  else if (s.is_map())
    m << "stability map: " << s.map_x << " (x) × " << s.map_y << " (y) at h = " << s.h0
      << (s.scheme == "sph" ? ", ε = " + fmt(s.eps0, 6) : ", scheme " + s.scheme) << " unless an axis sets them";
  else if (s.scheme != "sph")
    m << "one-parameter sweep cfl-alone: the CFL number swept at fixed h = " << s.h0 << ", scheme " << s.scheme;
  else
    m << "one-parameter sweep cfl-alone: the CFL number swept at fixed h = " << s.h0 << ", ε = " << s.eps0;
  if (s.regime != "kappa-alone" && s.regime != "h-alone" && s.scheme == "sph") m << "; κ' = " << s.kappa_ratio << " ε";
  if (s.spacetime_snapshots)
    m << "; space–time L¹_loc on K_δ × [" << s.spacetime_t0 << ", T] from " << s.spacetime_snapshots << " snapshots + t_end (trapezoid)";
  if (s.schedule)
    m << "; time-step schedule τ = " << s.schedule->tau0 << " (ε/" << s.eps0 << ")^" << s.schedule->gamma
      << (s.schedule->gamma > 2.0 ? " (γ > 2: ε/√τ grows as ε → 0)" : s.schedule->gamma == 2.0 ? " (γ = 2: ε/√τ constant)" : "");
  else if (s.is_map() && (s.map_x == "eps_over_sqrt_tau" || s.map_y == "eps_over_sqrt_tau"))
    m << "; a fixed τ = (ε / (ε/√τ))² at each point (not the CFL step)";
  else if (s.is_map() && (s.map_x == "discretization.tau" || s.map_y == "discretization.tau"))
    m << "; a fixed τ at each point (not the CFL step)";
  else if (const double tau = s.scene_table["discretization"]["tau"].value_or(0.0); tau > 0.0)
    m << "; a fixed τ = " << tau << " of the scene (not the CFL step)";
  else if (s.regime != "cfl-alone")
    m << "; τ from the CFL number of the scene";
  return m.str();
}

std::string sweep_table_markdown(const Study& s, const SweepOutcome& o) {
  std::ostringstream m;
  if (!s.title.empty()) m << "### " << s.title << "\n\n";
  m << regime_line(s) << "\n\n";
  const auto axes = s.rate_axes();
  const std::string headline = s.norm == "L1" ? "L¹" : s.norm == "L2" ? "L²" : s.norm == "L1_loc" ? "L¹_loc" : "L¹_loc(K_δ×[t0,T])";
  const bool st = s.spacetime_snapshots > 0;
  // A map's extra columns: under a fixed τ the CFL number the run reached
  // (the largest max_k τ (θ_k + ΣΓ_kl) C_k of (54): the theorem needs ≤ 1);
  // with moving particles the extremes of w_k(t)/w_k(0) and the excess of ũ
  // the class is judged on (stability_class).
  bool fixed_tau = false, moving = false;
  for (const auto& p : o.points) {
    fixed_tau = fixed_tau || (s.is_map() && std::isfinite(p.tau_fixed));
    moving = moving || (s.is_map() && p.result && std::isfinite(p.result->convex_step_violation));
  }
  // A variable smoothing length: ε_k's min / mean / max and the neighbour
  // counts' min / max (h/ε² is then h/min ε_k²).
  bool variable = false;
  for (const auto& p : o.points) variable = variable || p.variable_smoothing();
  const std::size_t extra = (fixed_tau ? 1 : 0) + (moving ? 3 : 0) + (variable ? 5 : 0);
  m << "| scheme | h | ε | κ' | cfl | τ | h/ε² | ε/√τ | κ'/ε | N | neighbours | steps | wall s | CPU s | L¹ | L² | L¹_loc |";
  if (st) m << " L¹_loc(K_δ×[t0,T]) |";
  if (fixed_tau) m << " CFL reached |";
  if (moving) m << " min w(t)/w(0) | max w(t)/w(0) | excess of ũ |";
  if (variable) m << " min ε_k | mean ε_k | max ε_k | min neighbours | max neighbours |";
  for (const auto& a : axes) m << " rate " << headline << "(" << axis_symbol(a) << ") |";
  m << "\n|";
  for (std::size_t c = 0; c < 17 + axes.size() + st + extra; ++c) m << "---|";
  m << "\n";
  for (std::size_t i = 0; i < o.points.size(); ++i) {
    const auto& p = o.points[i];
    const double tau = p.tau();
    m << "| " << p.scheme << " | " << fmt(p.h) << " | " << fmt(p.eps) << " | " << fmt(p.kappa_prime) << " | " << fmt(p.cfl) << " | "
      << fmt(tau) << " | " << fmt(p.h / (p.regime_eps() * p.regime_eps())) << " | " << fmt(p.eps / std::sqrt(tau)) << " | "
      << fmt(p.kappa_prime / p.eps) << " | ";
    if (!p.stable || !p.result) {
      if (p.failed) m << "**failed**: " << markdown_cell(p.reason) << " |";
      else m << "**unstable** at step " << p.unstable_step << ": " << markdown_cell(p.reason) << " |";
      for (std::size_t c = 0; c < 7 + axes.size() + st + extra; ++c) m << " |";
      m << "\n";
      continue;
    }
    const auto& r = *p.result;
    m << r.particles << " | " << fmt(r.mean_neighbours, 3) << " | " << r.steps << " | " << fmt(r.wall_seconds, 3)
      << " | " << fmt(r.cpu_seconds, 3) << " | " << fmt_error(norm_of(p, "L1")) << " | " << fmt_error(norm_of(p, "L2")) << " | "
      << fmt_error(norm_of(p, "L1_loc")) << " |";
    if (st) m << " " << fmt_error(norm_of(p, "L1_loc_spacetime")) << " |";
    if (fixed_tau) m << " " << fmt(r.cfl_max, 3) << " |";
    if (moving)
      m << " " << fmt(r.w_ratio_min, 3) << " | " << fmt(r.w_ratio_max, 3) << " | " << fmt(r.convex_step_violation, 2) << " |";
    if (variable)
      m << " " << fmt(r.eps_min, 4) << " | " << fmt(r.eps_mean, 4) << " | " << fmt(r.eps_max, 4) << " | " << r.min_neighbours
        << " | " << r.max_neighbours << " |";
    for (const auto& a : axes) m << " " << fmt(find_rate(o, s.norm, a)->successive[i], 3) << " |";
    m << "\n";
  }
  if (variable)
    m << "\nvariable smoothing length: ε is the nominal h (n_sph/ω_d)^{1/d}; h/ε² uses min ε_k (the smallest over the run), "
         "the mean ε_k is that of the final particles; neighbours: pairs within their support, final particles.\n";
  if (axes.empty()) {
    m << "\nno rate: a " << (s.is_map() ? "stability map" : "one-parameter sweep")
      << " is not a refinement path, and its error need not be a power of the swept parameter.\n";
  } else {
    m << "\nleast-squares rates (± 95% CI):";
    for (const auto& r : o.rates)
      m << " " << r.norm << " vs " << axis_symbol(r.against) << " " << fmt(r.slope, 3) << " ± " << fmt(r.ci95, 2) << ";";
    m << "\n";
  }
  if (s.is_map()) {
    // The map itself: y down the rows, x along the columns.
    const std::size_t nx = s.map_x_values.size();
    if (moving)
      m << "\nmoving particles: u follows w(0)/w(t) and leaves the data's bounds by design; the class is judged on the "
           "convex part ũ of each step (before the weight ratio), against that step's bounds [min(uⁿ, bⁿ), max(uⁿ, bⁿ)], "
           "to " << kExcessRoundOff << " × max(1, the data range, the range of u at t_end).\n";
    m << "\nstability map (bounded: the bounds of (75 i) kept to " << kExcessRoundOff
      << " × the data range; violating: bounded by 10 M but outside them, with the largest excess; blown up: "
         "|u| > 10 M or the quadrature lost, with the step):\n\n| " << s.map_y << " \\ " << s.map_x << " |";
    for (double x : s.map_x_values) m << " " << fmt(x) << " |";
    m << "\n|---|";
    for (std::size_t c = 0; c < nx; ++c) m << "---|";
    m << "\n";
    for (std::size_t row = 0; row < s.map_y_values.size(); ++row) {
      m << "| " << fmt(s.map_y_values[row]) << " |";
      for (std::size_t c = 0; c < nx; ++c) {
        const std::size_t i = row * nx + c;
        if (i >= o.points.size()) { m << " |"; continue; }
        const auto& p = o.points[i];
        const std::string k = stability_class(p);
        if (k == "violating") m << " violating " << fmt(class_excess(*p.result), 2) << " |";
        else if (k == "blown-up") m << " blown up (step " << p.unstable_step << ") |";
        else m << " " << k << " |";
      }
      m << "\n";
    }
    // The mass defect of each point (27): Σ w u at t_end − Σ w u at 0 + the
    // discrete boundary outflow, which is round-off for every conservative
    // step whatever its stability, until the run blows up.
    m << "\nmass defect |M(t_end) − M(0) + boundary outflow| (M = Σ_k w_k u_k; – where the run blew up):\n\n| "
      << s.map_y << " \\ " << s.map_x << " |";
    for (double x : s.map_x_values) m << " " << fmt(x) << " |";
    m << "\n|---|";
    for (std::size_t c = 0; c < nx; ++c) m << "---|";
    m << "\n";
    for (std::size_t row = 0; row < s.map_y_values.size(); ++row) {
      m << "| " << fmt(s.map_y_values[row]) << " |";
      for (std::size_t c = 0; c < nx; ++c) {
        const std::size_t i = row * nx + c;
        if (i >= o.points.size() || !o.points[i].result) { m << " – |"; continue; }
        const auto& r = *o.points[i].result;
        m << " " << fmt(std::abs(r.mass_final - r.mass_initial + r.boundary_outflow), 2) << " |";
      }
      m << "\n";
    }
  }
  bool round_off = false;
  for (const auto& p : o.points)
    for (const char* n : {"L1", "L2", "L1_loc"}) round_off = round_off || at_round_off(norm_of(p, n));
  if (round_off)
    m << "\nround-off: an error below " << kRoundOffError << " or negative (errors.csv has the value); never fitted.\n";
  return m.str();
}

void write_sweep_outputs(const Study& s, const SweepOutcome& o, const std::string& dir_name) {
  const std::filesystem::path dir(dir_name);
  std::filesystem::create_directories(dir);
  // The point's columns (12), the run's (N … boundary_terms), the outcome's (3).
  const std::string point_columns =
      "index,h,eps,kappa_prime,cfl,tau,tau_min,tau_max,h_over_eps2,eps_over_sqrt_tau,kappa_over_eps,scheme";
  const std::string run_columns =
      "N,mean_neighbours,min_neighbours,max_neighbours,steps,cfl_number_max,wall_seconds,cpu_seconds,"
      "setup_seconds,stepping_seconds,norms_seconds,"
      "L1,L2,Linf,L1_loc,L1_strip,L1_loc_spacetime,mass_defect,max_principle_violation,max_principle_step_violation,"
      "mass_balance_defect,equilibrium_defect,boundary_terms,quadrature_loss,w_ratio_min,w_ratio_max";
  // A point without a run leaves the run's columns empty.
  const std::string empty_run_columns(std::count(run_columns.begin(), run_columns.end(), ',') + 1, ',');
  std::ostringstream csv;
  // A variable smoothing length: ε_k's extremes and mean, the clamped count
  // and h/mean ε_k² end its rows (h_over_eps2 is then h/min ε_k²).
  bool variable = false;
  for (const auto& p : o.points) variable = variable || p.variable_smoothing();
  auto variable_columns = [&](const PointOutcome& p) {
    if (!variable) return std::string();
    if (!p.variable_smoothing()) return std::string(",,,,,");
    const RunResult& r = *p.result;
    return "," + csv_number(r.eps_min) + "," + csv_number(r.eps_mean) + "," + csv_number(r.eps_max) + "," +
           std::to_string(r.eps_clamped) + "," + csv_number(p.h / (r.eps_mean * r.eps_mean));
  };
  csv << point_columns << "," << run_columns << ",status,unstable_step,reason"
      << (s.is_map() ? ",map_x,map_y,class,class_excess" : "")
      << (variable ? ",eps_min,eps_mean,eps_max,eps_clamped,h_over_eps_mean2" : "") << "\n";
  // A map's axis values, the point's class (stability_class) and the excess
  // it was judged on (class_excess: of ũ for moving particles) end its rows.
  auto map_columns = [&](const PointOutcome& p) {
    return s.is_map() ? "," + csv_number(p.map_x) + "," + csv_number(p.map_y) + "," + stability_class(p) + "," +
                            (p.stable && p.result ? csv_number(class_excess(*p.result)) : std::string())
                      : std::string();
  };
  for (std::size_t i = 0; i < o.points.size(); ++i) {
    const auto& p = o.points[i];
    const double tau = p.tau();
    csv << i << "," << csv_number(p.h) << "," << csv_number(p.eps) << "," << csv_number(p.kappa_prime) << ","
        << csv_number(p.cfl) << "," << csv_number(tau) << ",";
    const bool ok = p.stable && p.result;
    const RunResult r = ok ? *p.result : RunResult{};
    csv << (ok ? csv_number(r.tau_min) : "") << "," << (ok ? csv_number(r.tau_max) : "") << ","
        << csv_number(p.h / (p.regime_eps() * p.regime_eps())) << "," << csv_number(p.eps / std::sqrt(tau)) << ","
        << csv_number(p.kappa_prime / p.eps) << "," << p.scheme << ",";
    if (!ok) {
      csv << empty_run_columns << (p.failed ? "failed," : "unstable,") << (p.failed ? "" : std::to_string(p.unstable_step))
          << ",\"" << one_line(p.reason) << "\"" << map_columns(p) << variable_columns(p) << "\n";
      continue;
    }
    csv << r.particles << "," << csv_number(r.mean_neighbours) << "," << r.min_neighbours << "," << r.max_neighbours
        << "," << r.steps << "," << csv_number(r.cfl_max) << "," << csv_number(r.wall_seconds) << ","
        << csv_number(r.cpu_seconds) << "," << csv_number(r.setup_seconds) << "," << csv_number(r.stepping_seconds) << ","
        << csv_number(r.norms_seconds) << "," << csv_number(norm_of(p, "L1")) << "," << csv_number(norm_of(p, "L2"))
        << "," << csv_number(norm_of(p, "Linf")) << "," << csv_number(norm_of(p, "L1_loc")) << ","
        << csv_number(norm_of(p, "L1") - norm_of(p, "L1_loc")) << "," << csv_number(norm_of(p, "L1_loc_spacetime")) << ","
        << csv_number(r.mass_final - r.mass_initial)
        << "," << csv_number(r.max_principle_violation) << "," << csv_number(r.max_principle_step_violation) << ","
        << csv_number(r.mass_final - r.mass_initial + r.boundary_outflow) << "," << csv_number(r.equilibrium_defect)
        << "," << r.boundary_terms << "," << csv_number(r.quadrature_loss) << "," << csv_number(r.w_ratio_min) << ","
        << csv_number(r.w_ratio_max) << ",ok,," << map_columns(p) << variable_columns(p) << "\n";
  }
  write_file_atomically(dir / "errors.csv", csv.str());

  // One kind of row per file: rates.csv the rate between points i−1 and i,
  // fits.csv the least-squares rate with its 95% half-width and point count.
  std::ostringstream rates, fits;
  rates << std::setprecision(6) << "norm,against,from_point,to_point,rate\n";
  fits << "norm,against,slope,ci95,points\n";
  for (const auto& r : o.rates) {
    for (std::size_t i = 1; i < r.successive.size(); ++i)
      rates << r.norm << "," << r.against << "," << i - 1 << "," << i << "," << csv_number(r.successive[i]) << "\n";
    fits << r.norm << "," << r.against << "," << csv_number(r.slope) << "," << csv_number(r.ci95) << "," << r.fitted << "\n";
  }
  write_file_atomically(dir / "rates.csv", rates.str());
  write_file_atomically(dir / "fits.csv", fits.str());
  write_file_atomically(dir / "table.md", sweep_table_markdown(s, o));

  write_file_atomically(dir / "table.tex", sweep_table_tex(s, o, false));
  write_file_atomically(dir / "table-wide.tex", sweep_table_tex(s, o, true));

  Json prov;
  std::ostringstream scene;
  scene << s.scene_table;
  // Points reused from another binary's records (--reuse-stale): listed with
  // the identity that computed them, so the numbers are not credited to this build.
  Json stale = Json::array();
  for (std::size_t i = 0; i < o.points.size(); ++i)
    if (o.points[i].stale) stale.push_back(Json{{"point", i}, {"binary", o.points[i].binary}});
  // Every point's resolved scene (its record's fingerprint), in point order.
  Json points = Json::array();
  for (std::size_t i = 0; i < o.points.size(); ++i)
    points.push_back(Json{{"point", i},
                          {"resolved_scene", o.points[i].fingerprint},
                          {"binary", o.points[i].binary},
                          {"computed", o.points[i].origin ? origin_json(*o.points[i].origin)
                                                          : Json("not recorded (a record written before records kept it)")}});
  prov["study"] = s.file;
  // The run-time provenance (lib/harness/provenance.hpp): the commit and dirty flag
  // of the source tree when the tables were written, the build, the machine
  // and this command; then the identity the points were compared with.
  add_provenance(prov, o.command_line);
  prov["build"] = build_info();
  prov["binary"] = o.binary;
  prov["reuse_stale"] = o.reuse_stale;
  prov["stale_points_reused"] = stale.size();
  prov["stale_points"] = stale;
  prov["jobs"] = o.jobs;
  prov["regime"] = regime_line(s);
  prov["scene"] = scene.str();
  prov["points"] = points;
  write_file_atomically(dir / "provenance.json", json_text(prov) + "\n");
}

}  // namespace sphconv
