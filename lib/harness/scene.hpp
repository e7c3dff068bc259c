// A scene: what one run models, read from a TOML file (docs/scenes.md),
// with every key checked.  A bad scene is a SceneError whose message
// names the file, the line (for a missing key, its section), the key and what
// was expected; nothing is run or written.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "lib/method/smoothing.hpp"  // unit_ball_volume
#include "reference/catalogue.hpp"

namespace sphconv {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ε ≥ kMinEpsOverH h ([discretization] eps or n_sph; docs/scenes.md).
inline constexpr double kMinEpsOverH = 1.5;

struct Scene {
  std::string file;  // where it was read from ("<embedded>" for built-in ones)
  int dimension = 1;
  double t_end = 0.0;

  struct Domain {
    std::string shape;                 // interval | box | disc | polygon
    std::vector<double> lo, hi;        // interval, box
    std::vector<double> center;        // disc
    double radius = 0.0;               // disc
    std::vector<std::vector<double>> vertices;  // polygon
    bool periodic = false;
  } domain;

  struct Model {
    reference::Spec flux;              // f and its parameters (flux, flux_parameters)
    std::vector<double> velocity;      // constant V of F = V f(u)
    reference::Spec velocity_field;    // a space-dependent V(x, t), kind "" if constant
    reference::Spec advection;         // a(x, t), kind "none" if none
    reference::Spec source;            // S(u, x, t), kind "none" if none
    // [[model.terms]]: F = Σ_j V_j f_j(u) with two or more terms (flux,
    // velocity and velocity_field above are then term 0's).  A single
    // [[model.terms]] entry is read into flux, velocity and velocity_field
    // and leaves this empty: one term is today's F = V f(u).
    struct Term {
      reference::Spec flux;            // f_j and its parameters ("coefficients")
      std::vector<double> velocity;    // constant V_j
      reference::Spec velocity_field;  // V_j(x, t), kind "" if constant
    };
    std::vector<Term> terms;
  } model;

  reference::Spec initial;

  // [scheme]: the SPH scheme, or the finite-volume baseline on the lattice's
  // cells (lib/method/finite_volume.hpp) of order 1 (upwind, forward Euler) or 2
  // (MUSCL with a limiter, SSP-RK2).
  std::string scheme_method = "sph";  // sph | fv
  int scheme_order = 1;               // fv: 1 | 2
  std::string scheme_limiter;         // fv order 2: minmod | mc (empty otherwise)

  struct Boundary {
    std::string method = "none";       // none | forces | ghost
    reference::Spec data;              // kind "problem" by default
    // Ghost images at polygon corners of angle π/m: the dihedral group
    // (default) or, as a comparison variant, the edge mirrors only.
    std::string corners = "dihedral";  // dihedral | edge-mirrors
  } boundary;

  struct Discretization {
    double h = 0.0;
    double eps = 0.0;                  // support radius, from eps or n_sph
    std::optional<double> n_sph;       // if given: ε = h (n_sph / ω_d)^{1/d}
    double kappa_prime = 0.0;
    double cfl = 0.5;
    double tau = 0.0;                  // fixed time step if > 0
    std::string kernel = "wendland-c2";
    std::string numerical_flux = "godunov";
    std::string particles = "lattice"; // lattice | jittered
    double jitter = 0.5;
    std::uint64_t seed = 1;
    std::string pairs = "auto";        // auto | stored | on-the-fly | lattice (lib/method/pair_storage.hpp)
    // fixed | symmetric | gather | scatter (lib/method/smoothing.hpp); with a
    // variable one, eps is the nominal h (n_sph/ω_d)^{1/d} and ε_k ∈ [ε_0/b, b ε_0].
    std::string smoothing = "fixed";
    std::string smoothing_rule = "neighbours";  // neighbours | weights
    double smoothing_bound = 2.0;
  } discretization;

  std::optional<reference::Spec> exact;

  struct Errors {
    double loc_distance = 0.0;
    std::vector<double> p{1.0, 2.0};
  } errors;

  // What a run may cost, checked before it starts against the estimate of
  // lib/harness/work_estimate.hpp ([limits] keys, or --max-work / --max-steps).
  struct Limits {
    double max_work = 3e10;   // estimated evaluations (pair fluxes, quadrature points × their cost)
    double max_steps = 1e6;   // time steps (also enforced while running)
    double max_pairs = 5e7;   // stored particle pairs (memory: ~100 bytes each)
    double max_pair_memory = 2e9;  // bytes of stored pairs; beyond, pairs = "auto" computes them on the fly
    double max_particles = 2e7;    // particles (memory: a few hundred bytes each, pairs on the fly or not)
  } limits;

  toml::table resolved;  // the scene as run (after --set), for provenance
};

// Reads and checks a scene file; `overrides` are --set key=value strings
// (e.g. "discretization.h=0.005"), applied before any check.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// The TOML table of a scene or study file with the overrides applied; a
// file that cannot be read or parsed is a SceneError naming file and line.
toml::table read_scene_table(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from a table already in memory (embedded scenes, sweep points).
Scene parse_scene(toml::table table, const std::string& name);

// Applies one --set key=value to a table; the value is read as TOML (a
// number, a boolean, an array, a quoted string) or else taken as a string.
void apply_override(toml::table& table, const std::string& assignment, const std::string& name);

// A TOML number as a double, if it is one exactly: a finite float, or an
// integer of magnitude at most 2^53.  Otherwise nothing, and `why` says what
// was expected ("a finite number", "an integer of magnitude at most 2^53").
std::optional<double> exact_finite_number(const toml::node& node, std::string* why = nullptr);

// The line of a node for messages: its line in the file, or "--set" for a
// value given on the command line.
std::string line_of(const toml::node* node);

// "FILE:LINE: [section] key: expected ..." for a key of a scene already read
// (checks made after parsing, e.g. while building the particle set); the line
// is the key's, or its section's if the key was not given.  An empty section
// is the top level.
std::string scene_key_error(const Scene& scene, const std::string& section, const std::string& key,
                            const std::string& expected);

// The scheme as one word, for summary.json and the sweep tables: "sph",
// "fv1", "fv2-minmod" or "fv2-mc".
std::string scheme_label(const Scene& scene);

// Why the scene's pairs cannot be one lattice stencil ([discretization]
// pairs = "lattice", lib/method/lattice_stencil.hpp), or "" if they can: the
// SPH scheme on a lattice of a periodic box, fixed ε, no boundary model, no
// advection, one flux term with a constant V.
std::string lattice_pairs_refusal(const Scene& scene);

// What reference/ needs to know of the scene's problem.
reference::Problem problem_of(const Scene& scene);


}  // namespace sphconv
