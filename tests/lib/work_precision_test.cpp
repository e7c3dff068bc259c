// Work–precision (lib/harness/work_precision.hpp) on synthetic errors.csv files whose
// answers are known in closed form: power laws e = C s^-p interpolate exactly
// in log–log, a target beyond the finest point is "not reached", unstable and
// round-off rows never enter a curve, and the Pareto front is the set of
// undominated points.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lib/harness/work_precision.hpp"

namespace sphconv {
namespace {

struct Row {
  double cpu, norms, error;
  std::string status = "ok";
};

std::filesystem::path write_study(const std::string& name, const std::string& scheme, const std::vector<Row>& rows) {
  const auto dir = std::filesystem::temp_directory_path() / "sphconv_wp_test" / name;
  std::filesystem::create_directories(dir);
  std::ofstream f(dir / "errors.csv");
  f << "index,h,scheme,cpu_seconds,norms_seconds,L1,L1_loc,status,unstable_step,reason\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    f << i << "," << 0.1 / (1 << i) << "," << scheme << ",";
    if (r.status == "ok") f << std::setprecision(17) << r.cpu << "," << r.norms << "," << r.error << "," << r.error << ",ok,,\n";
    else f << ",,,," << r.status << ",3,\"blew up, badly\"\n";
  }
  return dir;
}

TEST(WorkPrecision, PowerLawsInterpolateExactlyInLogLog) {
  // e = 0.1 s^-1/2 on solver seconds s = cpu − norms = 1, 4, 16, 64.
  std::vector<Row> rows;
  for (double s : {1.0, 4.0, 16.0, 64.0}) rows.push_back({s + 0.25 * s, 0.25 * s, 0.1 / std::sqrt(s)});
  const auto c = read_work_precision_curve(write_study("power", "sph", rows).string(), "power", "L1");
  ASSERT_EQ(c.points.size(), 4u);
  EXPECT_DOUBLE_EQ(c.points[2].solver_seconds, 16.0);
  for (double target : {0.07, 0.03, 0.0125}) {
    const auto s = seconds_at_error(c, target);
    ASSERT_TRUE(s);
    EXPECT_NEAR(*s, std::pow(0.1 / target, 2.0), 1e-12 * std::pow(0.1 / target, 2.0)) << target;
  }
  bool first = false;
  EXPECT_DOUBLE_EQ(*seconds_at_error(c, 0.2, &first), 1.0);  // reached at the coarsest point
  EXPECT_TRUE(first);
  EXPECT_FALSE(seconds_at_error(c, 0.01));  // finest error 0.0125
}

TEST(WorkPrecision, UnstableAndRoundOffRowsAreNotOnTheCurve) {
  const auto dir = write_study("skips", "fv1", {{1, 0, 0.1}, {2, 0, 0, "unstable"}, {4, 0, 3e-17}, {8, 0, 0.01}});
  const auto c = read_work_precision_curve(dir.string(), "skips", "L1");
  EXPECT_EQ(c.scheme, "fv1");
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_EQ(c.skipped, 2);
  // Between the two left (1 s, 0.1) and (8 s, 0.01): 0.0316… at √8 s.
  EXPECT_NEAR(*seconds_at_error(c, std::sqrt(0.1 * 0.01)), std::sqrt(8.0), 1e-12);
}

TEST(WorkPrecision, TheFrontIsTheUndominatedPoints) {
  std::vector<WorkPrecisionCurve> curves(2);
  curves[0].points = {{0, 0, 1.0, 0, 0.1}, {1, 0, 4.0, 0, 0.05}};
  curves[1].points = {{0, 0, 2.0, 0, 0.2}, {1, 0, 3.0, 0, 0.02}};
  mark_pareto_front(curves);
  EXPECT_TRUE(curves[0].points[0].pareto);   // the cheapest
  EXPECT_FALSE(curves[0].points[1].pareto);  // (3 s, 0.02) is cheaper and better
  EXPECT_FALSE(curves[1].points[0].pareto);  // (1 s, 0.1) dominates it
  EXPECT_TRUE(curves[1].points[1].pareto);
}

TEST(WorkPrecision, TheTableNamesTheCheapestSphSettingAndTheFiniteVolumeSeconds) {
  std::vector<WorkPrecisionCurve> curves;
  auto power = [](const std::string& name, const std::string& scheme, double c) {
    WorkPrecisionCurve k;
    k.name = name, k.scheme = scheme;
    for (int i = 0; i < 4; ++i) {
      const double s = std::pow(4.0, i);
      k.points.push_back({i, 0, s, 0.1 * s, c / std::sqrt(s)});
    }
    return k;
  };
  curves.push_back(power("sph-a", "sph", 0.2));
  curves.push_back(power("sph-b", "sph", 0.1));  // the cheaper SPH setting for every target
  curves.push_back(power("fv1", "fv1", 0.05));
  mark_pareto_front(curves);
  const std::string t = work_precision_table("t", "L1", curves, {0.03, 0.001});
  EXPECT_NE(t.find("| 0.03 | sph-b | 11.1 | 2.78 |"), std::string::npos) << t;  // (0.1/0.03)², (0.05/0.03)²
  EXPECT_NE(t.find("| 0.001 | not reached | – | not reached |"), std::string::npos) << t;
  EXPECT_NE(t.find("Norm quadrature is 9.1%"), std::string::npos) << t;  // 0.1 s per s of solver: 1/11
  EXPECT_THROW(read_work_precision_curve("/nonexistent/dir", "x", "L1"), std::runtime_error);
}

}  // namespace
}  // namespace sphconv
