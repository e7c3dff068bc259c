#include "lib/method/box_ball_intersection.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <boost/math/quadrature/gauss.hpp>

#include "lib/method/box_disc_intersection.hpp"

namespace sphconv {

BoxBallIntersection intersect_box_ball(const Vec<3>& lo_abs, const Vec<3>& hi_abs, const Vec<3>& center,
                                       double R) {
  BoxBallIntersection out;
  const Vec<3> lo = lo_abs - center, hi = hi_abs - center;  // about the centre
  double far = 0.0, near = 0.0;
  for (int a = 0; a < 3; ++a) {
    far += std::max(lo[a] * lo[a], hi[a] * hi[a]);
    const double c = std::clamp(0.0, lo[a], hi[a]);
    near += c * c;
  }
  if (far <= R * R) {  // every corner in the ball: the box itself
    out.volume = (hi_abs - lo_abs).prod();
    out.centroid = 0.5 * (lo_abs + hi_abs);
    out.whole_box = true;
    return out;
  }
  if (!(near < R * R)) return out;  // the box misses the open ball
  const double z0 = std::max(lo[2], -R), z1 = std::min(hi[2], R);
  if (!(z1 > z0)) return out;

  // The breaks in z: where the section radius s(z) equals the distance from
  // the axis to a side line (|x| = const or |y| = const) or to a corner of
  // the rectangle.
  std::vector<double> distances{std::abs(lo[0]), std::abs(hi[0]), std::abs(lo[1]), std::abs(hi[1])};
  for (double x : {lo[0], hi[0]})
    for (double y : {lo[1], hi[1]}) distances.push_back(std::hypot(x, y));
  std::vector<double> breaks{z0, z1};
  for (double d : distances)
    if (d < R)
      for (double z : {-std::sqrt(R * R - d * d), std::sqrt(R * R - d * d)})
        if (z > z0 && z < z1) breaks.push_back(z);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());

  const Vec<2> lo2(lo[0], lo[1]), hi2(hi[0], hi[1]);
  const auto section = [&](double z) {
    const double s = std::sqrt(std::max(0.0, R * R - z * z));
    return intersect_box_disc(lo2, hi2, Vec<2>::Zero(), s);
  };
  // Each piece by 30-point Gauss–Legendre after z = a + (b − a)(3t² − 2t³):
  // the substitution's dz/dt vanishes at both ends, which turns the
  // square-root behaviour of the section there into a smooth integrand in t.
  using Rule = boost::math::quadrature::gauss<double, 30>;
  double volume = 0.0, mx = 0.0, my = 0.0, mz = 0.0;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = breaks[i], b = breaks[i + 1];
    if (!(b > a)) continue;
    const auto add = [&](double t, double weight) {  // t in (0, 1)
      const double z = a + (b - a) * t * t * (3.0 - 2.0 * t);
      const double dz = (b - a) * 6.0 * t * (1.0 - t) * weight;
      const auto c = section(z);
      if (!(c.area > 0.0)) return;
      volume += c.area * dz;
      mx += c.area * c.centroid[0] * dz;
      my += c.area * c.centroid[1] * dz;
      mz += z * c.area * dz;
    };
    // Rule::abscissa() are the non-negative nodes on [−1, 1] (0 first when
    // the order is odd; 30 is even), mapped here to t = (1 ± x)/2.
    const auto& x = Rule::abscissa();
    const auto& w = Rule::weights();
    for (std::size_t j = 0; j < x.size(); ++j) {
      add(0.5 * (1.0 - x[j]), 0.5 * w[j]);
      add(0.5 * (1.0 + x[j]), 0.5 * w[j]);
    }
  }
  if (!(volume > 0.0)) return out;
  out.volume = volume;
  out.centroid = center + Vec<3>(mx / volume, my / volume, mz / volume);
  return out;
}

}  // namespace sphconv
