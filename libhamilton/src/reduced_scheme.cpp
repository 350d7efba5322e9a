#include "hamilton/reduced_scheme.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/logging.hpp"
#include "hamilton/null_space.hpp"
#include "hamilton/redundancy.hpp"
#include "hamilton/rotation.hpp"
#include "newton_step_report.hpp"

namespace hamilton {

namespace {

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

  explicit Plan(const System& system) {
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
    zero_ = Vector::Zero(max_local);
    int max_coords = 1, max_k = 1;
    for (const Node& nd : nodes_) {
      max_coords = std::max(max_coords, nd.coords);
      max_k = std::max(max_k, nd.count);
    }
    Tb_.resize(max_coords, 6);
    S_.resize(3, max_k);
    Unu_.resize(3, max_k);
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

  // dq: the increment from q0 (constraints holding) that the tree
  // increments `delta` make: roots move by (dx, exp(theta)), each child by
  // its joint's relative motion from its parent's. In increments throughout
  // (dQ = Q - I), so dq is accurate to its own size.
  void increment(const Vector& q0, const VectorView& delta, Vector& dq) const {
    dq.setZero();
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const Node& nd = nodes_[i];
      auto dseg = dq.segment(nd.offset, nd.coords);
      const auto qseg = q0.segment(nd.offset, nd.coords);
      if (!nd.joint) {
        dQ_[i] = nd.twist == 6 ? rotation_exp_increment(delta.segment<3>(nd.first + 3))
                               : Matrix3::Zero();
        nd.mb->increment(qseg, dQ_[i], delta.segment<3>(nd.first), dseg);
        continue;
      }
      const Constraint& joint = *nd.joint;
      const int kl = joint.local_size();
      auto q_old = ql_.head(kl);
      gather(joint, q0, q_old);
      const Matrix3 dQP = nd.parent >= 0 ? dQ_[std::size_t(nd.parent)] : Matrix3::Zero();
      const auto nu = delta.segment(nd.first, nd.count);
      Matrix3 dR;
      Vector3 ds;
      if (nd.child_is_B) {  // Q_B = Q_A R
        nd.tj->relative_motion(q_old, dQP, nu, dR, ds);
        dQ_[i] = dQP + dR + dQP * dR;
      } else {  // the child A turns by Q_B R^T
        nd.tj->relative_motion(q_old, Matrix3::Zero(), nu, dR, ds);
        dQ_[i] = dQP + dR.transpose() + dQP * dR.transpose();
        nd.tj->relative_motion(q_old, dQ_[i], nu, dR, ds);
      }
      nd.mb->increment(qseg, dQ_[i], Vector3::Zero(), dseg);
      // The frame origins' increments (the maps are linear in a body's
      // coordinates; a world frame's constant cancels), the child's centre
      // still unmoved: move it so that p_M - p_F changes by ds.
      auto dl = ql2_.head(kl);
      gather(joint, dq, dl);
      Vector3 dF, dM, cF, cM;
      nd.tj->frame_origins(dl, dF, dM);
      nd.tj->frame_origins(zero_.head(kl), cF, cM);
      dF -= cF;
      dM -= cM;
      const Vector3 dx = nd.child_is_B ? Vector3(dF + ds - dM) : Vector3(dM - ds - dF);
      nd.mb->increment(qseg, dQ_[i], dx, dseg);
    }
  }

  // W (twist rows x k): every body's twist from the increments' rates; T
  // (n x k) = blockdiag(T_body(q)) W: the null-space matrix at q. With the
  // step ends q1, q2 (q their midpoint), that of the discrete gradient: a
  // joint whose rows are not quadratic then gives its discrete null space.
  void tangent(const Vector& q, Matrix& W, Matrix& T, const Vector* q1 = nullptr,
               const Vector* q2 = nullptr) const {
    W.setZero();
    T.setZero();
    for (const Node& nd : nodes_) {
      const Index r = nd.wrow;
      const Index cols = nd.first + nd.count;  // the columns it can depend on
      if (!nd.joint) {
        W.block(r, nd.first, nd.twist, nd.twist).setIdentity();
      } else {
        const Constraint& joint = *nd.joint;
        const int kl = joint.local_size();
        auto ql = ql_.head(kl);
        gather(joint, q, ql);
        auto S = S_.leftCols(nd.count);
        auto Unu = Unu_.leftCols(nd.count);
        Matrix3 Uw;
        if (nd.discrete && q1) {
          auto q1l = ql2_.head(kl), q2l = ql3_.head(kl);
          gather(joint, *q1, q1l);
          gather(joint, *q2, q2l);
          nd.tj->discrete_relative_twist(q1l, q2l, S, Uw, Unu);
        } else {
          nd.tj->relative_twist(ql, S, Uw, Unu);
        }
        Vector3 pF, pM;
        nd.tj->frame_origins(ql, pF, pM);
        const Vector3 c_child = q.segment<3>(nd.offset);
        Vector3 c_parent = Vector3::Zero();
        const bool has_parent = nd.parent >= 0;
        if (has_parent) c_parent = q.segment<3>(nodes_[std::size_t(nd.parent)].offset);
        auto Cv = W.block(r, 0, 3, cols);
        auto Cw = W.block(r + 3, 0, 3, cols);
        if (has_parent) {
          const Index pr = nodes_[std::size_t(nd.parent)].wrow;
          Cw = W.block(pr + 3, 0, 3, cols);
          Cv = W.block(pr, 0, 3, cols);
        }
        // Cv holds the parent's v, Cw its w (zero for the world).
        if (nd.child_is_B) {
          // w_B = w_A + S nu; dp_F = v_A - [a_A] w_A; dp_M = dp_F + U_w w_A + U_nu nu;
          // v_B = dp_M + [a_B] w_B.
          const Matrix3 X = Uw - cross_matrix(pF - c_parent);
          Cv.noalias() += X * Cw;
          Cw.middleCols(nd.first, nd.count) += S;
          Cv.middleCols(nd.first, nd.count) += Unu;
          Cv.noalias() += cross_matrix(pM - c_child) * Cw;
        } else {
          // w_A = w_B - S nu; dp_M = v_B - [a_B] w_B; dp_F = dp_M - U_w w_A - U_nu nu;
          // v_A = dp_F + [a_A] w_A.
          Cv.noalias() -= cross_matrix(pM - c_parent) * Cw;
          Cw.middleCols(nd.first, nd.count) -= S;
          Cv.noalias() -= Uw * Cw;
          Cv.middleCols(nd.first, nd.count) -= Unu;
          Cv.noalias() += cross_matrix(pF - c_child) * Cw;
        }
      }
      auto Tb = Tb_.topLeftCorner(nd.coords, nd.twist);
      nd.mb->null_space_block(q.segment(nd.offset, nd.coords), Tb);
      T.block(nd.offset, 0, nd.coords, cols).noalias() = Tb * W.block(r, 0, nd.twist, cols);
    }
  }

 private:
  std::vector<Node> nodes_;
  std::vector<int> node_of_body_;
  std::vector<int> cut_, eliminated_, eliminated_rows_;
  int k_ = 0, twist_rows_ = 0;
  // Workspace (the maps are const, their scratch is not: one scheme, one thread).
  mutable std::vector<Matrix3> dQ_;
  mutable Vector ql_, ql2_, ql3_;
  Vector zero_;
  mutable Matrix Tb_, S_, Unu_;
};

// The reduced step equations: unknowns y = (delta, mu_C), delta the tree
// increments from the step's base configuration (the predictor), rows
// P(qm)^T (R_D + Gd_C^T mu_C) and g_C(q2).
class ReducedScheme::Problem final : public NewtonProblem {
 public:
  Problem(const System& system, const Plan& plan, std::vector<int> cut_rows, bool exact_jacobian)
      : sys_(system),
        plan_(plan),
        n_(system.coordinate_count()),
        k_(plan.unknowns()),
        cut_rows_(std::move(cut_rows)),
        y_of_row_(std::size_t(system.constraint_count()), -1),
        exact_jacobian_(exact_jacobian) {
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
    Tl_.resize(max_local, k_);
    HT_.resize(max_local, k_);
    q2_.resize(n_);
    qm_.resize(n_);
    vm_.resize(n_);
    dq_.resize(n_);
    RD_.resize(n_);
    SD_.resize(n_);
    base_.resize(n_);
    dq_base_.resize(n_);
    dD_.resize(n_);
    Wm_.resize(plan.twist_rows(), k_);
    W2_.resize(plan.twist_rows(), k_);
    Tm_.resize(n_, k_);
    T2_.resize(n_, k_);
    KT_.resize(n_, k_);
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
    Racc_.resize(n_);
    A_.resize(12, 12);
    x_.resize(12);
  }

  int size() const { return size_; }
  int y_of_row(int r) const { return y_of_row_[std::size_t(r)]; }
  const std::vector<int>& cut_rows() const { return cut_rows_; }
  /// The step's base configuration (the predictor's) and its increment from q1.
  Vector& base() { return base_; }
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
    const Vector& v1 = *v1_;
    const double h = h_;
    const double c = 0.5 * h * h;
    const double tm = t1_ + 0.5 * h;
    const double t2 = t1_ + h;
    plan_.increment(base_, y.head(k_), dD_);
    q2_ = base_ + dD_;
    dq_ = dq_base_ + dD_;
    qm_ = q1 + 0.5 * dq_;
    RD_.setZero();
    SD_.setZero();
    R.setZero();
    S.setZero();
    const bool jac = J != nullptr;
    if (jac) {
      plan_.tangent(q2_, W2_, T2_);
      KT_.setZero();
    }
    for (const auto& bp : sys_.bodies()) {
      const Body& b = *bp;
      const int o = b.offset(), nc = b.coordinate_count();
      const Matrix& M = b.mass_matrix();
      for (int i = 0; i < nc; ++i) {
        double r = 0.0, s = 0.0;
        for (int j = 0; j < nc; ++j) {
          const double m = M(i, j);
          if (m == 0.0) continue;
          r += m * (dq_[o + j] - h * v1[o + j]);
          s += std::abs(m) * (std::abs(dq_[o + j]) + std::abs(h * v1[o + j]));
        }
        RD_[o + i] += r;
        SD_[o + i] += s;
      }
      if (jac) KT_.middleRows(o, nc).noalias() += M * T2_.middleRows(o, nc);
    }
    for (const auto& p : sys_.potentials()) {
      const int kl = p->local_size();
      auto q1l = a_.head(kl), q2l = b_.head(kl), dV = c_.head(kl);
      gather(*p, q1, q1l);
      gather(*p, q2_, q2l);
      p->discrete_gradient(q1l, q2l, dV);
      scatter(p->dofs(), dV, c);
      if (jac && !p->has_zero_hessian()) {
        auto H = H_.topLeftCorner(kl, kl);
        p->discrete_gradient_derivative(q1l, q2l, H);
        add_hessian(p->dofs(), H, c);
      }
    }
    if (!sys_.forces().empty()) vm_ = dq_ / h;
    for (const auto& f : sys_.forces()) {
      const int kl = f->local_size();
      auto qml = a_.head(kl), vml = b_.head(kl), Q = c_.head(kl);
      gather(*f, qm_, qml);
      gather(*f, vm_, vml);
      f->evaluate(qml, vml, tm, Q);
      scatter(f->dofs(), Q, -c);
      if (jac) {
        auto dQq = H_.topLeftCorner(kl, kl), dQv = H2_.topLeftCorner(kl, kl);
        f->jacobians(qml, vml, tm, dQq, dQv);
        dQq = -0.5 * c * dQq - (c / h) * dQv;  // d Q(qm, vm)/d q2, times -(h^2/2)
        add_hessian(f->dofs(), dQq, 1.0);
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
        auto q1l = a_.head(kl), q2l = b_.head(kl);
        gather(con, q1, q1l);
        gather(con, q2_, q2l);
        auto H = H_.topLeftCorner(kl, kl);
        con.discrete_gradient_derivative(q1l, q2l, tm, lambda_E_.segment(eliminated_first_[e], r),
                                         H);
        add_hessian(con.dofs(), H, c);
      }
    // The midpoint null-space matrix: the reduced rows are Tm^T (...).
    if (reduced) plan_.tangent(qm_, Wm_, Tm_, &q1, &q2_);
    double* values = jac ? J->values() : nullptr;
    for (int ci : plan_.cut()) {
      const Constraint& con = *sys_.constraints()[std::size_t(ci)];
      const int kl = con.local_size(), r = con.rows();
      const int row0 = sys_.row_offset(std::size_t(ci));
      auto q1l = a_.head(kl), q2l = b_.head(kl);
      auto mu = mu_.head(r), g = g_.head(r);
      auto Gd = Gd_.topLeftCorner(r, kl), G = G_.topLeftCorner(r, kl);
      gather(con, q1, q1l);
      gather(con, q2_, q2l);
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
        double s = std::abs(g[i]);
        for (int j = 0; j < kl; ++j) s += std::abs(G(i, j) * q2l[j]);
        S[yr] = s;
      }
      if (jac) {
        auto H = H_.topLeftCorner(kl, kl);
        con.discrete_gradient_derivative(q1l, q2l, tm, mu, H);
        add_hessian(dofs, H, 1.0);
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
    // The reduced momentum rows and their term sizes.
    R.head(k_).noalias() = Tm_.transpose() * RD_;
    for (Index j = 0; j < k_; ++j) {
      double s = 0.0;
      for (Index i = 0; i < n_; ++i) s += std::abs(Tm_(i, j)) * SD_[i];
      S[j] = s;
    }
    if (jac) {
      Eigen::Map<Matrix> Jd(values, size_, size_);
      Jd.topLeftCorner(k_, k_).noalias() = Tm_.transpose() * KT_;
    }
  }

  // lambda_E from the momentum rows at y: R_D = -Gd_E^T mu_E, solved body by
  // body from the leaves up. A body's 12 rows hold its own rows' and its
  // joint's multipliers (6 + rows of the joint <= 12): least squares, exact
  // when the step converged; the joint's force on the parent is then moved
  // into the parent's rows.
  // q2, its increment and R_D at the converged y (after the polish).
  void finish(const Vector& y) { evaluate_rows(y, R_rec_, S_rec_, nullptr, false); }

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
    const double q_scale = q1_->cwiseAbs().maxCoeff();
    const double tiny = std::numeric_limits<double>::min();
    const double d_scale = std::max(increment_scale_, y.head(k_).cwiseAbs().maxCoeff());
    floor.head(k_).setConstant(1e-6 * d_scale + 1e-5 * q_scale + tiny);
    const Index m = size_ - k_;
    if (m > 0) {
      const double mu_scale = y.tail(m).cwiseAbs().maxCoeff();
      floor.tail(m).setConstant(1e-6 * mu_scale + 1e-5 * mass_scale_ * q_scale + tiny);
    }
  }

 private:
  void scatter(const std::vector<int>& dofs, const VectorView& local, double scale) {
    for (std::size_t j = 0; j < dofs.size(); ++j) {
      const double x = scale * local[Index(j)];
      RD_[dofs[j]] += x;
      SD_[dofs[j]] += std::abs(x);
    }
  }
  // KT += scale H T2[dofs]: a component's block of K times the tangent.
  void add_hessian(const std::vector<int>& dofs, const MatrixView& H, double scale) {
    const Index kl = Index(dofs.size());
    auto Tl = Tl_.topRows(kl);
    for (Index j = 0; j < kl; ++j) Tl.row(j) = T2_.row(dofs[std::size_t(j)]);
    auto HT = HT_.topRows(kl);
    HT.noalias() = H * Tl;
    for (Index j = 0; j < kl; ++j) KT_.row(dofs[std::size_t(j)]) += scale * HT.row(j);
  }

  const System& sys_;
  const Plan& plan_;
  int n_, k_, size_ = 0;
  std::vector<int> cut_rows_;
  std::vector<int> y_of_row_;
  bool exact_jacobian_;
  double mass_scale_ = 0.0;
  double t1_ = 0.0, h_ = 0.0, increment_scale_ = 0.0;
  const Vector* q1_ = nullptr;
  const Vector* v1_ = nullptr;
  Vector a_, b_, c_, mu_, g_;
  Matrix Gd_, G_, H_, H2_, Tl_, HT_;
  Vector q2_, qm_, vm_, dq_, RD_, SD_, base_, dq_base_, dD_;
  Matrix Wm_, W2_, Tm_, T2_, KT_;
  Vector lambda_E_;
  std::vector<int> eliminated_first_;  // first entry in mu_E_ of each eliminated constraint
  std::vector<int> joint_of_node_, internal_of_node_;  // their indices into Plan::eliminated()
  // A body's rows: at most 12 (a rigid body) by 12 (its 6 rows and a fixed joint's 6).
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 12>;
  Vector Racc_, R_rec_, S_rec_;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1> x_;
  Small A_, N_;
  Eigen::LDLT<Small> ldlt_;
};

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
      << " cut rows, dense";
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
  Matrix W(plan_->twist_rows(), plan_->unknowns());
  P.resize(system_.coordinate_count(), plan_->unknowns());
  plan_->tangent(q, W, P);
}

void ReducedScheme::discrete_null_space_matrix(const Vector& q1, const Vector& q2,
                                               Matrix& P) const {
  if (!plan_) throw std::logic_error("ReducedScheme: call initialize() first");
  Matrix W(plan_->twist_rows(), plan_->unknowns());
  P.resize(system_.coordinate_count(), plan_->unknowns());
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
    Matrix G(system_.constraint_count(), n), W(plan_->twist_rows(), k), T(n, k);
    system_.constraint_jacobian(s0.q, s0.t, G);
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
  problem_ = std::make_unique<Problem>(system_, *plan_, kept, options_.exact_jacobian);
  const int size = problem_->size();
  std::vector<std::pair<int, int>> entries;
  entries.reserve(std::size_t(size) * std::size_t(size));
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) entries.emplace_back(i, j);
  J_ = std::make_unique<JacobianMatrix>(size, entries, Storage::Dense);
  newton_ = NewtonSolver(size);
  y_ = Vector::Zero(size);
  rhs_ = Vector::Zero(n);
  u_ = Vector::Zero(k);
  work_W_.resize(plan_->twist_rows(), k);
  work_T_.resize(n, k);
  N_.resize(k, k);
  state_ = s0;
  index1_accelerations(system_, state_, accel_, state_.lambda);
  {
    const auto& rows = plan_->eliminated_rows();
    Vector& lE = problem_->eliminated_multipliers();
    for (std::size_t i = 0; i < rows.size(); ++i) lE[Index(i)] = state_.lambda[rows[i]];
  }
  account_ = {};
  meter_ = StepWorkMeter(system_);
  steps_ = 0;
  logger()->debug("reduced step: {} bodies, {} free roots, {} tree increments, {} cut rows",
                  system_.bodies().size(), plan_->free_roots(), k, kept.size());
}

StepReport ReducedScheme::advance(double h) {
  if (!problem_) throw std::logic_error("ReducedScheme::advance(): call initialize() first");
  const int n = system_.coordinate_count();
  const int k = plan_->unknowns();
  Problem& P = *problem_;
  // Predictor: the Taylor step h v + h^2 a / 2 mapped to the increments by
  // least squares on the tangent at q1, then reparametrized (on the
  // constraints); Newton corrects from there.
  rhs_ = h * state_.v + (0.5 * h * h) * accel_;
  plan_->tangent(state_.q, work_W_, work_T_);
  N_.noalias() = work_T_.transpose() * work_T_;
  u_.noalias() = work_T_.transpose() * rhs_;
  ldlt_.compute(N_);
  ldlt_.solveInPlace(u_);
  plan_->increment(state_.q, u_, P.base_increment());
  P.base() = state_.q + P.base_increment();
  y_.head(k).setZero();
  const auto& cut = P.cut_rows();
  for (std::size_t i = 0; i < cut.size(); ++i)
    y_[k + Index(i)] = (0.5 * h * h) * state_.lambda[cut[i]];
  q1_ = state_.q;  // the step's start, read by the step equations while the state moves on
  v1_ = state_.v;
  P.set_step(state_.t, h, q1_, v1_, u_.cwiseAbs().maxCoeff());
  const NewtonResult nr = newton_.solve(P, *J_, y_, options_.newton);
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
  P.finish(y_);
  // The eliminated multipliers: the exact Jacobian of the next step needs
  // them; the state carries them only when asked for.
  if (options_.exact_jacobian || options_.recover_multipliers) P.recover();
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
  c.carried = problem_->eliminated_multipliers();
  c.account = account_;
  c.steps = steps_;
}

void ReducedScheme::restore(const StepCheckpoint& c) {
  if (!problem_) throw std::logic_error("ReducedScheme::restore(): call initialize() first");
  state_ = c.state;
  accel_ = c.accel;
  problem_->eliminated_multipliers() = c.carried;
  account_ = c.account;
  steps_ = c.steps;
}

}  // namespace hamilton
