#include "hamilton/reduced_scheme.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/logging.hpp"
#include "hamilton/null_space.hpp"
#include "hamilton/redundancy.hpp"
#include "hamilton/rotation.hpp"
#include "mass_blocks.hpp"
#include "newton_step_report.hpp"
#include "tree_recursion.hpp"

namespace hamilton {

namespace {

// A body's null-space block: coordinates (at most 12, a rigid body) x twist.
using BodyBlock = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 12, 6>;
// Tangent columns up to which the dense reduced matrix T^T (K T) is formed
// coefficient by coefficient (callgrind: 3-4x fewer instructions than
// Eigen's GEMM on the UR5's 6 and the Panda's 9; at the 200-rod chain's
// 200 GEMM's blocking wins).
constexpr Index kCoefficientProductLimit = 16;

// A component Hessian's block of two rigid bodies, in place in the Hessian.
using HessianBlock12 = Eigen::Map<const Eigen::Matrix<double, 12, 12>, 0, Eigen::OuterStride<>>;

HessianBlock12 hessian_block(const MatrixView& H, Index row, Index col) {
  return HessianBlock12(H.data() + col * H.outerStride() + row,
                        Eigen::OuterStride<>(H.outerStride()));
}

// Y.col(j) += scale H X.col(j) for j < cols, as sums of H's columns (12
// contiguous entries): Eigen sends a strided 12 x 12 block's products to its
// general kernels or to unvectorized loops, 2-3x the instructions.
template <class In, class Out>
void add_block_product(const HessianBlock12& H, const In& X, Index cols, double scale, Out&& Y) {
  for (Index j = 0; j < cols; ++j) {
    Eigen::Matrix<double, 12, 1> acc = H.col(0) * X(0, j);
    for (int c = 1; c < 12; ++c) acc += H.col(c) * X(c, j);
    Y.col(j) += scale * acc;
  }
}

// An element's local coordinates of x: a view of x's own run where they are
// one (no copy), else gathered into buf.
VectorView local_coordinates(const Element& e, const Vector& x, Vector& buf) {
  const Index kl = e.local_size();
  if (const int o = e.contiguous_start(); o >= 0) return x.segment(o, kl);
  gather(e, x, buf.head(kl));
  return buf.head(kl);
}

// A joint can be a tree edge when it supplies the piece, is quadratic (so
// its discrete gradient is G(qm), which P(qm) annihilates) or supplies the
// null space of its discrete gradient, and joins rigid bodies (twist 6) or
// the world.
bool tree_eligible(const Constraint& c) {
  const TreeJoint* tj = tree_joint_of(c);
  if (!tj || !(c.is_quadratic() || tj->has_discrete_twist())) return false;
  for (int side = 0; side < 2; ++side)
    if (const Body* b = tj->side_body(side)) {
      const MovableBody* mb = movable_body_of(*b);
      if (!mb || mb->twist_count() != 6) return false;
    }
  return true;
}

}  // namespace

std::string reduced_not_applicable(const System& system) {
  for (const auto& b : system.bodies())
    if (!movable_body_of(*b))
      return "body '" + b->name() + "' (" + std::string(b->type()) +
             ") has no rigid-motion piece (null_space.hpp)";
  // Contacts and limits switch rows on and off inside a step (contact_scheme.hpp).
  if (system.unilateral_row_count() > 0)
    return "contacts and joint limits run on the augmented step";
  for (std::size_t c = 0; c < system.internal_constraint_count(); ++c)
    if (!system.constraints()[c]->is_quadratic())
      return "the rows '" + system.constraints()[c]->name() + "' are not quadratic";
  return {};
}

// The spanning forest of the bodies and the tree joints, its unknowns, and
// the two maps the step needs: the reparametrization and the null-space
// matrix. Nodes are in topological order (a parent before its children);
// a node's own unknowns follow its ancestors', so its twist depends only on
// the columns before its own end.
class ReducedScheme::Plan {
 public:
  struct Node {
    const Body* body;
    const MovableBody* mb;
    int twist;   // 6 or 3
    int offset;  // global coordinates [offset, offset + coords)
    int coords;
    int parent;               // node index; -1: the world or a free root
    const Constraint* joint;  // the tree edge to the parent; nullptr for a free root
    const TreeJoint* tj;
    bool child_is_B;   // the node's body is side B of its joint
    bool discrete;     // the joint's rows are not quadratic (discrete_relative_twist)
    int first, count;  // its own unknowns
    int wrow;          // its twist's first row
  };

  explicit Plan(const System& system) : coordinates_(system.coordinate_count()) {
    const auto& bodies = system.bodies();
    std::unordered_map<const Body*, int> body_index;
    for (std::size_t i = 0; i < bodies.size(); ++i) body_index[bodies[i].get()] = int(i);
    node_of_body_.assign(bodies.size(), -1);
    const auto& cons = system.constraints();
    std::vector<bool> used(cons.size(), false), eligible(cons.size(), false);
    for (std::size_t c = system.internal_constraint_count(); c < cons.size(); ++c)
      eligible[c] = tree_eligible(*cons[c]);
    auto placed = [&](const Body* b) {
      return !b || node_of_body_[std::size_t(body_index[b])] >= 0;
    };
    auto add_node = [&](const Body* b, int parent, const Constraint* joint, bool child_is_B) {
      Node nd{};
      nd.body = b;
      nd.mb = movable_body_of(*b);
      nd.twist = nd.mb->twist_count();
      nd.offset = b->offset();
      nd.coords = b->coordinate_count();
      if (nd.coords > BodyBlock::MaxRowsAtCompileTime)
        throw std::logic_error("reduced step: a movable body of more than 12 coordinates");
      nd.parent = parent;
      nd.joint = joint;
      nd.tj = joint ? tree_joint_of(*joint) : nullptr;
      nd.child_is_B = child_is_B;
      nd.discrete = joint && !joint->is_quadratic();
      nd.first = k_;
      nd.count = joint ? nd.tj->tree_coordinate_count() : nd.twist;
      nd.wrow = twist_rows_;
      k_ += nd.count;
      twist_rows_ += nd.twist;
      node_of_body_[std::size_t(body_index[b])] = int(nodes_.size());
      nodes_.push_back(nd);
    };
    std::size_t next_free = 0;
    while (nodes_.size() < bodies.size()) {
      bool grew = true;
      while (grew) {
        grew = false;
        for (std::size_t c = 0; c < cons.size(); ++c) {
          if (!eligible[c] || used[c]) continue;
          const TreeJoint* tj = tree_joint_of(*cons[c]);
          const Body* A = tj->side_body(0);
          const Body* B = tj->side_body(1);
          const bool pa = placed(A), pb = placed(B);
          if (pa == pb) continue;
          const Body* parent = pa ? A : B;
          const Body* child = pa ? B : A;
          add_node(child, parent ? node_of_body_[std::size_t(body_index[parent])] : -1,
                   cons[c].get(), pa);
          used[c] = true;
          grew = true;
        }
      }
      // What the tree does not reach from the world (or from earlier roots) is a free root.
      while (next_free < bodies.size() && node_of_body_[next_free] >= 0) ++next_free;
      if (next_free < bodies.size()) add_node(bodies[next_free].get(), -1, nullptr, true);
    }
    // Eliminated: every body's own rows and the tree joints; the rest are cut.
    for (std::size_t c = 0; c < cons.size(); ++c) {
      const bool eliminated = c < system.internal_constraint_count() || used[c];
      auto& list = eliminated ? eliminated_ : cut_;
      list.push_back(int(c));
      if (eliminated)
        for (int r = 0; r < cons[c]->rows(); ++r)
          eliminated_rows_.push_back(system.row_offset(c) + r);
    }
    dQ_.assign(nodes_.size(), Matrix3::Zero());
    int max_local = 1;
    for (const auto& c : cons) max_local = std::max(max_local, c->local_size());
    ql_.resize(max_local);
    ql2_.resize(max_local);
    ql3_.resize(max_local);
    // The frame maps' constants (their origins at zero coordinates; world frames').
    const Vector zero = Vector::Zero(max_local);
    origin_constant_.resize(nodes_.size());
    for (std::size_t i = 0; i < nodes_.size(); ++i)
      if (nodes_[i].joint)
        nodes_[i].tj->frame_origins(zero.head(nodes_[i].joint->local_size()),
                                    origin_constant_[i].first, origin_constant_[i].second);
    int max_k = 1;
    for (const Node& nd : nodes_) max_k = std::max(max_k, nd.count);
    S_.resize(3, max_k);
    Unu_.resize(3, max_k);
    for (const Node& nd : nodes_) {
      topology_.parent.push_back(nd.parent);
      topology_.first.push_back(nd.first);
      topology_.count.push_back(nd.count);
    }
    topology_.unknowns = k_;
    scratch_.resize(topology_);
  }

  int unknowns() const { return k_; }
  int twist_rows() const { return twist_rows_; }
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<int>& cut() const { return cut_; }
  const std::vector<int>& eliminated() const { return eliminated_; }
  const std::vector<int>& eliminated_rows() const { return eliminated_rows_; }
  int free_roots() const {
    int r = 0;
    for (const Node& nd : nodes_) r += nd.joint ? 0 : 1;
    return r;
  }

  /// What increment() reads from its base q0, by node: the joint's
  /// (TreeJoint::motion_start()) and the body's (MovableBody::increment_start()).
  struct Start {
    std::vector<MotionStart> joint, body;
  };

  // The start at q0, once per base: a step's evaluations all move from one.
  void start(const Vector& q0, Start& s) const {
    s.joint.resize(nodes_.size());
    s.body.resize(nodes_.size());
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const Node& nd = nodes_[i];
      nd.mb->increment_start(q0.segment(nd.offset, nd.coords), s.body[i]);
      if (!nd.joint) continue;
      auto q_old = ql_.head(nd.joint->local_size());
      gather(*nd.joint, q0, q_old);
      nd.tj->motion_start(q_old, s.joint[i]);
    }
  }

  // dq: the increment from q0 (constraints holding) that the tree
  // increments `delta` make: roots move by (dx, exp(theta)), each child by
  // its joint's relative motion from its parent's. In increments throughout
  // (dQ = Q - I), so dq is accurate to its own size.
  void increment(const Vector& q0, const VectorView& delta, Vector& dq) const {
    start(q0, start_);
    increment(start_, delta, dq);
  }

  // The same from q0's start(): `s`.
  void increment(const Start& s, const VectorView& delta, Vector& dq) const {
    dq.setZero();
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const Node& nd = nodes_[i];
      auto dseg = dq.segment(nd.offset, nd.coords);
      if (!nd.joint) {
        dQ_[i] = nd.twist == 6 ? rotation_exp_increment(delta.segment<3>(nd.first + 3))
                               : Matrix3::Zero();
        nd.mb->increment_from(s.body[i], dQ_[i], delta.segment<3>(nd.first), dseg);
        continue;
      }
      const Constraint& joint = *nd.joint;
      const int kl = joint.local_size();
      const MotionStart& js = s.joint[i];
      const Matrix3 dQP = nd.parent >= 0 ? dQ_[std::size_t(nd.parent)] : Matrix3::Zero();
      const auto nu = delta.segment(nd.first, nd.count);
      Matrix3 dR;
      Vector3 ds;
      if (nd.child_is_B) {  // Q_B = Q_A R
        nd.tj->relative_motion_from(js, dQP, nu, dR, ds);
        dQ_[i] = dQP + dR + dQP * dR;
      } else {  // the child A turns by Q_B R^T
        nd.tj->relative_motion_from(js, Matrix3::Zero(), nu, dR, ds);
        dQ_[i] = dQP + dR.transpose() + dQP * dR.transpose();
        nd.tj->relative_motion_from(js, dQ_[i], nu, dR, ds);
      }
      nd.mb->increment_from(s.body[i], dQ_[i], Vector3::Zero(), dseg);
      // The frame origins' increments (the maps are linear in a body's
      // coordinates; a world frame's constant cancels), the child's centre
      // still unmoved: move it so that p_M - p_F changes by ds.
      auto dl = ql2_.head(kl);
      gather(joint, dq, dl);
      Vector3 dF, dM;
      nd.tj->frame_origins(dl, dF, dM);
      dF -= origin_constant_[i].first;
      dM -= origin_constant_[i].second;
      // (The centre, the first three coordinates, moves by dx alone: the
      // directors' increments above stand.)
      dseg.head<3>() = nd.child_is_B ? Vector3(dF + ds - dM) : Vector3(dM - ds - dF);
    }
  }

  // Every node's twist map at q (tree_recursion.hpp): t = Phi t_parent + Psi nu.
  // With the step ends q1, q2 (q their midpoint), that of the discrete
  // gradient: a joint whose rows are not quadratic then gives its discrete
  // null space.
  void maps(const Vector& q, TreeMaps& out, const Vector* q1 = nullptr,
            const Vector* q2 = nullptr) const {
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const Node& nd = nodes_[i];
      TwistMap& Psi = out.Psi[i];
      Matrix3& X = out.X[i];
      if (!nd.joint) {
        Psi.setZero();
        Psi.topLeftCorner(nd.twist, nd.twist).setIdentity();
        X.setZero();
        continue;
      }
      const Constraint& joint = *nd.joint;
      const VectorView ql = local_coordinates(joint, q, ql_);
      auto S = S_.leftCols(nd.count);
      auto Unu = Unu_.leftCols(nd.count);
      Matrix3 Uw;
      if (nd.discrete && q1) {
        const VectorView q1l = local_coordinates(joint, *q1, ql2_);
        const VectorView q2l = local_coordinates(joint, *q2, ql3_);
        nd.tj->discrete_relative_twist(q1l, q2l, S, Uw, Unu);
      } else {
        nd.tj->relative_twist(ql, S, Uw, Unu);
      }
      Vector3 pF, pM;
      nd.tj->frame_origins(ql, pF, pM);
      const Vector3 c_child = q.segment<3>(nd.offset);
      const Vector3 c_parent = nd.parent >= 0
                                   ? Vector3(q.segment<3>(nodes_[std::size_t(nd.parent)].offset))
                                   : Vector3::Zero();
      if (nd.child_is_B) {
        // w_B = w_A + S nu; dp_F = v_A - [a_A] w_A; dp_M = dp_F + U_w w_A + U_nu nu;
        // v_B = dp_M + [a_B] w_B.
        const Matrix3 Y = cross_matrix(pM - c_child);
        X = Uw - cross_matrix(pF - c_parent) + Y;
        Psi.topRows<3>() = Unu;
        Psi.topRows<3>().noalias() += Y * S;
        Psi.bottomRows<3>() = S;
      } else {
        // w_A = w_B - S nu; dp_M = v_B - [a_B] w_B; dp_F = dp_M - U_w w_A - U_nu nu;
        // v_A = dp_F + [a_A] w_A.
        const Matrix3 Y = cross_matrix(pF - c_child);
        X = Y - Uw - cross_matrix(pM - c_parent);
        const Matrix3 UY = Uw - Y;
        Psi.topRows<3>().noalias() = UY * S;
        Psi.topRows<3>() -= Unu;
        Psi.bottomRows<3>() = -S;
      }
    }
  }

  // Node i's null-space block at q, coords x 6 (a point body's last three
  // columns zero).
  void body_block(std::size_t i, const Vector& q, BodyBlock& B) const {
    const Node& nd = nodes_[i];
    B.resize(nd.coords, 6);
    if (nd.twist < 6) B.rightCols(6 - nd.twist).setZero();
    nd.mb->null_space_block(q.segment(nd.offset, nd.coords), B.leftCols(nd.twist));
  }

  // W and T for tangent(), sized and zero: the columns a node cannot reach
  // stay zero at every q, so tangent() writes only the others.
  void tangent_storage(Matrix& W, Matrix& T) const {
    W.setZero(twist_rows_, k_);
    T.setZero(coordinates_, k_);
  }

  // W (twist rows x k): every body's twist from the increments' rates; T
  // (n x k) = blockdiag(T_body(q)) W: the null-space matrix at q (at the
  // midpoint of q1, q2: that of the discrete gradient, as maps()). W and T
  // from tangent_storage(), or as a previous tangent() left them: only the
  // columns each node reaches are written.
  void tangent(const Vector& q, Matrix& W, Matrix& T, const Vector* q1 = nullptr,
               const Vector* q2 = nullptr) const {
    maps(q, scratch_, q1, q2);
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const Node& nd = nodes_[i];
      const Index r = nd.wrow;
      const Index cols = nd.first + nd.count;  // the columns it can depend on
      if (nd.parent >= 0) {
        const Index pr = nodes_[std::size_t(nd.parent)].wrow;
        const Matrix3& X = scratch_.X[i];
        // (column by column in fixed sizes: Eigen's products of run-time
        // blocks this small cost more than their arithmetic)
        for (Index j = 0; j < cols; ++j) {
          const Vector3 w = W.col(j).segment<3>(pr + 3);
          W.col(j).segment<3>(r) = W.col(j).segment<3>(pr) + X * w;
          W.col(j).segment<3>(r + 3) = w;
        }
        W.block(r, nd.first, nd.twist, nd.count) += scratch_.Psi[i].topRows(nd.twist);
      } else {
        // (a root's columns before its own are zero: tangent_storage())
        W.block(r, nd.first, nd.twist, nd.count) = scratch_.Psi[i].topRows(nd.twist);
      }
      // (by the body's own product: a rigid body's block is mostly zeros)
      auto Tb = T.block(nd.offset, 0, nd.coords, cols);
      nd.mb->null_space_times(q.segment(nd.offset, nd.coords), W.block(r, 0, nd.twist, cols), Tb);
    }
  }

  const TreeTopology& topology() const { return topology_; }

 private:
  std::vector<Node> nodes_;

  std::vector<int> node_of_body_;
  std::vector<int> cut_, eliminated_, eliminated_rows_;
  int coordinates_;
  int k_ = 0, twist_rows_ = 0;
  // Workspace (the maps are const, their scratch is not: one scheme, one thread).
  mutable std::vector<Matrix3> dQ_;
  mutable Vector ql_, ql2_, ql3_;
  mutable Start start_;  // increment()'s from q0
  std::vector<std::pair<Vector3, Vector3>> origin_constant_;
  mutable Matrix S_, Unu_;
  mutable TreeMaps scratch_;
  TreeTopology topology_;
};

// The reduced step equations: unknowns y = (delta, mu_C), delta the tree
// increments from the step's base configuration (the predictor), rows
// P(qm)^T (R_D + Gd_C^T mu_C) and g_C(q2).
class ReducedScheme::Problem final : public NewtonProblem {
 public:
  Problem(const System& system, const Plan& plan, std::vector<int> cut_rows, bool exact_jacobian,
          bool tree)
      : sys_(system),
        plan_(plan),
        n_(system.coordinate_count()),
        k_(plan.unknowns()),
        cut_rows_(std::move(cut_rows)),
        y_of_row_(std::size_t(system.constraint_count()), -1),
        exact_jacobian_(exact_jacobian),
        tree_(tree) {
    for (std::size_t i = 0; i < cut_rows_.size(); ++i)
      y_of_row_[std::size_t(cut_rows_[i])] = k_ + int(i);
    size_ = k_ + int(cut_rows_.size());
    R_rec_.resize(size_);
    S_rec_.resize(size_);
    for (const auto& b : system.bodies())
      mass_scale_ = std::max(mass_scale_, b->mass_matrix().diagonal().maxCoeff());
    int max_local = 1, max_rows = 1;
    auto grow = [&](const Element& e) { max_local = std::max(max_local, e.local_size()); };
    for (const auto& p : system.potentials()) grow(*p);
    for (const auto& f : system.forces()) grow(*f);
    for (int c : plan.cut()) {
      grow(*system.constraints()[std::size_t(c)]);
      max_rows = std::max(max_rows, system.constraints()[std::size_t(c)]->rows());
    }
    for (int c : plan.eliminated()) {
      grow(*system.constraints()[std::size_t(c)]);
      max_rows = std::max(max_rows, system.constraints()[std::size_t(c)]->rows());
    }
    for (const auto& b : system.bodies()) max_local = std::max(max_local, b->coordinate_count());
    a_.resize(max_local);
    b_.resize(max_local);
    c_.resize(max_local);
    mu_.resize(max_rows);
    g_.resize(max_rows);
    Gd_.resize(max_rows, max_local);
    G_.resize(max_rows, max_local);
    H_.resize(max_local, max_local);
    H2_.resize(max_local, max_local);
    reach_.assign(std::size_t(n_), 0);
    for (const auto& nd : plan.nodes()) reach_[std::size_t(nd.offset)] = nd.first + nd.count;
    q2_.resize(n_);
    qm_.resize(n_);
    vm_.resize(n_);
    dq_.resize(n_);
    RD_.resize(n_);
    SD_.resize(n_);
    base_.resize(n_);
    dq_base_.resize(n_);
    dD_.resize(n_);
    if (tree_) {
      set_up_tree();
    } else {
      plan.tangent_storage(Wm_, Tm_);
      plan.tangent_storage(W2_, T2_);
      KT_.resize(n_, k_);
      X_.resize(max_local, k_);
      Y_.resize(max_local, k_);
    }
    int first = 0;
    for (int c : plan.eliminated()) {
      eliminated_first_.push_back(first);
      first += system.constraints()[std::size_t(c)]->rows();
    }
    lambda_E_ = Vector::Zero(first);
    for (const auto& nd : plan.nodes()) {
      for (std::size_t e = 0; e < plan.eliminated().size(); ++e) {
        const Constraint& con = *system.constraints()[std::size_t(plan.eliminated()[e])];
        if (&con == nd.joint) joint_of_node_.push_back(int(e));
      }
      if (!nd.joint) joint_of_node_.push_back(-1);
      int own = -1;
      for (std::size_t e = 0; e < system.internal_constraint_count(); ++e)
        if (system.constraints()[e]->bodies()[0] == nd.body)
          for (std::size_t x = 0; x < plan.eliminated().size(); ++x)
            if (plan.eliminated()[x] == int(e)) own = int(x);
      internal_of_node_.push_back(own);
    }
    for (const auto& b : system.bodies()) mass_.emplace_back(b->mass_matrix());
    hv_.resize(n_);
    Racc_.resize(n_);
    A_.resize(12, 12);
    x_.resize(12);
  }

  int size() const { return size_; }
  /// The eliminated rows' Hessians in Newton's matrix (with
  /// eliminated_multipliers()); switched on by the step where leaving them
  /// out converges too slowly.
  bool exact_jacobian() const { return exact_jacobian_; }
  void set_exact_jacobian(bool on) { exact_jacobian_ = on; }
  int y_of_row(int r) const { return y_of_row_[std::size_t(r)]; }
  const std::vector<int>& cut_rows() const { return cut_rows_; }
  /// The step's base configuration (the predictor's) and its increment from q1.
  Vector& base() {
    base_started_ = false;  // (written through this: its start is taken again)
    return base_;
  }
  Vector& base_increment() { return dq_base_; }
  /// q2 - q1 at the last evaluation.
  const Vector& increment() const { return dq_; }
  /// lambda of the eliminated rows (Plan::eliminated_rows() order): the
  /// Jacobian's estimate, the recovery's result.
  Vector& eliminated_multipliers() { return lambda_E_; }
  const Vector& q2() const { return q2_; }
  const Vector& momentum_residual() const { return RD_; }

  void set_step(double t1, double h, const Vector& q1, const Vector& v1, double increment_scale) {
    t1_ = t1;
    h_ = h;
    q1_ = &q1;
    v1_ = &v1;
    hv_ = h * v1;
    q1_scale_ = q1.cwiseAbs().maxCoeff();
    increment_scale_ = increment_scale;
  }

  // q2 from y, then R_D + Gd_C^T mu (into RD_) and the cut rows; with
  // `with_rows`, the reduced rows into R, S too.
  void evaluate(const Vector& y, Vector& R, Vector& S, JacobianMatrix* J) override {
    evaluate_rows(y, R, S, J, true);
  }

  // With `reduced` false, only q2 and R_D + Gd_C^T mu_C (RD_): what the
  // multiplier recovery needs.
  void evaluate_rows(const Vector& y, Vector& R, Vector& S, JacobianMatrix* J, bool reduced) {
    const Vector& q1 = *q1_;
    const double h = h_;
    const double c = 0.5 * h * h;
    const double tm = t1_ + 0.5 * h;
    const double t2 = t1_ + h;
    plan_.increment(base_start(), y.head(k_), dD_);
    q2_ = base_ + dD_;
    dq_ = dq_base_ + dD_;
    qm_ = q1 + 0.5 * dq_;
    R.setZero();
    S.setZero();
    const bool jac = J != nullptr;
    if (tree_ && reduced) {
      plan_.maps(qm_, maps_m_, &q1, &q2_);
      for (std::size_t i = 0; i < Bm_.size(); ++i) plan_.body_block(i, qm_, Bm_[i]);
    }
    if (jac && tree_) {
      plan_.maps(q2_, maps_2_);
      for (std::size_t i = 0; i < B2_.size(); ++i) plan_.body_block(i, q2_, B2_[i]);
      fact_->set_zero();
      for (Matrix6& E : extra_) E.setZero();
    } else if (jac) {
      plan_.tangent(q2_, W2_, T2_);
      KT_.setZero();
    }
    for (std::size_t bi = 0; bi < sys_.bodies().size(); ++bi) {
      const Body& b = *sys_.bodies()[bi];
      const int o = b.offset(), nc = b.coordinate_count();
      const MassBlocks& M = mass_[bi];
      // M (dq - h v1) over M's non-zero blocks (a director mass matrix is
      // mostly zeros): the first term of every row (the bodies' coordinates
      // are all the coordinates), so R_D needs no zeroing first.
      M.set_rows(dq_.segment(o, nc), hv_.segment(o, nc), RD_.segment(o, nc), SD_.segment(o, nc));
      if (jac && tree_) {
        const std::size_t nd = std::size_t(node_of_dof_[std::size_t(o)]);
        MB_.resize(nc, 6);
        M.times(B2_[nd], MB_);
        if (nc == 12) {  // a rigid body: fixed sizes
          const Eigen::Map<const Eigen::Matrix<double, 12, 6>> Bm(Bm_[nd].data()), MB2(MB_.data());
          // (coefficient-based: Eigen sends products of these sizes to its general GEMM)
          fact_->diagonal(int(nd)) += Bm.transpose().lazyProduct(MB2);
        } else {
          fact_->diagonal(int(nd)).noalias() += Bm_[nd].transpose() * MB_;
        }
      } else if (jac) {  // K T2's mass part, over M's non-zero blocks and the
        // columns the body reaches (T2's others are zero on its rows)
        M.add_times(o, T2_, reach_[std::size_t(o)], KT_);
      }
    }
    for (std::size_t pi = 0; pi < sys_.potentials().size(); ++pi) {
      const auto& p = sys_.potentials()[pi];
      const int kl = p->local_size();
      const VectorView q1l = local_coordinates(*p, q1, a_), q2l = local_coordinates(*p, q2_, b_);
      auto dV = c_.head(kl);
      p->discrete_gradient(q1l, q2l, dV);
      scatter(p->dofs(), dV, c);
      if (jac && !p->has_zero_hessian()) {
        auto H = H_.topLeftCorner(kl, kl);
        p->discrete_gradient_derivative(q1l, q2l, H);
        add_hessian(potential_cp_, pi, *p, H, c);
      }
    }
    if (!sys_.forces().empty()) vm_ = dq_ / h;
    for (std::size_t fi = 0; fi < sys_.forces().size(); ++fi) {
      const auto& f = sys_.forces()[fi];
      const int kl = f->local_size();
      const VectorView qml = local_coordinates(*f, qm_, a_), vml = local_coordinates(*f, vm_, b_);
      auto Q = c_.head(kl);
      // d Q(qm, vm)/d q2 = dQ/dq / 2 + dQ/dv / h, times -(h^2/2): by the
      // force's product with the tangent where it has one (dense path),
      // from the same evaluation as Q.
      const bool product = jac && f->has_jacobians_times();
      auto times = [&](const MatrixView& X, MatrixOut Y) {
        f->evaluate_with_jacobians_times(qml, vml, tm, Q, -0.5 * c, -c / h, X, Y);
      };
      if (product && tree_)
        add_coupling_product(force_cp_[fi], kl, times);
      else if (product)
        add_tangent_product(*f, times);
      else
        f->evaluate(qml, vml, tm, Q);
      scatter(f->dofs(), Q, -c);
      if (jac && !product) {
        auto dQq = H_.topLeftCorner(kl, kl), dQv = H2_.topLeftCorner(kl, kl);
        f->jacobians(qml, vml, tm, dQq, dQv);
        dQq = -0.5 * c * dQq - (c / h) * dQv;  // d Q(qm, vm)/d q2, times -(h^2/2)
        add_hessian(force_cp_, fi, *f, dQq, 1.0);
      }
    }
    // d/dq2 of P(qm)^T R_D: with R_D = -Gd_E^T mu_E at the solution and
    // P^T G_E^T = 0 at every q, it is P^T (K + d(Gd_E^T mu_E)/dq2) T2: the
    // eliminated rows' Hessians with the multipliers of the last step
    // (docs/theory.md, reduced unknowns: Newton).
    if (jac && exact_jacobian_)
      for (std::size_t e = 0; e < plan_.eliminated().size(); ++e) {
        const Constraint& con = *sys_.constraints()[std::size_t(plan_.eliminated()[e])];
        const int kl = con.local_size(), r = con.rows();
        const VectorView q1l = local_coordinates(con, q1, a_),
                         q2l = local_coordinates(con, q2_, b_);
        auto H = H_.topLeftCorner(kl, kl);
        con.discrete_gradient_derivative(q1l, q2l, tm, lambda_E_.segment(eliminated_first_[e], r),
                                         H);
        add_hessian(constraint_cp_, std::size_t(plan_.eliminated()[e]), con, H, c);
      }
    // The midpoint null-space matrix: the reduced rows are Tm^T (...).
    if (reduced && !tree_) plan_.tangent(qm_, Wm_, Tm_, &q1, &q2_);
    double* values = jac ? J->values() : nullptr;
    for (int ci : plan_.cut()) {
      const Constraint& con = *sys_.constraints()[std::size_t(ci)];
      const int kl = con.local_size(), r = con.rows();
      const int row0 = sys_.row_offset(std::size_t(ci));
      const VectorView q1l = local_coordinates(con, q1, a_), q2l = local_coordinates(con, q2_, b_);
      auto mu = mu_.head(r), g = g_.head(r);
      auto Gd = Gd_.topLeftCorner(r, kl), G = G_.topLeftCorner(r, kl);
      for (int i = 0; i < r; ++i) {
        const int yr = y_of_row(row0 + i);
        mu[i] = yr >= 0 ? y[yr] : 0.0;
      }
      con.discrete_gradient(q1l, q2l, tm, Gd);
      const auto& dofs = con.dofs();
      for (int j = 0; j < kl; ++j) {
        double f = 0.0, s = 0.0;
        for (int i = 0; i < r; ++i) {
          f += Gd(i, j) * mu[i];
          s += std::abs(Gd(i, j) * mu[i]);
        }
        RD_[dofs[std::size_t(j)]] += f;
        SD_[dofs[std::size_t(j)]] += s;
      }
      if (!reduced) continue;
      con.evaluate(q2l, t2, g);
      con.jacobian(q2l, t2, G);
      for (int i = 0; i < r; ++i) {
        const int yr = y_of_row(row0 + i);
        if (yr < 0) continue;
        R[yr] = g[i];
        // Its constants too: sum |G q| alone vanishes where the coordinates do.
        double s = std::abs(g[i]) + con.constant_terms(i);
        for (int j = 0; j < kl; ++j) s += std::abs(G(i, j) * q2l[j]);
        S[yr] = s;
      }
      if (jac && !tree_ && con.has_discrete_gradient_derivative_times()) {
        add_tangent_product(con, [&](const MatrixView& X, MatrixOut Y) {
          con.add_discrete_gradient_derivative_times(q1l, q2l, tm, mu, X, Y);
        });
      } else if (jac) {
        auto H = H_.topLeftCorner(kl, kl);
        con.discrete_gradient_derivative(q1l, q2l, tm, mu, H);
        add_hessian(constraint_cp_, std::size_t(ci), con, H, 1.0);
      }
      if (jac) {
        if (tree_) {
          cut_border(constraint_cp_[std::size_t(ci)], row0, r, Gd, G);
          continue;
        }
        Eigen::Map<Matrix> Jd(values, size_, size_);
        for (int i = 0; i < r; ++i) {
          const int yr = y_of_row(row0 + i);
          if (yr < 0) continue;
          for (int j = 0; j < kl; ++j) {
            const int gj = dofs[std::size_t(j)];
            const double gd = Gd(i, j), gq = G(i, j);
            if (gd != 0.0) Jd.col(yr).head(k_) += gd * Tm_.row(gj).transpose();
            if (gq != 0.0) Jd.row(yr).head(k_) += gq * T2_.row(gj);
          }
        }
      }
    }
    if (!reduced) return;
    if (tree_) {
      project_rows(R, S);
      if (jac) coupling_border();
      return;
    }
    // The reduced momentum rows and their term sizes; Newton's matrix Tm^T K T2.
    // (a robot's few increments: node by node over the columns each reaches,
    // Tm's other entries being zero (tangent_storage()); Eigen's GEMM packs
    // its operands, which costs more than the products; a long chain's: GEMM)
    if (k_ <= kCoefficientProductLimit) return project_by_nodes(R, S, values);
    R.head(k_).noalias() = Tm_.transpose() * RD_;
    // (vectorized column sums)
    for (Index j = 0; j < k_; ++j) S[j] = Tm_.col(j).cwiseAbs().dot(SD_);
    if (jac)
      Eigen::Map<Matrix>(values, size_, size_).topLeftCorner(k_, k_).noalias() =
          Tm_.transpose() * KT_;
  }

  // R = Tm^T R_D, S = |Tm|^T S_D and (with `values`) Newton's top-left block
  // Tm^T KT, over each node's rows and the columns it reaches.
  void project_by_nodes(Vector& R, Vector& S, double* values) {
    R.head(k_).setZero();
    S.head(k_).setZero();
    for (const auto& nd : plan_.nodes()) {
      const Index o = nd.offset, nc = nd.coords, r = nd.first + nd.count;
      if (nc == 12) {  // a rigid body: fixed sizes
        const auto rd = RD_.segment<12>(o), sd = SD_.segment<12>(o);
        for (Index i = 0; i < r; ++i) {
          const auto t = Tm_.col(i).segment<12>(o);
          R[i] += t.dot(rd);
          S[i] += t.cwiseAbs().dot(sd);
        }
      } else {
        R.head(r).noalias() += Tm_.block(o, 0, nc, r).transpose() * RD_.segment(o, nc);
        S.head(r).noalias() += Tm_.block(o, 0, nc, r).cwiseAbs().transpose() * SD_.segment(o, nc);
      }
    }
    if (!values) return;
    auto J = Eigen::Map<Matrix>(values, size_, size_).topLeftCorner(k_, k_);
    J.setZero();
    for (const auto& nd : plan_.nodes()) {
      const Index o = nd.offset, nc = nd.coords, r = nd.first + nd.count;
      if (nc == 12) {
        for (Index j = 0; j < k_; ++j) {
          const auto kt = KT_.col(j).segment<12>(o);
          for (Index i = 0; i < r; ++i) J(i, j) += Tm_.col(i).segment<12>(o).dot(kt);
        }
      } else {
        J.topRows(r).noalias() += Tm_.block(o, 0, nc, r).transpose() * KT_.middleRows(o, nc);
      }
    }
  }

  // lambda_E from the momentum rows at y: R_D = -Gd_E^T mu_E, solved body by
  // body from the leaves up. A body's 12 rows hold its own rows' and its
  // joint's multipliers (6 + rows of the joint <= 12): least squares, exact
  // when the step converged; the joint's force on the parent is then moved
  // into the parent's rows.
  // q2 and its increment at the converged y (after the polish); R_D there
  // too with `residual` (what the recovery reads).
  void finish(const Vector& y, bool residual) {
    if (residual) return evaluate_rows(y, R_rec_, S_rec_, nullptr, false);
    plan_.increment(base_start(), y.head(k_), dD_);
    q2_ = base_ + dD_;
    dq_ = dq_base_ + dD_;
  }

  // After finish().
  void recover() {
    const Vector& q1 = *q1_;
    const double tm = t1_ + 0.5 * h_;
    const double c = 0.5 * h_ * h_;
    Racc_ = RD_;
    const auto& nodes = plan_.nodes();
    for (std::size_t i = nodes.size(); i-- > 0;) {
      const auto& nd = nodes[i];
      const int own = internal_of_node_[i], jt = joint_of_node_[i];
      if (own < 0 && jt < 0) continue;
      int cols = 0;
      auto fill = [&](int e) {
        const Constraint& con =
            *sys_.constraints()[std::size_t(plan_.eliminated()[std::size_t(e)])];
        const int kl = con.local_size(), r = con.rows();
        auto q1l = a_.head(kl), q2l = b_.head(kl);
        gather(con, q1, q1l);
        gather(con, q2_, q2l);
        auto Gd = Gd_.topLeftCorner(r, kl);
        con.discrete_gradient(q1l, q2l, tm, Gd);
        for (int j = 0; j < kl; ++j) {
          const int g = con.dofs()[std::size_t(j)] - nd.offset;
          if (g >= 0 && g < nd.coords) A_.block(g, cols, 1, r) = Gd.col(j).transpose();
        }
        cols += r;
      };
      A_.topRows(nd.coords).setZero();
      if (own >= 0) fill(own);
      if (jt >= 0) fill(jt);
      // Normal equations: A has full column rank (independent rows).
      const auto A = A_.topLeftCorner(nd.coords, cols);
      N_.noalias() = A.transpose() * A;
      x_.noalias() = -A.transpose() * Racc_.segment(nd.offset, nd.coords);
      ldlt_.compute(N_);
      ldlt_.solveInPlace(x_);
      int c0 = 0;
      if (own >= 0) {
        const int r = sys_.constraints()[std::size_t(plan_.eliminated()[std::size_t(own)])]->rows();
        lambda_E_.segment(eliminated_first_[std::size_t(own)], r) = x_.head(r) / c;
        c0 = r;
      }
      if (jt >= 0) {
        const Constraint& con = *nd.joint;
        const int kl = con.local_size(), r = con.rows();
        const auto mu = x_.segment(c0, r);
        lambda_E_.segment(eliminated_first_[std::size_t(jt)], r) = mu / c;
        // Gd is still this joint's (filled last): its force on the other side.
        auto Gd = Gd_.topLeftCorner(r, kl);
        for (int j = 0; j < kl; ++j) {
          const int g = con.dofs()[std::size_t(j)];
          if (g < nd.offset || g >= nd.offset + nd.coords) Racc_[g] += Gd.col(j).dot(mu);
        }
      }
    }
  }

  void increment_floor(const Vector& y, Vector& floor) override {
    const double q_scale = q1_scale_;
    const double tiny = std::numeric_limits<double>::min();
    const double d_scale = std::max(increment_scale_, y.head(k_).cwiseAbs().maxCoeff());
    floor.head(k_).setConstant(1e-6 * d_scale + 1e-5 * q_scale + tiny);
    const Index m = size_ - k_;
    if (m > 0) {
      const double mu_scale = y.tail(m).cwiseAbs().maxCoeff();
      floor.tail(m).setConstant(1e-6 * mu_scale + 1e-5 * mass_scale_ * q_scale + tiny);
    }
  }

  // The base's Plan::start(), taken at the first evaluation from it.
  const ReducedScheme::Plan::Start& base_start() {
    if (!base_started_) plan_.start(base_, base_start_);
    base_started_ = true;
    return base_start_;
  }

  /// Newton's matrix along the tree (tree mode).
  TreeFactorization& factorization() { return *fact_; }
  /// The border the tree's factorization closes: the cut rows kept and six
  /// per body that a component couples with a body not its parent or child.
  int border_size() const { return tree_ ? int(cut_rows_.size() + 6 * border_body_.size()) : 0; }

  // The least-squares increments u of the motion dq at q: T(q)^T T(q) u =
  // T(q)^T dq, the normal matrix W^T (B^T B) W factorized along the tree.
  void tree_least_squares(const Vector& q, const Vector& dq, Vector& u) {
    plan_.maps(q, maps_1_);
    for (std::size_t i = 0; i < Bm_.size(); ++i) {
      const auto& nd = plan_.nodes()[i];
      plan_.body_block(i, q, Bm_[i]);
      if (nd.coords == 12) {  // a rigid body: fixed sizes
        const Eigen::Map<const Eigen::Matrix<double, 12, 6>> B(Bm_[i].data());
        predictor_->diagonal(int(i)) = B.transpose().lazyProduct(B);
      } else {
        predictor_->diagonal(int(i)).noalias() = Bm_[i].transpose() * Bm_[i];
      }
      wrench_[i].noalias() = Bm_[i].transpose() * dq.segment(nd.offset, nd.coords);
    }
    project_wrenches(plan_.topology(), maps_1_, wrench_, u);
    predictor_->set_maps(maps_1_, maps_1_);
    if (predictor_->factorize() == FactorStatus::Ok) {
      predictor_->solve(u, u);
    } else {
      u.setZero();  // Newton starts from q1's configuration then
    }
  }

 private:
  // A run of an element's local coordinates on one body: local [start,
  // start + len) are the body's coordinates [local, local + len).
  struct Segment {
    int start, len, node, local;
  };
  // An element's runs, and where its block of each pair of runs goes in D.
  struct Coupling {
    std::vector<Segment> segs;
    std::vector<Matrix6*> dest;  // segs x segs, row-major: (rows' run, columns' run)
  };

  void set_up_tree() {
    const auto& nodes = plan_.nodes();
    const TreeTopology& tree = plan_.topology();
    node_of_dof_.assign(std::size_t(n_), -1);
    local_of_dof_.assign(std::size_t(n_), -1);
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (int j = 0; j < nodes[i].coords; ++j) {
        node_of_dof_[std::size_t(nodes[i].offset + j)] = int(i);
        local_of_dof_[std::size_t(nodes[i].offset + j)] = j;
      }
    auto runs = [&](const std::vector<int>& dofs) {
      std::vector<Segment> segs;
      for (std::size_t j = 0; j < dofs.size(); ++j) {
        const int nd = node_of_dof_[std::size_t(dofs[j])], l = local_of_dof_[std::size_t(dofs[j])];
        if (!segs.empty()) {
          Segment& s = segs.back();
          if (s.node == nd && s.local + s.len == l && s.start + s.len == int(j)) {
            ++s.len;
            continue;
          }
        }
        segs.push_back({int(j), 1, nd, l});
      }
      return segs;
    };
    auto adjacent = [&](int a, int b) {
      return a == b || tree.parent[std::size_t(a)] == b || tree.parent[std::size_t(b)] == a;
    };
    // The components with a Hessian term, their runs, and the pairs of
    // bodies they couple that are not parent and child.
    std::map<std::pair<int, int>, int> extra;
    // (An element without a Hessian term, gravity on every body, has none.)
    auto runs_of = [&](const std::vector<int>& dofs, bool coupled) {
      if (!coupled) return std::vector<Segment>{};
      std::vector<Segment> segs = runs(dofs);
      for (const Segment& a : segs)
        for (const Segment& b : segs)
          if (!adjacent(a.node, b.node)) extra.emplace(std::make_pair(a.node, b.node), -1);
      return segs;
    };
    std::vector<std::vector<Segment>> pot, frc, con;
    for (const auto& p : sys_.potentials())
      pot.push_back(runs_of(p->dofs(), !p->has_zero_hessian()));
    for (const auto& f : sys_.forces()) frc.push_back(runs_of(f->dofs(), true));
    // Every constraint, cut or eliminated: the exact Jacobian may be
    // switched on later (an eliminated row couples a body with itself or
    // its parent only).
    for (std::size_t c = 0; c < sys_.constraints().size(); ++c)
      con.push_back(runs_of(sys_.constraints()[c]->dofs(), true));
    // One border block of six per body in a column of such a pair.
    std::map<int, int> block_of_body;
    for (auto& [pair, index] : extra) {
      index = int(extra_pair_.size());
      extra_pair_.push_back(pair);
      if (block_of_body.emplace(pair.second, int(border_body_.size())).second)
        border_body_.push_back(pair.second);
      extra_block_.push_back(block_of_body[pair.second]);
    }
    extra_.assign(extra_pair_.size(), Matrix6::Zero());
    const int m_cut = int(cut_rows_.size());
    fact_ = std::make_unique<TreeFactorization>(tree, m_cut + 6 * int(border_body_.size()), m_cut);
    predictor_ = std::make_unique<TreeFactorization>(tree, 0, 0);
    auto destination = [&](int a, int b) -> Matrix6* {
      if (a == b) return &fact_->diagonal(a);
      if (tree.parent[std::size_t(a)] == b) return &fact_->to_parent(a);
      if (tree.parent[std::size_t(b)] == a) return &fact_->from_parent(b);
      return &extra_[std::size_t(extra.at({a, b}))];
    };
    auto coupling = [&](std::vector<Segment> segs) {
      Coupling cp;
      cp.segs = std::move(segs);
      for (const Segment& a : cp.segs)
        for (const Segment& b : cp.segs) cp.dest.push_back(destination(a.node, b.node));
      return cp;
    };
    for (auto& s : pot) potential_cp_.push_back(coupling(std::move(s)));
    for (auto& s : frc) force_cp_.push_back(coupling(std::move(s)));
    for (auto& s : con) constraint_cp_.push_back(coupling(std::move(s)));
    maps_m_.resize(tree);
    maps_2_.resize(tree);
    maps_1_.resize(tree);
    Bm_.resize(nodes.size());
    B2_.resize(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      Bm_[i].setZero(nodes[i].coords, 6);
      B2_[i].setZero(nodes[i].coords, 6);
    }
    wrench_.assign(nodes.size(), Vector6::Zero());
    magnitude_.assign(nodes.size(), Vector6::Zero());
    proj_.resize(k_);
    HB_.resize(H_.rows(), 6);
    std::size_t most_runs = 1;
    for (const Coupling& cp : force_cp_) most_runs = std::max(most_runs, cp.segs.size());
    XB_.resize(H_.rows(), 6 * Index(most_runs));
    YB_.resize(H_.rows(), 6 * Index(most_runs));
    fact_->set_maps(maps_m_, maps_2_);
  }

  // D += scale Bm^T H B2, run by run.
  void add_coupling(const Coupling& cp, const MatrixView& H, double scale) {
    const Index kl = H.rows();
    const std::size_t ns = cp.segs.size();
    using Twist12 = Eigen::Map<const Eigen::Matrix<double, 12, 6>>;
    bool rigid = true;  // whole rigid bodies (a joint, a damper between two links): fixed sizes
    for (const Segment& sg : cp.segs) rigid &= sg.len == 12;
    if (rigid) {
      for (std::size_t sb = 0; sb < ns; ++sb) {
        const Segment& b = cp.segs[sb];
        const Twist12 B2(B2_[std::size_t(b.node)].data());
        for (std::size_t sa = 0; sa < ns; ++sa) {
          const Segment& a = cp.segs[sa];
          Eigen::Matrix<double, 12, 6> HB = Eigen::Matrix<double, 12, 6>::Zero();
          add_block_product(hessian_block(H, a.start, b.start), B2, 6, 1.0, HB);
          *cp.dest[sa * ns + sb] +=
              scale * Twist12(Bm_[std::size_t(a.node)].data()).transpose().lazyProduct(HB);
        }
      }
      return;
    }
    for (std::size_t sb = 0; sb < ns; ++sb) {
      const Segment& b = cp.segs[sb];
      auto HB = HB_.topRows(kl);
      HB.noalias() =
          H.middleCols(b.start, b.len) * B2_[std::size_t(b.node)].middleRows(b.local, b.len);
      for (std::size_t sa = 0; sa < ns; ++sa) {
        const Segment& a = cp.segs[sa];
        cp.dest[sa * ns + sb]->noalias() +=
            scale * (Bm_[std::size_t(a.node)].middleRows(a.local, a.len).transpose() *
                     HB.middleRows(a.start, a.len));
      }
    }
  }

  // D += Bm^T (A B2), run by run, for a component's local derivative A that
  // `times(X, Y)` applies (Y += A X) without forming it (add_tangent_product
  // along the tree): X holds each run's rows of B2 in six columns of its own.
  template <class Times>
  void add_coupling_product(const Coupling& cp, Index kl, Times&& times) {
    const Index ns = Index(cp.segs.size());
    auto X = XB_.topLeftCorner(kl, 6 * ns);
    auto Y = YB_.topLeftCorner(kl, 6 * ns);
    X.setZero();
    Y.setZero();
    for (Index sb = 0; sb < ns; ++sb) {
      const Segment& b = cp.segs[std::size_t(sb)];
      X.block(b.start, 6 * sb, b.len, 6) = B2_[std::size_t(b.node)].middleRows(b.local, b.len);
    }
    times(X, Y);
    using Twist12 = Eigen::Map<const Eigen::Matrix<double, 12, 6>>;
    using Block12 = Eigen::Map<const Eigen::Matrix<double, 12, 6>, 0, Eigen::OuterStride<>>;
    for (Index sa = 0; sa < ns; ++sa) {
      const Segment& a = cp.segs[std::size_t(sa)];
      for (Index sb = 0; sb < ns; ++sb) {
        Matrix6& dest = *cp.dest[std::size_t(sa * ns + sb)];
        if (a.len == 12) {  // a rigid body: fixed sizes
          const Block12 Yab(Y.data() + 6 * sb * Y.outerStride() + a.start,
                            Eigen::OuterStride<>(Y.outerStride()));
          dest += Twist12(Bm_[std::size_t(a.node)].data()).transpose().lazyProduct(Yab);
        } else {
          dest.noalias() += Bm_[std::size_t(a.node)].middleRows(a.local, a.len).transpose() *
                            Y.block(a.start, 6 * sb, a.len, 6);
        }
      }
    }
  }

  // wrench_ = the node wrenches B^T g of the local row g, by runs.
  void row_wrenches(const Coupling& cp, const std::vector<BodyBlock>& B,
                    const Eigen::Ref<const Eigen::RowVectorXd, 0, Eigen::InnerStride<>>& g) {
    for (Vector6& w : wrench_) w.setZero();
    for (const Segment& s : cp.segs)
      wrench_[std::size_t(s.node)].noalias() +=
          B[std::size_t(s.node)].middleRows(s.local, s.len).transpose() *
          g.segment(s.start, s.len).transpose();
  }

  // A cut row's border column Tm^T Gd^T and row G T2.
  void cut_border(const Coupling& cp, int row0, int rows, const MatrixView& Gd,
                  const MatrixView& G) {
    for (int i = 0; i < rows; ++i) {
      const int yr = y_of_row(row0 + i);
      if (yr < 0) continue;
      row_wrenches(cp, Bm_, Gd.row(i));
      project_wrenches(plan_.topology(), maps_m_, wrench_, fact_->border_columns().col(yr - k_));
      row_wrenches(cp, B2_, G.row(i));
      project_wrenches(plan_.topology(), maps_2_, wrench_, proj_);
      fact_->border_rows().row(yr - k_) = proj_.transpose();
    }
  }

  // The reduced momentum rows Tm^T R_D and their term sizes, along the tree
  // (the bodies' products by their own structure: a rigid body's block is
  // mostly zeros; a point's rotation entries stay zero).
  void project_rows(Vector& R, Vector& S) {
    const auto& nodes = plan_.nodes();
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const auto& nd = nodes[i];
      const int o = nd.offset, nc = nd.coords;
      nd.mb->null_space_transpose_times(qm_.segment(o, nc), RD_.segment(o, nc), SD_.segment(o, nc),
                                        wrench_[i].head(nd.twist), magnitude_[i].head(nd.twist));
      if (nd.twist < 6) {  // (the last projection left its F there)
        wrench_[i].tail(6 - nd.twist).setZero();
        magnitude_[i].tail(6 - nd.twist).setZero();
      }
    }
    project_wrenches(plan_.topology(), maps_m_, wrench_, R.head(k_));
    project_magnitudes(plan_.topology(), maps_m_, magnitude_, S.head(k_));
  }

  // The couplings of bodies not parent and child, as border blocks: z_b =
  // W2_b nu (rows -W2_b, corner I) and the columns sum_a Wm_a^T D_ab.
  void coupling_border() {
    const int m_cut = int(cut_rows_.size());
    Matrix& Bc = fact_->border_columns();
    Matrix& Br = fact_->border_rows();
    Matrix& C = fact_->corner();
    for (std::size_t jb = 0; jb < border_body_.size(); ++jb) {
      const int b = border_body_[jb];
      for (int j = 0; j < 6; ++j) {
        const int col = m_cut + 6 * int(jb) + j;
        for (Vector6& w : wrench_) w.setZero();
        for (std::size_t x = 0; x < extra_pair_.size(); ++x)
          if (extra_block_[x] == int(jb))
            wrench_[std::size_t(extra_pair_[x].first)] += extra_[x].col(j);
        project_wrenches(plan_.topology(), maps_m_, wrench_, Bc.col(col));
        for (Vector6& w : wrench_) w.setZero();
        wrench_[std::size_t(b)][j] = 1.0;
        project_wrenches(plan_.topology(), maps_2_, wrench_, proj_);
        Br.row(col) = -proj_.transpose();
        C(col, col) = 1.0;
      }
    }
  }

  void scatter(const std::vector<int>& dofs, const VectorView& local, double scale) {
    for (std::size_t j = 0; j < dofs.size(); ++j) {
      const double x = scale * local[Index(j)];
      RD_[dofs[j]] += x;
      SD_[dofs[j]] += std::abs(x);
    }
  }
  // KT += scale H T2[dofs]: a component's block of K times the tangent;
  // along the tree, its twist blocks Bm^T H B2 into D (cp[e]: the component's).
  // Densely body pair by body pair (an element's dofs are its bodies'
  // coordinates in turn), a rigid body's 12 x 12 blocks in fixed sizes, over
  // the columns body b's tangent rows reach (the others are zero).
  void add_hessian(const std::vector<Coupling>& cp, std::size_t e, const Element& el,
                   const MatrixView& H, double scale) {
    if (tree_) return add_coupling(cp[e], H, scale);
    Index ca = 0;
    for (const Body* a : el.bodies()) {
      const Index na = a->coordinate_count(), oa = a->offset();
      Index cb = 0;
      for (const Body* b : el.bodies()) {
        const Index nb = b->coordinate_count(), ob = b->offset();
        const Index cols = reach_[std::size_t(ob)];
        if (na == 12 && nb == 12) {
          add_block_product(hessian_block(H, ca, cb), T2_.middleRows<12>(ob), cols, scale,
                            KT_.middleRows<12>(oa));
        } else {
          KT_.block(oa, 0, na, cols).noalias() +=
              scale * (H.block(ca, cb, na, nb) * T2_.block(ob, 0, nb, cols));
        }
        cb += nb;
      }
      ca += na;
    }
  }

  // KT[dofs] += D T2[dofs] for a component's local derivative D that
  // `times(X, Y)` applies (Y += D X) without forming it (a force's
  // Force::add_jacobians_times, a cut row's
  // Constraint::add_discrete_gradient_derivative_times), over the columns
  // its bodies reach: on T2's and KT's own rows where its coordinates are
  // one run (a damper's or a joint's neighbouring links), else on its rows
  // gathered body by body.
  template <class Times>
  void add_tangent_product(const Element& el, Times&& times) {
    const int kl = el.local_size();
    Index cols = 0;
    for (const Body* body : el.bodies())
      cols = std::max(cols, Index(reach_[std::size_t(body->offset())]));
    if (const int o = el.contiguous_start(); o >= 0)
      return times(T2_.block(o, 0, kl, cols), KT_.block(o, 0, kl, cols));
    auto X = X_.topLeftCorner(kl, cols);
    auto Y = Y_.topLeftCorner(kl, cols);
    // (an element's coordinates are its bodies' in turn: a block per body)
    Index at = 0;
    for (const Body* body : el.bodies()) {
      const Index nb = body->coordinate_count();
      X.middleRows(at, nb) = T2_.block(body->offset(), 0, nb, cols);
      at += nb;
    }
    Y.setZero();
    times(X, Y);
    at = 0;
    for (const Body* body : el.bodies()) {
      const Index nb = body->coordinate_count();
      KT_.block(body->offset(), 0, nb, cols) += Y.middleRows(at, nb);
      at += nb;
    }
  }

  const System& sys_;
  const Plan& plan_;
  int n_, k_, size_ = 0;
  std::vector<MassBlocks> mass_;  // by body
  std::vector<int> cut_rows_;
  std::vector<int> y_of_row_;
  bool exact_jacobian_;
  double mass_scale_ = 0.0;
  double t1_ = 0.0, h_ = 0.0, increment_scale_ = 0.0;
  double q1_scale_ = 0.0;  // max |q1|, for increment_floor()
  const Vector* q1_ = nullptr;
  const Vector* v1_ = nullptr;
  Vector a_, b_, c_, mu_, g_;
  Matrix Gd_, G_, H_, H2_;
  std::vector<int> reach_;  // by a node's first coordinate: the tangent columns it reaches
  Vector q2_, qm_, vm_, dq_, RD_, SD_, base_, dq_base_, dD_;
  Vector hv_;  // h v1, the step's
  ReducedScheme::Plan::Start base_start_;
  bool base_started_ = false;
  Matrix Wm_, W2_, Tm_, T2_, KT_;
  Matrix X_, Y_;  // a component's rows of T2 and of its product (add_tangent_product)
  Vector lambda_E_;
  std::vector<int> eliminated_first_;  // first entry in mu_E_ of each eliminated constraint
  std::vector<int> joint_of_node_, internal_of_node_;  // their indices into Plan::eliminated()
  // A body's rows: at most 12 (a rigid body) by 12 (its 6 rows and a fixed joint's 6).
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 12>;
  Vector Racc_, R_rec_, S_rec_;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1> x_;
  Small A_, N_;
  Eigen::LDLT<Small> ldlt_;
  // Along the tree (tree_recursion.hpp).
  bool tree_;
  std::vector<int> node_of_dof_, local_of_dof_;
  std::vector<Coupling> potential_cp_, force_cp_, constraint_cp_;  // by component index
  std::vector<Matrix6> extra_;                   // D_ab of bodies not parent and child
  std::vector<std::pair<int, int>> extra_pair_;  // their (a, b)
  std::vector<int> extra_block_;                 // their border block
  std::vector<int> border_body_;                 // each border block's body b
  std::unique_ptr<TreeFactorization> fact_, predictor_;
  TreeMaps maps_m_, maps_2_, maps_1_;
  std::vector<BodyBlock> Bm_, B2_;
  BodyBlock MB_;
  std::vector<Vector6> wrench_;
  std::vector<Vector6> magnitude_;  // the term sizes' wrenches
  Vector proj_;
  Matrix HB_;
  Matrix XB_, YB_;  // a force's runs of B2 and their product (add_coupling_product)
};

bool reduced_runs_along_tree(const System& system, const ReducedOptions& options) {
  if (!options.recursive || !reduced_not_applicable(system).empty()) return false;
  ReducedScheme::Plan plan(system);
  if (plan.unknowns() < options.recursive_minimum) return false;
  // Every cut row (initialize() may drop dependent ones: the border only shrinks).
  std::vector<int> cut;
  for (int c : plan.cut())
    for (int r = 0; r < system.constraints()[std::size_t(c)]->rows(); ++r)
      cut.push_back(system.row_offset(std::size_t(c)) + r);
  const ReducedScheme::Problem problem(system, plan, cut, options.exact_jacobian, true);
  return problem.border_size() <= options.recursive_border_limit;
}

ReducedScheme::ReducedScheme(const System& system, ReducedOptions options)
    : system_(system), options_(options) {
  if (!system.finalized()) throw std::logic_error("ReducedScheme: System not finalized");
  if (const std::string why = reduced_not_applicable(system); !why.empty())
    throw ModelError("formulation reduced: " + why);
}

ReducedScheme::~ReducedScheme() = default;

std::string ReducedScheme::description() const {
  std::ostringstream d;
  d << "Hamilton's law direct solution, constraints at step ends, reduced unknowns (discrete "
       "null-space method)";
  if (plan_)
    d << ": " << plan_->unknowns() << " tree increments, " << problem_->cut_rows().size()
      << " cut rows, " << (tree_ ? "factorized along the tree" : "dense");
  return d.str();
}

int ReducedScheme::unknown_count() const {
  if (!problem_) throw std::logic_error("ReducedScheme: call initialize() first");
  return problem_->size();
}
int ReducedScheme::tree_unknown_count() const {
  if (!plan_) throw std::logic_error("ReducedScheme: call initialize() first");
  return plan_->unknowns();
}
int ReducedScheme::cut_row_count() const {
  if (!problem_) throw std::logic_error("ReducedScheme: call initialize() first");
  return int(problem_->cut_rows().size());
}
const std::vector<int>& ReducedScheme::eliminated_rows() const {
  if (!plan_) throw std::logic_error("ReducedScheme: call initialize() first");
  return plan_->eliminated_rows();
}

void ReducedScheme::null_space_matrix(const Vector& q, Matrix& P) const {
  if (!plan_) throw std::logic_error("ReducedScheme: call initialize() first");
  Matrix W;
  plan_->tangent_storage(W, P);
  plan_->tangent(q, W, P);
}

void ReducedScheme::discrete_null_space_matrix(const Vector& q1, const Vector& q2,
                                               Matrix& P) const {
  if (!plan_) throw std::logic_error("ReducedScheme: call initialize() first");
  Matrix W;
  plan_->tangent_storage(W, P);
  plan_->tangent(0.5 * (q1 + q2), W, P, &q1, &q2);
}

void ReducedScheme::reparametrize(const Vector& q, const Vector& u, Vector& out) const {
  if (!plan_) throw std::logic_error("ReducedScheme: call initialize() first");
  Vector dq(q.size());
  plan_->increment(q, u, dq);
  out = q + dq;
}

void ReducedScheme::initialize(const State& s0) {
  plan_ = std::make_unique<Plan>(system_);
  const int n = system_.coordinate_count();
  const int k = plan_->unknowns();
  // The cut rows kept: independent on the tree's tangent space at s0
  // (a planar loop closed by a spatial joint has dependent ones).
  std::vector<int> all_cut;
  for (int c : plan_->cut())
    for (int r = 0; r < system_.constraints()[std::size_t(c)]->rows(); ++r)
      all_cut.push_back(system_.row_offset(std::size_t(c)) + r);
  std::vector<int> kept;
  // The augmented step's choice of dependent rows when they all are cut rows
  // (the same multipliers then, where a redundant loop leaves them
  // non-unique: the Bricard linkage); else a choice on the tangent space.
  const RedundancyReport redundant = find_redundant_rows(system_, s0);
  std::vector<bool> is_cut(std::size_t(system_.constraint_count()), false);
  for (int r : all_cut) is_cut[std::size_t(r)] = true;
  bool all_in_cut = true;
  for (int r : redundant.dependent_rows) all_in_cut &= is_cut[std::size_t(r)];
  if (all_in_cut) {
    std::vector<bool> dropped(is_cut.size(), false);
    for (int r : redundant.dependent_rows) dropped[std::size_t(r)] = true;
    for (int r : all_cut)
      if (!dropped[std::size_t(r)]) kept.push_back(r);
  } else if (!all_cut.empty()) {
    Matrix G(system_.constraint_count(), n), W, T;
    system_.constraint_jacobian(s0.q, s0.t, G);
    plan_->tangent_storage(W, T);
    plan_->tangent(s0.q, W, T);
    Matrix C(k, Index(all_cut.size()));  // columns: the cut rows on the tangent space
    for (std::size_t i = 0; i < all_cut.size(); ++i)
      C.col(Index(i)) = (G.row(all_cut[i]) * T).transpose();
    Eigen::ColPivHouseholderQR<Matrix> qr(C);
    qr.setThreshold(1e-10);
    const Index rank = qr.rank();
    for (Index i = 0; i < rank; ++i)
      kept.push_back(all_cut[std::size_t(qr.colsPermutation().indices()[i])]);
    std::sort(kept.begin(), kept.end());
  }
  if (kept.size() < all_cut.size())
    logger()->info("reduced step: {} of {} cut rows are dependent on the tree and left out",
                   all_cut.size() - kept.size(), all_cut.size());
  // Along the tree from a measured size on, when its border stays small
  // (docs/performance.md, reduced against augmented unknowns).
  bool tree = options_.recursive && k >= options_.recursive_minimum;
  if (tree) {
    problem_ = std::make_unique<Problem>(system_, *plan_, kept, options_.exact_jacobian, true);
    if (problem_->border_size() > options_.recursive_border_limit) tree = false;
  }
  if (!tree)
    problem_ = std::make_unique<Problem>(system_, *plan_, kept, options_.exact_jacobian, false);
  const int size = problem_->size();
  if (tree) {
    J_ = std::make_unique<JacobianMatrix>(size, problem_->factorization());
  } else {
    std::vector<std::pair<int, int>> entries;
    entries.reserve(std::size_t(size) * std::size_t(size));
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) entries.emplace_back(i, j);
    J_ = std::make_unique<JacobianMatrix>(size, entries, Storage::Dense);
  }
  tree_ = tree;
  newton_ = NewtonSolver(size);
  matrix_h_ = kNoMatrix;
  carrying_ = options_.carry_factorization;
  y_ = Vector::Zero(size);
  rhs_ = Vector::Zero(n);
  u_ = Vector::Zero(k);
  if (!tree_) {
    plan_->tangent_storage(work_W_, work_T_);
    N_.resize(k, k);
  }
  state_ = s0;
  index1_accelerations(system_, state_, accel_, state_.lambda);
  {
    const auto& rows = plan_->eliminated_rows();
    Vector& lE = problem_->eliminated_multipliers();
    for (std::size_t i = 0; i < rows.size(); ++i) lE[Index(i)] = state_.lambda[rows[i]];
  }
  account_ = {};
  history_.reset(plan_->unknowns());
  corrections_ = {};
  guess_ = Vector::Zero(size);
  stage_ = -1;
  meter_ = StepWorkMeter(system_);
  steps_ = 0;
  logger()->debug("reduced step: {} bodies, {} free roots, {} tree increments, {} cut rows",
                  system_.bodies().size(), plan_->free_roots(), k, kept.size());
}

void ReducedScheme::set_stage(int stage, int stages) {
  if (!problem_) throw std::logic_error("ReducedScheme: call initialize() first");
  stage_ = options_.stage_corrections && !polishes_to_floor() ? stage : -1;
  if (stage_ >= 0 && corrections_.stages() != stages) corrections_.reset(stages, problem_->size());
}

void ReducedScheme::predict(double h) {
  const int k = plan_->unknowns();
  Problem& P = *problem_;
  // Predictor: the last steps' tree increments extrapolated
  // (increment_history.hpp); until there are enough, the Taylor step
  // h v + h^2 a / 2 mapped to the increments by least squares on the tangent
  // at q1. Then reparametrized (on the constraints); Newton corrects from there.
  if (!history_.predict(h, u_)) {
    rhs_ = h * state_.v + (0.5 * h * h) * accel_;
    if (tree_) {
      P.tree_least_squares(state_.q, rhs_, u_);
    } else {
      plan_->tangent(state_.q, work_W_, work_T_);
      N_.noalias() = work_T_.transpose() * work_T_;
      u_.noalias() = work_T_.transpose() * rhs_;
      ldlt_.compute(N_);
      ldlt_.solveInPlace(u_);
    }
  }
  const auto& cut = P.cut_rows();
  for (std::size_t i = 0; i < cut.size(); ++i)
    y_[k + Index(i)] = (0.5 * h * h) * state_.lambda[cut[i]];
  if (stage_ >= 0) {  // corrected by the same sub-step of the last composed steps
    guess_.head(k) = u_;
    guess_.tail(y_.size() - k) = y_.tail(y_.size() - k);
    corrections_.correct(stage_, state_.t, h, guess_);
    u_ = guess_.head(k);
    y_.tail(y_.size() - k) = guess_.tail(y_.size() - k);
  }
  plan_->increment(state_.q, u_, P.base_increment());
  P.base() = state_.q + P.base_increment();
  y_.head(k).setZero();
  q1_ = state_.q;  // the step's start, read by the step equations while the state moves on
  v1_ = state_.v;
  P.set_step(state_.t, h, q1_, v1_, u_.cwiseAbs().maxCoeff());
}

void ReducedScheme::newton_matrix(double h, const Vector& y, Matrix& J, Vector& R) {
  if (!problem_) throw std::logic_error("ReducedScheme::newton_matrix(): call initialize() first");
  predict(h);
  Vector S(problem_->size());
  R.resize(problem_->size());
  J_->set_zero();
  problem_->evaluate(y, R, S, J_.get());
  J = J_->to_dense();
  matrix_h_ = kNoMatrix;  // J_ now holds this matrix, not its factorization
}

StepReport ReducedScheme::advance(double h) {
  if (!problem_) throw std::logic_error("ReducedScheme::advance(): call initialize() first");
  const int n = system_.coordinate_count();
  const int k = plan_->unknowns();
  Problem& P = *problem_;
  predict(h);
  const auto& cut = P.cut_rows();
  // The factorization is carried over from the last step only where that
  // step had the same size (a composed step's sub-steps change size and
  // sign), and by default only while it converges as a fresh one does: the
  // first carried matrix that needs a refresh ends the carrying (until
  // initialize()). newton.reuse_jacobian carries it at reuse_rate throughout.
  NewtonOptions newton = options_.newton;
  const bool carried_on_trial = carrying_ && !options_.newton.reuse_jacobian;
  newton.reuse_jacobian =
      same_step_size(h, matrix_h_) && (options_.newton.reuse_jacobian || carrying_);
  if (carried_on_trial) newton.carried_rate = kCarriedRate;
  newton.skip_settled_polish = options_.skip_settled_polish;
  newton.polish_to_floor = polishes_to_floor();
  newton.floor_fraction = kFloorFraction;
  newton.linear_rate = P.exact_jacobian() ? 0.0 : options_.exact_jacobian_rate;
  NewtonResult nr = newton_.solve(P, *J_, y_, newton);
  if (nr.status == NewtonStatus::Linear) {
    // The Jacobian without the eliminated rows' Hessians limits the rate
    // (a whipping chain's tensions at a large step): the exact one from
    // here on (until initialize()), with the multipliers recovered at this
    // iterate, continuing from it.
    const NewtonResult slow = nr;
    P.finish(y_, true);
    P.recover();
    P.set_exact_jacobian(true);
    newton.linear_rate = 0.0;
    NewtonOptions fresh = newton;
    fresh.reuse_jacobian = false;
    nr = newton_.solve(P, *J_, y_, fresh);
    nr.iterations += slow.iterations;
    nr.jacobian_evaluations += slow.jacobian_evaluations;
    logger()->debug(
        "reduced step at t = {}: exact Jacobian from here on (Newton converged "
        "linearly without the eliminated rows' Hessians)",
        state_.t);
  }
  const bool converged = nr.status == NewtonStatus::Converged;
  if (carried_on_trial && newton.reuse_jacobian && (nr.jacobian_evaluations > 0 || !converged))
    carrying_ = false;
  if (!converged && newton.reuse_jacobian) {
    // A carried matrix that failed the step: again from the predictor, fresh.
    const int spent = nr.iterations;
    predict(h);
    newton.reuse_jacobian = false;
    nr = newton_.solve(P, *J_, y_, newton);
    nr.iterations += spent;
  }
  matrix_h_ = J_->factorized() ? h : kNoMatrix;
  StepReport report = newton_step_report(nr);
  if (!report.ok()) {
    if (nr.worst_row >= k)
      report.worst = system_.constraint_origin(cut[std::size_t(nr.worst_row - k)]);
    else
      for (const auto& nd : plan_->nodes())
        if (nr.worst_row >= nd.first && nr.worst_row < nd.first + nd.count)
          report.worst = {nd.body->name(),
                          "reduced momentum balance, increment " +
                              std::to_string(nr.worst_row - nd.first) + " of " +
                              (nd.joint ? "joint '" + nd.joint->name() + "'" : "its free motion")};
    return report;
  }
  // The state after the polish: q2 from the final increments (evaluated,
  // and the eliminated multipliers recovered, there).
  // The eliminated multipliers: the exact Jacobian of the next step needs
  // them; the state carries them only when asked for.
  const bool recover = P.exact_jacobian() || options_.recover_multipliers;
  P.finish(y_, recover);
  if (recover) P.recover();
  u_ += y_.head(k);  // the step's tree increments from q1, to first order
  history_.push(h, u_);
  if (stage_ >= 0) {
    guess_.head(k) = u_;
    guess_.tail(y_.size() - k) = y_.tail(y_.size() - k);
    corrections_.accept(guess_);
  }
  const Vector& dq = P.increment();
  state_.q = q1_ + dq;
  for (Index i = 0; i < n; ++i) {
    const double v2 = 2.0 * dq[i] / h - state_.v[i];
    accel_[i] = (v2 - state_.v[i]) / h;
    state_.v[i] = v2;
  }
  state_.lambda.setZero();
  for (std::size_t i = 0; i < cut.size(); ++i)
    state_.lambda[cut[i]] = (2.0 / (h * h)) * y_[k + Index(i)];
  if (options_.recover_multipliers) {
    const auto& rows = plan_->eliminated_rows();
    const Vector& lE = P.eliminated_multipliers();
    for (std::size_t i = 0; i < rows.size(); ++i) state_.lambda[rows[i]] = lE[Index(i)];
  }
  // The work of the step's non-conservative terms: the augmented step's
  // (the same equations); a working row is a cut row, whose multiplier is set.
  if (!meter_.empty())
    meter_.add_step(q1_, dq, state_.t, h, state_.lambda, no_unilateral_, account_);
  state_.t += h;
  ++steps_;
  return report;
}

void ReducedScheme::save(StepCheckpoint& c) const {
  if (!problem_) throw std::logic_error("ReducedScheme::save(): call initialize() first");
  c.state = state_;
  c.accel = accel_;
  c.history = history_;
  c.carried = problem_->eliminated_multipliers();
  c.account = account_;
  c.steps = steps_;
}

void ReducedScheme::restore(const StepCheckpoint& c) {
  if (!problem_) throw std::logic_error("ReducedScheme::restore(): call initialize() first");
  state_ = c.state;
  accel_ = c.accel;
  history_ = c.history;
  problem_->eliminated_multipliers() = c.carried;
  account_ = c.account;
  steps_ = c.steps;
  matrix_h_ = kNoMatrix;  // factorized at a state the step no longer starts from
}

}  // namespace hamilton
