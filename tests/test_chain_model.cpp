// The chain generator builds the model that scripts/make_chain.py writes:
// the generated 10-link chain must step exactly like models/S3_chain_N10.yaml.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <random>

#include "hamilton/errors.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/initial_conditions.hpp"
#include "model/chain_model.hpp"
#include "model/load_model.hpp"

namespace hamilton {
namespace {

TEST(ChainModel, TenLinksStepLikeTheSceneFile) {
  const Model file = load_model(std::string(HAMILTON_MODELS_DIR) + "/S3_chain_N10.yaml");
  const Model made = make_chain_model(10);
  ASSERT_EQ(made.system.coordinate_count(), file.system.coordinate_count());
  ASSERT_EQ(made.system.constraint_count(), file.system.constraint_count());
  EXPECT_EQ(made.system.coordinate_names(), file.system.coordinate_names());
  EXPECT_EQ((made.system.mass_matrix() - file.system.mass_matrix()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(made.simulation.dt, file.simulation.dt);
  EXPECT_EQ(made.simulation.duration, file.simulation.duration);
  EXPECT_NEAR(made.simulation.energy_scale, file.simulation.energy_scale, 1e-15);
  EXPECT_LT((made.initial.state.q - file.initial.state.q).cwiseAbs().maxCoeff(), 1e-16);

  HamiltonScheme a(made.system, {}), b(file.system, {});
  a.initialize(made.initial.state);
  b.initialize(file.initial.state);
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {  // 0.3 s: the chain has folded well away from straight
    ASSERT_TRUE(a.advance(made.simulation.dt).ok());
    ASSERT_TRUE(b.advance(file.simulation.dt).ok());
    worst = std::max(worst, (a.state().q - b.state().q).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-13);
  // The motion is not trivial: the free end has fallen.
  EXPECT_LT(a.state().q[12 * 9 + 2], -0.05);
}

// Modified Newton reuses factorizations across steps but keeps the
// convergence test: the double pendulum's energy and constraints stay exact,
// and the trajectory is the one without reuse to within the Newton tolerance.
TEST(ModifiedNewton, KeepsEnergyAndConstraintsExact) {
  const Model m = load_model(std::string(HAMILTON_MODELS_DIR) + "/S2_double_pendulum.yaml");
  HamiltonOptions reuse;
  reuse.newton.reuse_jacobian = true;
  HamiltonScheme a(m.system, reuse), b(m.system, {});
  a.initialize(m.initial.state);
  b.initialize(m.initial.state);
  const double E0 = m.system.energy(m.initial.state.q, m.initial.state.v);
  const double Es = m.simulation.energy_scale;
  Vector g(m.system.constraint_count());
  double dE = 0.0, worst_g = 0.0, apart = 0.0;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_TRUE(a.advance(m.simulation.dt).ok());
    ASSERT_TRUE(b.advance(m.simulation.dt).ok());
    dE = std::max(dE, std::abs(m.system.energy(a.state().q, a.state().v) - E0) / Es);
    m.system.constraints(a.state().q, a.state().t, g);
    worst_g = std::max(worst_g, g.cwiseAbs().maxCoeff());
    apart = std::max(apart, (a.state().q - b.state().q).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(dE, 1e-11);
  EXPECT_LT(worst_g, 1e-12);
  EXPECT_LT(apart, 1e-8);  // 2 s of a chaotic system, both at the same tolerance
  // It did reuse across steps: far fewer factorizations than Newton
  // iterations, and fewer than one per step, which a solve without it
  // needs at least (its later iterations are chord steps).
  EXPECT_LT(a.newton_profile().factorizations, a.newton_profile().solves / 3);
  EXPECT_GE(b.newton_profile().factorizations, 2000);
  EXPECT_LT(a.newton_profile().factorizations, 2000);
}

// A scene pays only for what it declares: a chain without springs holds no
// spring component, and its Newton matrix no entry reserved for one. Gravity's
// Hessian is zero, so declaring it adds no entry at all; a declared effect adds
// at most its own dofs x dofs blocks (structural, not timed; the time is
// BM_EffectCost in benchmarks/bench_step.cpp).
long newton_entries(const Model& m) {
  HamiltonOptions o;
  o.dense_limit = 0;  // sparse: the matrix holds its pattern only
  HamiltonScheme scheme(m.system, o);
  scheme.initialize(m.initial.state);
  return scheme.newton_matrix_entries();
}

TEST(ChainModel, UndeclaredEffectsCostNoComponentAndNoMatrixEntry) {
  constexpr int kLinks = 10;
  ChainEffects none;
  none.gravity = false;
  const Model bare = make_chain_model(kLinks, none);
  const Model gravity = make_chain_model(kLinks);
  EXPECT_TRUE(bare.system.potentials().empty());
  EXPECT_TRUE(bare.system.forces().empty());
  ASSERT_EQ(gravity.system.potentials().size(), 1u);
  EXPECT_EQ(gravity.system.potentials()[0]->type(), "gravity");
  EXPECT_TRUE(gravity.system.forces().empty());
  const long bare_entries = newton_entries(bare);
  EXPECT_EQ(newton_entries(gravity), bare_entries);

  struct Declared {
    ChainEffects effects;
    const char* type;
    std::size_t count;
  };
  ChainEffects springs, dampers, points;
  springs.joint_springs = true;
  dampers.joint_dampers = true;
  points.point_springs = true;
  for (const Declared& d :
       {Declared{springs, "joint_spring", kLinks}, Declared{dampers, "joint_damper", kLinks},
        Declared{points, "spring", kLinks - 1}}) {
    const Model with = make_chain_model(kLinks, d.effects);
    std::size_t found = 0;
    long block_entries = 0;  // what the declared effect may add at most
    for (const auto& p : with.system.potentials())
      if (p->type() == d.type) {
        ++found;
        block_entries += long(p->dofs().size()) * long(p->dofs().size());
      }
    for (const auto& f : with.system.forces())
      if (f->type() == d.type) {
        ++found;
        block_entries += long(f->dofs().size()) * long(f->dofs().size());
      }
    EXPECT_EQ(found, d.count) << d.type;
    EXPECT_EQ(with.system.potentials().size() + with.system.forces().size(), d.count + 1) << d.type;
    const long entries = newton_entries(with);
    EXPECT_GE(entries, bare_entries) << d.type;
    EXPECT_LE(entries - bare_entries, block_entries) << d.type;
    std::printf("[ measured ] chain N = %d, %s: %ld Newton matrix entries (%ld without)\n", kLinks,
                d.type, entries, bare_entries);
  }
}

// A long chain (460 unknowns) is made consistent through the block
// factorization, as its saddle-point systems take the block path from 200
// unknowns: the positions land on the constraints, and the velocities are
// the M-orthogonal projection of the given ones onto G v = 0, against a
// dense solve of that saddle point.
TEST(ChainModel, LongChainIsMadeConsistentOnTheBlockPath) {
  const Model m = make_chain_model(20);
  const System& system = m.system;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  InitialState init;
  init.state = m.initial.state;
  for (Index i = 0; i < init.state.q.size(); ++i) init.state.q[i] += 1e-4 * u(rng);
  for (Index i = 0; i < init.state.v.size(); ++i) init.state.v[i] += 0.1 * u(rng);
  const Vector v_given = init.state.v;
  const ConsistencyReport report = make_consistent(system, init, InconsistentPolicy::Project);
  EXPECT_GT(report.position_moved, 1e-5);
  EXPECT_GT(report.velocity_moved, 1e-2);

  const State& s = init.state;
  const int n = system.coordinate_count(), rows = system.constraint_count();
  Vector g(rows);
  system.constraints(s.q, s.t, g);
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-12);
  Matrix G(rows, n);
  system.constraint_jacobian(s.q, s.t, G);
  const Matrix M = system.mass_matrix();
  Matrix kkt = Matrix::Zero(n + rows, n + rows);
  kkt.topLeftCorner(n, n) = M;
  kkt.topRightCorner(n, rows) = G.transpose();
  kkt.bottomLeftCorner(rows, n) = G;
  Vector rhs = Vector::Zero(n + rows);
  rhs.head(n) = M * v_given;
  const Vector v_expected = Eigen::FullPivLU<Matrix>(kkt).solve(rhs).head(n);
  EXPECT_LT((s.v - v_expected).cwiseAbs().maxCoeff(), 1e-10 * v_given.cwiseAbs().maxCoeff());
  EXPECT_LT((G * s.v).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ChainModel, RefusesAnEmptyChain) { EXPECT_THROW(make_chain_model(0), ModelError); }

}  // namespace
}  // namespace hamilton
