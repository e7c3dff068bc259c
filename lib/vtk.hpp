// A VTK legacy file (ASCII, POLYDATA with one vertex per particle) of the
// final particles: point data w, u and, when the scene names an exact solution, u_exact and
// error = u − u_exact.  ParaView
// and VisIt open it directly; 1D and 2D particles get zero y/z coordinates.
#pragma once

#include <string>

#include "lib/run.hpp"

namespace sphconv {

// `title` goes to the file's header line (one line, at most 255 characters).
std::string vtk_particles(const RunResult& result, const std::string& title);

}  // namespace sphconv
