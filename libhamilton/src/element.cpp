#include "hamilton/element.hpp"

#include "hamilton/body.hpp"

namespace hamilton {

Element::Element(std::string name, std::vector<const Body*> bodies)
    : name_(std::move(name)), bodies_(std::move(bodies)) {}

void Element::assign_dofs() {
  dofs_.clear();
  for (const Body* b : bodies_)
    for (int i = 0; i < b->coordinate_count(); ++i) dofs_.push_back(b->offset() + i);
  contiguous_start_ = dofs_.empty() ? -1 : dofs_[0];
  for (std::size_t k = 0; k < dofs_.size(); ++k)
    if (dofs_[k] != dofs_[0] + static_cast<int>(k)) contiguous_start_ = -1;
}

void gather(const Element& e, const VectorView& global, VectorOut local) {
  // dofs() is its bodies' coordinates in turn: a block copy per body.
  Index at = 0;
  for (const Body* b : e.bodies()) {
    const Index n = b->coordinate_count();
    if (n == 12)  // a rigid body: a fixed-size copy (a run-time one costs more than 12 loads)
      local.segment<12>(at) = global.segment<12>(b->offset());
    else if (n == 3)  // a particle
      local.segment<3>(at) = global.segment<3>(b->offset());
    else
      local.segment(at, n) = global.segment(b->offset(), n);
    at += n;
  }
}

}  // namespace hamilton
