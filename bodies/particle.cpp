#include "particle.hpp"

#include <cmath>

#include "hamilton/errors.hpp"

namespace hamilton {

Particle::Particle(std::string name, double mass) : Body(std::move(name)), mass_(mass) {
  if (!(std::isfinite(mass) && mass > 0.0))
    throw ModelError("body '" + this->name() + "': mass must be positive and finite (got " +
                     std::to_string(mass) + " kg)");
  mass_matrix_ = mass * Matrix::Identity(3, 3);
}

std::string Particle::coordinate_name(int i) const {
  static const char* names[] = {"x", "y", "z"};
  return names[i];
}

Matrix Particle::point_map(const Vector3& xi_B) const {
  if (xi_B.norm() != 0.0)
    throw ModelError("body '" + name() +
                     "' is a particle: a joint or effect can attach only at its "
                     "position (point [0, 0, 0])");
  return Matrix::Identity(3, 3);
}

}  // namespace hamilton
