#include "hamilton/element.hpp"

#include "hamilton/body.hpp"

namespace hamilton {

Element::Element(std::string name, std::vector<const Body*> bodies)
    : name_(std::move(name)), bodies_(std::move(bodies)) {}

void Element::assign_dofs() {
  dofs_.clear();
  for (const Body* b : bodies_)
    for (int i = 0; i < b->coordinate_count(); ++i) dofs_.push_back(b->offset() + i);
}

void gather(const Element& e, const VectorView& global, VectorOut local) {
  const auto& dofs = e.dofs();
  for (std::size_t k = 0; k < dofs.size(); ++k) local[static_cast<Index>(k)] = global[dofs[k]];
}

}  // namespace hamilton
