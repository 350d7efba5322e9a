#pragma once
// The step's Newton matrix against central differences of its residual on a
// model with one friction contact (unilateral rows 0: the normal, 1 and 2:
// the tangents), at random unknowns near the free step: the normal row
// active and pushing, the tangents held (sticking, or rolling with a
// radius) or sliding (friction and rolling tests).

#include <random>

#include "hamilton/hamilton_scheme.hpp"
#include "model/model.hpp"
#include "support/finite_differences.hpp"

namespace hamilton::testing {

inline double contact_step_jacobian_error(const Model& model, UnilateralMode tangents,
                                          std::mt19937& rng, double h = 1e-2,
                                          double gravity = 9.81) {
  HamiltonScheme scheme(model.system, HamiltonOptions{});
  scheme.initialize(model.initial.state);
  scheme.set_unilateral_mode(0, UnilateralMode::Active);
  scheme.set_unilateral_mode(1, tangents);
  scheme.set_unilateral_mode(2, tangents);
  Vector y = random_vector(rng, scheme.unknown_count(), 1e-3);
  y.head(model.system.coordinate_count()) += h * model.initial.state.v;
  y[y.size() - 3] = -0.5 * h * h * gravity;  // mu_n: pushing
  return step_jacobian_error(scheme, model.initial.state, h, y, 1e-7);
}

}  // namespace hamilton::testing
