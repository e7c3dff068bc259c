// The run-time provenance (lib/harness/provenance.hpp) of summary.json and
// provenance.json, each part checked against an independent source: the
// commit against `git rev-parse HEAD` of the source tree run here, the dirty
// flag against a temporary clone whose tracked file is then modified (never
// the tree under test), the command line against the arguments this test
// passed, and the points' resolved scenes against sweep_points().
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "lib/harness/json.hpp"
#include "lib/harness/provenance.hpp"
#include "lib/harness/sweep.hpp"

namespace sphconv {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// stdout of a shell command, and its exit code.
std::pair<std::string, int> shell(const std::string& command) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return {out, -1};
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  return {out, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

fs::path fresh_dir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("sphconv_provenance_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

bool git_available() { return shell("git --version > /dev/null 2>&1").second == 0; }

// The JSON text of a string member, as the writer escapes it (no quotes or
// backslashes in the values compared here).
std::string member(const std::string& key, const std::string& value) { return "\"" + key + "\": \"" + value + "\""; }

TEST(Provenance, SummaryRecordsTheCommitAtRunTimeAndTheCommandLine) {
  if (!git_available()) GTEST_SKIP() << "git is not installed: the commit cannot be compared";
  const fs::path dir = fresh_dir("summary");
  const std::string args = std::string(" run ") + SPHCONV_SOURCE_DIR +
                           "/tests/malformed/good/quick.toml --set discretization.h=0.02 --out " + (dir / "out").string();
  ASSERT_EQ(shell(std::string(SPHCONV_BINARY) + args + " > /dev/null").second, 0);
  const std::string json = read(dir / "out" / "summary.json");
  const auto [head, head_code] = shell(std::string("git -C ") + SPHCONV_SOURCE_DIR + " rev-parse HEAD 2>/dev/null");
  ASSERT_EQ(head_code, 0) << "the source tree is not a git work tree";
  EXPECT_NE(json.find(member("git_commit", trimmed(head))), std::string::npos) << json;
  const auto [status, status_code] =
      shell(std::string("git -C ") + SPHCONV_SOURCE_DIR +
            " status --porcelain --untracked-files=no -- . ':(exclude)studies/results'");
  ASSERT_EQ(status_code, 0);
  EXPECT_NE(json.find(std::string("\"git_dirty\": ") + (status.empty() ? "false" : "true")), std::string::npos) << json;
  EXPECT_NE(json.find(member("command_line", std::string(SPHCONV_BINARY) + args)), std::string::npos) << json;
  EXPECT_NE(json.find(member("source_dir", SPHCONV_SOURCE_DIR)), std::string::npos) << json;
  fs::remove_all(dir);
}

TEST(Provenance, DirtyFlagFollowsTrackedFilesOfATemporaryClone) {
  if (!git_available()) GTEST_SKIP() << "git is not installed";
  const fs::path dir = fresh_dir("clone");
  const fs::path clone = dir / "src";
  ASSERT_EQ(shell(std::string("git clone -q ") + SPHCONV_SOURCE_DIR + " " + clone.string() + " 2>&1").second, 0);
  const std::string head = trimmed(shell("git -C " + clone.string() + " rev-parse HEAD").first);
  SourceTree t = source_tree(clone.string());
  EXPECT_EQ(t.commit, head);
  ASSERT_TRUE(t.dirty.has_value()) << t.note;
  EXPECT_FALSE(*t.dirty) << t.note;
  // An untracked file is not a change to the tree the build came from.
  std::ofstream(clone / "untracked.txt") << "x\n";
  t = source_tree(clone.string());
  ASSERT_TRUE(t.dirty.has_value());
  EXPECT_FALSE(*t.dirty);
  // Nor is a rewritten study result (an output of the harness).
  std::ofstream(clone / "studies" / "results" / "wp-shock.md", std::ios::app) << "\na regenerated line\n";
  t = source_tree(clone.string());
  ASSERT_TRUE(t.dirty.has_value());
  EXPECT_FALSE(*t.dirty);
  // A modified tracked file is.
  std::ofstream(clone / "README.md", std::ios::app) << "\nan uncommitted line\n";
  t = source_tree(clone.string());
  ASSERT_TRUE(t.dirty.has_value());
  EXPECT_TRUE(*t.dirty);
  EXPECT_EQ(t.commit, head);
  EXPECT_NE(t.note.find("uncommitted"), std::string::npos) << t.note;
  fs::remove_all(dir);
}

TEST(Provenance, OutsideAWorkTreeTheCommitIsUnknownWithTheReason) {
  const fs::path dir = fresh_dir("bare");  // under the temporary directory, not in a work tree
  const SourceTree t = source_tree(dir.string());
  EXPECT_EQ(t.commit, "unknown");
  EXPECT_FALSE(t.dirty.has_value());
  EXPECT_FALSE(t.note.empty());
  const SourceTree none = source_tree("");
  EXPECT_EQ(none.commit, "unknown");
  EXPECT_FALSE(none.note.empty());
  fs::remove_all(dir);
}

TEST(Provenance, ShellCommandLineQuotesWhatAShellWouldSplit) {
  const char* argv[] = {"sphconv", "sweep", "s.toml", "--set", "initial.kind=\"step\"", "--set", "a b", "it's", "--quick"};
  EXPECT_EQ(shell_command_line(9, argv),
            "sphconv sweep s.toml --set 'initial.kind=\"step\"' --set 'a b' 'it'\\''s' --quick");
  // The quoted line, given back to a shell, is the same arguments.
  const auto [echoed, code] = shell("printf '%s|' " + shell_command_line(9, argv));
  ASSERT_EQ(code, 0);
  EXPECT_EQ(echoed, "sphconv|sweep|s.toml|--set|initial.kind=\"step\"|--set|a b|it's|--quick|");
}

// A fixed-neighbours study of periodic linear advection of sin 2πx, ending at
// t_end with the spacings h_list; the caller appends the rest of [sweep].
std::string sine_study(const std::string& t_end, const std::string& h_list) {
  return "dimension = 1\nt_end = " + t_end + "\n" + R"([domain]
shape = "interval"
lo = [0.0]
hi = [1.0]
periodic = true
[model]
flux = "linear"
[initial]
kind = "sine"
[discretization]
h = 0.02
eps = 0.08
[exact]
kind = "linear-advection"
[sweep]
regime = "fixed-neighbours"
)" + "h = " + h_list + "\n";
}

// A sweep through the command line: provenance.json records the command with
// --set and --quick, the commit, and every point's resolved scene.
TEST(Provenance, SweepProvenanceListsCommandCommitAndEveryPointsScene) {
  const fs::path dir = fresh_dir("sweep");
  const fs::path study = dir / "study.toml", out = dir / "out";
  std::ofstream(study) << sine_study("0.1", "[0.04, 0.02, 0.01, 0.005]") << R"(eps0 = 0.16
h0 = 0.04
quick_points = 2
)";
  const std::string args = " sweep " + study.string() + " --set discretization.cfl=0.4 --quick --out " + out.string();
  ASSERT_EQ(shell(std::string(SPHCONV_BINARY) + args + " > /dev/null").second, 0);
  const std::string json = read(out / "provenance.json");
  EXPECT_NE(json.find(member("command_line", std::string(SPHCONV_BINARY) + args)), std::string::npos) << json;
  if (git_available()) {
    const std::string head = trimmed(shell(std::string("git -C ") + SPHCONV_SOURCE_DIR + " rev-parse HEAD").first);
    EXPECT_NE(json.find(member("git_commit", head)), std::string::npos) << json;
  }
  // --quick: two points, each with the fingerprint its record holds.
  const auto points = sweep_points(load_study(study.string(), {"discretization.cfl=0.4"}));
  ASSERT_EQ(points.size(), 4u);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::string escaped;  // the fingerprint as a JSON string
    for (char c : points[i].fingerprint) escaped += c == '\n' ? std::string("\\n") : c == '"' ? std::string("\\\"") : std::string(1, c);
    EXPECT_EQ(json.find("\"resolved_scene\": \"" + escaped + "\"") != std::string::npos, i < 2) << i << "\n" << json;
  }
  fs::remove_all(dir);
}

// Points computed by separate commands (as GNU parallel or a Slurm array runs
// them) and collected by another: provenance.json's command line is the
// collecting one, and each point says which command, host and commit
// computed it (its record keeps them).
TEST(Provenance, CollectedPointsKeepTheCommandThatComputedThem) {
  const fs::path dir = fresh_dir("collect");
  const fs::path study = dir / "study.toml", out = dir / "out";
  std::ofstream(study) << sine_study("0.05", "[0.04, 0.02]") << R"(eps0 = 0.16
h0 = 0.04
)";
  const std::string binary = SPHCONV_BINARY;
  std::string point_command[2];
  for (int i = 0; i < 2; ++i) {
    point_command[i] = binary + " sweep " + study.string() + " --point " + std::to_string(i) + " --out " + out.string();
    ASSERT_EQ(shell(point_command[i] + " > /dev/null 2>&1").second, 0) << point_command[i];
  }
  const std::string collect = binary + " sweep " + study.string() + " --collect " + out.string();
  ASSERT_EQ(shell(collect + " > /dev/null 2>&1").second, 0) << collect;
  const Json prov = Json::parse(read(out / "provenance.json"));
  EXPECT_EQ(prov["command_line"], collect);
  ASSERT_EQ(prov["points"].size(), 2u);
  const std::string host = trimmed(shell("uname -n").first);
  for (int i = 0; i < 2; ++i) {
    const Json& computed = prov["points"][i]["computed"];
    ASSERT_TRUE(computed.is_object()) << prov["points"][i];
    EXPECT_EQ(computed["command_line"], point_command[i]);
    EXPECT_EQ(computed["host"], host);
    if (git_available()) {
      EXPECT_EQ(computed["git_commit"], trimmed(shell(std::string("git -C ") + SPHCONV_SOURCE_DIR + " rev-parse HEAD").first));
    }
    EXPECT_EQ(prov["points"][i]["binary"], prov["binary"]);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sphconv
