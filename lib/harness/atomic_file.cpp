#include "lib/harness/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace sphconv {

namespace {

// A temporary next to `path`, unique to this process and call (sweep
// threads write side by side).
std::filesystem::path temporary_for(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  return path.string() + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

void write_whole(const std::filesystem::path& tmp, const std::string& text) {
  std::ofstream f(tmp, std::ios::binary);
  f << text;
  f.close();  // a full disk shows up at the flush
  if (!f) throw std::runtime_error("cannot write " + tmp.string());
}

void remove_quietly(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::remove(p, ec);
}

}  // namespace

void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  std::vector<std::filesystem::path> tmps;
  try {
    for (const auto& [path, text] : files) {
      if (std::filesystem::is_directory(path))
        throw std::runtime_error("cannot write " + path.string() + ": a directory is in the way");
      tmps.push_back(temporary_for(path));
      write_whole(tmps.back(), text);
    }
  } catch (...) {
    for (const auto& t : tmps) remove_quietly(t);
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    std::filesystem::rename(tmps[i], files[i].first, ec);
    if (ec) {  // not expected after the checks above; leave no partial set
      for (std::size_t j = 0; j < i; ++j) remove_quietly(files[j].first);
      for (std::size_t j = i; j < files.size(); ++j) remove_quietly(tmps[j]);
      throw std::runtime_error("cannot rename " + tmps[i].string() + " to " + files[i].first.string() + ": " + ec.message());
    }
  }
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  write_files_atomically({{path, text}});
}

}  // namespace sphconv
