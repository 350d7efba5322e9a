#include "hamilton/system.hpp"

#include <set>

#include "hamilton/errors.hpp"

namespace hamilton {

void System::require_open() const {
  if (finalized_) throw std::logic_error("System: components cannot be added after finalize()");
}

Body& System::add_body(std::unique_ptr<Body> body) {
  require_open();
  bodies_.push_back(std::move(body));
  return *bodies_.back();
}
Constraint& System::add_constraint(std::unique_ptr<Constraint> c) {
  require_open();
  if (c->is_unilateral()) {
    unilateral_.push_back(std::move(c));
    return *unilateral_.back();
  }
  constraints_.push_back(std::move(c));
  return *constraints_.back();
}
Potential& System::add_potential(std::unique_ptr<Potential> p) {
  require_open();
  potentials_.push_back(std::move(p));
  return *potentials_.back();
}
Force& System::add_force(std::unique_ptr<Force> f) {
  if (finalized_) {
    // A force adds no coordinates or rows: numbered on its own (a loaded
    // model gets the host's input loads this way, simulation.hpp).
    for (const Body* b : f->bodies())
      if (find_body(b->name()) != b)
        throw ModelError("effect '" + f->name() + "' acts on body '" + b->name() +
                         "', which is not in this system");
    if (find_body(f->name()) || find_constraint(f->name()))
      throw ModelError("duplicate name '" + f->name() + "' (effect)");
    for (const auto& e : potentials_)
      if (e->name() == f->name()) throw ModelError("duplicate name '" + f->name() + "' (effect)");
    for (const auto& e : forces_)
      if (e->name() == f->name()) throw ModelError("duplicate name '" + f->name() + "' (effect)");
    f->assign_dofs();
  }
  forces_.push_back(std::move(f));
  return *forces_.back();
}

void System::finalize() {
  require_open();
  std::set<std::string> names;
  auto unique_name = [&names](const std::string& kind, const std::string& name) {
    if (name.empty()) throw ModelError(kind + " with an empty name");
    if (!names.insert(name).second)
      throw ModelError("duplicate name '" + name + "' (" + kind + ")");
  };
  n_ = 0;
  for (auto& b : bodies_) {
    unique_name("body", b->name());
    b->set_offset(n_);
    n_ += b->coordinate_count();
  }
  // Internal rows (directors) first, so that a body's rows sit together.
  std::vector<std::unique_ptr<Constraint>> all;
  for (auto& b : bodies_)
    for (auto& c : b->internal_constraints()) all.push_back(std::move(c));
  internal_count_ = all.size();
  for (auto& c : constraints_) all.push_back(std::move(c));
  constraints_ = std::move(all);
  m_ = 0;
  row_offsets_.clear();
  for (auto& c : constraints_) {
    if (c->bodies().empty()) throw ModelError("joint '" + c->name() + "' attaches to no body");
    unique_name("joint", c->name());
    c->assign_dofs();
    row_offsets_.push_back(m_);
    m_ += c->rows();
  }
  unilateral_rows_ = 0;
  unilateral_offsets_.clear();
  for (auto& c : unilateral_) {
    if (c->bodies().empty()) throw ModelError("joint '" + c->name() + "' attaches to no body");
    unique_name("joint", c->name());
    c->assign_dofs();
    unilateral_offsets_.push_back(unilateral_rows_);
    unilateral_rows_ += c->rows();
  }
  for (auto& p : potentials_) {
    unique_name("effect", p->name());
    p->assign_dofs();
  }
  for (auto& f : forces_) {
    unique_name("effect", f->name());
    f->assign_dofs();
  }
  if (n_ == 0) throw ModelError("the model has no body with coordinates");
  finalized_ = true;
}

const Body* System::find_body(const std::string& name) const {
  for (const auto& b : bodies_)
    if (b->name() == name) return b.get();
  return nullptr;
}

const Constraint* System::find_constraint(const std::string& name) const {
  for (const auto& c : constraints_)
    if (c->name() == name) return c.get();
  for (const auto& c : unilateral_)
    if (c->name() == name) return c.get();
  return nullptr;
}

EquationOrigin System::unilateral_origin(int row) const {
  for (std::size_t c = 0; c < unilateral_.size(); ++c) {
    const int r0 = unilateral_offsets_[c];
    if (row >= r0 && row < r0 + unilateral_[c]->rows())
      return {unilateral_[c]->name(),
              std::string(unilateral_[c]->type()) + " " + unilateral_[c]->row_label(row - r0)};
  }
  return {"?", "unilateral row " + std::to_string(row)};
}

void System::gaps(const VectorView& q, double t, VectorOut phi) const {
  for (std::size_t c = 0; c < unilateral_.size(); ++c) {
    const Constraint& con = *unilateral_[c];
    Vector local(con.local_size()), g(con.rows());
    gather(con, q, local);
    con.evaluate(local, t, g);
    phi.segment(unilateral_offsets_[c], con.rows()) = g;
  }
}

std::vector<std::string> System::coordinate_names() const {
  std::vector<std::string> out;
  for (const auto& b : bodies_)
    for (int i = 0; i < b->coordinate_count(); ++i)
      out.push_back(b->name() + "." + b->coordinate_name(i));
  return out;
}

EquationOrigin System::coordinate_origin(int i) const {
  for (const auto& b : bodies_)
    if (i >= b->offset() && i < b->offset() + b->coordinate_count())
      return {b->name(), "momentum balance, coordinate " + b->coordinate_name(i - b->offset())};
  return {"?", "coordinate " + std::to_string(i)};
}

EquationOrigin System::constraint_origin(int row) const {
  for (std::size_t c = 0; c < constraints_.size(); ++c) {
    const int r0 = row_offsets_[c];
    if (row >= r0 && row < r0 + constraints_[c]->rows())
      return {constraints_[c]->name(),
              std::string(constraints_[c]->type()) + " " + constraints_[c]->row_label(row - r0)};
  }
  return {"?", "constraint row " + std::to_string(row)};
}

Matrix System::mass_matrix() const {
  Matrix M = Matrix::Zero(n_, n_);
  for (const auto& b : bodies_) {
    const int k = b->coordinate_count();
    M.block(b->offset(), b->offset(), k, k) = b->mass_matrix();
  }
  return M;
}

double System::kinetic_energy(const VectorView& v) const {
  double T = 0.0;
  for (const auto& b : bodies_) {
    const Matrix& Mb = b->mass_matrix();
    const int o = b->offset();
    const int k = b->coordinate_count();
    for (int j = 0; j < k; ++j)
      for (int i = 0; i < k; ++i) T += v[o + i] * Mb(i, j) * v[o + j];
  }
  return 0.5 * T;
}

double System::potential_energy(const VectorView& q) const {
  double V = 0.0;
  for (const auto& p : potentials_) {
    Vector ql(p->local_size());
    gather(*p, q, ql);
    V += p->energy(ql);
  }
  return V;
}

void System::constraints(const VectorView& q, double t, VectorOut g) const {
  for (std::size_t c = 0; c < constraints_.size(); ++c) {
    const auto& con = *constraints_[c];
    Vector ql(con.local_size());
    gather(con, q, ql);
    con.evaluate(ql, t, g.segment(row_offsets_[c], con.rows()));
  }
}

void System::constraint_jacobian(const VectorView& q, double t, MatrixOut G) const {
  G.setZero();
  for (std::size_t c = 0; c < constraints_.size(); ++c) {
    const auto& con = *constraints_[c];
    Vector ql(con.local_size());
    gather(con, q, ql);
    Matrix Gl(con.rows(), con.local_size());
    con.jacobian(ql, t, Gl);
    for (int k = 0; k < con.local_size(); ++k)
      G.block(row_offsets_[c], con.dofs()[static_cast<std::size_t>(k)], con.rows(), 1) += Gl.col(k);
  }
}

void System::constraint_time_derivative(const VectorView& q, double t, VectorOut g_t) const {
  for (std::size_t c = 0; c < constraints_.size(); ++c) {
    const auto& con = *constraints_[c];
    Vector ql(con.local_size());
    gather(con, q, ql);
    con.time_derivative(ql, t, g_t.segment(row_offsets_[c], con.rows()));
  }
}

void System::acceleration_bias(const VectorView& q, const VectorView& v, double t,
                               VectorOut b) const {
  for (std::size_t c = 0; c < constraints_.size(); ++c) {
    const auto& con = *constraints_[c];
    Vector ql(con.local_size()), vl(con.local_size());
    gather(con, q, ql);
    gather(con, v, vl);
    con.acceleration_bias(ql, vl, t, b.segment(row_offsets_[c], con.rows()));
  }
}

void System::applied_force(const VectorView& q, const VectorView& v, double t, VectorOut f) const {
  f.setZero();
  for (const auto& p : potentials_) {
    Vector ql(p->local_size()), dV(p->local_size());
    gather(*p, q, ql);
    p->gradient(ql, dV);
    for (int k = 0; k < p->local_size(); ++k) f[p->dofs()[static_cast<std::size_t>(k)]] -= dV[k];
  }
  for (const auto& fo : forces_) {
    Vector ql(fo->local_size()), vl(fo->local_size()), Q(fo->local_size());
    gather(*fo, q, ql);
    gather(*fo, v, vl);
    fo->evaluate(ql, vl, t, Q);
    for (int k = 0; k < fo->local_size(); ++k) f[fo->dofs()[static_cast<std::size_t>(k)]] += Q[k];
  }
}

}  // namespace hamilton
