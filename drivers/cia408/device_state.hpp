// CiA 408 device state machine (DSM), master side: the state decoded from the device status word
// (0x6041 bits 0-3, R M H D) and the device control word (0x6040) that asks for the requested
// state. The device walks one state per step (DISABLED → HOLD → ACTIVE); the master sends the
// target's bits and the device gets there. Faults are reset by a rising edge of control word
// bit 3 (R), only when asked for.
#pragma once

#include <cstdint>
#include <string_view>

namespace jointd::cia408 {

enum class DeviceState : std::uint8_t {
  kNotReady,       // 0000: powering up, spool fail-safe
  kInit,           // 1000: parameters may be set, function disabled
  kDisabled,       // 1001: actual values available, spool fail-safe
  kHold,           // 1011: the loop runs on the hold set point (0x6314)
  kActive,         // 1111: the bus set points are effective
  kFaultDisabled,  // 0001
  kFaultHold,      // 0011
  kFaultReaction,  // 0111
};
std::string_view to_string(DeviceState s);  // "DISABLED", "FAULT_HOLD", ...

// Unknown bit patterns decode as NOT_READY.
DeviceState decode_status_word(std::uint16_t status_word);
bool is_fault(DeviceState s);

namespace sw {
inline constexpr std::uint16_t kD = 1u << 0;
inline constexpr std::uint16_t kH = 1u << 1;
inline constexpr std::uint16_t kM = 1u << 2;
inline constexpr std::uint16_t kR = 1u << 3;
inline constexpr std::uint16_t kStateMask = 0x000F;
// Device-specific detail bits (spec: bits 9-11).
inline constexpr std::uint16_t kRampRunning = 1u << 9;
inline constexpr std::uint16_t kLimitTouched = 1u << 10;
inline constexpr std::uint16_t kControlDeviation = 1u << 11;
// The state bits a device reports in each state (for the rig and test slaves).
std::uint16_t for_state(DeviceState s);
}  // namespace sw

namespace cw {
inline constexpr std::uint16_t kDisabled = 0x0001;  // …001
inline constexpr std::uint16_t kHold = 0x0003;      // …011
inline constexpr std::uint16_t kActive = 0x0007;    // …111
inline constexpr std::uint16_t kReset = 0x0008;     // R: rising edge resets a fault
inline constexpr std::uint16_t kCommandMask = 0x000F;
}  // namespace cw

enum class ValveRequest : std::uint8_t {
  kInit,      // function off (control word 0)
  kDisabled,  // actual values, spool fail-safe
  kHold,      // holding on the hold set point
  kActive,    // following the bus set points
};

class DeviceStateMachine {
 public:
  void request(ValveRequest r) { request_ = r; }
  ValveRequest requested() const { return request_; }
  // Arms one fault reset: the next steps in a fault state send R low, then high.
  void request_fault_reset() {
    reset_armed_ = true;
    reset_phase_ = 0;
  }
  // One cycle: decode the status word, return the control word bits to send.
  std::uint16_t step(std::uint16_t status_word);

  DeviceState state() const { return state_; }
  bool active() const { return state_ == DeviceState::kActive; }
  bool faulted() const { return is_fault(state_); }
  std::uint32_t cycles_in_state() const { return cycles_in_state_; }
  std::uint64_t faults_seen() const { return faults_seen_; }

 private:
  ValveRequest request_ = ValveRequest::kDisabled;
  DeviceState state_ = DeviceState::kNotReady;
  bool reset_armed_ = false;
  std::uint8_t reset_phase_ = 0;
  std::uint32_t cycles_in_state_ = 0;
  std::uint64_t faults_seen_ = 0;
  bool first_ = true;
};

}  // namespace jointd::cia408
