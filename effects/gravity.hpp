#pragma once
// Uniform gravity: V = - sum_b m_b g . x_cm,b. Linear in q (the centre of
// mass is a linear map of every body's coordinates), so the midpoint gradient
// is exact and the Hessian is zero: it adds no Newton-matrix block.

#include "hamilton/potential.hpp"

namespace hamilton {

class Gravity final : public Potential {
 public:
  /// g: acceleration of gravity in m/s^2, e.g. (0, 0, -9.81).
  Gravity(std::string name, std::vector<const Body*> bodies, const Vector3& g);

  std::string_view type() const override { return "gravity"; }
  const Vector3& acceleration() const { return g_; }
  double energy(const VectorView& q) const override { return -force_.dot(q); }
  void gradient(const VectorView&, VectorOut dV) const override { dV = -force_; }
  void hessian(const VectorView&, MatrixOut H) const override { H.setZero(); }
  bool is_quadratic() const override { return true; }
  void discrete_gradient(const VectorView&, const VectorView&, VectorOut dV) const override {
    // A plain loop: at a particle's three coordinates Eigen's run-time-sized
    // assignment costs several times the copy.
    for (Index i = 0; i < force_.size(); ++i) dV[i] = -force_[i];
  }
  bool has_zero_hessian() const override { return true; }

 private:
  Vector3 g_;
  Vector force_;  ///< generalized gravity force, local coordinates
};

}  // namespace hamilton
