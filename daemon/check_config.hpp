// `jointd --check-config`: read the whole configuration the daemon would run (robot, drive train,
// CANopen buses), validate it, and print what follows from it: the joint limits, the joint limits
// the motors can guarantee through the transmission, the worst-case load of every CAN bus, and
// each position loop as the book's models see it (controller_config/servo_gains.hpp), and the DDS
// mode (unsecured or secured, with the security directory's files checked as starting checks them).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

namespace jointd::daemon {

struct CheckConfigOptions {
  std::string config_file;             // robot YAML (with transmission:, canopen: sections)
  std::optional<std::string> bus_uri;  // --bus: overrides the bus of a single-bus config
  bool in_process_rig = false;         // --in-process-rig, or no --config: the rig is checked too
  // DDS: how the daemon would meet its clients (the mode is printed, the security files checked).
  bool dds = true;
  int dds_domain = 0;
  std::string dds_profile = {};
  std::string security_dir = {};  // "": unsecured
  std::string name = {};          // "": the robot's
};

// Runs prepare_startup (daemon/startup.hpp), the checks starting runs. 0: the configuration
// starts; 2: it is refused (config errors, a bus over its ceiling, a joint limit beyond its
// motors, an unstable position loop, a rig that cannot be built), with the reasons on `err`. The report goes to `out`,
// ending with what only the drives can answer (not checked).
int check_config(const CheckConfigOptions& options, std::ostream& out, std::ostream& err);

}  // namespace jointd::daemon
