#include "lib/harness/vtk.hpp"

#include <cmath>
#include <sstream>

namespace sphconv {

std::string vtu_particles(const RunResult& r, const std::string& title) {
  const std::size_t n = r.w.size();
  // An XML comment may not contain "--" nor span lines here.
  std::string head = title;
  for (char& c : head)
    if (c == '\n') c = ' ';
  for (std::size_t at; (at = head.find("--")) != std::string::npos;) head.replace(at, 2, "- -");
  std::ostringstream f;
  f.precision(17);
  f << "<?xml version=\"1.0\"?>\n<!-- " << head << " -->\n"
    << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
    << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n";
  // The XML reader parses ASCII numbers with the C++ streams, which take no
  // NaN literal: without an exact solution u_exact and error are left out.
  const bool has_exact = n > 0 && std::isfinite(r.u_exact[0]);
  auto array = [&](const char* type, const char* name, int components, std::size_t count, auto value) {
    f << "<DataArray type=\"" << type << "\"";
    if (name) f << " Name=\"" << name << "\"";
    if (components > 1) f << " NumberOfComponents=\"" << components << "\"";
    f << " format=\"ascii\">\n";
    for (std::size_t k = 0; k < count; ++k) f << value(k) << (k + 1 < count ? " " : "\n");
    f << "</DataArray>\n";
  };
  f << "<PointData Scalars=\"u\">\n";
  array("Float64", "u", 1, n, [&](std::size_t k) { return r.u[k]; });
  array("Float64", "w", 1, n, [&](std::size_t k) { return r.w[k]; });
  if (has_exact) {
    array("Float64", "u_exact", 1, n, [&](std::size_t k) { return r.u_exact[k]; });
    array("Float64", "error", 1, n, [&](std::size_t k) { return r.u[k] - r.u_exact[k]; });
  }
  f << "</PointData>\n<Points>\n";
  array("Float64", nullptr, 3, 3 * n, [&](std::size_t i) {
    const std::size_t k = i / 3;
    const int a = static_cast<int>(i % 3);
    return a < r.dimension ? r.x[k * r.dimension + a] : 0.0;
  });
  // Cell k is the vertex k: connectivity k, offset k + 1, type 1 (VTK_VERTEX).
  f << "</Points>\n<Cells>\n";
  array("Int64", "connectivity", 1, n, [](std::size_t k) { return k; });
  array("Int64", "offsets", 1, n, [](std::size_t k) { return k + 1; });
  array("UInt8", "types", 1, n, [](std::size_t) { return 1; });
  f << "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return f.str();
}

}  // namespace sphconv
