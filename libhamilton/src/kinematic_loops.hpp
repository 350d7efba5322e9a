#pragma once
// The closed loops of a model's joint graph: bodies and the world are the
// nodes, each joint an edge between its first two bodies (the world when it
// names one). Walking the joints in declaration order, a joint whose ends are
// already connected closes one loop (a fundamental cycle basis), so a tree
// has none and the four-bar has one.

#include <cstddef>
#include <string>
#include <vector>

#include "hamilton/system.hpp"

namespace hamilton {

/// A closed loop: the constraint indices of its joints, in declaration
/// order, and its bodies (not the world).
struct KinematicLoop {
  std::vector<std::size_t> joints;
  std::vector<const Body*> bodies;
};

/// One loop per joint that closes a cycle of the joints before it.
std::vector<KinematicLoop> kinematic_loops(const System& system);

/// "the loop of joints 'A', 'B', 'D', 'C'" for every loop through
/// constraint c (a joint on it, or the internal rows of a body on it),
/// joined by "; "; empty when it lies on none.
std::string loops_through(const System& system, std::size_t c);

}  // namespace hamilton
