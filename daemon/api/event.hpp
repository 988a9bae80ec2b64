// Something worth telling every client about (jointd/events: reliable, transient local): state
// changes, faults and their clearing, drive emergencies. Fixed-size, from the loop via an SPSC
// ring; the bridge turns it into text.
#pragma once

#include <cstdint>
#include <string>

#include "daemon/api/controller_state.hpp"

namespace jointd::daemon {

enum class EventKind : std::uint8_t {
  kStateChanged,  // from → to
  kFault,         // fault, joint, value
  kFaultCleared,
  kEmergency,       // a drive's EMCY: joint, code
  kMotionFinished,  // a move reached its target
  kEventsLost,      // the ring was full: `value` events were dropped
  kLateCycle,       // a cycle woke `value` s after its deadline (more than two periods)
};
std::string_view to_string(EventKind k);

struct Event {
  std::int64_t stamp_ns = 0;
  EventKind kind = EventKind::kStateChanged;
  ControllerState from = ControllerState::kUnconfigured, to = ControllerState::kUnconfigured;
  FaultKind fault = FaultKind::kNone;
  int joint = -1;
  double value = 0;
  std::uint32_t code = 0;
  std::uint64_t command_id = 0;
};

// One line for people: "fault following_error joint 2 value 0.0312", "state inactive -> active".
std::string describe(const Event& e);

}  // namespace jointd::daemon
