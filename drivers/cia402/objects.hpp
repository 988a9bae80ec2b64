// CiA 402 objects and homing methods named once for every side of the wire: the drivers' boot
// writes (drive.hpp) and process-data slots (drivers/canopen/process_data.hpp), the robot file's
// PDO map names (config/canopen_loader.cpp) and the rig's drive nodes (rig/node/drive_node.cpp,
// also the drivers' tests' slave). Units as CiA 402 gives them: position units (counts), velocity
// units, velocity units per second for accelerations.
#pragma once

#include <cstdint>
#include <string_view>

#include "drivers/canopen/profile_object.hpp"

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

// The profile's process data, one row per object (drivers/canopen/profile_object.hpp); the order
// is the fixed process-data slots' (canopen::slot::kControlword = row 0, ...).
using canopen::ProfileObject;

inline constexpr ProfileObject kObjects[] = {
    {"controlword", 0x6040, 0, 16, false, true, true, "controlword"},
    {"statusword", 0x6041, 0, 16, false, false, true, "statusword"},
    {"mode", 0x6060, 0, 8, true, true, true, "modes of operation"},
    {"mode_display", 0x6061, 0, 8, true, false, true, "modes of operation display"},
    {"position_actual", 0x6064, 0, 32, true, false, true, "position actual value"},
    {"velocity_actual", 0x606C, 0, 32, true, false, true, "velocity actual value"},
    {"torque_actual", 0x6077, 0, 16, true, false, true, "torque actual value"},
    {"target_position", 0x607A, 0, 32, true, true, true, "target position"},
    {"target_velocity", 0x60FF, 0, 32, true, true, true, "target velocity"},
    {"target_torque", 0x6071, 0, 16, true, true, true, "target torque"},
    {"velocity_offset", 0x60B1, 0, 32, true, true, true, "velocity offset"},
    {"torque_offset", 0x60B2, 0, 16, true, true, true, "torque offset"},
    {"error_code", 0x603F, 0, 16, false, false, true, "error code"},
    {"current_actual", 0x6078, 0, 16, true, false, true, "current actual value"},
    {"following_error", 0x60F4, 0, 32, true, false, true, "following error actual value"},
    {"digital_inputs", 0x60FD, 0, 32, false, false, true, "digital inputs"},
    {"digital_outputs", 0x60FE, 1, 32, false, true, true, "digital outputs (bit 0: brake)"},
};

// nullptr when the name / address is not one of the table's.
const ProfileObject* find_object(std::string_view name);
const ProfileObject* find_object(std::uint16_t index, std::uint8_t sub);

}  // namespace jointd::cia402
