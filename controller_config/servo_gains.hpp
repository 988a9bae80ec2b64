// The gain table: per joint, what the book's models (ch. 4 §5, control/tuning/) say of its
// position loop with the file's gains. DC axes: ω0 and ξ of (4-24)/(4-25) from the motor of
// `drives: plants:`, the transmission's ratio, the arm's inertia at mid-range and the gains —
// the book's voltage P loop (plants `position_loop: kp`) or jointd's PID of a cst drive (torque:
// the current loop cancels the back-EMF) — and the structural-resonance margin against the
// joint's spring (transmission `stiffness`, else the plant's flexspline). Hydraulic axes: ω_h,
// ζ_h of (4-36) and the velocity gain K_v against its limit 2 ζ_h ω_h of (4-37). Printed by
// `jointd --check-config`; an unstable loop refuses the file (daemon/startup.cpp); `jointctl
// tune` proposes gains from the same rows.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "control/tuning/dc_position_loop.hpp"
#include "control/tuning/hydraulic_position_loop.hpp"
#include "control/tuning/structural_resonance.hpp"
#include "controller_config/controller_config.hpp"

namespace jointd::daemon {

// What an axis without a model (AxisGains::Loop::kNone) lacks, and where it goes.
inline constexpr const char* kNoAxisModel =
    "no model of its motor or cylinder (its plant goes in drives: plants: — axes: for an arm's "
    "joints, drives: for a drive's own; docs/robot-description.md)";

struct AxisGains {
  enum class Loop {
    kNone,       // no model of the axis (no drives.plants axes: or drives: entry), no jointd loop
    kDrive,      // csp: the drive closes the loop with gains jointd does not know
    kVelocity,   // csv: jointd's P on position into the drive's velocity loop (first order)
    kDcVoltage,  // the book's voltage P loop (drives.plants position_loop)
    kDcTorque,   // jointd's PID into a cst drive (torque)
    kHydraulic,  // a valve and cylinder; K_v from jointd's Pgain (cst: valve command), if any
  };
  int joint = 0;  // index
  std::string name, unit;  // unit: "rad" or "m"
  std::string drive;       // the drive's name
  Loop loop = Loop::kNone;
  std::string source;      // where the gains come from, e.g. "controller.pid.j1"
  double per_joint = 1.0;  // ∂φ/∂q of the joint's motor
  // DC axes (any electric axis with a plant model).
  std::optional<control::tuning::DcAxis> dc_axis;
  control::tuning::DcGains dc_gains;
  std::optional<control::tuning::DcLoop> dc;    // kDcVoltage, kDcTorque
  double velocity_bandwidth = 0.0;              // kVelocity: Pgain, rad/s
  double spring = 0.0;                          // N·m/rad at the motor (0: rigid)
  double omega_mech = 0.0;                      // lowest mechanical mode, rad/s (∞: rigid)
  std::optional<control::tuning::ResonanceMargin> resonance;  // when there is an ω0
  // Hydraulic axes.
  std::optional<control::tuning::HydraulicCylinder> cylinder;
  std::optional<control::tuning::HydraulicLoop> hydraulic;  // K_v = 0 without a jointd gain
  bool has_velocity_gain = false;                            // K_v comes from the file
};

// pose: the arm's inertia there instead of at mid-range (jointctl step: the pose it stepped at).
std::vector<AxisGains> servo_gains(const ControllerConfig& c, const VectorJ* pose = nullptr);
void print_servo_gains(std::ostream& out, const std::vector<AxisGains>& rows);
// One sentence per loop the gains make unstable (the axis, the gain, the limit).
std::vector<std::string> unstable_loops(const std::vector<AxisGains>& rows);

}  // namespace jointd::daemon
