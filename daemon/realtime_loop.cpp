#include "daemon/realtime_loop.hpp"

#include <cstring>

namespace jointd::daemon {

namespace {

// Writes every page of a stack frame this big, so the loop's deepest calls later find their
// stack pages present (and, after mlockall(MCL_FUTURE), locked). Not inlined: the frame must
// be real.
[[gnu::noinline]] void prefault_stack() {
  volatile unsigned char frame[kStackPrefaultBytes];
  for (std::size_t i = 0; i < sizeof frame; i += 4096) frame[i] = 0;
  frame[sizeof frame - 1] = 0;
}

}  // namespace

RealtimeSetup prepare_loop_thread(const RealtimeOptions& options, Pacer& pacer) {
  const RealtimeSetup setup = make_thread_realtime(options);
  prefault_stack();
  pacer.prefault();
  pacer.restart();
  return setup;
}

std::string describe(const RealtimeOptions& asked, const RealtimeSetup& got) {
  std::string s = "real-time thread: ";
  if (asked.priority == 0)
    s += "normal scheduling (--rt-priority 0: SCHED_OTHER, no real-time priority)";
  else if (got.fifo)
    s += "SCHED_FIFO " + std::to_string(asked.priority);
  else
    s += "normal scheduling (SCHED_FIFO refused)";
  if (got.locked) s += ", memory locked";
  if (got.pinned) s += ", pinned to CPU " + std::to_string(asked.cpu);
  if (!got.notes.empty()) s += "; running without: " + got.notes;
  return s;
}

}  // namespace jointd::daemon
