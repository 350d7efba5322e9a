#include "hamilton/stage_corrections.hpp"

#include <cmath>

#include "hamilton/scheme.hpp"

namespace hamilton {

void StageCorrections::reset(int stages, Index size) {
  stages_.assign(std::size_t(stages), Stage{});
  for (Stage& s : stages_)
    for (Vector& e : s.error) e = Vector::Zero(size);
  guess_ = Vector::Zero(size);
  pending_ = -1;
}

void StageCorrections::correct(int stage, double t, double h, Vector& y) {
  pending_ = -1;
  if (stage < 0 || stage >= stages()) return;
  pending_ = stage;
  pending_t_ = t;
  pending_h_ = h;
  // Plain loops: at a particle's few unknowns Eigen's set-up costs more.
  double* yp = y.data();
  double* guess = guess_.data();
  const Index n = y.size();
  for (Index i = 0; i < n; ++i) guess[i] = yp[i];
  const Stage& s = stages_[std::size_t(stage)];
  if (s.count == 0 || !same_step_size(s.h, h)) return;
  const double* e0 = s.error[0].data();
  if (s.count == 1) {
    for (Index i = 0; i < n; ++i) yp[i] += e0[i];
    return;
  }
  // Linear in time through the last two composed steps' errors, within a
  // reach of two of their spacings (a composed step apart, once stepping).
  const double spacing = s.time[0] - s.time[1];
  const double reach = t - s.time[0];
  const double w =
      std::abs(spacing) > 0.0 && std::abs(reach) <= 2.0 * std::abs(spacing) ? reach / spacing : 0.0;
  const double* e1 = s.error[1].data();
  for (Index i = 0; i < n; ++i) yp[i] += (1.0 + w) * e0[i] - w * e1[i];
}

void StageCorrections::accept(const Vector& solution) {
  if (pending_ < 0) return;
  Stage& s = stages_[std::size_t(pending_)];
  if (!same_step_size(s.h, pending_h_))
    s.count = 0;  // a new size: the old errors belong to another step
  s.error[1].swap(s.error[0]);
  const double *x = solution.data(), *g = guess_.data();
  double* e = s.error[0].data();
  for (Index i = 0; i < solution.size(); ++i) e[i] = x[i] - g[i];
  s.time[1] = s.time[0];
  s.time[0] = pending_t_;
  s.h = pending_h_;
  if (s.count < 2) ++s.count;
  pending_ = -1;
}

}  // namespace hamilton
