// Output files appear whole or not at all: written to a temporary name in the
// same directory and renamed (rename is atomic on POSIX file systems), so an
// interrupted run leaves no half-written result.
#pragma once

#include <filesystem>
#include <string>

namespace sphconv {

void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace sphconv
