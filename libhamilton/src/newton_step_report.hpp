#pragma once
// What a step reports of its Newton solve (internal header): the iterations,
// and on failure the step status, reason and worst residual. The caller adds
// which body or joint the worst row belongs to, which only it knows.

#include "hamilton/newton.hpp"
#include "hamilton/scheme.hpp"

namespace hamilton {

inline StepReport newton_step_report(const NewtonResult& nr) {
  StepReport report;
  report.newton_iterations = nr.iterations;
  if (nr.status == NewtonStatus::Converged) return report;
  switch (nr.status) {
    case NewtonStatus::NotConverged:
    case NewtonStatus::Linear: report.status = StepStatus::NotConverged; break;
    case NewtonStatus::Diverged: report.status = StepStatus::Diverged; break;
    case NewtonStatus::Singular: report.status = StepStatus::Singular; break;
    default: report.status = StepStatus::NonFinite; break;
  }
  report.reason = to_string(nr.status);
  report.worst_residual = nr.residual;
  return report;
}

}  // namespace hamilton
