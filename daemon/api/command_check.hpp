// The checks a command passes before it reaches the loop (shape, finiteness, limits), and the
// sentence that explains an ack to a person. Non-real-time (the bridge thread).
#pragma once

#include <optional>
#include <string>

#include "daemon/api/command.hpp"
#include "daemon/api/controller_port.hpp"

namespace jointd::daemon {

// A step's bounds (kStep): a position step at most half the joint's following-error limit at
// rest (the step is that following error at first; the other half is the margin for its
// overshoot), a velocity step at most half the joint's velocity limit, held 0 < T <= 10 s.
constexpr double kStepFraction = 0.5;
constexpr double kMaxStepDuration = 10.0;
double step_bound(const ControllerInfo& info, int joint, StepMode mode);

// nullopt when the command may go to the loop; else the refusal (code, joint, value).
std::optional<CommandAck> check_command(const Command& command, const ControllerInfo& info);

// "accepted", or why not: "joint 2 (j2): target position 3.5 outside [-2.7, 2.7]".
std::string describe(const CommandAck& ack, const ControllerInfo& info);

}  // namespace jointd::daemon
