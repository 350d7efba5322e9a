#pragma once
// A capability a constraint may declare (Constraint::particle_on_surface()):
// "I hold one body's point on a surface". The bowl-only baselines (the
// implicit scheme, CVODE's minimal form) ask the system for it, so that they
// need no joint class; which joint declares it is the joint's business.

namespace hamilton {

class Body;
class GraphSurface;
class System;

struct ParticleOnSurface {
  const Body* body = nullptr;  ///< the body whose point is held
  const GraphSurface* graph =
      nullptr;  ///< the surface as z = f(x, y); nullptr if it has no graph form
};

/// The capability of the system's one constraint, or nullptr when the system
/// has not exactly one constraint or that one does not declare it.
const ParticleOnSurface* single_particle_on_surface(const System& system);

}  // namespace hamilton
