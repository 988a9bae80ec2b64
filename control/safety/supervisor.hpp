// The safety supervisor: every cycle, before anything is sent, it checks what the arm does
// against what it may do and names the first violation (kind, joint, value). It is a pure
// function of a constant model and this cycle's observations, so it is tested without a bus;
// the controller latches the verdict and runs the fault's reaction (reaction.hpp).
#pragma once

#include <array>
#include <cstdint>

#include "control/safety/fault_kind.hpp"
#include "kinematics/types.hpp"

namespace jointd::control::safety {

struct SupervisorModel {
  int n = 0;
  std::array<double, kMaxJoints> position_min{}, position_max{};  // the joints' limits
  std::array<double, kMaxJoints> max_velocity{};
  // |q_d − q| limit per joint as LinuxCNC's ferror / min_ferror: following_error at the
  // joint's maximum velocity, min_following_error at rest, linear in |q̇_d| in between.
  std::array<double, kMaxJoints> following_error{};      // (> 0)
  std::array<double, kMaxJoints> min_following_error{};  // (> 0, <= following_error)
  double position_margin = 0.0;                      // allowed overshoot of [min, max] (rad / m)
  double velocity_margin = 0.25;  // allowed overspeed, as a fraction of the limit
  // Largest joint step between two consecutive samples (one period apart) a real motion can
  // make: more is an encoder that jumped (checked in every state, power on or off). 0: off.
  std::array<double, kMaxJoints> max_step{};
  int max_consecutive_overruns = 3;
  // Longest time between two cycles (s) before the loop is too late to be trusted: the drives
  // held their last setpoint that long. 0: not checked.
  double max_cycle_gap = 0.05;
  // Linear limits on several joints (min <= c·q <= max), checked with position_margin.
  static constexpr int kMaxCoupled = 8;
  int coupled_count = 0;
  std::array<std::array<double, kMaxJoints>, kMaxCoupled> coupled_coefficients{};
  std::array<double, kMaxCoupled> coupled_min{}, coupled_max{};
};

// c_k · q of coupled limit k, for any joint container indexable by int (VectorJ, JointArray).
template <typename Joints>
double coupled_value(const SupervisorModel& m, int k, const Joints& q) noexcept {
  const auto& c = m.coupled_coefficients[static_cast<std::size_t>(k)];
  double v = 0;
  for (int j = 0; j < m.n; ++j) v += c[static_cast<std::size_t>(j)] * q[j];
  return v;
}

// Health of one axis as the bus and the drive report it this cycle.
struct AxisHealth {
  bool drive_fault = false;  // CiA 402 fault / fault reaction active
  bool comm_fault = false;   // heartbeat lost, TPDOs stale, rebooted
  bool emergency = false;    // an EMCY other than "error reset" is active
  bool pressure_loss = false;  // a valve's active EMCY says its supply pressure is lost
  std::uint16_t emcy_code = 0;
};

struct SupervisorInput {
  const VectorJ* q = nullptr;  // measured (null when the transmission map failed)
  const VectorJ* qd = nullptr;
  const VectorJ* q_setpoint = nullptr;   // null while not tracking (no following-error check)
  const VectorJ* qd_setpoint = nullptr;  // the setpoint's velocity (null: the at-rest limit)
  const VectorJ* q_step = nullptr;       // q − q of the previous sample, one period apart
  std::array<AxisHealth, kMaxJoints> axes{};
  bool bus_off = false;
  bool transmission_ok = true;
  int consecutive_overruns = 0;
  double cycle_gap = 0;  // s since the previous cycle started
};

// The following-error limit of joint j at setpoint speed |q̇_d|.
double following_error_limit(const SupervisorModel& m, int j, double qd_setpoint) noexcept;

struct Verdict {
  FaultKind fault = FaultKind::kNone;
  int joint = -1;    // the axis / joint concerned (−1: all, or a coupled limit)
  double value = 0;  // the offending value (error, position, speed, EMCY code, gap / overruns)
  int coupled = -1;  // kPositionLimit of a coupled limit: its index
  bool ok() const { return fault == FaultKind::kNone; }
};

// The first violation, checked in order of severity: communication, drive faults (a CiA 402
// fault state, or an active EMCY, which usually arrives a cycle before the statusword shows
// the fault: both are the drive's fault, with its code), transmission (the map failed, or a
// joint stepped further between two samples than any motion can: an encoder jump), position,
// velocity,
// following error, the loop's timing.
Verdict supervise(const SupervisorModel& model, const SupervisorInput& in) noexcept;

}  // namespace jointd::control::safety
