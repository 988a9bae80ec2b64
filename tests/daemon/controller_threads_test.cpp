// The controller's two sides on two threads, as in jointd: the loop thread cycles (with the
// in-process rig) while a client thread submits commands, takes snapshots, drains events and
// acks through ControllerPort. Every command is answered exactly once, snapshots are never torn
// (each is one cycle's: its sequence equals its cycle count) and only move forward. Cartesian
// lines among them are planned on the client's thread (Controller::submit) while the loop runs.
// Run it under ThreadSanitizer with -DJOINTD_TSAN=ON (scripts/sanitizers.sh).
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <thread>

#include "daemon/controller.hpp"
#include "daemon/in_process_rig.hpp"
#include "tests/daemon/support/arm.hpp"

namespace jointd::daemon {

using namespace protocol;

namespace {

TEST(ControllerThreads, PortIsSafeAcrossTheLoopAndAClient) {
  Arm arm("puma560");
  ASSERT_TRUE(arm.boot());
  Controller& c = arm.controller;
  InProcessRig& rig = arm.rig;

  std::atomic<bool> done{false};
  std::thread loop([&] {
    for (int k = 0; k < 100000 && !done.load(); ++k) {
      c.cycle(rig.now_ns());
      rig.step(c.period());
      if (k % 8 == 0) std::this_thread::yield();  // let the client interleave
    }
    done.store(true);
  });

  std::map<std::uint64_t, int> acks;
  std::uint64_t next_id = 0, last_sequence = 0, snapshots = 0, torn = 0, backwards = 0;
  int events = 0;
  const auto submit = [&](CommandKind k, double q) {
    Command cmd;
    cmd.id = ++next_id;
    cmd.kind = k;
    cmd.dofs = 6;
    cmd.positions.fill(q);
    cmd.speed_scale = 0.8;
    if (k == CommandKind::kMoveLinear) {  // 5 cm along x or back, from wherever the tool is
      cmd.cartesian.xyz = {0.45 + q * 0.15, 0.15, 0.1};
      cmd.cartesian.blend_radius = 0.01;
    }
    acks[cmd.id];  // expected
    if (auto refused = c.submit(cmd)) ++acks[refused->id];
  };
  submit(CommandKind::kEnable, 0);
  int phase = 0;
  const auto all_answered = [&] {
    for (const auto& [id, count] : acks)
      if (count == 0) return false;
    return true;
  };
  // Until every command was sent and answered (the loop keeps cycling meanwhile).
  while (!done.load() && !(phase == 40 && all_answered())) {
    Status s;
    if (c.latest_status(s)) {
      ++snapshots;
      if (s.sequence != s.loop.cycles) ++torn;
      if (s.sequence <= last_sequence) ++backwards;
      last_sequence = s.sequence;
      // A command now and then, whatever the state: some are refused, all are answered.
      if (snapshots % 200 == 0 && phase < 40) {
        ++phase;
        submit(phase % 5 == 0   ? CommandKind::kStop
               : phase % 3 == 0 ? CommandKind::kMoveLinear
                                : CommandKind::kMoveJoints,
               phase % 2 ? 0.3 : -0.3);
      }
    }
    Event e;
    while (c.pop_event(e)) ++events;
    CommandAck a;
    while (c.pop_ack(a)) ++acks[a.id];
    std::this_thread::yield();
  }
  done.store(true);
  loop.join();
  CommandAck a;
  while (c.pop_ack(a)) ++acks[a.id];
  EXPECT_GT(snapshots, 100u);
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(backwards, 0u);
  EXPECT_GT(events, 2);
  for (const auto& [id, count] : acks) EXPECT_EQ(count, 1) << "command " << id;
  EXPECT_EQ(acks.size(), next_id);
  const LoopStats& l = c.status().loop;
  EXPECT_GT(l.cartesian_plans_taken + l.cartesian_plans_in_loop, 0u) << "no line reached the loop";
}

}  // namespace
}  // namespace jointd::daemon
