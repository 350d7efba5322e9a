#include "hamilton/energy_account.hpp"

#include <algorithm>

#include "hamilton/system.hpp"

namespace hamilton {

StepWorkMeter::StepWorkMeter(const System& system) {
  int largest = 0;
  for (const auto& f : system.forces()) {
    forces_.push_back(f.get());
    largest = std::max(largest, f->local_size());
  }
  auto add = [&](const Constraint& c, int row, bool unilateral) {
    if (c.work_kind() == WorkKind::None) return;
    constraints_.push_back({&c, row, unilateral});
    largest = std::max({largest, c.local_size(), c.rows()});
  };
  for (std::size_t c = 0; c < system.constraints().size(); ++c)
    add(*system.constraints()[c], system.row_offset(c), false);
  for (std::size_t c = 0; c < system.unilateral_constraints().size(); ++c)
    add(*system.unilateral_constraints()[c], system.unilateral_row_offset(c), true);
  if (!forces_.empty()) {
    qm_.resize(system.coordinate_count());
    vm_.resize(system.coordinate_count());
  }
  for (Vector* v : {&a_, &b_, &c_}) v->resize(largest);
  d_.resize(2 * largest);
}

void StepWorkMeter::add_step(const Vector& q1, const VectorView& dq, double t1, double h,
                             const Vector& lambda, const Vector& unilateral_lambda,
                             EnergyAccount& account) {
  if (!forces_.empty()) {
    // The state every force is evaluated at in the step equations.
    qm_ = q1 + 0.5 * dq;
    vm_ = dq / h;
    const double tm = t1 + 0.5 * h;
    for (const Force* f : forces_) {
      const int k = f->local_size();
      auto ldq = a_.head(k), lqm = b_.head(k), lvm = c_.head(k);
      gather(*f, dq, ldq);
      gather(*f, qm_, lqm);
      gather(*f, vm_, lvm);
      book(f->work_kind(), f->step_work(ldq, lqm, lvm, tm, d_.head(k)), account);
    }
  }
  for (const WorkingConstraint& w : constraints_) {
    const Vector& lm = w.unilateral ? unilateral_lambda : lambda;
    if (lm.size() < w.row + w.c->rows()) continue;  // a scheme without these multipliers
    const int k = w.c->local_size();
    auto l1 = a_.head(k), ldq = b_.head(k), l2 = c_.head(k);
    gather(*w.c, q1, l1);
    gather(*w.c, dq, ldq);
    l2 = l1 + ldq;
    book(w.c->work_kind(),
         w.c->step_work(l1, l2, t1, h, lm.segment(w.row, w.c->rows()), d_.head(2 * w.c->rows())),
         account);
  }
}

}  // namespace hamilton
