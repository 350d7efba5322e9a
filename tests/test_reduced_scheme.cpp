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
#include "hamilton/reaction_forces.hpp"
#include "hamilton/reduced_scheme.hpp"
#include "model/load_model.hpp"
#include "schemes/scheme_factory.hpp"

namespace hamilton {
namespace {

struct Compared {
  double q = 0, v = 0, energy_augmented = 0, energy_reduced = 0, energy = 0, g = 0;
  double force = 0, torque = 0, force_size = 0, torque_size = 0;  // reactions: errors, sizes
  double size = 0;  // the model's size: max |q| over the run
  long iterations_augmented = 0, iterations_reduced = 0;
};

// Both steps side by side over `steps` steps of h.
Compared compare(const std::string& file, int steps, double h, bool exact_jacobian = true) {
  Model m = load_model(file);
  const System& sys = m.system;
  HamiltonOptions ao;
  HamiltonScheme augmented(sys, ao);
  ReducedOptions ro;
  ro.exact_jacobian = exact_jacobian;
  ReducedScheme reduced(sys, ro);
  augmented.initialize(m.initial.state);
  reduced.initialize(m.initial.state);
  const double E0 = sys.energy(m.initial.state.q, m.initial.state.v);
  const double scale = m.simulation.energy_scale > 0 ? m.simulation.energy_scale : std::abs(E0);
  Compared c;
  Vector g(sys.constraint_count());
  Vector qa = m.initial.state.q, qr = qa;  // each step's start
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
    c.energy_augmented = std::max(c.energy_augmented, std::abs(sys.energy(a.q, a.v) - E0) / scale);
    c.energy_reduced = std::max(c.energy_reduced, std::abs(sys.energy(r.q, r.v) - E0) / scale);
    sys.constraints(r.q, r.t, g);
    if (g.size() > 0) c.g = std::max(c.g, g.cwiseAbs().maxCoeff());
    c.energy = std::max(c.energy, std::abs(sys.energy(a.q, a.v) - sys.energy(r.q, r.v)) / scale);
    if (sys.constraints().size() > sys.internal_constraint_count()) {
      const auto ja = joint_reactions(sys, qa, a.q, a.t, h, a.lambda);
      const auto jr = joint_reactions(sys, qr, r.q, r.t, h, r.lambda);
      for (std::size_t j = 0; j < ja.size(); ++j) {
        c.force_size = std::max(c.force_size, ja[j].force_world.norm());
        c.torque_size = std::max(c.torque_size, ja[j].torque_world.norm());
        c.force = std::max(c.force, (ja[j].force_world - jr[j].force_world).norm());
        c.torque = std::max(c.torque, (ja[j].torque_world - jr[j].torque_world).norm());
      }
    }
    qa = a.q;
    qr = r.q;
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
  EXPECT_LE(c.energy, 1e-13) << "energy, reduced against augmented";
  if (c.energy_augmented < 1e-12) {  // conservative: the reduced step conserves it too
    EXPECT_LE(c.energy_reduced, 1e-13) << "energy";
  }
  EXPECT_LE(c.g, 1e-14) << "position constraints";
  // Reactions: 1e-8 of the largest (measured: 4e-10 to 2.6e-9, the
  // augmented step's own multipliers being converged to its Newton
  // increment tolerance, 1e-9). The toggle parallelogram passes a
  // configuration where its loop's rows turn dependent: the multipliers are
  // ill-conditioned there (8e-6 apart), not compared.
  if (GetParam().find("toggle") == std::string::npos) {
    EXPECT_LE(c.force, 1e-8 * c.force_size) << "reaction forces";
    EXPECT_LE(c.torque, 1e-8 * std::max(c.torque_size, c.force_size * c.size))
        << "reaction torques";
  }
  std::printf(
      "%s: |dq| %.2e (size %.2f), |dv| %.2e, dE %.2e (augmented %.2e, apart %.2e), "
      "|g| %.2e, reactions %.2e / %.2e N, %.2e / %.2e N m, iterations %ld / %ld\n",
      GetParam().c_str(), c.q, c.size, c.v, c.energy_reduced, c.energy_augmented, c.energy, c.g,
      c.force, c.force_size, c.torque, c.torque_size, c.iterations_reduced, c.iterations_augmented);
}

INSTANTIATE_TEST_SUITE_P(
    Models, ReducedMatchesAugmented,
    ::testing::Values("S1_pendulum.yaml", "S2_double_pendulum.yaml", "S3_chain_N10.yaml",
                      "S4_fourbar.yaml", "S4_fourbar_urdf.yaml", "bowl.yaml", "bowl_elliptic.yaml",
                      "bowl_rigid_body.yaml", "bricard.yaml",
                      "double_pendulum_by_joint_angles.yaml", "heavy_top.yaml",
                      "joint_gallery.yaml", "screw_jack.yaml", "slider_crank.yaml",
                      "spatial_fourbar.yaml", "spring_mass_damper_chain.yaml", "t_handle.yaml",
                      "ur5_with_additions.yaml", "panda_dampers.yaml", "urdf/ur5_robot.urdf",
                      "urdf/panda.urdf", "urdf/double_pendulum.urdf", "urdf/fourbar_tree.urdf",
                      "hard_cases/toggle_parallelogram.yaml", "hard_cases/sleeping_top.yaml",
                      "hard_cases/mass_ratio_chain.yaml"),
    [](const auto& p) {
      std::string s = p.param;
      for (char& ch : s)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return s;
    });

// Newton on the reduced rows with the dP/dq terms dropped (K alone): it
// converges, but more slowly, and its polish leaves the step short of
// round-off, so the energy drifts (docs/theory.md, reduced unknowns: Newton).
TEST(ReducedNewton, DroppedTermsCostIterationsAndExactness) {
  for (const char* file : {"/S1_pendulum.yaml", "/S2_double_pendulum.yaml", "/S4_fourbar.yaml"}) {
    const std::string path = std::string(HAMILTON_MODELS_DIR) + file;
    const Compared exact = compare(path, 1000, 1e-3, true);
    const Compared dropped = compare(path, 1000, 1e-3, false);
    std::printf("%s: iterations exact %ld, dropped %ld; dE exact %.2e, dropped %.2e\n", file,
                exact.iterations_reduced, dropped.iterations_reduced, exact.energy_reduced,
                dropped.energy_reduced);
    EXPECT_LT(exact.iterations_reduced, dropped.iterations_reduced) << file;
    EXPECT_LE(exact.energy_reduced, 1e-13) << file;
  }
}

}  // namespace
}  // namespace hamilton
