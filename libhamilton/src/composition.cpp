#include "hamilton/composition.hpp"

#include <cmath>
#include <string>

#include "hamilton/errors.hpp"

namespace hamilton {

namespace {

// gamma_1 ... gamma_k, the first half (with the middle factor) of a palindrome.
std::vector<double> palindrome(std::vector<double> half) {
  for (int i = static_cast<int>(half.size()) - 2; i >= 0; --i)
    half.push_back(half[static_cast<std::size_t>(i)]);
  return half;
}

// Each factor as two equal halves: the composition of the paired step
// Phi_{h/2} o Phi_{h/2} (docs/theory.md, "Higher order by composition": on
// constrained models the endpoint step tends to a reflection of the normal
// velocity as h -> 0, the pair to the identity).
std::vector<double> paired(const std::vector<double>& gamma) {
  std::vector<double> out;
  for (const double g : gamma) out.insert(out.end(), 2, g / 2.0);
  return out;
}

std::vector<Composition> make_compositions() {
  const double tj = 1.0 / (2.0 - std::cbrt(2.0));      // the triple jump's outer factor
  const double suzuki = 1.0 / (4.0 - std::cbrt(4.0));  // Suzuki's four equal factors
  // McLachlan's 5-stage method: gamma_1 = 0.28 fixed (his error-constant
  // optimum), gamma_2 the root of sum gamma^3 = 0 near 0.6255.
  const double m1 = 0.28, m2 = 0.62546642846767004501;
  const std::vector<double> kl9 = palindrome(
      {0.39216144400731413927925056, 0.33259913678935943859974864, -0.70624617255763935980996482,
       0.08221359629355080023149045, 0.79854399093482996339895035});
  const std::vector<double> kl17 = palindrome(
      {0.13020248308889008087881763, 0.56116298177510838456196441, -0.38947496264484728640807860,
       0.15884190655515560089621075, -0.39590389413323757733623154, 0.18453964097831570709183254,
       0.25837438768632204729397911, 0.29501172360931029887096624, -0.60550853383003451169892108});
  return {
      {"plain", 2, {1.0}, "the endpoint step itself"},
      {"triple-jump",
       4,
       {tj, 1.0 - 2.0 * tj, tj},
       "Yoshida, Phys. Lett. A 150 (1990) 262; Suzuki, Phys. Lett. A 146 (1990) 319"},
      {"suzuki-5",
       4,
       {suzuki, suzuki, 1.0 - 4.0 * suzuki, suzuki, suzuki},
       "Suzuki, Phys. Lett. A 146 (1990) 319"},
      {"mclachlan-5", 4, palindrome({m1, m2, 1.0 - 2.0 * (m1 + m2)}),
       "McLachlan, SIAM J. Sci. Comput. 16 (1995) 151; Hairer, Lubich, Wanner, "
       "Geometric Numerical Integration, 2nd ed., Sect. V.3.2"},
      {"kahan-li-9", 6, kl9,
       "Kahan and Li, Math. Comp. 66 (1997) 1089, p6 s9; Hairer, Lubich, Wanner, "
       "Geometric Numerical Integration, 2nd ed., Sect. V.3.2"},
      {"kahan-li-17", 8, kl17,
       "Kahan and Li, Math. Comp. 66 (1997) 1089, p8 s17; Hairer, Lubich, Wanner, "
       "Geometric Numerical Integration, 2nd ed., Sect. V.3.2"},
      {"kahan-li-9-paired", 6, paired(kl9),
       "Kahan and Li p6 s9 composing the paired step Phi_{h/2} o Phi_{h/2} (18 sub-steps)"},
      {"kahan-li-17-paired", 8, paired(kl17),
       "Kahan and Li p8 s17 composing the paired step Phi_{h/2} o Phi_{h/2} (34 sub-steps)"},
  };
}

}  // namespace

const std::vector<Composition>& compositions() {
  static const std::vector<Composition> all = make_compositions();
  return all;
}

const Composition& composition_named(const std::string& name) {
  std::string names;
  for (const Composition& c : compositions()) {
    if (c.name == name) return c;
    names += (names.empty() ? "" : ", ") + std::string(c.name);
  }
  throw ModelError("unknown composition '" + name + "' (one of: " + names + ")");
}

const Composition& composition_for_order(int order) {
  // The choice per order: docs/theory.md, "Higher order by composition".
  switch (order) {
    case 2: return composition_named("plain");
    case 4: return composition_named("mclachlan-5");
    case 6: return composition_named("kahan-li-9-paired");
    case 8: return composition_named("kahan-li-17-paired");
    default: throw ModelError("order " + std::to_string(order) + " is not offered (2, 4, 6 or 8)");
  }
}

}  // namespace hamilton
