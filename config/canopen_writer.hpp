// Writes a drive entry of `canopen: buses: drives:` as YAML that config/canopen_loader reads
// back to the same NodeConfig / DriveConfig (the round trip is tested): what jointctl canopen eds
// and jointctl commission print for the robot file. Keys at their loader defaults are left out.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "drivers/canopen/node_config.hpp"
#include "drivers/cia402/drive.hpp"

namespace jointd::config {

// One list item ("- name: ..."), every line indented by `indent` spaces. `comments` go on
// lines of their own before it ("# ..."), e.g. what an EDS said beyond the entry.
void write_drive_entry(std::ostream& os, const canopen::NodeConfig& node,
                       const cia402::DriveConfig& drive, int indent,
                       const std::vector<std::string>& comments = {});

// A number as the entry writes it: the shortest form that reads back to the same double.
std::string yaml_number(double v);

}  // namespace jointd::config
