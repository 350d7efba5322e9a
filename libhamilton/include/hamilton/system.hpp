#pragma once
// A System is the list of components a model declares: bodies (coordinates
// and mass), constraints (joints, and bodies' internal rows), potentials and
// forces (effects). Nothing else is simulated: a scene pays only for what it
// declares. finalize() numbers coordinates and constraint rows; afterwards
// the system is immutable and may be shared by several simulators.

#include <memory>
#include <string>
#include <vector>

#include "hamilton/body.hpp"
#include "hamilton/constraint.hpp"
#include "hamilton/force.hpp"
#include "hamilton/potential.hpp"
#include "hamilton/types.hpp"

namespace hamilton {

// Where a global equation comes from, for failure reports.
struct EquationOrigin {
  std::string component;  // body or joint name
  std::string equation;   // e.g. "momentum balance, coordinate z"
};

class System {
 public:
  System() = default;
  System(System&&) = default;
  System& operator=(System&&) = default;

  template <class T, class... Args>
  T& emplace_body(Args&&... args) {
    return static_cast<T&>(add_body(std::make_unique<T>(std::forward<Args>(args)...)));
  }
  Body& add_body(std::unique_ptr<Body> body);
  Constraint& add_constraint(std::unique_ptr<Constraint> constraint);
  Potential& add_potential(std::unique_ptr<Potential> potential);
  // A force may also be added after finalize() (it adds no coordinates or
  // rows), before any scheme is initialized on the system; throws
  // ModelError for a duplicate name or a body of another system.
  Force& add_force(std::unique_ptr<Force> force);

  // Numbers coordinates and rows; checks names. Throws ModelError.
  void finalize();
  bool finalized() const { return finalized_; }

  int coordinate_count() const { return n_; }
  int constraint_count() const { return m_; }

  const std::vector<std::unique_ptr<Body>>& bodies() const { return bodies_; }
  const std::vector<std::unique_ptr<Constraint>>& constraints() const { return constraints_; }
  const std::vector<std::unique_ptr<Potential>>& potentials() const { return potentials_; }
  const std::vector<std::unique_ptr<Force>>& forces() const { return forces_; }
  // First global row of constraint c.
  int row_offset(std::size_t c) const { return row_offsets_[c]; }
  // Bodies' own rows (directors) come first: constraints [0, internal_count()).
  std::size_t internal_constraint_count() const { return internal_count_; }

  const Body* find_body(const std::string& name) const;
  const Constraint* find_constraint(const std::string& name) const;

  // "particle.x" for every coordinate, in global order.
  std::vector<std::string> coordinate_names() const;
  EquationOrigin coordinate_origin(int i) const;
  EquationOrigin constraint_origin(int row) const;

  // Dense global mass matrix (diagnostics and baselines; the step uses blocks).
  Matrix mass_matrix() const;
  double kinetic_energy(const VectorView& v) const;
  double potential_energy(const VectorView& q) const;
  double energy(const VectorView& q, const VectorView& v) const {
    return kinetic_energy(v) + potential_energy(q);
  }

  // Whole-system evaluations into caller storage (not for the hot loop of
  // large systems: they gather through small temporaries).
  void constraints(const VectorView& q, double t, VectorOut g) const;
  void constraint_jacobian(const VectorView& q, double t, MatrixOut G) const;
  void constraint_time_derivative(const VectorView& q, double t, VectorOut g_t) const;
  void acceleration_bias(const VectorView& q, const VectorView& v, double t, VectorOut b) const;
  // Applied generalized force -dV/dq + Q(q, v, t).
  void applied_force(const VectorView& q, const VectorView& v, double t, VectorOut f) const;

 private:
  void require_open() const;
  bool finalized_ = false;
  int n_ = 0;
  int m_ = 0;
  std::vector<std::unique_ptr<Body>> bodies_;
  std::vector<std::unique_ptr<Constraint>> constraints_;
  std::vector<std::unique_ptr<Potential>> potentials_;
  std::vector<std::unique_ptr<Force>> forces_;
  std::vector<int> row_offsets_;
  std::size_t internal_count_ = 0;
};

// Copies element coordinates out of a global vector: local[k] = global[dofs[k]].
void gather(const Element& e, const VectorView& global, VectorOut local);

}  // namespace hamilton
