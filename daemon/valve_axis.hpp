// A CiA 408 valve seen by the controller as one more axis drive: its device state as the CiA 402
// power state the lifecycle waits for, its transducer as the axis position, and the drive
// request as the valve's. ACTIVE is "operation enabled" (the bus set points are effective), HOLD
// "switched on" (the valve holds its hold set point: the fail-safe stop of a hydraulic axis,
// so a drive's own quick stop is HOLD), DISABLED and INIT "switch on disabled", FAULT_* "fault".
// A spool axis' command is the servo's effort output (the spool per unit, torque's slot in
// cia402::DriveCommand); an axis-position valve takes the position as a CSP drive would.
#pragma once

#include "drivers/cia402/drive.hpp"
#include "drivers/cia408/valve.hpp"

namespace jointd::daemon {

cia402::PowerState power_state(cia408::DeviceState s);

cia402::DriveFeedback as_drive_feedback(const cia408::ValveFeedback& f);

cia408::ValveRequest valve_request(cia402::DriveRequest r);

cia408::ValveCommand as_valve_command(const cia402::DriveCommand& c);

}  // namespace jointd::daemon
