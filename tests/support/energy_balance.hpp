#pragma once
// An observer that checks the energy balance of a run step by step: the
// change of the system's energy against the discrete work of its forces,
// dq . Q(qm, vm, tm), and the largest joint-row and director-row violations
// at step ends.

#include <algorithm>
#include <functional>

#include "hamilton/simulator.hpp"
#include "hamilton/system.hpp"

namespace hamilton::testing {

// The discrete work of the system's forces over the step from a to b,
// dq . Q(qm, vm, tm) at the midpoint, with vm = dq / h.
inline double discrete_work(const System& sys, const State& a, const State& b) {
  const double h = b.t - a.t;
  const Vector dq = b.q - a.q;
  const Vector qm = a.q + 0.5 * dq, vm = dq / h;
  double work = 0.0;
  for (const auto& f : sys.forces()) {
    const Index k = f->local_size();
    Vector lq(k), lv(k), ldq(k), Q(k);
    gather(*f, qm, lq);
    gather(*f, vm, lv);
    gather(*f, dq, ldq);
    f->evaluate(lq, lv, a.t + 0.5 * h, Q);
    work += ldq.dot(Q);
  }
  return work;
}

// Per step: energy change against the discrete work of the forces,
// dq . Q(qm, vm, tm), and the largest joint-row violation.
class Balance final : public Observer {
 public:
  void on_start(const System& s, const State& s0) override {
    sys = &s;
    last = s0;
  }
  void on_step(const State& s, const Sample&, const MetricsAccumulator& m) override {
    const double work = discrete_work(*sys, last, s);
    const double dE = sys->energy(s.q, s.v) - sys->energy(last.q, last.v);
    worst_balance = std::max(worst_balance, std::abs(dE - work));
    max_increase = std::max(max_increase, dE);
    total_work += work;
    const Vector& g = m.last_constraints();
    for (std::size_t c = 0; c < sys->constraints().size(); ++c) {
      const auto& con = *sys->constraints()[c];
      const double worst = g.segment(sys->row_offset(c), con.rows()).cwiseAbs().maxCoeff();
      (con.type() == "directors" ? director_max : joint_max) =
          std::max(con.type() == "directors" ? director_max : joint_max, worst);
    }
    if (each) each(s);
    last = s;
  }
  const System* sys = nullptr;
  State last;
  double worst_balance = 0.0, max_increase = -1e300, total_work = 0.0;
  double joint_max = 0.0, director_max = 0.0;
  std::function<void(const State&)> each;
};

}  // namespace hamilton::testing
