// Scene files: every key checked, errors that name the file, the line (for a
// missing key, its section's), the key and what was expected; overrides;
// nothing written for a bad scene or a blown-up run.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "lib/harness/run.hpp"
#include "lib/harness/scene.hpp"
#include "lib/harness/work_estimate.hpp"
#include "lib/method/solver.hpp"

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

// A scene file of this test's own (test name and pid): one shared name raced
// under ctest -j (4 of 7 failed with --repeat until-fail:40 -j6).
std::filesystem::path own_file(const std::string& tag = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::filesystem::temp_directory_path() /
         ("sphconv_scene_test_" + std::string(info->test_suite_name()) + "." + info->name() + tag + "_" +
          std::to_string(::getpid()) + ".toml");
}

std::string message_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  const auto path = own_file();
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
  EXPECT_NE(m.find(".toml:18: [discretization] epsilon: unknown key"), std::string::npos) << m;
}

TEST(Scene, MissingKeyNamesItsSection) {
  const auto m = message_of(replaced(kGood, "h = 0.01\n", ""));
  EXPECT_NE(m.find(":16: [discretization] h: missing; expected a number > 0"), std::string::npos) << m;
}

TEST(Scene, OutOfRangeAndWrongType) {
  EXPECT_NE(message_of(replaced(kGood, "h = 0.01", "h = -0.01")).find(":17: [discretization] h: expected a number > 0"),
            std::string::npos);
  EXPECT_NE(message_of(replaced(kGood, "eps = 0.05", "eps = 0.001")).find("[discretization] eps: expected eps >= 1.5 h"), std::string::npos);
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
  const auto path = own_file("ok");
  std::ofstream(path) << kGood;
  const Scene s = load_scene(path.string(), {"discretization.h=0.02", "model.velocity=[2.0]"});
  EXPECT_EQ(s.discretization.h, 0.02);
  EXPECT_EQ(s.model.velocity, std::vector<double>{2.0});
}

TEST(Scene, NSphMapsToTheSupportRadius) {
  const auto path = own_file();
  std::ofstream(path) << replaced(kGood, "eps = 0.05", "n_sph = 10");
  const Scene s = load_scene(path.string());
  // 1D: ω_1 = 2, ε = h n_sph / 2.
  EXPECT_NEAR(s.discretization.eps, 0.05, 1e-15);
}

// What used to pass silently or fail without file, line and key
// (tests/malformed/ holds the whole corpus, run through the command line).
TEST(Scene, NumbersAreFiniteAndExact) {
  EXPECT_NE(message_of(kGood, {"t_end=9007199254740993"}).find(":--set: [top level] t_end: expected an integer of magnitude at most 2^53"),
            std::string::npos);
  EXPECT_NE(message_of(kGood, {"t_end=inf"}).find("[top level] t_end: expected a finite number"), std::string::npos);
  EXPECT_NE(message_of(replaced(kGood, "kind = \"sine\"", "kind = \"sine\"\namplitude = nan")).find(":15: [initial] amplitude: expected a finite number"),
            std::string::npos);
  EXPECT_NE(message_of(kGood, {"domain.hi=[inf]"}).find("[domain] hi: expected a finite number"), std::string::npos);
  EXPECT_NE(message_of(kGood, {"domain.lo=[nan]"}).find("[domain] lo: expected a finite number"), std::string::npos);
  EXPECT_NE(message_of(kGood, {"domain.lo=0.0"}).find("[domain] lo: expected an array of 1 numbers, got 0.0"), std::string::npos);
  EXPECT_NE(message_of(kGood, {"domain.hi=[[1.0]]"}).find("[domain] hi: expected an array of 1 numbers"), std::string::npos);
  // Every int64 is a valid seed, read exactly.
  const auto path = own_file("seed");
  std::ofstream(path) << replaced(kGood, "eps = 0.05", "eps = 0.05\nparticles = \"jittered\"\nseed = 9223372036854775807");
  EXPECT_EQ(load_scene(path.string()).discretization.seed, 9223372036854775807ull);
}

TEST(Scene, ContradictoryOrIgnoredKeysAreRefused) {
  EXPECT_NE(message_of(replaced(kGood, "flux = \"linear\"", "flux = \"linear\"\nvelocity = [1.0]\nvelocity_field = \"sine\"\n"
                                                                   "velocity_field_parameters = { amplitude = 1.0 }"))
                .find("[model] velocity: expected either velocity (a constant V) or velocity_field, not both"),
            std::string::npos);
  EXPECT_NE(message_of(kGood, {"discretization.jitter=0.3"}).find("[discretization] jitter: expected no jitter unless particles = \"jittered\""),
            std::string::npos);
  EXPECT_NE(message_of(kGood, {"discretization.kappa_prime=0.1"}).find("[discretization] kappa_prime: expected 0 on a periodic domain"),
            std::string::npos);
  EXPECT_NE(message_of(kGood, {"errors.p=[]"}).find("[errors] p: expected a non-empty array"), std::string::npos);
  EXPECT_NE(message_of(std::string(kGood) + "\n[sweep]\nregime = \"theory\"\n").find(": [sweep]: not a scene key: this is a study"), std::string::npos);
  EXPECT_NE(message_of(kGood, {"discretization.eps=0.01"}).find("[discretization] eps: expected eps >= 1.5 h = 0.015"), std::string::npos);
}

TEST(Scene, ADirectoryIsNotAScene) {
  const auto dir = own_file("dir");
  std::filesystem::create_directories(dir);
  try {
    load_scene(dir.string());
    FAIL() << "a directory loaded";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  std::filesystem::remove(dir);
}

TEST(Scene, DegeneratePolygonsAreRefused) {
  const std::string polygon = replaced(replaced(replaced(kGood, "dimension = 1", "dimension = 2"),
                                                "shape = \"interval\"\nlo = [0.0]\nhi = [1.0]\nperiodic = true",
                                                "shape = \"polygon\"\nvertices = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]"),
                                       "kind = \"linear-advection\"", "kind = \"linear-advection\"\n");
  EXPECT_EQ(message_of(replaced(polygon, "[exact]\nkind = \"linear-advection\"\n", "")), "");
  const auto without_exact = replaced(polygon, "[exact]\nkind = \"linear-advection\"\n", "");
  EXPECT_NE(message_of(without_exact, {"domain.vertices=[[0,0],[5e-324,0],[0,1]]"}).find("[domain] vertices: expected distinct vertices"),
            std::string::npos);
  // A pentagram: every turn is to the left, and it goes round twice.
  EXPECT_NE(message_of(without_exact, {"domain.vertices=[[1.0,0.0],[-0.809017,0.587785],[0.309017,-0.951057],"
                                       "[0.309017,0.951057],[-0.809017,-0.587785]]"})
                .find("going round once"),
            std::string::npos);
}

TEST(Scene, WorkBeyondTheLimitsIsRefusedBeforeRunning) {
  EXPECT_NE(message_of(kGood, {"t_end=1e308"}).find("[top level] t_end: expected at most [limits] max_steps"), std::string::npos);
  EXPECT_NE(message_of(kGood, {"discretization.tau=5e-324"}).find("[discretization] tau: expected at most [limits] max_steps"),
            std::string::npos);
  EXPECT_NE(message_of(kGood, {"discretization.h=1e-19"}).find("[discretization] h: expected at most [limits] max_particles"),
            std::string::npos);
  // 1e7 particles with 1e6 neighbours: stored pairs are refused by max_pairs;
  // on the fly (what auto picks beyond max_pair_memory) they are only work.
  EXPECT_NE(message_of(kGood, {"discretization.h=1e-7", "discretization.pairs=\"stored\""})
                .find("[discretization] h: expected at most [limits] max_pairs"),
            std::string::npos);
  EXPECT_NE(message_of(kGood, {"discretization.h=1e-7"}).find("expected at most [limits] max_work"), std::string::npos);
  EXPECT_NE(message_of(kGood, {"discretization.pairs=\"cached\""}).find("[discretization] pairs: expected auto | stored | on-the-fly"),
            std::string::npos);
  EXPECT_NE(message_of(replaced(kGood, "kind = \"sine\"", "kind = \"square\"\nperiod = 1e-9\nend = 0.2500000005"))
                .find("[initial] kind: expected at most [limits] max_work"),
            std::string::npos);
  // The same data under Burgers with a Lax–Oleinik solution, which the
  // estimate prepares before sampling it: the tables it cannot build do not
  // hide the limit's message.
  const std::string burgers = replaced(replaced(kGood, "flux = \"linear\"", "flux = \"burgers\""),
                                       "kind = \"linear-advection\"", "kind = \"lax-oleinik\"");
  EXPECT_EQ(message_of(burgers), "");
  EXPECT_NE(message_of(replaced(burgers, "kind = \"sine\"", "kind = \"square\"\nperiod = 1e-9\nend = 0.2500000005"))
                .find("[initial] kind: expected at most [limits] max_work"),
            std::string::npos);
  // The estimate is the limit's only input: the same scene passes when the limit is raised.
  // t_end = 1e4 is about 2e6 steps of τ ≈ 0.005: refused under the default, accepted once raised.
  EXPECT_NE(message_of(kGood, {"t_end=1e4"}).find("estimated 2e+06"), std::string::npos);
  EXPECT_EQ(message_of(kGood, {"t_end=1e4", "limits.max_steps=3e6"}), "");
}

// The pair storage and the default threads read estimate_size, which builds
// no field: its sizes must be the full estimate's, on every committed
// study's scene (every domain, boundary model and scheme they use).
TEST(Scene, EstimatedSizesAreTheFullEstimatesOnEveryStudy) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SPHCONV_SOURCE_DIR) + "/studies")) {
    if (entry.path().extension() != ".toml") continue;
    std::ifstream in(entry.path());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text = text.substr(0, text.find("\n[sweep]"));
    const auto path = own_file(entry.path().stem().string());
    std::ofstream(path) << text;
    const Scene s = load_scene(path.string());
    std::filesystem::remove(path);
    const WorkEstimate full = estimate_work(s), size = estimate_size(s);
    EXPECT_EQ(size.particles, full.particles) << entry.path();
    EXPECT_EQ(size.neighbours, full.neighbours) << entry.path();
    EXPECT_EQ(size.pairs, full.pairs) << entry.path();
    EXPECT_EQ(pair_storage_of(s, size), pair_storage_of(s, full)) << entry.path();
    ++scenes;
  }
  EXPECT_GT(scenes, 50);
}

TEST(Scene, ABlownUpRunThrowsWithStepAndParticleAndWritesNothing) {
  // Linear advection of a square wave at 4× the CFL bound grows without limit.
  std::string text = replaced(kGood, "kind = \"sine\"", "kind = \"square\"");
  text = replaced(text, "numerical_flux = \"godunov\"", "numerical_flux = \"godunov\"\ncfl = 4.0");
  text = replaced(text, "t_end = 0.1", "t_end = 10.0");
  const auto path = own_file();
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
