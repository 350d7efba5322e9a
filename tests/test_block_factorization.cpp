// The block factorization (src/block_factorization.hpp) against dense LU with
// partial pivoting on the Newton matrices of the scene models at random
// states: the same solution to round-off, no fill on trees, and a KLU
// fallback when a block pivot vanishes.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <string>

#include "block_factorization.hpp"
#include "hamilton/hamilton_scheme.hpp"
#include "hamilton/jacobian_matrix.hpp"
#include "model/chain_model.hpp"
#include "model/load_model.hpp"
#include "model/yaml_loader.hpp"
#include "unknown_blocks.hpp"

namespace hamilton {
namespace {

struct NewtonMatrix {
  Matrix dense;
  std::vector<std::pair<int, int>> entries;  // the non-zeros
  std::vector<int> blocks;
};

// The Newton matrix of the endpoint scheme at a random state near the
// initial one, with random unknowns (dq, mu): every entry the model can make
// non-zero is non-zero there.
NewtonMatrix newton_matrix(const Model& model, unsigned seed) {
  HamiltonScheme scheme(model.system, {});
  scheme.initialize(model.initial.state);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s = model.initial.state;
  for (Index i = 0; i < s.q.size(); ++i) s.q[i] += 1e-2 * u(rng);
  for (Index i = 0; i < s.v.size(); ++i) s.v[i] += u(rng);
  const int size = scheme.unknown_count();
  Vector y(size), R(size);
  for (Index i = 0; i < size; ++i) y[i] = 1e-3 * u(rng);
  NewtonMatrix out;
  scheme.step_equations(s, model.simulation.dt, y, R, &out.dense);
  for (Index c = 0; c < size; ++c)
    for (Index r = 0; r < size; ++r)
      if (out.dense(r, c) != 0.0) out.entries.emplace_back(int(r), int(c));
  const int n = model.system.coordinate_count();
  std::vector<int> y_row(static_cast<std::size_t>(model.system.constraint_count()), -1);
  std::set<int> dropped(scheme.redundancy().dependent_rows.begin(),
                        scheme.redundancy().dependent_rows.end());
  int next = n;
  for (int r = 0; r < model.system.constraint_count(); ++r)
    if (!dropped.count(r)) y_row[static_cast<std::size_t>(r)] = next++;
  // The unilateral rows' multipliers follow (contacts, joint limits): each a
  // block of its own, which unknown_blocks() gives what no row claims.
  EXPECT_EQ(next + model.system.unilateral_row_count(), size);
  out.blocks = unknown_blocks(model.system, y_row, size);
  return out;
}

std::unique_ptr<JacobianMatrix> block_matrix(const NewtonMatrix& m) {
  auto J =
      std::make_unique<JacobianMatrix>(int(m.dense.rows()), m.entries, Storage::Block, m.blocks);
  J->set_zero();
  for (auto [r, c] : m.entries) J->values()[J->slot(r, c)] = m.dense(r, c);
  return J;
}

// The coupled pairs of blocks of m and, for each ordered pair (a, b), the
// leading corner (rows, cols) of block (a, b) that holds its non-zeros (the
// unknowns numbered inside each block in their global order).
struct BlockStructure {
  std::map<int, Index> size;
  std::set<std::pair<int, int>> pairs;  // a < b
  std::map<std::pair<int, int>, std::pair<Index, Index>> corner;
};
BlockStructure block_structure(const NewtonMatrix& m) {
  BlockStructure s;
  std::vector<Index> local(m.blocks.size());
  for (std::size_t i = 0; i < m.blocks.size(); ++i) local[i] = s.size[m.blocks[i]]++;
  for (auto [r, c] : m.entries) {
    const int br = m.blocks[std::size_t(r)], bc = m.blocks[std::size_t(c)];
    if (br == bc) continue;
    s.pairs.insert({std::min(br, bc), std::max(br, bc)});
    auto& k = s.corner[{br, bc}];
    k.first = std::max(k.first, local[std::size_t(r)] + 1);
    k.second = std::max(k.second, local[std::size_t(c)] + 1);
  }
  return s;
}

// Entries a fill-free block elimination holding whole blocks stores: the
// diagonal blocks and both blocks of every coupled pair.
Index whole_block_entries(const BlockStructure& s) {
  Index total = 0;
  for (auto [b, n] : s.size) total += n * n;
  for (auto [a, b] : s.pairs) total += 2 * s.size.at(a) * s.size.at(b);
  return total;
}

// What it stores holding only the corners: the block below the pivot as its
// corner, the block above it with all the pivot's rows. Which of a pair is
// eliminated first is the factorization's choice: {least, most} over both.
std::pair<Index, Index> corner_entries(const BlockStructure& s) {
  Index least = 0, most = 0;
  for (auto [b, n] : s.size) least += n * n;
  most = least;
  for (auto [a, b] : s.pairs) {
    const auto [ab_rows, ab_cols] = s.corner.at({a, b});
    const auto [ba_rows, ba_cols] = s.corner.at({b, a});
    const Index a_first = ba_rows * ba_cols + s.size.at(a) * ab_cols;
    const Index b_first = ab_rows * ab_cols + s.size.at(b) * ba_cols;
    least += std::min(a_first, b_first);
    most += std::max(a_first, b_first);
  }
  return {least, most};
}

// "S4_fourbar.yaml" -> "S4_fourbar".
std::string test_name(const ::testing::TestParamInfo<std::string>& param) {
  std::string s = param.param.substr(0, param.param.find('.'));
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

class ModelMatrices : public ::testing::TestWithParam<std::string> {};

Model model_for(const std::string& name) {
  if (name.rfind("chain", 0) == 0) return make_chain_model(std::stoi(name.substr(5)));
  return load_model(std::string(HAMILTON_MODELS_DIR) + "/" + name);
}

TEST_P(ModelMatrices, BlockSolveMatchesDenseLU) {
  const Model model = model_for(GetParam());
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const NewtonMatrix m = newton_matrix(model, seed);
    auto J = block_matrix(m);
    ASSERT_EQ(J->factorize(), FactorStatus::Ok);
    EXPECT_EQ(J->block_fallbacks(), 0) << "the block pivots were trusted";
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Vector b(m.dense.rows()), x(m.dense.rows());
    for (Index i = 0; i < b.size(); ++i) b[i] = u(rng);
    J->solve(b, x);
    // Reference in extended precision; the block solve must be as accurate
    // as double-precision dense LU (2e-12 relative, or within 10x of dense
    // LU's own error on the ill-conditioned ones, e.g. the slider-crank's
    // 1e-7 kg m^2 crank inertia).
    using LongMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
    using LongVector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
    const LongVector exact = LongMatrix(m.dense.cast<long double>())
                                 .fullPivLu()
                                 .solve(LongVector(b.cast<long double>()));
    const Vector expected = exact.cast<double>();
    const double dense_error = (m.dense.partialPivLu().solve(b) - expected).norm();
    EXPECT_LT((x - expected).norm(), std::max(2e-12 * expected.norm(), 10.0 * dense_error))
        << GetParam() << " seed " << seed << " dense LU error " << dense_error;
    EXPECT_LT((m.dense * x - b).norm(), 1e-12 * (m.dense.norm() * x.norm() + b.norm()));
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ModelMatrices,
                         ::testing::Values("S1_pendulum.yaml", "S2_double_pendulum.yaml",
                                           "S4_fourbar.yaml", "chain10", "ur5_with_additions.yaml",
                                           "spatial_fourbar.yaml", "slider_crank.yaml", "bowl.yaml",
                                           "bowl_rigid_body.yaml", "panda_dampers.yaml"),
                         test_name);

// A block map with an unknown left out (-1) is refused with its reason; it
// indexed the per-block tables out of range (the Panda with its URDF limits,
// whose limit rows' multipliers the map had left out, crashed here).
TEST(BlockFactorization, UnknownWithoutABlockIsRefused) {
  const NewtonMatrix m = newton_matrix(model_for("panda_dampers.yaml"), 1);
  ASSERT_GT(model_for("panda_dampers.yaml").system.unilateral_row_count(), 0);
  for (int b : m.blocks) EXPECT_GE(b, 0);
  std::vector<int> blocks = m.blocks;
  blocks.back() = -1;
  EXPECT_THROW(JacobianMatrix(int(m.dense.rows()), m.entries, Storage::Block, blocks),
               std::logic_error);
}

// The block factorization's symbolic analysis of m's pattern (the diagonal
// always included, as JacobianMatrix does).
BlockFactorization block_factorization_of(const NewtonMatrix& m) {
  Eigen::SparseMatrix<double> pattern(m.dense.rows(), m.dense.cols());
  std::vector<Eigen::Triplet<double>> t;
  for (auto [r, c] : m.entries) t.emplace_back(r, c, 1.0);
  for (Index i = 0; i < m.dense.rows(); ++i) t.emplace_back(i, i, 0.0);
  pattern.setFromTriplets(t.begin(), t.end());
  pattern.makeCompressed();
  return BlockFactorization(int(m.dense.rows()), pattern.outerIndexPtr(), pattern.innerIndexPtr(),
                            m.blocks, m.entries);
}

// A chain is a tree of blocks: eliminated leaves first, nothing fills in.
// Only the corners that can be non-zero are stored: a joint's Hessian couples
// two links' 12 coordinates, not their 18 x 18 blocks (director rows
// included), which is most of the saving against whole blocks.
TEST(BlockFactorization, TreeHasNoFill) {
  const NewtonMatrix m = newton_matrix(make_chain_model(10), 7);
  BlockFactorization f = block_factorization_of(m);
  const BlockStructure s = block_structure(m);
  EXPECT_EQ(f.block_count(), 10 + 10);  // links (18 unknowns) and joints (5)
  EXPECT_EQ(f.off_diagonal_blocks(), 2 * Index(s.pairs.size()));
  const auto [least, most] = corner_entries(s);
  EXPECT_GE(f.stored_entries(), least);
  EXPECT_LE(f.stored_entries(), most);
  EXPECT_LT(double(f.stored_entries()), 0.8 * double(whole_block_entries(s)));
}

// A closed loop (the four-bar) fills in, boundedly, and still solves exactly.
TEST(BlockFactorization, LoopFillsIn) {
  const NewtonMatrix m = newton_matrix(model_for("S4_fourbar.yaml"), 3);
  BlockFactorization f = block_factorization_of(m);
  EXPECT_GT(f.off_diagonal_blocks(), 2 * Index(block_structure(m).pairs.size()));
  EXPECT_LT(f.stored_entries(), m.dense.size());
}

// A block whose pivot vanishes (here a 1x1 block holding 0 although the
// matrix is regular) hands the factorization to KLU, which pivots across
// blocks; a singular matrix is still reported singular.
TEST(BlockFactorization, VanishingBlockPivotFallsBackToKlu) {
  const std::vector<std::pair<int, int>> entries{{0, 0}, {0, 1}, {1, 0}, {1, 1},
                                                 {2, 2}, {1, 2}, {2, 1}};
  JacobianMatrix J(3, entries, Storage::Block, {0, 1, 2});
  auto fill = [&](double a00) {
    J.set_zero();
    J.values()[J.slot(0, 0)] = a00;
    J.values()[J.slot(0, 1)] = 2.0;
    J.values()[J.slot(1, 0)] = 3.0;
    J.values()[J.slot(1, 1)] = 1.0;
    J.values()[J.slot(2, 2)] = 4.0;
    J.values()[J.slot(1, 2)] = 1.0;
    J.values()[J.slot(2, 1)] = 1.0;
  };
  fill(0.0);
  ASSERT_EQ(J.factorize(), FactorStatus::Ok);
  EXPECT_EQ(J.block_fallbacks(), 1);
  // [0 2 0; 3 1 1; 0 1 4] x = (2, 5, 5): x = (1, 1, 1).
  Vector x(3);
  J.solve(Vector::Constant(3, 0.0) + Eigen::Vector3d(2.0, 5.0, 5.0), x);
  EXPECT_LT((x - Vector::Ones(3)).norm(), 1e-15);
  fill(1.0);  // the block pivots are fine again: no fallback
  ASSERT_EQ(J.factorize(), FactorStatus::Ok);
  EXPECT_EQ(J.block_fallbacks(), 1);
  J.solve(Eigen::Vector3d(3.0, 5.0, 5.0), x);
  EXPECT_LT((x - Vector::Ones(3)).norm(), 1e-14);
  // Singular: rows 0 and 1 equal after a00 = 6, a01 = 2 (3 1 | 6 2 is rank 1)
  J.set_zero();
  J.values()[J.slot(0, 0)] = 6.0;
  J.values()[J.slot(0, 1)] = 2.0;
  J.values()[J.slot(1, 0)] = 3.0;
  J.values()[J.slot(1, 1)] = 1.0;
  J.values()[J.slot(2, 2)] = 4.0;
  EXPECT_EQ(J.factorize(), FactorStatus::Singular);
}

// `simulation: newton: linear_solver:` forces a path; the steps agree.
TEST(BlockFactorization, YamlChoosesTheLinearSolver) {
  std::string text;
  {
    std::ifstream in(std::string(HAMILTON_MODELS_DIR) + "/S2_double_pendulum.yaml");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto with_solver = [&](const std::string& solver) {
    std::string t = text;
    t.replace(t.find("simulation:\n"), 12,
              "simulation:\n  newton: {linear_solver: " + solver + "}\n");
    return t;
  };
  const std::pair<const char*, Storage> cases[] = {
      {"dense", Storage::Dense}, {"klu", Storage::Sparse}, {"block", Storage::Block}};
  std::vector<Vector> end;
  for (const auto& [name, storage] : cases) {
    const Model m = load_yaml_model_from_string(with_solver(name), "S2.yaml");
    HamiltonOptions o;
    o.newton = m.simulation.newton;
    HamiltonScheme scheme(m.system, o);
    scheme.initialize(m.initial.state);
    EXPECT_EQ(scheme.storage(), storage) << name;
    for (int k = 0; k < 200; ++k) ASSERT_TRUE(scheme.advance(m.simulation.dt).ok()) << name;
    end.push_back(scheme.state().q);
  }
  EXPECT_LT((end[0] - end[1]).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((end[0] - end[2]).cwiseAbs().maxCoeff(), 1e-12);
  try {
    (void)load_yaml_model_from_string(with_solver("lu"), "S2.yaml");
    ADD_FAILURE() << "linear_solver: lu accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.newton.linear_solver"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hamilton
