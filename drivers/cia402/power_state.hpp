// CiA 402 power state machine, master side: the state decoded from the statusword (0x6041) and
// the controlword (0x6040) that walks the drive toward the requested state one transition per
// cycle. Faults are reset by a rising edge of controlword bit 7, only when asked for.
#pragma once

#include <cstdint>
#include <string_view>

namespace jointd::cia402 {

enum class PowerState : std::uint8_t {
  kNotReadyToSwitchOn,
  kSwitchOnDisabled,
  kReadyToSwitchOn,
  kSwitchedOn,
  kOperationEnabled,
  kQuickStopActive,
  kFaultReactionActive,
  kFault,
};
std::string_view to_string(PowerState s);

PowerState decode_statusword(std::uint16_t statusword);

namespace sw {
inline constexpr std::uint16_t kReadyToSwitchOn = 1u << 0;
inline constexpr std::uint16_t kSwitchedOn = 1u << 1;
inline constexpr std::uint16_t kOperationEnabled = 1u << 2;
inline constexpr std::uint16_t kFault = 1u << 3;
inline constexpr std::uint16_t kVoltageEnabled = 1u << 4;
inline constexpr std::uint16_t kQuickStop = 1u << 5;  // active low
inline constexpr std::uint16_t kSwitchOnDisabled = 1u << 6;
inline constexpr std::uint16_t kWarning = 1u << 7;
inline constexpr std::uint16_t kRemote = 1u << 9;
inline constexpr std::uint16_t kTargetReached = 1u << 10;
inline constexpr std::uint16_t kInternalLimit = 1u << 11;
inline constexpr std::uint16_t kOpMode12 = 1u << 12;  // CSP: target ignored; homing: attained
inline constexpr std::uint16_t kOpMode13 = 1u << 13;  // CSP: following error; homing: error
inline constexpr std::uint16_t kHomingAttained = kOpMode12;  // in homing mode (6)
inline constexpr std::uint16_t kHomingError = kOpMode13;     // in homing mode (6)
// The statusword a drive reports in each state (for test slaves and the rig).
std::uint16_t for_state(PowerState s);
}  // namespace sw

namespace cw {
inline constexpr std::uint16_t kDisableVoltage = 0x0000;
inline constexpr std::uint16_t kShutdown = 0x0006;
inline constexpr std::uint16_t kSwitchOn = 0x0007;
inline constexpr std::uint16_t kDisableOperation = 0x0007;
inline constexpr std::uint16_t kEnableOperation = 0x000F;
inline constexpr std::uint16_t kQuickStop = 0x0002;
inline constexpr std::uint16_t kFaultReset = 0x0080;
inline constexpr std::uint16_t kHalt = 0x0100;
inline constexpr std::uint16_t kHomingStart = 0x0010;  // bit 4 in homing mode
inline constexpr std::uint16_t kCommandMask = 0x008F;
}  // namespace cw

// What the master wants the drive to be.
enum class DriveRequest : std::uint8_t {
  kDisabled,          // switch on disabled (no torque)
  kSwitchedOn,        // powered, not following
  kOperationEnabled,  // following setpoints
  kQuickStop,         // stop with the 0x605A reaction
};

class PowerStateMachine {
 public:
  void request(DriveRequest r) { request_ = r; }
  DriveRequest requested() const { return request_; }
  // Arms one fault reset: the next steps in Fault send bit 7 low, then high.
  void request_fault_reset() {
    reset_armed_ = true;
    reset_phase_ = 0;
  }

  // One cycle: decode the statusword, return the controlword command bits (0x008F) to send.
  std::uint16_t step(std::uint16_t statusword);

  PowerState state() const { return state_; }
  bool enabled() const { return state_ == PowerState::kOperationEnabled; }
  bool faulted() const {
    return state_ == PowerState::kFault || state_ == PowerState::kFaultReactionActive;
  }
  std::uint32_t cycles_in_state() const { return cycles_in_state_; }
  std::uint64_t faults_seen() const { return faults_seen_; }

 private:
  DriveRequest request_ = DriveRequest::kDisabled;
  PowerState state_ = PowerState::kNotReadyToSwitchOn;
  bool reset_armed_ = false;
  std::uint8_t reset_phase_ = 0;  // 0: send bit 7 low, 1..: hold high
  std::uint32_t cycles_in_state_ = 0;
  std::uint64_t faults_seen_ = 0;
  bool first_ = true;
};

}  // namespace jointd::cia402
