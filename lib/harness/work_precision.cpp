#include "lib/harness/work_precision.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "lib/harness/sweep.hpp"

namespace sphconv {

namespace {

// errors.csv is written by lib/harness/sweep_output.cpp: comma-separated, a header
// row, and only the reason column quoted (its commas replaced), so a split
// on commas outside quotes reads it.  Written here because no library of the
// project's reads CSV.
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) out.emplace_back();
    else out.back() += c;
  }
  return out;
}

double number_or_nan(const std::string& s) {
  if (s.empty()) return std::nan("");
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    return used == s.size() ? v : std::nan("");
  } catch (const std::exception&) {
    return std::nan("");
  }
}

std::string fmt(double v, int digits = 3) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

bool is_fv(const WorkPrecisionCurve& c) { return c.scheme.rfind("fv", 0) == 0; }

}  // namespace

WorkPrecisionCurve read_work_precision_curve(const std::string& dir, const std::string& name, const std::string& norm) {
  const std::filesystem::path file = std::filesystem::path(dir) / "errors.csv";
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read (run the study first)");
  std::string line;
  std::getline(in, line);
  const auto header = split_csv_line(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  for (const std::string& need : std::vector<std::string>{"index", "h", "scheme", "cpu_seconds", "norms_seconds", "status", norm})
    if (!column.count(need))
      throw std::runtime_error(file.string() + ": no column " + need + " (expected an errors.csv of `sphconv sweep`)");
  WorkPrecisionCurve c;
  c.name = name;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto row = split_csv_line(line);
    if (row.size() < header.size()) throw std::runtime_error(file.string() + ": a row with fewer columns than the header");
    if (c.scheme.empty()) c.scheme = row[column["scheme"]];
    const double error = number_or_nan(row[column[norm]]);
    if (row[column["status"]] != "ok" || !std::isfinite(error) || at_round_off(error)) {
      ++c.skipped;
      continue;
    }
    WorkPrecisionPoint p;
    p.index = static_cast<int>(number_or_nan(row[column["index"]]));
    p.h = number_or_nan(row[column["h"]]);
    p.norms_seconds = number_or_nan(row[column["norms_seconds"]]);
    p.solver_seconds = number_or_nan(row[column["cpu_seconds"]]) - p.norms_seconds;
    if (!std::isfinite(p.solver_seconds) || !(p.norms_seconds >= 0.0))
      throw std::runtime_error(file.string() + ": point " + row[column["index"]] +
                               " has no cpu_seconds / norms_seconds (a record from before the CPU split: rerun the study)");
    p.error = error;
    c.points.push_back(p);
  }
  std::sort(c.points.begin(), c.points.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
  return c;
}

std::optional<double> seconds_at_error(const WorkPrecisionCurve& c, double target, bool* at_first) {
  if (at_first) *at_first = false;
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    const auto& b = c.points[i];
    if (b.error > target) continue;
    if (i == 0) {
      if (at_first) *at_first = true;
      return b.solver_seconds;
    }
    const auto& a = c.points[i - 1];
    // log s linear in log e between a (above the target) and b (at or below).
    const double f = std::log(target / a.error) / std::log(b.error / a.error);
    return std::exp(std::log(a.solver_seconds) + f * std::log(b.solver_seconds / a.solver_seconds));
  }
  return std::nullopt;
}

void mark_pareto_front(std::vector<WorkPrecisionCurve>& curves) {
  for (auto& c : curves)
    for (auto& p : c.points) {
      p.pareto = true;
      for (const auto& d : curves)
        for (const auto& q : d.points)
          if ((q.solver_seconds < p.solver_seconds && q.error <= p.error) ||
              (q.solver_seconds <= p.solver_seconds && q.error < p.error))
            p.pareto = false;
    }
}

std::string work_precision_table(const std::string& title, const std::string& norm,
                                 const std::vector<WorkPrecisionCurve>& curves, const std::vector<double>& targets) {
  std::ostringstream m;
  if (!title.empty()) m << "### " << title << "\n\n";
  const std::string norm_name = norm == "L1" ? "L¹" : norm == "L1_loc" ? "L¹_loc" : norm == "L2" ? "L²" : norm;
  m << "work–precision in " << norm_name << ": CPU seconds of the solver (thread CPU, error-norm quadrature excluded) "
       "at which each setting first reaches the target error, interpolated log–log between its successive points "
       "(≤: reached at its coarsest point already)\n\n";
  std::vector<const WorkPrecisionCurve*> fv;
  for (const auto& c : curves)
    if (is_fv(c)) fv.push_back(&c);
  m << "| target " << norm_name << " | cheapest SPH setting | its CPU s |";
  for (const auto* c : fv) m << " " << c->name << " CPU s |";
  m << "\n|---|---|---|";
  for (std::size_t i = 0; i < fv.size(); ++i) m << "---|";
  m << "\n";
  auto seconds_text = [](const WorkPrecisionCurve& c, double t) -> std::string {
    bool first = false;
    const auto s = seconds_at_error(c, t, &first);
    return s ? (first ? "≤ " : "") + fmt(*s) : "not reached";
  };
  for (double t : targets) {
    const WorkPrecisionCurve* best = nullptr;
    double best_s = 0.0;
    for (const auto& c : curves) {
      if (is_fv(c)) continue;
      if (const auto s = seconds_at_error(c, t); s && (!best || *s < best_s)) best = &c, best_s = *s;
    }
    m << "| " << fmt(t) << " | " << (best ? best->name : "not reached") << " | " << (best ? seconds_text(*best, t) : "–") << " |";
    for (const auto* c : fv) m << " " << seconds_text(*c, t) << " |";
    m << "\n";
  }
  m << "\n| setting | scheme | points | " << norm_name << " coarsest → finest | solver CPU s coarsest → finest | "
       "norm quadrature share | on the Pareto front |\n|---|---|---|---|---|---|---|\n";
  double all_norms = 0.0, all_cpu = 0.0;
  for (const auto& c : curves) {
    double norms = 0.0, cpu = 0.0;
    int front = 0;
    for (const auto& p : c.points) norms += p.norms_seconds, cpu += p.norms_seconds + p.solver_seconds, front += p.pareto;
    all_norms += norms, all_cpu += cpu;
    m << "| " << c.name << " | " << c.scheme << " | " << c.points.size();
    if (c.skipped) m << " (+" << c.skipped << " unstable, failed or round-off)";
    m << " | ";
    if (c.points.empty()) {
      m << "– | – | – | – |\n";
      continue;
    }
    m << fmt(c.points.front().error) << " → " << fmt(c.points.back().error) << " | " << fmt(c.points.front().solver_seconds)
      << " → " << fmt(c.points.back().solver_seconds) << " | " << fmt(cpu > 0 ? 100.0 * norms / cpu : 0.0, 2) << "% | "
      << front << " |\n";
  }
  m << "\nNorm quadrature is " << fmt(all_cpu > 0 ? 100.0 * all_norms / all_cpu : 0.0, 2)
    << "% of the CPU seconds of all the points (reported apart in summary.json: setup, stepping, norms).\n";
  return m.str();
}

std::string work_precision_csv(const std::vector<WorkPrecisionCurve>& curves) {
  std::ostringstream s;
  s << std::setprecision(10) << "name,scheme,index,h,solver_seconds,norms_seconds,error,pareto\n";
  for (const auto& c : curves)
    for (const auto& p : c.points)
      s << c.name << "," << c.scheme << "," << p.index << "," << p.h << "," << p.solver_seconds << "," << p.norms_seconds
        << "," << p.error << "," << (p.pareto ? 1 : 0) << "\n";
  return s.str();
}

}  // namespace sphconv
