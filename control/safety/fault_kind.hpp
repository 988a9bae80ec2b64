// Why the safety supervisor stops the arm. The first cause latches the controller's fault; the
// names are what status, events and jointctl print.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace jointd::control::safety {

enum class FaultKind : std::uint8_t {
  kNone,
  kFollowingError,  // |q_d − q| above the joint's limit
  kPositionLimit,   // measured joint position outside [min, max] by more than the margin
  kVelocityLimit,   // measured joint speed above its limit by more than the margin
  kDriveFault,      // a drive reports a fault: CiA 402 fault state or an active EMCY
  kCommunication,   // heartbeat lost, TPDOs stale, node rebooted, bus off
  kPlanner,         // the planner could not continue the motion (no path left to stop on)
  kTransmission,    // motor → joint map failed (encoder not referenced, outside its range)
  kOverrun,         // the cycle missed its deadline too many times in a row
  kEnableTimeout,   // a drive did not reach "operation enabled" in time
  kQuickStop,       // an operator quick stop (a fault state: reset to go on)
  kHoming,          // a drive's homing failed (its error bit, or no home within the timeout)
  kPressureLoss,    // a valve lost its supply pressure (its EMCY): the hydraulic axes cannot move
};
inline constexpr std::size_t kFaultKindCount =
    static_cast<std::size_t>(FaultKind::kPressureLoss) + 1;
std::string_view to_string(FaultKind f);
// The kind named s ("following_error", ...); false when there is none.
bool fault_kind_from_string(std::string_view s, FaultKind& out);

}  // namespace jointd::control::safety
