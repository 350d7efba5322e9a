// The SUNDIALS baselines (THEORY.md section 5) on the paper's bowl: CVODE
// in minimal coordinates and as an index-1 ODE, IDA on the index-2 DAE.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "bodies/particle.hpp"
#include "effects/gravity.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/initial_conditions.hpp"
#include "hamilton/simulator.hpp"
#include "joints/point_on_surface.hpp"
#include "schemes/cvode_scheme.hpp"
#include "schemes/ida_scheme.hpp"

namespace hamilton {
namespace {

constexpr double kGravity = 9.806555;
constexpr double kDuration = 5.0;
constexpr double kOutputInterval = 1e-3;

// The paper's bowl z = a x^2 + b y^2 (m = 1, x0 = 1, v0 = 0.2; z0, w0 from
// the constraint). Built here so these tests depend on nothing else in tests/.
struct Bowl {
  System system;
  State initial;
};

std::unique_ptr<Bowl> make_bowl(double a, double b) {
  auto bowl = std::make_unique<Bowl>();
  auto& p = bowl->system.emplace_body<Particle>("particle", 1.0);
  bowl->system.add_constraint(std::make_unique<PointOnSurface>(
      "bowl", p, Vector3::Zero(), std::make_shared<Paraboloid>(a, b)));
  bowl->system.add_potential(std::make_unique<Gravity>("gravity", std::vector<const Body*>{&p},
                                                       Vector3(0, 0, -kGravity)));
  bowl->system.finalize();
  InitialState init;
  init.state.q = Vector3(1, 0, 0);
  init.state.v = Vector3(0, 0.2, 0);
  init.position_free = {false, false, true};
  init.velocity_free = {false, false, true};
  make_consistent(bowl->system, init, InconsistentPolicy::Refuse);
  bowl->initial = init.state;
  return bowl;
}

RunSummary run(const Bowl& bowl, Scheme& scheme, double dt = kOutputInterval) {
  RunOptions o;
  o.dt = dt;
  o.duration = kDuration;
  return simulate(bowl.system, scheme, bowl.initial, o);
}

void print(const char* what, const RunSummary& s) {
  std::printf("[ %s ] dE max %.3e final %.3e  |g| max %.3e final %.3e  |Gv| max %.3e  steps %ld  nls %ld\n",
              what, s.energy.max_abs, s.energy.final, s.position.max_abs, s.position.final,
              s.velocity.max_abs, s.internal_steps, s.newton_iterations_total);
}

TEST(Cvode, MinimalAdamsOnTheBowl) {
  auto bowl = make_bowl(0.5, 0.5);
  CvodeScheme cvode(bowl->system);
  EXPECT_EQ(cvode.form(), CvodeOptions::Form::Minimal);
  std::printf("%s\n", cvode.description().c_str());
  const RunSummary s = run(*bowl, cvode);
  print("cvode adams minimal", s);
  ASSERT_TRUE(s.completed) << (s.failure ? s.failure->reason : "");
  const State end = cvode.state();

  HamiltonScheme endpoint(bowl->system, HamiltonOptions{});
  const RunSummary e = run(*bowl, endpoint, 1e-4);
  ASSERT_TRUE(e.completed) << (e.failure ? e.failure->reason : "");
  HamiltonScheme endpoint2(bowl->system, HamiltonOptions{});
  run(*bowl, endpoint2, 2e-4);
  std::printf("cvode - endpoint(1e-4): %.3e %.3e ; endpoint(2e-4)-endpoint(1e-4): %.3e %.3e\n",
              end.q[0] - endpoint.state().q[0], end.q[1] - endpoint.state().q[1],
              endpoint2.state().q[0] - endpoint.state().q[0],
              endpoint2.state().q[1] - endpoint.state().q[1]);
  std::printf("lambda %.6f\n", end.lambda[0]);
}

TEST(Cvode, Others) {
  for (auto [a, b] : {std::pair{0.5, 0.5}, std::pair{0.5, 0.3}}) {
    auto bowl = make_bowl(a, b);
    for (auto method : {CvodeOptions::Method::Adams, CvodeOptions::Method::Bdf})
      for (auto form : {CvodeOptions::Form::Minimal, CvodeOptions::Form::Index1}) {
        CvodeOptions o;
        o.method = method;
        o.form = form;
        CvodeScheme cvode(bowl->system, o);
        const RunSummary s = run(*bowl, cvode);
        std::printf("b=%g ", b);
        print(cvode.description().c_str(), s);
        std::printf("   end %.9f %.9f lambda %.6f\n", cvode.state().q[0], cvode.state().q[1],
                    cvode.state().lambda[0]);
      }
    for (double dt : {1e-2, 1e-3, 1e-4}) {
      IdaScheme ida(bowl->system);
      const RunSummary s = run(*bowl, ida, dt);
      std::printf("b=%g dt=%g ", b, dt);
      print(ida.description().c_str(), s);
      std::printf("   end %.9f %.9f lambda %.6f\n", ida.state().q[0], ida.state().q[1],
                  ida.state().lambda[0]);
    }
  }
}

}  // namespace
}  // namespace hamilton
