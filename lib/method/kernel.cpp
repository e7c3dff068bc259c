#include "lib/method/kernel.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sphconv {

namespace {

struct KernelName {
  KernelKind kind;
  const char* name;
};
constexpr KernelName kNames[] = {
    {KernelKind::cubic_spline, "cubic-spline"},
    {KernelKind::quintic_spline, "quintic-spline"},
    {KernelKind::wendland_c2, "wendland-c2"},
    {KernelKind::wendland_c4, "wendland-c4"},
};

double cube(double x) { return x * x * x; }
double pow4(double x) { return x * x * x * x; }
double pow5(double x) { return x * x * x * x * x; }
double pow6(double x) { return cube(x) * cube(x); }

}  // namespace

KernelKind kernel_from_name(const std::string& name) {
  for (const auto& k : kNames)
    if (name == k.name) return k.kind;
  throw std::invalid_argument("unknown kernel '" + name + "'");
}

std::string kernel_name(KernelKind kind) {
  for (const auto& k : kNames)
    if (kind == k.kind) return k.name;
  return "?";
}

std::vector<std::string> kernel_names() {
  std::vector<std::string> names;
  for (const auto& k : kNames) names.emplace_back(k.name);
  return names;
}

// Profiles in q = r/ε. The splines are the classical M4 and M6 written in
// s = r/h with h = ε/2 (cubic) and h = ε/3 (quintic), so that the support is q ≤ 1.
double kernel_profile(KernelKind kind, int dim, double q) {
  if (q >= 1.0) return 0.0;
  switch (kind) {
    case KernelKind::cubic_spline: {
      const double s = 2.0 * q;
      return s < 1.0 ? 1.0 - 1.5 * s * s + 0.75 * cube(s) : 0.25 * cube(2.0 - s);
    }
    case KernelKind::quintic_spline: {
      const double s = 3.0 * q;
      double w = pow5(3.0 - s);
      if (s < 2.0) w -= 6.0 * pow5(2.0 - s);
      if (s < 1.0) w += 15.0 * pow5(1.0 - s);
      return w;
    }
    case KernelKind::wendland_c2:
      return dim == 1 ? cube(1.0 - q) * (1.0 + 3.0 * q) : pow4(1.0 - q) * (1.0 + 4.0 * q);
    case KernelKind::wendland_c4:
      return dim == 1 ? pow5(1.0 - q) * (1.0 + 5.0 * q + 8.0 * q * q)
                      : pow6(1.0 - q) * (1.0 + 6.0 * q + 35.0 / 3.0 * q * q);
  }
  return 0.0;
}

double kernel_normalisation(KernelKind kind, int dim) {
  constexpr double pi = std::numbers::pi;
  if (dim < 1 || dim > 3) throw std::invalid_argument("kernel dimension must be 1, 2 or 3");
  const int d = dim - 1;
  switch (kind) {
    case KernelKind::cubic_spline: {
      constexpr double s[] = {4.0 / 3.0, 40.0 / (7.0 * pi), 8.0 / pi};
      return s[d];
    }
    case KernelKind::quintic_spline: {
      constexpr double s[] = {1.0 / 40.0, 63.0 / (478.0 * pi), 9.0 / (40.0 * pi)};
      return s[d];
    }
    case KernelKind::wendland_c2: {
      constexpr double s[] = {5.0 / 4.0, 7.0 / pi, 21.0 / (2.0 * pi)};
      return s[d];
    }
    case KernelKind::wendland_c4: {
      constexpr double s[] = {3.0 / 2.0, 9.0 / pi, 495.0 / (32.0 * pi)};
      return s[d];
    }
  }
  return 0.0;
}

}  // namespace sphconv
