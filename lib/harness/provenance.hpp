// Where a result came from, read when the result is written: the source
// tree's commit and whether it had uncommitted changes (git, run at that
// moment, not when CMake configured), the build (type, flags, compiler, the
// dependencies' versions), the machine (host name, CPU model) and the command
// line.  summary.json (lib/harness/run.cpp) and provenance.json (lib/harness/sweep_output.cpp)
// record it.  Nothing here can fail a run: what cannot be found is recorded
// as "unknown" with the reason.
//
// The binary identity of the sweep point records (lib/harness/build_identity.hpp) is
// a different thing and stays as it is: it decides whether a record is
// reused, so a field added here must not change it.
#pragma once

#include <optional>
#include <string>

#include "lib/harness/json.hpp"

namespace sphconv {

// The state of a git work tree: HEAD's commit and whether tracked files
// differ from it (`git status --porcelain --untracked-files=no` not empty).
// Without git, or outside a work tree, commit is "unknown", dirty is empty
// and note says why.
struct SourceTree {
  std::string commit = "unknown";
  std::optional<bool> dirty;
  std::string note;
};
SourceTree source_tree(const std::string& dir);

// The source directory this build was configured from.
std::string source_dir();

// a, single-quoted if a shell would split or expand it (as ' → '\'').
std::string shell_quote(const std::string& a);

// argv as one shell command line: arguments with characters a shell treats
// specially are single-quoted, so the line can be pasted back.
std::string shell_command_line(int argc, const char* const* argv);

// The provenance members, added to o in this order: command_line (empty for a library call), date
// (UTC), source_dir, git_commit, git_dirty (true, false or "unknown"),
// git_note, build_type, cxx_flags, compile_options, compiler,
// dependencies {Eigen, Boost, GSL, toml++, CLI11, OpenMP, nlohmann_json},
// host, cpu_model, hardware_threads.
void add_provenance(Json& o, const std::string& command_line);

// Where one sweep point was computed, kept in its record (lib/harness/sweep.cpp)
// so that tables collected elsewhere (`sweep --collect`) still say, per
// point, which machine, commit and command made it: the provenance of the
// collecting command describes only the collection.
struct PointOrigin {
  std::string date, host, git_commit, git_dirty, command_line;
};
// This process's origin (the source tree read once per process), with the
// date of the call.
PointOrigin point_origin(const std::string& command_line);
Json origin_json(const PointOrigin& origin);

}  // namespace sphconv
