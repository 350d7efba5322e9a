#pragma once
// What the two SUNDIALS baselines share (internal to libhamilton/schemes):
// number formatting, flag checks, counters, the messages a failed call
// leaves behind for the StepReport, and the check that the constraint rows
// kept leave [M G^T; G 0] regular.

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "hamilton/state.hpp"
#include "hamilton/system.hpp"

namespace hamilton {

// "%g" without the leading zero of the exponent: 1e-8, not 1e-08.
inline std::string format_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  std::string s = buffer;
  for (const char* zero_exponent : {"e-0", "e+0"}) {
    const auto at = s.find(zero_exponent);
    if (at != std::string::npos) s.erase(at + 2, 1);
  }
  return s;
}

// Throws std::runtime_error "SOLVER: CALL failed (flag F)" for a negative flag.
void check_sundials_flag(const char* solver, int flag, const char* call);

// A solver counter (CVodeGetNumSteps, IDAGetNumNonlinSolvIters, ...); 0
// before the solver's memory exists.
long sundials_counter(void* memory, int (*get)(void*, long*));

// The solver's own error message and what a callback of ours threw (a
// callback turns an exception into a failure flag), kept for the reason of
// a failed call; the solver's warnings go to the library log.
class SundialsMessages {
 public:
  // warning_code: the solver's warning flag (CV_WARNING, IDA_WARNING).
  explicit SundialsMessages(int warning_code) : warning_code_(warning_code) {}
  void clear();
  // `callback` threw e: "CALLBACK threw: WHAT".
  void callback_threw(const char* callback, const std::exception& e);
  // The error handler (CVodeSetErrHandlerFn, IDASetErrHandlerFn); its user
  // data is this object.
  static void handler(int code, const char* module, const char* function, char* message,
                      void* user_data);
  // "SOLVER FLAG_NAME at t = T s", then the messages. flag_name is
  // malloc'ed by SUNDIALS (CVodeGetReturnFlagName) and freed here.
  std::string failure(const char* solver, char* flag_name, double t) const;

 private:
  int warning_code_;
  std::string solver_message_;
  std::string callback_error_;
};

// Both baselines' Newton matrices hold [M G^T; G 0] (a dependent row `r`
// replaced by lambda_r = 0). Throws ModelError "WHO: the matrix ... is
// singular at t = T s (rank R of N, D dependent rows left out); ..." when it
// is singular at s, i.e. M is not positive definite on the rows' null space.
void require_regular_saddle_point(const std::string& who, const System& system, const State& s,
                                  const std::vector<int>& dropped);

// Runs a callback of ours for SUNDIALS: its flag, or -1 (a failure SUNDIALS
// reports) with what it threw kept in `messages` under `name`.
template <class Callback>
int guarded_callback(SundialsMessages& messages, const char* name, Callback&& callback) {
  try {
    return callback();
  } catch (const std::exception& e) {
    messages.callback_threw(name, e);
    return -1;
  }
}

}  // namespace hamilton
