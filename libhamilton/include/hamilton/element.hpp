#pragma once
// Elements act on the coordinates of one or more bodies: joints (constraint
// rows), conservative effects (a potential) and non-conservative effects (a
// generalized force). An element sees only its own "local" coordinates, the
// concatenation of its bodies' coordinates in the order of bodies(); the
// System gathers them and scatters the results, so an element never knows
// where it sits in the global system.

#include <string>
#include <string_view>
#include <vector>

#include "hamilton/types.hpp"

namespace hamilton {

class Body;

/// A joint or effect acting on the coordinates of the bodies it names.
class Element {
 public:
  /// `name`: the model's name for it (used in every message); `bodies`: the
  /// bodies whose coordinates form its local vector, in this order.
  Element(std::string name, std::vector<const Body*> bodies);
  virtual ~Element() = default;
  Element(const Element&) = delete;
  Element& operator=(const Element&) = delete;

  /// The model's name of this element.
  const std::string& name() const { return name_; }
  /// The YAML type name ("revolute", "spring", ...).
  virtual std::string_view type() const = 0;
  /// The bodies whose coordinates form the local vector, in order.
  const std::vector<const Body*>& bodies() const { return bodies_; }

  /// Global coordinate indices of the local coordinates (valid after System::finalize()).
  const std::vector<int>& dofs() const { return dofs_; }
  /// Number of local coordinates: the sum of the bodies' coordinate counts.
  int local_size() const { return static_cast<int>(dofs_.size()); }
  /// The first global coordinate where dofs() are one run (a single body's,
  /// or neighbours'), so that its local vectors can be views of the global
  /// ones; -1 where they are not (valid after System::finalize()).
  int contiguous_start() const { return contiguous_start_; }
  /// Fills dofs() from the bodies' offsets; called by System::finalize().
  void assign_dofs();

 private:
  std::string name_;
  std::vector<const Body*> bodies_;
  std::vector<int> dofs_;
  int contiguous_start_ = -1;
};

}  // namespace hamilton
