// CiA 408 (fluid power: proportional valves) objects, named once for every side of the wire: the
// driver's boot writes and slots (valve.hpp), the robot file's PDO map names
// (config/canopen_loader.cpp), the rig's valve nodes (rig/node/valve_device.cpp) and the docs
// (docs/hydraulics.md). Numbering as in ../shared/spec/cia408-essentials.md: the device control
// and status words share 0x6040/0x6041 with CiA 402; the set points and actual values are
// sub-index 1 of their records (channel 1). INT16 spool values are fractions of full stroke in
// the device's own scale (the configuration's spool_full_scale); axis positions are INT32 counts.
#pragma once

#include <cstdint>
#include <string_view>

#include "drivers/canopen/profile_object.hpp"

namespace jointd::cia408 {

// 0x1000 low word of a valve.
inline constexpr std::uint16_t kProfile = 408;

namespace obj {
inline constexpr std::uint16_t kDeviceControlWord = 0x6040;   // UNSIGNED16
inline constexpr std::uint16_t kDeviceStatusWord = 0x6041;    // UNSIGNED16
inline constexpr std::uint16_t kDeviceMode = 0x6042;          // INTEGER8, 1 = set points via bus
inline constexpr std::uint16_t kControlMode = 0x6043;         // INTEGER8 (control_mode.hpp)
inline constexpr std::uint16_t kSpoolSetPoint = 0x6300;       // :1 INTEGER16
inline constexpr std::uint16_t kSpoolActual = 0x6301;         // :1 INTEGER16
inline constexpr std::uint16_t kSpoolHoldSetPoint = 0x6314;   // :1 INTEGER16 (used in HOLD)
inline constexpr std::uint16_t kSpoolDeviation = 0x6350;      // :1 INTEGER16 set point − actual
inline constexpr std::uint16_t kAxisVelocityActual = 0x6501;  // :1 INTEGER32 counts/s
inline constexpr std::uint16_t kAxisPositionActual = 0x6601;  // :1 INTEGER32 transducer counts
inline constexpr std::uint16_t kAxisDemand = 0x6610;          // :1 INTEGER32 (axis position mode)
inline constexpr std::uint8_t kChannel = 1;                   // the sub-index of the records above
}  // namespace obj

// EMCY codes a valve sends (CiA 301 classes; the two device-specific ones are jointd's rig
// valve's, documented in docs/hydraulics.md). What a master's supervisor maps to fault classes.
namespace emcy_code {
inline constexpr std::uint16_t kTransducer = 0x7300;      // sensor: the position transducer
inline constexpr std::uint16_t kHeartbeat = 0x8130;       // the master's heartbeat was lost
inline constexpr std::uint16_t kSupplyPressure = 0xFF01;  // supply pressure below its minimum
inline constexpr std::uint16_t kSpoolDeviation = 0xFF02;  // spool does not follow (stuck)
}  // namespace emcy_code
// "supply pressure low", ...; empty for a code that is not one of the above.
std::string_view emcy_text(std::uint16_t code);

inline constexpr std::int8_t kDeviceModeSetPointViaBus = 1;  // 0x6042

// One row per object the profile uses (drivers/canopen/profile_object.hpp).
using canopen::ProfileObject;

inline constexpr ProfileObject kObjects[] = {
    {"device_control_word", obj::kDeviceControlWord, 0, 16, false, true, true,
     "device control word"},
    {"device_status_word", obj::kDeviceStatusWord, 0, 16, false, false, true, "device status word"},
    {"device_mode", obj::kDeviceMode, 0, 8, true, true, false, "device mode"},
    {"control_mode", obj::kControlMode, 0, 8, true, true, false, "control mode"},
    {"spool_set_point", obj::kSpoolSetPoint, obj::kChannel, 16, true, true, true,
     "spool position set point"},
    {"spool_actual", obj::kSpoolActual, obj::kChannel, 16, true, false, true,
     "spool position actual value"},
    {"spool_hold_set_point", obj::kSpoolHoldSetPoint, obj::kChannel, 16, true, true, false,
     "spool position hold set point"},
    {"spool_deviation", obj::kSpoolDeviation, obj::kChannel, 16, true, false, true,
     "spool position control deviation"},
    {"axis_velocity_actual", obj::kAxisVelocityActual, obj::kChannel, 32, true, false, true,
     "axis velocity actual value"},
    {"axis_position_actual", obj::kAxisPositionActual, obj::kChannel, 32, true, false, true,
     "axis position actual value"},
    {"axis_demand", obj::kAxisDemand, obj::kChannel, 32, true, true, true,
     "axis position demand value"},
};

// nullptr when the name / address is not one of the profile's.
const ProfileObject* find_object(std::string_view name);
const ProfileObject* find_object(std::uint16_t index, std::uint8_t sub);

}  // namespace jointd::cia408
