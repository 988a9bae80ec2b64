// Everything jointd loads and checks before it opens a bus, in one function shared by start-up
// (daemon_run.cpp) and `jointd --check-config` (check_config.cpp), so that --check-config accepts
// exactly the files that start: the robot, its transmission, the controller / safety sections,
// the drive binding, modes and PDOs, the joint limits against what the motors deliver, the
// stability of every position loop by the book's models (controller_config/servo_gains.hpp), every
// bus' load budget, and — when the drives are served by the in-process rig — the rig itself (its
// plants, from the file's `drives: plants:` or derived from the file, rig/sim/default_plant).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controller_config/controller_config.hpp"
#include "controller_config/servo_gains.hpp"
#include "daemon/in_process_rig.hpp"

namespace jointd::daemon {

struct StartupOptions {
  std::optional<std::string> config;   // robot file or shipped name; none: puma560, in-process
  std::optional<std::string> bus_uri;  // --bus: overrides the bus of a single-bus config
  bool in_process_rig = false;         // --in-process-rig
};

struct Startup {
  ControllerConfig config;
  // The drives are served inside jointd: no --config, --in-process-rig, a loopback:// --bus, or
  // a file whose buses are all loopback:// (docs/controller.md).
  bool in_process = false;
  std::unique_ptr<InProcessRig> rig;  // built when in_process and nothing was refused
  // Sentences that refuse the file (a bus over its ceiling, a joint limit beyond its motors);
  // empty: the file starts. The bus-load tables go to `bus_budget`.
  std::vector<std::string> refusals;
  std::string bus_budget;
  // The position loops as the book's models see them; an unstable one is among the refusals.
  std::vector<AxisGains> gains;
  // What the rig took from where (journal / --check-config), one line each.
  std::vector<std::string> rig_notes;
};

// Throws config::ConfigError (every problem, file:line:col) for a file that cannot be read.
Startup prepare_startup(const StartupOptions& options);

}  // namespace jointd::daemon
