#include "particle.hpp"

#include <cmath>

#include "hamilton/errors.hpp"
#include "model/component_type.hpp"
#include "model/field_readers.hpp"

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

HAMILTON_COMPONENT_TYPE(body, particle) {
  using namespace hamilton;
  ComponentType t;
  t.summary = "a point mass: 3 coordinates (its position), no orientation";
  t.fields = {
      {"name", "", "", "the body's name, used by joints and effects"},
      {"mass", "kg", "", "positive"},
      {"position", "m", "", "initial [x, y, z] in world; an entry may be 'free'"},
      {"velocity", "m/s", "[0, 0, 0]", "initial velocity; an entry may be 'free'"},
  };
  t.build_body = [](YamlMap& node, const std::string& name, const BuildContext&) {
    const double mass = node.required("mass").positive_number();  // kg
    BuiltBody out;
    out.body = std::make_unique<Particle>(name, mass);
    out.position = Vector::Zero(3);
    out.velocity = Vector::Zero(3);
    out.position_free.resize(3);
    out.velocity_free.resize(3);
    read_initial_vector3(node.required("position"), out.position, out.position_free);  // m
    if (auto v = node.optional("velocity"))
      read_initial_vector3(*v, out.velocity, out.velocity_free);
    return out;
  };
  t.conformance = ConformanceFixture{
      {},
      {{"a particle",
        "bodies:\n  - {name: tested, type: particle, mass: 0.7, position: [0.1, -0.2, 0.3]}\n"}}};
  return t;
}
