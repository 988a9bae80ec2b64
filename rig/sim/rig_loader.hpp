// The rig a robot file describes, read from one parse of the file (config::RobotFile) into one
// diagnostics list: the `canopen:` section (node ids, PDO mapping, scaling, via
// config/canopen_loader), the chain and its transmission when the file has joints, and
// `drives: plants:` (rig/plants/plant_loader.hpp: the arm's plants, the rig's step, each
// drive's own plant). Drives without a drives: plants: drives: entry get a DC motor sized from
// their rated torque. Errors carry file:line:col and the key path (config/diagnostics.hpp).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/canopen_loader.hpp"
#include "config/eds_loader.hpp"
#include "kinematics/model.hpp"
#include "kinematics/transmission/transmission.hpp"
#include "rig/plants/dc_motor.hpp"
#include "rig/plants/hydraulic_servo.hpp"
#include "rig/plants/plant_loader.hpp"

namespace jointd::rig {

// The rig drive node's own loops where neither the file nor the arm's rotor sizes them.
inline constexpr double kDefaultPositionP = 50.0;
inline constexpr double kDefaultVelocityP = 0.05;
inline constexpr double kDefaultVelocityI = 1.0;

struct RigDrive {
  std::string name;
  std::size_t bus = 0;   // index into canopen.buses
  std::size_t node = 0;  // index into that bus' nodes
  enum class Plant { kDcMotor, kHydraulic } plant = Plant::kDcMotor;
  DcMotorParams motor;
  // No loop by default: with the default quasi-static armature (no inductance) the amplifier is
  // then an ideal current source. (kp 1 V/A, ki 1000 V/(A·s) on 1 Ω without inductance, the old
  // default, has a pole at −1.28 per 0.5 ms step: the current rang between the voltage limits
  // and the motor took off either way.)
  CurrentLoopParams current_loop{0.0, 0.0};
  double load_torque = 0.0;
  // The drive node's torque limit and loops as the file gives them; unset: an arm axis' are
  // sized on its rotor (ConfiguredRig), the others' are default_max_torque and kDefault*.
  std::optional<double> max_torque, position_p, velocity_p, velocity_i;
  double default_max_torque = 3.0;  // N·m, 3 × the drive's rated torque
  double encoder_noise = 0.0;
  HydraulicServoParams hydraulic;
  std::shared_ptr<const config::Eds> eds;  // drives: plants: drives: - eds:
};

struct RigConfig {
  std::string file;
  config::CanopenConfig canopen;
  std::optional<kin::Model> model;                  // the file has joints:
  std::optional<transmission::Transmission> train;  // ... and a transmission:
  std::optional<PlantConfig> plants;                // the file has drives: plants:
  double step_s = 0.0005;                           // drives.plants.step
  bool incremental_unreferenced = false;            // drives.plants.incremental_encoders
  std::vector<RigDrive> drives;                     // one per canopen drive, in bus/node order
};

// Throws config::ConfigError listing every problem.
RigConfig load_rig(const std::string& file);
RigConfig load_rig_string(const std::string& text, const std::string& name = "<string>");

}  // namespace jointd::rig
