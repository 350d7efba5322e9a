#include "sundials_support.hpp"

#include <cstdlib>
#include <stdexcept>

#include "hamilton/logging.hpp"

namespace hamilton {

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

}  // namespace hamilton
