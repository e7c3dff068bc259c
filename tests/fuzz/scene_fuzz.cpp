// libFuzzer target: bytes → TOML scene → parse_scene's checks → the particle
// set with its initial values (36 i), stopping before the solver exists.
//
// A scene parse_scene refuses (SceneError) is the expected outcome for most
// inputs.  Anything else is a finding, and the target aborts so that libFuzzer
// keeps the input:
//   - any other exception (bad input must be a SceneError naming file, line
//     and key; docs/scenes.md),
//   - a sanitizer report (ASan, UBSan) anywhere on the way,
//   - an accepted scene whose particle set is not a quadrature rule of (5):
//     no particles, a non-finite or non-positive weight, a particle outside
//     the domain's bounding box, Σ w_k ≠ |Ω| beyond round-off, or a
//     non-finite initial value.  Each of these makes the run itself fail
//     later (lib/harness/run.cpp dereferences the extrema of an empty set) or report
//     numbers that are not what the scene states.
//
// The particle-count guard: scenes whose estimated particle count exceeds
// kMaxParticles (or is not finite) are skipped before any particle is made.
// They are valid scenes, only too large to build thousands of times a
// second; the estimate is done in floating point, so it cannot overflow
// where the library's integer lattice count would (h → 0, L → ∞).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string_view>

#include <toml++/toml.h>

#include "lib/harness/cell_quadrature.hpp"
#include "lib/method/domain.hpp"
#include "lib/harness/scene.hpp"
#include "lib/harness/scene_particles.hpp"
#include "reference/catalogue.hpp"

namespace {

using namespace sphconv;

constexpr double kMaxParticles = 20000.0;

[[noreturn]] void finding(const char* what, const std::string& detail = "") {
  std::fprintf(stderr, "scene_fuzz finding: %s%s%s\n", what, detail.empty() ? "" : ": ", detail.c_str());
  std::abort();
}

// The number of particles the scene asks for, in floating point (NaN or
// ∞ if an extent is not finite).  One cell per h on each axis of the
// bounding box, at least one (make_lattice's max(1, round(L/h))); rings:
// about π m², m = R/h.
double estimated_particles(const Scene& s) {
  const double h = s.discretization.h;
  if (s.discretization.particles == "rings") {
    const double m = std::max(1.0, s.domain.radius / h);
    return 3.2 * m * m;
  }
  double cells = 1.0;
  for (int a = 0; a < s.dimension; ++a) {
    double extent;
    if (s.domain.shape == "disc") {
      extent = 2.0 * s.domain.radius;
    } else if (s.domain.shape == "polygon") {
      double lo = s.domain.vertices[0][a], hi = lo;
      for (const auto& v : s.domain.vertices) lo = std::min(lo, v[a]), hi = std::max(hi, v[a]);
      extent = hi - lo;
    } else {
      extent = s.domain.hi[a] - s.domain.lo[a];
    }
    cells *= std::max(1.0, extent / h + 1.0);
  }
  return cells;
}

template <int dim>
std::unique_ptr<Domain<dim>> domain_of(const Scene& s) {
  if (s.domain.shape == "disc") return std::make_unique<DiscDomain<dim>>(scene_disc_center<dim>(s), s.domain.radius);
  if constexpr (dim == 2)
    if (s.domain.shape == "polygon") return std::make_unique<PolygonDomain<dim>>(s.domain.vertices);
  return std::make_unique<BoxDomain<dim>>(scene_box<dim>(s));
}

template <int dim>
void build(const Scene& s) {
  Vec<dim> spacing;
  ParticleSet<dim> p = make_scene_particles<dim>(s, &spacing);
  const std::size_t n = p.size();
  if (n == 0) finding("an accepted scene has no particles", s.domain.shape);
  if (p.w.size() != n || p.u.size() != n || p.id.size() != n || p.cell_lo.size() != n || p.cell_hi.size() != n)
    finding("particle arrays of different lengths");
  const PeriodicBox<dim> box = scene_box<dim>(s);
  double total = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!(std::isfinite(p.w[k]) && p.w[k] > 0.0)) finding("a weight that is not finite and > 0", std::to_string(p.w[k]));
    for (int a = 0; a < dim; ++a) {
      // Jittered particles stay in their cells; the rest are cell centres or centroids.
      const double slack = 1e-12 * (box.hi[a] - box.lo[a]);
      if (!(p.x[k][a] >= box.lo[a] - slack && p.x[k][a] <= box.hi[a] + slack))
        finding("a particle outside the domain's bounding box", std::to_string(p.x[k][a]));
    }
    total += p.w[k];
  }
  // (5) with g = 1: the weights sum to |Ω| to round-off (particles.hpp; the
  // clipped and disc lattices drop cells of area < 1e-14 h², at most a few
  // 1e-14 of |Ω| together).  1e-9 is far above the n ε of summation for
  // n ≤ kMaxParticles and far below a lost cell (≥ 1/n of |Ω|).
  const double volume = domain_of<dim>(s)->volume();
  if (!(std::abs(total - volume) <= 1e-9 * volume))
    finding("sum of weights is not |Omega|", std::to_string(total) + " against " + std::to_string(volume));

  if (s.initial.kind == "exact") {
    set_cell_averages(p, *reference::make_exact<dim>(*s.exact, problem_of(s)), 0.0);
  } else {
    set_cell_averages(p, *reference::make_initial<dim>(s.initial));
  }
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(p.u[k])) finding("a non-finite initial value", std::to_string(p.u[k]));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Scene scene;
  try {
    toml::table table = toml::parse(text, std::string_view("fuzz.toml"));
    scene = parse_scene(std::move(table), "fuzz.toml");
  } catch (const toml::parse_error&) {
    return 0;  // not TOML (read_scene_table turns this into a SceneError)
  } catch (const SceneError&) {
    return 0;  // refused with a message: the expected outcome
  } catch (const std::exception& e) {
    finding("parse_scene threw something other than a SceneError", e.what());
  }
  const double estimate = estimated_particles(scene);
  if (!(estimate <= kMaxParticles)) return -1;  // too large to fuzz (not added to the corpus)
  try {
    switch (scene.dimension) {
      case 1: build<1>(scene); break;
      case 2: build<2>(scene); break;
      default: build<3>(scene); break;
    }
  } catch (const SceneError&) {
    return 0;
  } catch (const std::exception& e) {
    finding("building the particle set of an accepted scene threw", e.what());
  }
  return 0;
}
