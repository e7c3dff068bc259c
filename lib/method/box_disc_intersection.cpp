#include "lib/method/box_disc_intersection.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sphconv {

BoxDiscIntersection intersect_box_disc(const Vec<2>& lo_abs, const Vec<2>& hi_abs, const Vec<2>& center,
                                       double R) {
  BoxDiscIntersection out;
  // Coordinates about the centre.
  const Vec<2> lo = lo_abs - center, hi = hi_abs - center;
  const double far_x = std::max(lo[0] * lo[0], hi[0] * hi[0]), far_y = std::max(lo[1] * lo[1], hi[1] * hi[1]);
  if (far_x + far_y <= R * R) {  // every corner in the disc: the box itself
    out.area = (hi_abs[0] - lo_abs[0]) * (hi_abs[1] - lo_abs[1]);
    out.centroid = 0.5 * (lo_abs + hi_abs);
    out.whole_box = true;
    return out;
  }
  const double a0 = std::max(lo[0], -R), a1 = std::min(hi[0], R);
  if (!(a1 > a0)) return out;
  // The breaks: where a horizontal side y = c (|c| < R) meets the circle.
  std::vector<double> breaks{a0, a1};
  for (double c : {lo[1], hi[1]})
    if (std::abs(c) < R)
      for (double x : {-std::sqrt(R * R - c * c), std::sqrt(R * R - c * c)})
        if (x > a0 && x < a1) breaks.push_back(x);
  std::sort(breaks.begin(), breaks.end());

  auto s = [R](double x) { return std::sqrt(std::max(0.0, R * R - x * x)); };
  auto S = [&](double x) { return 0.5 * (x * s(x) + R * R * std::asin(std::clamp(x / R, -1.0, 1.0))); };  // ∫ s
  auto XS = [&](double x) { const double v = s(x); return -v * v * v / 3.0; };                               // ∫ x s
  auto SS = [R](double x) { return R * R * x - x * x * x / 3.0; };                                          // ∫ s²

  double area = 0.0, mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = breaks[i], b = breaks[i + 1];
    if (!(b > a)) continue;
    const double m = 0.5 * (a + b), sm = s(m);
    // On (a, b): top = y1 or the arc +s, bottom = y0 or the arc −s.  No side
    // crosses the arc inside (a, b) (the crossings are breaks), so the test
    // at m decides for the whole piece; equality at m is a side tangent to
    // the circle (|y1| = R or |y0| = R), where the arc is the boundary
    // (with < and >, a cell tangent to the disc kept its whole area).
    const bool top_arc = sm <= hi[1], bottom_arc = -sm >= lo[1];
    const double top = top_arc ? sm : hi[1], bottom = bottom_arc ? -sm : lo[1];
    if (!(top > bottom)) continue;
    const double len = b - a, x_int = 0.5 * (b * b - a * a);
    const double s_int = S(b) - S(a), xs_int = XS(b) - XS(a), ss_int = SS(b) - SS(a);
    // ∫ (top − bottom), ∫ x (top − bottom), ∫ (top² − bottom²)/2.
    const double top_i = top_arc ? s_int : hi[1] * len, bottom_i = bottom_arc ? -s_int : lo[1] * len;
    const double top_x = top_arc ? xs_int : hi[1] * x_int, bottom_x = bottom_arc ? -xs_int : lo[1] * x_int;
    const double top_sq = top_arc ? ss_int : hi[1] * hi[1] * len, bottom_sq = bottom_arc ? ss_int : lo[1] * lo[1] * len;
    area += top_i - bottom_i;
    mx += top_x - bottom_x;
    my += 0.5 * (top_sq - bottom_sq);
  }
  if (!(area > 0.0)) return out;
  out.area = area;
  out.centroid = center + Vec<2>(mx / area, my / area);
  return out;
}

}  // namespace sphconv
