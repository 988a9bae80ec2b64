// The checks a command passes before it reaches the loop (shape, finiteness, limits), and the
// sentence that explains an ack to a person. Non-real-time (the bridge thread).
#pragma once

#include <optional>
#include <string>
#include <type_traits>

#include "control/planner/input_parameter.hpp"
#include "protocol/command.hpp"
#include "protocol/controller_port.hpp"

namespace jointd::daemon {

// The protocol's arrays are the planner's, so a command's go to the planner as they are.
static_assert(std::is_same_v<protocol::JointArray, control::planner::JointArray>);
static_assert(protocol::kMaxWaypoints == control::planner::kMaxWaypoints);

// A step's bound (kStep): kStepFraction of the joint's limit (protocol/command.hpp).
double step_bound(const protocol::ControllerInfo& info, int joint, protocol::StepMode mode);

// nullopt when the command may go to the loop; else the refusal (code, joint, value).
std::optional<protocol::CommandAck> check_command(const protocol::Command& command,
                                                  const protocol::ControllerInfo& info);

// "accepted", or why not: "joint 2 (j2): target position 3.5 outside [-2.7, 2.7]".
std::string describe(const protocol::CommandAck& ack, const protocol::ControllerInfo& info);

}  // namespace jointd::daemon
