#pragma once
// The effect types of the effects library (spring, damper, force, torque,
// viscous_drag) and the surfaces beyond the paraboloid (ellipsoid, sphere,
// plane, cylinder, torus), added to a registry. Their YAML fields are
// documented in docs/effects.md.

namespace hamilton {

class ComponentRegistry;

void register_effect_components(ComponentRegistry& r);

}  // namespace hamilton
