#pragma once
// Runs a shell command line the way a user types it and collects what it
// prints: the command-line tests check exit codes and messages this way.

#include <string>

namespace hamilton::testing {

struct CommandResult {
  int code;         // the exit status; -1 when the process did not exit (a signal)
  std::string out;  // stdout and stderr together, in the order written
};

// `command` runs under /bin/sh with stderr joined to stdout.
CommandResult run_command(const std::string& command);

}  // namespace hamilton::testing
