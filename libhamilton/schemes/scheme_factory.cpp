#include "scheme_factory.hpp"

#include "cvode_scheme.hpp"
#include "hamilton/adaptive_scheme.hpp"
#include "hamilton/composed_scheme.hpp"
#include "hamilton/contact_scheme.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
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

std::unique_ptr<Scheme> make_scheme(const System& system, const SchemeSpec& spec) {
  const int order = spec.order.value_or(spec.adaptive ? 4 : 2);
  const bool composed = order != 2 || !spec.composition.empty();
  const bool unilateral = system.unilateral_row_count() > 0;
  if (unilateral && (spec.name != "endpoint" || composed || spec.adaptive))
    throw ModelError(
        "contacts and joint limits run on the endpoint scheme of order 2 at fixed steps "
        "(impacts are located inside its steps), not on '" +
        spec.name + (composed ? " of order " + std::to_string(order) : std::string()) +
        (spec.adaptive ? " adaptive" : "") + "'");
  if ((composed || spec.adaptive) && spec.name != "endpoint")
    throw ModelError("order, composition and adaptive steps apply to the endpoint scheme, not '" +
                     spec.name + "'");
  if (spec.name == "endpoint" || spec.name == "midpoint") {
    HamiltonOptions o;
    o.placement =
        spec.name == "endpoint" ? ConstraintPlacement::EndPoint : ConstraintPlacement::MidPoint;
    o.newton = spec.newton;
    if (unilateral) return std::make_unique<ContactScheme>(system, o);
    if (!composed && !spec.adaptive) return std::make_unique<HamiltonScheme>(system, o);
    const Composition& c = spec.composition.empty() ? composition_for_order(order)
                                                    : composition_named(spec.composition);
    if (!spec.adaptive) return std::make_unique<ComposedScheme>(system, o, c);
    AdaptiveOptions a;
    if (spec.rtol) a.rtol = *spec.rtol;
    a.atol = spec.atol ? *spec.atol : a.rtol / 100.0;
    return std::make_unique<AdaptiveScheme>(system, o, c, a);
  }
  if (spec.name == "implicit") return std::make_unique<ImplicitScheme>(system, spec.newton);
  if (spec.name == "cvode") {
    CvodeOptions o;
    if (spec.cvode_method == "bdf")
      o.method = CvodeOptions::Method::Bdf;
    else if (spec.cvode_method != "adams")
      throw ModelError("unknown CVODE method '" + spec.cvode_method + "' (adams or bdf)");
    if (spec.rtol) o.rtol = *spec.rtol;
    if (spec.atol) o.atol = *spec.atol;
    return std::make_unique<CvodeScheme>(system, o);
  }
  if (spec.name == "ida") {
    IdaOptions o;
    if (spec.ida_form == "ggl")
      o.form = IdaOptions::Form::Ggl;
    else if (spec.ida_form != "index2")
      throw ModelError("unknown IDA form '" + spec.ida_form + "' (index2 or ggl)");
    if (spec.rtol) o.rtol = *spec.rtol;
    if (spec.atol) o.atol = *spec.atol;
    return std::make_unique<IdaScheme>(system, o);
  }
  std::string list;
  for (const auto& n : scheme_names()) list += (list.empty() ? "" : ", ") + n;
  throw ModelError("unknown scheme '" + spec.name + "' (one of: " + list + ")");
}

}  // namespace hamilton
