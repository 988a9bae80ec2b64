#include "daemon/api/event.hpp"

#include <cstdio>

namespace jointd::daemon {

std::string_view to_string(EventKind k) {
  switch (k) {
    case EventKind::kStateChanged:
      return "state_changed";
    case EventKind::kFault:
      return "fault";
    case EventKind::kFaultCleared:
      return "fault_cleared";
    case EventKind::kEmergency:
      return "emergency";
    case EventKind::kMotionFinished:
      return "motion_finished";
    case EventKind::kEventsLost:
      return "events_lost";
    case EventKind::kLateCycle:
      return "late_cycle";
  }
  return "unknown";
}

std::string describe(const Event& e) {
  char buf[160];
  switch (e.kind) {
    case EventKind::kStateChanged:
      std::snprintf(buf, sizeof buf, "state %s -> %s", std::string(to_string(e.from)).c_str(),
                    std::string(to_string(e.to)).c_str());
      break;
    case EventKind::kFault:
      if (e.joint >= 0)
        std::snprintf(buf, sizeof buf, "fault %s joint %d value %.6g",
                      std::string(to_string(e.fault)).c_str(), e.joint + 1, e.value);
      else
        std::snprintf(buf, sizeof buf, "fault %s", std::string(to_string(e.fault)).c_str());
      break;
    case EventKind::kFaultCleared:
      std::snprintf(buf, sizeof buf, "fault %s cleared", std::string(to_string(e.fault)).c_str());
      break;
    case EventKind::kEmergency:
      std::snprintf(buf, sizeof buf, "emergency joint %d code 0x%04X", e.joint + 1,
                    static_cast<unsigned>(e.code));
      break;
    case EventKind::kMotionFinished:
      std::snprintf(buf, sizeof buf, "motion finished (command %llu)",
                    static_cast<unsigned long long>(e.command_id));
      break;
    case EventKind::kEventsLost:
      std::snprintf(buf, sizeof buf, "%.0f events lost (ring full)", e.value);
      break;
    case EventKind::kLateCycle:
      std::snprintf(buf, sizeof buf, "late cycle: woke %.1f ms after its deadline", e.value * 1e3);
      break;
  }
  return buf;
}

}  // namespace jointd::daemon
