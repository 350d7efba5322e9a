#include "kinematic_loops.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "hamilton/body.hpp"
#include "hamilton/constraint.hpp"

namespace hamilton {

std::vector<KinematicLoop> kinematic_loops(const System& system) {
  // Nodes: the bodies in System order, then the world.
  const auto& all_bodies = system.bodies();
  std::map<const Body*, std::size_t> node;
  for (std::size_t b = 0; b < all_bodies.size(); ++b) node[all_bodies[b].get()] = b;
  const std::size_t world = all_bodies.size();
  auto node_of = [&](const Body* b) { return b ? node.at(b) : world; };

  std::vector<std::size_t> root(world + 1);
  std::iota(root.begin(), root.end(), std::size_t{0});
  auto find = [&](std::size_t x) {
    while (root[x] != x) x = root[x] = root[root[x]];
    return x;
  };
  // The spanning forest so far: per node, (neighbour, joint) pairs.
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> tree(world + 1);
  std::vector<KinematicLoop> loops;
  const auto& cs = system.constraints();
  for (std::size_t c = system.internal_constraint_count(); c < cs.size(); ++c) {
    const auto& bodies = cs[c]->bodies();
    const std::size_t a = node_of(bodies.empty() ? nullptr : bodies[0]);
    const std::size_t b = node_of(bodies.size() > 1 ? bodies[1] : nullptr);
    if (find(a) != find(b)) {
      root[find(a)] = find(b);
      tree[a].emplace_back(b, c);
      tree[b].emplace_back(a, c);
      continue;
    }
    // The tree path from a to b, by a search from a recording how each node
    // was reached; with joint c it closes the loop.
    std::vector<std::pair<std::size_t, std::size_t>> came_from(world + 1, {world + 1, 0});
    std::vector<std::size_t> frontier{a};
    came_from[a] = {a, 0};
    while (!frontier.empty() && came_from[b].first > world) {
      const std::size_t x = frontier.back();
      frontier.pop_back();
      for (const auto& [y, joint] : tree[x])
        if (came_from[y].first > world) {
          came_from[y] = {x, joint};
          frontier.push_back(y);
        }
    }
    KinematicLoop loop;
    loop.joints.push_back(c);
    for (std::size_t x = b; x != a; x = came_from[x].first) {
      loop.joints.push_back(came_from[x].second);
      if (x != world) loop.bodies.push_back(all_bodies[x].get());
    }
    if (a != world) loop.bodies.push_back(all_bodies[a].get());
    std::sort(loop.joints.begin(), loop.joints.end());
    loops.push_back(std::move(loop));
  }
  return loops;
}

std::string loops_through(const System& system, std::size_t c) {
  const bool internal = c < system.internal_constraint_count();
  const auto& mine = system.constraints()[c]->bodies();
  const Body* body = internal && !mine.empty() ? mine[0] : nullptr;
  std::string out;
  for (const KinematicLoop& loop : kinematic_loops(system)) {
    const bool on_it =
        internal ? std::find(loop.bodies.begin(), loop.bodies.end(), body) != loop.bodies.end()
                 : std::find(loop.joints.begin(), loop.joints.end(), c) != loop.joints.end();
    if (!on_it) continue;
    out += out.empty() ? "the loop of joints " : "; the loop of joints ";
    for (std::size_t k = 0; k < loop.joints.size(); ++k)
      out += (k ? ", '" : "'") + system.constraints()[loop.joints[k]]->name() + "'";
  }
  return out;
}

}  // namespace hamilton
