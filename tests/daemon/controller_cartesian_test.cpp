// Cartesian moves on the in-process rig, measured in the rig's TRUE joint angles (forward
// kinematics of the plant's link angles, not the setpoints): ISO 9283 path accuracy AT_P along
// a line on the PUMA 560 at 10 / 50 / 100 % speed, the cube diagonal's corner accuracy AP and
// repeatability RP over 5 cycles, every joint's velocity and acceleration limit sampled per
// cycle (including a line passing near a wrist singularity), refusals before motion, a stop
// that ends on the line, and the book's semicircle on the flexible arc welder (trapezoidal vs
// jerk-limited speed). Figures go to docs/benchmarks.md (printed with "[figure]").
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <deque>
#include <fstream>
#include <functional>

#include "daemon/command_check.hpp"
#include "drivers/cia402/power_state.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "kinematics/ik_numeric.hpp"
#include "tests/daemon/support/arm.hpp"
#include "tests/support/alloc_counter.hpp"

namespace jointd::daemon {

using namespace protocol;

namespace {

Pose tool(const kin::Model& m, const VectorJ& q) {
  kin::Data d(m);
  return kin::tool_pose(m, d, q);
}

Command linear(const Arm& arm, const Eigen::Vector3d& p, double scale = 1.0) {
  Command c = arm.kind(CommandKind::kMoveLinear);
  c.cartesian.xyz = {p.x(), p.y(), p.z()};
  c.speed_scale = scale;
  return c;
}

double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

// The joints' largest speed and acceleration, as shares of their limits, over the cycles sampled:
// the setpoint's, and the rig's true speed.
struct JointShares {
  double velocity = 0, acceleration = 0, true_velocity = 0;
  void sample(Arm& arm) {
    const kin::Model& m = arm.controller.config().robot;
    const Status& s = arm.controller.status();
    const VectorJ qd = arm.truth_velocity();
    for (int j = 0; j < m.nq; ++j) {
      const auto k = static_cast<std::size_t>(j);
      const kin::JointLimits& l = m.joints[k].limits;
      velocity = std::max(velocity, std::abs(s.joints[k].setpoint_velocity) / l.velocity);
      acceleration =
          std::max(acceleration, std::abs(s.joints[k].setpoint_acceleration) / l.acceleration);
      true_velocity = std::max(true_velocity, std::abs(qd[j]) / l.velocity);
    }
  }
};

// What one Cartesian move did, cycle by cycle.
struct Motion {
  bool finished = false;
  int cycles = 0;
  double at_p = 0;  // max distance of the true tool point from the line, m
  JointShares shares;
  double min_q5 = INFINITY;
  double tool_speed = 0;                          // max speed of the setpoint's tool point, m/s
  double speed_at_min_q5 = 0;                     // its speed where |q5| was smallest
  Eigen::Vector3d end = Eigen::Vector3d::Zero();  // the true tool point at rest after the move
};

// Sends c (expected accepted) and cycles until the motion is finished, then settles `settle`
// cycles; a, b: the commanded line (AT_P).
Motion run_move(Arm& arm, const Command& c, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                int settle = 50) {
  const kin::Model& m = arm.controller.config().robot;
  Motion r;
  const CommandAck ack = arm.send(c);
  EXPECT_TRUE(ack.accepted()) << describe(ack, arm.controller.info());
  if (!ack.accepted()) return r;
  Eigen::Vector3d last = tool(m, arm.setpoint()).p;
  const auto sample = [&] {
    const Eigen::Vector3d p = tool(m, arm.setpoint()).p;
    const double speed = (p - last).norm() / arm.controller.period();
    r.tool_speed = std::max(r.tool_speed, speed);
    last = p;
    const Status& s = arm.controller.status();
    r.shares.sample(arm);
    if (m.nq >= 6 && std::abs(s.joints[4].setpoint_position) < r.min_q5) {
      r.min_q5 = std::abs(s.joints[4].setpoint_position);
      r.speed_at_min_q5 = speed;
    }
    r.at_p = std::max(r.at_p, distance_to_segment(tool(m, arm.truth()).p, a, b));
  };
  for (; r.cycles < 20000; ++r.cycles) {
    arm.cycle();
    sample();
    bool done = false;
    for (const Event& e : arm.events)
      done = done || (e.kind == EventKind::kMotionFinished && e.command_id == ack.id);
    if (done) {
      r.finished = true;
      break;
    }
    if (arm.controller.state() != ControllerState::kActive) break;
  }
  for (int k = 0; k < settle; ++k) {
    arm.cycle();
    sample();
  }
  r.end = tool(m, arm.truth()).p;
  return r;
}

// The PUMA 560 enabled and moved (joint space) to q.
void enable_at(Arm& arm, const VectorJ& q) {
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  ASSERT_TRUE(arm.send(arm.move_to(q)).accepted());
  ASSERT_TRUE(
      arm.run_until([&] { return arm.controller.status().motion == MotionState::kIdle; }, 5000));
  for (int k = 0; k < 100; ++k) arm.cycle();
}

VectorJ joints(std::initializer_list<double> v) {
  VectorJ q(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

const VectorJ kPumaStart = joints({0.2, -0.5, 0.6, 0.1, 0.7, 0.2});

TEST(ControllerCartesian, LineOnThePumaIsFollowedInTheTrueAnglesAtEverySpeed) {
  for (double scale : {0.1, 0.5, 1.0}) {
    Arm arm("puma560");
    enable_at(arm, kPumaStart);
    const kin::Model& m = arm.controller.config().robot;
    const Eigen::Vector3d a = tool(m, arm.truth()).p;
    const Eigen::Vector3d b = a + Eigen::Vector3d(0.15, 0.2, -0.1);
    const Motion r = run_move(arm, linear(arm, b, scale), a, b);
    ASSERT_TRUE(r.finished) << scale;
    std::printf(
        "[figure] puma560 line 0.269 m at %3.0f %%: AT_P %.4f mm, end %.4f mm, %d cycles, "
        "max joint velocity %.1f %% / acceleration %.1f %% of the limit (setpoint), "
        "true velocity %.1f %%\n",
        scale * 100, r.at_p * 1e3, (r.end - b).norm() * 1e3, r.cycles, r.shares.velocity * 100,
        r.shares.acceleration * 100, r.shares.true_velocity * 100);
    EXPECT_LE(r.shares.velocity, scale * 1.0 + 1e-9);
    EXPECT_LE(r.shares.acceleration, scale * 1.0 + 1e-9);
    EXPECT_LT((r.end - b).norm(), 1e-3);
    if (scale <= 0.5) {
      EXPECT_LT(r.at_p, 1e-4) << "ISO 9283 AT_P below 0.1 mm at " << scale;
    }
  }
}

// The PUMA enabled with its wrist bent, and a line from its tool point there to where `opens`
// more of joint 3 would take it (orientation kept). kPastWrist: q5 = 0.4 rad, 0.6 rad: half way
// the line passes q5 ≈ 0.04 rad; kIntoWrist: q5 = 0.155 rad, 0.3 rad: q5 ≈ 0.04 rad near its end.
struct WristLine {
  VectorJ q0;
  double opens;
};
const WristLine kPastWrist{joints({0.0, -0.6, 0.2, 0.1, 0.4, 0.0}), 0.6};
const WristLine kIntoWrist{joints({0.0, -0.6, 0.5, 0.26, 0.155, 0.0}), 0.3};
std::pair<Eigen::Vector3d, Eigen::Vector3d> near_wrist_singularity(Arm& arm, const WristLine& w) {
  enable_at(arm, w.q0);
  const kin::Model& m = arm.controller.config().robot;
  VectorJ q1 = w.q0;
  q1[2] += w.opens;
  return {tool(m, arm.truth()).p, tool(m, q1).p};
}

// YG-1 on a line (its closed form, the wrist's pitch and roll held): the true tool point keeps
// to the line, and the setpoint's pitch q2 + q3 + q4 and roll q5 stay where they started.
TEST(ControllerCartesian, Yg1LineByItsClosedFormHoldsTheWrist) {
  Arm arm("yg1");
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  ASSERT_TRUE(arm.send(arm.move_to(joints({0.4, 0.3, -0.2, 0.3, -0.5}))).accepted());
  ASSERT_TRUE(
      arm.run_until([&] { return arm.controller.status().motion == MotionState::kIdle; }, 5000));
  for (int k = 0; k < 100; ++k) arm.cycle();
  const kin::Model& m = arm.controller.config().robot;
  const VectorJ q0 = arm.setpoint();
  const Eigen::Vector3d a = tool(m, arm.truth()).p, b = a + Eigen::Vector3d(0.1, -0.15, 0.05);
  double pitch = 0, roll = 0;
  Command c = linear(arm, b);
  const CommandAck ack = arm.send(c);
  ASSERT_TRUE(ack.accepted()) << describe(ack, arm.controller.info());
  double at_p = 0;
  bool finished = false;
  std::size_t allocations = 0;
  for (int k = 0; k < 5000 && !finished; ++k) {
    {
      test::AllocationCounter counter;
      arm.controller.cycle(arm.rig.now_ns());
      allocations += counter.count();
    }
    arm.rig.step(arm.controller.period());
    arm.drain();
    const VectorJ q = arm.setpoint();
    pitch = std::max(pitch, std::abs(q[1] + q[2] + q[3] - (q0[1] + q0[2] + q0[3])));
    roll = std::max(roll, std::abs(q[4] - q0[4]));
    at_p = std::max(at_p, distance_to_segment(tool(m, arm.truth()).p, a, b));
    for (const Event& e : arm.events)
      finished = finished || (e.kind == EventKind::kMotionFinished && e.command_id == ack.id);
  }
  ASSERT_TRUE(finished);
  std::printf(
      "[figure] yg1 line 0.187 m (closed form, wrist held): AT_P %.4f mm (true), pitch "
      "moved %.1e rad, roll %.1e rad (setpoint)\n",
      at_p * 1e3, pitch, roll);
  EXPECT_LT(at_p, 0.1e-3);
  EXPECT_LT(pitch, 1e-9);
  EXPECT_LT(roll, 1e-9);
  EXPECT_GT(arm.controller.status().loop.cartesian_plans_taken, 0u);
  if (test::allocation_counting_available()) {
    EXPECT_EQ(allocations, 0u);
  }
}

TEST(ControllerCartesian, LineNearAWristSingularitySlowsTheJointsNotPastTheirLimits) {
  // The tool asks 0.25 m/s: it runs at that at both ends, and slows where the wrist joints
  // demand it — only there (speed zones along the one segment).
  Arm arm("puma560");
  const auto [a, b] = near_wrist_singularity(arm, kPastWrist);
  constexpr double kAsked = 0.25;
  Command c = linear(arm, b);
  c.cartesian.max_speed = kAsked;
  const Motion r = run_move(arm, c, a, b);
  ASSERT_TRUE(r.finished);
  std::printf(
      "[figure] puma560 line near the wrist singularity (min |q5| %.4f rad), tool asked "
      "%.2f m/s: %d cycles, tool at most %.3f m/s, %.3f m/s at min |q5|, max joint "
      "velocity %.1f %% / acceleration %.1f %% (setpoint), true %.1f %%, AT_P %.4f mm\n",
      r.min_q5, kAsked, r.cycles, r.tool_speed, r.speed_at_min_q5, r.shares.velocity * 100,
      r.shares.acceleration * 100, r.shares.true_velocity * 100, r.at_p * 1e3);
  EXPECT_LT(r.min_q5, 0.05);
  EXPECT_GT(r.tool_speed, 0.95 * kAsked) << "at the asked speed away from the singularity";
  EXPECT_LT(r.speed_at_min_q5, 0.3 * kAsked) << "the wrist joints, not the tool, bound it there";
  EXPECT_LE(r.shares.velocity, 1.0);
  EXPECT_LE(r.shares.acceleration, 1.0);
  EXPECT_LT(r.shares.true_velocity, 1.05) << "no spike in the rig's joints either";
  EXPECT_LT(r.at_p, 0.1e-3);
}

// ISO 9283's cube: corners C1 and C7 of a 0.3 m cube in the PUMA's workspace, the move along
// the diagonal over 80 % of its length (P1 → P5 of the standard's test plane), 5 cycles; AP =
// distance of the attained barycentre from the commanded pose, RP = mean + 3 σ of the attained
// poses' distances from their barycentre.
TEST(ControllerCartesian, CubeDiagonalCornersAccuracyAndRepeatability) {
  for (double scale : {0.1, 0.5, 1.0}) {
    Arm arm("puma560");
    enable_at(arm, kPumaStart);
    const kin::Model& m = arm.controller.config().robot;
    const Eigen::Vector3d centre(0.45, 0.25, -0.05);
    const Eigen::Vector3d half_diagonal = 0.8 * 0.5 * Eigen::Vector3d(0.3, 0.3, 0.3);
    const Eigen::Vector3d p1 = centre - half_diagonal, p5 = centre + half_diagonal;
    // To P1 first (a line from wherever the arm stands).
    ASSERT_TRUE(run_move(arm, linear(arm, p1, 0.5), tool(m, arm.truth()).p, p1).finished);
    std::vector<Eigen::Vector3d> at_p5, at_p1;
    double at_p = 0;
    for (int cycle = 0; cycle < 5; ++cycle) {
      const Motion out = run_move(arm, linear(arm, p5, scale), p1, p5);
      ASSERT_TRUE(out.finished);
      at_p5.push_back(out.end);
      const Motion back = run_move(arm, linear(arm, p1, scale), p5, p1);
      ASSERT_TRUE(back.finished);
      at_p1.push_back(back.end);
      at_p = std::max({at_p, out.at_p, back.at_p});
      EXPECT_LE(std::max(out.shares.velocity, back.shares.velocity), scale + 1e-9);
      EXPECT_LE(std::max(out.shares.acceleration, back.shares.acceleration), scale + 1e-9);
    }
    const auto ap_rp = [](const std::vector<Eigen::Vector3d>& poses, const Eigen::Vector3d& cmd) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto& p : poses) mean += p;
      mean /= static_cast<double>(poses.size());
      double l = 0, l2 = 0;
      for (const auto& p : poses) l += (p - mean).norm();
      l /= static_cast<double>(poses.size());
      for (const auto& p : poses) l2 += std::pow((p - mean).norm() - l, 2);
      const double s = std::sqrt(l2 / static_cast<double>(poses.size() - 1));
      return std::pair<double, double>{(mean - cmd).norm(), l + 3 * s};
    };
    const auto [ap5, rp5] = ap_rp(at_p5, p5);
    const auto [ap1, rp1] = ap_rp(at_p1, p1);
    std::printf(
        "[figure] puma560 cube diagonal %.3f m at %3.0f %%: AT_P %.4f mm; AP %.4f / %.4f "
        "mm, RP %.5f / %.5f mm (P5 / P1)\n",
        (p5 - p1).norm(), scale * 100, at_p * 1e3, ap5 * 1e3, ap1 * 1e3, rp5 * 1e3, rp1 * 1e3);
    EXPECT_LT(std::max(ap5, ap1), 1e-3);
    EXPECT_LT(std::max(rp5, rp1), 1e-4);
  }
}

// A refused Cartesian move: its ack and sentence; the arm stays where it is (true angles).
void expect_refused_and_still(Arm& arm, const Command& c, control::cartesian::Result why,
                              const std::string& words) {
  const VectorJ before = arm.truth(), setpoint = arm.setpoint();
  const CommandAck a = arm.send(c);
  EXPECT_EQ(a.code, AckCode::kCartesianRefused);
  EXPECT_EQ(a.detail, static_cast<std::uint8_t>(why));
  const std::string sentence = describe(a, arm.controller.info());
  EXPECT_NE(sentence.find(words), std::string::npos) << sentence;
  std::printf("[refused] %s\n", sentence.c_str());
  for (int k = 0; k < 100; ++k) arm.cycle();
  EXPECT_LT((arm.truth() - before).cwiseAbs().maxCoeff(), 1e-5) << "nothing moves";
  EXPECT_EQ((arm.setpoint() - setpoint).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(arm.controller.status().motion, MotionState::kIdle);
}

TEST(ControllerCartesian, MovesThatCannotBeDoneAreRefusedBeforeMotion) {
  using control::cartesian::Result;
  Arm arm("puma560");
  enable_at(arm, kPumaStart);
  expect_refused_and_still(arm, linear(arm, {1.2, 0.3, 0.2}), Result::kUnreachable,
                           "the end pose (1.2, 0.3, 0.2) m is out of reach");
}

TEST(ControllerCartesian, ALineThroughTheBaseAxisIsRefused) {
  using control::cartesian::Result;
  // At q1 = 0 the wrist centre lies in y = d3; to the other side of the base it crosses the
  // cylinder of radius d3 about joint 1's axis above the shoulder.
  Arm arm("puma560");
  enable_at(arm, joints({0.0, -1.4, 0.3, 0.0, 0.8, 0.0}));
  const Eigen::Vector3d a = tool(arm.controller.config().robot, arm.truth()).p;
  expect_refused_and_still(arm, linear(arm, {-a.x(), 0.15005, a.z()}), Result::kSingularity,
                           "base axis singularity");
}

TEST(ControllerCartesian, ALineLeavingTheWorkspaceMidWayIsRefused) {
  using control::cartesian::Result;
  Arm arm("puma560");
  // Behind the base: joint 1 would pass its 160° limit between two poses it reaches.
  enable_at(arm, joints({2.3, -0.4, 0.5, 0.0, 0.6, 0.0}));
  const kin::Model& m = arm.controller.config().robot;
  const Eigen::Vector3d here = tool(m, arm.truth()).p;
  ASSERT_TRUE(run_move(arm, linear(arm, {-0.5, 0.35, here.z()}, 0.5), here, {-0.5, 0.35, here.z()})
                  .finished);
  expect_refused_and_still(arm, linear(arm, {-0.5, -0.35, here.z()}), Result::kJointLimit,
                           "joint 1 (j1) leaves its range at point");
}

// The robot file's tool limits (tool: limits:) bound a move that asks nothing; a command may
// ask less, and asking more is refused with the file's key.
TEST(ControllerCartesian, TheFilesToolLimitsBoundEveryMoveAndACommandMayNotAskMore) {
  using control::cartesian::Result;
  const std::string file = "/tmp/cartesian_tool_limits_" + std::to_string(getpid()) + ".yaml";
  {
    std::string text = file_text(robot_file("puma560"));
    const std::string from = "limits: {speed: 0.5, acceleration: 2, jerk: 20, ";
    ASSERT_NE(text.find(from), std::string::npos);
    text.replace(text.find(from), from.size(), "limits: {speed: 0.1, acceleration: 0.5, ");
    std::ofstream(file) << text;
  }
  Arm arm(file);
  std::remove(file.c_str());
  enable_at(arm, kPumaStart);
  const kin::Model& m = arm.controller.config().robot;
  EXPECT_DOUBLE_EQ(m.tool_limits.speed, 0.1);
  EXPECT_DOUBLE_EQ(m.tool_limits.acceleration, 0.5);
  const Eigen::Vector3d a = tool(m, arm.truth()).p, b = a + Eigen::Vector3d(0.12, 0.1, -0.05);
  double fastest = 0;
  Eigen::Vector3d last = tool(m, arm.setpoint()).p;
  const CommandAck ack = arm.send(linear(arm, b));
  ASSERT_TRUE(ack.accepted()) << describe(ack, arm.controller.info());
  bool finished = false;
  for (int k = 0; k < 5000 && !finished; ++k) {
    arm.cycle();
    const Eigen::Vector3d p = tool(m, arm.setpoint()).p;
    fastest = std::max(fastest, (p - last).norm() / arm.controller.period());
    last = p;
    for (const Event& e : arm.events)
      finished = finished || (e.kind == EventKind::kMotionFinished && e.command_id == ack.id);
  }
  ASSERT_TRUE(finished);
  std::printf("[figure] tool.limits.speed 0.1 m/s: fastest setpoint %.4f m/s\n", fastest);
  EXPECT_LT(fastest, 0.1 * 1.001);
  EXPECT_GT(fastest, 0.1 * 0.95);  // the line is long enough to reach it
  Command slower = linear(arm, a);
  slower.cartesian.max_speed = 0.05;
  EXPECT_TRUE(arm.send(slower).accepted());
  ASSERT_TRUE(
      arm.run_until([&] { return arm.controller.status().motion == MotionState::kIdle; }, 10000));
  for (int k = 0; k < 250; ++k) arm.cycle();  // the true arm settles
  Command faster = linear(arm, b);
  faster.cartesian.max_speed = 0.2;
  expect_refused_and_still(arm, faster, Result::kToolLimit,
                           "the command's max_speed 0.2 m/s is above the tool's limit 0.1 m/s "
                           "(tool.limits.speed in the robot file)");
  faster.cartesian.max_speed = 0;
  faster.cartesian.max_acceleration = 0.6;
  expect_refused_and_still(arm, faster, Result::kToolLimit, "max_acceleration 0.6 m/s^2");
}

// A 0.29 m line on the PUMA stopped at 30 % by `stop` (a command, or a fault brought about):
// the true tool point's largest distance from the line until `at_rest`, and where it rests.
struct StoppedLine {
  bool stopped = false;
  double off_line = 0;       // m, while braking (true)
  double short_of_end = 0;   // m, at rest
  double rest_off_line = 0;  // m, at rest
};
template <class AtRest>
StoppedLine stop_line_part_way(Arm& arm, const std::function<void()>& stop, AtRest at_rest) {
  StoppedLine r;
  enable_at(arm, kPumaStart);
  const kin::Model& m = arm.controller.config().robot;
  const Eigen::Vector3d a = tool(m, arm.truth()).p, b = a + Eigen::Vector3d(0.2, 0.2, 0.05);
  EXPECT_TRUE(arm.send(linear(arm, b)).accepted());
  EXPECT_TRUE(arm.run_until(
      [&] {
        const Status& s = arm.controller.status();
        return s.trajectory_time > 0.3 * s.trajectory_duration;
      },
      2000));
  stop();
  r.stopped = arm.run_until(
      [&] {
        r.off_line = std::max(r.off_line, distance_to_segment(tool(m, arm.truth()).p, a, b));
        return at_rest();
      },
      3000);
  for (int k = 0; k < 100; ++k) arm.cycle();
  const Eigen::Vector3d end = tool(m, arm.truth()).p;
  r.short_of_end = (b - end).norm();
  r.rest_off_line = distance_to_segment(end, a, b);
  return r;
}

TEST(ControllerCartesian, AStopPartWayEndsOnTheLine) {
  Arm arm("puma560");
  const StoppedLine r = stop_line_part_way(
      arm, [&] { EXPECT_TRUE(arm.send(arm.kind(CommandKind::kStop)).accepted()); },
      [&] {
        return arm.controller.state() == ControllerState::kActive &&
               arm.controller.status().motion == MotionState::kIdle;
      });
  std::printf(
      "[figure] puma560 stop part-way: at rest %.1f mm before the end, %.4f mm off the "
      "line (true)\n",
      r.short_of_end * 1e3, r.off_line * 1e3);
  ASSERT_TRUE(r.stopped);
  EXPECT_GT(r.short_of_end, 0.01) << "stopped short of the end";
  EXPECT_LT(r.off_line, 1e-4);
  EXPECT_LT(r.rest_off_line, 1e-4);
}

// A fault part-way (the operator's quick stop: category 1 on the path, as the defaults react to
// a following error, a limit, a drive fault or communication): the tool brakes on its line in
// the rig's true pose, then the drives are switched off with the arm at rest there.
TEST(ControllerCartesian, AFaultPartWayStopsOnTheLineThenPowersOff) {
  Arm arm("puma560");
  const auto powered_off = [&] {
    const Status& st = arm.controller.status();
    for (int k = 0; k < st.dofs; ++k)
      if (st.motors[static_cast<std::size_t>(k)].drive_state ==
          static_cast<std::uint8_t>(cia402::PowerState::kOperationEnabled))
        return false;
    return true;
  };
  const StoppedLine r = stop_line_part_way(
      arm,
      [&] {
        Command qs = arm.kind(CommandKind::kQuickStop);
        qs.id = ++arm.next_id;
        arm.controller.submit(qs);
      },
      [&] {
        return arm.controller.state() == ControllerState::kFault &&
               arm.controller.status().motion == MotionState::kIdle && powered_off();
      });
  bool fault = false, on_path = false;
  for (const Event& e : arm.events) {
    if (e.kind != EventKind::kFault) continue;
    fault = true;
    on_path = e.path && e.category == 1;
  }
  std::printf(
      "[figure] puma560 quick stop at 30 %% of a 0.29 m line: at rest %.1f mm before the "
      "end, %.4f mm off the line (true), drives off\n",
      r.short_of_end * 1e3, r.off_line * 1e3);
  ASSERT_TRUE(r.stopped);
  EXPECT_TRUE(fault);
  EXPECT_TRUE(on_path) << "category 1 on the path";
  EXPECT_GT(r.short_of_end, 0.01) << "stopped short of the end";
  EXPECT_LT(r.off_line, 1e-4);
  EXPECT_LT(r.rest_off_line, 1e-4);
}

// Two lines A then B (B sent while A runs) with A's blend radius: what the tool did.
struct CornerRun {
  bool finished_a = false, finished_b = false, a_before_b = false;
  bool stopped_a = false, stopped_b = false;  // their motion_stopped events
  double blend = -1;                          // the ack's value: the zone taken
  std::string said;                           // and its sentence
  double min_speed = INFINITY;   // the setpoint tool speed between A's middle and B's middle
  double off_polyline = 0;       // the true tool point's largest distance from the two lines
  double corner_gap = INFINITY;  // its least distance from the corner
  JointShares shares;
  int blend_from = -1, blend_to = -1;  // the cycles the true tool point is 1 mm off both lines
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
  double end_off = 0;                  // where it came to rest: its distance from the two lines
  std::vector<Eigen::Vector3d> trace;  // the true tool point, every cycle
};

CornerRun corner(Arm& arm, double radius, int stop_after = -1) {
  const kin::Model& m = arm.controller.config().robot;
  CornerRun r;
  const Eigen::Vector3d p0 = tool(m, arm.truth()).p;
  const Eigen::Vector3d p1 = p0 + Eigen::Vector3d(0.15, 0, 0),
                        p2 = p1 + Eigen::Vector3d(0, 0.15, 0);
  Command a = linear(arm, p1);
  a.cartesian.blend_radius = radius;
  const CommandAck aa = arm.send(a);
  EXPECT_TRUE(aa.accepted()) << describe(aa, arm.controller.info());
  const CommandAck ab = arm.send(linear(arm, p2));
  EXPECT_TRUE(ab.accepted()) << describe(ab, arm.controller.info());
  r.blend = ab.value;
  r.said = describe(ab, arm.controller.info());
  Eigen::Vector3d last = tool(m, arm.setpoint()).p;
  for (int k = 0; k < 5000; ++k) {
    if (k == stop_after) {
      EXPECT_TRUE(arm.send(arm.kind(CommandKind::kStop)).accepted());
    }
    arm.cycle();
    const Eigen::Vector3d sp = tool(m, arm.setpoint()).p, p = tool(m, arm.truth()).p;
    const double speed = (sp - last).norm() / arm.controller.period();
    last = sp;
    // Between A's middle and B's middle the tool never comes to rest with a blend.
    if ((sp - p0).x() > 0.075 && (sp - p1).y() < 0.075 && !r.finished_b)
      r.min_speed = std::min(r.min_speed, speed);
    r.trace.push_back(p);
    const double off = std::min(distance_to_segment(p, p0, p1), distance_to_segment(p, p1, p2));
    r.off_polyline = std::max(r.off_polyline, off);
    if (off > 1e-3) {
      if (r.blend_from < 0) r.blend_from = k;
      r.blend_to = k;
    }
    r.corner_gap = std::min(r.corner_gap, (p - p1).norm());
    const Status& st = arm.controller.status();
    r.shares.sample(arm);
    for (const Event& e : arm.events) {
      if (e.kind == EventKind::kMotionStopped) {
        r.stopped_a = r.stopped_a || e.command_id == aa.id;
        r.stopped_b = r.stopped_b || e.command_id == ab.id;
      }
      if (e.kind != EventKind::kMotionFinished) continue;
      if (e.command_id == aa.id) r.finished_a = true;
      if (e.command_id == ab.id) {
        r.a_before_b = r.finished_a;
        r.finished_b = true;
      }
    }
    arm.events.clear();
    if (r.finished_b ||
        (stop_after >= 0 && k > stop_after && arm.controller.state() == ControllerState::kActive &&
         st.motion == MotionState::kIdle))
      break;
  }
  for (int k = 0; k < 100; ++k) arm.cycle();
  r.end = tool(m, arm.truth()).p;
  r.end_off = std::min(distance_to_segment(r.end, p0, p1), distance_to_segment(r.end, p1, p2));
  return r;
}

// A move sent while one runs starts from its end; with the first one's blend radius it is
// blended in without stopping, the corner cut by about the radius, every joint in its limits.
TEST(ControllerCartesian, AMoveSentWhileOneRunsFollowsItAndBlendsThroughItsZone) {
  Arm sharp("puma560");
  enable_at(sharp, kPumaStart);
  const CornerRun exact = corner(sharp, 0.0);
  Arm round("puma560");
  enable_at(round, kPumaStart);
  const CornerRun blended = corner(round, 0.03);
  std::printf(
      "[figure] puma560 two 0.15 m lines at 90 deg: no zone: min speed %.4f m/s, corner "
      "passed at %.4f mm; zone 0.03 m (taken %.3f m): min speed %.3f m/s, corner cut by "
      "%.2f mm, %.4f mm at most off the lines (true), joints at most %.1f %% velocity / "
      "%.1f %% acceleration\n",
      exact.min_speed, exact.corner_gap * 1e3, blended.blend, blended.min_speed,
      blended.corner_gap * 1e3, blended.off_polyline * 1e3, blended.shares.velocity * 100,
      blended.shares.acceleration * 100);
  EXPECT_TRUE(exact.finished_a && exact.finished_b && exact.a_before_b);
  EXPECT_NE(exact.said.find("accepted: next after move "), std::string::npos) << exact.said;
  EXPECT_NE(exact.said.find(", from its end"), std::string::npos) << exact.said;
  EXPECT_NE(blended.said.find(", blended in 0.03 m before its end"), std::string::npos)
      << blended.said;
  EXPECT_EQ(exact.blend, 0.0);
  EXPECT_LT(exact.min_speed, 1e-3) << "without a zone it stops at the corner";
  EXPECT_LT(exact.corner_gap, 1e-4);
  EXPECT_TRUE(blended.finished_a && blended.finished_b && blended.a_before_b);
  EXPECT_GT(blended.blend, 0.0);
  EXPECT_LE(blended.blend, 0.03);
  EXPECT_GT(blended.min_speed, 0.05) << "blended: it never stops";
  EXPECT_GT(blended.corner_gap, 0.2 * blended.blend) << "the corner is cut";
  EXPECT_LT(blended.corner_gap, blended.blend);
  EXPECT_LE(blended.shares.velocity, 1.0);
  EXPECT_LE(blended.shares.acceleration, 1.0);
  EXPECT_LT((blended.end - exact.end).norm(), 1e-4) << "both end at B's end";
}

// A stop in the middle of the blend (found by a run through it): both profiles brake on
// themselves, so the tool comes to rest on the path the run through it took (the blend curve,
// or B's line if A's part was done), short of B's end.
TEST(ControllerCartesian, AStopDuringABlendEndsOnIt) {
  Arm probe("puma560");
  enable_at(probe, kPumaStart);
  const CornerRun whole = corner(probe, 0.03);
  ASSERT_TRUE(whole.finished_b);
  ASSERT_GT(whole.blend_to, whole.blend_from);
  Arm arm("puma560");
  enable_at(arm, kPumaStart);
  const CornerRun r = corner(arm, 0.03, (whole.blend_from + whole.blend_to) / 2);
  double off_path = INFINITY;
  for (std::size_t k = 0; k + 1 < whole.trace.size(); ++k)
    off_path = std::min(off_path, distance_to_segment(r.end, whole.trace[k], whole.trace[k + 1]));
  std::printf(
      "[figure] puma560 stop in the middle of a 0.03 m blend (cycles %d..%d): at rest "
      "%.4f mm from the blended path, %.1f mm short of the end\n",
      whole.blend_from, whole.blend_to, off_path * 1e3, (whole.end - r.end).norm() * 1e3);
  EXPECT_FALSE(r.finished_b);
  EXPECT_TRUE(r.stopped_a && r.stopped_b) << "each move's end is said: motion_stopped";
  EXPECT_FALSE(whole.stopped_a || whole.stopped_b);
  EXPECT_LT(off_path, 1e-4);
  EXPECT_GT((whole.end - r.end).norm(), 0.05);
  EXPECT_EQ(arm.controller.state(), ControllerState::kActive);
}

// The command port plans a Cartesian move before the loop takes it (Controller::submit): the
// cycle that takes it copies the plan. A second move submitted while the first's plan is still
// in flight is planned by the loop itself, and both run as planned.
TEST(ControllerCartesian, MovesArePlannedOffTheLoopAndTheLoopPlansWhatThePortCouldNot) {
  Arm arm("puma560");
  enable_at(arm, kPumaStart);
  const kin::Model& m = arm.controller.config().robot;
  const LoopStats before = arm.controller.status().loop;
  const Eigen::Vector3d p0 = tool(m, arm.truth()).p;
  ASSERT_TRUE(run_move(arm, linear(arm, p0 + Eigen::Vector3d(0.1, 0, 0)), p0, p0).finished);
  LoopStats l = arm.controller.status().loop;
  EXPECT_EQ(l.cartesian_plans_taken - before.cartesian_plans_taken, 1u);
  EXPECT_EQ(l.cartesian_plans_in_loop - before.cartesian_plans_in_loop, 0u);
  // Two at once, before any cycle: the first is planned on the port, the second by the loop
  // (the port's one plan was still in flight), behind the first.
  Command a = linear(arm, p0 + Eigen::Vector3d(0.1, 0.1, 0)), b = linear(arm, p0);
  a.id = 701;
  a.cartesian.blend_radius = 0.02;
  b.id = 702;
  ASSERT_FALSE(arm.controller.submit(a).has_value());
  ASSERT_FALSE(arm.controller.submit(b).has_value());
  bool finished = false;
  for (int k = 0; k < 3000 && !finished; ++k) {
    arm.cycle();
    for (const Event& e : arm.events)
      finished = finished || (e.kind == EventKind::kMotionFinished && e.command_id == 702);
  }
  ASSERT_TRUE(finished);
  for (const CommandAck& k : arm.acks)
    if (k.id == 701 || k.id == 702) {
      EXPECT_TRUE(k.accepted()) << describe(k, arm.controller.info());
    }
  const LoopStats after = arm.controller.status().loop;
  EXPECT_EQ(after.cartesian_plans_taken - l.cartesian_plans_taken, 1u);
  EXPECT_EQ(after.cartesian_plans_in_loop - l.cartesian_plans_in_loop, 1u);
  for (int k = 0; k < 100; ++k) arm.cycle();
  EXPECT_LT((tool(m, arm.truth()).p - p0).norm(), 1e-4) << "back where it started";
}

// What a Cartesian jog did, sampled every cycle in the rig's true joint angles.
struct JogRun {
  double off_line = 0;    // the true tool point's distance from the jog's line, m
  double turned = 0;      // the true tool's orientation change, rad
  double tool_speed = 0;  // the setpoint tool point's, m/s
  JointShares shares;
  double margin = INFINITY;   // the true joints' least distance from their range's ends, rad
  bool back_at_rest = false;  // kActive and idle after it
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), end = Eigen::Vector3d::Zero();
};

// Jogs c for `cycles` cycles, renewed every 10, then lets go (the deadman stops it) and waits
// for rest. The line: through the start along `direction` (base frame; zero: not measured).
JogRun jog(Arm& arm, Command c, int cycles, const Eigen::Vector3d& direction) {
  const kin::Model& m = arm.controller.config().robot;
  JogRun r;
  const Pose start = tool(m, arm.truth());
  r.start = start.p;
  Eigen::Vector3d last = tool(m, arm.setpoint()).p;
  const auto sample = [&] {
    const Pose now = tool(m, arm.truth());
    if (direction.norm() > 0) {
      const Eigen::Vector3d d = now.p - start.p, u = direction.normalized();
      r.off_line = std::max(r.off_line, (d - d.dot(u) * u).norm());
    }
    r.turned = std::max(r.turned, Eigen::AngleAxisd(start.R.transpose() * now.R).angle());
    const Eigen::Vector3d p = tool(m, arm.setpoint()).p;
    r.tool_speed = std::max(r.tool_speed, (p - last).norm() / arm.controller.period());
    last = p;
    r.shares.sample(arm);
    const VectorJ q = arm.truth();
    for (int j = 0; j < m.nq; ++j) {
      const kin::JointLimits& l = m.joints[static_cast<std::size_t>(j)].limits;
      r.margin = std::min({r.margin, q[j] - l.position_min, l.position_max - q[j]});
    }
  };
  for (int k = 0; k < cycles; k += 10) {
    const CommandAck a = arm.send(c);
    if (k == 0) {
      EXPECT_TRUE(a.accepted()) << describe(a, arm.controller.info());
    }
    if (!a.accepted()) break;  // braked (a joint's range, the IK): renewals are refused
    last = tool(m, arm.setpoint()).p;
    for (int i = 0; i < 9; ++i) {
      arm.cycle();
      sample();
    }
  }
  r.back_at_rest = arm.run_until(
      [&] {
        sample();
        return arm.controller.state() == ControllerState::kActive &&
               arm.controller.status().motion == MotionState::kIdle;
      },
      2000);
  for (int k = 0; k < 100; ++k) {
    arm.cycle();
    sample();
  }
  r.end = tool(m, arm.truth()).p;
  return r;
}

Command twist(const Arm& arm, std::array<double, 6> w,
              CartesianFrame frame = CartesianFrame::kBase) {
  Command c = arm.kind(CommandKind::kJogCartesian);
  c.cartesian.twist = w;
  c.cartesian.frame = frame;
  return c;
}

// jog --cartesian: the tool point runs on its line at the twist, its orientation kept, every
// joint within its limits; let go, it stops on the line (the deadman).
TEST(ControllerCartesian, CartesianJogRunsTheToolOnItsLineAndStopsOnItWhenLetGo) {
  Arm arm("puma560");
  enable_at(arm, kPumaStart);
  const JogRun r = jog(arm, twist(arm, {0.08, -0.05, 0.03, 0, 0, 0}), 500, {0.08, -0.05, 0.03});
  const double v = Eigen::Vector3d(0.08, -0.05, 0.03).norm();
  std::printf(
      "[figure] puma560 Cartesian jog at %.4f m/s for 2 s: %.1f mm travelled, %.4f mm "
      "off the line, turned %.2e rad (true); tool at most %.4f m/s; joints at most "
      "%.1f %% of velocity, %.1f %% of acceleration\n",
      v, (r.end - r.start).norm() * 1e3, r.off_line * 1e3, r.turned, r.tool_speed,
      r.shares.velocity * 100, r.shares.acceleration * 100);
  EXPECT_TRUE(r.back_at_rest);
  EXPECT_NEAR(r.tool_speed, v, 0.01 * v);
  EXPECT_GT((r.end - r.start).norm(), 1.5 * v) << "2 s at the twist, less the ramps";
  EXPECT_LT(r.off_line, 1e-4);
  EXPECT_LT(r.turned, 5e-4);
  EXPECT_LE(r.shares.velocity, 1.0);
  EXPECT_LE(r.shares.acceleration, 1.0);
}

// --frame tool: the twist turns with the tool; a pure rotation about the tool's z keeps the
// tool point where it is.
TEST(ControllerCartesian, ToolFrameJogFollowsTheToolsAxes) {
  Arm arm("puma560");
  enable_at(arm, kPumaStart);
  const kin::Model& m = arm.controller.config().robot;
  const Eigen::Matrix3d R0 = tool(m, arm.truth()).R;
  const JogRun along =
      jog(arm, twist(arm, {0, 0, 0.05, 0, 0, 0}, CartesianFrame::kTool), 250, R0.col(2));
  const Eigen::Vector3d moved = along.end - along.start;
  std::printf("[figure] puma560 tool-frame jog along z_tool: %.1f mm, %.4f mm off z_tool\n",
              moved.norm() * 1e3, along.off_line * 1e3);
  EXPECT_GT(moved.dot(R0.col(2)), 0.03);
  EXPECT_LT(along.off_line, 1e-4);
  const JogRun spin = jog(arm, twist(arm, {0, 0, 0, 0, 0, 0.5}, CartesianFrame::kTool), 250, {});
  std::printf(
      "[figure] puma560 tool-frame jog about z_tool: turned %.3f rad, the point moved "
      "%.4f mm\n",
      spin.turned, (spin.end - spin.start).norm() * 1e3);
  EXPECT_GT(spin.turned, 0.3);
  EXPECT_LT((spin.end - spin.start).norm(), 1e-4);
}

// Towards the end of joint 1's range (its true angle): the jog brakes joint by joint in time,
// and the arm is back at rest, active, inside every range.
TEST(ControllerCartesian, CartesianJogBrakesBeforeAJointsRangeEnds) {
  Arm arm("puma560");
  enable_at(arm, joints({2.6, -0.5, 0.6, 0.0, 0.7, 0.0}));  // j1's range ends at 2.79 rad
  const kin::Model& m = arm.controller.config().robot;
  const Eigen::Vector3d p = tool(m, arm.truth()).p;
  // The tool point around joint 1's axis, towards +q1.
  const Eigen::Vector3d around = Eigen::Vector3d::UnitZ().cross(Eigen::Vector3d(p.x(), p.y(), 0));
  const Eigen::Vector3d w = 0.4 * around.normalized();
  const JogRun r = jog(arm, twist(arm, {w.x(), w.y(), w.z(), 0, 0, 0}), 1000, {});
  std::printf(
      "[figure] puma560 Cartesian jog into j1's range end at 0.4 m/s: at rest %.2f mrad "
      "inside it (true), joints at most %.1f %% of velocity\n",
      r.margin * 1e3, r.shares.true_velocity * 100);
  EXPECT_TRUE(r.back_at_rest);
  EXPECT_GT(r.margin, 0.0);
  EXPECT_LT(arm.truth()[0], m.joints[0].limits.position_max);
  EXPECT_GT(arm.truth()[0], 2.7) << "it did go towards the end";
  EXPECT_LT(r.shares.true_velocity, 1.05);
}

// Past a wrist singularity's neighbourhood: the joints bound the speed (the twist is scaled
// down), no joint passes its limits, and the jog either goes on slowly or brakes.
TEST(ControllerCartesian, CartesianJogNearAWristSingularitySlowsWithinTheJointsLimits) {
  Arm arm("puma560");
  const auto [a, b] = near_wrist_singularity(arm, kIntoWrist);
  const Eigen::Vector3d d = (b - a).normalized() * 0.4;
  const JogRun r = jog(arm, twist(arm, {d.x(), d.y(), d.z(), 0, 0, 0}), 500, d);
  std::printf(
      "[figure] puma560 Cartesian jog at 0.4 m/s past the wrist singularity: tool at "
      "most %.3f m/s, joints at most %.1f %% of velocity (true %.1f %%), %.1f %% of "
      "acceleration\n",
      r.tool_speed, r.shares.velocity * 100, r.shares.true_velocity * 100,
      r.shares.acceleration * 100);
  EXPECT_TRUE(r.back_at_rest);
  EXPECT_LT(r.tool_speed, 0.4) << "the wrist joints bound it";
  EXPECT_LE(r.shares.velocity, 1.0);
  EXPECT_LE(r.shares.acceleration, 1.0 + 1e-9);
  EXPECT_LT(r.shares.true_velocity, 1.05);
}

TEST(ControllerCartesian, CartesianJogsThatCannotBeDoneAreRefused) {
  using control::cartesian::Result;
  Arm arm("puma560");
  enable_at(arm, kPumaStart);
  expect_refused_and_still(arm, twist(arm, {0.6, 0, 0, 0, 0, 0}), Result::kToolLimit,
                           "the command's jog speed 0.6 m/s is above the tool's limit 0.5 m/s "
                           "(tool.limits.speed in the robot file)");
  Arm welder("arcwelder5");
  ASSERT_TRUE(welder.boot());
  ASSERT_TRUE(welder.enable());
  for (int k = 0; k < 250; ++k) welder.cycle();  // the true arm settles
  expect_refused_and_still(welder, twist(welder, {0, 0, 0, 0, 0, 0.2}), Result::kPositionOnly,
                           "this arm moves the tool point only");
  // A joint move while the tool jogs: wrong_state; the jog goes on.
  ASSERT_TRUE(arm.send(twist(arm, {0.02, 0, 0, 0, 0, 0})).accepted());
  EXPECT_EQ(arm.send(arm.move_to(kPumaStart)).code, AckCode::kWrongState);
  EXPECT_EQ(arm.controller.status().motion, MotionState::kJogging);
}

// Every cycle of a Cartesian move allocates nothing: the one that takes it (copying the command
// port's plan, or planning it itself: sampling, IK, the profile, the blend check), the ones
// following it, and a stop braking it on the path; then an arc, a blended pair, a jog.
TEST(ControllerCartesian, CyclesAllocateNothingPlanningFollowingAndStopping) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  Arm arm("puma560");
  enable_at(arm, kPumaStart);
  const kin::Model& m = arm.controller.config().robot;
  const Eigen::Vector3d a = tool(m, arm.truth()).p;
  std::size_t allocations = 0;
  const auto cycles = [&](int n) {
    for (int k = 0; k < n; ++k) {
      {
        test::AllocationCounter counter;
        arm.controller.cycle(arm.rig.now_ns());
        allocations += counter.count();
      }
      arm.rig.step(arm.controller.period());
      arm.drain();
    }
  };
  Command line = linear(arm, a + Eigen::Vector3d(0.15, 0.2, -0.1));
  line.id = 901;
  ASSERT_FALSE(arm.controller.submit(line).has_value());
  cycles(60);
  Command stop = arm.kind(CommandKind::kStop);
  stop.id = 902;
  ASSERT_FALSE(arm.controller.submit(stop).has_value());
  cycles(300);
  EXPECT_EQ(arm.controller.status().motion, MotionState::kIdle);
  Command arc = arm.kind(CommandKind::kMoveCircular);
  arc.id = 903;
  arc.cartesian.has_centre = true;
  const Eigen::Vector3d here = tool(m, arm.truth()).p;
  arc.cartesian.centre = {here.x() - 0.1, here.y(), here.z()};
  arc.cartesian.angle = 1.0;
  ASSERT_FALSE(arm.controller.submit(arc).has_value());
  cycles(1500);
  EXPECT_EQ(allocations, 0u);
  bool accepted = false, finished = false;
  for (const CommandAck& k : arm.acks) accepted = accepted || (k.id == 903 && k.accepted());
  for (const Event& e : arm.events)
    finished = finished || (e.kind == EventKind::kMotionFinished && e.command_id == 903);
  EXPECT_TRUE(accepted);
  EXPECT_TRUE(finished);
  // Two lines at once, the second blended into the first. The command port plans the first
  // (its one plan then in flight), so the loop plans the second itself, blend check included:
  // that in-cycle planning is counted too.
  {
    const std::uint64_t in_loop = arm.controller.status().loop.cartesian_plans_in_loop;
    const Eigen::Vector3d p = tool(m, arm.truth()).p;
    Command first = linear(arm, p + Eigen::Vector3d(0.1, 0, 0));
    first.id = 905;
    first.cartesian.blend_radius = 0.02;
    Command second = linear(arm, p + Eigen::Vector3d(0.1, 0.1, 0));
    second.id = 906;
    ASSERT_FALSE(arm.controller.submit(first).has_value());
    ASSERT_FALSE(arm.controller.submit(second).has_value());
    cycles(600);
    EXPECT_EQ(arm.controller.status().motion, MotionState::kIdle);
    EXPECT_EQ(arm.controller.status().loop.cartesian_plans_in_loop, in_loop + 1);
  }
  // A Cartesian jog: its start, renewals, a new twist (tool frame), and the deadman's stop.
  cycles(100);
  Command jog = twist(arm, {0.05, 0.02, 0, 0, 0, 0});
  for (int k = 0; k < 10; ++k) {
    jog.id = 910 + static_cast<std::uint64_t>(k);
    if (k == 5) {
      jog.cartesian.twist = {0, 0, 0.03, 0, 0.2, 0};
      jog.cartesian.frame = CartesianFrame::kTool;
    }
    ASSERT_FALSE(arm.controller.submit(jog).has_value());
    cycles(20);
  }
  cycles(300);
  EXPECT_EQ(allocations, 0u);
  bool jogged = true;
  for (const CommandAck& k : arm.acks)
    if (k.id >= 910 && k.id < 920) jogged = jogged && k.accepted();
  EXPECT_TRUE(jogged);
  EXPECT_EQ(arm.controller.status().motion, MotionState::kIdle);
}

// The book's semicircle on the arc welder (ch. 4 §5.7): centre (1.05, 0, 0.6), R = 0.3, from
// (0.75, 0, 0.6) through (1.05, 0.3, 0.6) to (1.35, 0, 0.6) at 0.3 m/s; the trapezoid (0.6 m/s²:
// 0.5 s of acceleration) against the jerk-limited profile of the same phases (1.2 m/s² peak,
// 4.8 m/s³). Vibration: the true tool point's error from the commanded one, minus its average
// over 80 ms (one period of the waist's first mode, 12.6 Hz), largest magnitude.
struct ArcRun {
  bool finished = false;
  double vibration = 0, max_error = 0, duration = 0;
  double at_p = 0;  // ISO 9283 AT_P: the true tool point's largest distance from the commanded arc
};

ArcRun semicircle(bool trapezoid) {
  Arm arm("arcwelder5");
  ArcRun out;
  EXPECT_TRUE(arm.boot());
  EXPECT_TRUE(arm.enable());
  const kin::Model& m = arm.controller.config().robot;
  kin::Data data(m);
  VectorJ q = VectorJ::Zero(m.nq);
  Pose start = tool(m, q);
  start.p = {0.75, 0.0, 0.6};
  kin::NumericIkOptions o;
  o.position_only = true;
  EXPECT_EQ(kin::numeric_ik(m, data, start, q, o).status, kin::NumericIkStatus::kConverged);
  EXPECT_TRUE(arm.send(arm.move_to(q, 0.3)).accepted());
  EXPECT_TRUE(
      arm.run_until([&] { return arm.controller.status().motion == MotionState::kIdle; }, 5000));
  for (int k = 0; k < 250; ++k) arm.cycle();
  Command c = arm.kind(CommandKind::kMoveCircular);
  c.cartesian.has_via = true;
  c.cartesian.via = {1.05, 0.3, 0.6};
  c.cartesian.xyz = {1.35, 0.0, 0.6};
  c.cartesian.max_speed = 0.3;
  c.cartesian.max_acceleration = trapezoid ? 0.6 : 1.2;
  c.cartesian.max_jerk = trapezoid ? 0.0 : 4.8;
  c.cartesian.trapezoid = trapezoid;
  const CommandAck a = arm.send(c);
  EXPECT_TRUE(a.accepted()) << describe(a, arm.controller.info());
  if (!a.accepted()) return out;
  const int window = static_cast<int>(std::lround(0.08 / arm.controller.period()));
  std::deque<Eigen::Vector3d> errors;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int cycles = 0;
  bool finished = false;
  for (; cycles < 3000; ++cycles) {
    arm.cycle();
    const Eigen::Vector3d p = tool(m, arm.truth()).p;
    const Eigen::Vector3d e = p - tool(m, arm.setpoint()).p;
    out.max_error = std::max(out.max_error, e.norm());
    const Eigen::Vector3d r = p - Eigen::Vector3d(1.05, 0.0, 0.6);
    out.at_p = std::max(out.at_p, std::hypot(std::hypot(r.x(), r.y()) - 0.3, r.z()));
    errors.push_back(e);
    sum += e;
    if (static_cast<int>(errors.size()) > window) {
      sum -= errors.front();
      errors.pop_front();
    }
    if (static_cast<int>(errors.size()) == window) {
      const Eigen::Vector3d mid = errors[static_cast<std::size_t>(window / 2)];
      out.vibration = std::max(out.vibration, (mid - sum / window).norm());
    }
    for (const Event& ev : arm.events)
      finished = finished || (ev.kind == EventKind::kMotionFinished && ev.command_id == a.id);
    if (finished && out.duration == 0) out.duration = cycles * arm.controller.period();
    if (finished && cycles * arm.controller.period() > out.duration + 1.0)
      break;  // the ringing after
  }
  out.finished = finished;
  return out;
}

TEST(ControllerCartesian, BookSemicircleVibratesLessJerkLimited) {
  const ArcRun trap = semicircle(true), smooth = semicircle(false);
  ASSERT_TRUE(trap.finished);
  ASSERT_TRUE(smooth.finished);
  std::printf(
      "[figure] arcwelder5 semicircle R 0.3 m at 0.3 m/s: trapezoid %.2f s, vibration "
      "%.4f mm, max error %.3f mm, AT_P %.4f mm; jerk-limited %.2f s, vibration %.4f mm, "
      "max error %.3f mm, AT_P %.4f mm\n",
      trap.duration, trap.vibration * 1e3, trap.max_error * 1e3, trap.at_p * 1e3, smooth.duration,
      smooth.vibration * 1e3, smooth.max_error * 1e3, smooth.at_p * 1e3);
  EXPECT_LT(smooth.at_p, 0.1e-3);  // the flexible arm's path accuracy (docs/benchmarks.md)
  // Measured: 0.0060 against 0.0159 mm (−62 %; the book's waist model alone: −69 %). "Much
  // less" as the book says: at most half.
  EXPECT_LT(smooth.vibration, 0.5 * trap.vibration);
}

}  // namespace
}  // namespace jointd::daemon
