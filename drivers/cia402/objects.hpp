// CiA 402 objects and homing methods named once for both sides of the wire: the drivers' boot
// writes (drive.hpp) and the rig's drive nodes (rig/node/drive_node.cpp). Units as CiA 402 gives
// them: position units (counts), velocity units, velocity units per second for accelerations.
#pragma once

#include <cstdint>

namespace jointd::cia402 {

namespace obj {
inline constexpr std::uint16_t kQuickStopOption = 0x605A;        // INTEGER16, 0..8
inline constexpr std::uint16_t kModesOfOperation = 0x6060;       // INTEGER8
inline constexpr std::uint16_t kHomeOffset = 0x607C;             // INTEGER32, position units
inline constexpr std::uint16_t kSoftwarePositionLimit = 0x607D;  // sub 1 min, sub 2 max, INTEGER32
inline constexpr std::uint16_t kQuickStopDeceleration = 0x6085;  // UNSIGNED32, velocity units/s
inline constexpr std::uint16_t kHomingMethod = 0x6098;           // INTEGER8
inline constexpr std::uint16_t kHomingSpeeds = 0x6099;           // UNSIGNED32 subs, velocity units
inline constexpr std::uint8_t kHomingSpeedSwitch = 1;            // 0x6099:1 search for switch
inline constexpr std::uint8_t kHomingSpeedZero = 2;              // 0x6099:2 search for zero
inline constexpr std::uint16_t kHomingAcceleration = 0x609A;     // UNSIGNED32, velocity units/s
inline constexpr std::uint16_t kSupportedDriveModes = 0x6502;    // UNSIGNED32, bit per mode
}  // namespace obj

// 0x6098 values (CiA 402 homing methods) the rig implements; 35 is the older number of 37.
namespace homing_method {
inline constexpr std::int8_t kNone = 0;
inline constexpr std::int8_t kIndexNegative = 33;  // first index pulse in the negative direction
inline constexpr std::int8_t kIndexPositive = 34;  // first index pulse in the positive direction
inline constexpr std::int8_t kCurrentPositionOld = 35;  // the current position is home
inline constexpr std::int8_t kCurrentPosition = 37;
}  // namespace homing_method

}  // namespace jointd::cia402
