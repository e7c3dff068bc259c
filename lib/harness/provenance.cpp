#include "lib/harness/provenance.hpp"

#include <sys/wait.h>
#include <unistd.h>
#include <omp.h>

#include <CLI/Version.hpp>
#include <Eigen/Core>
#include <boost/version.hpp>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <gsl/gsl_version.h>
#include <thread>
#include <toml++/toml.h>


#ifndef SPHCONV_SOURCE_DIR
#define SPHCONV_SOURCE_DIR ""
#endif
#ifndef SPHCONV_BUILD_TYPE
#define SPHCONV_BUILD_TYPE "unknown"
#endif
#ifndef SPHCONV_CXX_FLAGS
#define SPHCONV_CXX_FLAGS "unknown"
#endif
#ifndef SPHCONV_COMPILE_OPTIONS
#define SPHCONV_COMPILE_OPTIONS "unknown"
#endif
#ifndef SPHCONV_COMPILER
#define SPHCONV_COMPILER "unknown"
#endif

namespace sphconv {

namespace {

bool shell_safe(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         std::string_view("_-./=:,+@%").find(c) != std::string_view::npos;
}

struct Command {
  std::string output;  // stdout and stderr
  int status = -1;     // the exit code; -1 if it could not be run
};

Command run_command(const std::string& command) {
  Command c;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return c;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) c.output.append(buf, n);
  const int status = pclose(p);
  c.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return c;
}

std::string first_line(const std::string& s) {
  const std::string line = s.substr(0, s.find('\n'));
  return line.empty() ? "no output" : line;
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0 || !buf[0]) return "unknown";
  return buf;
}

std::string cpu_model() {
  std::ifstream f("/proc/cpuinfo");
  for (std::string line; std::getline(f, line);)
    if (line.rfind("model name", 0) == 0) {
      std::size_t at = line.find(':');
      if (at == std::string::npos) break;
      at = line.find_first_not_of(" \t", at + 1);
      return at == std::string::npos ? "unknown" : line.substr(at);
    }
  return "unknown (no \"model name\" in /proc/cpuinfo)";
}

#define SPHCONV_STR2(x) #x
#define SPHCONV_STR(x) SPHCONV_STR2(x)

Json dependency_versions() {
  Json d;
  d["Eigen"] = SPHCONV_STR(EIGEN_WORLD_VERSION) "." SPHCONV_STR(EIGEN_MAJOR_VERSION) "." SPHCONV_STR(EIGEN_MINOR_VERSION);
  d["Boost"] = std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000) + "." +
               std::to_string(BOOST_VERSION % 100);
  d["GSL"] = GSL_VERSION;
  d["toml++"] = SPHCONV_STR(TOML_LIB_MAJOR) "." SPHCONV_STR(TOML_LIB_MINOR) "." SPHCONV_STR(TOML_LIB_PATCH);
  d["CLI11"] = CLI11_VERSION;
  // _OPENMP: the date (yyyymm) of the OpenMP specification the compiler implements.
  d["OpenMP"] = "_OPENMP " SPHCONV_STR(_OPENMP);
  d["nlohmann_json"] = SPHCONV_STR(NLOHMANN_JSON_VERSION_MAJOR) "." SPHCONV_STR(NLOHMANN_JSON_VERSION_MINOR) "." SPHCONV_STR(
      NLOHMANN_JSON_VERSION_PATCH);
  return d;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return date;
}

}  // namespace

std::string shell_quote(const std::string& a) {
  bool safe = !a.empty();
  for (char c : a) safe = safe && shell_safe(c);
  if (safe) return a;
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string source_dir() { return SPHCONV_SOURCE_DIR; }

SourceTree source_tree(const std::string& dir) {
  SourceTree t;
  if (dir.empty()) {
    t.note = "no source directory known to this build";
    return t;
  }
  const Command head = run_command("git -C " + shell_quote(dir) + " rev-parse HEAD");
  if (head.status == 127 || head.status == -1) {
    t.note = "git could not be run: " + first_line(head.output);
    return t;
  }
  if (head.status != 0) {
    t.note = "git rev-parse HEAD in " + dir + " failed: " + first_line(head.output);
    return t;
  }
  t.commit = first_line(head.output);
  // The committed study results are outputs, not sources: a sweep that
  // rewrites them (one study after another in a regeneration) leaves the
  // build's tree as clean as it found it.
  const Command status = run_command("git -C " + shell_quote(dir) +
                                     " status --porcelain --untracked-files=no -- . ':(exclude)studies/results'");
  if (status.status != 0) {
    t.note = "git status in " + dir + " failed: " + first_line(status.output);
    return t;
  }
  t.dirty = !status.output.empty();
  if (*t.dirty) t.note = "uncommitted changes to tracked files: the build may differ from the commit";
  return t;
}

std::string shell_command_line(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) line += (i ? " " : "") + shell_quote(argv[i]);
  return line;
}

void add_provenance(Json& o, const std::string& command_line) {
  const SourceTree tree = source_tree(source_dir());
  o["command_line"] = command_line;
  o["date"] = utc_now();
  o["source_dir"] = source_dir();
  o["git_commit"] = tree.commit;
  if (tree.dirty) o["git_dirty"] = *tree.dirty;
  else o["git_dirty"] = "unknown";
  o["git_note"] = tree.note;
  o["build_type"] = SPHCONV_BUILD_TYPE;
  o["cxx_flags"] = SPHCONV_CXX_FLAGS;
  o["compile_options"] = SPHCONV_COMPILE_OPTIONS;
  o["compiler"] = SPHCONV_COMPILER;
  o["dependencies"] = dependency_versions();
  o["host"] = host_name();
  o["cpu_model"] = cpu_model();
  o["hardware_threads"] = std::thread::hardware_concurrency();
}

PointOrigin point_origin(const std::string& command_line) {
  // git runs twice per call of source_tree: once per process is enough for
  // the hundreds of points of a sweep.
  static const SourceTree tree = source_tree(source_dir());
  static const std::string host = host_name();
  PointOrigin o;
  o.date = utc_now();
  o.host = host;
  o.git_commit = tree.commit;
  o.git_dirty = tree.dirty ? (*tree.dirty ? "true" : "false") : "unknown";
  o.command_line = command_line;
  return o;
}

Json origin_json(const PointOrigin& origin) {
  return Json{{"date", origin.date},
              {"host", origin.host},
              {"git_commit", origin.git_commit},
              {"git_dirty", origin.git_dirty},
              {"command_line", origin.command_line}};
}

}  // namespace sphconv
