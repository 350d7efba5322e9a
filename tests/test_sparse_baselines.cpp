// The SUNDIALS baselines with sparse Newton matrices (sparse_derivatives.hpp,
// cvode_scheme.cpp, ida_scheme.cpp) against an independent solution: CVODE
// Adams with its fixed-point iteration, which never forms a Newton matrix.
// A wrong Newton matrix shows as many more nonlinear iterations per step
// than a right one (CVODE and IDA keep a matrix for several steps and take
// about 1.1-1.4 iterations per step with it) or as failed steps.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "model/load_model.hpp"
#include "schemes/cvode_scheme.hpp"
#include "schemes/ida_scheme.hpp"

namespace hamilton {
namespace {

struct BaselineRun {
  State state;
  long internal_steps = 0, iterations = 0;
  bool ok = true;
};

BaselineRun run(Scheme& scheme, const Model& m, double t_end, double interval) {
  scheme.initialize(m.initial.state);
  BaselineRun out;
  const long n = std::lround(t_end / interval);
  for (long k = 0; k < n && out.ok; ++k) {
    const StepReport r = scheme.advance(interval);
    out.ok = r.ok();
    out.iterations += r.newton_iterations;
  }
  out.state = scheme.state();
  out.internal_steps = scheme.internal_steps();
  return out;
}

class SparseBaselines : public testing::TestWithParam<const char*> {};

TEST_P(SparseBaselines, BdfAndIdaMeetTheFixedPointAdamsRun) {
  const Model m = load_model(std::string(HAMILTON_MODELS_DIR) + "/" + GetParam());
  const double T = 0.3, interval = 0.01;
  CvodeOptions adams;
  adams.form = CvodeOptions::Form::Index1;
  adams.rtol = 1e-12;
  adams.atol = 1e-14;
  CvodeScheme reference_scheme(m.system, adams);
  const BaselineRun reference = run(reference_scheme, m, T, interval);
  ASSERT_TRUE(reference.ok);

  CvodeOptions bdf = adams;
  bdf.method = CvodeOptions::Method::Bdf;
  bdf.rtol = 1e-10;
  bdf.atol = 1e-12;
  CvodeScheme cvode(m.system, bdf);
  ASSERT_NE(cvode.description().find("sparse KLU"), std::string::npos) << cvode.description();
  IdaOptions index2;
  index2.rtol = 1e-10;
  index2.atol = 1e-12;
  IdaOptions ggl = index2;
  ggl.form = IdaOptions::Form::Ggl;
  IdaScheme ida(m.system, index2), ida_ggl(m.system, ggl);
  for (Scheme* scheme :
       {static_cast<Scheme*>(&cvode), static_cast<Scheme*>(&ida), static_cast<Scheme*>(&ida_ggl)}) {
    const BaselineRun r = run(*scheme, m, T, interval);
    ASSERT_TRUE(r.ok) << scheme->description();
    const double error = (r.state.q - reference.state.q).cwiseAbs().maxCoeff();
    const double per_step = double(r.iterations) / double(r.internal_steps);
    std::printf("%s, %s: |q - q_adams| %.2e, %ld steps, %.2f iterations per step\n", GetParam(),
                scheme->description().c_str(), error, r.internal_steps, per_step);
    EXPECT_LT(error, 1e-7) << scheme->description();
    EXPECT_LT(per_step, 1.6) << scheme->description();
  }
}

// A tree (the 10-rod chain), a closed loop (the four-bar) and the double pendulum.
INSTANTIATE_TEST_SUITE_P(Models, SparseBaselines,
                         testing::Values("S3_chain_N10.yaml", "S4_fourbar.yaml",
                                         "S2_double_pendulum.yaml"),
                         [](const testing::TestParamInfo<const char*>& p) {
                           const std::string n = p.param;
                           return n.substr(0, n.find('.'));
                         });

}  // namespace
}  // namespace hamilton
