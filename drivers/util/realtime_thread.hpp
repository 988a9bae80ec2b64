// Making the calling thread real-time, best effort: SCHED_FIFO at a priority, memory locked,
// pinned to a CPU — each may be refused (an unprivileged run, a container), and the caller is
// told what and why, so it can run on and say so. Used by jointd's loop and jointsim's rig.
#pragma once

#include <cstdint>
#include <string>

namespace jointd::util {

struct RealtimeOptions {
  int priority = 80;        // SCHED_FIFO priority; 0: stay SCHED_OTHER
  int cpu = -1;             // pin the thread to this CPU; −1: don't
  bool lock_memory = true;  // mlockall(MCL_CURRENT | MCL_FUTURE)
};

struct RealtimeSetup {
  bool fifo = false, locked = false, pinned = false;
  std::string notes;  // what was refused and why ("SCHED_FIFO 80: Operation not permitted")
};

RealtimeSetup make_thread_realtime(const RealtimeOptions& options);


}  // namespace jointd::util
