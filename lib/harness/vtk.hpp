// A VTK XML UnstructuredGrid file (particles.vtu: ASCII, one VTK_VERTEX cell
// per particle) of the final particles, in creation order: point data u (the
// active scalars, what ParaView colours by when the file opens), w and, when
// the scene names an exact solution, u_exact and error = u − u_exact.
// Numbers are written with 17 significant digits, so they read back as the
// doubles of particles.csv.  1D and 2D particles get zero y/z coordinates.
// ParaView, VisIt and python3-vtk9 (vtkXMLUnstructuredGridReader) open it;
// tests/vtu reads it back with the last.
#pragma once

#include <string>

#include "lib/harness/run.hpp"

namespace sphconv {

// `title` goes into an XML comment after the declaration (one line).
std::string vtu_particles(const RunResult& result, const std::string& title);

}  // namespace sphconv
