// Which binary produced a number: the commit and build of the library, and a
// hash of the running executable's bytes.  The commit is read when CMake
// configures (a later commit, or an uncommitted edit, leaves it unchanged),
// so the executable hash is what tells two builds apart: any rebuild that
// changes the code changes it, and a bitwise identical relink does not.
// Sweep point records store it and are rerun when it differs (lib/harness/sweep.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace sphconv {

// 64-bit FNV-1a of the bytes: a check against truncation and accidental
// damage of a record, not against deliberate forgery.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed = 0xcbf29ce484222325ULL);
std::string hex64(std::uint64_t v);

std::string git_commit();  // of the source tree when the binary was built
std::string build_info();  // compiler, build type, flags
// "commit C; build B; executable fnv1a64:H" (H of /proc/self/exe, "unknown"
// where it cannot be read).  Computed once per process.
std::string binary_identity();

}  // namespace sphconv
