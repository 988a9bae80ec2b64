// The robot file's `drives: plants:` section: the rig's plants and its own settings (issue 6;
// issue 15 folded the former top-level `rig:` section in here, so each motor value has one key).
// Per joint either an electric drive (DC motor + amplifier current loop + flexspline) or an
// electro-hydraulic servo, each with its encoder — the coupled arm; per CANopen drive that is not
// an arm axis its own single-axis plant. Other keys under `drives` belong to the CANopen side.
// Schema (SI units; angles where noted accept "90 deg"; docs/robot-description.md):
//
//   drives:
//     plants:
//       substep: 2.5e-4              # s, the arm's integration step (optional)
//       balancer: false               # apply the model's spring balancer (optional)
//       step: 0.0005                  # s, the drives' inner loops and single-axis plants
//       (optional) incremental_encoders: homed   # homed (default): every encoder reads referenced
//       from
//                                     # power-on; unreferenced: those the transmission calls
//                                     # incremental count from an unknown value until homed
//       axes:                         # optional; one per joint, in joint order: the coupled arm
//         - joint: waist              # must name the joint at that position
//           motor: {resistance: Ω, inductance: H, torque_constant: N·m/A, back_emf_constant:
//           V·s/rad,
//                   rotor_inertia: kg·m², viscous_friction: N·m·s/rad, current_limit: A,
//                   voltage_limit: V}
//           current_loop: {kp: V/A, ki: V/(A·s)}                      # optional (default 0, 0)
//           flexspline: {stiffness: N·m/rad, damping: N·m·s/rad, ratio: motor/joint (≠ 0)}
//           position_loop: {kp: V/rad}  # optional: the book's voltage P loop (4-19)
//           encoder: {counts_per_rev: n, noise_counts: σ, seed: n}    # optional, motor shaft
//         - joint: lift
//           hydraulic: {supply_pressure: Pa, tank_pressure: Pa, valve_coefficient: m³/(s·m·√Pa),
//                       spool_max: m, spool_time_constant: s, bulk_modulus: Pa, piston_area: m²,
//                       stroke: m, dead_volume: m³, leakage: m³/(s·Pa), mass: kg,
//                       viscous_friction: N·s/m, coulomb_friction: N, friction_velocity: m/s}
//           encoder: {counts_per_metre: n, noise_counts: σ, seed: n}  # optional, on the piston
//       drives:                       # optional; the rig's CiA 402 / 408 nodes, by canopen name
//         - name: wrist               # a drive of canopen: buses: drives:
//           motor: {…}                # its own DC motor, the axes' motor: keys; or
//           hydraulic: {…}            # its own cylinder, the axes' hydraulic: keys; neither: a
//                                     # motor sized from the drive's rated torque
//           current_loop: {kp, ki}    # optional (default none: an ideal current source)
//           load_torque: 0            # N·m, constant (optional)
//           max_torque: 3             # N·m, the amplifier's limit (optional)
//           loops: {position_p, velocity_p, velocity_i}   # the drive's own loops (optional)
//           encoder_noise: 0          # counts (standard deviation, optional)
//           eds: servo.eds            # optional: the node's dictionary, identity, device type,
//                                     # defaults and PDO maps from a vendor's EDS (relative to
//                                     # the robot file; rig/sim/eds_node.hpp)
// An arm axis' drive takes loops:, max_torque:, encoder_noise: and eds: here (the file's values
// win over those the rig sizes on the rotor); its plant is its axes: entry.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config/diagnostics.hpp"
#include "config/yaml_node.hpp"
#include "kinematics/model.hpp"
#include "rig/plants/arm_plant.hpp"
#include "rig/plants/dc_motor.hpp"
#include "rig/plants/hydraulic_arm.hpp"
#include "rig/plants/hydraulic_servo.hpp"

namespace jointd::rig {

enum class PlantKind { kElectric, kHydraulic };

struct AxisPlantConfig {
  std::string joint;
  PlantKind kind = PlantKind::kElectric;
  AxisDriveParams electric;             // kElectric (encoder inside)
  HydraulicServoParams hydraulic;       // kHydraulic
  EncoderParams encoder;                // both kinds (counts_per_rev: electric axes only)
  std::int64_t counts_per_metre = 0;    // kHydraulic: the piston's linear scale (read, checked;
                                        // the hydraulic plants do not quantise yet)
  std::optional<double> position_gain;  // V/rad, the book's voltage P loop
};

// A CiA 402 drive's or CiA 408 valve's entry in drives: plants: drives:. Unset: the rig's
// default (rig/sim/rig_loader.hpp says which).
struct DrivePlantConfig {
  std::string name;
  config::Mark name_at;            // checked against the canopen: drives by the rig
  std::optional<PlantKind> kind;   // motor: (kElectric) or hydraulic: (kHydraulic) given
  DcMotorParams motor;             // kElectric
  HydraulicServoParams hydraulic;  // kHydraulic
  std::optional<CurrentLoopParams> current_loop;
  double load_torque = 0.0;
  std::optional<double> max_torque;
  std::optional<double> position_p, velocity_p, velocity_i;  // loops:
  double encoder_noise = 0.0;
  std::string eds;  // as written (relative to the robot file)
  config::Mark eds_at;
};

struct PlantConfig {
  double substep = 2.5e-4;
  bool balancer = false;
  double step = 0.0005;                   // s, the drives' inner loops and single-axis plants
  bool incremental_unreferenced = false;  // incremental_encoders: unreferenced
  std::vector<AxisPlantConfig> axes;      // empty: no coupled arm
  std::vector<DrivePlantConfig> drives;
};

// Reads root's drives.plants against the model's joints; problems go into root.diagnostics().
// nullopt when the file has no drives.plants section. A top-level rig: (the section's old
// place) is refused, naming where its keys went.
std::optional<PlantConfig> read_plant_config(const config::YamlNode& root, const kin::Model& model);

// Parse + read the robot model and the arm's plants; throws ConfigError listing every problem
// (including a missing drives.plants section or axes).
PlantConfig load_plant_config(const std::string& file, kin::Model* model_out = nullptr);
PlantConfig load_plant_config_from_string(const std::string& text, const std::string& name,
                                          kin::Model* model_out = nullptr);

// Copies the electric axes into an ArmPlant (hydraulic axes are left at their defaults).
void apply_plant_config(const PlantConfig& config, ArmPlant& plant);
// Copies the hydraulic axes into a HydraulicArmPlant (electric axes are left at their defaults).
void apply_plant_config(const PlantConfig& config, HydraulicArmPlant& plant);

}  // namespace jointd::rig
