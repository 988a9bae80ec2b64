// Something worth telling every client about (jointd/events: reliable, transient local): state
// changes, faults and their clearing, drive emergencies. Fixed-size, from the loop via an SPSC
// ring; the bridge turns it into text.
#pragma once

#include <cstdint>
#include <string>

#include "protocol/controller_state.hpp"

namespace jointd::protocol {

enum class EventKind : std::uint8_t {
  kStateChanged,  // from → to
  kFault,         // fault, joint, value
  kFaultCleared,
  kEmergency,       // a drive's EMCY: joint, code
  kMotionFinished,  // a move reached its target
  kEventsLost,      // the ring was full: `value` events were dropped
  kLateCycle,       // a cycle woke `value` s after its deadline (more than two periods)
  kNodeRebooted,    // reset_fault booted a node again: joint (its motor's), code = node id,
                    // value = s from reset communication to its first TPDO
  kParamChanged,    // a live parameter took its new value between two cycles: joint = its
                    // index (ControllerInfo.param_names), value (new), previous
  kMotionStopped,   // a move ended before its target: stopped on its path (command_id), or a
                    // queued Cartesian move dropped by that stop before it began
};
std::string_view to_string(EventKind k);

inline constexpr std::uint8_t kNoCategory = 0xFF;  // a fault seen in a status, not its event

struct Event {
  std::int64_t stamp_ns = 0;
  EventKind kind = EventKind::kStateChanged;
  ControllerState from = ControllerState::kUnconfigured, to = ControllerState::kUnconfigured;
  FaultKind fault = FaultKind::kNone;
  int joint = -1;
  double value = 0;
  std::uint32_t code = 0;
  std::uint64_t command_id = 0;
  int coupled = -1;           // kFault of a coupled limit: its index (ControllerInfo)
  std::uint8_t category = kNoCategory;  // kFault: the stop category taken (0, 1, 2)
  bool path = false;          // kFault: the stop keeps to the path
  bool at_rest = false;       // kFault: nothing was moving (no stop to make)
  double previous = 0;        // kParamChanged: the value before
};

struct ControllerInfo;

// One line for people, with the arm's names: "fault following_error on joint 2 (j2): 0.0312,
// stop category 1 on the path", "fault drive_fault on joint 2 (j2): code 0x2310 (current)",
// "fault position_limit: coupled limit upper_arm_to_horizontal 0.7101 outside [-0.349, 0.698]",
// "state inactive -> active".
std::string describe(const Event& e, const ControllerInfo& info);

}  // namespace jointd::protocol
