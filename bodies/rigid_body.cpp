#include "rigid_body.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "hamilton/constraint.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/rotation.hpp"
#include "model/component_type.hpp"
#include "model/field_readers.hpp"

namespace hamilton {

namespace {

// Director block k of a body's coordinates: 0 is phi, 1..3 are d1..d3.
template <class V>
auto block(const V& q, int k) {
  return q.template segment<3>(3 * k);
}

// The six orthonormality rows g_ij = d_i . d_j - delta_ij, i <= j, of one
// body. Quadratic: G has rows (d_j^T at d_i, d_i^T at d_j), the Hessian of
// row ij is the constant (I at (i, j) and (j, i)), so the midpoint gradient
// is exact. The rows are invariant under rotations, which is why the scheme
// conserves angular momentum (docs/theory.md, why energy is exact).
class DirectorConstraint final : public Constraint {
 public:
  DirectorConstraint(std::string name, const Body& body) : Constraint(std::move(name), {&body}) {}

  std::string_view type() const override { return "directors"; }
  int rows() const override { return 6; }
  std::string row_label(int r) const override {
    const auto [i, j] = kPairs[r];
    std::ostringstream s;
    s << "d" << i << ".d" << j << (i == j ? " - 1" : "");
    return s.str();
  }

  void evaluate(const VectorView& q, double, VectorOut g) const override {
    for (int r = 0; r < 6; ++r) {
      const auto [i, j] = kPairs[r];
      g[r] = block(q, i).dot(block(q, j)) - (i == j ? 1.0 : 0.0);
    }
  }

  void jacobian(const VectorView& q, double, MatrixOut G) const override {
    G.setZero();
    for (int r = 0; r < 6; ++r) {
      const auto [i, j] = kPairs[r];
      G.block<1, 3>(r, 3 * i) += block(q, j).transpose();
      G.block<1, 3>(r, 3 * j) += block(q, i).transpose();
    }
  }

  void hessian_contract(const VectorView&, double, const VectorView& mu,
                        MatrixOut H) const override {
    H.setZero();
    for (int r = 0; r < 6; ++r) {
      const auto [i, j] = kPairs[r];
      for (int a = 0; a < 3; ++a) {
        H(3 * i + a, 3 * j + a) += mu[r];
        H(3 * j + a, 3 * i + a) += mu[r];
      }
    }
  }

  bool is_quadratic() const override { return true; }
  bool has_constant_hessian() const override { return true; }

  void acceleration_bias(const VectorView&, const VectorView& v, double,
                         VectorOut bias) const override {
    // v^T H_ij v = 2 dd_i . dd_j
    for (int r = 0; r < 6; ++r) {
      const auto [i, j] = kPairs[r];
      bias[r] = 2.0 * block(v, i).dot(block(v, j));
    }
  }

 private:
  struct Pair {
    int i, j;
  };
  static constexpr Pair kPairs[6] = {{1, 1}, {1, 2}, {1, 3}, {2, 2}, {2, 3}, {3, 3}};
};

std::string vector_text(const Vector3& v) {
  std::ostringstream s;
  s.precision(6);
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

}  // namespace

RigidBody::RigidBody(std::string name, double mass, const Vector3& centre_of_mass_B,
                     const Matrix3& inertia_B, InertiaReference about)
    : Body(std::move(name)), mass_(mass), c_(centre_of_mass_B) {
  auto refuse = [this](const std::string& why) {
    std::ostringstream s;
    s << "body '" << this->name() << "': " << why;
    throw ModelError(s.str());
  };
  if (!(std::isfinite(mass) && mass > 0.0)) {
    std::ostringstream s;
    s << "mass must be positive and finite (got " << mass << " kg)";
    refuse(s.str());
  }
  if (!c_.allFinite()) refuse("centre of mass must be finite (got " + vector_text(c_) + ")");
  if (!inertia_B.allFinite()) refuse("inertia tensor entries must be finite");
  const double scale = inertia_B.cwiseAbs().maxCoeff();
  if ((inertia_B - inertia_B.transpose()).cwiseAbs().maxCoeff() > kInertiaTolerance * scale) {
    std::ostringstream s;
    s << "inertia tensor is not symmetric (J_xy = " << inertia_B(0, 1)
      << " but J_yx = " << inertia_B(1, 0) << ", J_xz = " << inertia_B(0, 2)
      << " but J_zx = " << inertia_B(2, 0) << ", J_yz = " << inertia_B(1, 2)
      << " but J_zy = " << inertia_B(2, 1) << ")";
    refuse(s.str());
  }
  J_ = 0.5 * (inertia_B + inertia_B.transpose());
  const char* where = "about the centre of mass";
  if (about == InertiaReference::BodyOrigin) {
    // Parallel axes: J_o = J + m (|c|^2 I - c c^T).
    J_ -= mass_ * (c_.squaredNorm() * Matrix3::Identity() - c_ * c_.transpose());
    where =
        "about the centre of mass (the given tensor about the body origin minus m (|c|^2 I - c "
        "c^T))";
  }
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(J_);
  const Vector3 Jp = eig.eigenvalues();  // ascending: J1 <= J2 <= J3
  const double trace = Jp.sum();
  const double tol = kInertiaTolerance * std::abs(trace);
  std::ostringstream moments;
  moments << "principal moments " << where << " are " << vector_text(Jp) << " kg m^2";
  if (!(trace > 0.0))
    refuse("inertia tensor is zero or negative (" + moments.str() +
           "): a point mass has no directors to move; use type particle");
  if (Jp[0] < -tol) refuse("inertia tensor is not positive semidefinite (" + moments.str() + ")");
  if (Jp[0] + Jp[1] < Jp[2] - tol)
    refuse("inertia violates the triangle inequality J1 + J2 >= J3 of its principal moments (" +
           moments.str() + "), so no mass distribution has it");
  if (Jp[0] <= tol)
    refuse("inertia has a zero principal moment (" + moments.str() +
           "): the body is a line of mass, its Euler tensor E = tr(J)/2 I - J has two zero "
           "eigenvalues, so the mass matrix is singular and the spin about that axis is "
           "undetermined; give the rod a small radius: the benchmark scenes use r = 0.001 m, axial "
           "inertia m r^2 / 2");
  if (Jp[0] + Jp[1] - Jp[2] <= tol)
    refuse("inertia is that of a lamina, J1 + J2 = J3 (" + moments.str() +
           "): its Euler tensor has a zero eigenvalue (no mass off the plane), so the mass "
           "matrix is singular; give the plate a small thickness");

  E_ = 0.5 * J_.trace() * Matrix3::Identity() - J_;
  mass_matrix_ = Matrix::Zero(12, 12);
  mass_matrix_.topLeftCorner<3, 3>() = mass_ * Matrix3::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      mass_matrix_.block<3, 3>(3 + 3 * i, 3 + 3 * j) = E_(i, j) * Matrix3::Identity();
}

std::string RigidBody::coordinate_name(int i) const {
  static const char* names[] = {"x",    "y",    "z",    "d1_x", "d1_y", "d1_z",
                                "d2_x", "d2_y", "d2_z", "d3_x", "d3_y", "d3_z"};
  return names[i];
}

Matrix RigidBody::point_map(const Vector3& xi_B) const {
  const Vector3 r = xi_B - c_;  // from the centre of mass, body frame
  Matrix B = Matrix::Zero(3, 12);
  B.leftCols<3>().setIdentity();
  for (int k = 0; k < 3; ++k) B.block<3, 3>(0, 3 + 3 * k) = r[k] * Matrix3::Identity();
  return B;
}

Matrix RigidBody::direction_map(const Vector3& n_B) const {
  Matrix D = Matrix::Zero(3, 12);
  for (int k = 0; k < 3; ++k) D.block<3, 3>(0, 3 + 3 * k) = n_B[k] * Matrix3::Identity();
  return D;
}

std::vector<std::unique_ptr<Constraint>> RigidBody::internal_constraints() const {
  std::vector<std::unique_ptr<Constraint>> out;
  out.push_back(std::make_unique<DirectorConstraint>(name() + ".directors", *this));
  return out;
}

void RigidBody::null_space_block(const VectorView& q, MatrixOut T) const {
  T.topLeftCorner<3, 3>().setIdentity();
  T.topRightCorner<3, 3>().setZero();
  for (int k = 1; k <= 3; ++k) {
    // d_k' = w x d_k = -[d_k]x w
    const Vector3 d = block(q, k);
    const int r = 3 * k;
    T.block<3, 3>(r, 0).setZero();
    T(r, 3) = 0.0;
    T(r, 4) = d.z();
    T(r, 5) = -d.y();
    T(r + 1, 3) = -d.z();
    T(r + 1, 4) = 0.0;
    T(r + 1, 5) = d.x();
    T(r + 2, 3) = d.y();
    T(r + 2, 4) = -d.x();
    T(r + 2, 5) = 0.0;
  }
}

void RigidBody::null_space_times(const VectorView& q, const MatrixView& W, MatrixOut out) const {
  const Vector3 d1 = block(q, 1), d2 = block(q, 2), d3 = block(q, 3);
  for (Index j = 0; j < W.cols(); ++j) {
    const Vector3 w = W.col(j).segment<3>(3);
    out.col(j).segment<3>(0) = W.col(j).head<3>();
    out.col(j).segment<3>(3) = w.cross(d1);
    out.col(j).segment<3>(6) = w.cross(d2);
    out.col(j).segment<3>(9) = w.cross(d3);
  }
}

void RigidBody::null_space_transpose_times(const VectorView& q, const VectorView& f,
                                           const VectorView& s, VectorOut out,
                                           VectorOut bound) const {
  // Row block k of T is -[d_k]x: its transpose [d_k]x, |[d_k]x| symmetric.
  Vector3 w = Vector3::Zero(), b = Vector3::Zero();
  for (int k = 1; k <= 3; ++k) {
    const Vector3 d = block(q, k), a = d.cwiseAbs();
    const Vector3 fk = f.segment<3>(3 * k), sk = s.segment<3>(3 * k);
    w += d.cross(fk);
    b += Vector3(a.z() * sk.y() + a.y() * sk.z(), a.z() * sk.x() + a.x() * sk.z(),
                 a.y() * sk.x() + a.x() * sk.y());
  }
  out.head<3>() = f.head<3>();
  out.tail<3>() = w;
  bound.head<3>() = s.head<3>();
  bound.tail<3>() = b;
}

void RigidBody::increment_start(const VectorView& q, MotionStart& start) const {
  // d_k' = Q (d_k + c_k), c_k = -1/2 sum_j (d_k . d_j - delta_kj) d_j: the
  // first-order projection onto orthonormal directors takes out the
  // round-off q carries, so it does not accumulate over steps.
  // With D = [d_1 d_2 d_3]: C = [c_1 c_2 c_3] = -1/2 D (D^T D - I), in fixed sizes.
  const Eigen::Map<const Matrix3> D(q.data() + 3);
  const Matrix3 E = D.transpose() * D - Matrix3::Identity();
  Eigen::Map<Matrix3>(start.data()) = D;
  Eigen::Map<Matrix3>(start.data() + 9) = -0.5 * (D * E);
}

void RigidBody::increment_from(const MotionStart& start, const Matrix3& dQ, const Vector3& dx,
                               VectorOut dq) const {
  const Eigen::Map<const Matrix3> D(start.data()), C(start.data() + 9);
  dq.segment<3>(0) = dx;
  Eigen::Map<Matrix3>(dq.data() + 3) = dQ * D + C + dQ * C;
}

Vector RigidBody::coordinates(const Pose& X_WB) const {
  Vector q(12);
  q.head<3>() = X_WB.p_WBo + X_WB.R_WB * c_;
  for (int k = 0; k < 3; ++k) q.segment<3>(3 + 3 * k) = X_WB.R_WB.col(k);
  return q;
}

Vector RigidBody::rates(const Pose& X_WB, const Vector3& v_WBo, const Vector3& w_WB) const {
  Vector v(12);
  v.head<3>() = v_WBo + w_WB.cross(X_WB.R_WB * c_);
  for (int k = 0; k < 3; ++k) v.segment<3>(3 + 3 * k) = w_WB.cross(X_WB.R_WB.col(k));
  return v;
}

Matrix3 RigidBody::orientation(const VectorView& q) {
  Matrix3 R;
  for (int k = 0; k < 3; ++k) R.col(k) = block(q, k + 1);
  return R;
}

Vector3 RigidBody::origin_position(const VectorView& q) const {
  return block(q, 0) - orientation(q) * c_;
}

Vector3 RigidBody::origin_velocity(const VectorView& v) const {
  return block(v, 0) - orientation(v) * c_;
}

Vector3 RigidBody::angular_velocity(const VectorView& q, const VectorView& v) {
  Vector3 w = Vector3::Zero();
  for (int k = 1; k <= 3; ++k) w += block(q, k).cross(block(v, k));
  return 0.5 * w;
}

Vector3 RigidBody::angular_momentum(const VectorView& q, const VectorView& v) const {
  Vector3 L = mass_ * Vector3(block(q, 0)).cross(Vector3(block(v, 0)));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      L += E_(i, j) * Vector3(block(q, i + 1)).cross(Vector3(block(v, j + 1)));
  return L;
}

namespace {

// The inertia tensor: {ixx, iyy, izz, ixy, ixz, iyz} (the tensor's entries,
// as URDF gives them) or a symmetric 3x3 list.
Matrix3 read_inertia(const YamlField& field) {
  if (field.is_list()) return read_matrix3(field);
  if (!field.is_map())
    field.fail("expected {ixx, iyy, izz, ixy, ixz, iyz} or a 3x3 matrix, got " + field.describe());
  YamlMap m = field.map();
  const double ixx = m.required("ixx").number();
  const double iyy = m.required("iyy").number();
  const double izz = m.required("izz").number();
  auto entry = [&m](const char* key) {
    auto f = m.optional(key);
    return f ? f->number() : 0.0;
  };
  const double ixy = entry("ixy"), ixz = entry("ixz"), iyz = entry("iyz");
  m.finish();
  Matrix3 J;
  J << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return J;
}

BuiltBody build_rigid_body(YamlMap& node, const std::string& name, const BuildContext&) {
  const double mass = node.required("mass").positive_number();  // kg
  Vector3 c = Vector3::Zero();                                  // body frame, m
  if (auto f = node.optional("centre_of_mass")) c = f->vector3();
  const YamlField inertia_field = node.required("inertia");
  Matrix3 J = read_inertia(inertia_field);  // kg m^2, in the axes below
  // The axes the tensor is given in, as columns in body axes (a CAD tool's
  // principal axes, say): J in body axes is R J R^T.
  if (auto f = node.optional("inertia_axes")) {
    const Matrix3 R = read_orientation(*f);
    J = R * J * R.transpose();
  }
  InertiaReference about = InertiaReference::CentreOfMass;
  if (auto f = node.optional("inertia_about"))
    if (f->choice({"centre_of_mass", "body_origin"}) == "body_origin")
      about = InertiaReference::BodyOrigin;

  Pose X_WB;
  std::vector<std::optional<FieldLocation>> p_marks(3), v_marks(3);
  read_initial_vector3(node.required("position"), X_WB.p_WBo, p_marks);  // m, world
  if (auto f = node.optional("orientation")) X_WB.R_WB = read_orientation(*f);
  Vector3 v_WBo = Vector3::Zero();  // m/s, world, of the body frame origin
  if (auto f = node.optional("velocity")) read_initial_vector3(*f, v_WBo, v_marks);
  Vector3 w_WB = Vector3::Zero();  // rad/s, world
  if (auto f = node.optional("angular_velocity")) w_WB = f->vector3();

  auto body = std::make_unique<RigidBody>(name, mass, c, J, about);
  body->set_initial_pose(X_WB);
  BuiltBody out;
  out.position = body->coordinates(X_WB);
  out.velocity = body->rates(X_WB, v_WBo, w_WB);
  out.position_free.resize(12);
  out.velocity_free.resize(12);
  // phi = p + R c and dphi/dt = v + w x R c: a free entry of the origin's
  // position or velocity is the same entry of phi or dphi/dt.
  for (std::size_t i = 0; i < 3; ++i) {
    out.position_free[i] = p_marks[i];
    out.velocity_free[i] = v_marks[i];
  }
  out.body = std::move(body);
  return out;
}

}  // namespace

}  // namespace hamilton

HAMILTON_COMPONENT_TYPE(body, rigid_body) {
  using namespace hamilton;
  ComponentType t;
  t.summary =
      "a rigid body in directors: 12 coordinates (centre of mass, three body axes), "
      "6 orthonormality rows";
  t.fields = {
      {"name", "", "", "the body's name, used by joints and effects"},
      {"mass", "kg", "", "positive"},
      {"inertia", "kg m^2", "", "{ixx, iyy, izz, ixy, ixz, iyz} or a 3x3 matrix"},
      {"inertia_about", "", "centre_of_mass", "centre_of_mass or body_origin"},
      {"inertia_axes", "rad", "body axes", "orientation of the axes the inertia is given in"},
      {"centre_of_mass", "m", "[0, 0, 0]", "in the body frame"},
      {"position", "m", "", "initial body frame origin in world; an entry may be 'free'"},
      {"orientation", "rad", "identity",
       "{rpy: [3]} | {axis_angle: {axis, angle}} | {matrix: 3x3}"},
      {"velocity", "m/s", "[0, 0, 0]", "of the body frame origin, world; an entry may be 'free'"},
      {"angular_velocity", "rad/s", "[0, 0, 0]", "world"},
  };
  t.build_body = build_rigid_body;
  t.conformance = ConformanceFixture{
      {true, true, 0},
      {{"a tilted, spinning body",
        "bodies:\n"
        "  - {name: tested, type: rigid_body, mass: 1.3, centre_of_mass: [0.1, -0.05, 0.2],\n"
        "     inertia: {ixx: 0.4, iyy: 0.3, izz: 0.2, ixy: 0.01}, position: [0.2, 0.1, -0.3],\n"
        "     orientation: {rpy: [0.3, -0.7, 1.1]}, angular_velocity: [1, -2, 0.5]}\n"}}};
  return t;
}
