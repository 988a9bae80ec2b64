// Units and signs a commissioning engineer checks before power, per joint: which way its motor
// turns for +q, drive position counts per joint unit (and one count seen at the joint), and the
// torque path from the drive's rated torque (0x6076; 0x6071/0x6077 count per mille of it) to
// N·m (or N) at the joint. One table, printed by `jointd --check-config` and
// `jointctl transmission --units`; start-up refuses a joint whose encoder count is coarser than
// the encoder-jump check allows per cycle (daemon/startup.cpp).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "controller_config/controller_config.hpp"

namespace jointd::daemon {

struct MotorShare {
  int motor = 0;          // index
  double per_joint = 0;   // ∂φ_m/∂q_j: motor rad per joint unit (sign: which way it turns)
};

struct JointUnits {
  std::string joint, unit;  // unit: "rad" or "m"
  std::string motor;        // the motor that turns most for this joint, and its drive
  std::string drive;        // "name (bus, node N)"
  double per_joint = 0;     // ∂φ_m/∂q_j of that motor
  std::vector<MotorShare> others;  // other motors that turn with this joint (couplings)
  double counts_per_unit = 0;      // drive counts per joint unit, signed
  double count_at_joint = 0;       // the coarsest joint step one count of any motor makes
  double rated_torque = 0;         // N·m at the motor (a valve: 1, its spool's full stroke)
  bool valve = false;              // a CiA 408 valve drives the axis (its effort is the spool)
  double rated_at_joint = 0;       // N·m (N) at the joint for the rated torque, signed
};

// At the middle of each joint's range (reducers: everywhere).
std::vector<JointUnits> joint_units(const ControllerConfig& c);
void print_units_table(std::ostream& out, const std::vector<JointUnits>& units);

}  // namespace jointd::daemon
