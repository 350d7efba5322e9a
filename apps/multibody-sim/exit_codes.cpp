#include "exit_codes.hpp"

#include <cstdio>
#include <exception>

#include "hamilton/errors.hpp"

namespace msim {

int guarded(const char* command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const hamilton::ModelError& e) {
    std::fprintf(stderr, "multibody-sim %s: error: %s\n", command, e.what());
    return kBadInput;
  } catch (const hamilton::OutputError& e) {
    std::fprintf(stderr, "multibody-sim %s: error: %s\n", command, e.what());
    return kOutputError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "multibody-sim %s: internal error: %s\n", command, e.what());
    return kInternalError;
  }
}

}  // namespace msim
