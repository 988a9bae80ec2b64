// The pacer against the real clock: cycles start on their deadlines (never early), a cycle that
// works past the next deadline makes that one an overrun, and the latency quantiles come from
// the cycles seen. Assertions are one-sided (a loaded machine only makes wake-ups later).
#include "daemon/realtime_loop.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace jointd::daemon {
namespace {

TEST(Pacer, WakesOnItsDeadlinesAndCountsOverruns) {
  constexpr std::int64_t kPeriod = 1'000'000;
  Pacer pacer(kPeriod);
  EXPECT_EQ(pacer.latency_quantile_us(0.5), 0.0);
  const std::int64_t t0 = monotonic_now_ns();
  int overruns = 0;
  for (int k = 0; k < 50; ++k) {
    const CycleTiming t = pacer.wait();
    EXPECT_GE(t.latency_ns, 0);  // never before the deadline
    overruns += t.overrun;
    if (k == 20) std::this_thread::sleep_for(std::chrono::milliseconds(3));  // work too long
    pacer.done();
  }
  // 50 deadlines 1 ms apart, the first one period after construction: never sooner.
  EXPECT_GE(monotonic_now_ns() - t0, 50 * kPeriod);
  EXPECT_GE(overruns, 1);  // the cycle after the 3 ms one started late
  EXPECT_EQ(pacer.cycles(), 50u);
  EXPECT_GT(pacer.latency_quantile_us(0.5), 0.0);
  EXPECT_LE(pacer.latency_quantile_us(0.5), pacer.latency_quantile_us(0.99));
  EXPECT_LE(pacer.latency_quantile_us(0.99), pacer.latency_quantile_us(1.0));
}

TEST(RealtimeSetup, SaysWhatItCouldNotGet) {
  RealtimeOptions o;
  o.priority = 0;  // normal scheduling: nothing to refuse
  o.lock_memory = false;
  o.cpu = 100000;  // no such CPU
  const RealtimeSetup s = make_thread_realtime(o);
  EXPECT_FALSE(s.fifo);
  EXPECT_FALSE(s.pinned);
  EXPECT_NE(s.notes.find("CPU 100000"), std::string::npos) << s.notes;
}

}  // namespace
}  // namespace jointd::daemon
