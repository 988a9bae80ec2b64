// Translation between the controller's plain structs (protocol/) and the DDS samples
// (protocol/idl/). Pure functions, tested without sockets. Incoming commands are decoded and
// checked on the bridge's side (daemon/dds/command_decode.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "protocol/command.hpp"
#include "protocol/controller_port.hpp"
#include "protocol/event.hpp"
#include "protocol/idl/jointd_msgs.h"
#include "protocol/idl/ros2_joint_state.h"
#include "protocol/status.hpp"

namespace jointd::dds {

jointd_msgs::ControllerInfo to_msg(const protocol::ControllerInfo& info);
protocol::ControllerInfo from_msg(const jointd_msgs::ControllerInfo& msg);
jointd_msgs::ParamList to_msg(const protocol::ParamList& list);
protocol::ParamList from_msg(const jointd_msgs::ParamList& msg);

// `out` is reused between calls (its sequences keep their capacity). Joints: status.dofs;
// motors: info.motor_names.size() (both capped at kMaxJoints).
void to_msg(const protocol::Status& status, const protocol::ControllerInfo& info,
            jointd_msgs::Status& out);
// rt/joint_states: names from info, measured position / velocity / effort. The header stamp is
// status.stamp_ns + stamp_offset_ns (the bridge maps the loop's monotonic clock to wall time,
// which is what ROS 2 tools expect); frame_id stays empty.
void to_joint_state(const protocol::Status& status, const protocol::ControllerInfo& info,
                    std::int64_t stamp_offset_ns, sensor_msgs::msg::dds_::JointState_& out);

jointd_msgs::Event to_msg(const protocol::Event& event,
                          const std::string& text);  // text: describe(event, info)
protocol::Event from_msg(const jointd_msgs::Event& msg);

jointd_msgs::CommandAck to_msg(const protocol::CommandAck& ack, const std::string& reason);

// Client side: a command as it goes on the wire (dofs values of each array).
jointd_msgs::Command to_msg(const protocol::Command& command);

}  // namespace jointd::dds
