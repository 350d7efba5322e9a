#pragma once
// A point mass: three Cartesian coordinates, mass matrix m I.

#include "hamilton/body.hpp"

namespace hamilton {

class Particle final : public Body {
 public:
  /// Throws ModelError unless mass is finite and positive.
  Particle(std::string name, double mass);

  std::string_view type() const override { return "particle"; }
  int coordinate_count() const override { return 3; }
  std::string coordinate_name(int i) const override;
  const Matrix& mass_matrix() const override { return mass_matrix_; }
  double mass() const override { return mass_; }
  Matrix point_map(const Vector3& xi_B) const override;

 private:
  double mass_;
  Matrix mass_matrix_;
};

}  // namespace hamilton
