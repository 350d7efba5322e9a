#include "gravity.hpp"

#include "hamilton/body.hpp"

namespace hamilton {

Gravity::Gravity(std::string name, std::vector<const Body*> bodies, const Vector3& g)
    : Potential(std::move(name), std::move(bodies)), g_(g) {
  int n = 0;
  for (const Body* b : this->bodies()) n += b->coordinate_count();
  force_ = Vector::Zero(n);
  int o = 0;
  for (const Body* b : this->bodies()) {
    // Generalized force of m g applied at the centre of mass: C^T (m g).
    force_.segment(o, b->coordinate_count()) =
        b->point_map(b->centre_of_mass()).transpose() * (b->mass() * g_);
    o += b->coordinate_count();
  }
}

}  // namespace hamilton
