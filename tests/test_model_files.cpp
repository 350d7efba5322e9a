// The mechanism models of models/ (and the chain generator), each run
// for 10^4 steps of the endpoint scheme against what it must show:
// conservative ones keep energy to < 1e-11 of their stated scale, joint rows
// < 1e-12 and director rows < 1e-13; damped ones never gain energy and lose
// exactly the dampers' discrete work per step.

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/logging.hpp"
#include "hamilton/redundancy.hpp"
#include "hamilton/simulator.hpp"
#include "joints/joint_coordinates.hpp"
#include "model/chain_model.hpp"
#include "model/load_model.hpp"
#include "model/yaml_loader.hpp"
#include "schemes/scheme_factory.hpp"
#include "support/energy_balance.hpp"

namespace hamilton {
namespace {

// The runs this file adds for the audit of every model take their lengths from here.
// Unoptimised builds (the Debug + ASan job, about 80 times slower) run the
// same code paths over fewer steps.
#ifdef NDEBUG
constexpr long kLongRun = 10000;  // 10^4 steps
constexpr int kShortRun = 20;
#else
constexpr long kLongRun = 300;
constexpr int kShortRun = 2;
#endif

struct ModelRun {
  Model model;
  RunSummary summary;
  testing::Balance balance;
};

void run_loaded(long steps, ModelRun& out) {
  HamiltonScheme scheme(out.model.system, HamiltonOptions{});
  RunOptions o;
  o.dt = out.model.simulation.dt;
  o.duration = o.dt * double(steps);
  o.energy_scale = out.model.simulation.energy_scale;
  out.summary = simulate(out.model.system, scheme, out.model.initial.state, o, &out.balance);
}

void run_model(const std::string& file, long steps, ModelRun& out) {
  out.model = load_yaml_model(std::string(HAMILTON_MODELS_DIR) + "/" + file);
  run_loaded(steps, out);
}

void report(const char* name, const ModelRun& r) {
  std::printf(
      "[ measured ] %s, %ld steps: max |dE|/E_s %.2e, worst |dE - W|/E_s %.2e, joint rows %.2e, "
      "director rows %.2e, Newton %.2f solves/step\n",
      name, r.summary.steps, r.summary.energy.max_abs,
      r.balance.worst_balance / r.summary.energy_scale, r.balance.joint_max, r.balance.director_max,
      double(r.summary.newton_iterations_total) / double(r.summary.steps));
}

// What a conservative model must show over its run (this file's head comment).
void expect_conserved(const ModelRun& r) {
  EXPECT_TRUE(r.summary.completed) << (r.summary.failure ? r.summary.failure->reason : "");
  EXPECT_LT(r.summary.energy.max_abs, 1e-11);
  EXPECT_LT(r.balance.joint_max, 1e-12);
  EXPECT_LT(r.balance.director_max, 1e-13);
}

TEST(MechanismModels, SpatialFourBarKeepsEnergyAndItsLoop) {
  ModelRun r;
  run_model("spatial_fourbar.yaml", 10000, r);
  expect_conserved(r);
  EXPECT_FALSE(r.model.consistency.moved_given_values());  // the file's state is consistent
  report("spatial four-bar (RSSR)", r);
}

TEST(MechanismModels, TopInTheBowlKeepsEnergyAndTheSurface) {
  ModelRun r;
  run_model("bowl_rigid_body.yaml", 10000, r);
  expect_conserved(r);
  report("top in the bowl", r);
}

TEST(MechanismModels, SpringMassDamperChainLosesExactlyTheDamperWork) {
  ModelRun r;
  run_model("spring_mass_damper_chain.yaml", 10000, r);
  ASSERT_TRUE(r.summary.completed);
  EXPECT_EQ(r.model.system.forces().size(), 4u);  // one damper per spring entry
  EXPECT_LE(r.balance.max_increase, 0.0);
  EXPECT_LT(r.balance.worst_balance / r.summary.energy_scale, 1e-12);
  EXPECT_LT(r.balance.total_work, -0.1 * r.summary.energy_scale);  // it did damp
  report("spring-mass-damper chain", r);
}

// The text of a file in models/, for tests that load an edited copy.
std::string model_text(const std::string& file) {
  std::ifstream in(std::string(HAMILTON_MODELS_DIR) + "/" + file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Replaces the first `from` in `text`, which must hold it.
void replace_once(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// The endpoint scheme's configuration at time T, Richardson-extrapolated
// from steps h and h/2 (its error is O(h^2), observed order 2.00 in
// docs/accuracy-cost.md), with a bound on the extrapolation's own error: its
// distance from the extrapolation from 2h and h (the study's check).
struct EndpointReference {
  Vector q;
  double error_bound = 0.0;
};

EndpointReference endpoint_reference(const Model& m, double T, double h) {
  Vector q[3];
  for (int k = 0; k < 3; ++k) {
    auto endpoint = make_scheme(m.system, SchemeSpec{});
    RunOptions o;
    o.dt = 2.0 * h / double(1 << k);
    o.duration = T;
    const RunSummary s = simulate(m.system, *endpoint, m.initial.state, o);
    EXPECT_TRUE(s.completed) << (s.failure ? s.failure->reason : "");
    q[k] = endpoint->state().q;
  }
  EndpointReference r;
  r.q = (4.0 * q[2] - q[1]) / 3.0;
  r.error_bound = (r.q - (4.0 * q[1] - q[0]) / 3.0).cwiseAbs().maxCoeff();
  return r;
}

// The conservative models of models/ not run for 10^4 steps elsewhere (S1,
// S2, S4 and the T-handle built in code: test_rigid_joints.cpp; the spatial
// four-bar, the Bricard loop and the top in the bowl above), each for 10^4
// steps at its file's dt against the same bounds. The spring-mass-damper
// chain without its dampers is conservative too. (The N-link chain: below.)
struct ConservativeCase {
  const char* file;
  const char* drop;  // text removed from the file (every occurrence), or ""
};
class ConservativeModelFile : public ::testing::TestWithParam<ConservativeCase> {};

TEST_P(ConservativeModelFile, KeepsEnergyJointAndDirectorRowsFor1e4Steps) {
  std::string yaml = model_text(GetParam().file);
  const std::string drop = GetParam().drop;
  for (std::size_t at; !drop.empty() && (at = yaml.find(drop)) != std::string::npos;)
    yaml.erase(at, drop.size());
  ModelRun r;
  r.model = load_yaml_model_from_string(yaml, GetParam().file);
  EXPECT_TRUE(r.model.system.forces().empty());  // nothing non-conservative left
  run_loaded(kLongRun, r);
  expect_conserved(r);
  report(GetParam().file, r);
}

INSTANTIATE_TEST_SUITE_P(MechanismModels, ConservativeModelFile,
                         ::testing::Values(ConservativeCase{"slider_crank.yaml", ""},
                                           ConservativeCase{"heavy_top.yaml", ""},
                                           ConservativeCase{"spring_mass_damper_chain.yaml",
                                                            ", damping: 0.3"}),
                         [](const ::testing::TestParamInfo<ConservativeCase>& param) {
                           std::string name = param.param.file;
                           name = name.substr(0, name.find('.'));
                           return name + (*param.param.drop ? "_undamped" : "");
                         });

// The N-link chain (Scene S3 (docs/theory.md)) from its generator at N = 4, released
// horizontal: its free end whips (the hard case of the falling chain, N = 10
// for 2 s in test_hard_cases_long.cpp). N = 4 keeps 10^4 steps cheap.
TEST(MechanismModels, FourLinkChainKeepsEnergyJointAndDirectorRowsFor1e4Steps) {
  ModelRun r;
  r.model = make_chain_model(4);
  run_loaded(kLongRun, r);
  expect_conserved(r);
  report("chain N = 4", r);
}

// A free system with no external force: a T-handle and a rod joined by a
// spherical joint, a spring from the rod to a particle, no gravity, the
// whole moving at 0.7 m/s and tumbling. Its linear momentum
// sum m_b v_com,b is kept to round-off (the rows and the spring are
// translation invariant) over kLongRun / 5 steps.
TEST(MechanismModels, FreeSystemKeepsItsLinearMomentum) {
  const Model m = load_yaml_model_from_string(R"(
bodies:
  - name: handle
    type: rigid_body
    mass: 0.1
    centre_of_mass: [0.0, 0.06, 0.0]
    inertia: {ixx: 0.00042760416666666674, iyy: 4.260416666666668e-05, izz: 0.0004689583333333334}
    inertia_about: body_origin
    position: [0, 0, 0]
    velocity: [0.7, 0.0, -1.2]
    angular_velocity: [20.0, 0.01, 0.01]
  - name: rod
    type: rigid_body
    mass: 0.3
    centre_of_mass: [0.2, 0, 0]
    inertia: {ixx: 2.0e-4, iyy: 4.0e-3, izz: 4.1e-3, ixy: 2.0e-5}
    position: [0, 0.12, 0]
    velocity: [0.7, 0, 0]
    angular_velocity: [0, 0, 3.0]
  - {name: ball, type: particle, mass: 0.2, position: [0.6, 0.3, 0.1], velocity: [0.7, -0.5, 0.2]}
joints:
  - {name: ball_joint, type: spherical, bodies: [handle, rod], anchor: [0, 0.12, 0]}
effects:
  - {name: tether, type: spring, bodies: [rod, ball], point_A: [0.4, 0, 0], stiffness: 30, rest_length: 0.2}
simulation: {dt: 0.001, initial_conditions: project}
)",
                                              "free.yaml");
  auto momentum = [&](const State& s) {
    Vector3 p = Vector3::Zero();
    for (const auto& b : m.system.bodies())
      p += b->mass() *
           (b->point_map(b->centre_of_mass()) * s.v.segment(b->offset(), b->coordinate_count()));
    return p;
  };
  const Vector3 p0 = momentum(m.initial.state);
  ModelRun r;
  double worst = 0.0;
  r.balance.each = [&](const State& s) { worst = std::max(worst, (momentum(s) - p0).norm()); };
  HamiltonScheme scheme(m.system, HamiltonOptions{});
  RunOptions o;
  o.dt = 1e-3;
  o.duration = 1e-3 * double(kLongRun / 5);
  r.summary = simulate(m.system, scheme, m.initial.state, o, &r.balance);
  ASSERT_TRUE(r.summary.completed);
  std::printf(
      "[ measured ] free system, %ld steps: |p - p0|/|p0| %.2e (|p0| %.3f kg m/s), "
      "max |dE|/E0 %.2e, joint rows %.2e\n",
      r.summary.steps, worst / p0.norm(), p0.norm(), r.summary.energy.max_abs, r.balance.joint_max);
  EXPECT_GT(p0.norm(), 0.3);
  EXPECT_LT(worst / p0.norm(), 1e-13);
  EXPECT_LT(r.summary.energy.max_abs, 1e-11);
  EXPECT_LT(r.balance.joint_max, 1e-12);
}

// Every model file under the endpoint, midpoint, CVODE and IDA schemes: 20 steps
// at the file's dt, each final configuration against the endpoint scheme's
// at dt / 4 (one motion, discretized three ways: each is off by its O(dt^2)
// error, or CVODE's tolerance). The midpoint scheme (constraints at step
// midpoints, so step ends off them by O(dt^2)) measures 1 to 9 times the
// endpoint scheme's error: the same order; CVODE at its default tolerance
// is closer than either, and so is IDA (index-2 form, its default tolerance)
// at twice CVODE's bound (IDA's error test leaves the multipliers out).
TEST(MechanismModels, EveryModelRunsUnderEveryBaselineScheme) {
  std::vector<const char*> files = {"S1_pendulum.yaml",
                                    "S2_double_pendulum.yaml",
                                    "S3_chain_N10.yaml",
                                    "S4_fourbar.yaml",
                                    "S4_fourbar_urdf.yaml",
                                    "slider_crank.yaml",
                                    "heavy_top.yaml",
                                    "t_handle.yaml",
                                    "spatial_fourbar.yaml",
                                    "bricard.yaml",
                                    "bowl.yaml",
                                    "bowl_elliptic.yaml",
                                    "bowl_rigid_body.yaml",
                                    "double_pendulum_by_joint_angles.yaml",
                                    "spring_mass_damper_chain.yaml",
                                    "joint_gallery.yaml",
                                    "panda_dampers.yaml",
                                    "ur5_with_additions.yaml"};
  // Unoptimised: a closed loop and a body on a surface.
  if (kShortRun < 20) files = {"S4_fourbar.yaml", "bowl_rigid_body.yaml"};
  for (const char* file : files) {
    SCOPED_TRACE(file);
    const Model m = load_model(std::string(HAMILTON_MODELS_DIR) + "/" + file);
    auto run = [&](const char* name, double dt) {
      SchemeSpec spec;
      spec.name = name;
      auto scheme = make_scheme(m.system, spec);
      RunOptions o;
      o.dt = dt;
      o.duration = kShortRun * m.simulation.dt;
      const RunSummary r = simulate(m.system, *scheme, m.initial.state, o);
      EXPECT_TRUE(r.completed) << name << ": " << (r.failure ? r.failure->reason : "");
      return Vector(scheme->state().q);
    };
    const double dt = m.simulation.dt;
    const Vector ref = run("endpoint", dt / 4);
    auto error = [&](const char* name) { return (run(name, dt) - ref).cwiseAbs().maxCoeff(); };
    const double endpoint = error("endpoint"), midpoint = error("midpoint"), cvode = error("cvode"),
                 ida = error("ida");
    std::printf(
        "[ measured ] %s, %d steps: max |q - q_ref| endpoint %.1e, midpoint %.1e, "
        "cvode %.1e, ida %.1e\n",
        file, kShortRun, endpoint, midpoint, cvode, ida);
    if (kShortRun < 20) continue;  // unoptimised: the code paths only
    EXPECT_LT(midpoint, 20.0 * endpoint + 1e-7);
    EXPECT_LT(cvode, std::max(1e-6, endpoint));
    EXPECT_LT(ida, 2.0 * std::max(1e-6, endpoint));
  }
}

// The library log while `body` runs.
template <class Body>
std::string captured_log(Body&& body) {
  std::ostringstream captured;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(captured);
  const auto old_sinks = logger()->sinks();
  const auto old_level = logger()->level();
  logger()->sinks() = {sink};
  logger()->set_level(spdlog::level::info);
  body();
  logger()->sinks() = old_sinks;
  logger()->set_level(old_level);
  return captured.str();
}

struct IdaRun {
  RunSummary summary;
  Vector q;
  std::string description, log;
};

IdaRun run_ida(const Model& m, const char* form, double rtol, double T) {
  SchemeSpec spec;
  spec.name = "ida";
  spec.ida_form = form;
  spec.rtol = rtol;
  spec.atol = rtol / 100.0;
  auto ida = make_scheme(m.system, spec);
  RunOptions o;
  o.dt = 1e-2;
  o.duration = T;
  o.energy_scale = m.simulation.energy_scale;
  IdaRun r;
  r.log = captured_log([&] { r.summary = simulate(m.system, *ida, m.initial.state, o); });
  r.q = ida->state().q;
  r.description = ida->description();
  return r;
}

// What IDA at rtol (atol = rtol / 100) must show against the endpoint
// reference, from its own error control: each internal step's local error
// is held to about rtol |q| + atol, so, accumulated without growth, the
// configuration after N steps is within N (rtol |q|_max + atol) of the exact
// one (plus the reference's own error), and the energy within N rtol of E_s.
// The velocity constraint is imposed, to the Newton tolerance of v with a
// margin of 100 (the output state is interpolated); the position constraint
// is imposed by GGL only (10 times its Newton tolerance), otherwise it drifts
// by at most the accumulated local error, |G| <= 2 times.
void expect_within_tolerance(const IdaRun& r, const EndpointReference& ref, double rtol, bool ggl,
                             const char* what) {
  ASSERT_TRUE(r.summary.completed)
      << what << ": " << (r.summary.failure ? r.summary.failure->reason : "");
  const double atol = rtol / 100.0;
  const double steps = double(r.summary.internal_steps);
  const double q_scale = ref.q.cwiseAbs().maxCoeff();
  const double dq = (r.q - ref.q).cwiseAbs().maxCoeff();
  std::printf(
      "[ measured ] %s, IDA %s rtol %g: %ld internal steps, max |q - q_ref| %.2e (reference "
      "bound %.1e), max |dE|/E_s %.2e, max |g| %.2e, max |G v| %.2e\n",
      what, ggl ? "ggl" : "index2", rtol, r.summary.internal_steps, dq, ref.error_bound,
      r.summary.energy.max_abs, r.summary.position.max_abs, r.summary.velocity.max_abs);
  EXPECT_LT(dq, steps * (rtol * q_scale + atol) + ref.error_bound) << what;
  EXPECT_LT(r.summary.energy.max_abs, steps * rtol) << what;
  EXPECT_LT(r.summary.velocity.max_abs, 100.0 * (rtol * 2.0 + atol)) << what;
  if (ggl)
    EXPECT_LT(r.summary.position.max_abs, 10.0 * (rtol * q_scale + atol)) << what;
  else
    EXPECT_LT(r.summary.position.max_abs, 2.0 * steps * (rtol * q_scale + atol)) << what;
}

// The four-bar (35 independent rows) at the tolerances where IDA used to
// stop at t = 0 with IDA_CONV_FAIL (lambda's Newton correction grew as 1/h;
// ida_scheme.hpp), over T: the index-2 form at rtol 1e-8 and 1e-10 and, with
// `ggl`, the GGL form at 1e-10.
void ida_on_the_four_bar(double T, bool ggl) {
  const Model m = load_yaml_model(std::string(HAMILTON_MODELS_DIR) + "/S4_fourbar.yaml");
  const EndpointReference ref = endpoint_reference(m, T, 1e-3);
  for (const double rtol : {1e-8, 1e-10})
    expect_within_tolerance(run_ida(m, "index2", rtol, T), ref, rtol, false, "S4");
  if (ggl) expect_within_tolerance(run_ida(m, "ggl", 1e-10, T), ref, 1e-10, true, "S4");
}

TEST(MechanismModels, IdaStartsTheFourBarAtTightTolerances) { ida_on_the_four_bar(0.01, false); }
// 2 s: a meaningful horizon (the study's), label `long` (too slow under ASan).
TEST(IdaLong, FourBarTwoSecondsAtTightTolerances) { ida_on_the_four_bar(2.0, true); }

// S4 closed by a spatial revolute has 3 dependent rows. CVODE and IDA (both
// forms) drop them as the endpoint scheme does; IDA logs their names and
// agrees with the endpoint scheme over T (with `ggl`, both forms).
void ida_on_the_spatial_four_bar(double T, bool ggl) {
  std::string yaml = model_text("S4_fourbar.yaml");
  replace_once(yaml, "type: in_plane_revolute", "type: revolute");
  const Model m = load_yaml_model_from_string(yaml, "fourbar_spatial.yaml");
  SchemeSpec cv;
  cv.name = "cvode";
  auto cvode = make_scheme(m.system, cv);
  cvode->initialize(m.initial.state);
  EXPECT_NE(cvode->description().find("3 redundant rows dropped"), std::string::npos);
  EXPECT_TRUE(cvode->advance(1e-3).ok());

  const EndpointReference ref = endpoint_reference(m, T, 2e-4);
  for (const char* form : {"index2", "ggl"}) {
    if (!ggl && std::string(form) == "ggl") continue;
    const IdaRun ida = run_ida(m, form, 1e-8, T);
    EXPECT_NE(ida.description.find("3 redundant rows dropped"), std::string::npos)
        << ida.description;
    EXPECT_NE(ida.log.find("ida: 3 redundant constraint row(s) dropped (rank 35 of 38): 'C' "
                           "(revolute position, world y); 'C' (revolute axis, z_A . x_B); 'C' "
                           "(revolute axis, z_A . y_B)"),
              std::string::npos)
        << ida.log;
    expect_within_tolerance(ida, ref, 1e-8, std::string(form) == "ggl", "spatial four-bar");
  }
}

TEST(MechanismModels, BaselinesDropDependentRowsAndNameThem) {
  ida_on_the_spatial_four_bar(0.01, false);
}
TEST(IdaLong, SpatialFourBarAgreesWithTheEndpointScheme) { ida_on_the_spatial_four_bar(0.2, true); }

// The orthogonal Bricard loop (models/bricard.yaml): 5 moving rigid bodies and
// the world closed by 6 revolute joints. Grubler-Kutzbach: 6 (6 - 1) - 6 x 5 = 0,
// yet it moves with 1 dof, so exactly one of the 30 joint rows depends on the
// others: with the 30 director rows, rank 59 of 60, and 60 - 59 = 1 dof.
// Without j6 the loop is an open chain whose rows are independent, so the
// dependent row found in declaration order is one of j6's.
TEST(MechanismModels, BricardLoopHasOneDependentRowAndMovesWithOneDof) {
  const Model m = load_yaml_model(std::string(HAMILTON_MODELS_DIR) + "/bricard.yaml");
  EXPECT_EQ(m.system.coordinate_count(), 60);
  EXPECT_EQ(m.system.constraint_count(), 60);
  const RedundancyReport r = find_redundant_rows(m.system, m.initial.state);
  ASSERT_TRUE(r.checked);
  EXPECT_EQ(r.rank, 59);
  ASSERT_EQ(r.dependent.size(), 1u);
  EXPECT_EQ(r.dependent[0].component, "j6");

  ModelRun run;
  std::vector<const Constraint*> joints;
  for (const auto& c : m.system.constraints())
    if (c->type() == "revolute") joints.push_back(c.get());
  ASSERT_EQ(joints.size(), 6u);
  std::vector<double> lo(6, 1e300), hi(6, -1e300), last(6, 0.0), unwrapped(6, 0.0);
  bool first = true;
  run.balance.each = [&](const State& s) {
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const auto& jc = *joint_coordinates_of(*joints[j]);
      const Index k = joints[j]->local_size();
      Vector lq(k), lv(k), pos(1), rate(1);
      gather(*joints[j], s.q, lq);
      gather(*joints[j], s.v, lv);
      jc.joint_coordinates(lq, lv, pos, rate);
      // Unwrap: a step turns a joint by far less than pi.
      double d = first ? pos[0] : std::remainder(pos[0] - last[j], 2.0 * M_PI);
      unwrapped[j] += d;
      last[j] = pos[0];
      lo[j] = std::min(lo[j], unwrapped[j]);
      hi[j] = std::max(hi[j], unwrapped[j]);
    }
    first = false;
  };
  run_model("bricard.yaml", 10000, run);
  expect_conserved(run);
  EXPECT_FALSE(run.model.consistency.moved_given_values());  // the file's state is consistent
  // Along the cycle every joint angle sweeps +-120 deg (the 6R closure traced
  // off-line: max |angle| = 2 pi / 3); it must cover at least 200 deg of that.
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_GT(hi[j] - lo[j], 200.0 * M_PI / 180.0) << joints[j]->name();
    EXPECT_LT(hi[j] - lo[j], 240.5 * M_PI / 180.0) << joints[j]->name();
  }
  std::printf("[ measured ] bricard joint angle ranges (deg):");
  for (std::size_t j = 0; j < 6; ++j) std::printf(" %.1f", (hi[j] - lo[j]) * 180.0 / M_PI);
  std::printf("\n");
  report("Bricard loop", run);
}

// A rough guess of the rates (only one link turning) is projected onto the
// loop's one-dimensional tangent space: the result is a multiple of the
// file's exact rates.
TEST(MechanismModels, BricardRoughRatesProjectOntoItsOneMotion) {
  std::string yaml = model_text("bricard.yaml");
  const Model exact = load_yaml_model_from_string(yaml, "bricard.yaml");
  for (const char* rate :
       {"velocity: [-3.0, 0.0, 0.0]", "velocity: [-3.0, 3.0, 0.0]", "velocity: [-3.0, 0.0, 3.0]",
        "angular_velocity: [15.0, 0.0, 15.0]", "angular_velocity: [15.0, 15.0, 15.0]",
        "angular_velocity: [15.0, 15.0, 0.0]", "angular_velocity: [0.0, 15.0, 0.0]"}) {
    std::size_t at;
    while ((at = yaml.find(rate)) != std::string::npos) yaml.erase(at, std::string(rate).size());
  }
  replace_once(yaml, "initial_conditions: refuse", "initial_conditions: project");
  const Model rough = load_yaml_model_from_string(yaml, "bricard_rough.yaml");
  const Vector& v = rough.initial.state.v;
  const Vector& ve = exact.initial.state.v;
  const double c = v.dot(ve) / ve.dot(ve);
  EXPECT_GT(std::abs(c), 0.05);  // it does move
  EXPECT_LT((v - c * ve).norm(), 1e-10 * ve.norm());
}

// A loop that cannot be assembled is refused naming the loop: S4 with its
// ground pivot D moved to x = 3 m, beyond the reach a + b + c = 2.1 m of
// the crank, coupler and rocker. A pendulum hung beside it (a tree branch
// that does close) is not named.
TEST(MechanismModels, UnassemblableLoopIsRefusedNamingItsJoints) {
  std::string yaml = model_text("S4_fourbar.yaml");
  replace_once(yaml, "position: [1.0, 0.0, 0.0]                     # m: D",
               "position: [3.0, 0.0, 0.0]");
  replace_once(yaml, "frame_A: {position: [1.0, 0.0, 0.0], axis: [0, -1, 0]}   # ground pivot D",
               "frame_A: {position: [3.0, 0.0, 0.0], axis: [0, -1, 0]}");
  replace_once(yaml, "joints:\n",
               R"(  - {name: bob, type: particle, mass: 1.0, position: [0, 2, -1]}
joints:
  - {name: string, type: distance, bodies: [world, bob], point_A: [0, 2, 0], length: 1.0}
)");
  try {
    load_yaml_model_from_string(yaml, "far.yaml");
    ADD_FAILURE() << "an open loop was accepted";
  } catch (const ModelFileError& e) {
    const std::string what = e.what();
    std::printf("[ message ] %s\n", what.c_str());
    EXPECT_NE(what.find("the position constraints cannot be satisfied; the loop of joints 'A', "
                        "'B', 'D', 'C' cannot be closed; worst is"),
              std::string::npos)
        << what;
    EXPECT_EQ(what.find("string"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

// IDA leaves the Bricard loop's dependent row out too (Lambda_r = 0), names
// it, and agrees with the endpoint scheme over T (GGL form: the index-2 form
// costs 5x more on this loop, rigid-bodies-and-joints.md).
void ida_on_bricard(double T) {
  const Model m = load_yaml_model(std::string(HAMILTON_MODELS_DIR) + "/bricard.yaml");
  const IdaRun ida = run_ida(m, "ggl", 1e-8, T);
  EXPECT_NE(ida.description.find("1 redundant rows dropped"), std::string::npos) << ida.description;
  EXPECT_NE(ida.log.find("ida: 1 redundant constraint row(s) dropped (rank 59 of 60): 'j6' "
                         "(revolute axis, z_A . y_B)"),
            std::string::npos)
      << ida.log;
  expect_within_tolerance(ida, endpoint_reference(m, T, 1e-4), 1e-8, true, "Bricard");
}

// Cheap: initialize only (IDA's first steps on this loop take 0.2 s).
TEST(MechanismModels, BricardIdaDropsTheDependentRow) {
  const Model m = load_yaml_model(std::string(HAMILTON_MODELS_DIR) + "/bricard.yaml");
  SchemeSpec spec;
  spec.name = "ida";
  auto ida = make_scheme(m.system, spec);
  const std::string log = captured_log([&] { ida->initialize(m.initial.state); });
  EXPECT_NE(ida->description().find("1 redundant rows dropped"), std::string::npos);
  EXPECT_NE(log.find("'j6' (revolute axis, z_A . y_B)"), std::string::npos) << log;
}
TEST(IdaLong, BricardAgreesWithTheEndpointScheme) { ida_on_bricard(0.1); }

// CVODE leaves the dependent row out (its multiplier 0) and runs the loop:
// the trajectory agrees with the endpoint scheme at a small step, energy is
// held to CVODE's tolerance, and the loop stays closed to the same order.
TEST(MechanismModels, BricardCvodeDropsTheDependentRowAndAgreesWithTheEndpointScheme) {
  const Model m = load_yaml_model(std::string(HAMILTON_MODELS_DIR) + "/bricard.yaml");
  const double T = 0.2;
  SchemeSpec cv;
  cv.name = "cvode";
  cv.rtol = 1e-10;
  cv.atol = 1e-12;
  auto cvode = make_scheme(m.system, cv);
  RunOptions o;
  o.dt = 1e-3;
  o.duration = T;
  const RunSummary c = simulate(m.system, *cvode, m.initial.state, o);
  ASSERT_TRUE(c.completed) << (c.failure ? c.failure->reason : "");
  EXPECT_NE(cvode->description().find("1 redundant rows dropped"), std::string::npos)
      << cvode->description();
  EXPECT_LT(c.energy.max_abs, 1e-7);
  EXPECT_LT(c.position.max_abs, 1e-7);

  auto endpoint = make_scheme(m.system, SchemeSpec{});
  RunOptions e = o;
  e.dt = 1e-4;
  const RunSummary r = simulate(m.system, *endpoint, m.initial.state, e);
  ASSERT_TRUE(r.completed);
  const double dq = (cvode->state().q - endpoint->state().q).cwiseAbs().maxCoeff();
  std::printf(
      "[ measured ] Bricard, CVODE rtol 1e-10: max |dE|/E_s %.2e, max |g| %.2e; "
      "max |q_cvode - q_endpoint(dt 1e-4)| %.2e at t = %g s\n",
      c.energy.max_abs, c.position.max_abs, dq, T);
  EXPECT_LT(dq, 1e-5);
}

}  // namespace
}  // namespace hamilton
