// daemon/recorder: one sample per cycle, what the snapshot says, consecutive cycle numbers; a
// full ring refuses and counts (never blocks); the loop's push allocates nothing, on a real
// controller cycling through a move on the rig.
#include "daemon/recorder.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "daemon/controller.hpp"
#include "daemon/in_process_rig.hpp"
#include "tests/daemon/support/arm.hpp"
#include "tests/support/alloc_counter.hpp"

namespace jointd::daemon {

using namespace protocol;

namespace {

Status numbered(std::uint64_t k) {
  Status s;
  s.sequence = k;
  s.stamp_ns = static_cast<std::int64_t>(k) * 1'000'000;
  s.state = ControllerState::kActive;
  s.motion = MotionState::kMoving;
  s.dofs = 2;
  s.joints[1].position = 0.5 + static_cast<double>(k);
  s.joints[1].setpoint_position = 0.25;
  s.joints[1].following_error = -0.125;
  s.motors[1].command_torque = 3.5;
  s.motors[1].statusword = 0x1237;
  s.loop.last_latency_ns = 1234;
  s.loop.last_exec_ns = 567;
  return s;
}

TEST(Recorder, KeepsWhatTheSnapshotSaysInOrder) {
  auto r = std::make_unique<Recorder>();
  for (std::uint64_t k = 1; k <= 3; ++k) r->push(numbered(k));
  RecordSample s;
  for (std::uint64_t k = 1; k <= 3; ++k) {
    ASSERT_TRUE(r->pop(s));
    EXPECT_EQ(s.cycle, k);
    EXPECT_EQ(s.stamp_ns, static_cast<std::int64_t>(k) * 1'000'000);
    EXPECT_EQ(s.dofs, 2);
    EXPECT_EQ(s.state, static_cast<std::uint8_t>(ControllerState::kActive));
    EXPECT_EQ(s.motion, static_cast<std::uint8_t>(MotionState::kMoving));
    EXPECT_EQ(s.joints[1].position, 0.5 + static_cast<double>(k));
    EXPECT_EQ(s.joints[1].setpoint_position, 0.25);
    EXPECT_EQ(s.joints[1].following_error, -0.125);
    EXPECT_EQ(s.motors[1].torque_command, 3.5);
    EXPECT_EQ(s.motors[1].statusword, 0x1237);
    EXPECT_EQ(s.latency_ns, 1234);
    EXPECT_EQ(s.exec_ns, 567);
  }
  EXPECT_FALSE(r->pop(s));
  EXPECT_EQ(r->pushed(), 3u);
  EXPECT_EQ(r->dropped(), 0u);
}

TEST(Recorder, AFullRingRefusesAndCountsAndTheGapShowsInTheCycleNumbers) {
  auto r = std::make_unique<Recorder>();
  const std::uint64_t n = Recorder::kCapacity + 5;
  for (std::uint64_t k = 1; k <= n; ++k) r->push(numbered(k));
  EXPECT_EQ(r->dropped(), 5u);
  RecordSample s;
  ASSERT_TRUE(r->pop(s));
  EXPECT_EQ(s.cycle, 1u);
  while (r->pop(s)) {
  }
  EXPECT_EQ(s.cycle, Recorder::kCapacity);  // the newest kept
  r->push(numbered(n + 1));
  ASSERT_TRUE(r->pop(s));
  EXPECT_EQ(s.cycle, n + 1);  // cycles kCapacity+1 .. n missing: a consumer sees the jump
}

TEST(Recorder, ThePushAfterEachCycleAllocatesNothingThroughAMove) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  const std::string file = std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560_1khz.yaml";
  Arm arm(file);
  Controller& c = arm.controller;
  InProcessRig& rig = arm.rig;
  auto recorder = std::make_unique<Recorder>();
  ASSERT_TRUE(arm.boot());
  Command enable;
  enable.id = 1;
  enable.kind = CommandKind::kEnable;
  ASSERT_FALSE(c.submit(enable));
  std::size_t allocations = 0;
  RecordSample taken;
  std::uint64_t last = 0, samples = 0;
  bool consecutive = true, finished = false;
  const auto cycle = [&] {
    {
      test::AllocationCounter counter;
      c.cycle(rig.now_ns());
      recorder->push(c.status());
      allocations += counter.count();
    }
    rig.step(c.period());
    while (recorder->pop(taken)) {
      consecutive = consecutive && (samples == 0 || taken.cycle == last + 1);
      last = taken.cycle;
      ++samples;
    }
    Event e;
    while (c.pop_event(e)) finished = finished || e.kind == EventKind::kMotionFinished;
    CommandAck a;
    while (c.pop_ack(a)) {
    }
  };
  for (int k = 0; k < 500 && c.state() != ControllerState::kActive; ++k) cycle();
  ASSERT_EQ(c.state(), ControllerState::kActive);
  Command move;
  move.id = 2;
  move.kind = CommandKind::kMoveJoints;
  move.dofs = 6;
  move.positions = {0.3, -0.2, 0.2, 0.3, -0.3, 0.3};
  ASSERT_FALSE(c.submit(move));
  for (int k = 0; k < 20000 && !finished; ++k) cycle();
  EXPECT_TRUE(finished);
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(consecutive);
  EXPECT_EQ(samples, c.status().loop.cycles);  // one sample per cycle, from the first
  EXPECT_EQ(recorder->dropped(), 0u);
}

}  // namespace
}  // namespace jointd::daemon
