// SIGINT and SIGTERM as a request to stop, for programs and commands that run until stopped
// (jointd, jointctl jog, jointctl canopen monitor): while an InterruptScope lives, either signal
// only sets a flag; the previous handlers come back when it goes out of scope.
#pragma once

#include <signal.h>

#include <atomic>

namespace jointd::cli {

class InterruptScope {
 public:
  InterruptScope();  // clears the flag, installs the handlers
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

  // Set by SIGINT / SIGTERM since the scope began.
  static bool requested() { return flag().load(); }
  static const std::atomic<bool>& flag();

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

}  // namespace jointd::cli
