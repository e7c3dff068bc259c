// Output files appear whole or not at all: written to a temporary name in the
// same directory and renamed (rename is atomic on POSIX file systems), so an
// interrupted run leaves no half-written result, and a failed write (a full
// disk, a directory in the way) leaves no temporary behind.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sphconv {

void write_file_atomically(const std::filesystem::path& path, const std::string& text);

// A set of files that belong together (a run's summary.json, particles.csv,
// particles.vtk): all are written to temporaries first and renamed only when
// every one was written; on any failure the temporaries are removed and no
// file of the set is left new.
void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

}  // namespace sphconv
