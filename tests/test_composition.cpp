// Higher order by symmetric composition (composition.hpp, composed_scheme.hpp)
// and the adaptive endpoint scheme (adaptive_scheme.hpp): the coefficients
// against the order conditions and on an independent integrator, the
// endpoint step's symmetry on every model, observed orders against a tight
// CVODE run, exact invariants at every order and step size.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "hamilton/adaptive_scheme.hpp"
#include "hamilton/composed_scheme.hpp"
#include "hamilton/composition.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/reduced_scheme.hpp"
#include "hamilton/simulation.hpp"
#include "hamilton/stage_corrections.hpp"
#include "hamilton/step_means.hpp"
#include "model/load_model.hpp"
#include "model/urdf_loader.hpp"
#include "schemes/scheme_factory.hpp"
#include "support/bilateral_model.hpp"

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

// The model of a file; a bare URDF robot without its joint limits: the
// Panda's reference pose is outside joint 4's range, which a run refuses
// (docs/urdf.md), and these tests are of the step, from the file's pose.
Model model_of_file(const std::string& path) {
  if (std::filesystem::path(path).extension() != ".urdf") return load_model(path);
  UrdfOptions o;
  o.joint_limits = false;
  return load_urdf_model(path, o);
}

// Steps s forward by the model's dt, then back by the same: it must return
// to its start to round-off: eps |q| in the positions, amplified 2/|h_sub|
// in v2 = 2 dq/h_sub - v1 for the shortest sub-step h_sub = shortest * h.
void expect_forward_then_back_returns(Simulation& s, double shortest) {
  const State start = s.state();
  // The model's dt; the stiff spring chain's Newton needs a step below its
  // 0.3 ms period (it runs with step reduction).
  const double dt = s.options().dt;
  double h = dt;
  while (!s.step(h).ok() && h > 1e-3 * dt) h /= 8;
  ASSERT_TRUE(s.step(-h).ok());
  const double q_scale = std::max(1.0, start.q.cwiseAbs().maxCoeff());
  const double v_scale = std::max(1.0, start.v.cwiseAbs().maxCoeff()) + q_scale / (shortest * h);
  const double eps = std::numeric_limits<double>::epsilon();
  EXPECT_LE((s.state().q - start.q).cwiseAbs().maxCoeff(), 64 * eps * q_scale);
  EXPECT_LE((s.state().v - start.v).cwiseAbs().maxCoeff(), 64 * eps * v_scale);
  EXPECT_NEAR(s.time(), start.t, 1e-15);
}

// advance(h) then advance(-h) returns to the start: the step's adjoint is
// itself, the premise of the compositions.
TEST_P(EveryModel, StepForwardThenBackReturnsToTheState) {
  SimulationOptions o = Simulation::options_of(model_of_file(GetParam()));
  o.scheme.name = "endpoint";
  o.scheme.order = 2;
  o.scheme.adaptive = false;
  Simulation s(model_of_file(GetParam()), o);
  expect_forward_then_back_returns(s, 1.0);
}

// The same on the reduced endpoint step (reduced_scheme.hpp), plain and as
// the unequal, partly backward sub-steps of the order-4 composition, on
// every model it serves (the 50- and 200-rod chains along the tree).
// Joint limits off (bilateral_model.hpp: the Panda with its dampers too).
TEST_P(EveryModel, ReducedStepAndComposedStepsForwardThenBackReturnToTheState) {
  Model model = bilateral_model(GetParam());
  if (!reduced_not_applicable(model.system).empty())
    GTEST_SKIP() << "the reduced step does not serve this model";
  for (const int order : {2, 4}) {
    SCOPED_TRACE("order " + std::to_string(order));
    SimulationOptions o = Simulation::options_of(model);
    o.scheme.name = "endpoint";
    o.scheme.order = order;
    o.scheme.adaptive = false;
    o.scheme.formulation = "reduced";
    Simulation s(bilateral_model(GetParam()), o);
    ASSERT_NE(s.scheme().description().find("reduced"), std::string::npos)
        << s.scheme().description();
    double shortest = 1.0;  // 0.28 for order 4
    for (const double g : composition_for_order(order).gamma)
      shortest = std::min(shortest, std::abs(g));
    expect_forward_then_back_returns(s, shortest);
  }
}

std::string model_label(const testing::TestParamInfo<std::string>& info) {
  std::string n = std::filesystem::path(info.param).stem().string();
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel, testing::ValuesIn(every_model()), model_label);

// The augmented step's predictor extrapolates the last two steps' means
// linearly in time (step_means.hpp): exact for a linear function, whatever
// the spacing and the direction; the last means alone where the two steps
// share their midpoint (a step and its reverse) or the reach is too far.
TEST(StepMeansExtrapolation, LinearInTimeAndGuarded) {
  const auto f = [](double t) { return 3.0 - 2.0 * t; };
  StepMeans before;
  before.valid = true;
  const double cases[][3] = {{1.0, 1.5, 2.25}, {1.0, 0.6, 0.35}, {2.0, 2.1, 1.9}, {0.0, -0.3, 0.1}};
  for (const auto& c : cases) {
    before.midpoint = c[0];
    const double w = extrapolation_weight(before, c[1], c[2]);
    EXPECT_NEAR((1.0 + w) * f(c[1]) - w * f(c[0]), f(c[2]), 1e-14) << c[0] << " " << c[1];
  }
  before.midpoint = 1.0;
  EXPECT_EQ(extrapolation_weight(before, 1.0 + 1e-15, 1.2), 0.0);   // a step and its reverse
  EXPECT_EQ(extrapolation_weight(before, 1.1, 2.0), 0.0);           // 9 spacings beyond: too far
  EXPECT_NEAR(extrapolation_weight(before, 1.1, 1.8), 7.0, 1e-12);  // 7 spacings: within reach
  before.valid = false;
  EXPECT_EQ(extrapolation_weight(before, 1.5, 2.0), 0.0);
}

// The predictor's correction per sub-step (stage_corrections.hpp): a
// predictor whose error at a sub-step is linear in time is corrected to
// the solution exactly from the third composed step on (to the last
// error from the second); a sub-step of another size, or a step outside a
// composition, is left as predicted.
TEST(StageCorrections, ExactForErrorsLinearInTimeAndKeyedBySize) {
  const int stages = 3;
  const double H = 0.1, gamma[stages] = {0.4, -0.3, 0.9};
  const auto solution = [](double t, int k) {
    Vector y(2);
    y << std::sin(t) + k, std::cos(3.0 * t);
    return y;
  };
  // The predictor misses by an error linear in t, other at each sub-step.
  const auto guess = [&](double t, int k) {
    Vector e(2);
    e << 0.5 - 2.0 * t + k, 3.0 * t * (k + 1);
    return Vector(solution(t, k) - e);
  };
  StageCorrections c;
  c.reset(stages, 2);
  double t = 0.7;
  for (int n = 0; n < 4; ++n)
    for (int k = 0; k < stages; ++k) {
      Vector y = guess(t, k);
      c.correct(k, t, gamma[k] * H, y);
      const double miss = (y - solution(t, k)).cwiseAbs().maxCoeff();
      if (n == 0) {
        EXPECT_EQ(y, guess(t, k)) << "nothing learnt yet";
      } else if (n == 1) {
        // The last composed step's error, a step H earlier: off by its change.
        EXPECT_NEAR(miss, 3.0 * H * (k + 1), 1e-12);
      } else {
        EXPECT_LT(miss, 1e-13) << "composed step " << n << ", sub-step " << k;
      }
      c.accept(solution(t, k));
      t += gamma[k] * H;
    }
  Vector y = guess(t, 0);
  c.correct(0, t, 0.5 * gamma[0] * H, y);  // another size: not this sub-step's errors
  EXPECT_EQ(y, guess(t, 0));
  c.correct(-1, t, gamma[0] * H, y);  // not a sub-step
  EXPECT_EQ(y, guess(t, 0));
}

// A composed step's predictor corrected per sub-step (and, on the augmented
// step, the settled polish left out) takes the same steps as the step's own
// predictor with every polish (to the Newton tolerance) in fewer Newton
// iterations, energy and constraints exact either way: the bowl on the
// augmented step, the four-bar and the UR5 on the reduced one
// (ReducedOptions::stage_corrections, on by default on both; the rows of
// docs/accuracy-cost.md).
TEST(StageCorrections, SameStepsInFewerNewtonIterations) {
  struct Case {
    const char* file;
    bool reduced;
    int order;
    double dt, duration;
  };
  for (const Case& c :
       {Case{"/bowl.yaml", false, 4, 0.05, 2.0}, Case{"/bowl.yaml", false, 8, 0.1, 2.0},
        Case{"/S4_fourbar.yaml", true, 6, 0.04, 1.0},
        Case{"/urdf/ur5_robot.urdf", true, 4, 0.01, 0.5}}) {
    SCOPED_TRACE(std::string(c.file) + " order " + std::to_string(c.order));
    const Model m = load_model(std::string(HAMILTON_MODELS_DIR) + c.file);
    const System& sys = m.system;
    struct Run {
      State state;
      long newton = 0;
      double dE = 0.0, g = 0.0;
    };
    const auto run = [&](bool corrected) {
      std::unique_ptr<EndpointStep> step;
      if (c.reduced) {
        ReducedOptions o;
        o.newton = m.simulation.newton;
        o.stage_corrections = corrected;
        step = std::make_unique<ReducedScheme>(sys, o);
      } else {
        HamiltonOptions o;
        o.newton = m.simulation.newton;
        o.stage_corrections = corrected;
        o.skip_settled_polish_in_substeps = corrected;
        step = std::make_unique<HamiltonScheme>(sys, o);
      }
      ComposedScheme s(std::move(step), composition_for_order(c.order));
      s.initialize(m.initial.state);
      const double E0 = sys.energy(m.initial.state.q, m.initial.state.v);
      Vector g(sys.constraint_count());
      Run r;
      for (long k = 0; k < std::lround(c.duration / c.dt); ++k) {
        const StepReport rep = s.advance(c.dt);
        EXPECT_TRUE(rep.ok()) << "step " << k;
        r.newton += rep.newton_iterations;
        r.dE = std::max(
            r.dE, std::abs(sys.energy(s.state().q, s.state().v) - E0) / m.simulation.energy_scale);
        sys.constraints(s.state().q, s.state().t, g);
        r.g = std::max(r.g, g.cwiseAbs().maxCoeff());
      }
      r.state = s.state();
      return r;
    };
    const Run plain = run(false), corrected = run(true);
    std::printf("%s order %d: Newton %ld -> %ld\n", c.file, c.order, plain.newton,
                corrected.newton);
    const double q_scale = std::max(1.0, plain.state.q.cwiseAbs().maxCoeff());
    EXPECT_LE((corrected.state.q - plain.state.q).cwiseAbs().maxCoeff(), 1e-10 * q_scale);
    EXPECT_LT(corrected.newton, plain.newton);
    for (const Run* r : {&plain, &corrected}) {
      EXPECT_LE(r->dE, 1e-13);
      EXPECT_LE(r->g, 1e-13);
    }
  }
}

// The step equations read the step's own q1 wherever it lives: the
// assembler keeps views of a particle's coordinates between evaluations, and
// they must follow a new state (step_equations() from states held elsewhere,
// in turn). The bowl's rows in closed form, with f = a x^2 + b y^2 - z
// (a = b = 0.5, models/bowl.yaml) and the surface's sign s = +-1 read off
// the constraint row s f(q2): (h^2/2) times the force balance,
// m (dq - h v1) + (h^2/2) m g e_z + mu s grad f(qm), qm = q1 + dq/2.
TEST(StepEquations, FollowTheStateTheyAreGiven) {
  const Model m = load_model(HAMILTON_MODELS_DIR "/bowl.yaml");
  HamiltonScheme scheme(m.system, {});
  scheme.initialize(m.initial.state);
  const double h = 0.02, mass = 1.0, g = 9.806555, a = 0.5;
  State s1 = m.initial.state, s2 = m.initial.state;
  s2.q << -0.3, 0.8, 0.5 * (0.09 + 0.64);
  s2.v << 0.4, -0.1, 0.2;
  Vector y(4);
  y << 0.01, -0.02, 0.005, 0.003;
  for (const State* s : {&s1, &s2, &s1, &s2}) {
    Vector R;
    scheme.step_equations(*s, h, y, R, nullptr);
    const Vector q2 = s->q + y.head(3), qm = s->q + 0.5 * y.head(3);
    const double f2 = a * q2[0] * q2[0] + a * q2[1] * q2[1] - q2[2];
    const double sign = R[3] / f2;
    EXPECT_NEAR(std::abs(sign), 1.0, 1e-12);
    const double grad[3] = {2 * a * qm[0], 2 * a * qm[1], -1.0};
    for (int i = 0; i < 3; ++i) {
      const double expected = mass * (y[i] - h * s->v[i]) +
                              (i == 2 ? 0.5 * h * h * mass * g : 0.0) + y[3] * sign * grad[i];
      EXPECT_NEAR(R[i], expected, 1e-15) << "row " << i;
    }
  }
}

TEST(BackwardStep, RefusedForSchemesWithoutASymmetricStep) {
  Model m = load_model(HAMILTON_MODELS_DIR "/bowl.yaml");
  SimulationOptions o = Simulation::options_of(m);
  o.scheme.name = "cvode";
  Simulation s(std::move(m), o);
  EXPECT_THROW(s.step(-1e-3), ModelError);
  EXPECT_THROW(s.step(0.0), ModelError);
}

// The order-4 composition of the reduced step on the long chains against
// the same composition of the augmented step, its reference: the same
// states to round-off over 20 steps, energy and constraints exact. `auto`
// picks the reduced step above 12 bodies only where it runs along the tree
// (scheme_factory.cpp), so these sub-steps are the tree path's.
TEST(ComposedReducedStep, LongChainsMatchTheComposedAugmentedStep) {
  for (const char* file : {"S3_chain_N50.yaml", "S3_chain_N200.yaml"}) {
    SCOPED_TRACE(file);
    const std::string path = std::string(HAMILTON_MODELS_DIR) + "/" + file;
    const Model m = load_model(path);
    const System& sys = m.system;
    SchemeSpec spec;
    spec.order = 4;
    spec.formulation = "augmented";
    const auto augmented = make_scheme(sys, spec);
    spec.formulation = "auto";
    const auto reduced = make_scheme(sys, spec);
    augmented->initialize(m.initial.state);
    reduced->initialize(m.initial.state);
    ASSERT_NE(reduced->description().find("reduced"), std::string::npos) << reduced->description();
    const double E0 = sys.energy(m.initial.state.q, m.initial.state.v);
    const double Es = m.simulation.energy_scale;
    Vector g(sys.constraint_count());
    double dq = 0, size = 0, dE = 0, worst_g = 0;
    for (int k = 0; k < 20; ++k) {
      ASSERT_TRUE(augmented->advance(1e-3).ok() && reduced->advance(1e-3).ok()) << "step " << k;
      const State& a = augmented->state();
      const State& r = reduced->state();
      size = std::max(size, a.q.cwiseAbs().maxCoeff());
      dq = std::max(dq, (a.q - r.q).cwiseAbs().maxCoeff());
      dE = std::max(dE, std::abs(sys.energy(r.q, r.v) - E0) / Es);
      sys.constraints(r.q, r.t, g);
      worst_g = std::max(worst_g, g.cwiseAbs().maxCoeff());
    }
    std::printf("%s order 4 reduced: |dq| %.2e of %.2f against augmented, dE %.2e, |g| %.2e\n",
                file, dq, size, dE, worst_g);
    EXPECT_LE(dq, 1e-10 * size);
    EXPECT_LE(dE, 1e-13);
    EXPECT_LE(worst_g, 1e-14);
  }
}

// ---- Observed orders against an independent solution ----

struct Endpoint {
  State state;
  double max_dE = 0.0, max_g = 0.0;
  bool ok = true;
};

// Runs `model` to t_end with the given scheme settings; the worst |dE| and
// |g| over the steps.
Endpoint run_to(const std::string& model, double t_end, double dt, const SchemeSpec& spec) {
  Model m = load_model(model);
  SimulationOptions o = Simulation::options_of(m);
  o.scheme = spec;
  o.dt = dt;
  Simulation s(std::move(m), o);
  Endpoint out;
  const long n = std::lround(t_end / dt);
  for (long k = 1; k <= n && out.ok; ++k) {
    out.ok = s.step(k == n ? t_end - s.time() : dt).ok();
    out.max_dE = std::max(out.max_dE, std::abs(s.energy_change()));
    if (s.system().constraint_count() > 0)
      out.max_g = std::max(out.max_g, s.position_residuals().cwiseAbs().maxCoeff());
  }
  out.state = s.state();
  return out;
}

// The independent solution: CVODE Adams at rtol 3e-16, atol 1e-18 (the
// index-1 ODE; the bowl: the constraint-eliminated minimal coordinates).
// Adams reaches 3.4e-14 (S2) .. 1.3e-15 (bowl) of the order-8 run there;
// BDF at rtol 1e-13 only 1.4e-11, too coarse to judge order 6.
SchemeSpec tight_cvode() {
  SchemeSpec s;
  s.name = "cvode";
  s.cvode_method = "adams";
  s.rtol = 3e-16;
  s.atol = 1e-18;
  return s;
}

SchemeSpec endpoint_of_order(int order, const std::string& formulation = "augmented") {
  SchemeSpec s;
  s.order = order;
  s.formulation = formulation;
  return s;
}

double distance(const State& a, const State& b) { return (a.q - b.q).cwiseAbs().maxCoeff(); }

// A model and the step pair at which order 6 is judged: dt = 1e-2 and 5e-3
// where its error there lies above round-off; on S1 and the bowl order 6 is
// at 8e-14 and 2.6e-15 already at dt = 1e-2 / 5e-3 (round-off of 1 s of
// steps), so it is judged at larger steps (docs/theory.md).
struct OrderCase {
  const char* file;
  double order6_dt;  // and order6_dt / 2
};

class OrderOn : public testing::TestWithParam<OrderCase> {};

std::string order_model_label(const testing::TestParamInfo<OrderCase>& p) {
  const std::string n = p.param.file;
  return n.substr(0, std::min(n.find('_'), n.find('.')));
}

// Orders 4 (dt = 1e-2, 5e-3) and 6 against the tight CVODE run (its own
// error bounded by its distance from the order-8 run, which must lie far
// below the errors judged); the invariants exact at each. Order 4 also
// composing the reduced endpoint step, where it applies.
TEST_P(OrderOn, Orders4And6AgainstATightCvodeRun) {
  const std::string model = std::string(HAMILTON_MODELS_DIR) + "/" + GetParam().file;
  const double T = 1.0;
  const SchemeSpec cvode = tight_cvode();
  const Endpoint reference = run_to(model, T, 0.1, cvode);
  ASSERT_TRUE(reference.ok);
  const Endpoint o8 = run_to(model, T, 2.5e-3, endpoint_of_order(8));
  const double reference_error = distance(o8.state, reference.state);
  std::vector<std::pair<int, std::string>> runs = {{4, "augmented"}, {6, "augmented"}};
  if (reduced_not_applicable(load_model(model).system).empty()) runs.emplace_back(4, "reduced");
  for (const auto& [order, formulation] : runs) {
    const double dt = order == 4 ? 1e-2 : GetParam().order6_dt;
    const Endpoint coarse = run_to(model, T, dt, endpoint_of_order(order, formulation));
    const Endpoint fine = run_to(model, T, dt / 2, endpoint_of_order(order, formulation));
    ASSERT_TRUE(coarse.ok && fine.ok);
    const double e1 = distance(coarse.state, reference.state);
    const double e2 = distance(fine.state, reference.state);
    std::printf(
        "%s order %d (%s): error %.3e at %g, %.3e at %g (rate %.2f); reference %.1e; "
        "|dE| %.1e, |g| %.1e\n",
        GetParam().file, order, formulation.c_str(), e1, dt, e2, dt / 2, std::log2(e1 / e2),
        reference_error, std::max(coarse.max_dE, fine.max_dE), std::max(coarse.max_g, fine.max_g));
    EXPECT_LT(reference_error, 0.05 * e2) << "the reference cannot judge order " << order;
    EXPECT_NEAR(std::log2(e1 / e2), order, 0.3) << "order " << order;
    EXPECT_LE(std::max(coarse.max_dE, fine.max_dE), 1e-13);
    EXPECT_LE(std::max(coarse.max_g, fine.max_g), 1e-14);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, OrderOn,
                         testing::Values(OrderCase{"S1_pendulum.yaml", 0.08},
                                         OrderCase{"S2_double_pendulum.yaml", 1e-2},
                                         OrderCase{"S4_fourbar.yaml", 1e-2},
                                         OrderCase{"bowl.yaml", 0.04}),
                         order_model_label);

// The goal: --adaptive --rtol 1e-8 on the double pendulum (order 4,
// the adaptive default) within 1e-6 m of a tight CVODE run at 2 s; energy
// and constraints exact at every accepted step.
// On the augmented and on the reduced endpoint step.
TEST(AdaptiveStep, DoublePendulumWithin1e6MetresAt2Seconds) {
  const std::string model = HAMILTON_MODELS_DIR "/S2_double_pendulum.yaml";
  const SchemeSpec cvode = tight_cvode();
  const Endpoint reference = run_to(model, 2.0, 0.1, cvode);
  ASSERT_TRUE(reference.ok);
  for (const char* formulation : {"augmented", "reduced"}) {
    SchemeSpec adaptive;
    adaptive.adaptive = true;
    adaptive.rtol = 1e-8;
    adaptive.formulation = formulation;
    const Endpoint run = run_to(model, 2.0, 0.01, adaptive);
    ASSERT_TRUE(run.ok) << formulation;
    EXPECT_NEAR(run.state.t, 2.0, 0.0);  // lands on the output time
    const double error = distance(run.state, reference.state);
    std::printf("adaptive rtol 1e-8 (%s): error %.3e m at 2 s, |dE| %.1e, |g| %.1e\n", formulation,
                error, run.max_dE, run.max_g);
    EXPECT_LT(error, 1e-6) << formulation;
    EXPECT_LE(run.max_dE, 1e-13) << formulation;
    EXPECT_LE(run.max_g, 1e-14) << formulation;
  }
}

// Tighter tolerance, smaller error; a Newton failure (a step far too large
// for the stiff chain's first step) is retried smaller, not fatal.
TEST(AdaptiveStep, TighterToleranceSmallerErrorAndNewtonFailuresRetried) {
  const std::string model = HAMILTON_MODELS_DIR "/S1_pendulum.yaml";
  const SchemeSpec cvode = tight_cvode();
  const Endpoint reference = run_to(model, 1.0, 0.1, cvode);
  double last = 1.0;
  for (double rtol : {1e-5, 1e-7, 1e-9}) {
    SchemeSpec a;
    a.adaptive = true;
    a.rtol = rtol;
    const Endpoint r = run_to(model, 1.0, 0.1, a);
    ASSERT_TRUE(r.ok);
    const double e = distance(r.state, reference.state);
    EXPECT_LT(e, 0.5 * last) << "rtol " << rtol;
    last = e;
  }
  Model stiff = load_model(HAMILTON_MODELS_DIR "/hard_cases/stiff_spring_chain.yaml");
  AdaptiveOptions ao;
  ao.rtol = 1e-6;
  ao.atol = 1e-8;
  HamiltonOptions ho;
  ho.newton = stiff.simulation.newton;
  AdaptiveScheme scheme(std::make_unique<HamiltonScheme>(stiff.system, ho),
                        composition_for_order(4), ao);
  scheme.initialize(stiff.initial.state);
  ASSERT_TRUE(scheme.advance(0.05).ok());
  EXPECT_GT(scheme.newton_failures() + scheme.rejected_steps(), 0);
  EXPECT_DOUBLE_EQ(scheme.state().t, 0.05);
}

// --project-velocities: the reported velocities meet G v + g_t = 0 to
// round-off, are the M-orthogonal projection (v - v_projected is M^-1 G^T x:
// M-orthogonal to every tangent velocity), and the scheme's state is the
// same as without the option.
TEST(ProjectVelocities, ReportedVelocitiesMeetTheVelocityConstraintSchemeUntouched) {
  const std::string model = HAMILTON_MODELS_DIR "/S2_double_pendulum.yaml";
  SimulationOptions o = Simulation::options_of(load_model(model));
  o.dt = 1e-2;
  Simulation raw(load_model(model), o);
  o.project_velocities = true;
  Simulation projected(load_model(model), o);
  for (int k = 0; k < 50; ++k) {
    ASSERT_TRUE(raw.step().ok());
    ASSERT_TRUE(projected.step().ok());
  }
  EXPECT_EQ(raw.state().q, projected.state().q);  // the scheme's states agree bit for bit
  EXPECT_GT(raw.velocity_residuals().cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT(projected.velocity_residuals().cwiseAbs().maxCoeff(), 1e-12);
  // M-orthogonality: dv^T M w = 0 for a tangent w (the projection of any vector).
  const System& sys = raw.system();
  const int n = sys.coordinate_count();
  Matrix M = Matrix::Zero(n, n);
  for (const auto& b : sys.bodies())
    M.block(b->offset(), b->offset(), b->coordinate_count(), b->coordinate_count()) =
        b->mass_matrix();
  Matrix G(sys.constraint_count(), n);
  sys.constraint_jacobian(raw.state().q, raw.state().t, G);
  const Vector dv = raw.state().v - projected.state().v;
  const Eigen::FullPivLU<Matrix> lu(G);
  const Matrix tangent = lu.kernel();
  EXPECT_LT((tangent.transpose() * M * dv).cwiseAbs().maxCoeff(),
            1e-10 * (M * dv).cwiseAbs().maxCoeff() * tangent.cwiseAbs().maxCoeff() + 1e-14);
}

// ---- Newton's iteration: simplified Newton and its stopping test ----

// Chord steps on a kept factorization (the default) reach the same solution
// as Newton with a fresh Jacobian every iteration (reuse_rate 0 never keeps
// one), to the Newton tolerance, at orders 2 and 4, on both formulations;
// both keep energy and constraints at round-off.
TEST(SimplifiedNewton, SameSolutionAsFreshJacobiansEveryIteration) {
  struct Case {
    const char* model;
    int order;
    const char* formulation;
  };
  for (const Case& c :
       {Case{"bowl", 2, "augmented"}, Case{"bowl", 4, "augmented"},
        Case{"S1_pendulum", 4, "augmented"}, Case{"S2_double_pendulum", 2, "augmented"},
        Case{"S2_double_pendulum", 4, "reduced"}, Case{"S4_fourbar", 4, "augmented"},
        Case{"S4_fourbar", 2, "reduced"}}) {
    SCOPED_TRACE(std::string(c.model) + " order " + std::to_string(c.order) + " " + c.formulation);
    const std::string model = HAMILTON_MODELS_DIR "/" + std::string(c.model) + ".yaml";
    SchemeSpec spec = endpoint_of_order(c.order, c.formulation);
    const Endpoint chord = run_to(model, 0.5, 0.01, spec);
    spec.newton.reuse_rate = 0.0;
    const Endpoint fresh = run_to(model, 0.5, 0.01, spec);
    ASSERT_TRUE(chord.ok && fresh.ok);
    const double q_scale = std::max(1.0, fresh.state.q.cwiseAbs().maxCoeff());
    EXPECT_LE((chord.state.q - fresh.state.q).cwiseAbs().maxCoeff(), 1e-10 * q_scale);
    EXPECT_LE(chord.max_dE, 1e-13);
    EXPECT_LE(fresh.max_dE, 1e-13);
    EXPECT_LE(chord.max_g, 1e-14);
  }
}

// A bob whose path runs through the world origin: the rows' convergence
// scale must not vanish with the coordinates (sum |G q| alone does there).
// Independent expectation: the same pendulum hung 1 m higher moves the
// same, shifted, with energy and constraint exact in both.
TEST(NewtonStoppingTest, PendulumThroughTheWorldOrigin) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  auto pendulum = [&](int z) {
    const std::filesystem::path file = dir / ("hamilton_pendulum_" + std::to_string(z) + "_" +
                                              std::to_string(::getpid()) + ".yaml");
    std::ofstream(file) << "bodies:\n  - {name: bob, type: particle, mass: 1.0, position: [0, 0, "
                        << z << "], velocity: [1, 0, 0]}\n"
                        << "joints:\n  - {name: string, type: distance, bodies: [world, bob], "
                        << "point_A: [0, 0, " << z + 1 << "], length: 1.0}\n"
                        << "effects:\n  - {type: gravity, acceleration: [0, 0, -9.81]}\n"
                        << "simulation: {scheme: endpoint, dt: 0.001, duration: 1.2}\n";
    return file;
  };
  const std::filesystem::path low = pendulum(0), high = pendulum(1);
  SchemeSpec spec = endpoint_of_order(2);
  // Back through the origin at t = 1.009 s (a step 2e-5 m from it).
  const Endpoint at_origin = run_to(low.string(), 1.2, 0.001, spec);
  const Endpoint raised = run_to(high.string(), 1.2, 0.001, spec);
  std::filesystem::remove(low);
  std::filesystem::remove(high);
  ASSERT_TRUE(at_origin.ok);
  ASSERT_TRUE(raised.ok);
  Vector shifted = raised.state.q;
  shifted[2] -= 1.0;
  EXPECT_LE((at_origin.state.q - shifted).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE(at_origin.max_dE, 1e-13);
  EXPECT_LE(at_origin.max_g, 1e-14);
}

}  // namespace
}  // namespace hamilton
