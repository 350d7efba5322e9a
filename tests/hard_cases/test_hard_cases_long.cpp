// The falling chain of docs/stability.md: N = 10, 50, 200 thin rods
// (Scene S3 (docs/theory.md)) released horizontal, dt = 1e-3. Its free end whips, the
// tip speed growing sharply; engines stepping velocities blow up here at
// this step. Label `long`: left out of the sanitizer suite.
//
// The loop steps the scheme itself and measures only the energy and the
// position constraints: the full metrics (the dense velocity projection)
// would cost more than the steps at N = 50.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "hamilton/hamilton_scheme.hpp"
#include "hard_case_support.hpp"

namespace hamilton::hard {
namespace {

struct ChainResult {
  long steps = 0;
  double max_dE = 0.0, max_g = 0.0;
  double max_tip_speed = 0.0, time_of_max = 0.0;
  double seconds_per_step = 0.0;
  std::string failure;
};

ChainResult fall(int n, double duration) {
  const Model m = load_model(model_path("S3_chain_N" + std::to_string(n) + ".yaml"));
  const System& sys = m.system;
  const Body* last = sys.find_body("rod" + std::to_string(n));
  const Matrix tip_map = last->point_map(Vector3(0.1, 0, 0));  // distal end of rod N
  const auto tip_velocity = [&](const State& s) -> Vector3 {
    return tip_map * s.v.segment(last->offset(), last->coordinate_count());
  };
  const std::unique_ptr<Scheme> made = make_scheme(sys, hard_case_spec(m, "endpoint"));
  expect_the_variant_runs(m, "endpoint", *made);
  Scheme& scheme = *made;
  scheme.initialize(m.initial.state);
  const double E0 = sys.energy(m.initial.state.q, m.initial.state.v);
  const double Es = m.simulation.energy_scale;  // N m g L (docs/theory.md, scenes)
  Vector g(sys.constraint_count());
  SeriesFile series("chain_N" + std::to_string(n), "t,tip_speed,dE,g");
  ChainResult out;
  const long n_steps = std::lround(duration / 1e-3);
  const auto start = std::chrono::steady_clock::now();
  for (long k = 1; k <= n_steps; ++k) {
    const StepReport r = scheme.advance(1e-3);
    if (!r.ok()) {
      out.failure = r.reason + " at step " + std::to_string(k) + " in '" + r.worst.component + "'";
      break;
    }
    const State& s = scheme.state();
    const double dE = (sys.energy(s.q, s.v) - E0) / Es;
    sys.constraints(s.q, s.t, g);
    const double speed = tip_velocity(s).norm();
    out.max_dE = std::max(out.max_dE, std::abs(dE));
    out.max_g = std::max(out.max_g, g.cwiseAbs().maxCoeff());
    if (!std::isfinite(dE)) out.max_dE = dE;
    if (speed > out.max_tip_speed) {
      out.max_tip_speed = speed;
      out.time_of_max = s.t;
    }
    if (series.enabled() && k % 5 == 0)
      series.row() << s.t << ',' << speed << ',' << dE << ',' << g.cwiseAbs().maxCoeff() << "\n";
    ++out.steps;
  }
  out.seconds_per_step =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
      double(std::max(1L, out.steps));
  return out;
}

void check_chain(int n, double ci_duration) {
  const double T = full_length() ? 5.0 : ci_duration;
  const ChainResult r = fall(n, T);
  const std::string name = "chain N=" + std::to_string(n);
  ASSERT_TRUE(r.failure.empty()) << name << ": " << r.failure;
  EXPECT_EQ(r.steps, std::lround(T / 1e-3));
  EXPECT_LT(r.max_dE, 1e-10) << name;
  EXPECT_LT(r.max_g, 1e-12) << name;
  report(name, "duration_s", T);
  report(name, "max_dE", r.max_dE);
  report(name, "max_g", r.max_g);
  report(name, "max_tip_speed_m_per_s", r.max_tip_speed);
  report(name, "time_of_max_tip_speed_s", r.time_of_max);
  report(name, "seconds_per_step", r.seconds_per_step);
}

TEST(HardCaseLong, FallingChainN10) { check_chain(10, 2.0); }
TEST(HardCaseLong, FallingChainN50) { check_chain(50, 0.25); }
TEST(HardCaseLong, FallingChainN200) {
  if (!full_length()) GTEST_SKIP() << "N = 200 runs in the stability-full label only";
  check_chain(200, 5.0);
}

}  // namespace
}  // namespace hamilton::hard
