#include "lib/harness/model_fields.hpp"

#include "reference/manufactured.hpp"
#include "reference/params.hpp"

namespace sphconv {

namespace {

template <int dim>
Vec<dim> to_vec(const std::vector<double>& v) {
  Vec<dim> x;
  for (int i = 0; i < dim; ++i) x[i] = v[i];
  return x;
}

// sine: a = amplitude sin(2π (x_0 − lo_0) / L_0) e_0 over the domain's first
// axis; rotation: a = ω (−(y − c_y), x − c_x) (2D), ω n × (x − c) (3D,
// axis n, default e_z); radial, radial-linear:
// V = s (x − c)/|x − c|, s (x − c).
template <int dim>
std::shared_ptr<const VectorField<dim>> make_field(const reference::Spec& spec, const Scene& scene) {
  reference::ParamReader r(spec.params);
  std::shared_ptr<const VectorField<dim>> f;
  if (spec.kind == "sine") {
    const double lo = scene.domain.lo.empty() ? 0.0 : scene.domain.lo[0];
    const double L = scene.domain.hi.empty() ? 1.0 : scene.domain.hi[0] - lo;
    f = std::make_shared<SineField<dim>>(r.number("amplitude"), lo, L);
  } else if (spec.kind == "rotation") {
    Vec<dim> c = Vec<dim>::Zero();
    const auto cv = r.vector("center", dim, std::vector<double>(dim, 0.0));
    c = to_vec<dim>(cv);
    // 3D: about the axis through c along n (reference/'s direction reader:
    // normalised, zero refused); 2D takes no axis (finish() refuses it).
    Vec<3> n = Vec<3>::UnitZ();
    if constexpr (dim == 3) {
      const auto a = r.direction<3>("axis", {0.0, 0.0, 1.0});
      n = Vec<3>(a[0], a[1], a[2]);
    }
    f = std::make_shared<RotationField<dim>>(r.number("omega", 1.0), c, n);
  } else if (spec.kind == "radial" || spec.kind == "radial-linear") {
    // V = s (x − c)/|x − c| or s (x − c); the scene reader has checked
    // center (dim numbers) and scale (a nonzero number).
    const Vec<dim> c = to_vec<dim>(r.vector("center", dim));
    const double scale = r.number("scale", 1.0);
    if (spec.kind == "radial")
      f = std::make_shared<RadialField<dim>>(scale, c);
    else
      f = std::make_shared<RadialLinearField<dim>>(scale, c);
  } else if (spec.kind == "rotating") {
    const double omega = r.number("omega");
    f = std::make_shared<RotatingField<dim>>(omega, to_vec<dim>(r.vector("velocity", dim, std::vector<double>(dim, 1.0))));
  }
  r.finish();
  return f;
}

}  // namespace

template <int dim>
ModelFields<dim> make_model_fields(const Scene& scene) {
  ModelFields<dim> m;
  const auto& model = scene.model;
  m.velocity = model.velocity_field.kind.empty()
                   ? std::make_shared<ConstantField<dim>>(to_vec<dim>(model.velocity))
                   : make_field<dim>(model.velocity_field, scene);
  for (const auto& t : model.terms)
    m.terms.push_back(t.velocity_field.kind.empty() ? std::make_shared<ConstantField<dim>>(to_vec<dim>(t.velocity))
                                                    : make_field<dim>(t.velocity_field, scene));
  if (!m.terms.empty()) m.velocity = m.terms[0];
  if (model.advection.kind != "none") m.advection = make_field<dim>(model.advection, scene);
  if (model.source.kind == "manufactured") {
    // S = R + λ(u_ex − u): the source that makes the [exact] manufactured
    // solution exact (reference/manufactured.hpp), evaluated at (u_k, x_k, t).
    if (!scene.exact || scene.exact->kind != "manufactured")
      throw reference::ParameterError("source", "an [exact] kind = \"manufactured\" for source \"manufactured\"");
    if (!model.source.params.empty())
      throw reference::ParameterError("source_parameters", "none (the parameters are those of [exact])");
    std::shared_ptr<const reference::Manufactured<dim>> m_ex =
        reference::make_manufactured<dim>(*scene.exact, problem_of(scene));
    m.source = std::make_shared<FunctionSource<dim>>([m_ex](double u, const Vec<dim>& x, double t) {
      reference::Point<dim> p;
      for (int i = 0; i < dim; ++i) p[i] = x[i];
      return m_ex->source(u, p, t);
    }, -m_ex->lambda());
  }
  if (model.source.kind == "linear") {
    reference::ParamReader r(model.source.params);
    m.source = std::make_shared<LinearSource<dim>>(r.number("rate", 0.0), r.number("production", 0.0));
    r.finish();
  }
  return m;
}

template ModelFields<1> make_model_fields(const Scene&);
template ModelFields<2> make_model_fields(const Scene&);
template ModelFields<3> make_model_fields(const Scene&);

}  // namespace sphconv
