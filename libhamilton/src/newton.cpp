#include "hamilton/newton.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "small_dense_lu.hpp"

namespace hamilton {

const char* to_string(NewtonStatus s) {
  switch (s) {
    case NewtonStatus::Converged: return "converged";
    case NewtonStatus::NotConverged: return "Newton did not converge within the iteration cap";
    case NewtonStatus::Diverged: return "Newton diverged (residual growing)";
    case NewtonStatus::Singular: return "singular Newton matrix";
    case NewtonStatus::NonFinite: return "non-finite value in the step equations";
    case NewtonStatus::Linear:
      return "Newton converging only linearly on fresh Jacobians (the matrix is not the "
             "residual's derivative)";
  }
  return "unknown";
}

NewtonSolver::NewtonSolver(int size) : R_(size), S_(size), dy_(size), floor_(size) {}

namespace {

// What Newton reads of a residual, in two passes over raw arrays (at a
// particle's few unknowns Eigen's run-time-sized reductions cost several
// times the arithmetic): the normalised residual and its row, and the
// largest |R_i| and S_i (the round-off test).
struct ResidualMeasures {
  double normalised;
  int worst_row;
  double largest_residual;
  double largest_scale;
};

// N > 0: n == N known at compile time (the loops unroll; with_unrolled_size).
template <int N>
ResidualMeasures measure_residual_kernel(Index n, const double* __restrict R,
                                         const double* __restrict S) {
  if constexpr (N > 0) n = N;
  double largest_r = 0.0, largest_s = n > 0 ? S[0] : 0.0;
  for (Index i = 0; i < n; ++i) {
    largest_r = std::max(largest_r, std::abs(R[i]));
    largest_s = std::max(largest_s, S[i]);
  }
  // A row whose terms are all tiny compared with the largest row is judged
  // against a floor: its cancellation cannot beat the round-off of the others.
  const double floor = 1e-8 * largest_s + std::numeric_limits<double>::min();
  double worst = 0.0;
  int row = -1;
  for (Index i = 0; i < n; ++i) {
    if (!std::isfinite(R[i]))
      return {std::numeric_limits<double>::infinity(), static_cast<int>(i), largest_r, largest_s};
    const double r = std::abs(R[i]) / (S[i] + floor);
    if (r > worst || row < 0) {
      worst = r;
      row = static_cast<int>(i);
    }
  }
  return {worst, row, largest_r, largest_s};
}

ResidualMeasures measure_residual(const Vector& R, const Vector& S) {
  return with_unrolled_size(static_cast<int>(R.size()), [&](auto N) {
    return measure_residual_kernel<N>(R.size(), R.data(), S.data());
  });
}

// y -= dy; false if dy holds an inf or a NaN.
bool subtract_increment(Vector& yv, const Vector& dyv) {
  double* y = yv.data();
  const double* dy = dyv.data();
  bool finite = true;
  for (Index i = 0; i < yv.size(); ++i) {
    finite &= std::isfinite(dy[i]);
    y[i] -= dy[i];
  }
  return finite;
}

bool all_finite(const Vector& v) {
  bool finite = true;
  for (Index i = 0; i < v.size(); ++i) finite &= std::isfinite(v[i]);
  return finite;
}

}  // namespace

double NewtonSolver::normalised_residual(const Vector& R, const Vector& S, int* worst_row) {
  const ResidualMeasures m = measure_residual(R, S);
  if (worst_row) *worst_row = m.worst_row;
  return m.normalised;
}

namespace {

using Clock = std::chrono::steady_clock;

// Adds the time since `start` to `total` when timing is on.
struct ScopedTimer {
  ScopedTimer(bool on, double& total) : on_(on), total_(total) {
    if (on_) start_ = Clock::now();
  }
  ~ScopedTimer() {
    if (on_) total_ += std::chrono::duration<double>(Clock::now() - start_).count();
  }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;
  bool on_;
  double& total_;
  Clock::time_point start_{};
};

}  // namespace

void NewtonSolver::evaluate(NewtonProblem& problem, JacobianMatrix* J, const Vector& y,
                            bool timed) {
  if (!J) {
    ++profile_.residual_evaluations;
    problem.evaluate(y, R_, S_, nullptr);
    return;
  }
  ScopedTimer t(timed, profile_.assembly_seconds);
  ++profile_.jacobian_evaluations;
  J->set_zero();
  problem.evaluate(y, R_, S_, J);
}

FactorStatus NewtonSolver::factorize_and_solve(JacobianMatrix& J, bool timed) {
  ScopedTimer t(timed, profile_.factorization_seconds);
  ++profile_.factorizations;
  ++profile_.solves;
  return J.factorize_and_solve(R_, dy_);
}

void NewtonSolver::linear_solve(JacobianMatrix& J, bool timed) {
  ScopedTimer t(timed, profile_.solve_seconds);
  ++profile_.solves;
  J.solve(R_, dy_);
}

NewtonResult NewtonSolver::solve(NewtonProblem& problem, JacobianMatrix& J, Vector& y,
                                 const NewtonOptions& options) {
  if (R_.size() != y.size()) {  // sized once per problem size, not per step
    R_.resize(y.size());
    S_.resize(y.size());
    dy_.resize(y.size());
    floor_.resize(y.size());
  }
  const bool timed = options.profile;
  // A residual at round-off cannot improve: the increment then is noise.
  // Round-off of each row's own terms, or of the largest row's (a row whose
  // terms are all far below it, as a robot at rest without gravity has,
  // cannot cancel below that).
  const double eps64 = 64 * std::numeric_limits<double>::epsilon();
  const auto at_roundoff = [&](const ResidualMeasures& m) {
    return m.normalised <= eps64 || m.largest_residual <= eps64 * m.largest_scale;
  };
  NewtonResult result;
  // NewtonOptions::polish_to_floor: from the step just taken (from a
  // residual `res`, after one that contracted it by `contraction`), chord
  // steps while the residual it is predicted to leave is above the floor
  // and the steps still shrink it. The result's residual is the last one
  // it measured.
  const double floor = options.floor_fraction * std::numeric_limits<double>::epsilon();
  const auto polish_to_floor = [&](double res, double contraction) {
    while (res * contraction > floor && result.iterations < options.max_iterations) {
      evaluate(problem, nullptr, y, timed);
      const ResidualMeasures m = measure_residual(R_, S_);
      const double next = m.normalised;
      result.residual = next;
      result.worst_row = m.worst_row;
      if (!(next < kFloorShrink * res)) return;  // at its round-off: a step would move y by noise
      contraction = next / res;
      res = next;
      linear_solve(J, timed);
      subtract_increment(y, dy_);  // y's finiteness is checked after the polish
      ++result.iterations;
    }
  };
  double best = std::numeric_limits<double>::infinity();
  double previous = best;
  // Simplified Newton: after the first factorization each iterate is judged
  // on its residual alone (no Jacobian) and takes a chord step on the kept
  // factorization while that still shrinks the residual by reuse_rate; the
  // Jacobian is refreshed at the iterate where it does not. Near the
  // solution a chord step converges about as fast as a Newton step (the
  // matrix changed by the small increments since), at a residual's cost.
  // With reuse_jacobian the factorization also carries over from the last
  // solve, held to carried_rate until its first refresh.
  bool have_matrix = options.reuse_jacobian && J.factorized();
  bool carried = have_matrix;
  bool stepped_fresh = false;  // the last step was on a matrix computed at its start
  int slow_steps = 0;          // steps in a row on fresh matrices slower than linear_rate
  const double carried_rate = options.carried_rate > 0 ? options.carried_rate : options.reuse_rate;
  for (int it = 0; it < options.max_iterations; ++it) {
    bool fresh = !have_matrix;
    evaluate(problem, fresh ? &J : nullptr, y, timed);
    ResidualMeasures m = measure_residual(R_, S_);
    bool roundoff = at_roundoff(m);
    const double rate = carried ? carried_rate : options.reuse_rate;
    if (!fresh && !roundoff && !(m.normalised <= rate * previous)) {
      fresh = true;  // converging too slowly (or not at all) on the old matrix
      evaluate(problem, &J, y, timed);
      m = measure_residual(R_, S_);
      roundoff = at_roundoff(m);
    }
    const double res = m.normalised;
    result.worst_row = m.worst_row;
    result.residual = res;
    if (!std::isfinite(res)) {
      result.status = NewtonStatus::NonFinite;
      return result;
    }
    if (res > options.divergence_factor * best && it >= 2) {
      result.status = NewtonStatus::Diverged;
      return result;
    }
    best = std::min(best, res);
    const double contraction = it > 0 ? res / previous : 0.0;  // of the last step
    if (options.linear_rate > 0 && stepped_fresh && !roundoff) {
      slow_steps = contraction > options.linear_rate ? slow_steps + 1 : 0;
      if (slow_steps >= kLinearSteps) {
        result.status = NewtonStatus::Linear;
        return result;
      }
    }
    stepped_fresh = fresh;
    previous = res;
    if (fresh) {
      ++result.jacobian_evaluations;
      carried = false;
      const FactorStatus fs = factorize_and_solve(J, timed);
      if (fs != FactorStatus::Ok) {
        result.status =
            fs == FactorStatus::Singular ? NewtonStatus::Singular : NewtonStatus::NonFinite;
        return result;
      }
      have_matrix = true;
    } else {
      linear_solve(J, timed);
    }
    const bool finite_step = subtract_increment(y, dy_);
    ++result.iterations;
    if (!finite_step) {
      result.status = NewtonStatus::NonFinite;
      return result;
    }
    // The first step on a carried factorization (made at another state)
    // shrinks the predictor's error, not the residual near the solution at
    // the matrix's rate: the bowl's reduced order-4 sub-steps measured 2e-5
    // to 5e-5 for it against 1e-2 to 2e-2 for the next, whose leftover, one
    // to ten eps of systematic sign, did 3e-15 to 2e-14 J of work a step
    // (docs/accuracy-cost.md). The step from there is not yet the polish.
    // (With one unknown a chord step's contraction is the matrix's rate,
    // |1 - J / J_carried|, from any start.)
    const bool rate_unknown = carried && it == 1 && y.size() > 1;
    const double known_contraction = it > 0 && !rate_unknown ? contraction : 1.0;
    // Every row at its own round-off: this step was the polish (a larger
    // residual at the largest row's round-off still gets the polish below).
    if (res <= eps64 && !rate_unknown) {
      if (options.polish_to_floor && all_finite(y)) polish_to_floor(res, known_contraction);
      result.status = all_finite(y) ? NewtonStatus::Converged : NewtonStatus::NonFinite;
      return result;
    }
    // The polish shrinks the residual about as the last step did: where that
    // would leave it above round-off, one more step first (a residual left
    // above round-off has a systematic sign that accumulates in the energy).
    const bool polish_reaches_roundoff = roundoff || res * contraction <= eps64;
    // The increment is measured only where it decides (most iterations far
    // from the solution fail the residual tests first).
    const auto increment_small = [&] {
      problem.increment_floor(y, floor_);
      double inc = 0.0;
      const double *yp = y.data(), *dyp = dy_.data(), *fp = floor_.data();
      for (Index i = 0; i < y.size(); ++i)
        inc = std::max(inc, std::abs(dyp[i]) / (std::abs(yp[i]) + fp[i]));
      return inc <= options.increment_tolerance;
    };
    if ((res <= options.residual_tolerance || roundoff) && polish_reaches_roundoff &&
        (roundoff || increment_small())) {
      if (options.polish_to_floor) {
        if (options.polish) polish_to_floor(res, known_contraction);
        result.status = all_finite(y) ? NewtonStatus::Converged : NewtonStatus::NonFinite;
        return result;
      }
      // The step just taken, shrinking the residual as the last did, already
      // left it at one eps (64 times below where a polish may start): the
      // polish would move y by round-off.
      const bool settled = options.skip_settled_polish && res * known_contraction <= eps64 / 64;
      // The polish is a linear solve too: it stays within max_iterations.
      if (options.polish && !settled && result.iterations < options.max_iterations) {
        // Same factorization (a chord step): cheap, and takes the residual to round-off.
        evaluate(problem, nullptr, y, timed);
        linear_solve(J, timed);
        subtract_increment(y, dy_);  // y's finiteness is checked below
        ++result.iterations;
      }
      result.status = all_finite(y) ? NewtonStatus::Converged : NewtonStatus::NonFinite;
      return result;
    }
  }
  result.status = NewtonStatus::NotConverged;
  return result;
}

}  // namespace hamilton
