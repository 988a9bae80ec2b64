// A command sample as the bridge takes it (docs/dds.md): anything a client can put in a sample
// (an unknown kind, wrong counts, NaN) becomes a refusal with a reason, and what passes is checked
// as the port checks it (daemon/command_check.hpp). The client's half is protocol/dds/convert.hpp.
#pragma once

#include <optional>
#include <string>

#include "protocol/command.hpp"
#include "protocol/controller_port.hpp"
#include "protocol/idl/jointd_msgs.h"

namespace jointd::dds {

// Bridge side: the command for ControllerPort::submit, or the refusal and its reason.
struct DecodedCommand {
  std::optional<protocol::Command> command;
  protocol::CommandAck refusal;  // when !command
  std::string reason;          // when !command
};
DecodedCommand from_msg(const jointd_msgs::Command& msg, const protocol::ControllerInfo& info);

}  // namespace jointd::dds
