// Fault injection for the rig: what can go wrong, when, and for how long. Parsed from
// `--fault` strings (`kind:key=value:...`, e.g. `drive_fault:node=2:t=1.5:code=0x2310`,
// `silent:node=3:t=2`, `frame_loss:p=0.01`, `frame_delay:ms=3`, `bus_off:t=1:for=0.5`,
// `encoder_jump:node=1:t=1:counts=1000`, `locked_rotor:node=2:t=1`, `valve_saturation:node=4:t=1`,
// `reboot:node=2:t=3`, and for CiA 408 valves `supply_loss:node=1:t=1`, `valve_stuck:node=1:t=1`,
// `transducer_failure:node=1:t=1`) or built directly by tests. Every fault takes optional `t=`
// (start, s, default 0) and `for=` (duration, s, default: to the end; for reboot: how long the node
// is without power, default 0).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace jointd::rig {

enum class FaultKind : std::uint8_t {
  kDriveFault,         // node, code: the drive faults and sends EMCY
  kSilent,             // node: sends nothing, answers nothing (no heartbeat, no PDOs, no SDO)
  kFrameLoss,          // p: each frame on the wire (both ways) is lost with this probability
  kFrameDelay,         // ms: every frame the rig sends is delayed
  kBusOff,             // the rig's controller is bus-off: nothing in or out
  kEncoderJump,        // node, counts: the position reading jumps
  kLockedRotor,        // node: stuck brake / locked rotor
  kValveSaturation,    // node: the servo valve sticks fully open
  kReboot,             // node: power cycle (off for `for` s), then boots with its defaults
  kSupplyLoss,         // node: the hydraulic supply of the valve's axis fails (P_s falls to tank)
  kValveStuck,         // node: the valve's spool sticks where it is (dirt, a seized spool)
  kTransducerFailure,  // node: the position transducer (valve input or encoder node) fails
};
std::string_view to_string(FaultKind k);

struct FaultSpec {
  FaultKind kind = FaultKind::kDriveFault;
  double t = 0.0;          // s
  double duration = -1.0;  // s; < 0: until the end
  std::uint8_t node = 0;
  std::uint16_t code = 0x1000;
  double probability = 0.0;
  double delay_ms = 0.0;
  std::int64_t counts = 0;
  std::string text;  // as given (for the log)
};

// Accepted ranges (parse_fault refuses anything outside, naming the spec, key, range and value):
// t, for in [0, 86400] s; p in [0, 1]; ms in (0, 1000]; node in [1, 127]; code in
// [0x0001, 0xFFFF]; counts in ±(2³¹ − 1), not 0.
inline constexpr double kMaxFaultTimeS = 86400.0;
inline constexpr double kMaxFrameDelayMs = 1000.0;
inline constexpr std::int64_t kMaxEncoderJump = 2147483647;

// Parses one --fault string; nullopt with *error saying which part was wrong, e.g.
// "--fault frame_delay:ms=1e9: ms must be in (0, 1000], got 1e9".
std::optional<FaultSpec> parse_fault(std::string_view text, std::string* error);

}  // namespace jointd::rig
