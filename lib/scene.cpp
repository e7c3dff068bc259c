#include "lib/scene.hpp"

#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

#include "lib/domain.hpp"
#include "lib/kernel.hpp"
#include "lib/model_fields.hpp"
#include "lib/numerical_flux.hpp"
#include "lib/scalar_flux.hpp"

namespace sphconv {

namespace {

std::string line_of(const toml::node* n) {
  if (!n) return "";
  const auto& src = n->source();
  return src.begin.line > 0 ? std::to_string(src.begin.line) : "--set";
}

// One table of the scene: typed reads that remember which keys were read, so
// that finish() can reject the rest, and messages that say where.
class Section {
 public:
  Section(const toml::table* table, std::string name, std::string file, const toml::node* anchor)
      : table_(table), name_(std::move(name)), file_(std::move(file)), anchor_(anchor) {}

  bool exists() const { return table_ != nullptr; }
  bool has(const std::string& key) const { return table_ && table_->get(key); }

  [[noreturn]] void fail(const std::string& key, const std::string& expected, const std::string& got = "") const {
    const toml::node* n = table_ ? table_->get(key) : nullptr;
    std::ostringstream m;
    m << file_ << ":";
    if (n) m << line_of(n) << ": ";
    else m << (anchor_ ? line_of(anchor_) + ": " : " ");
    m << "[" << name_ << "] " << key << ": ";
    if (!n) m << "missing; expected ";
    else m << "expected ";
    m << expected;
    if (!got.empty()) m << ", got " << got;
    throw SceneError(m.str());
  }

  const toml::node* node(const std::string& key) {
    used_.insert(key);
    return table_ ? table_->get(key) : nullptr;
  }

  double number(const std::string& key, const std::string& expected) {
    const toml::node* n = node(key);
    if (!n) fail(key, expected);
    return as_number(key, *n, expected);
  }
  double number(const std::string& key, double fallback, const std::string& expected) {
    const toml::node* n = node(key);
    return n ? as_number(key, *n, expected) : fallback;
  }
  std::string string(const std::string& key, const std::string& expected) {
    const toml::node* n = node(key);
    if (!n) fail(key, expected);
    return as_string(key, *n, expected);
  }
  std::string string(const std::string& key, const std::string& fallback, const std::string& expected) {
    const toml::node* n = node(key);
    return n ? as_string(key, *n, expected) : fallback;
  }
  bool boolean(const std::string& key, bool fallback) {
    const toml::node* n = node(key);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(key, "true or false", describe(*n));
    return n->as_boolean()->get();
  }
  std::vector<double> vector(const std::string& key, std::size_t size, const std::string& expected) {
    const toml::node* n = node(key);
    if (!n) fail(key, expected);
    return as_vector(key, *n, size, expected);
  }
  std::vector<double> vector(const std::string& key, std::size_t size, const std::vector<double>& fallback,
                             const std::string& expected) {
    const toml::node* n = node(key);
    return n ? as_vector(key, *n, size, expected) : fallback;
  }

  // Every key not yet read, as reference/ parameters (numbers, vectors of
  // numbers, strings).
  reference::Params remaining_as_params() {
    reference::Params p;
    if (!table_) return p;
    for (const auto& [k, v] : *table_) {
      const std::string key(k.str());
      if (used_.count(key)) continue;
      used_.insert(key);
      if (v.is_number()) p[key] = v.value<double>().value();
      else if (v.is_string()) p[key] = std::string(v.as_string()->get());
      else if (v.is_array()) p[key] = as_vector(key, v, 0, "a number, an array of numbers or a string");
      else fail(key, "a number, an array of numbers or a string", describe(v));
    }
    return p;
  }

  // Keys that no reader asked for are errors: a misspelt key never silently
  // falls back to a default.
  void finish() const {
    if (!table_) return;
    for (const auto& [k, v] : *table_) {
      const std::string key(k.str());
      if (!used_.count(key)) {
        std::ostringstream m;
        m << file_ << ":" << line_of(&v) << ": [" << name_ << "] " << key << ": unknown key";
        if (!used_.empty()) {
          m << " (this section takes:";
          for (const auto& u : used_) m << " " << u;
          m << ")";
        }
        throw SceneError(m.str());
      }
    }
  }

  const std::string& name() const { return name_; }
  const toml::table* table() const { return table_; }

 private:
  static std::string describe(const toml::node& n) {
    std::ostringstream s;
    n.visit([&](const auto& v) {
      if constexpr (toml::is_string<decltype(v)>) s << '"' << v.get() << '"';
      else s << v;
    });
    return s.str();
  }
  double as_number(const std::string& key, const toml::node& n, const std::string& expected) const {
    if (!n.is_number()) fail(key, expected, describe(n));
    return n.value<double>().value();
  }
  std::string as_string(const std::string& key, const toml::node& n, const std::string& expected) const {
    if (!n.is_string()) fail(key, expected, describe(n));
    return std::string(n.as_string()->get());
  }
  std::vector<double> as_vector(const std::string& key, const toml::node& n, std::size_t size,
                                const std::string& expected) const {
    std::vector<double> v;
    if (n.is_number() && size == 1) return {n.value<double>().value()};
    if (!n.is_array()) fail(key, expected, describe(n));
    for (const auto& e : *n.as_array()) {
      if (e.is_number()) v.push_back(e.value<double>().value());
      else if (e.is_array())  // polygon vertices: flattened
        for (const auto& f : *e.as_array()) {
          if (!f.is_number()) fail(key, expected, describe(n));
          v.push_back(f.value<double>().value());
        }
      else fail(key, expected, describe(n));
    }
    if (size && v.size() != size) fail(key, expected, describe(n));
    return v;
  }

  const toml::table* table_;
  std::string name_, file_;
  const toml::node* anchor_;
  std::set<std::string> used_;
};

Section section(const toml::table& root, const std::string& name, const std::string& file) {
  const toml::node* n = root.get(name);
  if (n && !n->is_table()) throw SceneError(file + ":" + line_of(n) + ": " + name + ": expected a table [" + name + "]");
  return Section(n ? n->as_table() : nullptr, name, file, n);
}

// A name-plus-parameters pair: key = "kind" and key_parameters = { ... }.
reference::Spec named_with_parameters(Section& s, const std::string& key, const std::string& fallback,
                                      const std::string& expected, const std::string& file) {
  reference::Spec spec;
  spec.kind = s.string(key, fallback, expected);
  if (const toml::node* p = s.node(key + "_parameters")) {
    if (!p->is_table()) s.fail(key + "_parameters", "a table { name = value, ... }");
    Section ps(p->as_table(), s.name() + "." + key + "_parameters", file, p);
    spec.params = ps.remaining_as_params();
  }
  return spec;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " | ") + x;
  return s;
}

// reference/ validates its own parameters; its complaint is placed on the
// scene's line for that key.
template <class F>
void with_reference_checks(Section& s, F&& build) {
  try {
    build();
  } catch (const reference::ParameterError& e) {
    s.fail(e.key(), e.expected());
  }
}

template <int dim>
void check_specs(const Scene& scene, Section& model, Section& initial, Section& exact) {
  with_reference_checks(model, [&] { make_model_fields<dim>(scene); });
  // kind = "exact": u0 is the exact solution at t = 0 (for exact solutions
  // that do not take their data from [initial], e.g. manufactured ones).
  if (scene.initial.kind == "exact") {
    if (!scene.exact) initial.fail("kind", "an [exact] table for initial data \"exact\"");
    if (!scene.initial.params.empty()) initial.fail(scene.initial.params.begin()->first, "no parameters for kind \"exact\"");
  } else {
    with_reference_checks(initial, [&] { reference::make_initial<dim>(scene.initial); });
  }
  if (scene.exact)
    with_reference_checks(exact, [&] { reference::make_exact<dim>(*scene.exact, problem_of(scene)); });
}

}  // namespace

reference::Problem problem_of(const Scene& scene) {
  reference::Problem problem;
  problem.flux = scene.model.flux;
  problem.velocity = scene.model.velocity;
  problem.velocity_field = scene.model.velocity_field;
  problem.advection = scene.model.advection;
  problem.source = scene.model.source;
  problem.initial = scene.initial;
  problem.boundary = scene.boundary.data;
  problem.periodic = scene.domain.periodic;
  problem.domain.kind = scene.domain.shape;
  auto& p = problem.domain.params;
  if (!scene.domain.lo.empty()) p["lo"] = scene.domain.lo;
  if (!scene.domain.hi.empty()) p["hi"] = scene.domain.hi;
  if (!scene.domain.center.empty()) p["center"] = scene.domain.center;
  if (scene.domain.radius > 0.0) p["radius"] = scene.domain.radius;
  if (!scene.domain.vertices.empty()) {
    std::vector<double> flat;
    for (const auto& v : scene.domain.vertices) flat.insert(flat.end(), v.begin(), v.end());
    p["vertices"] = flat;
  }
  return problem;
}

double unit_ball_volume(int dim) {
  constexpr double pi = std::numbers::pi;
  return dim == 1 ? 2.0 : dim == 2 ? pi : 4.0 * pi / 3.0;
}

void apply_override(toml::table& table, const std::string& assignment, const std::string& name) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError(name + ": --set " + assignment + ": expected key=value, e.g. discretization.h=0.005");
  const std::string path = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  for (std::size_t a = 0, b; a <= path.size(); a = b + 1) {
    b = path.find('.', a);
    if (b == std::string::npos) b = path.size();
    parts.push_back(path.substr(a, b - a));
    if (parts.back().empty()) throw SceneError(name + ": --set " + assignment + ": empty key component");
  }
  toml::table* t = &table;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* n = t->get(parts[i]);
    if (!n) {
      t->insert(parts[i], toml::table{});
      n = t->get(parts[i]);
    }
    if (!n->is_table()) throw SceneError(name + ": --set " + assignment + ": " + parts[i] + " is not a section");
    t = n->as_table();
  }
  // The value as TOML if it parses as one, else as a bare string.
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + text);
    t->insert_or_assign(parts.back(), *parsed.get("v"));
  } catch (const toml::parse_error&) {
    t->insert_or_assign(parts.back(), text);
  }
}

toml::table read_scene_table(const std::string& path, const std::vector<std::string>& overrides) {
  toml::table table;
  try {
    table = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << path << ":" << e.source().begin.line << ": not valid TOML: " << e.description();
    throw SceneError(m.str());
  } catch (const std::exception& e) {
    throw SceneError(path + ": cannot read: " + e.what());
  }
  for (const auto& o : overrides) apply_override(table, o, path);
  return table;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_scene(read_scene_table(path, overrides), path);
}

Scene parse_scene(toml::table table, const std::string& file) {
  Scene s;
  s.file = file;
  Section top(&table, "top level", file, nullptr);
  const double d = top.number("dimension", "1, 2 or 3");
  if (!(d == 1 || d == 2 || d == 3)) top.fail("dimension", "1, 2 or 3", std::to_string(d));
  s.dimension = static_cast<int>(d);
  const std::size_t D = static_cast<std::size_t>(s.dimension);
  s.t_end = top.number("t_end", "a number > 0");
  if (!(s.t_end > 0.0)) top.fail("t_end", "a number > 0", std::to_string(s.t_end));

  Section domain = section(table, "domain", file);
  if (!domain.exists()) top.fail("domain", "a table [domain]");
  s.domain.shape = domain.string("shape", "interval | box | disc | polygon");
  const std::string dims = std::to_string(D) + " numbers";
  if (s.domain.shape == "interval" || s.domain.shape == "box") {
    if (s.domain.shape == "interval" && D != 1) domain.fail("shape", "box for dimension " + std::to_string(D), "\"interval\"");
    if (s.domain.shape == "box" && D == 1) domain.fail("shape", "interval for dimension 1", "\"box\"");
    s.domain.lo = domain.vector("lo", D, "an array of " + dims);
    s.domain.hi = domain.vector("hi", D, "an array of " + dims);
    for (std::size_t i = 0; i < D; ++i)
      if (!(s.domain.hi[i] > s.domain.lo[i])) domain.fail("hi", "hi > lo on every axis");
    s.domain.periodic = domain.boolean("periodic", false);
  } else if (s.domain.shape == "disc") {
    if (D != 2) domain.fail("shape", "interval | box for dimension " + std::to_string(D) + " (a disc is 2D)", "\"disc\"");
    s.domain.center = domain.vector("center", 2, "an array of 2 numbers");
    s.domain.radius = domain.number("radius", "a number > 0");
    if (!(s.domain.radius > 0.0)) domain.fail("radius", "a number > 0");
  } else if (s.domain.shape == "polygon") {
    if (D != 2) domain.fail("shape", "interval | box for dimension " + std::to_string(D) + " (a polygon is 2D)", "\"polygon\"");
    const auto flat = domain.vector("vertices", 0, "an array of [x, y] pairs, convex, counter-clockwise");
    if (flat.size() < 6 || flat.size() % 2) domain.fail("vertices", "at least 3 [x, y] pairs");
    for (std::size_t i = 0; i < flat.size(); i += 2) s.domain.vertices.push_back({flat[i], flat[i + 1]});
  } else {
    domain.fail("shape", "interval | box | disc | polygon", '"' + s.domain.shape + '"');
  }

  Section model = section(table, "model", file);
  if (!model.exists()) top.fail("model", "a table [model]");
  s.model.flux = named_with_parameters(model, "flux", "", join(flux_names()), file);
  if (s.model.flux.kind.empty()) model.fail("flux", join(flux_names()));
  try {
    flux_from_name(s.model.flux.kind);
  } catch (const std::invalid_argument&) {
    model.fail("flux", join(flux_names()), '"' + s.model.flux.kind + '"');
  }
  for (const auto& [k, v] : s.model.flux.params)
    if (!(s.model.flux.kind == "buckley-leverett" && k == "a"))
      model.fail("flux_parameters", s.model.flux.kind == "buckley-leverett" ? "{ a = number > 0 }" : "no parameters for flux " + s.model.flux.kind);
  s.model.velocity = model.vector("velocity", D, std::vector<double>(D, 1.0), "an array of " + dims);
  s.model.velocity_field = named_with_parameters(model, "velocity_field", "", "sine | rotation", file);
  s.model.advection = named_with_parameters(model, "advection", "none", "none | sine | rotation", file);
  s.model.source = named_with_parameters(model, "source", "none", "none | linear | manufactured", file);
  for (const auto* f : {&s.model.velocity_field, &s.model.advection})
    if (!(f->kind.empty() || f->kind == "none" || f->kind == "sine" || (f->kind == "rotation" && D >= 2)))
      model.fail(f == &s.model.advection ? "advection" : "velocity_field", D >= 2 ? "none | sine | rotation" : "none | sine",
                 '"' + f->kind + '"');
  if (!(s.model.source.kind == "none" || s.model.source.kind == "linear" || s.model.source.kind == "manufactured"))
    model.fail("source", "none | linear | manufactured", '"' + s.model.source.kind + '"');

  Section initial = section(table, "initial", file);
  if (!initial.exists()) top.fail("initial", "a table [initial]");
  s.initial.kind = initial.string("kind", "an initial-data kind from `sphconv list`");
  s.initial.params = initial.remaining_as_params();

  Section scheme = section(table, "scheme", file);
  s.scheme_method = scheme.string("method", "sph", "sph");
  if (s.scheme_method != "sph")
    scheme.fail("method", "sph (the finite-volume baseline is not implemented yet)", '"' + s.scheme_method + '"');

  Section boundary = section(table, "boundary", file);
  s.boundary.method = boundary.string("method", "none", "none | forces | ghost");
  if (s.boundary.method != "none" && s.boundary.method != "forces" && s.boundary.method != "ghost")
    boundary.fail("method", "none | forces | ghost", '"' + s.boundary.method + '"');
  if (s.boundary.method != "none" && s.domain.periodic)
    boundary.fail("method", "none for a periodic domain (it has no boundary)", '"' + s.boundary.method + '"');
  s.boundary.corners = boundary.string("corners", "dihedral", "dihedral | edge-mirrors");
  if (s.boundary.corners != "dihedral" && s.boundary.corners != "edge-mirrors")
    boundary.fail("corners", "dihedral | edge-mirrors", '"' + s.boundary.corners + '"');
  if (boundary.has("corners") && (s.domain.shape != "polygon" || s.boundary.method != "ghost"))
    boundary.fail("corners", "no corners key (it selects the ghost images at polygon corners: shape = \"polygon\", method = \"ghost\")",
                  '"' + s.boundary.corners + '"');
  s.boundary.data.kind = boundary.string("data", "problem", "problem | exact-trace | constant | ends");
  {
    const auto& kind = s.boundary.data.kind;
    if (kind != "problem" && kind != "exact-trace" && kind != "constant" && kind != "ends")
      boundary.fail("data", "problem | exact-trace | constant | ends", '"' + kind + '"');
    auto& params = s.boundary.data.params;
    if (kind == "constant") params["value"] = boundary.number("value", "a number (the datum b)");
    if (kind == "ends") {
      if (D != 1) boundary.fail("data", "problem | exact-trace | constant (ends is 1D)", "\"ends\"");
      params["b_left"] = boundary.number("b_left", "a number (the datum at lo)");
      params["b_right"] = boundary.number("b_right", "a number (the datum at hi)");
    }
    if (s.boundary.method != "none" && (kind == "problem" || kind == "exact-trace") && !table.get("exact"))
      boundary.fail("data", "constant | ends, or an [exact] kind whose boundary values serve as data",
                    '"' + kind + '"');
  }

  Section disc = section(table, "discretization", file);
  if (!disc.exists()) top.fail("discretization", "a table [discretization]");
  auto& z = s.discretization;
  z.h = disc.number("h", "a number > 0 (the particle spacing)");
  if (!(z.h > 0.0)) disc.fail("h", "a number > 0", std::to_string(z.h));
  if (disc.has("eps") && disc.has("n_sph")) disc.fail("n_sph", "either eps or n_sph, not both");
  if (disc.has("n_sph")) {
    z.n_sph = disc.number("n_sph", "a number > 0");
    if (!(*z.n_sph > 0.0)) disc.fail("n_sph", "a number > 0");
    // ε such that the ball of radius ε holds n_sph lattice cells: ω_d ε^d = n_sph h^d.
    z.eps = z.h * std::pow(*z.n_sph / unit_ball_volume(s.dimension), 1.0 / s.dimension);
  } else {
    z.eps = disc.number("eps", "a number >= h (the support radius)");
  }
  if (!(z.eps >= z.h)) disc.fail(disc.has("eps") ? "eps" : "n_sph", "eps >= h (at least one neighbour in the support)", std::to_string(z.eps));
  z.kappa_prime = disc.number("kappa_prime", 0.0, "a number >= 0");
  if (!(z.kappa_prime >= 0.0)) disc.fail("kappa_prime", "a number >= 0");
  if (disc.has("tau") && disc.has("cfl")) disc.fail("tau", "either cfl or tau, not both");
  z.tau = disc.number("tau", 0.0, "a number > 0");
  if (disc.has("tau") && !(z.tau > 0.0)) disc.fail("tau", "a number > 0", std::to_string(z.tau));
  z.cfl = disc.number("cfl", 0.5, "a number in (0, 1] (1: the largest step of (57))");
  if (!(z.cfl > 0.0)) disc.fail("cfl", "a number > 0", std::to_string(z.cfl));
  z.kernel = disc.string("kernel", "wendland-c2", join(kernel_names()));
  try {
    kernel_from_name(z.kernel);
  } catch (const std::invalid_argument&) {
    disc.fail("kernel", join(kernel_names()), '"' + z.kernel + '"');
  }
  z.numerical_flux = disc.string("numerical_flux", "godunov", join(numerical_flux_names()));
  try {
    numerical_flux_from_name(z.numerical_flux);
  } catch (const std::invalid_argument&) {
    disc.fail("numerical_flux", join(numerical_flux_names()), '"' + z.numerical_flux + '"');
  }
  z.particles = disc.string("particles", s.domain.shape == "disc" ? "rings" : "lattice", "lattice | jittered | rings");
  if (z.particles != "lattice" && z.particles != "jittered" && z.particles != "rings")
    disc.fail("particles", "lattice | jittered | rings", '"' + z.particles + '"');
  z.jitter = disc.number("jitter", 0.5, "a number in [0, 1]");
  if (!(z.jitter >= 0.0 && z.jitter <= 1.0)) disc.fail("jitter", "a number in [0, 1]");
  const double seed = disc.number("seed", 1.0, "an integer >= 0");
  if (!(seed >= 0.0 && seed == std::floor(seed))) disc.fail("seed", "an integer >= 0");
  z.seed = static_cast<std::uint64_t>(seed);

  Section exact = section(table, "exact", file);
  if (exact.exists()) {
    reference::Spec e;
    e.kind = exact.string("kind", "an exact-solution kind from `sphconv list`");
    e.params = exact.remaining_as_params();
    s.exact = e;
  }

  Section errors = section(table, "errors", file);
  s.errors.loc_distance = errors.number("loc_distance", 0.0, "a number >= 0");
  if (!(s.errors.loc_distance >= 0.0)) errors.fail("loc_distance", "a number >= 0");
  s.errors.p = errors.vector("p", 0, {1.0, 2.0}, "an array of numbers >= 1");
  for (double p : s.errors.p)
    if (!(p >= 1.0)) errors.fail("p", "numbers >= 1");

  if (s.domain.shape == "polygon") {
    try {
      PolygonDomain<2>{s.domain.vertices};
    } catch (const std::invalid_argument& e) {
      domain.fail("vertices", "a convex polygon, vertices counter-clockwise", e.what());
    }
    if (z.particles != "lattice")
      disc.fail("particles", "lattice on a polygon (cells clipped to it)", '"' + z.particles + '"');
  }
  if (s.domain.shape == "disc" && z.particles == "jittered")
    disc.fail("particles", "rings | lattice on a disc (lattice cells clipped to the disc)", "\"jittered\"");
  if (s.domain.shape != "disc" && z.particles == "rings")
    disc.fail("particles", "lattice | jittered (rings are for discs)", "\"rings\"");

  // Unknown keys anywhere are errors.
  for (const auto& [k, v] : table) {
    const std::string key(k.str());
    static const std::set<std::string> sections{"domain", "model", "initial", "scheme", "boundary",
                                                "discretization", "exact", "errors", "sweep"};
    if (v.is_table() && !sections.count(key)) {
      throw SceneError(file + ":" + line_of(&v) + ": [" + key + "]: unknown section");
    }
  }
  top.node("domain"), top.node("model"), top.node("initial"), top.node("scheme"), top.node("boundary"),
      top.node("discretization"), top.node("exact"), top.node("errors"), top.node("sweep");
  for (Section* sec : {&top, &domain, &model, &initial, &scheme, &boundary, &disc, &exact, &errors}) sec->finish();

  switch (s.dimension) {
    case 1: check_specs<1>(s, model, initial, exact); break;
    case 2: check_specs<2>(s, model, initial, exact); break;
    default: check_specs<3>(s, model, initial, exact); break;
  }
  s.resolved = std::move(table);
  return s;
}

}  // namespace sphconv
