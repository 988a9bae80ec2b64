// One CiA 402 axis over the master's process images: reads statusword and actual values (SI
// out), writes controlword, mode and the target of the active cyclic mode (SI in). Per cycle,
// allocation-free and exception-free. Configuration (mode, scaling, quick-stop and fault-reaction
// option codes) becomes SDO writes for the boot sequence.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "drivers/canopen/process_data.hpp"
#include "drivers/canopen/sdo_write.hpp"
#include "drivers/cia402/modes.hpp"
#include "drivers/cia402/objects.hpp"
#include "drivers/cia402/power_state.hpp"
#include "drivers/cia402/scaling.hpp"

namespace jointd::cia402 {

// Homing mode (6) settings, SI at the motor: written to 0x6098, 0x6099:1/2, 0x609A, 0x607C.
struct HomingConfig {
  std::int8_t method = homing_method::kCurrentPosition;  // 0x6098
  double switch_speed = 0.0;                             // rad/s, 0x6099:1 (> 0)
  double zero_speed = 0.0;                               // rad/s, 0x6099:2 (> 0)
  double acceleration = 0.0;                             // rad/s², 0x609A (> 0)
  std::int32_t home_offset = 0;  // 0x607C, counts: 0x6064 reads this at the home position
};

// Software position limits 0x607D (rad, through the scaling); min <= max.
struct PositionLimits {
  double min = 0.0, max = 0.0;
};

struct DriveConfig {
  Mode mode = Mode::kCyclicPosition;
  DriveScaling scaling;
  std::optional<std::int16_t> quick_stop_option;        // 0x605A (0..8)
  std::optional<std::int16_t> fault_reaction_option;    // 0x605E (0..4)
  std::optional<std::int16_t> abort_connection_option;  // 0x6007 (reaction to host loss)
  std::optional<std::uint16_t> rated_torque_mnm;        // written to 0x6076 if set
  std::optional<double> quick_stop_deceleration;        // rad/s² (> 0), 0x6085 in velocity units/s
  std::optional<HomingConfig> homing;
  std::optional<PositionLimits> position_limits;
};

// The SDO writes that put this configuration on the drive (checked: option codes in range,
// speeds and decelerations positive and finite, limits ordered).
// Throws std::invalid_argument naming the bad value (configuration time only).
std::vector<canopen::SdoWrite> drive_boot_writes(const DriveConfig& config);

struct DriveFeedback {
  PowerState state = PowerState::kNotReadyToSwitchOn;
  std::uint16_t statusword = 0;
  Mode mode_display = Mode::kNone;
  double position = 0;  // rad (motor side)
  double velocity = 0;  // rad/s
  double torque = 0;    // N·m
  bool warning = false;
  bool target_reached = false;
  bool following_error = false;  // CSP: statusword bit 13
  bool homing_attained = false;  // homing: bit 12
  bool homing_error = false;     // homing: bit 13
  std::uint16_t error_code = 0;  // 0x603F if mapped
};

struct DriveCommand {
  DriveRequest request = DriveRequest::kDisabled;
  std::optional<Mode> mode;  // default: the configured cyclic mode; kHoming on request
  double position = 0;       // CSP target, rad
  double velocity = 0;       // CSV target, or CSP velocity feed-forward (0x60B1)
  double torque = 0;         // CST target, or torque feed-forward (0x60B2)
  bool halt = false;
  bool start_homing = false;  // bit 4 while in homing mode
  bool brake = false;         // 0x60FE:1 bit 0 (where mapped, and the drive hands it over)
};

class Drive {
 public:
  Drive() = default;
  explicit Drive(const DriveConfig& config) : config_(config) {}

  DriveFeedback read(const canopen::ProcessData& feedback) const;
  // Runs the power state machine on the latest statusword and fills the command image.
  void write(const DriveCommand& command, const canopen::ProcessData& feedback,
             canopen::ProcessData& out);

  void request_fault_reset() { machine_.request_fault_reset(); }
  const PowerStateMachine& machine() const { return machine_; }
  const DriveConfig& config() const { return config_; }

 private:
  DriveConfig config_;
  PowerStateMachine machine_;
};

}  // namespace jointd::cia402
