#include "surface_contact.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "contact_yaml.hpp"
#include "hamilton/body.hpp"
#include "hamilton/errors.hpp"

namespace hamilton {

namespace {
// The offset surface the row is taken on: the sphere's centre at distance
// side r, or a frictional point's at distance 0 (its gap then in m, so that
// the friction cone compares forces in N); none for a frictionless point.
std::shared_ptr<const OffsetSurface> offset_of(const std::shared_ptr<const Surface>& surface,
                                               double radius, double side, double friction) {
  if (!surface || !(radius > 0.0 || friction > 0.0)) return nullptr;
  return std::make_shared<OffsetSurface>(surface, side * radius);
}

Matrix3 cross_matrix(const Vector3& a) {
  Matrix3 m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}
}  // namespace

SurfaceContact::SurfaceContact(std::string name, const Body& body, const Vector3& point_B,
                               double radius, std::shared_ptr<const Surface> surface, double side,
                               double restitution, double friction)
    : Constraint(name, {&body}),
      base_(surface),
      offset_(offset_of(surface, radius, side, friction)),
      on_(name, body, point_B,
          offset_ ? std::shared_ptr<const Surface>(offset_) : std::move(surface)),
      B_(body.point_map(point_B)),
      radius_(radius),
      side_(side),
      restitution_(restitution),
      friction_(friction) {
  const std::string what = "joint '" + this->name() + "' (surface_contact): ";
  if (side != 1.0 && side != -1.0) throw ModelError(what + "side must be +1 or -1");
  if (!(radius >= 0.0)) throw ModelError(what + "the radius must be >= 0");
  if (!(restitution >= 0.0 && restitution <= 1.0))
    throw ModelError(what + "restitution must be in [0, 1] (got " + std::to_string(restitution) +
                     ")");
  if (!(friction >= 0.0)) throw ModelError(what + "friction must be >= 0");
  turns_ = friction > 0.0 && radius > 0.0 && body.has_extent();
  if (turns_)
    for (int j = 0; j < 3; ++j)
      D_[static_cast<std::size_t>(j)] = body.direction_map(Vector3::Unit(j));
}

std::string SurfaceContact::row_label(int r) const {
  if (r > 0) return r == 1 ? "tangent 1 (friction)" : "tangent 2 (friction)";
  return std::string(side_ > 0 ? "gap F >= 0 to " : "gap -F >= 0 to ") + base_->describe();
}

SurfaceContact::Frame SurfaceContact::frame(const VectorView& q) const {
  const OffsetSurface::Foot foot = offset_->foot(B_ * q);
  Frame f;
  f.nu = side_ * foot.normal;
  f.dnu = side_ * offset_->distance_hessian(foot);
  // t_1: a world axis projected on the tangent plane, u = a - (a . nu) nu.
  const Vector3 a = std::abs(f.nu.x()) <= 0.95 ? Vector3::UnitX() : Vector3::UnitZ();
  const double an = a.dot(f.nu);
  const Vector3 u = a - an * f.nu;
  const double length = u.norm();
  f.t[0] = u / length;
  f.t[1] = f.nu.cross(f.t[0]);
  const Matrix3 du = -an * Matrix3::Identity() - f.nu * a.transpose();
  f.dt[0] = (Matrix3::Identity() - f.t[0] * f.t[0].transpose()) * du / length;
  f.dt[1] = -cross_matrix(f.t[0]) + cross_matrix(f.nu) * f.dt[0];
  return f;
}

void SurfaceContact::velocity_map(const VectorView& q, const Frame& f, RowPair& W) const {
  PointMap V = B_;  // the contact point's velocity map, B - r sum_j (nu . d_j) D_j
  if (turns_)
    for (const PointMap& D : D_) V.noalias() -= (radius_ * f.nu.dot(D * q)) * D;
  W.resize(2, B_.cols());
  for (int k = 0; k < 2; ++k) W.row(k).noalias() = f.t[static_cast<std::size_t>(k)].transpose() * V;
}

void SurfaceContact::slip_derivative(const VectorView& q, const Frame& f, const VectorView& u,
                                     RowPair& out) const {
  // W_k u = t_k . w, w = B u - r sum_j (nu . d_j) D_j u:
  // d/dq = (w^T dt_k) dnu B - r sum_j (t_k . D_j u) (d_j^T dnu B + nu^T D_j).
  Vector3 w = B_ * u;
  if (turns_)
    for (const PointMap& D : D_) w.noalias() -= (radius_ * f.nu.dot(D * q)) * (D * u);
  const PointMap NB = f.dnu * B_;
  out.resize(2, B_.cols());
  for (int k = 0; k < 2; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    out.row(k).noalias() = (w.transpose() * f.dt[kk]) * NB;
    if (turns_)
      for (const PointMap& D : D_) {
        const Vector3 d = D * q;
        out.row(k).noalias() -=
            (radius_ * f.t[kk].dot(D * u)) * (d.transpose() * NB + f.nu.transpose() * D);
      }
  }
}

void SurfaceContact::force_derivative(const VectorView& q, const Frame& f, double mu1, double mu2,
                                      Square& out) const {
  // W^T mu_t = B^T tau - r sum_j (nu . d_j) D_j^T tau, tau = mu_1 t_1 + mu_2 t_2:
  // d/dq = B^T X - r sum_j [D_j^T tau (d_j^T dnu B + nu^T D_j) + (nu . d_j) D_j^T X],
  // X = (mu_1 dt_1 + mu_2 dt_2) dnu B.
  const Vector3 tau = mu1 * f.t[0] + mu2 * f.t[1];
  const PointMap X = (mu1 * f.dt[0] + mu2 * f.dt[1]) * f.dnu * B_;
  out.noalias() = B_.transpose() * X;
  if (!turns_) return;
  const PointMap NB = f.dnu * B_;
  for (const PointMap& D : D_) {
    const Vector3 d = D * q;
    out.noalias() -= radius_ * (D.transpose() * tau) * (d.transpose() * NB + f.nu.transpose() * D);
    out.noalias() -= (radius_ * f.nu.dot(d)) * (D.transpose() * X);
  }
}

void SurfaceContact::evaluate(const VectorView& q, double t, VectorOut g) const {
  on_.evaluate(q, t, g.head(1));
  g[0] *= side_;
  if (rows() == 1) return;
  // The centre's tangential coordinates: the size of the slip rows' terms.
  const Vector3 c = B_ * q;
  const Frame f = frame(q);
  g[1] = f.t[0].dot(c);
  g[2] = f.t[1].dot(c);
}

void SurfaceContact::jacobian(const VectorView& q, double t, MatrixOut G) const {
  on_.jacobian(q, t, G.topRows(1));
  G.row(0) *= side_;
  if (rows() == 1) return;
  RowPair W;
  velocity_map(q, frame(q), W);
  G.bottomRows(2) = W;
}

void SurfaceContact::hessian_contract(const VectorView& q, double t, const VectorView& mu,
                                      MatrixOut H) const {
  const double mu_n = side_ * mu[0];  // linear in mu: the side scales it
  on_.hessian_contract(q, t, Eigen::Matrix<double, 1, 1>(mu_n), H);
  if (rows() == 1) return;
  Square F(B_.cols(), B_.cols());
  force_derivative(q, frame(q), mu[1], mu[2], F);
  H += F;
}

void SurfaceContact::discrete_gradient(const VectorView& q1, const VectorView& q2, double t,
                                       MatrixOut Gd) const {
  on_.discrete_gradient(q1, q2, t, Gd.topRows(1));
  Gd.row(0) *= side_;
  if (rows() == 1) return;
  const Local qm = 0.5 * (q1 + q2);
  RowPair W;
  velocity_map(qm, frame(qm), W);
  Gd.bottomRows(2) = W;
}

void SurfaceContact::discrete_gradient_derivative(const VectorView& q1, const VectorView& q2,
                                                  double t, const VectorView& mu,
                                                  MatrixOut H) const {
  on_.discrete_gradient_derivative(q1, q2, t, Eigen::Matrix<double, 1, 1>(side_ * mu[0]), H);
  if (rows() == 1) return;
  const Local qm = 0.5 * (q1 + q2);
  Square F(B_.cols(), B_.cols());
  force_derivative(qm, frame(qm), mu[1], mu[2], F);
  H += 0.5 * F;
}

void SurfaceContact::acceleration_bias(const VectorView& q, const VectorView& v, double t,
                                       VectorOut bias) const {
  on_.acceleration_bias(q, v, t, bias.head(1));
  bias[0] *= side_;
  if (rows() == 3) bias.tail(2).setZero();  // slip rows: never asked (no holonomic rows)
}

void SurfaceContact::rolling_slip(const VectorView& q1, const VectorView& q2, VectorOut s,
                                  MatrixOut dS) const {
  // s = W(qm) dq; ds/dq2 = W(qm) + (1/2) d(W u)/dq at qm with u = dq.
  const Local qm = 0.5 * (q1 + q2), dq = q2 - q1;
  const Frame f = frame(qm);
  RowPair W, dW;
  velocity_map(qm, f, W);
  slip_derivative(qm, f, dq, dW);
  s.noalias() = W * dq;
  dS = W + 0.5 * dW;
}

double SurfaceContact::step_work(const VectorView& q1, const VectorView& q2, double t1, double h,
                                 const VectorView& lm, VectorOut scratch) const {
  if (!rolls()) return Constraint::step_work(q1, q2, t1, h, lm, scratch);
  const double tm = t1 + 0.5 * h;
  evaluate(q1, tm, scratch.head(3));
  const double gap1 = scratch[0];
  evaluate(q2, tm, scratch.head(3));
  const double gap2 = scratch[0];
  const Local qm = 0.5 * (q1 + q2), dq = q2 - q1;
  RowPair W;
  velocity_map(qm, frame(qm), W);
  const Eigen::Vector2d s = W * dq;
  return -lm[0] * (gap2 - gap1) - lm.tail<2>().dot(s);
}

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(joint, surface_contact) {
  using namespace hamilton;
  ComponentType t;
  t.summary =
      "a body point or sphere that cannot pass a surface fixed in the world (paraboloid, "
      "quadrics, torus, polynomial): a unilateral gap with Newton restitution at impacts (1 "
      "row), and optionally Coulomb friction (2 slip rows more: a sphere rolls)";
  t.fields = {
      {"name", "", "", "the contact's name"},
      {"body", "", "", "the body carrying the point"},
      {"point", "m", "[0, 0, 0]",
       "the point, or the sphere's centre, in the body's frame (a particle: its position)"},
      {"radius", "m", "0",
       "the sphere's radius (0: a point); > 0: the gap is the centre's distance to the surface "
       "minus it, through the closest point (a Newton solve)"},
      {"surface", "", "", "a surface map with its own type: (multibody-sim types lists them)"},
      {"side", "", "1",
       "1: the point stays where the surface's F >= 0 (inside the bowl z >= f), -1: where F <= 0"},
      restitution_field(),
      {"friction", "", "0",
       "Coulomb's coefficient mu >= 0 (sticking within mu times the normal force, sliding "
       "against it otherwise; adds two slip rows; a sphere, radius > 0, on a rotating body rolls "
       "while it sticks)"},
  };
  t.build_joint = [](YamlMap& node, const std::string& name,
                     const BuildContext& ctx) -> std::unique_ptr<Constraint> {
    const Body& body = ctx.bodies.get(node.required("body"));
    const Vector3 point = body_point(node, "point", body);
    auto surface = ctx.registry.build_surface(node.required("surface"), ctx);
    double side = 1.0;
    if (auto f = node.optional("side")) {
      side = f->number();
      if (side != 1.0 && side != -1.0) f->fail("side must be 1 or -1");
    }
    double radius = 0.0;
    if (auto f = node.optional("radius")) {
      radius = f->number();
      if (!(radius >= 0.0)) f->fail("the radius must be >= 0 m");
    }
    const double e = read_restitution(node);
    double mu = 0.0;
    if (auto f = node.optional("friction")) {
      mu = f->number();
      if (!(mu >= 0.0)) f->fail("friction must be >= 0");
    }
    return std::make_unique<SurfaceContact>(name, body, point, radius, std::move(surface), side, e,
                                            mu);
  };
  t.conformance = ConformanceFixture{
      {true, false, 0},
      {{"a particle over the bowl",
        "bodies:\n  - {name: p, type: particle, mass: 1, position: [0.3, -0.2, 0.4], velocity: "
        "[0.1, 0.5, -1]}\n"
        "joints:\n  - {name: tested, type: surface_contact, body: p, restitution: 1,\n"
        "     surface: {type: paraboloid, a: 1}}\n"},
       {"a rigid body's point inside an ellipsoid",
        "bodies:\n  - {name: r, type: rigid_body, mass: 1, inertia: {ixx: 0.1, iyy: 0.2, izz: "
        "0.25},\n"
        "     position: [0.2, 0.1, 0.1], orientation: {rpy: [0.5, 0.2, -0.4]}, angular_velocity: "
        "[1, 0, 0]}\n"
        "joints:\n  - {name: tested, type: surface_contact, body: r, point: [0.1, -0.2, 0.05], "
        "side: -1,\n"
        "     surface: {type: ellipsoid, a: 1.5, b: 1.0, c: 0.8}}\n"},
       {"a sphere on a particle over the bowl (the gap through its closest point)",
        "bodies:\n  - {name: p, type: particle, mass: 1, position: [0.3, -0.2, 0.4], velocity: "
        "[0.1, 0.5, -1]}\n"
        "joints:\n  - {name: tested, type: surface_contact, body: p, radius: 0.1,\n"
        "     surface: {type: paraboloid, a: 0.5}}\n",
        0.1, -1, 0},
       {"a rigid sphere rolling in the bowl (friction: slip rows)",
        "bodies:\n  - {name: r, type: rigid_body, mass: 1, inertia: {ixx: 0.1, iyy: 0.2, izz: "
        "0.25},\n"
        "     position: [0.3, -0.2, 0.25], orientation: {rpy: [0.5, 0.2, -0.4]}, "
        "angular_velocity: [1, 0, 0]}\n"
        "joints:\n  - {name: tested, type: surface_contact, body: r, radius: 0.15, friction: "
        "0.5,\n"
        "     surface: {type: paraboloid, a: 0.5, b: 0.5}}\n",
        0.1, -1, 0},
       {"a frictional point inside a sphere (world-z tangents near the x axis)",
        "bodies:\n  - {name: p, type: particle, mass: 1, position: [0.7, 0.1, 0.05]}\n"
        "joints:\n  - {name: tested, type: surface_contact, body: p, side: -1, friction: 0.3,\n"
        "     surface: {type: sphere, radius: 1.0}}\n",
        0.05, -1, 0}}};
  return t;
}
