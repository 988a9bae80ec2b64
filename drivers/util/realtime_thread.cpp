#include "drivers/util/realtime_thread.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <cerrno>
#include <cstring>

namespace jointd::util {

RealtimeSetup make_thread_realtime(const RealtimeOptions& o) {
  RealtimeSetup s;
  const auto note = [&](const std::string& what, int err) {
    if (!s.notes.empty()) s.notes += "; ";
    s.notes += what + ": " + std::strerror(err);
  };
  if (o.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0)
      s.locked = true;
    else
      note("mlockall", errno);
  }
  if (o.priority > 0) {
    sched_param p{};
    p.sched_priority = o.priority;
    const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
    if (err == 0)
      s.fifo = true;
    else
      note("SCHED_FIFO " + std::to_string(o.priority), err);
  }
  if (o.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(o.cpu, &set);
    const int err = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    if (err == 0)
      s.pinned = true;
    else
      note("CPU " + std::to_string(o.cpu), err);
  }
  return s;
}

}  // namespace jointd::util
