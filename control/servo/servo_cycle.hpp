// The two halves of the servo pipeline around the planner (architecture.md, one control cycle):
//   measure(): motor feedback → joint state q, q̇, τ through the transmission;
//   command(): joint setpoint → motor setpoint (transmission inverse) + dynamics feed-forward
//              → per motor the drive's quantity (position, or PID velocity / torque).
// Allocation-free, exception-free; on a Result other than kOk the outputs keep their last values.
#pragma once

#include "control/servo/servo_model.hpp"
#include "kinematics/transmission/result.hpp"

namespace jointd::control::servo {

using transmission::Result;

Result measure(const ServoModel& model, ServoData& data, const MotorFeedback& feedback);

Result command(const ServoModel& model, ServoData& data, const JointSetpoint& setpoint,
               const MotorFeedback& feedback, MotorCommand& out);

// Forget the PID and the velocity estimator's history (on enable, after a fault).
void reset(const ServoModel& model, ServoData& data);

}  // namespace jointd::control::servo
