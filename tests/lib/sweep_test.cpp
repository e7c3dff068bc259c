// Sweeps: the parameters each regime ties to a point (ε, κ', τ), least-squares
// rates against a synthetic power law, resumability (finished points whose
// resolved scene matches are skipped, changed ones rerun), --collect with a
// missing point, and an unstable point recorded as unstable, not as an error.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "lib/harness/sweep.hpp"
#include "lib/harness/vtk.hpp"

namespace sphconv {
namespace {

// A 1D periodic linear advection scene small enough that a point takes milliseconds.
const char* kScene = R"(dimension = 1
t_end = 0.05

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
h = 0.02
eps = 0.08
cfl = 0.5

[exact]
kind = "linear-advection"
)";

Study study_of(const std::string& sweep, const std::string& scene = kScene) {
  return parse_study(toml::parse(scene + std::string("\n[sweep]\n") + sweep), "<test>");
}

// The same on a bounded interval: κ' (kappa_ratio) is refused on a periodic domain.
std::string bounded_scene() {
  std::string s = kScene;
  return s.replace(s.find("periodic = true"), 15, "periodic = false");
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("sphconv_sweep_test_" + name);
  std::filesystem::remove_all(d);
  return d;
}

TEST(Sweep, TheoryRegimeTiesEpsAndKappaToH) {
  const Study s = study_of("regime = \"theory\"\nh = [0.02, 0.01, 0.005]\neps0 = 0.1\nalpha = 0.4\nkappa_ratio = 0.5\n", bounded_scene());
  const auto pts = sweep_points(s);
  ASSERT_EQ(pts.size(), 3u);
  for (const auto& p : pts) {
    const auto& z = p.scene.discretization;
    EXPECT_NEAR(z.eps, 0.1 * std::pow(z.h / 0.02, 0.4), 1e-15);
    EXPECT_NEAR(z.kappa_prime, 0.5 * z.eps, 1e-15);
    EXPECT_DOUBLE_EQ(z.cfl, 0.5);  // τ from the scene's CFL number
    EXPECT_EQ(z.tau, 0.0);
  }
  EXPECT_EQ(s.rate_axes(), (std::vector<std::string>{"h", "eps"}));
}

TEST(Sweep, FixedNeighboursKeepsEpsOverH) {
  const Study s = study_of("regime = \"fixed-neighbours\"\nh = [0.02, 0.01]\neps0 = 0.06\n");
  for (const auto& p : sweep_points(s)) EXPECT_NEAR(p.scene.discretization.eps / p.scene.discretization.h, 3.0, 1e-13);
}

TEST(Sweep, TimeStepScheduleSetsTauAndDropsTheCflNumber) {
  const Study s = study_of("regime = \"theory\"\nh = [0.02, 0.01, 0.005]\neps0 = 0.08\nalpha = 0.4\ntau0 = 0.004\ngamma = 3\n");
  for (const auto& p : sweep_points(s)) {
    const auto& z = p.scene.discretization;
    EXPECT_NEAR(z.tau, 0.004 * std::pow(z.eps / 0.08, 3.0), 1e-16);
    EXPECT_EQ(p.fingerprint.find("cfl"), std::string::npos) << "cfl and tau together would be rejected";
  }
  EXPECT_NE(regime_line(s).find("γ > 2"), std::string::npos);
}

TEST(Sweep, OneParameterSweepsVaryOnlyTheirParameter) {
  const Study e = study_of("regime = \"eps-alone\"\nvalues = [0.04, 0.08, 0.16]\nkappa_ratio = 1\n", bounded_scene());
  const Study k = study_of("regime = \"kappa-alone\"\nvalues = [0.5, 1, 2]\n", bounded_scene());
  const Study c = study_of("regime = \"cfl-alone\"\nvalues = [0.25, 0.5, 1]\n");
  // The point lists are kept alive: a reference into sweep_points(e)[i] would
  // dangle as soon as the temporary vector is destroyed.
  const auto pe = sweep_points(e), pk = sweep_points(k), pc = sweep_points(c);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& ze = pe[i].scene.discretization;
    EXPECT_EQ(ze.h, 0.02);
    EXPECT_EQ(ze.eps, e.values[i]);
    EXPECT_EQ(ze.kappa_prime, ze.eps);
    const auto& zk = pk[i].scene.discretization;
    EXPECT_EQ(zk.eps, 0.08);
    EXPECT_NEAR(zk.kappa_prime / zk.eps, k.values[i], 1e-15);
    const auto& zc = pc[i].scene.discretization;
    EXPECT_EQ(zc.eps, 0.08);
    EXPECT_EQ(zc.cfl, c.values[i]);
  }
  // No rate is fitted along a one-parameter sweep; its x axis is the parameter.
  for (const Study* st : {&e, &k, &c}) EXPECT_TRUE(st->rate_axes().empty());
  EXPECT_EQ(e.swept_axis(), "eps");
  EXPECT_EQ(k.swept_axis(), "kappa_ratio");
  EXPECT_EQ(c.swept_axis(), "cfl");
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

TEST(Sweep, OneParameterSweepFitsNoRate) {
  // The CFL sweep's error is not a power of the CFL number (cfl-alone-burgers
  // is U-shaped): before, a "rate against cfl" was fitted anyway.
  const auto dir = fresh_dir("one_parameter");
  SweepOptions opt;
  opt.out_dir = dir.string();
  const Study st = study_of("regime = \"cfl-alone\"\nvalues = [0.25, 0.5, 1]\n");
  const SweepOutcome o = run_sweep(st, opt);
  write_sweep_outputs(st, o, dir.string());
  EXPECT_TRUE(o.rates.empty());
  EXPECT_NE(read_file(dir / "table.md").find("no rate: a one-parameter sweep"), std::string::npos);
  EXPECT_EQ(read_file(dir / "rates.csv"), "norm,against,from_point,to_point,rate\n");
  EXPECT_EQ(read_file(dir / "fits.csv"), "norm,against,slope,ci95,points\n");
  EXPECT_NE(read_file(dir / "table.tex").find("no rate"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Sweep, RoundOffErrorsAreReportedAsSuchAndNeverFitted) {
  EXPECT_TRUE(at_round_off(-3.5e-17));
  EXPECT_TRUE(at_round_off(6.4e-18));
  EXPECT_TRUE(at_round_off(0.0));
  EXPECT_FALSE(at_round_off(1e-12));
  EXPECT_FALSE(at_round_off(std::numeric_limits<double>::quiet_NaN()));
  // A constant state is kept exactly: every error is round-off (or 0), so
  // no rate comes out of it (before, a rate was fitted through such points).
  std::string scene = kScene;
  scene.replace(scene.find("kind = \"sine\""), 13, "kind = \"constant\"\nvalue = 0.3");
  const auto dir = fresh_dir("round_off");
  SweepOptions opt;
  opt.out_dir = dir.string();
  const Study st = study_of("regime = \"theory\"\nh = [0.02, 0.01, 0.005]\neps0 = 0.1\nalpha = 0.4\n", scene);
  const SweepOutcome o = run_sweep(st, opt);
  write_sweep_outputs(st, o, dir.string());
  ASSERT_EQ(o.points.size(), 3u);
  for (const auto& p : o.points) ASSERT_TRUE(p.result && p.result->errors);
  for (const auto& r : o.rates) {
    EXPECT_EQ(r.fitted, 0) << r.norm << " vs " << r.against;
    EXPECT_TRUE(std::isnan(r.slope));
    for (double v : r.successive) EXPECT_TRUE(std::isnan(v));
  }
  const std::string table = read_file(dir / "table.md");
  EXPECT_NE(table.find("| round-off |"), std::string::npos) << table;
  EXPECT_NE(table.find("never fitted"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Sweep, BadSweepTablesAreRejectedWithTheKey) {
  auto message = [](const std::string& sweep) {
    try {
      study_of(sweep);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("regime = \"theory\"\nh = [0.02]\neps0 = 0.1\nalpha = 0.6\n").find("alpha"), std::string::npos);
  EXPECT_NE(message("regime = \"sideways\"\nh = [0.02]\neps0 = 0.1\n").find("regime"), std::string::npos);
  EXPECT_NE(message("regime = \"fixed-neighbours\"\nh = [0.02]\neps0 = 0.1\nspeed = 2\n").find("speed: unknown key"),
            std::string::npos);
  EXPECT_NE(message("regime = \"cfl-alone\"\nvalues = [0.5]\ntau0 = 0.01\ngamma = 1\n").find("schedule"), std::string::npos);
  EXPECT_NE(message("regime = \"eps-alone\"\nh = [0.01]\nvalues = [0.1]\n").find("one-parameter"), std::string::npos);
  // ε < h is a bad scene at that point, caught before anything runs.
  EXPECT_NE(message("regime = \"eps-alone\"\nvalues = [0.01]\n").find("eps"), std::string::npos);
}

TEST(Sweep, LeastSquaresRecoversASyntheticPowerLaw) {
  std::vector<double> x, e;
  for (int i = 0; i < 6; ++i) x.push_back(0.1 / std::pow(2.0, i)), e.push_back(3.0 * std::pow(x.back(), 0.7));
  double slope, ci;
  int used;
  fit_log_slope(x, e, slope, ci, &used);
  EXPECT_NEAR(slope, 0.7, 1e-12);
  EXPECT_LT(ci, 1e-10);  // an exact power law: zero residual
  EXPECT_EQ(used, 6);
  // Multiplicative noise ±5% alternating: the slope moves by O(noise / log-range)
  // and the 95% interval must cover the true 0.7.
  for (int i = 0; i < 6; ++i) e[i] *= (i % 2 ? 1.05 : 0.95);
  fit_log_slope(x, e, slope, ci);
  EXPECT_NEAR(slope, 0.7, 0.05);
  EXPECT_GT(ci, 0.0);
  EXPECT_LE(std::abs(slope - 0.7), ci);
  // Three points leave one degree of freedom: t_{0.975,1} = 12.7062; with
  // residuals ±r/√… the half-width is that quantile times the standard error.
  std::vector<double> x3{1, 2, 4}, e3{1, 2.2, 4};
  fit_log_slope(x3, e3, slope, ci);
  const double l2 = std::log(2.0), r = std::log(2.2) - (std::log(4.0) / 2.0);
  // Residuals are (−r/3, 2r/3, −r/3) about the fit; Sxx = 2 ln²2.
  const double se = std::sqrt((r * r * 6.0 / 9.0) / 1.0 / (2.0 * l2 * l2));
  EXPECT_NEAR(ci, 12.7062047 * se, 1e-6);
  // NaN and non-positive errors (unstable points) are left out.
  std::vector<double> x4{1, 2, 4, 8}, e4{1, std::nan(""), 4, -1};
  fit_log_slope(x4, e4, slope, ci, &used);
  EXPECT_EQ(used, 2);
  EXPECT_NEAR(slope, 1.0, 1e-12);
}

TEST(Sweep, RatesOfARealSweepFollowItsPoints) {
  const Study s = study_of("regime = \"theory\"\nh = [0.02, 0.01, 0.005]\neps0 = 0.1\nalpha = 0.4\n");
  const SweepOutcome o = run_sweep(s, {});
  ASSERT_EQ(o.points.size(), 3u);
  for (const auto& r : o.rates) {
    if (r.norm != "L1") continue;
    const auto& p = o.points;
    const double expect = std::log(p[2].result->errors->l1 / p[1].result->errors->l1) /
                          std::log(p[2].axis(r.against) / p[1].axis(r.against));
    EXPECT_NEAR(r.successive[2], expect, 1e-12);
  }
}

TEST(Sweep, RerunSkipsMatchingPointsAndRerunsChangedOnes) {
  const auto dir = fresh_dir("resume");
  SweepOptions opt;
  opt.out_dir = dir.string();
  const Study a = study_of("regime = \"theory\"\nh = [0.02, 0.01]\neps0 = 0.1\nalpha = 0.4\n");
  SweepOutcome first = run_sweep(a, opt);
  EXPECT_FALSE(first.points[0].reused);
  EXPECT_FALSE(first.points[1].reused);
  SweepOutcome again = run_sweep(a, opt);
  EXPECT_TRUE(again.points[0].reused);
  EXPECT_TRUE(again.points[1].reused);
  // Round trip of the record: the tables are the same from a rerun.
  EXPECT_DOUBLE_EQ(again.points[1].result->errors->l1, first.points[1].result->errors->l1);
  EXPECT_EQ(again.points[1].result->steps, first.points[1].result->steps);
  // A changed second spacing reruns that point alone.
  const Study b = study_of("regime = \"theory\"\nh = [0.02, 0.0125]\neps0 = 0.1\nalpha = 0.4\n");
  SweepOutcome changed = run_sweep(b, opt);
  EXPECT_TRUE(changed.points[0].reused);
  EXPECT_FALSE(changed.points[1].reused);
  // A changed scene key that no [sweep] parameter names (t_end) reruns every point.
  std::string scene = kScene;
  scene.replace(scene.find("t_end = 0.05"), 12, "t_end = 0.04");
  SweepOutcome rescened = run_sweep(study_of("regime = \"theory\"\nh = [0.02, 0.0125]\neps0 = 0.1\nalpha = 0.4\n", scene), opt);
  EXPECT_FALSE(rescened.points[0].reused);
  EXPECT_FALSE(rescened.points[1].reused);
  std::filesystem::remove_all(dir);
}

TEST(Sweep, CollectFailsNamingTheMissingPoint) {
  const auto dir = fresh_dir("collect");
  const Study s = study_of("regime = \"fixed-neighbours\"\nh = [0.02, 0.01, 0.005]\neps0 = 0.06\n");
  SweepOptions task;
  task.out_dir = dir.string();
  task.only_point = 0;
  run_sweep(s, task);
  task.only_point = 2;
  run_sweep(s, task);
  SweepOptions collect;
  collect.out_dir = dir.string();
  collect.collect_only = true;
  try {
    run_sweep(s, collect);
    FAIL() << "collect with point 1 missing must fail";
  } catch (const MissingPoints& e) {
    EXPECT_NE(std::string(e.what()).find("point(s) 1 "), std::string::npos) << e.what();
  }
  task.only_point = 1;
  run_sweep(s, task);
  const SweepOutcome o = run_sweep(s, collect);
  for (const auto& p : o.points) EXPECT_TRUE(p.reused && p.stable && p.result);
  std::filesystem::remove_all(dir);
}

TEST(Sweep, UnstablePointIsRecordedWithItsStepNotAsAnError) {
  const auto dir = fresh_dir("unstable");
  // The CFL bound at cfl = 1 is about 0.2 ε/|V| here (τ = 0.0101 at cfl = 0.5
  // and ε = 0.1 in the default study).  A fixed τ = 0.05 is ~3× it at
  // ε = 0.08 and ~6× at ε = 0.04: forward Euler amplifies the round-off in the
  // highest lattice modes until |u| > 1e6 within the 400 steps to t = 20 (at
  // ε = 0.08, |u| is ~1e5 by step 200).  τ = 0.002 (≤ 0.25 of the bound) is stable.
  std::string scene = kScene;
  scene.replace(scene.find("t_end = 0.05"), 12, "t_end = 20.0");
  const Study s = study_of("regime = \"eps-alone\"\nvalues = [0.08, 0.04]\ntau0 = 0.002\ngamma = 0\neps0 = 0.08\n",
                           scene);
  Study unstable = s;
  unstable.schedule->tau0 = 0.05;
  SweepOptions opt;
  opt.out_dir = dir.string();
  const SweepOutcome o = run_sweep(unstable, opt);
  for (const auto& p : o.points) {
    EXPECT_FALSE(p.stable);
    EXPECT_FALSE(p.failed);
    EXPECT_GT(p.unstable_step, 0);
    EXPECT_NE(p.reason.find("blow-up"), std::string::npos);
  }
  for (const auto& r : o.rates) EXPECT_EQ(r.fitted, 0);  // no error value enters a fit
  const std::string table = sweep_table_markdown(unstable, o);
  EXPECT_NE(table.find("**unstable** at step"), std::string::npos);
  write_sweep_outputs(unstable, o, dir.string());
  std::ifstream csv(dir / "errors.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_NE(row.find(",unstable,"), std::string::npos) << row;
  // The record is kept: a rerun reads it back as unstable instead of running it.
  const SweepOutcome again = run_sweep(unstable, opt);
  EXPECT_TRUE(again.points[0].reused);
  EXPECT_FALSE(again.points[0].stable);
  EXPECT_EQ(again.points[0].unstable_step, o.points[0].unstable_step);
  // The stable schedule runs.
  const SweepOutcome ok = run_sweep(s, {});
  EXPECT_TRUE(ok.points[0].stable);
  std::filesystem::remove_all(dir);
}

// The text of the writer; tests/vtu reads a run's file back with VTK itself.
TEST(Vtk, UnstructuredGridHasOneVertexPerParticleAndUActive) {
  RunResult r;
  r.dimension = 2;
  r.x = {0.1, 0.2, 0.3, 0.4};
  r.w = {0.5, 0.5};
  r.u = {1.0, 2.0};
  r.u_exact = {1.5, 2.0};
  const std::string text = vtu_particles(r, "a -- title");
  EXPECT_EQ(text.rfind("<?xml version=\"1.0\"?>\n<!-- a - - title -->\n", 0), 0u) << text;
  EXPECT_NE(text.find("<Piece NumberOfPoints=\"2\" NumberOfCells=\"2\">"), std::string::npos);
  EXPECT_NE(text.find("<PointData Scalars=\"u\">\n<DataArray type=\"Float64\" Name=\"u\""), std::string::npos) << text;
  EXPECT_NE(text.find("NumberOfComponents=\"3\" format=\"ascii\">\n0.10000000000000001 0.20000000000000001 0 "
                      "0.29999999999999999 0.40000000000000002 0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("Name=\"connectivity\" format=\"ascii\">\n0 1\n"), std::string::npos);
  EXPECT_NE(text.find("Name=\"offsets\" format=\"ascii\">\n1 2\n"), std::string::npos);
  EXPECT_NE(text.find("Name=\"types\" format=\"ascii\">\n1 1\n"), std::string::npos);
  EXPECT_NE(text.find("Name=\"error\" format=\"ascii\">\n-0.5 0\n"), std::string::npos);
  for (const char* a : {"\"w\"", "\"u_exact\""}) EXPECT_NE(text.find(std::string("Name=") + a), std::string::npos) << a;
  // Without an exact solution (NaN u_exact) neither u_exact nor error.
  r.u_exact = {std::nan(""), std::nan("")};
  const std::string bare = vtu_particles(r, "t");
  EXPECT_EQ(bare.find("u_exact"), std::string::npos);
  EXPECT_EQ(bare.find("error"), std::string::npos);
}

}  // namespace
}  // namespace sphconv

namespace sphconv {
namespace {

// The space–time norm: the L¹(K_δ) error at a snapshot is that of a run that
// ends there (both land on it with the same cut step), and the trapezoid rule
// combines the snapshots with t_end.
TEST(Sweep, SpaceTimeNormIsTheTrapezoidOfSnapshotErrors) {
  const Study s = study_of("regime = \"fixed-neighbours\"\nh = [0.02]\neps0 = 0.08\nspacetime_t0 = 0.01\n"
                           "spacetime_snapshots = 2\nnorm = \"L1_loc_spacetime\"\n");
  const auto pts = sweep_points(s);
  ASSERT_EQ(pts[0].run_options.snapshot_times, (std::vector<double>{0.01, 0.03}));
  const RunResult r = run_scene(pts[0].scene, pts[0].run_options);
  ASSERT_EQ(r.snapshot_t.size(), 2u);
  Scene early = pts[0].scene;
  early.t_end = 0.01;
  const double e1 = run_scene(early).errors->l1_loc;
  EXPECT_NEAR(r.snapshot_l1_loc[0], e1, 1e-12 * e1);
  const double e2 = r.snapshot_l1_loc[1], e3 = r.errors->l1_loc;
  EXPECT_NEAR(r.l1_loc_spacetime, 0.5 * 0.02 * (e1 + e2) + 0.5 * 0.02 * (e2 + e3), 1e-14);
  const SweepOutcome o = run_sweep(s, {});
  EXPECT_NEAR(o.points[0].result->l1_loc_spacetime, r.l1_loc_spacetime, 1e-15);
  EXPECT_NE(sweep_table_markdown(s, o).find("L¹_loc(K_δ×[t0,T])"), std::string::npos);
}

}  // namespace
}  // namespace sphconv

namespace sphconv {
namespace {

// The progress line goes to stderr only when asked for (the CLI asks only
// when stderr is a terminal), and says how many points are done and which
// point runs.
TEST(Sweep, ProgressLineOnlyWhenAskedFor) {
  const Study s = study_of("regime = \"fixed-neighbours\"\nh = [0.02, 0.01]\neps0 = 0.06\n");
  testing::internal::CaptureStderr();
  run_sweep(s, {});
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  SweepOptions opt;
  opt.progress = true;
  testing::internal::CaptureStderr();
  run_sweep(s, opt);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("[2 of 2 done] point "), std::string::npos) << err;
  EXPECT_NE(err.find(" of 2: step "), std::string::npos) << err;
}

}  // namespace
}  // namespace sphconv
