#include "scheme_factory.hpp"

#include "cvode_scheme.hpp"
#include "hamilton/adaptive_scheme.hpp"
#include "hamilton/composed_scheme.hpp"
#include "hamilton/contact_scheme.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/logging.hpp"
#include "hamilton/reduced_scheme.hpp"
#include "hamilton/unilateral_guard.hpp"
#include "ida_scheme.hpp"
#include "implicit_scheme.hpp"

namespace hamilton {

const std::vector<std::string>& scheme_names() {
  static const std::vector<std::string> names = {"endpoint", "midpoint", "implicit", "cvode",
                                                 "ida"};
  return names;
}

bool scheme_applies(const System& system, const std::string& name, std::string* why_not) {
  if (name == "implicit") return ImplicitScheme::applies(system, why_not);
  for (const auto& n : scheme_names())
    if (n == name) return true;
  if (why_not) *why_not = "unknown scheme '" + name + "'";
  return false;
}

bool reduced_formulation_rule(const System& system) {
  // Measured (docs/performance.md, BM_Formulation and mujoco_peer): the
  // reduced step is faster than the augmented one on S1, S2, S4, the 10-rod
  // chain, the UR5 and the Panda (10 bodies), dense up to 10 tree increments
  // and along the tree above; on larger trees along the tree (the 200-rod
  // chain 0.6x the augmented step's time), where its Newton matrix is
  // factorized in O(bodies). Dense on a large model it is 20x slower: so
  // above 12 bodies only where it runs along the tree. It eliminates only
  // bodies' own rows and the tree joints between rigid bodies, so on
  // particles alone (the bowl: 4 unknowns either way) it is the same system
  // with more work per step (1.2-3x slower, measured): augmented there.
  if (!reduced_not_applicable(system).empty() || system.internal_constraint_count() == 0)
    return false;
  return system.bodies().size() <= 12 || reduced_runs_along_tree(system, ReducedOptions{});
}

std::unique_ptr<Scheme> make_scheme(const System& system, const SchemeSpec& spec) {
  const int order = spec.order.value_or(spec.adaptive ? 4 : 2);
  const bool composed = order != 2 || !spec.composition.empty();
  const bool unilateral = system.unilateral_row_count() > 0;
  if ((composed || spec.adaptive) && spec.name != "endpoint")
    throw ModelError("order, composition and adaptive steps apply to the endpoint scheme, not '" +
                     spec.name + "'");
  // A scheme that cannot hold contacts and joint limits runs until one is
  // reached (unilateral_guard.hpp).
  const auto guarded = [&](std::unique_ptr<Scheme> s,
                           const std::string& why) -> std::unique_ptr<Scheme> {
    if (!unilateral) return s;
    return std::make_unique<UnilateralGuard>(system, std::move(s),
                                             "the " + spec.name + " scheme" + why);
  };
  const std::string baseline = " (a baseline without unilateral rows)";
  if (spec.name == "endpoint" || spec.name == "midpoint") {
    HamiltonOptions o;
    o.placement =
        spec.name == "endpoint" ? ConstraintPlacement::EndPoint : ConstraintPlacement::MidPoint;
    o.newton = spec.newton;
    if (spec.formulation != "augmented" && spec.formulation != "reduced" &&
        spec.formulation != "auto")
      throw ModelError("unknown formulation '" + spec.formulation +
                       "' (augmented, reduced or auto)");
    // Contacts and joint limits: the endpoint step of order 2 holds them
    // (the contact scheme, over the augmented step: the reduced one has no
    // switchable unilateral rows, and refuses them, so composed and adaptive
    // steps take augmented sub-steps too); every other scheme runs until one
    // is reached (unilateral_guard.hpp).
    if (unilateral && spec.name == "endpoint" && !composed && !spec.adaptive) {
      if (spec.formulation == "reduced")
        logger()->warn(
            "formulation reduced does not apply (contacts and joint limits run on the augmented "
            "step): the augmented step runs");
      return std::make_unique<ContactScheme>(system, o);
    }

    // The endpoint step itself, or the one each sub-step of a composed or
    // adaptive step takes: reduced where asked for and applicable.
    std::unique_ptr<EndpointStep> step;
    if (spec.formulation != "augmented") {
      const std::string why =
          spec.name == "endpoint"
              ? reduced_not_applicable(system)
              : std::string("it reduces the endpoint step, not the midpoint one");
      if (spec.formulation == "reduced" && !why.empty())
        logger()->warn("formulation reduced does not apply ({}): the augmented step runs", why);
      if (why.empty() && (spec.formulation == "reduced" || reduced_formulation_rule(system))) {
        ReducedOptions r;
        r.newton = spec.newton;
        r.recover_multipliers = spec.multipliers;
        step = std::make_unique<ReducedScheme>(system, r);
      }
    }
    if (!step) step = std::make_unique<HamiltonScheme>(system, o);
    if (!composed && !spec.adaptive)
      return guarded(std::move(step), " (the active set runs on the endpoint step)");
    const Composition& c = spec.composition.empty() ? composition_for_order(order)
                                                    : composition_named(spec.composition);
    const std::string sub_steps =
        (spec.adaptive ? std::string(", adaptive,") : " of order " + std::to_string(order)) +
        " (its sub-steps locate no impacts)";
    if (!spec.adaptive)
      return guarded(std::make_unique<ComposedScheme>(std::move(step), c), sub_steps);
    AdaptiveOptions a;
    if (spec.rtol) a.rtol = *spec.rtol;
    a.atol = spec.atol ? *spec.atol : a.rtol / 100.0;
    return guarded(std::make_unique<AdaptiveScheme>(std::move(step), c, a), sub_steps);
  }
  if (spec.name == "implicit")
    return guarded(std::make_unique<ImplicitScheme>(system, spec.newton), baseline);
  if (spec.name == "cvode") {
    CvodeOptions o;
    if (spec.cvode_method == "bdf")
      o.method = CvodeOptions::Method::Bdf;
    else if (spec.cvode_method != "adams")
      throw ModelError("unknown CVODE method '" + spec.cvode_method + "' (adams or bdf)");
    if (spec.rtol) o.rtol = *spec.rtol;
    if (spec.atol) o.atol = *spec.atol;
    return guarded(std::make_unique<CvodeScheme>(system, o), baseline);
  }
  if (spec.name == "ida") {
    IdaOptions o;
    if (spec.ida_form == "ggl")
      o.form = IdaOptions::Form::Ggl;
    else if (spec.ida_form != "index2")
      throw ModelError("unknown IDA form '" + spec.ida_form + "' (index2 or ggl)");
    if (spec.rtol) o.rtol = *spec.rtol;
    if (spec.atol) o.atol = *spec.atol;
    return guarded(std::make_unique<IdaScheme>(system, o), baseline);
  }
  std::string list;
  for (const auto& n : scheme_names()) list += (list.empty() ? "" : ", ") + n;
  throw ModelError("unknown scheme '" + spec.name + "' (one of: " + list + ")");
}

}  // namespace hamilton
