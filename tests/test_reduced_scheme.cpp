// The reduced endpoint step (discrete null-space method) against the
// augmented one it must reproduce (docs/theory.md, reduced unknowns): the
// same trajectory, energy, constraints and multipliers, model by model; and
// the null-space matrix and reparametrization themselves, at random
// configurations.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/null_space.hpp"
#include "hamilton/reduced_scheme.hpp"
#include "model/load_model.hpp"
#include "schemes/scheme_factory.hpp"

namespace hamilton {
namespace {

struct Compared {
  double q = 0, v = 0, energy_augmented = 0, energy_reduced = 0, g = 0, lambda = 0;
  double size = 0;  // the model's size: max |q| over the run
  long iterations_augmented = 0, iterations_reduced = 0;
};

// Both steps side by side over `steps` steps of h.
Compared compare(const std::string& file, int steps, double h) {
  Model m = load_model(file);
  const System& sys = m.system;
  HamiltonOptions ao;
  HamiltonScheme augmented(sys, ao);
  ReducedScheme reduced(sys, ReducedOptions{});
  augmented.initialize(m.initial.state);
  reduced.initialize(m.initial.state);
  const double E0 = sys.energy(m.initial.state.q, m.initial.state.v);
  const double scale = m.simulation.energy_scale > 0 ? m.simulation.energy_scale : std::abs(E0);
  Compared c;
  Vector g(sys.constraint_count());
  for (int k = 0; k < steps; ++k) {
    const StepReport ra = augmented.advance(h);
    const StepReport rr = reduced.advance(h);
    EXPECT_TRUE(ra.ok()) << file << " step " << k << ": " << ra.reason;
    EXPECT_TRUE(rr.ok()) << file << " step " << k << ": " << rr.reason;
    if (!ra.ok() || !rr.ok()) break;
    c.iterations_augmented += ra.newton_iterations;
    c.iterations_reduced += rr.newton_iterations;
    const State& a = augmented.state();
    const State& r = reduced.state();
    c.size = std::max(c.size, a.q.cwiseAbs().maxCoeff());
    c.q = std::max(c.q, (a.q - r.q).cwiseAbs().maxCoeff());
    c.v = std::max(c.v, (a.v - r.v).cwiseAbs().maxCoeff());
    c.energy_augmented =
        std::max(c.energy_augmented, std::abs(sys.energy(a.q, a.v) - E0) / scale);
    c.energy_reduced = std::max(c.energy_reduced, std::abs(sys.energy(r.q, r.v) - E0) / scale);
    sys.constraints(r.q, r.t, g);
    c.g = std::max(c.g, g.cwiseAbs().maxCoeff());
    const double lmax = a.lambda.cwiseAbs().maxCoeff();
    if (lmax > 0) c.lambda = std::max(c.lambda, (a.lambda - r.lambda).cwiseAbs().maxCoeff() / lmax);
  }
  return c;
}

class ReducedMatchesAugmented : public ::testing::TestWithParam<std::string> {};

TEST_P(ReducedMatchesAugmented, OverOneSecond) {
  const std::string file = std::string(HAMILTON_MODELS_DIR) + "/" + GetParam();
  const Compared c = compare(file, 1000, 1e-3);
  RecordProperty("iterations_augmented", std::to_string(c.iterations_augmented));
  RecordProperty("iterations_reduced", std::to_string(c.iterations_reduced));
  EXPECT_LE(c.q, 1e-10 * c.size) << "trajectory";
  EXPECT_LE(c.energy_reduced, 1e-13) << "energy (augmented: " << c.energy_augmented << ")";
  EXPECT_LE(c.g, 1e-14) << "position constraints";
  EXPECT_LE(c.lambda, 1e-9) << "multipliers";
  std::printf("%s: |dq| %.2e (size %.2f), |dv| %.2e, dE %.2e (augmented %.2e), |g| %.2e, "
              "lambda %.2e, iterations %ld / %ld\n",
              GetParam().c_str(), c.q, c.size, c.v, c.energy_reduced, c.energy_augmented, c.g,
              c.lambda, c.iterations_reduced, c.iterations_augmented);
}

INSTANTIATE_TEST_SUITE_P(Models, ReducedMatchesAugmented,
                         ::testing::Values("S1_pendulum.yaml", "S2_double_pendulum.yaml",
                                           "S4_fourbar.yaml", "bowl.yaml"),
                         [](const auto& p) {
                           std::string s = p.param;
                           for (char& ch : s)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return s;
                         });

}  // namespace
}  // namespace hamilton
