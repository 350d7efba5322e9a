// The step assembler (libhamilton/src/step_assembler.hpp) on its own: its
// Jacobian against central differences of its own residual, with the
// constraints at the step end and at the midpoint, on models with every kind
// of component (quadratic and non-quadratic joints, constant Hessians,
// potentials, forces, a dropped redundant row); the term sizes bound the
// residual; and evaluating allocates nothing.

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>

#include "hamilton/redundancy.hpp"
#include "model/load_model.hpp"
#include "step_assembler.hpp"
#include "support/counting_malloc.hpp"
#include "support/finite_differences.hpp"

namespace hamilton {
namespace {

using testing::numeric_jacobian;
using testing::random_vector;
using testing::relative_error;

// An assembler bound to a dense matrix of its own pattern, on a model loaded
// from models/, with the rows redundant at the initial state dropped.
struct Bench {
  Model model;
  std::unique_ptr<StepAssembler> assembler;
  std::unique_ptr<JacobianMatrix> J;

  Bench(const std::string& file, ConstraintPlacement placement)
      : model(load_model(std::string(HAMILTON_MODELS_DIR) + "/" + file)) {
    const System& sys = model.system;
    std::vector<bool> active(static_cast<std::size_t>(sys.constraint_count()), true);
    for (int r : find_redundant_rows(sys, model.initial.state).dependent_rows)
      active[static_cast<std::size_t>(r)] = false;
    assembler = std::make_unique<StepAssembler>(sys, placement, active);
    J = std::make_unique<JacobianMatrix>(assembler->size(), assembler->pattern(), Storage::Dense);
    assembler->bind(*J);
  }
};

// Unknowns near a step of size h from the initial state: dq about h v1 plus
// noise, multipliers of the size gravity gives.
Vector nearby_unknowns(const Bench& b, double h, std::mt19937& rng) {
  const int n = b.model.system.coordinate_count();
  Vector y = random_vector(rng, b.assembler->size(), 0.5 * h * h);
  y.head(n) += h * b.model.initial.state.v + random_vector(rng, n, 1e-3);
  return y;
}

struct Case {
  const char* model;
  ConstraintPlacement placement;
};

class StepAssemblerModels : public ::testing::TestWithParam<Case> {};

TEST_P(StepAssemblerModels, JacobianIsTheDerivativeOfTheResidual) {
  Bench b(GetParam().model, GetParam().placement);
  const State& s = b.model.initial.state;
  const double h = 0.01;
  b.assembler->set_step(s.t, h, s.q, s.v);
  const int size = b.assembler->size();
  Vector R(size), S(size);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 3; ++trial) {
    const Vector y = nearby_unknowns(b, h, rng);
    b.J->set_zero();
    b.assembler->evaluate(y, R, S, b.J.get());
    const Matrix J = b.J->to_dense();
    auto residual = [&](const Vector& x) {
      Vector r(size), t(size);
      b.assembler->evaluate(x, r, t, nullptr);
      return r;
    };
    const Matrix fd = numeric_jacobian(residual, y, size, 1e-7);
    EXPECT_LT(relative_error(J, fd), 1e-6) << GetParam().model << ", trial " << trial;
    // The same residual with and without the Jacobian.
    EXPECT_EQ(residual(y), R);
    // Each row's terms bound it: the basis of Newton's row-scaled test.
    for (Index i = 0; i < size; ++i) EXPECT_LE(std::abs(R[i]), S[i] * (1 + 1e-12) + 1e-300);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Models, StepAssemblerModels,
    ::testing::Values(Case{"bowl.yaml", ConstraintPlacement::EndPoint},
                      Case{"bowl.yaml", ConstraintPlacement::MidPoint},
                      Case{"bowl_rigid_body.yaml", ConstraintPlacement::EndPoint},
                      Case{"S2_double_pendulum.yaml", ConstraintPlacement::EndPoint},
                      Case{"S2_double_pendulum.yaml", ConstraintPlacement::MidPoint},
                      Case{"S4_fourbar.yaml", ConstraintPlacement::EndPoint},
                      Case{"joint_gallery.yaml", ConstraintPlacement::EndPoint},
                      Case{"screw_jack.yaml", ConstraintPlacement::MidPoint},
                      Case{"spring_mass_damper_chain.yaml", ConstraintPlacement::EndPoint},
                      Case{"heavy_top.yaml", ConstraintPlacement::EndPoint},
                      Case{"bricard.yaml", ConstraintPlacement::EndPoint}));

// The Bricard linkage's loop has a dependent row: it gets no unknown, and
// the unknowns of the rows kept map back to their global rows.
TEST(StepAssembler, DroppedRowsHaveNoUnknown) {
  Bench b("bricard.yaml", ConstraintPlacement::EndPoint);
  const System& sys = b.model.system;
  const auto dropped = find_redundant_rows(sys, b.model.initial.state).dependent_rows;
  ASSERT_FALSE(dropped.empty());
  EXPECT_EQ(b.assembler->size(),
            sys.coordinate_count() + sys.constraint_count() - static_cast<int>(dropped.size()));
  for (int r : dropped) EXPECT_EQ(b.assembler->y_row(r), -1);
  for (int r = 0; r < sys.constraint_count(); ++r)
    if (const int yr = b.assembler->y_row(r); yr >= 0) {
      EXPECT_EQ(b.assembler->constraint_row(yr), r);
    }
  EXPECT_EQ(b.assembler->constraint_row(0), -1);  // a coordinate
}

TEST(StepAssembler, EvaluatingAllocatesNothing) {
  if (!kCountingMalloc) GTEST_SKIP() << "malloc is not counted under the sanitizers";
  for (const char* model : {"bowl.yaml", "S4_fourbar.yaml", "spring_mass_damper_chain.yaml"}) {
    Bench b(model, ConstraintPlacement::EndPoint);
    const State& s = b.model.initial.state;
    const int size = b.assembler->size();
    Vector R(size), S(size);
    std::mt19937 rng(3);
    const Vector y = nearby_unknowns(b, 0.01, rng);
    const long before = g_allocations.load();
    b.assembler->set_step(s.t, 0.01, s.q, s.v);
    b.J->set_zero();
    b.assembler->evaluate(y, R, S, b.J.get());
    b.assembler->evaluate(y, R, S, nullptr);
    EXPECT_EQ(g_allocations.load() - before, 0) << model;
  }
}

}  // namespace
}  // namespace hamilton
