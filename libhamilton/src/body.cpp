#include "hamilton/body.hpp"

#include "hamilton/constraint.hpp"

namespace hamilton {

std::vector<std::unique_ptr<Constraint>> Body::internal_constraints() const { return {}; }

}  // namespace hamilton
