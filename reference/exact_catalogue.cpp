// The catalogue of exact solutions printed by `sphconv list`.  Every kind
// reads the scene's problem (flux, velocity, initial data, domain) as stated
// in its doc; the parameters listed are those of the [exact] table itself.
#include "reference/catalogue.hpp"

namespace sphconv::reference {

std::vector<CatalogueEntry> exact_catalogue() {
  return {
      {"linear-advection",
       {1, 2, 3},
       "u(x, t) = u0(x − V t) for flux \"linear\" (F = V u, V = [model] velocity, "
       "default all ones); wrapped into [domain] lo..hi when periodic; any [initial] kind",
       {}},
      {"riemann",
       {1, 2, 3},
       "[initial] kind riemann evolved exactly for any flux (Osher's envelope: shocks, "
       "fans, composite waves); a plane wave along 'normal' with flux (normal·V) f in "
       "2D/3D; posed on all of R^d (use boundary data \"exact-trace\")",
       {}},
      {"lax-oleinik",
       {1, 2, 3},
       "Lax–Oleinik for a flux strictly convex on the data's range (burgers; cubic for data in u > 0; a polynomial or sine/cosine with f'' > 0 there, checked exactly): "
       "[initial] sine, square, riemann, piecewise-constant or constant (1D: also gaussian, "
       "affine), periodic "
       "or on the line, before and after shocks form and interact; plane wave in 2D/3D "
       "with flux (w·V) f; on a ball only before the first shock (t_end checked)",
       {}},
      {"boundary-riemann",
       {1, 2, 3},
       "[initial] constant u0 on the [domain] interval with BLN data b_left at lo and/or "
       "b_right at hi: near each end the restriction of the boundary Riemann problem "
       "(Dubois–LeFloch); exact until waves from the two ends meet (evaluating later "
       "throws). On a box (2D/3D) the same in x_0, for velocity [v, 0, ...] (data on the "
       "x_0 faces; the other walls carry no flux). Buckley–Leverett injection: flux "
       "buckley-leverett, u0 = 0, b_left = 1",
       {{"b_left", "none", "BLN datum at lo (at least one of b_left, b_right)"},
        {"b_right", "none", "BLN datum at hi"}}},
      {"burgers-linear-profile",
       {1},
       "flux burgers, [initial] affine u0 = slope x + intercept: u = (slope x + "
       "intercept)/(1 + slope V t); with slope 1, intercept α on [0, 1] this is "
       "(x + α)/(1 + t), b(0) = α/(1 + t), outflow at x = 1",
       {}},
      {"rotation",
       {2, 3},
       "u_t + div(a u) = 0 with the scene's rotation a = omega (−(y − c_y), x − c_x) "
       "(2D) or omega n × (x − c) (3D, axis n): [model] advection = \"rotation\" with "
       "velocity zero, or velocity_field = \"rotation\" with flux linear (omega, center, "
       "3D axis read there; defaults 1, 0, [0, 0, 1]); u0 carried rigidly, "
       "u = u0(R(−omega t)(x − c) + c); [initial] gaussian, affine or a plane wave "
       "(sine, square, riemann, ...), in 2D also slotted-disc; on a ball only data "
       "smooth in each cell (gaussian, affine, constant, sine)",
       {}},
      {"sine-advection",
       {1, 2, 3},
       "u_t + div(a u) = 0 with [model] advection = \"sine\", a = A sin(2π (x_0 − lo)/L) e_0, "
       "velocity zero (F = 0), periodic in x_0: u = u0(X_0) ∂X_0/∂x with tan(π (X_0 − lo)/L) = "
       "e^{−2πAt/L} tan(π (x_0 − lo)/L), compressive at x_0 = lo + L/2 (weights × e^{−2πAt/L}); "
       "[initial] sine, sine-product, gaussian or constant",
       {}},
      {"manufactured",
       {1, 2, 3},
       "u_ex = base + amplitude sin(2π(x_0 − speed t)) Π_{i>=1} cos(π x_i) for F = V(x) "
       "f(u) with V the [model] velocity_field (sine: A sin(2π(x_0 − lo_0)/L_0) e_0; "
       "rotation) or the constant [model] velocity; advection none; "
       "S(u, x, t) = R(x, t) + lambda (u_ex − u) with R the residual of u_ex "
       "(reference/manufactured.hpp: make_manufactured_source), b = u_ex",
       {{"base", "0.5", ""},
        {"amplitude", "0.25", ""},
        {"speed", "1", ""},
        {"lambda", "0", ">= 0: the u-dependence of the source"}}},
      {"diagonal",
       {2},
       "F = (f(u), f(u)) (velocity [1, 1], any flux): on each line x − y = c the 1D problem "
       "u_t + f(u)_s = 0 in s = (x + y)/2; [initial] quadrants: the two Riemann solutions "
       "of each line until their waves meet, and past that for burgers the closed forms "
       "of the interaction (other fluxes throw there); posed on all of R² (on a box use "
       "boundary data \"exact-trace\")",
       {}},
      {"diagonal-lax-oleinik",
       {2},
       "F = (f(u), f(u)) (velocity [1, 1], or two terms of one flux with velocities [1, 0] and [0, 1]) for a flux "
       "strictly convex on the data's range and ANY [initial] data: on each line x − y = c Lax–Oleinik for "
       "u_t + f(u)_s = 0 in s = (x + y)/2, before and after shocks form and interact; cells integrated in (s, c); "
       "a periodic square box (the data wrapped into it), or a box with boundary data \"exact-trace\" "
       "(the whole-plane solution)",
       {}},
      {"radial-linear",
       {1, 2, 3},
       "F = V f(u) with velocity_field \"radial-linear\" V = s (x − c). Flux linear: u = e^{−s d t} u0(c + (x − c) e^{−s t}) "
       "for any [initial] data; s > 0 (outflow at every wall of a domain star-shaped about c): the datum is lost; "
       "s < 0 (inflow, an interval or a disc with c inside, b constant): where the foot has left the domain "
       "u = b (R/|x − c|)^d, R the distance from c to the wall along x − c (the datum is attained). Flux burgers, "
       "[initial] constant u0 with s u0 > 0: u = u0/(1 + s d u0 t/2), outflow everywhere, b lost while "
       "sgn(u0) b >= −|u(t)| (checked up to t_end)",
       {{"b", "the [boundary] value", "the inflow datum b (constant); needed for s < 0 unless [boundary] data = \"constant\""}}},
      {"radial",
       {2},
       "F = V u with velocity_field \"radial\" V = s (x − c)/|x − c|, s > 0 (outflow at every wall of a domain "
       "star-shaped about c; the datum is lost): u = (ρ/r) u0(c + ρ (x − c)/r), r = |x − c|, ρ = r − s t, where ρ > 0, "
       "and 0 on the disc r < s t; smooth [initial] data (gaussian, constant, affine)",
       {}},
      {"rotating-translation",
       {2, 3},
       "the rotating frame with G linear: every term flux linear with velocity_field \"rotating\" (V_j = R(ω_j t) V_j⁰) "
       "or a constant velocity ([[model.terms]] or one term): u = u0(x − X(t)), X(t) = Σ_j ∫_0^t R(ω_j s) V_j⁰ ds, any "
       "[initial] data",
       {}},
      {"rotating-plane-wave",
       {2, 3},
       "the rotating frame for one flux f in every term (rotating or constant velocities, one ω) and plane-wave "
       "[initial] data P(w·x − shift): u = W(w·x, ∫_0^t c), c(t) = w·Σ_j V_j(t), W the one-term solution (riemann for "
       "riemann data, else lax-oleinik; linear-advection for flux linear); for a nonlinear f only while c keeps one "
       "sign (a t_end past its first sign change is refused)",
       {}},
  };
}

}  // namespace sphconv::reference
