// Why the safety supervisor stops the arm. The first cause latches the controller's fault; the
// names are what status, events and jointctl print.
#pragma once

#include <cstdint>
#include <string_view>

namespace jointd::control::safety {

enum class FaultKind : std::uint8_t {
  kNone,
  kFollowingError,  // |q_d − q| above the joint's limit
  kPositionLimit,   // measured joint position outside [min, max] by more than the margin
  kVelocityLimit,   // measured joint speed above its limit by more than the margin
  kDriveFault,      // a drive reports CiA 402 fault / fault reaction active
  kCommunication,   // heartbeat lost, TPDOs stale, node rebooted, bus off
  kEmergency,       // an EMCY (other than "error reset") from a drive
  kTransmission,    // motor → joint map failed (encoder not referenced, outside its range)
  kOverrun,         // the cycle missed its deadline too many times in a row
  kEnableTimeout,   // a drive did not reach "operation enabled" in time
  kQuickStop,       // an operator quick stop (a fault state: reset to go on)
};
std::string_view to_string(FaultKind f);

}  // namespace jointd::control::safety
