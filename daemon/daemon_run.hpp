// jointd's run: configuration → buses (the file's, --bus, or the in-process rig) → boot →
// the real-time thread (controller cycle paced by absolute deadlines) + the DDS bridge + the
// systemd notifications, until stop is set or --duration has passed → drives disabled → exit.
#pragma once

#include <atomic>
#include <optional>
#include <string>

#include "daemon/realtime_loop.hpp"

namespace jointd::daemon {

struct DaemonOptions {
  std::optional<std::string> config;  // robot file or shipped name; none: puma560, in-process rig
  std::optional<std::string> bus_uri;
  bool in_process_rig = false;  // forced on when no config or a loopback:// bus is given
  std::string can_trace;        // pcap file (LINKTYPE_CAN_SOCKETCAN); empty: none
  int dds_domain = 0;
  std::string dds_profile;  // Fast DDS XML profile file: widens the loopback-only default
  bool dds = true;
  std::string security_dir;  // DDS Security identity directory (dds/security.hpp); "": unsecured
  std::string name;          // the controller's name on the domain; "": the robot's
  double duration = -1;  // s of run time, < 0: until stopped
  RealtimeOptions realtime;
};

// 0: stopped cleanly; 1: boot or runtime failure (said on stderr); 2: configuration refused.
int run_daemon(const DaemonOptions& options, const std::atomic<bool>& stop);

}  // namespace jointd::daemon
