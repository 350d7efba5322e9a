#pragma once
// SIGINT, SIGTERM and SIGHUP during `run`: the first sets the flag that
// simulate() polls before every step (RunOptions::cancel), so the run ends
// at a step boundary with whole rows and its summary written; a second one
// ends the process at once (default action). The exit code is then
// 128 + the signal, as a shell reports a process the signal killed.

#include <atomic>
#include <string>

namespace msim {

class InterruptHandler {
 public:
  /// Installs the handlers; the destructor restores the previous ones.
  InterruptHandler();
  ~InterruptHandler();
  InterruptHandler(const InterruptHandler&) = delete;
  InterruptHandler& operator=(const InterruptHandler&) = delete;

  /// The flag for RunOptions::cancel; set by a signal, or by stop().
  std::atomic<bool>& flag();
  /// Asks the run to stop without a signal (e.g. a failed write).
  void stop();
  /// The signal that set the flag, 0 when none did.
  int signal() const;
  /// "SIGINT", "SIGTERM", "SIGHUP", or "signal N".
  static std::string name(int signal);
};

}  // namespace msim
