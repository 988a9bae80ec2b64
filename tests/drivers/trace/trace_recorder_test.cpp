#include "drivers/trace/trace_recorder.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "drivers/can/loopback_bus.hpp"
#include "drivers/util/clock.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/support/wall_clock.hpp"

namespace jointd::trace {
namespace {

int count_lines(const std::string& p) {
  std::ifstream in(p);
  std::string l;
  int n = 0;
  while (std::getline(in, l)) ++n;
  return n;
}

TEST(TraceRecorder, RecordsEveryFrameThroughTracingBus) {
  const std::string dir = JOINTD_BINARY_DIR;
  TraceRecorder rec;
  std::string e;
  TraceOptions o;
  o.pcap_path = dir + "/trace_recorder_test.pcap";
  o.candump_path = dir + "/trace_recorder_test.log";
  ASSERT_TRUE(rec.start(o, &e)) << e;
  can::LoopbackBus a("trace-rec"), b("trace-rec");
  TracingBus traced(a, rec);
  for (int i = 0; i < 50; ++i) {
    can::CanFrame f = can::make_frame(0x181, {});
    f.timestamp_ns = i * 1'000'000;
    traced.send(f);
    b.send(can::make_frame(0x201, {}));
    can::CanFrame in;
    ASSERT_EQ(traced.receive(in, i), can::BusResult::kOk);
  }
  rec.stop();
  EXPECT_EQ(rec.recorded(), 100u);
  EXPECT_EQ(rec.written(), 100u);
  EXPECT_EQ(rec.dropped(), 0u);
  EXPECT_EQ(count_lines(o.candump_path), 100);
  std::ifstream pcap(o.pcap_path, std::ios::binary | std::ios::ate);
  EXPECT_EQ(static_cast<long>(pcap.tellg()), 24 + 100 * 32);
}

// wall_clock: a frame stamped by CLOCK_MONOTONIC (or by a clock time_offset_ns turns into it)
// is written at CLOCK_REALTIME's time as of the write — candump's "(seconds.micros)".
TEST(TraceRecorder, WallClockTimesFromTheLoopsClock) {
  const std::string log = std::string(JOINTD_BINARY_DIR) + "/trace_recorder_wall.log";
  TraceRecorder rec;
  std::string e;
  TraceOptions o;
  o.candump_path = log;
  o.wall_clock = true;
  o.time_offset_ns = 5'000'000'000;  // a loop clock 5 s behind CLOCK_MONOTONIC (the rig's)
  ASSERT_TRUE(rec.start(o, &e)) << e;
  can::CanFrame f = can::make_frame(0x181, {});
  f.timestamp_ns = util::monotonic_now_ns() - 5'000'000'000;  // "now" in that clock
  ASSERT_TRUE(rec.record(f));
  rec.stop();
  std::ifstream in(log);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  ASSERT_EQ(line.front(), '(') << line;
  const double written = std::stod(line.substr(1));
  EXPECT_NEAR(written, test::wall_clock_s(), 2.0) << line;
}

TEST(TraceRecorder, FullRingDropsAndCountsNeverBlocks) {
  TraceRecorder rec;
  std::string e;
  TraceOptions o;
  o.candump_path = std::string(JOINTD_BINARY_DIR) + "/trace_recorder_drop.log";
  ASSERT_TRUE(rec.start(o, &e)) << e;
  rec.pause_writer(true);
  // Until the writer has seen the pause it may still be draining what is pushed below.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!rec.writer_paused() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::yield();
  ASSERT_TRUE(rec.writer_paused()) << "the writer thread never saw the pause";
  const std::size_t n = TraceRecorder::kRingCapacity + 500;
  std::size_t refused = 0;
  for (std::size_t i = 0; i < n; ++i) refused += rec.record(can::make_frame(0x80, {})) ? 0 : 1;
  EXPECT_GE(refused, 500u);
  EXPECT_EQ(rec.dropped(), refused);
  rec.pause_writer(false);
  rec.stop();
  EXPECT_EQ(rec.written() + rec.dropped(), n);
}

TEST(TraceRecorder, RecordAllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  TraceRecorder rec;
  std::string e;
  TraceOptions o;
  o.pcap_path = std::string(JOINTD_BINARY_DIR) + "/trace_recorder_alloc.pcap";
  ASSERT_TRUE(rec.start(o, &e)) << e;
  const can::CanFrame f = can::make_frame(0x181, {});
  test::AllocationCounter c;
  for (int i = 0; i < 1000; ++i) rec.record(f);
  EXPECT_EQ(c.count(), 0u);
}

TEST(TraceRecorder, NeedsAFile) {
  TraceRecorder rec;
  std::string e;
  EXPECT_FALSE(rec.start({}, &e));
  EXPECT_NE(e.find("neither a pcap nor a candump path"), std::string::npos);
}

}  // namespace
}  // namespace jointd::trace
