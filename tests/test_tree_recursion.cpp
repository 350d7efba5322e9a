// The products and the factorization along a tree (tree_recursion.hpp)
// against the same matrices formed densely from their definitions, on a
// random branched tree with free roots, a fixed joint and a border.

#include <gtest/gtest.h>

#include <random>

#include "bodies/rigid_body.hpp"
#include "hamilton/rotation.hpp"
#include "joints/frame.hpp"
#include "tree_recursion.hpp"

namespace hamilton {
namespace {

// Two trees: 0 free (6), 1 <- 0 (1), 2 <- 1 (3), 3 <- 1 (0, a fixed
// joint), 4 <- 3 (2), 5 on the world (1), 6 <- 5 (1), 7 <- 2 (1).
TreeTopology make_tree() {
  TreeTopology t;
  t.parent = {-1, 0, 1, 1, 3, -1, 5, 2};
  t.count = {6, 1, 3, 0, 2, 1, 1, 1};
  for (int c : t.count) {
    t.first.push_back(t.unknowns);
    t.unknowns += c;
  }
  return t;
}

TreeMaps random_maps(const TreeTopology& t, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  TreeMaps m;
  m.resize(t);
  for (int i = 0; i < t.nodes(); ++i) {
    m.X[std::size_t(i)] = Matrix3::NullaryExpr([&] { return u(rng); });
    m.Psi[std::size_t(i)] =
        TwistMap::NullaryExpr(6, t.count[std::size_t(i)], [&] { return u(rng); });
  }
  return m;
}

// W (6 nodes x unknowns) from its definition: t_i = Phi_i t_p + Psi_i nu_i.
Matrix dense_W(const TreeTopology& t, const TreeMaps& m) {
  Matrix W = Matrix::Zero(6 * t.nodes(), t.unknowns);
  for (int i = 0; i < t.nodes(); ++i) {
    const std::size_t n = std::size_t(i);
    if (t.parent[n] >= 0) {
      Matrix6 Phi = Matrix6::Identity();
      Phi.topRightCorner<3, 3>() = m.X[n];
      W.middleRows(6 * i, 6) = Phi * W.middleRows(6 * t.parent[n], 6);
    }
    W.block(6 * i, t.first[n], 6, t.count[n]) += m.Psi[n];
  }
  return W;
}

TEST(TreeRecursion, ProductsAreThoseOfW) {
  std::mt19937 rng(7);
  const TreeTopology t = make_tree();
  const TreeMaps m = random_maps(t, rng);
  const Matrix W = dense_W(t, m);
  const Vector nu = Vector::Random(t.unknowns);
  std::vector<Vector6> tw(std::size_t(t.nodes()));
  twists_of(t, m, nu, tw);
  const Vector Wnu = W * nu;
  for (int i = 0; i < t.nodes(); ++i)
    EXPECT_LE((tw[std::size_t(i)] - Wnu.segment<6>(6 * i)).cwiseAbs().maxCoeff(), 1e-13);
  std::vector<Vector6> f(std::size_t(t.nodes()));
  Vector fd(6 * t.nodes());
  for (int i = 0; i < t.nodes(); ++i) {
    f[std::size_t(i)] = Vector6::Random();
    fd.segment<6>(6 * i) = f[std::size_t(i)];
  }
  Vector R(t.unknowns);
  project_wrenches(t, m, f, R);
  EXPECT_LE((R - W.transpose() * fd).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(TreeRecursion, FactorizationSolvesTheBorderedMatrix) {
  std::mt19937 rng(11);
  const TreeTopology t = make_tree();
  const TreeMaps mid = random_maps(t, rng), end = random_maps(t, rng);
  const int k = t.unknowns, external = 2, internal = 6, border = external + internal;
  TreeFactorization F(t, border, external);
  F.set_maps(mid, end);
  // D: node blocks dominant (a mass), parent-child couplings smaller.
  const int N = t.nodes();
  Matrix D = Matrix::Zero(6 * N, 6 * N);
  for (int i = 0; i < N; ++i) {
    F.diagonal(i) = 10.0 * Matrix6::Identity() + Matrix6::Random();
    D.block(6 * i, 6 * i, 6, 6) = F.diagonal(i);
    if (const int p = t.parent[std::size_t(i)]; p >= 0) {
      F.to_parent(i) = 0.3 * Matrix6::Random();
      F.from_parent(i) = 0.3 * Matrix6::Random();
      D.block(6 * i, 6 * p, 6, 6) = F.to_parent(i);
      D.block(6 * p, 6 * i, 6, 6) = F.from_parent(i);
    }
  }
  F.border_columns() = Matrix::Random(k, border);
  F.border_rows() = Matrix::Random(border, k);
  F.corner().setZero();
  F.corner().bottomRightCorner(internal, internal) =
      Matrix::Identity(internal, internal) + 0.1 * Matrix::Random(internal, internal);
  // The bordered matrix from its definition; its external part with the
  // internal unknowns eliminated.
  Matrix full(k + border, k + border);
  full.topLeftCorner(k, k) = dense_W(t, mid).transpose() * D * dense_W(t, end);
  full.topRightCorner(k, border) = F.border_columns();
  full.bottomLeftCorner(border, k) = F.border_rows();
  full.bottomRightCorner(border, border) = F.corner();
  const int e = k + external;
  const Matrix J =
      full.topLeftCorner(e, e) - full.topRightCorner(e, internal) *
                                     full.bottomRightCorner(internal, internal).inverse() *
                                     full.bottomLeftCorner(internal, e);
  Vector x = Vector::Random(e), y(e);
  F.multiply(x, y);
  EXPECT_LE((y - J * x).cwiseAbs().maxCoeff(), 1e-12 * (J * x).cwiseAbs().maxCoeff());
  ASSERT_EQ(F.factorize(), FactorStatus::Ok);
  const Vector b = Vector::Random(e);
  Vector s(e);
  F.solve(b, s);
  EXPECT_LE((J * s - b).cwiseAbs().maxCoeff(), 1e-11 * b.cwiseAbs().maxCoeff());
  EXPECT_LE((s - J.lu().solve(b)).cwiseAbs().maxCoeff(), 1e-10 * s.cwiseAbs().maxCoeff());
}

// A frame's maps on a rigid body evaluated by their scaled-identity blocks
// (affine_map.hpp) against the dense products L q + c, L^T y and
// L^T M + M^T L; a map without that form keeps the dense product.
TEST(TreeRecursion, FrameMapsByBlocksMatchTheDenseProducts) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const RigidBody body("link", 2.0, Vector3(0.1, -0.2, 0.3), Matrix3::Identity());
  FramePlacement X;
  X.p_BF = Vector3(0.4, 0.5, -0.6);
  X.R_BF = rotation_from_axis_angle(Vector3(1.0, 2.0, 3.0).normalized(), 0.7);
  for (const Index offset : {Index(0), Index(12)}) {
    const Frame F(&body, X, offset, 24);
    const Vector q = Vector::NullaryExpr(24, [&] { return u(rng); });
    const Vector3 y(u(rng), u(rng), u(rng));
    std::vector<const AffineMap*> maps{&F.origin()};
    for (int k = 0; k < 3; ++k) maps.push_back(&F.axis(k));
    for (const AffineMap* a : maps) {
      const Vector3 dense = a->L * q + a->c;
      EXPECT_LE((a->value(q) - dense).cwiseAbs().maxCoeff(), 1e-15 * (1.0 + dense.norm()));
      Vector t = Vector::Constant(24, 0.5);
      a->add_transpose_times(y, t);
      const Vector t_dense = Vector::Constant(24, 0.5) + a->L.transpose() * y;
      EXPECT_LE((t - t_dense).cwiseAbs().maxCoeff(), 1e-15);
    }
  }
  // The constant Hessian of a . b by blocks: a frame on each of two bodies.
  const Frame F(&body, X, 0, 24), M(&body, FramePlacement{}, 12, 24);
  for (const AffineMap* a : {&F.origin(), &F.axis(1)})
    for (const AffineMap* b : {&M.origin(), &M.axis(2)}) {
      Matrix H = Matrix::Constant(24, 24, 0.25);
      a->add_product_hessian(*b, -1.5, H);
      const Matrix H_dense = Matrix::Constant(24, 24, 0.25) -
                             1.5 * (a->L.transpose() * b->L + b->L.transpose() * a->L);
      EXPECT_LE((H - H_dense).cwiseAbs().maxCoeff(), 1e-15);
    }
  AffineMap general{JointMap::NullaryExpr(3, 12, [&] { return u(rng); }), Vector3(1.0, 2.0, 3.0)};
  const Vector q = Vector::NullaryExpr(12, [&] { return u(rng); });
  EXPECT_LE((general.value(q) - (general.L * q + general.c)).cwiseAbs().maxCoeff(), 1e-14);
}

}  // namespace
}  // namespace hamilton
