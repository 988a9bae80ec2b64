// The DDS subcommands' shared pieces: their common options and the JSON they print (one object
// per line; state names as strings, joints with their names).
#pragma once

#include "cli/args.hpp"
#include "protocol/controller_port.hpp"
#include "protocol/idl/jointd_msgs.h"
#include "tools/dds_client.hpp"
#include "tools/json.hpp"

namespace jointd::tools {

// --dds-domain N (0..232, default 0), --dds-profile FILE, --timeout S (> 0, default 3).
DdsCommandOptions read_dds_options(cli::Args& args);

json::Value status_json(const jointd_msgs::Status& s, const protocol::ControllerInfo& info);
json::Value event_json(const jointd_msgs::Event& e);
// {"id", "accepted", "code", "reason"} (+ "error" = the reason when refused, + "joint", numbered
// from 1, when the reason names one).
json::Value ack_json(const jointd_msgs::CommandAck& a);

}  // namespace jointd::tools
