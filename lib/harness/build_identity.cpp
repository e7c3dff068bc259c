#include "lib/harness/build_identity.hpp"

#include <fstream>
#include <vector>

#if __has_include("sphconv_git_commit.hpp")
#include "sphconv_git_commit.hpp"  // generated at build time (cmake/git_commit.cmake)
#endif

#ifndef SPHCONV_BUILD_INFO
#define SPHCONV_BUILD_INFO "unknown"
#endif
#ifndef SPHCONV_GIT_COMMIT
#define SPHCONV_GIT_COMMIT "unknown"
#endif

namespace sphconv {

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

std::string hex64(std::uint64_t v) {
  static const char* digits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) s[i] = digits[v & 0xf];
  return s;
}

std::string git_commit() { return SPHCONV_GIT_COMMIT; }
std::string build_info() { return SPHCONV_BUILD_INFO; }

namespace {

std::string executable_hash() {
  std::ifstream f("/proc/self/exe", std::ios::binary);
  if (!f) return "unknown";
  std::uint64_t h = 0xcbf29ce484222325ULL;
  std::vector<char> buf(1 << 20);
  while (f) {
    f.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h = fnv1a64(std::string_view(buf.data(), static_cast<std::size_t>(f.gcount())), h);
  }
  return "fnv1a64:" + hex64(h);
}

}  // namespace

std::string binary_identity() {
  static const std::string id = "commit " + git_commit() + "; build " + build_info() + "; executable " + executable_hash();
  return id;
}

}  // namespace sphconv
