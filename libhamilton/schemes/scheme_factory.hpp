#pragma once
// Creates a scheme by name for a System. Every scheme runs on the same
// System and reports the same full-coordinate State, so all are measured by
// the same metrics.
//
//   endpoint  Hamilton's law, constraints at step ends (default); of order
//             4, 6, 8 by composition, adaptive by step doubling
//   midpoint  the same, constraints at step midpoints (the paper's failure)
//   implicit  minimal coordinates, constraint substituted (surface particle)
//   cvode     ODE baseline (SUNDIALS CVODE, Adams or BDF)
//   ida       index-2 DAE baseline (SUNDIALS IDA)
//
// Contacts and joint limits are held by the endpoint step of order 2 (the
// contact scheme over the augmented step); every other scheme, and the
// composed and adaptive endpoint steps, run a system that has them until
// one is reached, and stop there with its name (unilateral_guard.hpp).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hamilton/newton.hpp"
#include "hamilton/scheme.hpp"

namespace hamilton {

/// Which scheme make_scheme() builds, and its options (the CLI's --scheme).
struct SchemeSpec {
  std::string name = "endpoint";       ///< one of scheme_names()
  NewtonOptions newton;                ///< endpoint, midpoint, implicit
  std::string cvode_method = "adams";  ///< adams | bdf
  std::string ida_form = "index2";     ///< index2 | ggl
  std::optional<double> rtol;          ///< SUNDIALS schemes; defaults in their headers
  std::optional<double> atol;          ///< SUNDIALS schemes; defaults in their headers
  /// endpoint: 2 (the plain step), 4, 6 or 8 (a symmetric composition,
  /// composition.hpp); unset: 2, or 4 when adaptive (the cheaper, measured).
  std::optional<int> order;
  /// endpoint: a composition by name (composition.hpp) instead of the order's choice.
  std::string composition;
  /// endpoint: adaptive step size with rtol/atol (adaptive_scheme.hpp); dt is then
  /// the output interval.
  bool adaptive = false;
  /// endpoint (any order, adaptive too): auto (the default:
  /// reduced_formulation_rule(), else augmented, silently), augmented (all
  /// rows with multipliers) or reduced (the tree's rows eliminated,
  /// reduced_scheme.hpp; a warning when it does not apply).
  std::string formulation = "auto";
  /// The reduced step recovers the eliminated rows' multipliers after each
  /// step (reactions); a caller that reads none may turn it off.
  bool multipliers = true;
};

/// auto: whether the reduced step runs on `system` (the endpoint step, plain
/// or as the sub-steps of a composed or adaptive one): the measured rule of
/// docs/performance.md (where it applies, with a rigid body's own rows to
/// eliminate: up to 12 bodies, and above where it runs along the tree).
bool reduced_formulation_rule(const System& system);

const std::vector<std::string>& scheme_names();
/// False (with the reason) when the scheme cannot run this system.
bool scheme_applies(const System& system, const std::string& name, std::string* why_not);
/// Throws ModelError for an unknown or inapplicable scheme.
std::unique_ptr<Scheme> make_scheme(const System& system, const SchemeSpec& spec);

}  // namespace hamilton
