#include "sundials_support.hpp"

#include <Eigen/LU>
#include <cstdlib>
#include <stdexcept>

#include "hamilton/errors.hpp"
#include "hamilton/logging.hpp"
#include "src/saddle_point_system.hpp"

namespace hamilton {

namespace {
// Up to this many unknowns the regularity check is a dense rank.
constexpr int kDenseRankLimit = 300;
}  // namespace

void check_sundials_flag(const char* solver, int flag, const char* call) {
  if (flag < 0)
    throw std::runtime_error(std::string(solver) + ": " + call + " failed (flag " +
                             std::to_string(flag) + ")");
}

long sundials_counter(void* memory, int (*get)(void*, long*)) {
  long value = 0;
  if (memory) get(memory, &value);
  return value;
}

void SundialsMessages::clear() {
  solver_message_.clear();
  callback_error_.clear();
}

void SundialsMessages::callback_threw(const char* callback, const std::exception& e) {
  callback_error_ = std::string(callback) + " threw: " + e.what();
}

void SundialsMessages::handler(int code, const char* module, const char* function, char* message,
                               void* user_data) {
  auto* self = static_cast<SundialsMessages*>(user_data);
  if (code == self->warning_code_)
    logger()->warn("{} {}: {}", module, function, message);
  else
    self->solver_message_ = std::string(function) + ": " + message;
}

std::string SundialsMessages::failure(const char* solver, char* flag_name, double t) const {
  std::string reason = std::string(solver) + " " + (flag_name ? flag_name : "?") +
                       " at t = " + format_number(t) + " s";
  std::free(flag_name);
  if (!solver_message_.empty()) reason += ": " + solver_message_;
  if (!callback_error_.empty()) reason += "; " + callback_error_;
  return reason;
}

void require_regular_saddle_point(const std::string& who, const System& system, const State& s,
                                  const std::vector<int>& dropped) {
  const int n = system.coordinate_count();
  const int m = system.constraint_count();
  const std::string reason =
      who + ": the matrix [M G^T; G 0] is singular at t = " + format_number(s.t) + " s (";
  const std::string advice = std::to_string(dropped.size()) +
                             " dependent rows left out): M must be positive definite on the "
                             "null space of the constraint rows";
  // Small systems: a dense rank, which the message can name. Large ones:
  // the sparse factorization of the set-up (O(n) on a chain; a dense LU of
  // the 200-rod chain's 4,600 unknowns took minutes).
  if (n + m > kDenseRankLimit) {
    std::vector<bool> active(std::size_t(m), true);
    for (const int r : dropped) active[std::size_t(r)] = false;
    SaddlePointSystem kkt(system, active);
    kkt.set_configuration(s.q, s.t);
    if (kkt.factorize() == FactorStatus::Ok) return;
    throw ModelError(reason + advice);
  }
  Matrix G(m, n);
  system.constraint_jacobian(s.q, s.t, G);
  Matrix K = Matrix::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = system.mass_matrix();
  K.topRightCorner(n, m) = G.transpose();
  K.bottomLeftCorner(m, n) = G;
  for (const int r : dropped) {
    K.row(n + r).setZero();
    K.col(n + r).setZero();
    K(n + r, n + r) = 1.0;
  }
  const Eigen::FullPivLU<Matrix> lu(K);
  if (lu.rank() == n + m) return;
  throw ModelError(reason + "rank " + std::to_string(lu.rank()) + " of " + std::to_string(n + m) +
                   ", " + advice);
}

}  // namespace hamilton
