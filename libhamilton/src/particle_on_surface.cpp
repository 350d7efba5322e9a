#include "hamilton/particle_on_surface.hpp"

#include "hamilton/system.hpp"

namespace hamilton {

const ParticleOnSurface* single_particle_on_surface(const System& system) {
  if (system.constraints().size() != 1) return nullptr;
  return system.constraints().front()->particle_on_surface();
}

}  // namespace hamilton
