#include "hamilton/scheme.hpp"

namespace hamilton {

const char* to_string(StepStatus s) {
  switch (s) {
    case StepStatus::Ok: return "ok";
    case StepStatus::NotConverged: return "not converged";
    case StepStatus::Diverged: return "diverged";
    case StepStatus::Singular: return "singular matrix";
    case StepStatus::NonFinite: return "non-finite values";
    case StepStatus::SolverError: return "integrator error";
    case StepStatus::Interrupted: return "interrupted";
    case StepStatus::ContactReached: return "contact or joint limit reached";
  }
  return "unknown";
}

}  // namespace hamilton
