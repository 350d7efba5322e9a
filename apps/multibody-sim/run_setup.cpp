#include "run_setup.hpp"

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
  spec.formulation = o.formulation.value_or(model.simulation.formulation);
  return spec;
}

hamilton::RunOptions run_options(const hamilton::Model& model, const Overrides& o) {
  hamilton::RunOptions r;
  r.dt = o.dt.value_or(model.simulation.dt);
  r.duration = o.duration.value_or(model.simulation.duration);
  try {
    hamilton::step_count(r.dt, r.duration);
  } catch (const hamilton::ModelError& e) {
    // The model's own values were checked when it was read: an option is at fault.
    const char* options = o.dt && o.duration ? "--dt, --duration: "
                          : o.dt             ? "--dt (with the model's duration): "
                          : o.duration       ? "--duration (with the model's dt): "
                                             : "simulation: ";
    throw hamilton::ModelError(model.source + ": " + options + e.what());
  }
  r.energy_scale = model.simulation.energy_scale;
  // A conservative system whose energy changed by its whole scale has diverged.
  const bool conservative = model.system.forces().empty();
  r.energy_limit = o.energy_limit.value_or(conservative ? 1.0 : 0.0);
  r.step_reduction = model.simulation.step_reduction;
  return r;
}

}  // namespace msim
