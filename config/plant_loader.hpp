// Rig plant parameters (issue 6) from a robot description's `drives: plants:` section: per joint
// either an electric drive (DC motor + amplifier current loop + flexspline) or an electro-hydraulic
// servo, each with its encoder. Only `drives.plants` is read here; other keys under `drives` belong
// to the CANopen side. Schema (SI units; angles where noted accept "90 deg"):
//
//   drives:
//     plants:
//       substep: 2.5e-4              # s, the rig's integration step (optional)
//       balancer: false               # apply the model's spring balancer (optional)
//       axes:                         # one per joint, in joint order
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
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config/yaml_node.hpp"
#include "kinematics/model.hpp"
#include "rig/plants/arm_plant.hpp"
#include "rig/plants/hydraulic_arm.hpp"
#include "rig/plants/hydraulic_servo.hpp"

namespace jointd::config {

enum class PlantKind { kElectric, kHydraulic };

struct AxisPlantConfig {
  std::string joint;
  PlantKind kind = PlantKind::kElectric;
  rig::AxisDriveParams electric;        // kElectric (encoder inside)
  rig::HydraulicServoParams hydraulic;  // kHydraulic
  rig::EncoderParams encoder;           // both kinds (counts_per_rev: electric axes only)
  std::int64_t counts_per_metre = 0;    // kHydraulic: the piston's linear scale (read, checked;
                                        // the hydraulic plants do not quantise yet)
  std::optional<double> position_gain;  // V/rad, the book's voltage P loop
};

struct PlantConfig {
  double substep = 2.5e-4;
  bool balancer = false;
  std::vector<AxisPlantConfig> axes;
};

// One `hydraulic:` map (the keys above; required: supply_pressure, valve_coefficient, spool_max,
// bulk_modulus, piston_area, stroke, dead_volume, mass). Also read for rig: drives: entries.
rig::HydraulicServoParams read_hydraulic(const YamlNode& n);

// Reads root's drives.plants against the model's joints; problems go into root.diagnostics().
// nullopt when the file has no drives.plants section.
std::optional<PlantConfig> read_plant_config(const YamlNode& root, const kin::Model& model);

// Parse + read the robot model and the plants; throws ConfigError listing every problem
// (including a missing drives.plants section).
PlantConfig load_plant_config(const std::string& file, kin::Model* model_out = nullptr);
PlantConfig load_plant_config_from_string(const std::string& text, const std::string& name,
                                          kin::Model* model_out = nullptr);

// Copies the electric axes into an ArmPlant (hydraulic axes are left at their defaults).
void apply_plant_config(const PlantConfig& config, rig::ArmPlant& plant);
// Copies the hydraulic axes into a HydraulicArmPlant (electric axes are left at their defaults).
void apply_plant_config(const PlantConfig& config, rig::HydraulicArmPlant& plant);

}  // namespace jointd::config
