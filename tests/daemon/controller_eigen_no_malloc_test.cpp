// With EIGEN_RUNTIME_NO_MALLOC and assertions on (this binary only), Eigen aborts on any heap
// allocation while set_is_malloc_allowed(false): the controller's cycle — transmission maps,
// RNEA feed-forward, servo — runs a whole move under the guard (the rig steps outside it).
#include <gtest/gtest.h>

#include "tests/daemon/support/arm.hpp"

namespace jointd::daemon {

using namespace protocol;

namespace {

TEST(ControllerEigenNoMalloc, CheckIsLive) {
  Eigen::internal::set_is_malloc_allowed(false);
  EXPECT_DEATH({ Eigen::MatrixXd big(40, 40); big.setZero(); }, "");
  Eigen::internal::set_is_malloc_allowed(true);
}

// An Arm (support/arm.hpp: rig, controller, boot) whose every controller cycle runs under the
// guard; the rig steps and the events are collected outside it.
struct GuardedArm : Arm {
  using Arm::Arm;
  void guarded_cycle() {
    Eigen::internal::set_is_malloc_allowed(false);
    controller.cycle(rig.now_ns());
    Eigen::internal::set_is_malloc_allowed(true);
    rig.step(controller.period());
    drain();
  }
  bool submit(Command c) { return !controller.submit(c); }
  bool enable() {
    Command e = kind(CommandKind::kEnable);
    e.id = 1;
    if (!submit(e)) return false;
    for (int k = 0; k < 100 && controller.state() != ControllerState::kActive; ++k)
      guarded_cycle();
    return controller.state() == ControllerState::kActive;
  }
  // Cycles until command `id`'s motion finished (true) or 3000 cycles passed.
  bool finish(std::uint64_t id) {
    for (int k = 0; k < 3000; ++k) {
      for (const Event& e : events)
        if (e.kind == EventKind::kMotionFinished && e.command_id == id) return true;
      guarded_cycle();
    }
    return false;
  }
};

TEST(ControllerEigenNoMalloc, CycleThroughAMoveOnYg1) {
  GuardedArm arm("yg1");
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  Command move = arm.kind(CommandKind::kMoveJoints);
  move.id = 2;
  move.positions = {0.4, 0.1, -0.1, 0.3, -0.5};
  ASSERT_TRUE(arm.submit(move));
  EXPECT_TRUE(arm.finish(2));
}

// A Cartesian line on the PUMA 560 under the guard: every cycle that follows it (IK, Jacobian,
// bias). The command port plans it in submit(), outside the guard; the loop's own planning is
// under the allocation counter in controller_cartesian_test (CyclesAllocateNothing...).
TEST(ControllerEigenNoMalloc, CycleThroughACartesianLineOnThePuma) {
  GuardedArm arm("puma560");
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  Command move = arm.kind(CommandKind::kMoveJoints);
  move.id = 2;
  move.positions = {0.2, -0.5, 0.6, 0.1, 0.7, 0.2};
  ASSERT_TRUE(arm.submit(move));
  ASSERT_TRUE(arm.finish(2));
  Command line;
  line.id = 3;
  line.kind = CommandKind::kMoveLinear;
  line.cartesian.xyz = {0.55, 0.35, -0.3};
  ASSERT_TRUE(arm.submit(line));
  EXPECT_TRUE(arm.finish(3));
  bool accepted = false;
  for (const CommandAck& a : arm.acks) accepted = accepted || (a.id == 3 && a.accepted());
  EXPECT_TRUE(accepted);
}

}  // namespace
}  // namespace jointd::daemon
