// sphconv: the command line (docs/cli.md).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "lib/harness/atomic_file.hpp"
#include "lib/harness/bench.hpp"
#include "lib/harness/critical_cfl.hpp"
#include "lib/harness/work_precision.hpp"
#include "lib/harness/build_identity.hpp"
#include "lib/method/kernel.hpp"
#include "lib/method/numerical_flux.hpp"
#include "lib/harness/provenance.hpp"
#include "lib/harness/run.hpp"
#include "lib/method/scalar_flux.hpp"
#include "lib/harness/scene.hpp"
#include "lib/method/solver.hpp"
#include "lib/harness/sweep.hpp"
#include "reference/catalogue.hpp"

namespace {

using namespace sphconv;

bool stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

void print_entries(const std::string& title, const std::vector<reference::CatalogueEntry>& entries) {
  std::cout << title << ":\n";
  for (const auto& e : entries) {
    std::cout << "  " << std::left << std::setw(24) << e.name << " ";
    std::cout << "(dim";
    for (int d : e.dimensions) std::cout << " " << d;
    std::cout << ") " << e.doc << "\n";
    for (const auto& p : e.parameters)
      std::cout << "      " << std::setw(16) << p.name << " "
                << (p.default_value.empty() ? "required" : "default " + p.default_value) << ": " << p.doc << "\n";
  }
}

void print_names(const std::string& title, const std::vector<std::string>& names) {
  std::cout << title << ":";
  for (const auto& n : names) std::cout << " " << n;
  std::cout << "\n";
}

int cmd_list() {
  print_names("kernels (ε = support radius)", kernel_names());
  print_entries("fluxes f (F(u,x,t) = V(x,t) f(u); [model] flux, flux_parameters)", reference::flux_catalogue());
  print_names("numerical fluxes ([discretization] numerical_flux)", numerical_flux_names());
  std::cout << "flux velocity: [model] velocity = [..] (constant V), or velocity_field = sine | rotation | rotating\n"
               "  | radial | radial-linear\n"
               "  (rotating: V(t) = R(omega t) V0, velocity_field_parameters = { omega, velocity = V0 })\n"
               "  (radial: V = scale (x - c)/|x - c|, radial-linear: V = scale (x - c); { center = c, scale })\n"
               "several terms: [[model.terms]] { flux, coefficients, velocity or velocity_field }, F = sum_j V_j f_j(u)\n"
               "advection fields ([model] advection, advection_parameters):\n"
               "  none\n"
               "  sine       a = amplitude sin(2π (x − lo)/L) e_1;  amplitude (required)\n"
               "  rotation   a = ω (−(y − c_y), x − c_x) (2D), ω n × (x − c) (3D);  omega (default 1), center (default 0),\n"
               "             axis n (3D, normalised, default [0, 0, 1]); the same for velocity_field rotation\n"
               "sources ([model] source, source_parameters):\n"
               "  none\n"
               "  linear     S = −rate u + production;  rate (default 0), production (default 0)\n"
               "  manufactured  S = R + λ(u_ex − u) of the [exact] manufactured solution\n"
               "domains ([domain] shape): interval (1D), box (2D, 3D), with lo, hi, periodic;\n"
               "  disc (2D) with center, radius; polygon (2D) with vertices [[x, y], ...], convex, counter-clockwise\n"
               "particle sets ([discretization] particles): lattice, jittered (jitter, seed), rings (discs)\n"
               "boundary models ([boundary] method, non-periodic interval or box, disc, polygon):\n"
               "  none\n"
               "  forces     scheme (36): cut-off chi(25) of width kappa_prime at pair midpoints, theta_k n_k from (32)\n"
               "  ghost      scheme (45): mirrored particles within eps of the walls (corners: images across both walls)\n"
               "boundary data ([boundary] data): problem | exact-trace | constant (value) | ends (1D: b_left, b_right)\n"
               "sweep regimes ([sweep] regime): theory (eps0, h0, alpha < 1/2), fixed-neighbours (eps0, h0),\n"
               "  eps-alone, kappa-alone, cfl-alone (values); time-step schedule tau0, gamma (studies/README.md)\n"
               "initial data kind exact: the [exact] solution at t = 0\n";
  print_entries("initial data ([initial] kind)", reference::initial_catalogue());
  print_entries("exact solutions ([exact] kind)", reference::exact_catalogue());
  return 0;
}

// The command line as typed (with --set and --quick), for summary.json and
// provenance.json (lib/harness/provenance.hpp).
std::string command_line;

int cmd_run(const std::string& path, const std::string& out, const std::vector<std::string>& sets, int threads) {
  const Scene scene = load_scene(path, sets);
  const bool tty = stderr_is_terminal();
  Progress progress;
  if (tty)
    progress = [](double t, double t_end, long steps) {
      if (steps % 50 == 0)
        std::cerr << "\r  t = " << std::setprecision(4) << t << " / " << t_end << ", step " << steps << std::flush;
    };
  RunOptions options;
  options.threads = threads;
  const RunResult r = run_scene(scene, options, progress);
  if (tty) std::cerr << "\r" << std::string(50, ' ') << "\r";
  const std::string dir = out.empty() ? "out/" + std::filesystem::path(path).stem().string() : out;
  write_run_outputs(scene, r, dir, command_line);
  std::cout << "N = " << r.particles << ", mean neighbours " << r.mean_neighbours << ", steps " << r.steps
            << ", " << r.threads << " thread(s) (quadrature " << r.quadrature_threads << "), pairs " << r.pairs << ", wall " << r.wall_seconds << " s";
  if (r.errors) std::cout << ", L1 error " << r.errors->l1 << ", L2 error " << r.errors->l2;
  std::cout << "\nwrote " << dir << "/summary.json, " << dir << "/particles.csv and " << dir << "/particles.vtu\n";
  return 0;
}

int cmd_sweep(const std::string& path, const std::string& out, int jobs, int threads, const std::vector<std::string>& sets,
              bool print_commands, const std::string& collect, int point, bool quick, bool reuse_stale) {
  const Study study = path.empty() ? default_study() : load_study(path, sets);
  if (print_commands) {
    if (path.empty()) throw SceneError("--print-commands needs a STUDY file");
    const std::string dir = out.empty() ? "out/" + std::filesystem::path(path).stem().string() : out;
    std::size_t n = study.point_count();
    if (quick) n = std::min<std::size_t>(n, static_cast<std::size_t>(study.quick_points));
    // Each argument quoted for a shell (a path with a space, a --set value
    // with a quote), so that GNU parallel or a shell runs the lines as printed.
    std::string common;
    for (const auto& s : sets) common += " --set " + shell_quote(s);
    if (quick) common += " --quick";
    for (std::size_t i = 0; i < n; ++i)
      std::cout << "sphconv sweep " << shell_quote(path) << common << " --point " << i << " --out " << shell_quote(dir) << "\n";
    std::cout << "# then: sphconv sweep " << shell_quote(path) << common << " --collect " << shell_quote(dir) << "\n";
    return 0;
  }
  SweepOptions opt;
  opt.jobs = jobs;
  opt.threads = threads;
  opt.progress = stderr_is_terminal();
  opt.out_dir = !collect.empty() ? collect : out;
  opt.collect_only = !collect.empty();
  opt.only_point = point;
  opt.reuse_stale = reuse_stale;
  opt.command_line = command_line;
  if (quick) opt.first_points = study.quick_points;
  if (point >= 0 && static_cast<std::size_t>(point) >= study.point_count())
    throw SceneError(path + ": --point " + std::to_string(point) + ": the study has " +
                     std::to_string(study.point_count()) + " points");
  const SweepOutcome o = run_sweep(study, opt);
  // A failed point (an error, not a recorded instability) has no record and
  // no number: the sweep is incomplete, exit 1 after writing what it has.
  const int failed = o.failed_points();
  const auto report_failed = [&] {
    if (failed) std::cerr << "sphconv: " << failed << " of " << o.points.size() << " point(s) failed (see table.md)\n";
    return failed ? 1 : 0;
  };
  if (point >= 0) {
    if (failed) std::cerr << "sphconv: point " << point << " failed: " << o.points[point].reason << "\n";
    else std::cout << "point " << point << " done; record in " << opt.out_dir << "/points\n";
    return failed ? 1 : 0;
  }
  std::cout << sweep_table_markdown(study, o);
  if (!opt.out_dir.empty()) {
    write_sweep_outputs(study, o, opt.out_dir);
    std::cout << "wrote " << opt.out_dir << "/{errors.csv,rates.csv,fits.csv,table.md,table.tex,table-wide.tex,provenance.json}\n";
  }
  return report_failed();
}

std::vector<std::vector<double>> read_points_csv(const std::string& file, int dim) {
  std::ifstream f(file);
  if (!f) throw SceneError(file + ": cannot read");
  std::vector<std::vector<double>> rows;
  std::string line;
  int lineno = 0;
  while (std::getline(f, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    bool numeric = true;
    while (std::getline(ss, cell, ',')) {
      try {
        std::size_t used = 0;
        row.push_back(std::stod(cell, &used));
      } catch (const std::exception&) {
        numeric = false;
      }
    }
    if (!numeric && lineno == 1) continue;  // a header
    if (!numeric || static_cast<int>(row.size()) != dim + 1)
      throw SceneError(file + ":" + std::to_string(lineno) + ": expected " + std::to_string(dim + 1) +
                       " numbers (x[,y[,z]],t)");
    rows.push_back(row);
  }
  return rows;
}

template <int dim>
void print_exact(const Scene& scene, const std::vector<std::vector<double>>& rows) {
  const auto exact = reference::make_exact<dim>(*scene.exact, problem_of(scene));
  const char* axes[] = {"x", "y", "z"};
  for (int a = 0; a < dim; ++a) std::cout << axes[a] << ",";
  std::cout << "t,u\n" << std::setprecision(17);
  for (const auto& r : rows) {
    reference::Point<dim> x;
    for (int a = 0; a < dim; ++a) x[a] = r[a], std::cout << r[a] << ",";
    std::cout << r[dim] << "," << (*exact)(x, r[dim]) << "\n";
  }
}

int cmd_exact(const std::string& path, const std::string& points, const std::vector<std::string>& sets) {
  const Scene scene = load_scene(path, sets);
  if (!scene.exact) throw SceneError(path + ": [exact]: missing; the scene names no exact solution");
  const auto rows = read_points_csv(points, scene.dimension);
  if (scene.dimension == 1) print_exact<1>(scene, rows);
  else if (scene.dimension == 2) print_exact<2>(scene, rows);
  else print_exact<3>(scene, rows);
  return 0;
}

// Each curve is named by its directory without the prefix all the
// directories share (up to a '-'): wp-sine-smooth-sph-base → sph-base.
int cmd_work_precision(const std::vector<std::string>& dirs, const std::string& out, const std::string& norm,
                       const std::string& title, const std::vector<double>& targets) {
  std::vector<std::string> names;
  for (const auto& d : dirs) names.push_back(std::filesystem::path(d).lexically_normal().filename().string());
  std::size_t common = names.front().size();
  for (const auto& n : names) {
    std::size_t i = 0;
    while (i < common && i < n.size() && n[i] == names.front()[i]) ++i;
    common = i;
  }
  if (names.size() > 1) {
    const auto dash = names.front().rfind('-', common > 0 ? common - 1 : 0);
    common = dash == std::string::npos ? 0 : dash + 1;
  } else {
    common = 0;
  }
  std::vector<WorkPrecisionCurve> curves;
  for (std::size_t i = 0; i < dirs.size(); ++i) curves.push_back(read_work_precision_curve(dirs[i], names[i].substr(common), norm));
  mark_pareto_front(curves);
  const std::string table = work_precision_table(title, norm, curves, targets), csv = work_precision_csv(curves);
  write_file_atomically(out + ".md", table);
  write_file_atomically(out + ".csv", csv);
  std::cout << table << "wrote " << out << ".md and " << out << ".csv\n";
  return 0;
}

// The critical CFL numbers of a scene for each value of one key (or the
// scene alone): PREFIX.md and PREFIX.csv, written when every bisection ended.
int cmd_critical_cfl(const std::string& path, const std::vector<std::string>& sets, const std::string& vary,
                     double lo, double hi, int digits, int threads, const std::string& out) {
  std::string key;
  std::vector<std::string> values{""};
  if (!vary.empty()) {
    const auto eq = vary.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == vary.size())
      throw SceneError("--vary: expected KEY=v1,v2,... (a scene key and its values), got '" + vary + "'");
    key = vary.substr(0, eq);
    values.clear();
    std::stringstream list(vary.substr(eq + 1));
    for (std::string v; std::getline(list, v, ',');) values.push_back(v);
  }
  auto digits_of = [digits](std::optional<double> v) {
    if (!v) return std::string("–");
    std::ostringstream s;
    s << std::setprecision(digits + 1) << *v;
    return s.str();
  };
  std::ostringstream md, csv;
  md << "### critical CFL of " << path << "\n\nbisection of cfl in [" << lo << ", " << hi << "] to " << digits
     << " digits: bounded = the maximum principle (75 i) kept to round-off; stable = no blow-up (|u| ≤ 10 M); "
        "pass / fail are the bracket\n\n| " << (key.empty() ? "scene" : key)
     << " | bounded up to | violates at | stable up to | blows up at | runs |\n|---|---|---|---|---|---|\n";
  csv << (key.empty() ? "scene" : key) << ",bounded_pass,bounded_fail,stable_pass,stable_fail,runs\n";
  for (const auto& v : values) {
    std::vector<std::string> s = sets;
    if (!key.empty()) s.push_back(key + "=" + v);
    const Scene scene = load_scene(path, s);
    const CriticalCflResult r = find_critical_cfl(scene, lo, hi, digits, threads);
    const std::string name = key.empty() ? std::filesystem::path(path).stem().string() : v;
    md << "| " << name << " | " << digits_of(r.bounded.pass) << " | " << digits_of(r.bounded.fail)
       << (r.bounded.fail ? " (" + r.bounded.fail_reason + ")" : "") << " | " << digits_of(r.stable.pass) << " | "
       << digits_of(r.stable.fail) << (r.stable.fail ? " (" + r.stable.fail_reason + ")" : "") << " | "
       << r.bounded.runs + r.stable.runs << " |\n";
    auto c = [](std::optional<double> x) {
      if (!x) return std::string();
      std::ostringstream t;
      t << std::setprecision(17) << *x;
      return t.str();
    };
    csv << name << "," << c(r.bounded.pass) << "," << c(r.bounded.fail) << "," << c(r.stable.pass) << ","
        << c(r.stable.fail) << "," << r.bounded.runs + r.stable.runs << "\n";
  }
  write_file_atomically(out + ".md", md.str());
  write_file_atomically(out + ".csv", csv.str());
  std::cout << md.str() << "wrote " << out << ".md and " << out << ".csv\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sphconv: convergence studies of upwind SPH for scalar conservation laws"};
  app.require_subcommand(1);
  // The version (CMake's project version), then the identity that sweep point
  // records and provenance.json store: commit and build at configure time and
  // the hash of this executable's bytes (lib/harness/build_identity.hpp).  Exits 0.
  app.set_version_flag("--version", [] { return "sphconv " SPHCONV_VERSION "\n" + binary_identity(); });

  std::string scene_path, out, points_file, collect;
  std::vector<std::string> sets;
  int jobs = 1, point = -1, threads = 0;
  bool print_commands = false, quick = false, reuse_stale = false;

  auto* run = app.add_subcommand("run", "run one scene; writes DIR/summary.json (results and provenance), DIR/particles.csv and DIR/particles.vtu (VTK XML, for ParaView)");
  run->add_option("SCENE", scene_path, "scene file (TOML)")->required();
  run->add_option("--out", out, "output directory (default out/<scene name>)");
  run->add_option("--set", sets, "override a scene key, e.g. discretization.h=0.005");
  run->add_option("--threads", threads,
                  "threads of the pair loops and the cell quadrature (default: all cores; one for the pair loops "
                  "of a small scene)")
      ->check(CLI::Range(1, 256));
  std::string max_work, max_steps;
  run->add_option("--max-work", max_work, "raise or lower [limits] max_work (estimated evaluations, docs/cli.md)");
  run->add_option("--max-steps", max_steps, "raise or lower [limits] max_steps");

  auto* sweep = app.add_subcommand("sweep", "run a sweep (without STUDY: the embedded default study)");
  sweep->add_option("STUDY", scene_path, "study file (TOML: a scene plus [sweep])");
  sweep->add_option("--out", out, "output directory for errors.csv, rates.csv (successive rates), fits.csv (least-squares rates), table.md, table.tex (one column), table-wide.tex, provenance.json, and points/point-I.toml (each point's sealed record) and points/point-I.particles.csv (its final particles)");
  sweep->add_option("--jobs", jobs, "points run in parallel")->check(CLI::Range(1, 64));
  sweep->add_option("--threads", threads, "threads of each point's pair loops and cell quadrature (default: cores / jobs)")
      ->check(CLI::Range(1, 256));
  sweep->add_option("--set", sets, "override a key of the study's scene");
  sweep->add_option("--max-work", max_work, "raise or lower [limits] max_work of every point");
  sweep->add_option("--max-steps", max_steps, "raise or lower [limits] max_steps of every point");
  sweep->add_flag("--print-commands", print_commands, "print one command per point");
  sweep->add_option("--collect", collect, "build the tables from the points finished in DIR");
  sweep->add_option("--point", point, "run only point I (as printed by --print-commands)")->check(CLI::NonNegativeNumber);
  sweep->add_flag("--quick", quick, "only the study's first quick_points (coarsest) points");
  sweep->add_flag("--reuse-stale", reuse_stale, "reuse point records written by another binary (provenance.json lists them)");

  auto* exact = app.add_subcommand("exact", "evaluate the scene's exact solution at the points of a CSV file");
  exact->add_option("SCENE", scene_path, "scene file")->required();
  exact->add_option("--points", points_file, "CSV with columns x[,y[,z]],t")->required();
  exact->add_option("--set", sets, "override a scene key");

  app.add_subcommand("list", "the built-in kernels, fluxes, numerical fluxes, domains, data, solutions");

  BenchConfig bench_config;
  std::vector<int> bench_dims{2};
  auto* bench = app.add_subcommand("bench", "full steps of the scheme against a plain loop; one JSON object per configuration");
  bench->add_option("--dimensions", bench_dims, "dimensions to run")->check(CLI::Range(1, 3));
  bench->add_option("--particles", bench_config.particles, "N (rounded to a lattice)")->check(CLI::PositiveNumber);
  bench->add_option("--eps-over-h", bench_config.eps_over_h, "ε/h")->check(CLI::PositiveNumber);
  bench->add_option("--flux", bench_config.flux, "scalar flux (polynomial: u^3 - 3u)");
  bench->add_option("--numerical-flux", bench_config.numerical_flux, "numerical flux");
  bench->add_option("--data", bench_config.data, "random | smooth");
  bench->add_flag("--moving", bench_config.moving, "advect the particles (pairs rebuilt every step)");
  bench->add_flag("--shuffled", bench_config.shuffled, "hand the particles over in random order");
  bench->add_option("--pairs", bench_config.pairs, "stored | on-the-fly | lattice (one stencil of offsets; static lattices only)");
  bench->add_option("--threads", bench_config.threads, "threads of the step")->check(CLI::PositiveNumber);
  bench->add_option("--repeats", bench_config.repeats, "steps timed (the median is reported)")->check(CLI::PositiveNumber);
  bench->add_flag("!--no-plain", bench_config.plain, "skip the plain loop");
  bench->add_flag("--compare-rebuild", bench_config.compare_rebuild,
                  "static particles: also time the steps with the geometry rebuilt every step, and the ratio");
  bench->add_flag("--compare-threads", bench_config.compare_threads,
                  "also time the steps on one thread, in turn with the --threads ones: the speed-up and the bitwise check");

  std::vector<std::string> wp_dirs;
  std::string wp_out, wp_norm = "L1", wp_title;
  std::vector<double> wp_targets{1e-1, 3e-2, 1e-2, 3e-3};
  auto* wp = app.add_subcommand("work-precision",
                                "error against solver CPU seconds over several studies of one problem: writes OUT.md "
                                "(the cheapest setting per target error, the finite-volume seconds for the same error) "
                                "and OUT.csv (every point, with its place on the Pareto front)");
  wp->add_option("DIR", wp_dirs, "results directories of the studies (their errors.csv)")->required();
  wp->add_option("--out", wp_out, "output prefix: OUT.md and OUT.csv")->required();
  wp->add_option("--norm", wp_norm, "L1 | L2 | L1_loc")->check(CLI::IsMember({"L1", "L2", "L1_loc"}));
  wp->add_option("--title", wp_title, "the table's title");
  wp->add_option("--targets", wp_targets, "target errors")->delimiter(',');

  std::string cc_vary, cc_out;
  double cc_lo = 0.1, cc_hi = 8.0;
  int cc_digits = 2, cc_threads = 1;
  auto* cc = app.add_subcommand("critical-cfl",
                                "the largest CFL numbers at which a scene stays bounded and does not blow up, by "
                                "bisection to --digits digits; writes OUT.md and OUT.csv");
  cc->add_option("SCENE", scene_path, "scene file")->required();
  cc->add_option("--set", sets, "override a scene key");
  cc->add_option("--vary", cc_vary, "KEY=v1,v2,...: one bisection per value of a scene key");
  cc->add_option("--lo", cc_lo, "the bracket's low end (must pass)")->check(CLI::PositiveNumber);
  cc->add_option("--hi", cc_hi, "the bracket's high end")->check(CLI::PositiveNumber);
  cc->add_option("--digits", cc_digits, "significant digits of the bracket")->check(CLI::Range(1, 6));
  cc->add_option("--threads", cc_threads, "threads of each run")->check(CLI::PositiveNumber);
  cc->add_option("--out", cc_out, "output prefix: OUT.md and OUT.csv")->required();

  // Usage errors exit 2 with CLI11's message (its own codes, 105–109, are
  // outside the documented 0–3); --help exits 0.
  command_line = shell_command_line(argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  // --max-work / --max-steps are the [limits] keys, set like any other.
  if (!max_work.empty()) sets.push_back("limits.max_work=" + max_work);
  if (!max_steps.empty()) sets.push_back("limits.max_steps=" + max_steps);
  try {
    if (run->parsed()) return cmd_run(scene_path, out, sets, threads);
    if (sweep->parsed()) return cmd_sweep(scene_path, out, jobs, threads, sets, print_commands, collect, point, quick, reuse_stale);
    if (exact->parsed()) return cmd_exact(scene_path, points_file, sets);
    if (cc->parsed()) return cmd_critical_cfl(scene_path, sets, cc_vary, cc_lo, cc_hi, cc_digits, cc_threads, cc_out);
    if (wp->parsed()) return cmd_work_precision(wp_dirs, wp_out, wp_norm, wp_title, wp_targets);
    if (bench->parsed()) {
      for (int d : bench_dims) {
        BenchConfig c = bench_config;
        c.dimension = d;
        std::cout << run_pair_loop_benchmark(c) << std::endl;
      }
      return 0;
    }
    return cmd_list();
  } catch (const BlowUp& e) {
    std::cerr << "sphconv: " << e.what() << " at x = (";
    for (std::size_t i = 0; i < e.x.size(); ++i) std::cerr << (i ? ", " : "") << e.x[i];
    std::cerr << "); no results written\n";
    return 3;
  } catch (const SceneError& e) {
    std::cerr << "sphconv: " << e.what() << "\n";
    return 2;
  } catch (const MissingPoints& e) {
    std::cerr << "sphconv: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sphconv: error: " << e.what() << "\n";
    return 1;
  }
}
