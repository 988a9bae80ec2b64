#include "control/safety/supervisor.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace jointd::control::safety {
namespace {

struct Fixture {
  Fixture() {
    m.n = 3;
    for (std::size_t j = 0; j < 3; ++j) {
      m.position_min[j] = -1.0;
      m.position_max[j] = 1.0;
      m.max_velocity[j] = 2.0;
      m.following_error[j] = 0.05;
      m.min_following_error[j] = 0.05;
    }
    m.position_margin = 0.01;
    m.velocity_margin = 0.25;
    q = VectorJ::Zero(3);
    qd = VectorJ::Zero(3);
    qs = VectorJ::Zero(3);
    in.q = &q;
    in.qd = &qd;
    in.q_setpoint = &qs;
  }
  SupervisorModel m;
  VectorJ q, qd, qs;
  SupervisorInput in;
};

TEST(Supervisor, QuietArmPasses) {
  Fixture f;
  f.q << 0.99, -0.5, 0.2;
  f.qs = f.q;
  f.qs[1] += 0.049;
  f.qd << 2.49, 0, -2.49;
  EXPECT_TRUE(supervise(f.m, f.in).ok());
}

TEST(Supervisor, NamesEachViolationWithJointAndValue) {
  {
    Fixture f;
    f.q[2] = 1.02;
    f.qs = f.q;
    const Verdict v = supervise(f.m, f.in);
    EXPECT_EQ(v.fault, FaultKind::kPositionLimit);
    EXPECT_EQ(v.joint, 2);
    EXPECT_EQ(v.value, 1.02);
  }
  {
    Fixture f;
    f.qd[1] = -2.6;
    const Verdict v = supervise(f.m, f.in);
    EXPECT_EQ(v.fault, FaultKind::kVelocityLimit);
    EXPECT_EQ(v.joint, 1);
    EXPECT_EQ(v.value, -2.6);
  }
  {
    Fixture f;
    f.qs[0] = 0.06;
    const Verdict v = supervise(f.m, f.in);
    EXPECT_EQ(v.fault, FaultKind::kFollowingError);
    EXPECT_EQ(v.joint, 0);
    EXPECT_DOUBLE_EQ(v.value, 0.06);
  }
  {
    Fixture f;
    f.in.axes[1].emergency = true;
    f.in.axes[1].emcy_code = 0x2310;
    const Verdict v = supervise(f.m, f.in);  // the EMCY comes before the statusword's fault
    EXPECT_EQ(v.fault, FaultKind::kDriveFault);
    EXPECT_EQ(v.joint, 1);
    EXPECT_EQ(v.value, 0x2310);
  }
  {
    Fixture f;
    f.in.consecutive_overruns = 3;
    EXPECT_EQ(supervise(f.m, f.in).fault, FaultKind::kOverrun);
    f.in.consecutive_overruns = 2;
    EXPECT_TRUE(supervise(f.m, f.in).ok());
  }
}

// LinuxCNC's ferror / min_ferror: the allowed following error grows linearly with the
// setpoint's speed, from min_following_error at rest to following_error at the joint's limit.
TEST(Supervisor, FollowingErrorLimitGrowsWithSpeed) {
  Fixture f;
  f.m.min_following_error[0] = 0.01;  // following_error 0.05 at 2 rad/s
  VectorJ qds = VectorJ::Zero(3);
  f.in.qd_setpoint = &qds;
  EXPECT_DOUBLE_EQ(following_error_limit(f.m, 0, 0.0), 0.01);
  EXPECT_DOUBLE_EQ(following_error_limit(f.m, 0, -1.0), 0.03);
  EXPECT_DOUBLE_EQ(following_error_limit(f.m, 0, 5.0), 0.05);
  f.qs[0] = 0.02;
  EXPECT_EQ(supervise(f.m, f.in).fault, FaultKind::kFollowingError);  // 0.02 at rest
  qds[0] = 1.0;
  EXPECT_TRUE(supervise(f.m, f.in).ok());  // 0.02 < 0.03 at half speed
}

// A loop that stalled is judged by the time since its last cycle, not by late wake-ups in a
// row: one 120 ms freeze is a fault although only one cycle was late.
TEST(Supervisor, ACycleGapLongerThanAllowedIsAnOverrun) {
  Fixture f;
  f.m.max_cycle_gap = 0.05;
  f.in.consecutive_overruns = 1;
  f.in.cycle_gap = 0.12;
  const Verdict v = supervise(f.m, f.in);
  EXPECT_EQ(v.fault, FaultKind::kOverrun);
  EXPECT_DOUBLE_EQ(v.value, 0.12);
  f.in.cycle_gap = 0.004;
  EXPECT_TRUE(supervise(f.m, f.in).ok());
}

// An encoder that jumps: a step between two samples no motion can make, named with its joint.
TEST(Supervisor, AStepNoMotionCanMakeIsATransmissionFault) {
  Fixture f;
  f.m.max_step = {0.02, 0.02, 0.02};
  VectorJ step = VectorJ::Zero(3);
  f.in.q_step = &step;
  step[1] = 0.019;
  EXPECT_TRUE(supervise(f.m, f.in).ok());
  step[1] = -0.0245;
  const Verdict v = supervise(f.m, f.in);
  EXPECT_EQ(v.fault, FaultKind::kTransmission);
  EXPECT_EQ(v.joint, 1);
  EXPECT_DOUBLE_EQ(v.value, -0.0245);
}

TEST(Supervisor, NoFollowingErrorCheckWhileNotTracking) {
  Fixture f;
  f.qs[0] = 0.9;
  EXPECT_EQ(supervise(f.m, f.in).fault, FaultKind::kFollowingError);
  f.in.q_setpoint = nullptr;
  EXPECT_TRUE(supervise(f.m, f.in).ok());
}

// A NaN measurement is never "within limits".
TEST(Supervisor, NotANumberIsAViolation) {
  Fixture f;
  f.q[1] = std::nan("");
  EXPECT_EQ(supervise(f.m, f.in).fault, FaultKind::kPositionLimit);
  Fixture g;
  g.qd[0] = std::nan("");
  EXPECT_EQ(supervise(g.m, g.in).fault, FaultKind::kVelocityLimit);
  Fixture h;
  h.qs[2] = std::nan("");
  EXPECT_EQ(supervise(h.m, h.in).fault, FaultKind::kFollowingError);
}

// When several things are wrong the most fundamental is named: a lost drive explains its
// position error, not the other way round.
TEST(Supervisor, ReportsTheMostFundamentalCauseFirst) {
  Fixture f;
  f.q[0] = 5.0;
  f.in.axes[2].drive_fault = true;
  EXPECT_EQ(supervise(f.m, f.in).fault, FaultKind::kDriveFault);
  f.in.axes[1].comm_fault = true;
  const Verdict v = supervise(f.m, f.in);
  EXPECT_EQ(v.fault, FaultKind::kCommunication);
  EXPECT_EQ(v.joint, 1);
  f.in.bus_off = true;
  EXPECT_EQ(supervise(f.m, f.in).joint, -1);
  Fixture g;
  g.q[0] = 5.0;
  g.in.transmission_ok = false;
  EXPECT_EQ(supervise(g.m, g.in).fault, FaultKind::kTransmission);
}

TEST(Supervisor, NamesAreStable) {
  EXPECT_EQ(to_string(FaultKind::kFollowingError), "following_error");
  EXPECT_EQ(to_string(FaultKind::kCommunication), "communication");
  EXPECT_EQ(to_string(FaultKind::kQuickStop), "quick_stop");
  for (std::size_t k = 0; k < kFaultKindCount; ++k) {
    FaultKind back = FaultKind::kNone;
    ASSERT_TRUE(fault_kind_from_string(to_string(static_cast<FaultKind>(k)), back));
    EXPECT_EQ(back, static_cast<FaultKind>(k));
  }
  FaultKind none;
  EXPECT_FALSE(fault_kind_from_string("folowing_error", none));
}

}  // namespace
}  // namespace jointd::control::safety

namespace jointd::control::safety {
namespace {

TEST(Supervisor, ChecksCoupledLimitsWithTheMargin) {
  Fixture f;
  f.m.coupled_count = 1;
  f.m.coupled_coefficients[0] = {0, 1, 1};
  f.m.coupled_min[0] = -0.3;
  f.m.coupled_max[0] = 0.7;
  f.q << 0, 0.4, 0.305;
  f.qs = f.q;
  EXPECT_TRUE(supervise(f.m, f.in).ok());  // 0.705: inside the 0.01 margin
  f.q[2] = 0.32;
  f.qs = f.q;
  const Verdict v = supervise(f.m, f.in);
  EXPECT_EQ(v.fault, FaultKind::kPositionLimit);
  EXPECT_EQ(v.coupled, 0);
  EXPECT_EQ(v.joint, -1);
  EXPECT_DOUBLE_EQ(v.value, 0.72);
}

}  // namespace
}  // namespace jointd::control::safety
