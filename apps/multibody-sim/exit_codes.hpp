#pragma once
// multibody-sim exit codes (documented in docs/cli.md).

#include <functional>

namespace msim {

enum ExitCode : int {
  kSuccess = 0,
  kInternalError = 1,     // a bug: please report
  kBadInput = 2,          // unreadable or invalid model file, bad option, inapplicable scheme
  kSimulationFailed = 3,  // a step failed or the energy diverged; the summary says where
  kOutputError = 4,       // an output file could not be written
};

// Runs `body`, turning exceptions into one-line messages on stderr and exit codes.
int guarded(const char* command, const std::function<int()>& body);

}  // namespace msim
