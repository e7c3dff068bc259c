// `sphconv --version`: the version, then the identity that sweep point records
// and provenance.json store (lib/harness/build_identity.hpp).  Each part is checked
// against an independent source: the version against CMake's project version,
// the commit and build against the library this test links (configured in the
// same tree), and the executable hash against the FNV-1a of the binary's bytes
// read here, so a wrong or stale field fails.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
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
  // The commit is the configure-time `git rev-parse HEAD` (40 hex digits) in
  // a checkout; "unknown" only outside one.
  EXPECT_TRUE(sphconv::git_commit().size() == 40 || sphconv::git_commit() == "unknown") << sphconv::git_commit();
}

}  // namespace
