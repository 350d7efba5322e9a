#pragma once
// Symmetric compositions of a symmetric 2nd-order step (docs/theory.md,
// "Higher order by composition"): one step of size h is the sub-steps
// gamma_1 h, ..., gamma_s h in turn, with gamma palindromic, sum gamma = 1 and
// the order conditions of the composition's order met. Each sub-step is an
// endpoint step, so each conserves the discrete energy and ends on the
// constraints: the composed step does too, at any order.

#include <string>
#include <string_view>
#include <vector>

namespace hamilton {

/// A symmetric composition method: its sub-step factors and where they come from.
struct Composition {
  std::string_view name;       ///< e.g. "mclachlan-5"
  int order = 2;               ///< 2, 4, 6 or 8
  std::vector<double> gamma;   ///< sub-step factors, palindromic, summing to 1
  std::string_view reference;  ///< the source of the coefficients
};

/// Every composition the library knows (the candidates of each order,
/// docs/theory.md says which is chosen and why).
const std::vector<Composition>& compositions();
/// The composition used for `order` (2: the plain step). Throws ModelError
/// for an order other than 2, 4, 6, 8.
const Composition& composition_for_order(int order);
/// The composition called `name`; throws ModelError listing the names otherwise.
const Composition& composition_named(const std::string& name);

}  // namespace hamilton
