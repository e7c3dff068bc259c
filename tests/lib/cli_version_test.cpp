// `sphconv --version`: the version, then the identity that sweep point records
// and provenance.json store (lib/harness/build_identity.hpp).  Each part is checked
// against an independent source: the version against CMake's project version,
// the commit and build against the library this test links (configured in the
// same tree), and the executable hash against the FNV-1a of the binary's bytes
// read here, so a wrong or stale field fails.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "lib/harness/build_identity.hpp"

namespace {

struct Output {
  std::string text;
  int exit_code = -1;
};

Output run_sphconv(const std::string& args) {
  Output o;
  FILE* p = popen((std::string(SPHCONV_BINARY) + " " + args + " 2>/dev/null").c_str(), "r");
  if (!p) return o;
  char buf[4096];
  std::size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) o.text.append(buf, n);
  const int status = pclose(p);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

TEST(CliVersion, PrintsVersionCommitBuildAndExecutableHash) {
  // Without a subcommand sphconv is a usage error (exit 2); --version is not.
  const Output o = run_sphconv("--version");
  EXPECT_EQ(o.exit_code, 0);
  std::ifstream exe(SPHCONV_BINARY, std::ios::binary);
  ASSERT_TRUE(exe);
  const std::string bytes{std::istreambuf_iterator<char>(exe), std::istreambuf_iterator<char>()};
  const std::string expected = std::string("sphconv ") + SPHCONV_VERSION + "\n" + "commit " + sphconv::git_commit() +
                               "; build " + sphconv::build_info() + "; executable fnv1a64:" +
                               sphconv::hex64(sphconv::fnv1a64(bytes)) + "\n";
  EXPECT_EQ(o.text, expected);
  // The commit is the build-time `git rev-parse HEAD` (40 hex digits, and
  // "-dirty" after them for a build from a modified tree) in a checkout;
  // "unknown" only outside one.
  const std::string c = sphconv::git_commit();
  const bool dirty = c.size() == 46 && c.ends_with("-dirty");
  EXPECT_TRUE(c == "unknown" || ((c.size() == 40 || dirty) && c.find_first_not_of("0123456789abcdef") == (dirty ? 40 : std::string::npos)))
      << c;
}

// cmake/git_commit.cmake on a throw-away repository: the commit of HEAD, and
// "-dirty" after it once a tracked file differs from HEAD.
TEST(CliVersion, TheCommitOfABuildFromAModifiedTreeIsMarked) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("sphconv_git_commit_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string q = "'" + dir.string() + "'";
  auto sh = [](const std::string& c) { return std::system(("(" + c + ") >/dev/null 2>&1").c_str()); };
  ASSERT_EQ(sh("cd " + q + " && git init -q && git config user.email t@t && git config user.name t && "
               "echo a > f && git add f && git commit -q -m one"),
            0);
  auto header = [&] {
    const std::string out = (dir / "commit.hpp").string();
    EXPECT_EQ(sh("cmake -DSRC=" + q + " -DOUT='" + out + "' -P '" SPHCONV_SOURCE_DIR "/cmake/git_commit.cmake'"), 0);
    std::ifstream f(out);
    return std::string{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
  };
  FILE* p = popen(("git -C " + q + " rev-parse HEAD").c_str(), "r");
  ASSERT_TRUE(p);
  char buf[64] = {};
  ASSERT_NE(fgets(buf, sizeof buf, p), nullptr);
  pclose(p);
  const std::string head = std::string(buf).substr(0, 40);
  EXPECT_NE(header().find("\"" + head + "\""), std::string::npos);
  ASSERT_EQ(sh("echo b > " + q + "/f"), 0);
  EXPECT_NE(header().find("\"" + head + "-dirty\""), std::string::npos);
  ASSERT_EQ(sh("cd " + q + " && git commit -q -am two"), 0);
  const std::string clean = header();
  EXPECT_EQ(clean.find("-dirty"), std::string::npos) << clean;
  fs::remove_all(dir);
}

}  // namespace
