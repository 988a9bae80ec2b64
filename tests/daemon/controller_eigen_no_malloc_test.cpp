// With EIGEN_RUNTIME_NO_MALLOC and assertions on (this binary only), Eigen aborts on any heap
// allocation while set_is_malloc_allowed(false): the controller's cycle — transmission maps,
// RNEA feed-forward, servo — runs a whole move under the guard (the rig steps outside it).
#include <gtest/gtest.h>

#include "daemon/controller.hpp"
#include "daemon/in_process_rig.hpp"

namespace jointd::daemon {
namespace {

TEST(ControllerEigenNoMalloc, CheckIsLive) {
  Eigen::internal::set_is_malloc_allowed(false);
  EXPECT_DEATH({ Eigen::MatrixXd big(40, 40); big.setZero(); }, "");
  Eigen::internal::set_is_malloc_allowed(true);
}

TEST(ControllerEigenNoMalloc, CycleThroughAMoveOnYg1) {
  const std::string file = std::string(JOINTD_SOURCE_DIR) + "/config/robots/yg1.yaml";
  InProcessRig rig(file);
  Controller c(load_controller_config(file), rig.controller_buses());
  c.start_boot(rig.now_ns());
  while (!c.boot_step(rig.now_ns())) rig.step(0.001);
  ASSERT_TRUE(c.boot_ok());
  Command enable;
  enable.id = 1;
  enable.kind = CommandKind::kEnable;
  ASSERT_FALSE(c.submit(enable));
  const auto cycle = [&] {
    Eigen::internal::set_is_malloc_allowed(false);
    c.cycle(rig.now_ns());
    Eigen::internal::set_is_malloc_allowed(true);
    rig.step(c.period());
  };
  for (int k = 0; k < 100 && c.state() != ControllerState::kActive; ++k) cycle();
  ASSERT_EQ(c.state(), ControllerState::kActive);
  Command move;
  move.id = 2;
  move.kind = CommandKind::kMoveJoints;
  move.dofs = 5;
  move.positions = {0.4, 0.1, -0.1, 0.3, -0.5};
  ASSERT_FALSE(c.submit(move));
  bool finished = false;
  for (int k = 0; k < 2000 && !finished; ++k) {
    cycle();
    Event e;
    while (c.pop_event(e)) finished = finished || e.kind == EventKind::kMotionFinished;
  }
  EXPECT_TRUE(finished);
}

// A Cartesian line on the PUMA 560 under the guard: the cycle that plans it (path samples, IK,
// the joints' rates, the profile) and every one that follows it (IK, Jacobian, bias).
TEST(ControllerEigenNoMalloc, CycleThroughACartesianLineOnThePuma) {
  const std::string file = std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560.yaml";
  InProcessRig rig(file);
  Controller c(load_controller_config(file), rig.controller_buses());
  c.start_boot(rig.now_ns());
  while (!c.boot_step(rig.now_ns())) rig.step(0.001);
  ASSERT_TRUE(c.boot_ok());
  const auto cycle = [&] {
    Eigen::internal::set_is_malloc_allowed(false);
    c.cycle(rig.now_ns());
    Eigen::internal::set_is_malloc_allowed(true);
    rig.step(c.period());
  };
  const auto finish = [&](std::uint64_t id) {
    bool finished = false;
    for (int k = 0; k < 3000 && !finished; ++k) {
      cycle();
      Event e;
      while (c.pop_event(e))
        finished = finished || (e.kind == EventKind::kMotionFinished && e.command_id == id);
    }
    return finished;
  };
  Command enable;
  enable.id = 1;
  enable.kind = CommandKind::kEnable;
  ASSERT_FALSE(c.submit(enable));
  for (int k = 0; k < 100 && c.state() != ControllerState::kActive; ++k) cycle();
  ASSERT_EQ(c.state(), ControllerState::kActive);
  Command move;
  move.id = 2;
  move.kind = CommandKind::kMoveJoints;
  move.dofs = 6;
  move.positions = {0.2, -0.5, 0.6, 0.1, 0.7, 0.2};
  ASSERT_FALSE(c.submit(move));
  ASSERT_TRUE(finish(2));
  Command line;
  line.id = 3;
  line.kind = CommandKind::kMoveLinear;
  line.cartesian.xyz = {0.55, 0.35, -0.3};
  ASSERT_FALSE(c.submit(line));
  CommandAck a;
  EXPECT_TRUE(finish(3));
  bool accepted = false;
  while (c.pop_ack(a)) accepted = accepted || (a.id == 3 && a.accepted());
  EXPECT_TRUE(accepted);
}

}  // namespace
}  // namespace jointd::daemon
