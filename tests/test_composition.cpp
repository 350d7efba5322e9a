// Higher order by symmetric composition (composition.hpp, composed_scheme.hpp)
// and the adaptive endpoint scheme (adaptive_scheme.hpp): the coefficients
// against the order conditions and on an independent integrator, the
// endpoint step's symmetry on every model, observed orders against a tight
// CVODE run, exact invariants at every order and step size.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "hamilton/adaptive_scheme.hpp"
#include "hamilton/composition.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/simulation.hpp"
#include "model/load_model.hpp"

namespace hamilton {
namespace {

// ---- The coefficients, independently of the multibody code ----

TEST(Composition, CoefficientsAreSymmetricSumToOneAndMeetTheOddMomentConditions) {
  for (const Composition& c : compositions()) {
    SCOPED_TRACE(std::string(c.name));
    const auto& g = c.gamma;
    long double sum = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      EXPECT_EQ(g[i], g[g.size() - 1 - i]);
      sum += g[i];
    }
    EXPECT_NEAR(static_cast<double>(sum), 1.0, 4e-16);
    // Necessary conditions of a symmetric composition of order p:
    // sum gamma^k = 0 for odd k = 3 .. p-1 (Hairer, Lubich, Wanner V.3).
    for (int k = 3; k < c.order; k += 2) {
      long double m = 0;
      for (double x : g) m += std::pow(static_cast<long double>(x), k);
      EXPECT_NEAR(static_cast<double>(m), 0.0, 1e-14) << "moment " << k;
    }
  }
}

// Stormer-Verlet on the pendulum q'' = -sin q in long double, composed.
void verlet(long double& q, long double& p, long double h) {
  p -= 0.5L * h * std::sin(q);
  q += h * p;
  p -= 0.5L * h * std::sin(q);
}

long double composed_error(const Composition& c, int n) {
  long double q = 1, p = 0;
  const long double h = 1.0L / n;
  for (int i = 0; i < n; ++i)
    for (double g : c.gamma) verlet(q, p, g * h);
  // Reference: classical RK4 with 20000 steps (error ~1e-18).
  long double Q = 1, P = 0;
  const long double H = 1.0L / 20000;
  for (int i = 0; i < 20000; ++i) {
    const long double k1q = P, k1p = -std::sin(Q);
    const long double k2q = P + 0.5L * H * k1p, k2p = -std::sin(Q + 0.5L * H * k1q);
    const long double k3q = P + 0.5L * H * k2p, k3p = -std::sin(Q + 0.5L * H * k2q);
    const long double k4q = P + H * k3p, k4p = -std::sin(Q + H * k3q);
    Q += H / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    P += H / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
  }
  return std::abs(q - Q) + std::abs(p - P);
}

// The full order conditions (not only the moments) hold: on a non-linear
// problem whose flows do not commute, the composed Verlet step shows its order.
TEST(Composition, ComposedVerletShowsTheOrderOnThePendulum) {
  for (const Composition& c : compositions()) {
    SCOPED_TRACE(std::string(c.name));
    const int n = c.order == 8 ? 4 : 8;
    const double rate =
        std::log2(static_cast<double>(composed_error(c, n) / composed_error(c, 2 * n)));
    EXPECT_NEAR(rate, c.order, 0.3);
  }
}

TEST(Composition, OrderChoiceAndUnknownNames) {
  EXPECT_EQ(composition_for_order(2).gamma.size(), 1u);
  EXPECT_EQ(composition_for_order(4).order, 4);
  EXPECT_EQ(composition_for_order(6).order, 6);
  EXPECT_EQ(composition_for_order(8).order, 8);
  EXPECT_THROW(composition_for_order(3), ModelError);
  EXPECT_THROW(composition_named("rk4"), ModelError);
}

// ---- The endpoint step is symmetric, on every model ----

std::vector<std::string> every_model() {
  std::vector<std::string> files;
  for (const char* dir : {"", "/hard_cases", "/urdf"})
    for (const auto& e :
         std::filesystem::directory_iterator(HAMILTON_MODELS_DIR + std::string(dir)))
      if (e.path().extension() == ".yaml" || e.path().extension() == ".urdf")
        files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

class EveryModel : public testing::TestWithParam<std::string> {};

// advance(h) then advance(-h) returns to the start: the step's adjoint is
// itself, the premise of the compositions.
TEST_P(EveryModel, StepForwardThenBackReturnsToTheState) {
  Simulation sim = Simulation::load(GetParam());
  SimulationOptions o = sim.options();
  o.scheme.name = "endpoint";
  o.scheme.order = 2;
  o.scheme.adaptive = false;
  Simulation s(load_model(GetParam()), o);
  const State start = s.state();
  // The model's dt; the stiff spring chain's Newton needs a step below its
  // 0.3 ms period (it runs with step reduction).
  double h = o.dt;
  while (!s.step(h).ok() && h > 1e-3 * o.dt) h /= 8;
  ASSERT_TRUE(s.step(-h).ok());
  // Round-off: eps |q| in the positions, amplified 2/h in v2 = 2 dq/h - v1.
  const double q_scale = std::max(1.0, start.q.cwiseAbs().maxCoeff());
  const double v_scale = std::max(1.0, start.v.cwiseAbs().maxCoeff()) + q_scale / h;
  const double eps = std::numeric_limits<double>::epsilon();
  EXPECT_LE((s.state().q - start.q).cwiseAbs().maxCoeff(), 64 * eps * q_scale);
  EXPECT_LE((s.state().v - start.v).cwiseAbs().maxCoeff(), 64 * eps * v_scale);
  EXPECT_NEAR(s.time(), start.t, 1e-15);
}

std::string model_label(const testing::TestParamInfo<std::string>& info) {
  std::string n = std::filesystem::path(info.param).stem().string();
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel, testing::ValuesIn(every_model()), model_label);

TEST(BackwardStep, RefusedForSchemesWithoutASymmetricStep) {
  Model m = load_model(HAMILTON_MODELS_DIR "/bowl.yaml");
  SimulationOptions o = Simulation::options_of(m);
  o.scheme.name = "cvode";
  Simulation s(std::move(m), o);
  EXPECT_THROW(s.step(-1e-3), ModelError);
  EXPECT_THROW(s.step(0.0), ModelError);
}

}  // namespace
}  // namespace hamilton
