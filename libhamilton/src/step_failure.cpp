#include "hamilton/step_failure.hpp"

#include <sstream>

namespace hamilton {

std::string describe_failure(const StepReport& r, double t, long step) {
  std::ostringstream s;
  s << r.reason << " at t = " << t << " s (step " << step << ")";
  if (!r.worst.component.empty())
    s << "; largest residual in '" << r.worst.component << "' (" << r.worst.equation
      << "), normalised " << r.worst_residual;
  return s.str();
}

StepReport check_finite(const StepReport& report, const State& after) {
  if (!report.ok() || (after.q.allFinite() && after.v.allFinite())) return report;
  StepReport bad = report;
  bad.status = StepStatus::NonFinite;
  bad.reason = "non-finite state after the step";
  return bad;
}

std::string describe_energy_divergence(double energy_change, double limit, double t, long step) {
  std::ostringstream s;
  s << "energy diverged: |dE| = " << energy_change << " exceeds the limit " << limit
    << " at t = " << t << " s (step " << step << ")";
  return s.str();
}

std::string describe_interruption(double t, long step, const std::string& cause) {
  std::ostringstream s;
  s << "interrupted" << (cause.empty() ? "" : " by ") << cause << " at t = " << t
    << " s, before step " << step << " (" << step - 1 << " steps done)";
  return s.str();
}

}  // namespace hamilton
