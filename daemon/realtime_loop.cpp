#include "daemon/realtime_loop.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace jointd::daemon {

std::int64_t monotonic_now_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return std::int64_t{t.tv_sec} * 1'000'000'000 + t.tv_nsec;
}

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

Pacer::Pacer(std::int64_t period_ns) : period_ns_(period_ns) {
  next_ns_ = monotonic_now_ns() + period_ns_;
}

CycleTiming Pacer::wait() {
  CycleTiming t;
  t.exec_ns = exec_ns_;
  const std::int64_t before = monotonic_now_ns();
  t.overrun = before > next_ns_;
  if (before > next_ns_ + 10 * period_ns_) next_ns_ = before;  // far behind: restart
  timespec deadline{static_cast<time_t>(next_ns_ / 1'000'000'000),
                    static_cast<long>(next_ns_ % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
  started_ns_ = monotonic_now_ns();
  t.latency_ns = started_ns_ - next_ns_;
  next_ns_ += period_ns_;
  const std::int64_t us = std::max<std::int64_t>(0, t.latency_ns / 1000);
  const std::int64_t bin = us < kFineBins ? us : kFineBins + (us - kFineBins) / 100;
  ++histogram_[static_cast<std::size_t>(std::min<std::int64_t>(bin, kFineBins + kCoarseBins))];
  ++cycles_;
  return t;
}

double Pacer::latency_quantile_us(double q) const {
  if (cycles_ == 0) return 0;
  const auto need = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(cycles_)));
  std::uint64_t seen = 0;
  for (std::size_t b = 0; b < histogram_.size(); ++b) {
    seen += histogram_[b];
    if (seen >= need && seen > 0) {
      const auto i = static_cast<double>(b);
      return b < kFineBins ? i + 1 : kFineBins + (i - kFineBins + 1) * 100;
    }
  }
  return kFineBins + kCoarseBins * 100.0;
}

void Pacer::done() {
  exec_ns_ = monotonic_now_ns() - started_ns_;
}

}  // namespace jointd::daemon
