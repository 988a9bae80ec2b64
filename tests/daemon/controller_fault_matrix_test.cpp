// The fault matrix of issue 10 on the rig: every fault kind the controller knows, injected into
// a fast move (every joint toward its upper limit at 0.9 of its limits) of the PUMA 560 and the
// YG-1, in virtual time, measured in the rig's TRUE joint angles: the reaction taken (the fault
// event's category and path), the cycles from the injection to the detection, each joint's
// stopping distance and time (from the injection to rest), the largest distance of the true
// joints from the planned path during the stop (the path: the setpoints of the same move run
// without a fault — the controller is deterministic) and, on the YG-1, the coupled limits.
// Asserted: no joint past its limit, no coupled limit crossed, the reaction the configured table
// (config.reactions) says, the faulted drive named. Each cell prints its table row
// (docs/safety.md, "The fault matrix"):
//   build/tests/test_controller_fault_matrix | grep '^|'
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "control/safety/supervisor.hpp"
#include "daemon/command_check.hpp"
#include "kinematics/transmission/transmission.hpp"
#include "protocol/event.hpp"
#include "tests/daemon/support/arm.hpp"

namespace jointd::daemon {

using namespace protocol;

namespace {

namespace safety = control::safety;

// How the fault is brought about.
enum class How {
  kRig,                // a rig fault (rig/sim/fault.hpp) starting at the injection
  kQuickStop,          // the operator's quick stop command
  kGap,                // the loop misses 120 ms (the rig runs on, no cycle, no SYNC)
  kEnableTimeout,      // enable with controller.enable_timeout shorter than the drives need
  kEncoderVelocity,    // the node's encoder jumps by 0.05 rad of its joint: a speed spike
  kEncoderPastLimit,   // ... past the joint's (coupled) limit by 0.02 rad beyond the margin
  kEncoderOutOfStroke  // ... outside its linkage's stroke: the motor → joint map fails
};

struct Cell {
  const char* arm;
  const char* label;  // the table's "injected" column
  How how;
  const char* spec;   // kRig: the fault without t= (added at the injection)
  int node;           // the drive concerned (0: none, or the wire)
  FaultKind expect;
  double at = 0.5;    // the injection, as a fraction of the move's duration
  int coupled = -1;   // kEncoderPastLimit: push this coupled limit instead of the joint's
  int named = -1;     // the joint the fault must name, when not the node's own (1-based)
};

std::ostream& operator<<(std::ostream& o, const Cell& c) { return o << c.arm << " " << c.label; }

// The move: every joint toward its upper limit (0.09 rad short), the YG-1 inside its coupled
// limits (θ2 + θ3 ≤ 40°, θ3 ≤ 40°), at 0.9 of every limit (the StopsOnThePath move).
VectorJ fast_target(const Arm& arm) {
  const auto& cfg = arm.controller.config();
  const int n = cfg.robot.nq;
  VectorJ target(n);
  for (int j = 0; j < n; ++j)
    target[j] = cfg.robot.joints[static_cast<std::size_t>(j)].limits.position_max - 0.09;
  if (cfg.robot.name == "yg1" || n == 5) target << 1.0, 0.2, 0.45, 1.0, 1.0;
  return target;
}
constexpr double kSpeedScale = 0.9;

// The planned path: the setpoints of the same move without a fault, every cycle.
const std::vector<VectorJ>& planned_path(const std::string& robot) {
  static std::map<std::string, std::vector<VectorJ>> cache;
  auto& path = cache[robot];
  if (!path.empty()) return path;
  Arm arm(robot);
  EXPECT_TRUE(arm.boot() && arm.enable());
  path.push_back(arm.setpoint());
  EXPECT_TRUE(arm.send(arm.move_to(fast_target(arm), kSpeedScale)).accepted());
  path.push_back(arm.setpoint());
  EXPECT_TRUE(arm.run_until(
      [&] {
        path.push_back(arm.setpoint());
        return arm.saw(EventKind::kMotionFinished);
      },
      5000));
  return path;
}

// Joint index of drive node `id` (the controller's binding).
int joint_of_node(const ControllerConfig& cfg, int id) {
  for (std::size_t m = 0; m < cfg.drives.size(); ++m) {
    const DriveBinding& d = cfg.drives[m];
    if (cfg.canopen.buses[d.bus].nodes[d.node].id == id) return static_cast<int>(m);
  }
  return -1;
}

// Encoder counts of node `id` that move c·q (c: the coefficients of a joint or coupled limit)
// by `delta`, at the motors' current angles (the drive train's Jacobian).
std::int64_t counts_for(Arm& arm, int id, const VectorJ& c, double delta) {
  const auto& cfg = arm.controller.config();
  const int m = joint_of_node(cfg, id);
  const Status& s = arm.controller.status();
  VectorJ phi(cfg.robot.nq);
  for (int k = 0; k < cfg.robot.nq; ++k) phi[k] = s.motors[static_cast<std::size_t>(k)].position;
  MatrixJ dq_dphi;
  EXPECT_EQ(transmission::jacobian(cfg.drive_train, phi, dq_dphi), transmission::Result::kOk);
  const double dvalue_dphi = c.dot(dq_dphi.col(m));
  const double per_rad = arm.rig.rig().rig(0).find_node(static_cast<std::uint8_t>(id))->scaling().counts_per_rad;
  return std::llround(delta / dvalue_dphi * per_rad);
}

// Counts of node `id` that put its motor outside the drive train's domain (a linkage's stroke).
std::int64_t counts_out_of_stroke(Arm& arm, int id) {
  const auto& cfg = arm.controller.config();
  const int m = joint_of_node(cfg, id);
  const Status& s = arm.controller.status();
  VectorJ phi(cfg.robot.nq), q(cfg.robot.nq);
  for (int k = 0; k < cfg.robot.nq; ++k) phi[k] = s.motors[static_cast<std::size_t>(k)].position;
  const double per_rad = arm.rig.rig().rig(0).find_node(static_cast<std::uint8_t>(id))->scaling().counts_per_rad;
  for (double d = 1.0; d < 1e5; d *= 2)
    for (double sign : {1.0, -1.0}) {
      VectorJ p = phi;
      p[m] += sign * d;
      if (transmission::joint_position(cfg.drive_train, p, q) != transmission::Result::kOk)
        return std::llround(sign * d * per_rad);
    }
  return 0;
}

// A copy of a shipped robot file with extra YAML appended (sections the file does not have).
std::string robot_with(const std::string& robot, const std::string& extra) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("jointd-fault-matrix-" + std::to_string(getpid()) + "-" + robot +
                             ".yaml"))
                               .string();
  std::ofstream(path) << file_text(robot_file(robot)) << "\n" << extra;
  return path;
}

struct Outcome {
  Event fault;                  // the first fault event
  bool faulted = false;
  int detect_cycles = -1;       // cycles from the injection to the fault
  std::vector<double> stop_distance, stop_time;  // per joint, rad and s from the injection
  double path_deviation = 0;    // rad, joint space
  // The same during the stop (from the fault on) over the joints still commanded: none of
  // their motors on its own ramp or the one the fault is in (-1: no such joint, no path stop).
  double commanded_deviation = -1;
  std::string commanded;  // those joints, "j1 j3 …"
  double closest_limit = INFINITY;    // min over time and joints of the distance inside (rad)
  double closest_coupled = INFINITY;  // the same for the coupled limits
  double speed_ratio = 0;  // the largest true joint speed over its limit, from the injection
  bool at_rest = false;
};

std::string per_joint_raw(const VectorJ& v) {
  std::string s;
  char b[32];
  for (int i = 0; i < v.size(); ++i) {
    std::snprintf(b, sizeof b, " %.4f", v[i]);
    s += b;
  }
  return s;
}

Outcome run_cell(const Cell& cell) {
  Outcome out;
  const bool enable_timeout = cell.how == How::kEnableTimeout;
  const std::string file =
      enable_timeout ? robot_with(cell.arm, "controller:\n  enable_timeout: 0.004\n") : cell.arm;
  Arm arm(file);
  if (enable_timeout) std::filesystem::remove(file);
  const auto& cfg = arm.controller.config();
  const auto& sup = cfg.supervisor;
  const int n = cfg.robot.nq;
  if (!arm.boot()) {
    ADD_FAILURE() << arm.controller.boot_report();
    return out;
  }
  const std::vector<VectorJ>* path = nullptr;
  std::int64_t inject_ns = 0;
  if (enable_timeout) {
    Command c = arm.kind(CommandKind::kEnable);
    c.id = ++arm.next_id;
    EXPECT_FALSE(arm.controller.submit(c));
    inject_ns = arm.rig.now_ns();
  } else {
    path = &planned_path(cell.arm);
    if (!arm.enable()) {
      ADD_FAILURE() << "not enabled";
      return out;
    }
    const CommandAck a = arm.send(arm.move_to(fast_target(arm), kSpeedScale));
    if (!a.accepted()) {
      ADD_FAILURE() << describe(a, arm.controller.info());
      return out;
    }
    const double duration = arm.controller.status().trajectory_duration;
    while (arm.controller.status().trajectory_time < cell.at * duration &&
           arm.controller.status().motion == MotionState::kMoving)
      arm.cycle();
    EXPECT_EQ(arm.controller.status().motion, MotionState::kMoving);
    inject_ns = arm.rig.now_ns();
    const auto add = [&](const std::string& spec) {
      std::string why;
      auto f = rig::parse_fault(spec, &why);
      ASSERT_TRUE(f) << why;
      f->t = static_cast<double>(inject_ns) * 1e-9;
      arm.rig.rig().rig(0).add_fault(*f);
    };
    const std::string node = "encoder_jump:node=" + std::to_string(cell.node) + ":counts=";
    const int j = joint_of_node(cfg, cell.node);
    VectorJ coeffs = VectorJ::Zero(n);
    switch (cell.how) {
      case How::kRig:
        add(cell.spec);
        break;
      case How::kQuickStop: {
        Command qs = arm.kind(CommandKind::kQuickStop);
        qs.id = ++arm.next_id;
        EXPECT_FALSE(arm.controller.submit(qs));
        break;
      }
      case How::kGap:
        arm.rig.step(0.12);  // the drives hold their last setpoint, the arm runs on
        break;
      case How::kEncoderVelocity:
        coeffs[j] = 1;
        add(node + std::to_string(counts_for(arm, cell.node, coeffs, 0.05)));
        break;
      case How::kEncoderPastLimit: {
        const VectorJ q = arm.measured();
        double limit = 0;
        if (cell.coupled >= 0) {
          for (int k = 0; k < n; ++k)
            coeffs[k] = sup.coupled_coefficients[static_cast<std::size_t>(cell.coupled)]
                                                [static_cast<std::size_t>(k)];
          limit = sup.coupled_max[static_cast<std::size_t>(cell.coupled)];
        } else {
          coeffs[j] = 1;
          limit = sup.position_max[static_cast<std::size_t>(j)];
        }
        const double delta = limit + sup.position_margin + 0.02 - coeffs.dot(q);
        add(node + std::to_string(counts_for(arm, cell.node, coeffs, delta)));
        break;
      }
      case How::kEncoderOutOfStroke:
        add(node + std::to_string(counts_out_of_stroke(arm, cell.node)));
        break;
      case How::kEnableTimeout:
        break;
    }
  }
  const VectorJ q0 = arm.truth();
  std::array<bool, kMaxJoints> own{};
  std::size_t stop_from = 0;  // history's first sample of the stop (the fault's cycle)
  out.stop_distance.assign(static_cast<std::size_t>(n), 0.0);
  out.stop_time.assign(static_cast<std::size_t>(n), 0.0);
  int quiet_cycles = 0;
  std::vector<VectorJ> history;
  std::vector<double> times;
  const std::size_t events_before = arm.events.size();
  for (int k = 1; k <= 2000; ++k) {
    arm.cycle();
    const VectorJ q = arm.truth(), qd = arm.truth_velocity();
    const double t = static_cast<double>(arm.rig.now_ns() - inject_ns) * 1e-9;
    if (!out.faulted)
      for (std::size_t e = events_before; e < arm.events.size(); ++e)
        if (arm.events[e].kind == EventKind::kFault) {
          out.fault = arm.events[e];
          out.faulted = true;
          out.detect_cycles = k;
          stop_from = history.size();
          break;
        }
    if (std::getenv("JOINTD_FAULT_MATRIX_TRACE") != nullptr && k % 5 == 0) {
      std::string drives;
      for (int i = 0; i < n; ++i)
        drives += std::to_string(arm.controller.status().motors[static_cast<std::size_t>(i)].drive_state);
      std::printf("trace t=%.3f q=%s qd=%s state=%s drives%s\n", t, per_joint_raw(q).c_str(),
                  per_joint_raw(qd).c_str(), std::string(to_string(arm.controller.state())).c_str(),
                  drives.c_str());
    }
    bool rest = true;
    for (int i = 0; i < n; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      const kin::JointLimits& l = cfg.robot.joints[ii].limits;
      out.closest_limit = std::min({out.closest_limit, l.position_max - q[i], q[i] - l.position_min});
      out.stop_distance[ii] = std::max(out.stop_distance[ii], std::abs(q[i] - q0[i]));
      out.speed_ratio = std::max(out.speed_ratio, std::abs(qd[i]) / l.velocity);
      rest = rest && std::abs(qd[i]) < 0.05 * l.velocity;
    }
    history.push_back(q);
    for (int m = 0; m < n; ++m) own[static_cast<std::size_t>(m)] =
        own[static_cast<std::size_t>(m)] || arm.controller.drive_on_own_stop(m);
    times.push_back(t);
    for (int c = 0; c < sup.coupled_count; ++c) {
      const double v = safety::coupled_value(sup, c, q);
      out.closest_coupled = std::min({out.closest_coupled,
                                      sup.coupled_max[static_cast<std::size_t>(c)] - v,
                                      v - sup.coupled_min[static_cast<std::size_t>(c)]});
    }
    if (path != nullptr) out.path_deviation = std::max(out.path_deviation, distance_to_path(*path, q));
    quiet_cycles = rest && out.faulted && arm.controller.status().motion == MotionState::kIdle
                       ? quiet_cycles + 1
                       : 0;
    if (quiet_cycles * cfg.period >= 0.2) {
      out.at_rest = true;
      break;
    }
  }
  // Each joint's stop time: from the injection until it stays within 1 mrad of where it ended.
  for (int i = 0; i < n && !history.empty(); ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const double end = history.back()[i];
    for (std::size_t k = history.size(); k-- > 0;)
      if (std::abs(history[k][i] - end) > 1e-3) {
        out.stop_time[ii] = times[k];
        break;
      }
  }
  if (path != nullptr && out.faulted && out.fault.path) {
    // Joint j is still commanded when every motor its row of C couples in was.
    const MatrixJ& c = cfg.drive_train.coupling;
    std::vector<int> joints;
    for (int j = 0; j < n; ++j) {
      bool all = true;
      for (int m = 0; m < n; ++m)
        if (c(j, m) != 0.0)
          all = all && !own[static_cast<std::size_t>(m)] && m != joint_of_node(cfg, cell.node);
      if (all) joints.push_back(j);
    }
    if (!joints.empty()) {
      const auto pick = [&](const VectorJ& v) {
        VectorJ p(static_cast<int>(joints.size()));
        for (std::size_t i = 0; i < joints.size(); ++i) p[static_cast<int>(i)] = v[joints[i]];
        return p;
      };
      std::vector<VectorJ> sub;
      for (const VectorJ& p : *path) sub.push_back(pick(p));
      out.commanded_deviation = 0;
      for (std::size_t k = stop_from; k < history.size(); ++k)
        out.commanded_deviation =
            std::max(out.commanded_deviation, distance_to_path(sub, pick(history[k])));
      for (int j : joints) out.commanded += (out.commanded.empty() ? "j" : " j") + std::to_string(j + 1);
    }
  }
  return out;
}

std::string per_joint(const std::vector<double>& v, double scale) {
  std::string s;
  char b[32];
  for (double x : v) {
    std::snprintf(b, sizeof b, "%s%.0f", s.empty() ? "" : " / ", x * scale);
    s += b;
  }
  return s;
}

class FaultMatrix : public ::testing::TestWithParam<Cell> {};

TEST_P(FaultMatrix, StopsInsideEveryLimitWithTheConfiguredReaction) {
  const Cell& cell = GetParam();
  const Outcome o = run_cell(cell);
  ASSERT_TRUE(o.faulted) << "no fault detected";
  Arm probe(cell.arm);  // the configuration the cell ran with (its reactions)
  const ControllerConfig& cfg = probe.controller.config();
  const Event& e = o.fault;
  EXPECT_EQ(e.fault, cell.expect) << to_string(e.fault);
  const safety::Reaction want = cfg.reactions[e.fault];
  EXPECT_EQ(e.category, want.category) << to_string(e.fault);
  // Moving at the fault (every cell but the enable timeout): a path reaction stops on the path.
  // After a loop gap the drives had already stopped on their last target: held there.
  EXPECT_EQ(e.path, cell.how != How::kEnableTimeout && cell.how != How::kGap &&
                        want.category != 0 && want.path);
  // The goal: a stop on the path keeps every joint whose drives still follow within
  // 1 mrad of the path (the faulted drive's joints and those coupled to them excepted).
  if (o.commanded_deviation >= 0) {
    EXPECT_LT(o.commanded_deviation, 1e-3) << "joints " << o.commanded;
  }
  if (cell.node > 0 && (cell.expect == FaultKind::kDriveFault ||
                        cell.expect == FaultKind::kCommunication ||
                        cell.expect == FaultKind::kFollowingError ||
                        cell.expect == FaultKind::kVelocityLimit ||
                        (cell.expect == FaultKind::kPositionLimit && cell.coupled < 0))) {
    EXPECT_EQ(e.joint, cell.named > 0 ? cell.named - 1 : joint_of_node(cfg, cell.node))
        << "the drive named";
  }
  if (cell.coupled >= 0) {
    EXPECT_EQ(e.coupled, cell.coupled);
  }
  if (cell.expect == FaultKind::kDriveFault) {
    EXPECT_EQ(e.code, 0x2310u);
  }
  EXPECT_TRUE(o.at_rest) << "still moving 8 s after the fault";
  EXPECT_GE(o.closest_limit, 0.0) << "a joint passed its limit (true angles)";
  if (cfg.supervisor.coupled_count > 0) {
    EXPECT_GE(o.closest_coupled, 0.0) << "a coupled limit crossed";
  }

  char commanded[64] = "—";
  if (o.commanded_deviation >= 0)
    std::snprintf(commanded, sizeof commanded, "%.2f (%s)", o.commanded_deviation * 1e3,
                  o.commanded.c_str());
  char coupled[16] = "—";
  if (cfg.supervisor.coupled_count > 0)
    std::snprintf(coupled, sizeof coupled, "%.3f", o.closest_coupled);
  char row[512];
  char joint_name[16] = "—";
  if (e.joint >= 0) std::snprintf(joint_name, sizeof joint_name, "j%d", e.joint + 1);
  const std::string named =
      e.coupled >= 0 ? cfg.robot.coupled_limits[static_cast<std::size_t>(e.coupled)].name
                     : std::string(joint_name);
  std::snprintf(row, sizeof row, "| %s | %s | %s | %s | %d%s | %d | %s | %s | %.1f | %s | %.3f | %s | %.2f |",
                cell.arm, cell.label, std::string(to_string(e.fault)).c_str(), named.c_str(),
                e.category,
                e.path              ? ", path"
                : e.category == 0   ? ""
                : e.at_rest         ? ", held (at rest)"
                                    : ", drives' ramps",
                o.detect_cycles, per_joint(o.stop_distance, 1e3).c_str(),
                per_joint(o.stop_time, 1e3).c_str(), o.path_deviation * 1e3, commanded, o.closest_limit,
                coupled, o.speed_ratio);
  std::printf("%s\n", row);
}

const Cell kCells[] = {
    // PUMA 560: nodes 1..6 = j1..j6.
    {"puma560", "drive_fault node 2 (0x2310)", How::kRig, "drive_fault:node=2:code=0x2310", 2,
     FaultKind::kDriveFault},
    {"puma560", "silent node 4", How::kRig, "silent:node=4", 4, FaultKind::kCommunication},
    {"puma560", "bus_off 0.1 s", How::kRig, "bus_off:for=0.1", 0, FaultKind::kCommunication},
    {"puma560", "frame_loss p=0.5", How::kRig, "frame_loss:p=0.5", 0, FaultKind::kCommunication},
    {"puma560", "frame_delay 20 ms", How::kRig, "frame_delay:ms=20", 0, FaultKind::kCommunication},
    {"puma560", "locked_rotor node 3", How::kRig, "locked_rotor:node=3", 3,
     FaultKind::kFollowingError},
    // An encoder that jumps further in one sample than any motion can is caught as that (the
    // position is in doubt: transmission, category 0) before the limit it jumped past. While
    // moving the step bound is three times wider (drives sampling on their own clock): the
    // PUMA's 0.05 rad on j1 (2.5 rad/s) is within it and shows as an overspeed instead.
    {"puma560", "encoder_jump node 1 (+0.05 rad)", How::kEncoderVelocity, "", 1,
     FaultKind::kVelocityLimit},
    {"puma560", "encoder_jump node 2 (past max, at 85 %)", How::kEncoderPastLimit, "", 2,
     FaultKind::kTransmission, 0.85},
    {"puma560", "loop gap 120 ms", How::kGap, "", 0, FaultKind::kOverrun},
    {"puma560", "operator quick_stop", How::kQuickStop, "", 0, FaultKind::kQuickStop},
    {"puma560", "enable_timeout 4 ms (at enable)", How::kEnableTimeout, "", 0,
     FaultKind::kEnableTimeout},
    // YG-1: nodes 1..5 = waist, lower_arm, upper_arm, wrist_bend, tool_roll.
    {"yg1", "drive_fault node 3 (0x2310)", How::kRig, "drive_fault:node=3:code=0x2310", 3,
     FaultKind::kDriveFault},
    {"yg1", "silent node 2", How::kRig, "silent:node=2", 2, FaultKind::kCommunication},
    {"yg1", "bus_off 0.1 s", How::kRig, "bus_off:for=0.1", 0, FaultKind::kCommunication},
    {"yg1", "frame_loss p=0.5", How::kRig, "frame_loss:p=0.5", 0, FaultKind::kCommunication},
    {"yg1", "frame_delay 20 ms", How::kRig, "frame_delay:ms=20", 0, FaultKind::kCommunication},
    {"yg1", "locked_rotor node 1", How::kRig, "locked_rotor:node=1", 1,
     FaultKind::kFollowingError},
    // The parallelogram: θ3 = θ'3 − θ'2, so the lower arm's motor locked at speed makes the
    // upper arm's joint angle faster by θ2's speed — a true overspeed of j3, found (9 cycles)
    // before j2's following error: the fault names j3, not the locked drive.
    {"yg1", "locked_rotor node 2", How::kRig, "locked_rotor:node=2", 2, FaultKind::kVelocityLimit,
     0.5, -1, 3},
    {"yg1", "encoder_jump node 1 (+0.05 rad)", How::kEncoderVelocity, "", 1,
     FaultKind::kTransmission},
    {"yg1", "encoder_jump node 3 (past θ2+θ3 max, at 85 %)", How::kEncoderPastLimit, "", 3,
     FaultKind::kTransmission, 0.85, -1, 3},
    {"yg1", "encoder_jump node 2 (out of the screw's stroke)", How::kEncoderOutOfStroke, "", 2,
     FaultKind::kTransmission},
    {"yg1", "loop gap 120 ms", How::kGap, "", 0, FaultKind::kOverrun},
    {"yg1", "operator quick_stop", How::kQuickStop, "", 0, FaultKind::kQuickStop},
    {"yg1", "enable_timeout 4 ms (at enable)", How::kEnableTimeout, "", 0,
     FaultKind::kEnableTimeout},
};

INSTANTIATE_TEST_SUITE_P(Cells, FaultMatrix, ::testing::ValuesIn(kCells),
                         [](const ::testing::TestParamInfo<Cell>& p) {
                           return std::string(p.param.arm) + "_" + std::to_string(p.index);
                         });

class Header : public ::testing::Environment {
 public:
  void SetUp() override {
    std::printf(
        "| arm | injected (mid-move, speed_scale 0.9) | detected as | named | category | cycles to "
        "detect | stop distance per joint, mrad | stop time per joint, ms | path deviation, mrad | "
        "path deviation of the joints still commanded, mrad | closest to a joint limit, rad | closest to a coupled limit, rad | top speed / limit |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  }
};
const auto* const kHeader = ::testing::AddGlobalTestEnvironment(new Header);

}  // namespace
}  // namespace jointd::daemon
