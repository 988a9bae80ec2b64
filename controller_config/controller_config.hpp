// Everything the controller runs on, read and checked once from the robot file: the arm, its
// transmission, the CANopen buses, which drive turns which motor, the servo and the safety
// settings. Throws config::ConfigError listing every problem (file:line:col, key path), so a
// daemon never starts half-configured.
//
// Sections read here (docs/controller.md):
//   controller: {feedforward, speed_override, velocity_filter, enable_timeout,
//                pid: {<drive>: {Pgain, ...}}}
//   safety: {following_error, min_following_error (one value or one per joint),
//            position_margin, velocity_margin, max_consecutive_overruns, max_cycle_gap,
//            reactions: {<fault kind>: {category: 0|1|2, path: bool}}}
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "config/canopen_loader.hpp"
#include "config/yaml_node.hpp"
#include "control/pid/pid_keys.hpp"
#include "control/safety/reaction.hpp"
#include "control/safety/supervisor.hpp"
#include "control/servo/servo_model.hpp"
#include "kinematics/model.hpp"
#include "kinematics/transmission/transmission.hpp"
#include "rig/plants/plant_loader.hpp"

namespace jointd::daemon {

// Which drive turns motor m: bus b, node k of that bus (the drive is named for the motor, or
// for the joint of the same index).
struct DriveBinding {
  std::size_t bus = 0, node = 0;
  bool has_velocity = false;  // the drive's TPDOs carry velocity_actual (else it is estimated)
  // A CiA 408 valve (canopen.valves[bus][node]) instead of a CiA 402 drive; its piston
  // transducer on another node of the bus (an encoder, CiA 406): that node's index.
  bool valve = false;
  std::optional<std::size_t> transducer_node;
};

struct ControllerConfig {
  std::string file;
  kin::Model robot;
  transmission::Transmission drive_train;  // identity when the file has no transmission:
  bool has_transmission = false;
  config::CanopenConfig canopen;
  // drives.plants, when the file has one: the motors' and cylinders' models, which the gain
  // table checks the loops against (controller_config/servo_gains.hpp) and the rig simulates.
  std::optional<rig::PlantConfig> plants;
  std::vector<DriveBinding> drives;  // one per motor, in motor order
  double period = 0.004;             // 1 / canopen.cycle_rate
  // servo (control/servo): modes from the drives, gains from controller.pid
  std::array<control::servo::AxisMode, kMaxJoints> mode{};
  std::array<control::PidParameters, kMaxJoints> pid{};
  double feedforward = 1.0;
  // controller.speed_override (0.01..1): every move's and jog's speed_scale is multiplied by
  // it (the operator's override; live: jointctl param set controller.speed_override 0.5).
  double speed_override = 1.0;
  double velocity_filter = 0.0;
  double enable_timeout = 2.0;  // s for every drive to reach "operation enabled"
  double jog_timeout = 0.2;     // s a jog runs without being renewed (deadman)
  // controller.homing: the motors whose drive has `homing:` are homed in this order (motor
  // indices; default: the file's order), each within homing_timeout; on enable if asked.
  std::vector<int> homing_order;
  bool home_on_enable = false;
  double homing_timeout = 30.0;
  // controller.brakes: who sets the holding brakes. kDrive: each drive, whenever it does not
  // power its motor. kController: jointd through 0x60FE:1 bit 0 (mapped in an RPDO; 0x60FE:2
  // bit 0 hands it over at boot) — released release_delay after the drive holds torque,
  // engaged engage_delay before the power goes (at once on category 0). Either way a move
  // starts release_delay after the drives are enabled.
  enum class BrakeControl : std::uint8_t { kDrive, kController };
  BrakeControl brake_control = BrakeControl::kDrive;
  double brake_release_delay = 0.0;
  double brake_engage_delay = 0.0;
  control::safety::SupervisorModel supervisor;
  control::safety::ReactionTable reactions = control::safety::default_reactions();
  // safety.reactions.drive_fault.emcy_classes: a drive fault whose EMCY code is of this CiA 301
  // class (canopen::EmcyClass, by index) reacts so instead (e.g. temperature: category 2).
  std::array<std::optional<control::safety::Reaction>, 16> drive_fault_by_emcy_class{};
  // safety.reactions.<communication|drive_fault>.drives: {<drive>: {category, path}}: the fault
  // of that drive (motor index) reacts so instead; before its EMCY class.
  std::array<std::array<std::optional<control::safety::Reaction>, kMaxJoints>,
             control::safety::kFaultKindCount>
      reaction_by_drive{};
  bool drive_position_limits = false;  // write the joint box as the drives' 0x607D
};

// What is wrong with motor m's PID parameters, as the file's loader and the live parameters
// both say it (a valve's maxoutput 0 becomes its full stroke, 1, on the way).
struct PidProblem {
  std::string expected, found;
};
std::vector<PidProblem> pid_problems(ControllerConfig& c, int motor);
// One controller.pid.<drive> key's value, as the file's loader and jointctl param set read it.
double read_pid_value(const control::PidKey& key, const config::YamlNode& node);
// What a cst drive's or a valve's loop needs at least (Pgain): the sentence's "expected".
const char* pgain_required(control::servo::AxisMode mode);

// The supervisor's encoder-jump bound per joint (max_step), from its speed limit; allocates
// nothing (the live parameters re-derive it between two cycles).
void derive_step_bounds(ControllerConfig& c);

// The check of safety.min_following_error against following_error, joint j: what is expected,
// and what was found ("0.2 > 0.1 on joint 2"); the file's loader and the live parameters say
// the same.
inline constexpr const char* kFollowingErrorOrder =
    "min_following_error <= following_error (the limit at rest is the smaller)";
std::string following_error_order_found(const control::safety::SupervisorModel& s, int j);

// bus_uri overrides the bus of a single-bus configuration (jointd --bus).
ControllerConfig load_controller_config(const std::string& file,
                                        const std::optional<std::string>& bus_uri = std::nullopt);

}  // namespace jointd::daemon
