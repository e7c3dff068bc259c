#include "lib/harness/scene.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>
#include <sstream>

#include "lib/method/domain.hpp"
#include "lib/method/kernel.hpp"
#include "lib/harness/model_fields.hpp"
#include "lib/method/numerical_flux.hpp"
#include "lib/method/scalar_flux.hpp"
#include "lib/harness/work_estimate.hpp"

namespace sphconv {

std::optional<double> exact_finite_number(const toml::node& n, std::string* why) {
  // Integers beyond 2^53 would be rounded on the way to double (toml++'s
  // value<double>() then gives nothing): refused rather than silently changed.
  constexpr std::int64_t kExact = std::int64_t{1} << 53;
  if (const auto* i = n.as_integer()) {
    const std::int64_t v = i->get();
    if (v >= -kExact && v <= kExact) return static_cast<double>(v);
    if (why) *why = "an integer of magnitude at most 2^53 = 9007199254740992 (larger ones are not exact as numbers)";
    return std::nullopt;
  }
  if (const auto* f = n.as_floating_point()) {
    if (std::isfinite(f->get())) return f->get();
    if (why) *why = "a finite number";
    return std::nullopt;
  }
  if (why) *why = "a number";
  return std::nullopt;
}

std::string line_of(const toml::node* n) {
  if (!n) return "";
  const auto& src = n->source();
  return src.begin.line > 0 ? std::to_string(src.begin.line) : "--set";
}

std::string scene_key_error(const Scene& scene, const std::string& section, const std::string& key,
                            const std::string& expected) {
  const toml::node* sec = section.empty() ? nullptr : scene.resolved.get(section);
  const toml::node* n = section.empty() ? scene.resolved.get(key)
                        : sec && sec->is_table() ? sec->as_table()->get(key) : nullptr;
  const toml::node* at = n ? n : sec;
  std::string m = scene.file + ":" + (at ? line_of(at) + ": " : " ");
  m += "[" + (section.empty() ? std::string("top level") : section) + "] " + key + ": expected " + expected;
  return m;
}

namespace {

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
  std::vector<double> pairs(const std::string& key, const std::string& expected) {
    const toml::node* n = node(key);
    if (!n) fail(key, expected);
    return as_vector(key, *n, 0, expected, true);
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
      if (v.is_number()) p[key] = as_number(key, v, "a number");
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
    std::string why;
    const auto v = exact_finite_number(n, &why);
    if (!v) fail(key, why + " (" + expected + ")", describe(n));
    return *v;
  }
  std::string as_string(const std::string& key, const toml::node& n, const std::string& expected) const {
    if (!n.is_string()) fail(key, expected, describe(n));
    return std::string(n.as_string()->get());
  }
  // An array of numbers (a bare number is not an array, also in 1D: `lo =
  // 0.0` for `lo = [0.0]` is refused, so that a value never changes meaning
  // with the dimension).  pairs: an array of [x, y] pairs (polygon
  // vertices), flattened; otherwise a nested array is refused.
  std::vector<double> as_vector(const std::string& key, const toml::node& n, std::size_t size,
                                const std::string& expected, bool pairs = false) const {
    std::vector<double> v;
    if (!n.is_array()) fail(key, expected, describe(n));
    for (const auto& e : *n.as_array()) {
      if (pairs) {
        if (!e.is_array() || e.as_array()->size() != 2) fail(key, expected, describe(n));
        for (const auto& f : *e.as_array()) v.push_back(as_number(key, f, expected));
      } else {
        if (!e.is_number()) fail(key, expected, describe(n));
        v.push_back(as_number(key, e, expected));
      }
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

// The parameters of a rotation (velocity_field or advection "rotation",
// 2D and 3D): { omega = ω (default 1), center = [D numbers] (default 0),
// axis = [3 numbers] (3D only, nonzero, normalised; default [0, 0, 1]) }.
// Checked here so that a wrong one is named with its table's line.
void check_rotation(Section& s, const reference::Spec& field, const std::string& key, std::size_t D) {
  const std::string want = "{ omega = number, center = [" + std::to_string(D) + " numbers]" +
                           (D == 3 ? ", axis = [3 numbers, nonzero]" : "") + " } for " + key + " \"rotation\"";
  const auto finite_vector = [&](const char* name, std::size_t n) {
    const auto it = field.params.find(name);
    if (it == field.params.end()) return true;
    const auto* v = std::get_if<std::vector<double>>(&it->second);
    return v && v->size() == n && std::all_of(v->begin(), v->end(), [](double x) { return std::isfinite(x); });
  };
  if (!finite_vector("center", D)) s.fail(key + "_parameters", want + " (center not " + std::to_string(D) + " finite numbers)");
  if (D == 3) {
    if (!finite_vector("axis", 3)) s.fail(key + "_parameters", want + " (axis not 3 finite numbers)");
    if (const auto a = field.params.find("axis"); a != field.params.end()) {
      const auto& v = std::get<std::vector<double>>(a->second);
      if (!(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] > 0.0)) s.fail(key + "_parameters", want + " (axis is zero)");
    }
  }
  if (const auto w = field.params.find("omega"); w != field.params.end()) {
    const auto* v = std::get_if<double>(&w->second);
    if (!v || !std::isfinite(*v)) s.fail(key + "_parameters", want + " (omega not a finite number)");
  }
  for (const auto& [name, value] : field.params)
    if (name != "omega" && name != "center" && !(name == "axis" && D == 3))
      s.fail(key + "_parameters", want + " (no key " + name + ")");
}

// A flux velocity field V(x, t) of [model] or of a [[model.terms]] entry:
// sine | rotation (as advection), or rotating, V(t) = R(ωt) V₀ (2D; in 3D
// about the z axis), with velocity_field_parameters = { omega = ω, velocity = V₀ }.
// radial, radial-linear: V = s (x − c)/|x − c| or s (x − c) (any
// dimension) with velocity_field_parameters = { center = [c], scale = s }
// (center required: a field about the wrong point would go unnoticed; s
// nonzero, default 1; s < 0 points inward).
void check_velocity_field(Section& s, const reference::Spec& field, const std::string& key, std::size_t D) {
  const auto& k = field.kind;
  const bool radial = k == "radial" || k == "radial-linear";
  if (!(k.empty() || k == "sine" || radial || ((k == "rotation" || k == "rotating") && D >= 2)))
    s.fail(key, D >= 2 ? "sine | rotation | rotating | radial | radial-linear" : "sine | radial | radial-linear",
           '"' + k + '"');
  if (k == "rotation") check_rotation(s, field, key, D);
  if (k == "rotating" && !field.params.count("omega"))
    s.fail(key + "_parameters", "{ omega = number, velocity = [V₀] } for velocity_field \"rotating\"");
  if (radial) {
    const std::string want = "{ center = [" + std::to_string(D) + " numbers], scale = nonzero number } for velocity_field \"" + k + '"';
    const auto c = field.params.find("center");
    const auto* cv = c == field.params.end() ? nullptr : std::get_if<std::vector<double>>(&c->second);
    if (!cv || cv->size() != D || !std::all_of(cv->begin(), cv->end(), [](double v) { return std::isfinite(v); }))
      s.fail(key + "_parameters", want + " (center missing or not " + std::to_string(D) + " finite numbers)");
    if (const auto sc = field.params.find("scale"); sc != field.params.end()) {
      const auto* v = std::get_if<double>(&sc->second);
      if (!v || !(*v != 0.0) || !std::isfinite(*v)) s.fail(key + "_parameters", want + " (scale must be a nonzero number)");
    }
    for (const auto& [name, value] : field.params)
      if (name != "center" && name != "scale") s.fail(key + "_parameters", want + " (no key " + name + ")");
  }
}

// [[model.terms]]: an array of tables, each { flux, its parameters, velocity
// or velocity_field }; F = Σ_j V_j f_j.  Term j's velocity defaults to the
// axis e_j (F = (f_0(u), f_1(u), ...)), so a term beyond the dimension must
// give one.  One entry is read as today's one-term [model] (flux, velocity,
// velocity_field): the same scene, the same kernel.
void read_terms(Section& model, Scene& s, const std::string& file) {
  const std::size_t D = static_cast<std::size_t>(s.dimension);
  const std::string dims = std::to_string(D) + " numbers";
  for (const char* k : {"flux", "flux_parameters", "coefficients", "velocity", "velocity_field", "velocity_field_parameters"})
    if (model.has(k))
      model.fail(k, std::string("no ") + k + " with [[model.terms]] (each term gives its own flux and velocity)");
  const toml::node* n = model.node("terms");
  const toml::array* a = n->as_array();
  if (!a || a->empty() || !a->is_array_of_tables())
    model.fail("terms", "an array of tables [[model.terms]], one per term { flux = ..., velocity = [...] }");
  std::vector<std::string> fluxes;
  for (const auto& f : flux_names())
    if (f != "buckley-leverett") fluxes.push_back(f);
  std::vector<Scene::Model::Term> terms;
  for (std::size_t j = 0; j < a->size(); ++j) {
    const toml::node& e = *a->get(j);
    Section t(e.as_table(), "[model.terms]", file, &e);
    Scene::Model::Term term;
    term.flux.kind = t.string("flux", join(fluxes));
    if (std::find(fluxes.begin(), fluxes.end(), term.flux.kind) == fluxes.end())
      t.fail("flux", join(fluxes) + (term.flux.kind == "buckley-leverett" ? " (buckley-leverett is one-term only)" : ""),
             '"' + term.flux.kind + '"');
    const std::string coefficients_expected = "an array of 1 to 9 numbers [c0, c1, ...] (f = c0 + c1 u + ... + c8 u^8)";
    if (term.flux.kind == "polynomial") {
      const auto c = t.vector("coefficients", 0, coefficients_expected);
      if (c.empty() || c.size() > 9) t.fail("coefficients", coefficients_expected, std::to_string(c.size()) + " numbers");
      term.flux.params["coefficients"] = c;
    } else if (t.has("coefficients")) {
      t.fail("coefficients", "no coefficients for flux " + term.flux.kind + " (they belong to flux = \"polynomial\")");
    }
    std::vector<double> axis(D, 0.0);
    if (j < D) axis[j] = 1.0;
    term.velocity_field = named_with_parameters(t, "velocity_field", "", "sine | rotation | rotating | radial | radial-linear", file);
    check_velocity_field(t, term.velocity_field, "velocity_field", D);
    if (t.has("velocity") && !term.velocity_field.kind.empty())
      t.fail("velocity", "either velocity (a constant V_j) or velocity_field, not both (a rotating V₀ is velocity_field_parameters.velocity)");
    if (term.velocity_field.kind == "rotating" && !term.velocity_field.params.count("velocity"))
      term.velocity_field.params["velocity"] = axis;
    if (j >= D && !t.has("velocity") && term.velocity_field.kind.empty())
      t.fail("velocity", "an array of " + dims + " (term " + std::to_string(j + 1) + " has no axis e_j to default to)");
    term.velocity = t.vector("velocity", D, axis, "an array of " + dims);
    t.finish();
    terms.push_back(std::move(term));
  }
  s.model.flux = terms[0].flux;
  s.model.velocity = terms[0].velocity;
  s.model.velocity_field = terms[0].velocity_field;
  if (terms.size() >= 2) s.model.terms = std::move(terms);
}

// Convex and counter-clockwise is checked by PolygonDomain turn by turn; a
// polygon can pass that and still be degenerate: two vertices at the same
// place (or within 1e-12 of its extent, e.g. [[0,0],[5e-324,0],[0,1]]), a
// boundary that winds round twice, or no area to hold a particle.
void check_polygon(Section& domain, const std::vector<std::vector<double>>& v) {
  const std::size_t m = v.size();
  double lo[2] = {v[0][0], v[0][1]}, hi[2] = {v[0][0], v[0][1]};
  for (const auto& p : v)
    for (int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  if (!(extent > 0.0 && std::isfinite(extent))) domain.fail("vertices", "a polygon of finite, positive extent");
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j)
      if (std::hypot(v[i][0] - v[j][0], v[i][1] - v[j][1]) <= 1e-12 * extent) {
        std::ostringstream got;
        got << "vertices " << i + 1 << " and " << j + 1 << " at (" << v[j][0] << ", " << v[j][1] << ")";
        domain.fail("vertices", "distinct vertices (each apart by more than 1e-12 of the polygon's extent)", got.str());
      }
  // Exterior angles of a convex counter-clockwise polygon sum to 2π.
  double turning = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const auto &a = v[i], &b = v[(i + 1) % m], &c = v[(i + 2) % m];
    const double ux = b[0] - a[0], uy = b[1] - a[1], wx = c[0] - b[0], wy = c[1] - b[1];
    turning += std::atan2(ux * wy - uy * wx, ux * wx + uy * wy);
  }
  if (std::abs(turning - 2.0 * std::numbers::pi) > 1e-9)
    domain.fail("vertices", "a convex polygon, vertices counter-clockwise, going round once",
                "a total turn of " + std::to_string(turning / std::numbers::pi) + "π");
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

std::string scheme_label(const Scene& s) {
  if (s.scheme_method != "fv") return s.scheme_method;
  return s.scheme_order == 1 ? "fv1" : "fv2-" + s.scheme_limiter;
}

std::string lattice_pairs_refusal(const Scene& s) {
  if (s.scheme_method != "sph") return "the SPH scheme (the finite-volume scheme has no pairs)";
  if ((s.domain.shape != "interval" && s.domain.shape != "box") || !s.domain.periodic)
    return "a periodic interval or box";
  if (s.discretization.particles != "lattice") return "particles = \"lattice\"";
  if (s.discretization.smoothing != "fixed") return "smoothing = \"fixed\"";
  if (s.boundary.method != "none") return "no boundary model";
  if (s.model.advection.kind != "none") return "particles that do not move (no advection)";
  if (!s.model.terms.empty()) return "one flux term";
  if (!s.model.velocity_field.kind.empty()) return "a constant flux velocity (no velocity_field)";
  return "";
}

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
  for (const auto& t : scene.model.terms) problem.terms.push_back({t.flux, t.velocity, t.velocity_field});
  problem.t_end = scene.t_end;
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
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw SceneError(path + ": is a directory; expected a scene file (TOML)");
  if (!std::filesystem::exists(path, ec)) throw SceneError(path + ": cannot read: no such file");
  try {
    table = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << path << ":";
    if (e.source().begin.line > 0) m << e.source().begin.line << ":";
    m << " not valid TOML: " << e.description();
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
  s.domain.shape = domain.string("shape", "interval | box | disc | ball | polygon");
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
  } else if (s.domain.shape == "ball") {
    if (D != 3) domain.fail("shape", "interval | box | disc for dimension " + std::to_string(D) + " (a ball is 3D)", "\"ball\"");
    s.domain.center = domain.vector("center", 3, "an array of 3 numbers");
    s.domain.radius = domain.number("radius", "a number > 0");
    if (!(s.domain.radius > 0.0)) domain.fail("radius", "a number > 0");
  } else if (s.domain.shape == "polygon") {
    if (D != 2) domain.fail("shape", "interval | box for dimension " + std::to_string(D) + " (a polygon is 2D)", "\"polygon\"");
    const auto flat = domain.pairs("vertices", "an array of [x, y] pairs, convex, counter-clockwise");
    if (flat.size() < 6) domain.fail("vertices", "at least 3 [x, y] pairs");
    for (std::size_t i = 0; i < flat.size(); i += 2) s.domain.vertices.push_back({flat[i], flat[i + 1]});
    check_polygon(domain, s.domain.vertices);
  } else {
    domain.fail("shape", "interval | box | disc | ball | polygon", '"' + s.domain.shape + '"');
  }

  Section model = section(table, "model", file);
  if (!model.exists()) top.fail("model", "a table [model]");
  if (model.has("terms")) {
    read_terms(model, s, file);
  } else {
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
  // f = Σ c_i u^i: the coefficients are a key of [model] (the flux's own
  // parameter, carried to reference/ as flux parameter "coefficients").
  const std::string coefficients_expected = "an array of 1 to 9 numbers [c0, c1, ...] (f = c0 + c1 u + ... + c8 u^8)";
  if (s.model.flux.kind == "polynomial") {
    const auto c = model.vector("coefficients", 0, coefficients_expected);
    if (c.empty() || c.size() > 9) model.fail("coefficients", coefficients_expected, std::to_string(c.size()) + " numbers");
    s.model.flux.params["coefficients"] = c;
  } else if (model.has("coefficients")) {
    model.fail("coefficients", "no coefficients for flux " + s.model.flux.kind + " (they belong to flux = \"polynomial\")");
  }
  s.model.velocity = model.vector("velocity", D, std::vector<double>(D, 1.0), "an array of " + dims);
  s.model.velocity_field = named_with_parameters(model, "velocity_field", "", "sine | rotation | rotating | radial | radial-linear", file);
  // The scheme would use the field and the exact solution the constant.
  if (model.has("velocity") && model.has("velocity_field"))
    model.fail("velocity", "either velocity (a constant V) or velocity_field, not both");
  check_velocity_field(model, s.model.velocity_field, "velocity_field", D);
  }
  s.model.advection = named_with_parameters(model, "advection", "none", "none | sine | rotation", file);
  s.model.source = named_with_parameters(model, "source", "none", "none | linear | manufactured", file);
  for (const auto* f : {&s.model.advection})
    if (!(f->kind.empty() || f->kind == "none" || f->kind == "sine" || (f->kind == "rotation" && D >= 2)))
      model.fail("advection", D >= 2 ? "none | sine | rotation" : "none | sine", '"' + f->kind + '"');
  if (s.model.advection.kind == "rotation") check_rotation(model, s.model.advection, "advection", D);
  if (!(s.model.source.kind == "none" || s.model.source.kind == "linear" || s.model.source.kind == "manufactured"))
    model.fail("source", "none | linear | manufactured", '"' + s.model.source.kind + '"');

  Section initial = section(table, "initial", file);
  if (!initial.exists()) top.fail("initial", "a table [initial]");
  s.initial.kind = initial.string("kind", "an initial-data kind from `sphconv list`");
  s.initial.params = initial.remaining_as_params();
  // Four-quadrant data meet at the domain's centre unless the scene says
  // where (reference/ takes the point as given).
  if (s.initial.kind == "quadrants" && !s.initial.params.count("center")) {
    std::vector<double> c = s.domain.center;
    if (c.empty() && s.domain.lo.size() == s.domain.hi.size() && !s.domain.lo.empty())
      for (std::size_t i = 0; i < s.domain.lo.size(); ++i) c.push_back(0.5 * (s.domain.lo[i] + s.domain.hi[i]));
    if (c.empty() && !s.domain.vertices.empty()) {  // a polygon: the mean of its vertices
      c.assign(2, 0.0);
      for (const auto& v : s.domain.vertices) c[0] += v[0] / s.domain.vertices.size(), c[1] += v[1] / s.domain.vertices.size();
    }
    s.initial.params["center"] = c;
  }

  Section scheme = section(table, "scheme", file);
  s.scheme_method = scheme.string("method", "sph", "sph | fv");
  if (s.scheme_method != "sph" && s.scheme_method != "fv")
    scheme.fail("method", "sph | fv", '"' + s.scheme_method + '"');
  const bool fv = s.scheme_method == "fv";
  if (scheme.has("order")) {
    if (!fv) scheme.fail("order", "no order with method = \"sph\" (order and limiter are keys of method = \"fv\")");
    const double order = scheme.number("order", "1 or 2");
    if (!(order == 1.0 || order == 2.0)) scheme.fail("order", "1 or 2", std::to_string(order));
    s.scheme_order = static_cast<int>(order);
  }
  if (scheme.has("limiter")) {
    if (s.scheme_order != 2)
      scheme.fail("limiter", "no limiter unless method = \"fv\" and order = 2 (order 1 reconstructs nothing)");
    s.scheme_limiter = scheme.string("limiter", "minmod | mc");
    if (s.scheme_limiter != "minmod" && s.scheme_limiter != "mc")
      scheme.fail("limiter", "minmod | mc", '"' + s.scheme_limiter + '"');
  } else if (s.scheme_order == 2) {
    scheme.fail("limiter", "minmod | mc (the slope limiter of order = 2)");
  }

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
  // The SPH scheme's own keys mean nothing to the finite-volume scheme: refused, not ignored.
  if (fv)
    for (const char* k : {"eps", "n_sph", "kappa_prime", "kernel", "pairs", "smoothing", "smoothing_bound",
                          "smoothing_rule"})
      if (disc.has(k))
        disc.fail(k, std::string("no ") + k + " with [scheme] method = \"fv\" (it is a key of the SPH scheme)");
  if (disc.has("eps") && disc.has("n_sph")) disc.fail("n_sph", "either eps or n_sph, not both");
  // Variable smoothing length (lib/method/smoothing.hpp): ε_k from n_sph and
  // the particles, so eps (one ε for all) contradicts it.
  z.smoothing = fv ? "fixed" : disc.string("smoothing", "fixed", "fixed | symmetric | gather | scatter");
  try {
    smoothing_from_name(z.smoothing);
  } catch (const std::invalid_argument&) {
    disc.fail("smoothing", "fixed | symmetric | gather | scatter", '"' + z.smoothing + '"');
  }
  if (z.smoothing != "fixed") {
    const std::string variable = "with smoothing = \"" + z.smoothing + "\"";
    if (disc.has("eps"))
      disc.fail("eps", "no eps " + variable + " (ε_k comes from n_sph and the particles: give n_sph)");
    if (!disc.has("n_sph")) disc.fail("n_sph", "n_sph " + variable + " (the target neighbour count + 1)");
  }
  if (fv) {
    z.eps = 0.0;
  } else if (disc.has("n_sph")) {
    z.n_sph = disc.number("n_sph", "a number > 0");
    if (!(*z.n_sph > 0.0)) disc.fail("n_sph", "a number > 0");
    // ε such that the ball of radius ε holds n_sph lattice cells: ω_d ε^d = n_sph h^d.
    z.eps = z.h * std::pow(*z.n_sph / unit_ball_volume(s.dimension), 1.0 / s.dimension);
  } else {
    z.eps = disc.number("eps", "a number >= h (the support radius)");
  }
  // ε ≥ kMinEpsOverH h: the support then holds the nearest lattice neighbours
  // on every axis (about ω_d (ε/h)^d − 1 ≥ 2, 6, 13 of them in 1, 2, 3 D).
  // Below it a particle sees almost nothing (ε = h: a mean of 0.3 neighbours
  // on [0, 1] at h = 0.01, a CFL bound near 0, one step of τ = t_end).
  if (!fv && !(z.eps >= kMinEpsOverH * z.h)) {
    std::ostringstream m;
    m << "eps >= " << kMinEpsOverH << " h = " << kMinEpsOverH * z.h
      << " (the nearest lattice neighbours inside the support: a mean of about "
      << std::lround(unit_ball_volume(s.dimension) * std::pow(kMinEpsOverH, s.dimension) - 1.0) << " or more)";
    std::ostringstream got;
    got << "eps = " << z.eps << " = " << z.eps / z.h << " h";
    disc.fail(disc.has("eps") ? "eps" : "n_sph", m.str(), got.str());
  }
  if (s.domain.periodic && !fv)
    for (std::size_t i = 0; i < D; ++i)
      if (!(s.domain.hi[i] - s.domain.lo[i] > 2.0 * z.eps))
        disc.fail(disc.has("eps") ? "eps" : "n_sph", "eps < half the period on every periodic axis (minimum image)",
                  "eps = " + std::to_string(z.eps));
  z.kappa_prime = disc.number("kappa_prime", 0.0, "a number >= 0");
  if (!(z.kappa_prime >= 0.0)) disc.fail("kappa_prime", "a number >= 0");
  if (z.kappa_prime > 0.0 && s.domain.periodic)
    disc.fail("kappa_prime", "0 on a periodic domain (it has no boundary layer)", std::to_string(z.kappa_prime));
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
  for (const char* k : {"jitter", "seed"})
    if (disc.has(k) && z.particles != "jittered")
      disc.fail(k, std::string("no ") + k + " unless particles = \"jittered\"", '"' + z.particles + '"');
  z.pairs = disc.string("pairs", "auto", "auto | stored | on-the-fly | lattice");
  if (z.pairs != "auto" && z.pairs != "stored" && z.pairs != "on-the-fly" && z.pairs != "lattice")
    disc.fail("pairs", "auto | stored | on-the-fly | lattice", '"' + z.pairs + '"');
  // Variable smoothing length (read with eps and n_sph, below): what it does
  // not support yet is refused, not ignored.
  if (z.smoothing == "fixed") {
    for (const char* k : {"smoothing_bound", "smoothing_rule"})
      if (disc.has(k))
        disc.fail(k, std::string("no ") + k + " with smoothing = \"fixed\" (a key of a variable ε_k)");
  } else {
    const std::string variable = "with smoothing = \"" + z.smoothing + "\"";
    if (z.pairs == "on-the-fly")
      disc.fail("pairs", "auto | stored " + variable + " (its pair coefficients are built with stored pairs)",
                "\"on-the-fly\"");
    if (s.boundary.method != "none")
      disc.fail("smoothing", "fixed with [boundary] method = \"" + s.boundary.method +
                                 "\" (the boundary models assume one ε)", '"' + z.smoothing + '"');
    z.smoothing_bound = disc.number("smoothing_bound", 2.0, "a number >= 1 (ε_k within [ε_0/b, b ε_0])");
    if (!(z.smoothing_bound >= 1.0))
      disc.fail("smoothing_bound", "a number >= 1 (ε_k within [ε_0/b, b ε_0])", std::to_string(z.smoothing_bound));
    z.smoothing_rule = disc.string("smoothing_rule", "neighbours", "neighbours | weights");
    if (z.smoothing_rule != "neighbours" && z.smoothing_rule != "weights")
      disc.fail("smoothing_rule", "neighbours | weights", '"' + z.smoothing_rule + '"');
    // ε_k ≤ b ε_0 (and the neighbours rule searches within b ε_0): within half the period.
    if (s.domain.periodic)
      for (std::size_t i = 0; i < D; ++i)
        if (!(s.domain.hi[i] - s.domain.lo[i] > 2.0 * z.smoothing_bound * z.eps))
          disc.fail("smoothing_bound", "smoothing_bound × eps < half the period on every periodic axis (minimum image)",
                    std::to_string(z.smoothing_bound) + " × " + std::to_string(z.eps));
  }
  z.jitter = disc.number("jitter", 0.5, "a number in [0, 1]");
  if (!(z.jitter >= 0.0 && z.jitter <= 1.0)) disc.fail("jitter", "a number in [0, 1]");
  // The seed is read as the integer it is (all of int64's range is a valid seed).
  if (const toml::node* n = disc.node("seed")) {
    if (!n->is_integer() || n->as_integer()->get() < 0) disc.fail("seed", "an integer >= 0");
    z.seed = static_cast<std::uint64_t>(n->as_integer()->get());
  }

  Section exact = section(table, "exact", file);
  if (exact.exists()) {
    reference::Spec e;
    e.kind = exact.string("kind", "an exact-solution kind from `sphconv list`");
    e.params = exact.remaining_as_params();
    s.exact = e;
  }

  if (s.model.terms.size() >= 2) {
    // What several terms do not have: exact solutions in reference/ other
    // than the rotating frame's two, the finite-volume kernel, pairs on the fly.
    if (s.exact && s.exact->kind != "rotating-translation" && s.exact->kind != "rotating-plane-wave")
      exact.fail("kind", "rotating-translation | rotating-plane-wave with several [[model.terms]] (reference/ solves "
                 "F = Σ_j V_j f_j(u) only for the rotating frame)", '"' + s.exact->kind + '"');
    if (fv) scheme.fail("method", "sph with several [[model.terms]] (the finite-volume kernel takes one term)", "\"fv\"");
    if (z.pairs == "on-the-fly")
      disc.fail("pairs", "auto | stored with several [[model.terms]] (their kernel takes stored pairs)", "\"on-the-fly\"");
  }

  Section errors = section(table, "errors", file);
  s.errors.loc_distance = errors.number("loc_distance", 0.0, "a number >= 0");
  if (!(s.errors.loc_distance >= 0.0)) errors.fail("loc_distance", "a number >= 0");
  s.errors.p = errors.vector("p", 0, {1.0, 2.0}, "a non-empty array of numbers >= 1");
  if (s.errors.p.empty()) errors.fail("p", "a non-empty array of numbers >= 1", "[]");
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
  if (fv) {
    // The finite-volume scheme runs on the Cartesian grid of the lattice's
    // cells: boxes only, cells fixed, walls through ghost cells holding the
    // [boundary] data (there is no boundary model to choose).
    if (s.domain.shape != "interval" && s.domain.shape != "box")
      domain.fail("shape", "interval | box with [scheme] method = \"fv\" (a Cartesian grid of cells)",
                  '"' + s.domain.shape + '"');
    if (z.particles != "lattice")
      disc.fail("particles", "lattice with [scheme] method = \"fv\" (its cells are the grid)", '"' + z.particles + '"');
    if (s.model.advection.kind != "none")
      model.fail("advection", "none with [scheme] method = \"fv\" (the cells do not move)",
                 '"' + s.model.advection.kind + '"');
    if (boundary.has("method"))
      boundary.fail("method", "no method with [scheme] method = \"fv\" (walls are ghost cells holding the data b; "
                              "method selects the SPH boundary model)", '"' + s.boundary.method + '"');
    if (s.domain.periodic && boundary.has("data"))
      boundary.fail("data", "no data on a periodic domain (it has no boundary)", '"' + s.boundary.data.kind + '"');
    const auto& kind = s.boundary.data.kind;
    if (!s.domain.periodic && (kind == "problem" || kind == "exact-trace") && !table.get("exact"))
      boundary.fail("data", "constant | ends, or an [exact] kind whose boundary values serve as data (the walls' ghost cells need b)",
                    '"' + kind + '"');
  }
  if (s.domain.shape == "ball") {
    // Cells clipped to a ball have exact weights and centroids
    // (lib/method/box_ball_intersection.hpp); reference/ball_cell.hpp
    // integrates fields smooth in each cell over cube ∩ ball (cell averages
    // (36 i), error norms), and refuses fields with breaks there: data with
    // jumps are refused here, with their file and line.
    if (z.particles != "lattice")
      disc.fail("particles", "lattice on a ball (lattice cells clipped to the ball)", '"' + z.particles + '"');
    static const std::set<std::string> smooth{"constant", "gaussian", "affine", "sine", "exact"};
    if (!smooth.count(s.initial.kind))
      throw SceneError(file + ":" + line_of(table.get("initial")) + ": [initial] kind: expected constant | gaussian | "
                       "affine | sine | exact on a ball (the cell averages over cells clipped to a ball are for data "
                       "smooth in each cell), got \"" + s.initial.kind + "\"");
    // The solution is then smooth in each cell at every time for the kinds
    // that carry u0 along characteristics that do not cross (transport by a
    // constant, rotating or radial-linear velocity, a rigid rotation), the
    // manufactured one, and lax-oleinik until its first shock (which
    // reference/lax_oleinik_exact.cpp checks against t_end).  The others
    // start from a jump (riemann, boundary-riemann) or grow shocks
    // (rotating-plane-wave), and a shock in a cut cell would stop the run at
    // its norms (reference/ball_cell.cpp refuses fields with breaks).
    static const std::set<std::string> smooth_exact{"linear-advection", "rotation",     "manufactured",
                                                    "radial-linear",    "rotating-translation", "lax-oleinik"};
    if (s.exact && !smooth_exact.count(s.exact->kind))
      exact.fail("kind",
                 "linear-advection | rotation | manufactured | radial-linear | rotating-translation | lax-oleinik "
                 "(before its first shock) on a ball (the cell integrals over cells clipped to a ball are for "
                 "solutions smooth in each cell; the other kinds have or grow shocks)",
                 '"' + s.exact->kind + '"');
  }
  if (s.domain.shape == "disc" && z.particles == "jittered")
    disc.fail("particles", "rings | lattice on a disc (lattice cells clipped to the disc)", "\"jittered\"");
  if (s.domain.shape != "disc" && z.particles == "rings")
    disc.fail("particles", "lattice | jittered (rings are for discs)", "\"rings\"");

  // Unknown keys anywhere are errors.
  for (const auto& [k, v] : table) {
    const std::string key(k.str());
    static const std::set<std::string> sections{"domain", "model", "initial", "scheme", "boundary",
                                                "discretization", "exact", "errors", "limits"};
    // A study's [sweep] would be ignored by `run` and `exact`: refused (a
    // study's own scene part reaches here without it).
    if (key == "sweep")
      throw SceneError(file + ":" + line_of(&v) + ": [sweep]: not a scene key: this is a study; run it with `sphconv sweep " +
                       file + "`");
    if (v.is_table() && !sections.count(key)) {
      throw SceneError(file + ":" + line_of(&v) + ": [" + key + "]: unknown section");
    }
  }
  Section limits = section(table, "limits", file);
  s.limits.max_work = limits.number("max_work", s.limits.max_work, "a number > 0 (estimated evaluations, docs/cli.md)");
  if (!(s.limits.max_work > 0.0)) limits.fail("max_work", "a number > 0");
  s.limits.max_steps = limits.number("max_steps", s.limits.max_steps, "a number > 0 (time steps)");
  if (!(s.limits.max_steps > 0.0)) limits.fail("max_steps", "a number > 0");
  s.limits.max_pairs = limits.number("max_pairs", s.limits.max_pairs, "a number > 0 (stored particle pairs)");
  if (!(s.limits.max_pairs > 0.0)) limits.fail("max_pairs", "a number > 0");
  s.limits.max_pair_memory =
      limits.number("max_pair_memory", s.limits.max_pair_memory, "a number > 0 (bytes of stored pairs)");
  if (!(s.limits.max_pair_memory > 0.0)) limits.fail("max_pair_memory", "a number > 0");
  s.limits.max_particles = limits.number("max_particles", s.limits.max_particles, "a number > 0 (particles)");
  if (!(s.limits.max_particles > 0.0)) limits.fail("max_particles", "a number > 0");
  if (z.pairs == "on-the-fly" && s.boundary.method != "none")
    disc.fail("pairs", "stored or auto with a boundary model (pairs on the fly do not support one yet)", "\"on-the-fly\"");
  if (z.pairs == "lattice") {
    const std::string why = lattice_pairs_refusal(s);
    if (!why.empty()) disc.fail("pairs", "auto | stored | on-the-fly here (\"lattice\" needs " + why + ")", "\"lattice\"");
  }
  top.node("domain"), top.node("model"), top.node("initial"), top.node("scheme"), top.node("boundary"),
      top.node("discretization"), top.node("exact"), top.node("errors"), top.node("limits");
  for (Section* sec : {&top, &domain, &model, &initial, &scheme, &boundary, &disc, &exact, &errors, &limits}) sec->finish();

  switch (s.dimension) {
    case 1: check_specs<1>(s, model, initial, exact); break;
    case 2: check_specs<2>(s, model, initial, exact); break;
    default: check_specs<3>(s, model, initial, exact); break;
  }
  s.resolved = std::move(table);
  // Last, with everything else valid: a scene whose run would exceed the
  // limits is refused before anything is built.
  check_work(s);
  return s;
}

}  // namespace sphconv
