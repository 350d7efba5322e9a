#include "run_setup.hpp"

#include <cmath>

#include "hamilton/errors.hpp"

namespace msim {

hamilton::SchemeSpec scheme_spec(const hamilton::Model& model, const Overrides& o) {
  hamilton::SchemeSpec spec;
  spec.name = o.scheme.value_or(model.simulation.scheme);
  spec.newton = model.simulation.newton;
  spec.cvode_method = o.cvode_method.value_or(model.simulation.cvode_method);
  spec.ida_form = o.ida_form.value_or(model.simulation.ida_form);
  spec.rtol = o.rtol ? o.rtol : model.simulation.rtol;
  spec.atol = o.atol ? o.atol : model.simulation.atol;
  spec.order = o.order ? o.order : model.simulation.order;
  spec.adaptive = o.adaptive || model.simulation.adaptive;
  return spec;
}

hamilton::RunOptions run_options(const hamilton::Model& model, const Overrides& o) {
  hamilton::RunOptions r;
  r.dt = o.dt.value_or(model.simulation.dt);
  r.duration = o.duration.value_or(model.simulation.duration);
  if (!(std::isfinite(r.dt) && r.dt > 0.0))
    throw hamilton::ModelError("--dt must be a positive number of seconds");
  if (!(std::isfinite(r.duration) && r.duration > 0.0))
    throw hamilton::ModelError("--duration must be a positive number of seconds");
  r.energy_scale = model.simulation.energy_scale;
  // A conservative system whose energy changed by its whole scale has diverged.
  const bool conservative = model.system.forces().empty();
  r.energy_limit = o.energy_limit.value_or(conservative ? 1.0 : 0.0);
  r.step_reduction = model.simulation.step_reduction;
  return r;
}

}  // namespace msim
