// Following a planned segment cycle by cycle: a stop part-way brakes the path parameter and
// the tool comes to rest on the line, every joint inside its limits; a cycle allocates nothing.
#include "control/cartesian/path_follower.hpp"

#include <gtest/gtest.h>

#include "tests/control/cartesian/cartesian_fixture.hpp"
#include "tests/support/alloc_counter.hpp"

namespace jointd::control::cartesian {
namespace {

constexpr double kDt = 0.004;

struct Fixture {
  kin::Model m = shipped_robot("puma560");
  ArmIk ik = make_arm_ik(m);
  VectorJ q0 = joints({0.2, -0.5, 0.6, 0.1, 0.7, 0.2});
  PlannedPath path;
  Fixture() {
    Segment g;
    const Pose a = fk(m, q0);
    EXPECT_EQ(make_line(a, at(m, q0, a.p + Eigen::Vector3d(0.2, 0.2, 0.05)), g), Result::kOk);
    PlanScratch scratch(m);
    const Refusal r = plan_path(m, ik, g, q0, robot_limits(m), {}, scratch, path);
    char why[224];
    EXPECT_TRUE(r.ok()) << describe(r, nullptr, 6, why, sizeof why);
  }
};

TEST(PathFollower, AStopPartWayEndsAtRestOnTheLine) {
  Fixture f;
  FollowState state;
  FollowScratch scratch(f.m);
  FollowOutput out;
  start_follow(f.path, state);
  const Eigen::Vector3d a = f.path.segment.start.p, d = f.path.segment.end.p - a;
  FollowResult r = FollowResult::kMoving;
  int cycles = 0;
  double s_at_stop = 0, worst_velocity = 0, worst_acceleration = 0;
  VectorJ qd_before = VectorJ::Zero(f.m.nq);  // the cycle before the last
  for (; cycles < 5000 && r == FollowResult::kMoving; ++cycles) {
    if (state.time >= 0.3 * f.path.duration && !state.stopping) {
      state.stopping = true;
      s_at_stop = out.s;
    }
    qd_before = out.qd;
    r = follow_step(f.m, f.ik, f.path, kDt, state, scratch, out);
    const Pose T = fk(f.m, out.q);
    const double t = (T.p - a).dot(d) / d.squaredNorm();
    EXPECT_LT((T.p - (a + t * d)).norm(), 1e-9) << "on the line";
    for (int j = 0; j < f.m.nq; ++j) {
      const kin::JointLimits& l = f.m.joints[static_cast<std::size_t>(j)].limits;
      worst_velocity = std::max(worst_velocity, std::abs(out.qd[j]) / l.velocity);
      worst_acceleration = std::max(worst_acceleration, std::abs(out.qdd[j]) / l.acceleration);
    }
  }
  EXPECT_EQ(r, FollowResult::kStopped);
  EXPECT_GT(out.s, s_at_stop);
  EXPECT_LT(out.s, f.path.segment.length) << "stopped before the end";
  EXPECT_EQ(out.sd, 0.0);
  EXPECT_LT(qd_before.cwiseAbs().maxCoeff(), 0.05) << "already slow in the last cycle";
  EXPECT_LE(worst_velocity, 1.0);
  EXPECT_LE(worst_acceleration, 1.0);
}

TEST(PathFollower, AStopBeforeSlowerZonesBrakesWithinTheirLimits) {
  // At the tool's own speed just before the slow zones of a wrist singularity: the stop brakes
  // within the lowest limits it reaches, every joint inside its own, the tool on the line.
  const kin::Model m = shipped_robot("puma560");
  const ArmIk ik = make_arm_ik(m);
  const Segment g = line_past_wrist_singularity(m);
  CartesianLimits fast;
  fast.speed = 0.25;
  PlanScratch plan_scratch(m);
  PlannedPath path;
  ASSERT_TRUE(plan_path(m, ik, g, kNearWristStart, robot_limits(m), fast, plan_scratch, path).ok());
  ASSERT_GT(path.zones.count, 2);
  FollowState state;
  FollowScratch scratch(m);
  FollowOutput out;
  start_follow(path, state);
  const Eigen::Vector3d a = g.start.p, d = g.end.p - a;
  FollowResult r = FollowResult::kMoving;
  double worst_velocity = 0, worst_acceleration = 0, speed_at_stop = 0, last_speed = 0;
  for (int cycles = 0; cycles < 5000 && r == FollowResult::kMoving; ++cycles) {
    if (!state.stopping && out.sd < last_speed) {  // the first cycle slowing for the zones
      state.stopping = true;
      speed_at_stop = out.sd;
    }
    last_speed = out.sd;
    r = follow_step(m, ik, path, kDt, state, scratch, out);
    const Pose T = fk(m, out.q);
    const double t = (T.p - a).dot(d) / d.squaredNorm();
    EXPECT_LT((T.p - (a + t * d)).norm(), 1e-9) << "on the line";
    for (int j = 0; j < m.nq; ++j) {
      const kin::JointLimits& l = m.joints[static_cast<std::size_t>(j)].limits;
      worst_velocity = std::max(worst_velocity, std::abs(out.qd[j]) / l.velocity);
      worst_acceleration = std::max(worst_acceleration, std::abs(out.qdd[j]) / l.acceleration);
    }
  }
  EXPECT_GT(speed_at_stop, 0.9 * fast.speed) << "stopped at speed";
  EXPECT_LT(state.stop_limits.max_acceleration[0], path.zones.zone[0].acceleration)
      << "braking within the slower zones' limits";
  EXPECT_EQ(r, FollowResult::kStopped);
  EXPECT_LE(worst_velocity, 1.0);
  EXPECT_LE(worst_acceleration, 1.0);
}

TEST(PathFollower, ACycleAllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  Fixture f;
  FollowState state;
  FollowScratch scratch(f.m);
  FollowOutput out;
  start_follow(f.path, state);
  std::size_t allocations = 0;
  FollowResult r = FollowResult::kMoving;
  for (int k = 0; k < 5000 && r == FollowResult::kMoving; ++k) {
    test::AllocationCounter counter;
    r = follow_step(f.m, f.ik, f.path, kDt, state, scratch, out);
    allocations += counter.count();
  }
  EXPECT_EQ(r, FollowResult::kFinished);
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace jointd::control::cartesian
