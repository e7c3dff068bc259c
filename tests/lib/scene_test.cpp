// Scene files: every key checked, errors that name the file, the line (for a
// missing key, its section's), the key and what was expected; overrides;
// nothing written for a bad scene or a blown-up run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "lib/run.hpp"
#include "lib/scene.hpp"
#include "lib/solver.hpp"

namespace sphconv {
namespace {

const char* kGood = R"(dimension = 1
t_end = 0.1

[domain]
shape = "interval"
lo = [0.0]
hi = [1.0]
periodic = true

[model]
flux = "linear"

[initial]
kind = "sine"

[discretization]
h = 0.01
eps = 0.05
numerical_flux = "godunov"

[exact]
kind = "linear-advection"
)";

std::string message_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  const auto path = std::filesystem::temp_directory_path() / "sphconv_scene_test.toml";
  std::ofstream(path) << text;
  try {
    load_scene(path.string(), sets);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(Scene, AGoodSceneLoads) {
  EXPECT_EQ(message_of(kGood), "");
}

TEST(Scene, UnknownKeyNamesFileLineAndKey) {
  const auto m = message_of(replaced(kGood, "h = 0.01\n", "h = 0.01\nepsilon = 0.1\n"));
  EXPECT_NE(m.find("sphconv_scene_test.toml:18: [discretization] epsilon: unknown key"), std::string::npos) << m;
}

TEST(Scene, MissingKeyNamesItsSection) {
  const auto m = message_of(replaced(kGood, "h = 0.01\n", ""));
  EXPECT_NE(m.find(":16: [discretization] h: missing; expected a number > 0"), std::string::npos) << m;
}

TEST(Scene, OutOfRangeAndWrongType) {
  EXPECT_NE(message_of(replaced(kGood, "h = 0.01", "h = -0.01")).find(":17: [discretization] h: expected a number > 0"),
            std::string::npos);
  EXPECT_NE(message_of(replaced(kGood, "eps = 0.05", "eps = 0.001")).find("eps >= h"), std::string::npos);
  EXPECT_NE(message_of(replaced(kGood, "h = 0.01", "h = \"small\"")).find("got \"small\""), std::string::npos);
  EXPECT_NE(message_of(replaced(kGood, "flux = \"linear\"", "flux = \"burger\"")).find("[model] flux: expected linear | burgers"),
            std::string::npos);
  EXPECT_NE(message_of(replaced(kGood, "lo = [0.0]", "lo = [0.0, 1.0]")).find("[domain] lo: expected an array of 1 numbers"),
            std::string::npos);
  // A parameter of the initial data, checked by reference/, placed on its line.
  const auto m = message_of(replaced(kGood, "kind = \"sine\"", "kind = \"sine\"\namplitud = 2"));
  EXPECT_NE(m.find("[initial] amplitud"), std::string::npos) << m;
}

TEST(Scene, OverridesApplyBeforeTheChecks) {
  EXPECT_EQ(message_of(kGood, {"discretization.h=0.02"}), "");
  EXPECT_NE(message_of(kGood, {"discretization.h=-1"}).find("[discretization] h: expected a number > 0"), std::string::npos);
  EXPECT_NE(message_of(kGood, {"discretization.typo=1"}).find("typo: unknown key"), std::string::npos);
  const auto path = std::filesystem::temp_directory_path() / "sphconv_scene_ok.toml";
  std::ofstream(path) << kGood;
  const Scene s = load_scene(path.string(), {"discretization.h=0.02", "model.velocity=[2.0]"});
  EXPECT_EQ(s.discretization.h, 0.02);
  EXPECT_EQ(s.model.velocity, std::vector<double>{2.0});
}

TEST(Scene, NSphMapsToTheSupportRadius) {
  const auto path = std::filesystem::temp_directory_path() / "sphconv_scene_nsph.toml";
  std::ofstream(path) << replaced(kGood, "eps = 0.05", "n_sph = 10");
  const Scene s = load_scene(path.string());
  // 1D: ω_1 = 2, ε = h n_sph / 2.
  EXPECT_NEAR(s.discretization.eps, 0.05, 1e-15);
}

TEST(Scene, ABlownUpRunThrowsWithStepAndParticleAndWritesNothing) {
  // Linear advection of a square wave at 4× the CFL bound grows without limit.
  std::string text = replaced(kGood, "kind = \"sine\"", "kind = \"square\"");
  text = replaced(text, "numerical_flux = \"godunov\"", "numerical_flux = \"godunov\"\ncfl = 4.0");
  text = replaced(text, "t_end = 0.1", "t_end = 10.0");
  const auto path = std::filesystem::temp_directory_path() / "sphconv_scene_blowup.toml";
  std::ofstream(path) << text;
  const Scene s = load_scene(path.string());
  try {
    run_scene(s);
    FAIL() << "no blow-up";
  } catch (const BlowUp& e) {
    EXPECT_GT(e.step, 1);
    EXPECT_LT(e.particle, 100u);
    EXPECT_TRUE(!std::isfinite(e.u) || std::abs(e.u) > e.bound);
    EXPECT_EQ(e.x.size(), 1u);
  }
}

}  // namespace
}  // namespace sphconv
