#include "unknown_blocks.hpp"

namespace hamilton {

std::vector<int> unknown_blocks(const System& system, const std::vector<int>& y_row, int size) {
  std::vector<int> block(static_cast<std::size_t>(size), -1);
  const auto& bodies = system.bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b)
    for (int k = 0; k < bodies[b]->coordinate_count(); ++k)
      block[static_cast<std::size_t>(bodies[b]->offset() + k)] = static_cast<int>(b);
  int next = static_cast<int>(bodies.size());
  for (int i = 0; i < system.coordinate_count(); ++i)
    if (block[static_cast<std::size_t>(i)] < 0) block[static_cast<std::size_t>(i)] = next++;
  const auto& constraints = system.constraints();
  for (std::size_t c = 0; c < constraints.size(); ++c) {
    const auto& dofs = constraints[c]->dofs();
    // A body's own rows join its block. Not a joint to the ground: eliminated
    // with the body it would leave the body's block without the free motion
    // the next joint's rows need (a zero pivot in that joint's block).
    int own = -1;
    if (c < system.internal_constraint_count() && !dofs.empty()) {
      own = block[static_cast<std::size_t>(dofs.front())];
      for (int d : dofs)
        if (block[static_cast<std::size_t>(d)] != own) own = -1;
      if (own >= static_cast<int>(bodies.size())) own = -1;
    }
    bool any = false;
    for (int r = 0; r < constraints[c]->rows(); ++r) {
      const int y = y_row[static_cast<std::size_t>(system.row_offset(c) + r)];
      if (y < 0) continue;
      block[static_cast<std::size_t>(y)] = own >= 0 ? own : next;
      any = true;
    }
    if (own < 0 && any) ++next;
  }
  // What no body or constraint row claims (a unilateral row's multiplier)
  // is a block of its own.
  for (int& b : block)
    if (b < 0) b = next++;
  return block;
}

}  // namespace hamilton
