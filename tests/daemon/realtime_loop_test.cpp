// The loop thread's setup: what it could not get is said, and the pacer's schedule starts when
// the thread is ready (the pacer itself: tests/drivers/util/pacer_test.cpp).
#include "daemon/realtime_loop.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace jointd::daemon {
namespace {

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

// The first deadline comes one period after the thread is ready, not one period after the
// Pacer was made: a slow setup (mlockall took 25-37 ms in jointd) no longer makes cycle 1 late.
TEST(PrepareLoopThread, StartsTheScheduleWhenTheThreadIsReady) {
  constexpr std::int64_t kPeriod = 100'000'000;  // 100 ms: room for a loaded machine
  Pacer pacer(kPeriod);
  // A setup slower than one period (the stimulus, not a wait for something).
  std::this_thread::sleep_for(std::chrono::nanoseconds(kPeriod + kPeriod / 2));
  RealtimeOptions o;
  o.priority = 0;
  o.lock_memory = false;
  const RealtimeSetup s = prepare_loop_thread(o, pacer);
  EXPECT_EQ(s.notes, "");
  const std::int64_t ready = monotonic_now_ns();
  const CycleTiming t = pacer.wait();
  EXPECT_FALSE(t.overrun) << "the first deadline was counted from the Pacer's construction";
  EXPECT_GE(monotonic_now_ns() - ready, kPeriod - 1'000'000);  // a period after the setup
  EXPECT_EQ(pacer.cycles(), 1u);
}

TEST(RealtimeSetup, DescribeSaysWhatTheLoopRunsWith) {
  RealtimeOptions asked;
  RealtimeSetup got;
  got.fifo = got.locked = true;
  EXPECT_EQ(describe(asked, got), "real-time thread: SCHED_FIFO 80, memory locked");
  asked.priority = 0;
  got.fifo = false;
  const std::string normal = describe(asked, got);
  EXPECT_EQ(normal.find("SCHED_FIFO"), std::string::npos) << normal;
  EXPECT_EQ(normal,
            "real-time thread: normal scheduling (--rt-priority 0: SCHED_OTHER, no real-time "
            "priority), memory locked");
  asked.priority = 80;
  got.locked = false;
  got.notes = "SCHED_FIFO 80: Operation not permitted; mlockall: Cannot allocate memory";
  EXPECT_EQ(describe(asked, got),
            "real-time thread: normal scheduling (SCHED_FIFO refused); running without: "
            "SCHED_FIFO 80: Operation not permitted; mlockall: Cannot allocate memory");
}

}  // namespace
}  // namespace jointd::daemon
