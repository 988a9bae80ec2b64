// Reads the rig's part of a config: the `canopen:` section (node ids, PDO mapping, scaling, via
// config/canopen_loader) plus an optional `rig:` section with each drive's plant. Drives without
// a rig entry get a DC motor sized from their rated torque. Errors carry file:line:col and the
// key path (config/diagnostics.hpp).
//
// rig:
//   step: 0.0005                 # s, the drives' inner-loop and plant step (optional)
//   incremental_encoders: homed  # homed (default): every encoder reads referenced from power-on;
//                                # unreferenced: those the transmission section calls incremental
//                                # count from an unknown value until the drive is homed (mode 6)
//   drives:
//     - name: joint1             # a drive named in canopen: buses: drives:
//       plant: dc_motor          # dc_motor | hydraulic
//       motor: {resistance: 1.2, inductance: 0.002, torque_constant: 0.2, back_emf_constant: 0.2,
//               inertia: 2e-4, friction: 1e-4, current_limit: 15, voltage_limit: 48}
//       current_loop: {kp: 1, ki: 1000}   # optional; none: an ideal current source
//       load_torque: 0           # N·m, constant
//       max_torque: 3            # N·m, the amplifier's limit
//       loops: {position_p: 50, velocity_p: 0.05, velocity_i: 1}
//       encoder_noise: 0         # counts (standard deviation)
//       eds: servo.eds           # optional: the node's dictionary, identity, device type, default
//                                # values and PDO maps from a vendor's EDS (path relative to this
//                                # file; rig/sim/eds_node.hpp)
//     - name: joint4
//       plant: hydraulic
//       hydraulic: {supply_pressure: 14e6, valve_coefficient: 2e-5, spool_max: 1e-3,
//                   spool_time_constant: 2e-3, piston_area: 2e-3, stroke: 0.5, mass: 100,
//                   bulk_modulus: 1.4e9, dead_volume: 1e-4, leakage: 0, viscous_friction: 2000,
//                   coulomb_friction: 200}   # the keys of config/plant_loader.hpp's hydraulic:
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/canopen_loader.hpp"
#include "config/eds_loader.hpp"
#include "rig/plants/dc_motor.hpp"
#include "rig/plants/hydraulic_servo.hpp"

namespace jointd::config {

struct RigDrive {
  std::string name;
  std::size_t bus = 0;   // index into canopen.buses
  std::size_t node = 0;  // index into that bus' nodes
  enum class Plant { kDcMotor, kHydraulic } plant = Plant::kDcMotor;
  rig::DcMotorParams motor;
  // No loop by default: with the default quasi-static armature (no inductance) the amplifier is
  // then an ideal current source. (kp 1 V/A, ki 1000 V/(A·s) on 1 Ω without inductance, the old
  // default, has a pole at −1.28 per 0.5 ms step: the current rang between the voltage limits
  // and the motor took off either way.)
  rig::CurrentLoopParams current_loop{0.0, 0.0};
  double load_torque = 0.0;
  double max_torque = 3.0;
  double position_p = 50.0, velocity_p = 0.05, velocity_i = 1.0;
  double encoder_noise = 0.0;
  rig::HydraulicServoParams hydraulic;
  std::shared_ptr<const Eds> eds;  // rig: drives: - eds:
};

struct RigConfig {
  CanopenConfig canopen;
  double step_s = 0.0005;
  bool incremental_unreferenced = false;  // rig: incremental_encoders: unreferenced
  std::vector<RigDrive> drives;  // one per canopen drive, in bus/node order
};

RigConfig load_rig(const std::string& file);
RigConfig load_rig_string(const std::string& text, const std::string& name = "<string>");

}  // namespace jointd::config
