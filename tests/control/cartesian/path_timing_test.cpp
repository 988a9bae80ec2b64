// Planning a Cartesian segment on the PUMA 560: the path parameter's limits keep every joint
// inside its own (the joints bound the speed near a wrist singularity), and the moves that
// cannot be done are refused with the point and the reason.
#include "control/cartesian/path_timing.hpp"

#include <gtest/gtest.h>

#include "control/cartesian/path_follower.hpp"
#include "tests/control/cartesian/cartesian_fixture.hpp"
#include "tests/support/alloc_counter.hpp"

namespace jointd::control::cartesian {
namespace {

constexpr double kDt = 0.004;

struct Planned {
  Refusal refusal;
  PlannedPath path;
};

Planned plan(const kin::Model& m, const Segment& g, const VectorJ& q0,
             const CartesianLimits& limits = {}, double scale = 1.0) {
  PlanScratch scratch(m);
  Planned p;
  p.refusal = plan_path(m, make_arm_ik(m), g, q0, robot_limits(m, scale), limits, scratch, p.path);
  return p;
}

// Follows the whole path at kDt: the largest share of each joint's velocity and acceleration
// limit used (sampled per cycle), the smallest |q5| passed, the largest distance from the line.
struct FollowRun {
  double velocity_share = 0, acceleration_share = 0, min_q5 = INFINITY, off_line = 0;
  double top_speed = 0, speed_at_min_q5 = 0;  // of the path parameter (ṡ)
  Pose end;
  int cycles = 0;
};

FollowRun follow(const kin::Model& m, const PlannedPath& path, double scale = 1.0) {
  const ArmIk ik = make_arm_ik(m);
  FollowState state;
  FollowScratch scratch(m);
  FollowOutput out;
  start_follow(path, state);
  FollowRun run;
  const Eigen::Vector3d a = path.segment.start.p, d = path.segment.end.p - a;
  for (; run.cycles < 100000; ++run.cycles) {
    const FollowResult r = follow_step(m, ik, path, kDt, state, scratch, out);
    EXPECT_NE(r, FollowResult::kFailed);
    if (r == FollowResult::kFailed) break;
    for (int j = 0; j < m.nq; ++j) {
      const kin::JointLimits& l = m.joints[static_cast<std::size_t>(j)].limits;
      run.velocity_share = std::max(run.velocity_share, std::abs(out.qd[j]) / (l.velocity * scale));
      run.acceleration_share =
          std::max(run.acceleration_share, std::abs(out.qdd[j]) / (l.acceleration * scale));
    }
    if (std::abs(out.q[4]) < run.min_q5) {
      run.min_q5 = std::abs(out.q[4]);
      run.speed_at_min_q5 = out.sd;
    }
    run.top_speed = std::max(run.top_speed, out.sd);
    const Pose T = fk(m, out.q);
    if (path.segment.kind == SegmentKind::kLine && d.norm() > 0) {
      const double t = std::clamp((T.p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
      run.off_line = std::max(run.off_line, (T.p - (a + t * d)).norm());
    }
    run.end = T;
    if (r != FollowResult::kMoving) break;
  }
  return run;
}

std::string sentence(const Refusal& r) {
  char buf[224];
  return describe(r, nullptr, 6, buf, sizeof buf);
}

const VectorJ kStart = joints({0.2, -0.5, 0.6, 0.1, 0.7, 0.2});

TEST(PathTiming, LineKeepsEveryJointWithinItsLimits) {
  const kin::Model m = shipped_robot("puma560");
  const Pose a = fk(m, kStart);
  const Pose b = at(m, kStart, a.p + Eigen::Vector3d(0.15, 0.2, -0.1));
  Segment g;
  ASSERT_EQ(make_line(a, b, g), Result::kOk);
  for (double scale : {0.1, 0.5, 1.0}) {
    CartesianLimits limits;
    limits.speed *= scale;
    limits.acceleration *= scale;
    limits.jerk *= scale;
    const Planned p = plan(m, g, kStart, limits, scale);
    ASSERT_TRUE(p.refusal.ok()) << sentence(p.refusal);
    const FollowRun r = follow(m, p.path, scale);
    EXPECT_LE(r.velocity_share, 1.0) << scale;
    EXPECT_LE(r.acceleration_share, 1.0) << scale;
    EXPECT_LT(r.off_line, 1e-9) << scale;
    EXPECT_LT((r.end.p - b.p).norm(), 1e-9);
    EXPECT_LT((r.end.R - b.R).norm(), 1e-9);
    EXPECT_NEAR(r.cycles * kDt, p.path.duration, kDt);
  }
}

TEST(PathTiming, NearAWristSingularityTheJointsSlowTheToolThereOnly) {
  // Near q5 = 0 joints 4 and 6 turn fast: the joint-limited speed, not the tool's, bounds the
  // move there — and only there: at both ends the tool runs at its own limit.
  const kin::Model m = shipped_robot("puma560");
  const VectorJ q0 = kNearWristStart;
  const Segment g = line_past_wrist_singularity(m);
  CartesianLimits fast;
  fast.speed = 0.25;
  const Planned p = plan(m, g, q0, fast);
  ASSERT_TRUE(p.refusal.ok()) << sentence(p.refusal);
  EXPECT_GE(p.path.limiting_joint, 3) << "a wrist joint bounds the speed";
  EXPECT_GT(p.path.zones.count, 2);
  const FollowRun r = follow(m, p.path);
  EXPECT_LT(r.min_q5, 0.05) << "the line passes near the wrist singularity";
  EXPECT_LE(r.velocity_share, 1.0);
  EXPECT_LE(r.acceleration_share, 1.0);
  EXPECT_LT(r.off_line, 1e-9);
  EXPECT_LT(p.path.limited_speed, 0.5 * fast.speed);
  EXPECT_LE(r.speed_at_min_q5, 1.05 * p.path.limited_speed) << "slowed at the singularity";
  EXPECT_GT(r.top_speed, 0.95 * fast.speed) << "at the tool's own speed away from it";
  // One profile at the slowest point's limits (the whole line slowed) takes far longer.
  planner::SpeedZones one;
  one.count = 1;
  one.zone[0] = {g.length, p.path.limited_speed, INFINITY, INFINITY};
  for (int z = 0; z < p.path.zones.count; ++z) {
    one.zone[0].acceleration = std::min(
        one.zone[0].acceleration, p.path.zones.zone[static_cast<std::size_t>(z)].acceleration);
    one.zone[0].jerk =
        std::min(one.zone[0].jerk, p.path.zones.zone[static_cast<std::size_t>(z)].jerk);
  }
  planner::ZonedProfile uniform;
  ASSERT_EQ(planner::plan_zoned(one, uniform), planner::Result::kWorking);
  EXPECT_LT(p.path.duration, 0.6 * uniform.duration)
      << "zoned " << p.path.duration << " s, uniform " << uniform.duration << " s";
}

TEST(PathTiming, AnUnreachableEndPoseIsRefusedAtTheEnd) {
  const kin::Model m = shipped_robot("puma560");
  const Pose a = fk(m, kStart);
  Segment g;
  ASSERT_EQ(make_line(a, at(m, kStart, {1.2, 0.3, 0.2}), g), Result::kOk);
  const Planned p = plan(m, g, kStart);
  EXPECT_EQ(p.refusal.result, Result::kUnreachable);
  EXPECT_EQ(p.refusal.point + 1, p.refusal.points);
  EXPECT_LT((p.refusal.position - Eigen::Vector3d(1.2, 0.3, 0.2)).norm(), 1e-12);
}

TEST(PathTiming, ALineThroughTheBaseAxisIsRefusedAsASingularity) {
  // At q1 = 0 the wrist centre lies in the plane y = d3; along that plane to the other side of
  // the base it crosses the cylinder of radius d3 about joint 1's axis (where the two arm
  // branches meet) at x = 0, above the shoulder.
  const kin::Model m = shipped_robot("puma560");
  const VectorJ q0 = joints({0.0, -1.4, 0.3, 0.0, 0.8, 0.0});
  const Pose a = fk(m, q0);
  ASSERT_NEAR(a.p.y(), 0.15005, 1e-9);
  Segment g;
  ASSERT_EQ(make_line(a, at(m, q0, {-a.p.x(), a.p.y(), a.p.z()}), g), Result::kOk);
  const Planned p = plan(m, g, q0);
  EXPECT_EQ(p.refusal.result, Result::kSingularity) << sentence(p.refusal);
  EXPECT_NEAR(p.refusal.position.x(), 0.0, kBaseAxisClearance + 0.005);
}

TEST(PathTiming, ALineLeavingTheWorkspaceMidWayIsRefusedWhereItLeaves) {
  // Behind the base, joint 1 would have to pass its 160° limit between two poses it reaches.
  const kin::Model m = shipped_robot("puma560");
  kin::Data data(m);
  const ArmIk ik = make_arm_ik(m);
  kin::IkSolutions s;
  const VectorJ seed = joints({2.3, -0.4, 0.5, 0.0, 0.6, 0.0});
  const Pose a = at(m, seed, {-0.5, 0.35, -0.26});
  VectorJ q = seed;
  ASSERT_EQ(solve_near(m, data, ik, branch_of(m, data, ik, seed, s), a, q, s).result, Result::kOk);
  const Pose b = at(m, seed, {-0.5, -0.35, -0.26});
  kin::puma560_ik(m, *ik.puma, b, &q, s);
  ASSERT_GT(s.count, 0) << "the end pose is reachable";
  Segment g;
  ASSERT_EQ(make_line(a, b, g), Result::kOk);
  const Planned p = plan(m, g, q);
  EXPECT_EQ(p.refusal.result, Result::kJointLimit) << sentence(p.refusal);
  EXPECT_EQ(p.refusal.joint, 0);
  EXPECT_GT(p.refusal.point, 0);
  EXPECT_LT(p.refusal.point + 1, p.refusal.points);
}

TEST(PathTiming, PlanningAllocatesNothing) {
  // The control cycle plans a move when it accepts it.
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  const kin::Model m = shipped_robot("puma560");
  const Pose a = fk(m, kStart);
  Segment g;
  ASSERT_EQ(make_line(a, at(m, kStart, a.p + Eigen::Vector3d(0.1, 0.1, 0.0)), g), Result::kOk);
  const ArmIk ik = make_arm_ik(m);
  PlanScratch scratch(m);
  PlannedPath path;
  const JointRateLimits l = robot_limits(m);
  const CartesianLimits limits;
  test::AllocationCounter counter;
  const Refusal r = plan_path(m, ik, g, kStart, l, limits, scratch, path);
  const std::size_t allocations = counter.count();
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace jointd::control::cartesian
