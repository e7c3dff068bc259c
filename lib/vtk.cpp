#include "lib/vtk.hpp"

#include <cmath>
#include <sstream>

namespace sphconv {

std::string vtk_particles(const RunResult& r, const std::string& title) {
  const std::size_t n = r.w.size();
  std::string head = title.substr(0, 255);
  for (char& c : head)
    if (c == '\n') c = ' ';
  std::ostringstream f;
  f.precision(12);
  f << "# vtk DataFile Version 3.0\n" << head << "\nASCII\nDATASET POLYDATA\nPOINTS " << n << " double\n";
  for (std::size_t k = 0; k < n; ++k) {
    for (int a = 0; a < 3; ++a) f << (a ? " " : "") << (a < r.dimension ? r.x[k * r.dimension + a] : 0.0);
    f << "\n";
  }
  // One vertex cell per particle: VERTICES n 2n, each "1 k".
  f << "VERTICES " << n << " " << 2 * n << "\n";
  for (std::size_t k = 0; k < n; ++k) f << "1 " << k << "\n";
  f << "POINT_DATA " << n << "\n";
  // Legacy VTK has no NaN literal that every reader accepts: without an exact
  // solution the u_exact and error arrays are left out.
  const bool has_exact = n > 0 && std::isfinite(r.u_exact[0]);
  auto scalars = [&](const char* name, auto value) {
    f << "SCALARS " << name << " double 1\nLOOKUP_TABLE default\n";
    for (std::size_t k = 0; k < n; ++k) f << value(k) << "\n";
  };
  scalars("w", [&](std::size_t k) { return r.w[k]; });
  scalars("u", [&](std::size_t k) { return r.u[k]; });
  if (has_exact) {
    scalars("u_exact", [&](std::size_t k) { return r.u_exact[k]; });
    scalars("error", [&](std::size_t k) { return r.u[k] - r.u_exact[k]; });
  }
  return f.str();
}

}  // namespace sphconv
