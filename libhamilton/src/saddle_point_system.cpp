#include "saddle_point_system.hpp"

#include <algorithm>
#include <cmath>

#include "structural_pattern.hpp"
#include "unknown_blocks.hpp"

namespace hamilton {

SaddlePointSystem::SaddlePointSystem(const System& system, const std::vector<bool>& active_rows,
                                     const std::vector<const Constraint*>& extra, int dense_limit)
    : system_(system), n_(system.coordinate_count()), m_(system.constraint_count()) {
  // The system's constraints, then the extra ones, each with its first row.
  std::vector<std::pair<const Constraint*, int>> all;
  for (std::size_t c = 0; c < system.constraints().size(); ++c)
    all.emplace_back(system.constraints()[c].get(), system.row_offset(c));
  for (const Constraint* c : extra) {
    all.emplace_back(c, m_);
    m_ += c->rows();
  }
  y_row_.assign(static_cast<std::size_t>(m_), -1);
  int next = n_;
  for (int r = 0; r < m_; ++r)
    if (r >= system.constraint_count() || active_rows.empty() ||
        active_rows[static_cast<std::size_t>(r)])
      y_row_[static_cast<std::size_t>(r)] = next++;
  const int size = next;
  auto y_rows = [&](int first, int count) {
    std::vector<int> out(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i)
      out[static_cast<std::size_t>(i)] = y_row_[static_cast<std::size_t>(first + i)];
    return out;
  };

  // Only the blocks' structural non-zeros (structural_pattern.hpp).
  std::vector<BlockMask> mass_masks, G_masks;
  for (const auto& b : system.bodies()) mass_masks.push_back(nonzero_mask(b->mass_matrix()));
  for (const auto& [c, first] : all) G_masks.push_back(constraint_pattern(*c).G);
  std::vector<std::pair<int, int>> pattern;
  for (std::size_t i = 0; i < system.bodies().size(); ++i) {
    const Body& b = *system.bodies()[i];
    const auto cols = index_range(b.offset(), b.coordinate_count());
    add_block_pattern(pattern, cols, cols, mass_masks[i]);
  }
  for (std::size_t c = 0; c < all.size(); ++c) {
    const Constraint& con = *all[c].first;
    const auto rows = y_rows(all[c].second, con.rows());
    add_block_pattern(pattern, rows, con.dofs(), G_masks[c]);
    add_block_pattern(pattern, con.dofs(), rows,
                      transposed_mask(G_masks[c], con.rows(), con.local_size()));
    // A unilateral row's (y_r, y_r) entry (1 while released: y_r = 0) is the
    // diagonal JacobianMatrix always stores, not a structural non-zero (zero
    // while held: the block order must not take it for a pivot).
  }
  // Chosen as the step's matrix is (choose_storage), except that extra rows
  // (which belong to no block) keep a large system on KLU.
  Storage storage = choose_storage(LinearSolver::Auto, size, dense_limit);
  if (storage == Storage::Block && !extra.empty()) storage = Storage::Sparse;
  J_ = std::make_unique<JacobianMatrix>(
      size, pattern, storage,
      storage == Storage::Block ? unknown_blocks(system, y_row_, size) : std::vector<int>{});

  for (std::size_t i = 0; i < system.bodies().size(); ++i) {
    const Body& b = *system.bodies()[i];
    const auto cols = index_range(b.offset(), b.coordinate_count());
    body_slots_.push_back(make_block_slots(*J_, cols, cols, mass_masks[i]));
  }
  for (std::size_t c = 0; c < all.size(); ++c) {
    const Constraint& con = *all[c].first;
    const int first = all[c].second;
    const auto rows = y_rows(first, con.rows());
    constraints_.push_back(
        {&con, first, Vector(con.local_size()), Matrix(con.rows(), con.local_size()),
         make_block_slots(*J_, rows, con.dofs(), G_masks[c]),
         make_block_slots(*J_, con.dofs(), rows,
                          transposed_mask(G_masks[c], con.rows(), con.local_size()))});
  }
  held_.assign(static_cast<std::size_t>(m_), 1);
  diagonal_slot_.assign(static_cast<std::size_t>(m_), -1);
  for (int r = system.constraint_count(); r < m_; ++r) {
    const int yr = y_row_[static_cast<std::size_t>(r)];
    diagonal_slot_[static_cast<std::size_t>(r)] = J_->slot(yr, yr);
  }
  for (auto& cb : constraints_)
    if (cb.first_row >= system.constraint_count()) cb.G_held.resize(cb.G.rows(), cb.G.cols());
  rhs_.resize(size);
  solution_.resize(size);
}

SaddlePointSystem::~SaddlePointSystem() = default;

void SaddlePointSystem::set_configuration(const VectorView& q, double t) {
  for (auto& cb : constraints_) {
    gather(*cb.c, q, cb.q);
    cb.c->jacobian(cb.q, t, cb.G);
  }
}

FactorStatus SaddlePointSystem::factorize() {
  J_->set_zero();
  double* values = J_->values();
  for (std::size_t b = 0; b < body_slots_.size(); ++b)
    body_slots_[b].add(values, system_.bodies()[b]->mass_matrix(), 1.0);
  for (auto& cb : constraints_) {
    const Matrix* G = &cb.G;
    if (cb.G_held.size() != 0) {
      cb.G_held = cb.G;
      for (int i = 0; i < cb.c->rows(); ++i) {
        const auto r = static_cast<std::size_t>(cb.first_row + i);
        if (held_[r]) continue;
        cb.G_held.row(i).setZero();
        values[diagonal_slot_[r]] += 1.0;
      }
      G = &cb.G_held;
    }
    cb.G_slots.add(values, *G, 1.0);
    cb.GT_slots.add_transposed(values, *G, 1.0);
  }
  return J_->factorize();
}

void SaddlePointSystem::solve(const VectorView& f, const VectorView& b, VectorOut x, VectorOut y) {
  rhs_.head(n_) = f;
  for (int r = 0; r < m_; ++r)
    if (const int yr = y_row_[static_cast<std::size_t>(r)]; yr >= 0) rhs_[yr] = b[r];
  J_->solve(rhs_, solution_);
  x = solution_.head(n_);
  for (int r = 0; r < m_; ++r) {
    const int yr = y_row_[static_cast<std::size_t>(r)];
    y[r] = yr >= 0 ? solution_[yr] : 0.0;
  }
}

void SaddlePointSystem::jacobian_times(const VectorView& v, VectorOut out) const {
  for (const auto& cb : constraints_) {
    const auto& dofs = cb.c->dofs();
    for (int i = 0; i < cb.c->rows(); ++i) {
      double s = 0.0;
      for (std::size_t k = 0; k < dofs.size(); ++k)
        s += cb.G(i, static_cast<Index>(k)) * v[dofs[k]];
      out[cb.first_row + i] = s;
    }
  }
}

void SaddlePointSystem::jacobian_columns(const std::vector<int>& cols, MatrixOut out) const {
  out.setZero();
  std::vector<int> column_of(static_cast<std::size_t>(n_), -1);
  for (std::size_t j = 0; j < cols.size(); ++j)
    column_of[static_cast<std::size_t>(cols[j])] = static_cast<int>(j);
  for (const auto& cb : constraints_) {
    const auto& dofs = cb.c->dofs();
    for (std::size_t k = 0; k < dofs.size(); ++k)
      if (const int j = column_of[static_cast<std::size_t>(dofs[k])]; j >= 0)
        out.col(j).segment(cb.first_row, cb.c->rows()) += cb.G.col(static_cast<Index>(k));
  }
}

double SaddlePointSystem::term_scale(const VectorView& q) const {
  double scale = 0.0;
  for (const auto& cb : constraints_) {
    const auto& dofs = cb.c->dofs();
    for (int i = 0; i < cb.c->rows(); ++i) {
      double s = 0.0;
      for (std::size_t k = 0; k < dofs.size(); ++k)
        s += std::abs(cb.G(i, static_cast<Index>(k)) * q[dofs[k]]);
      scale = std::max(scale, s);
    }
  }
  return scale;
}

}  // namespace hamilton
