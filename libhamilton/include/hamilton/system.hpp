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

/// Where a global equation comes from, for failure reports.
struct EquationOrigin {
  std::string component;  ///< body or joint name
  std::string equation;   ///< e.g. "momentum balance, coordinate z"
};

/// The components a model declares, numbered by finalize().
class System {
 public:
  System() = default;
  System(System&&) = default;
  System& operator=(System&&) = default;

  /// Constructs a body of type T in place and adds it (before finalize()).
  template <class T, class... Args>
  T& emplace_body(Args&&... args) {
    return static_cast<T&>(add_body(std::make_unique<T>(std::forward<Args>(args)...)));
  }
  /// Adds a body (before finalize()); throws ModelError for a duplicate name.
  Body& add_body(std::unique_ptr<Body> body);
  /// Adds a joint (before finalize()); throws ModelError for a duplicate name.
  /// A unilateral one (Constraint::is_unilateral()) goes to
  /// unilateral_constraints(), not constraints().
  Constraint& add_constraint(std::unique_ptr<Constraint> constraint);
  /// Adds a conservative effect (before finalize()).
  Potential& add_potential(std::unique_ptr<Potential> potential);
  /// A force may also be added after finalize() (it adds no coordinates or
  /// rows), before any scheme is initialized on the system; throws
  /// ModelError for a duplicate name or a body of another system.
  Force& add_force(std::unique_ptr<Force> force);

  /// Numbers coordinates and rows; checks names. Throws ModelError.
  void finalize();
  /// finalize() has run: the system is immutable.
  bool finalized() const { return finalized_; }

  /// n: generalized coordinates of all bodies.
  int coordinate_count() const { return n_; }
  /// m: constraint rows, the bodies' own first.
  int constraint_count() const { return m_; }

  /// The bodies in declaration order.
  const std::vector<std::unique_ptr<Body>>& bodies() const { return bodies_; }
  /// The bodies' internal constraints, then the joints.
  const std::vector<std::unique_ptr<Constraint>>& constraints() const { return constraints_; }
  /// The conservative effects.
  const std::vector<std::unique_ptr<Potential>>& potentials() const { return potentials_; }
  /// The non-conservative effects.
  const std::vector<std::unique_ptr<Force>>& forces() const { return forces_; }
  /// First global row of constraint c.
  int row_offset(std::size_t c) const { return row_offsets_[c]; }
  /// Contacts and joint limits (Constraint::is_unilateral()): gaps g >= 0,
  /// numbered apart from the bilateral rows (0 .. unilateral_row_count()).
  /// Empty for a model without them: nothing of theirs is evaluated then.
  const std::vector<std::unique_ptr<Constraint>>& unilateral_constraints() const {
    return unilateral_;
  }
  int unilateral_row_count() const { return unilateral_rows_; }
  /// First unilateral row of unilateral constraint c.
  int unilateral_row_offset(std::size_t c) const { return unilateral_offsets_[c]; }
  /// The unilateral constraint and row label of unilateral row `row`.
  EquationOrigin unilateral_origin(int row) const;
  /// The gaps of every unilateral row at q (unilateral_row_count() values).
  void gaps(const VectorView& q, double t, VectorOut phi) const;
  /// Bodies' own rows (directors) come first: constraints [0, internal_count()).
  std::size_t internal_constraint_count() const { return internal_count_; }

  /// The body named `name`, or nullptr.
  const Body* find_body(const std::string& name) const;
  /// The joint (or internal constraint) named `name`, or nullptr.
  const Constraint* find_constraint(const std::string& name) const;

  /// "particle.x" for every coordinate, in global order.
  std::vector<std::string> coordinate_names() const;
  /// The body and coordinate name of coordinate i (for messages).
  EquationOrigin coordinate_origin(int i) const;
  /// The constraint and row label of global row `row`.
  EquationOrigin constraint_origin(int row) const;

  /// Dense global mass matrix (diagnostics and baselines; the step uses blocks).
  Matrix mass_matrix() const;
  /// T = v^T M v / 2 (J).
  double kinetic_energy(const VectorView& v) const;
  /// V(q), the sum of the potentials (J).
  double potential_energy(const VectorView& q) const;
  /// T + V (J).
  double energy(const VectorView& q, const VectorView& v) const {
    return kinetic_energy(v) + potential_energy(q);
  }

  /// Whole-system evaluations into caller storage (not for the hot loop of
  /// large systems: they gather through small temporaries).
  /// g(q, t), m values.
  void constraints(const VectorView& q, double t, VectorOut g) const;
  /// G = dg/dq, m x n (dense).
  void constraint_jacobian(const VectorView& q, double t, MatrixOut G) const;
  /// dg/dt at fixed q, m values.
  void constraint_time_derivative(const VectorView& q, double t, VectorOut g_t) const;
  /// The acceleration bias of every row (Constraint::acceleration_bias).
  void acceleration_bias(const VectorView& q, const VectorView& v, double t, VectorOut b) const;
  /// Applied generalized force -dV/dq + Q(q, v, t).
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
  std::vector<std::unique_ptr<Constraint>> unilateral_;
  std::vector<int> unilateral_offsets_;
  int unilateral_rows_ = 0;
};

/// Copies element coordinates out of a global vector: local[k] = global[dofs[k]].
void gather(const Element& e, const VectorView& global, VectorOut local);

}  // namespace hamilton
