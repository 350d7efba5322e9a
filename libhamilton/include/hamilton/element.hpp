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

class Element {
 public:
  Element(std::string name, std::vector<const Body*> bodies);
  virtual ~Element() = default;
  Element(const Element&) = delete;
  Element& operator=(const Element&) = delete;

  const std::string& name() const { return name_; }
  virtual std::string_view type() const = 0;
  const std::vector<const Body*>& bodies() const { return bodies_; }

  // Global coordinate indices of the local coordinates (valid after System::finalize()).
  const std::vector<int>& dofs() const { return dofs_; }
  int local_size() const { return static_cast<int>(dofs_.size()); }
  void assign_dofs();

 private:
  std::string name_;
  std::vector<const Body*> bodies_;
  std::vector<int> dofs_;
};

}  // namespace hamilton
