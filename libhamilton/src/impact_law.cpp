#include "hamilton/impact_law.hpp"

#include <cmath>
#include <limits>
#include <utility>

#include "saddle_point_system.hpp"

namespace hamilton {

FactoredMass::FactoredMass(const Matrix& mass)
    : llt(mass), matrix(mass), norm_inf(mass.cwiseAbs().rowwise().sum().maxCoeff()) {}

ImpactLaw::ImpactLaw(const FactoredMass& mass, Matrix held) : mass_(mass), held_(std::move(held)) {
  // No held rows (a free body): nothing to project on, and Eigen's
  // triangular solve must not see an empty right-hand side.
  if (held_.rows() == 0) return;
  minv_ht_ = mass.llt.solve(held_.transpose());
  schur_.compute(held_ * minv_ht_);
}

ImpactLaw::ImpactLaw(const FactoredMass& mass, SaddlePointSystem& held)
    : mass_(mass), saddle_(&held) {}

Vector ImpactLaw::saddle_solve(const Vector& f) const {
  Vector x(f.size()), y(saddle_->rows());
  saddle_->solve(f, Vector::Zero(saddle_->rows()), x, y);
  return x;
}

Vector ImpactLaw::projected_inverse(const Vector& f) const {
  return saddle_ ? saddle_solve(f) : project(mass_.llt.solve(f));
}

Vector ImpactLaw::project(const Vector& x) const {
  if (held_.rows() == 0) return x;
  return x - minv_ht_ * schur_.solve(held_ * x);
}

bool ImpactLaw::fixed(const Vector& g, double inverse_mass, double relative) const {
  return !(inverse_mass > relative * g.squaredNorm() / mass_.norm_inf);
}

Vector ImpactLaw::tangential(const Vector& v) const {
  return saddle_ ? saddle_solve(mass_.matrix * v) : project(v);
}

Vector ImpactLaw::defect_impulse(const Vector& v) const {
  if (saddle_) {
    Vector x(v.size()), y(saddle_->rows());
    saddle_->solve(mass_.matrix * v, Vector::Zero(saddle_->rows()), x, y);
    return y;
  }
  if (held_.rows() == 0) return Vector();
  return schur_.solve(held_ * v);
}

ImpactJump ImpactLaw::jump(const Vector& v_minus, const Vector& v_T, const Vector& g,
                           double e) const {
  const Vector x = projected_inverse(g);  // P_H M^-1 g^T
  ImpactJump j;
  j.inverse_mass = g.dot(x);
  j.approach = g.dot(v_T);
  // g M^-1 g^T >= |g|^2 / |M|_inf: W far below it is round-off of zero.
  if (fixed(g, j.inverse_mass, 1e3 * std::numeric_limits<double>::epsilon())) {
    j.v_plus = v_minus;
    j.approach = 0.0;
    return j;
  }
  j.v_plus = v_minus - ((1.0 + e) * j.approach / j.inverse_mass) * x;
  j.loss = 0.5 * (1.0 - e * e) * j.approach * j.approach / j.inverse_mass;
  return j;
}

}  // namespace hamilton
