// jointd: the joint servo daemon (docs/architecture.md). Parses the command line (interfaces.md)
// and runs either --check-config or the daemon until SIGINT/SIGTERM.
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "cli/args.hpp"
#include "cli/interrupt.hpp"
#include "daemon/check_config.hpp"
#include "daemon/daemon_run.hpp"
#include "drivers/can/bus_uri.hpp"

namespace {
constexpr const char* kUsage =
    "usage: jointd [--config FILE|NAME] [--bus URI] [--in-process-rig] [--can-trace FILE.pcap]\n"
    "              [--dds-domain N] [--dds-profile FILE] [--no-dds] [--duration S]\n"
    "              [--name NAME] [--security DIR | --security-if-present DIR]\n"
    "              [--rt-priority N] [--cpu N] [--check-config] [--version]\n"
    "  --config        robot YAML (transmission:, canopen:, controller:, safety: sections);\n"
    "                  default: the shipped puma560 on the in-process rig\n"
    "  --bus URI       override the bus of a single-bus config (socketcan://can0,\n"
    "                  udp://127.0.0.1:15001?local=15000; loopback://NAME: in-process rig)\n"
    "  --in-process-rig  serve the config's drives from a rig inside jointd (no jointsim)\n"
    "  --can-trace F   record every CAN frame to a pcap file (LINKTYPE_CAN_SOCKETCAN)\n"
    "  --dds-domain N  DDS domain id (default 0); DDS is loopback-only unless --dds-profile\n"
    "  --dds-profile F Fast DDS XML profiles file (participant profile \"jointd\")\n"
    "  --no-dds        no DDS interface (the journal still gets events)\n"
    "  --name NAME     the controller's name on the DDS domain (default: the robot's); its\n"
    "                  topics' partition; refused when another jointd has it\n"
    "  --security DIR  DDS Security: authentication, access control, encryption with the\n"
    "                  identity in DIR (scripts/security-init.sh; docs/dds.md, \"Secured\")\n"
    "  --security-if-present DIR  the same when DIR exists, unsecured when it does not (the\n"
    "                  systemd unit: /etc/jointd/security)\n"
    "  --duration S    stop after S >= 0 seconds (demos, tests); default: until SIGINT/SIGTERM\n"
    "  --rt-priority N SCHED_FIFO priority 1..99 of the loop (default 80); 0: no real-time\n"
    "                  scheduling (the loop runs SCHED_OTHER, memory still locked)\n"
    "  --cpu N         pin the loop to CPU N (0..CPUs-1)\n"
    "  --check-config  validate, print the derived limits and the bus-load budget, exit\n"
    "  --version       print the version, exit\n";

// "3.5", "-5", "120": the number as the user would write it.
std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

bool is_integer(double v) {
  return v == std::floor(v);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace jointd;
  try {
    cli::Args args(argc - 1, argv + 1);
    if (args.wants_help()) {
      std::cout << kUsage;
      return 0;
    }
    if (args.flag("--version")) {
      if (args.words().size() > 1) throw cli::UsageError("--version takes no other options");
      std::cout << "jointd " << JOINTD_VERSION << '\n';
      return 0;
    }
    daemon::DaemonOptions o;
    o.config = args.option("--config");
    o.bus_uri = args.option("--bus");
    const bool check = args.flag("--check-config");
    o.in_process_rig = args.flag("--in-process-rig");
    const std::optional<std::string> trace = args.option("--can-trace");
    const double domain = args.number_option("--dds-domain", 0);
    const std::optional<std::string> profile = args.option("--dds-profile");
    o.dds = !args.flag("--no-dds");
    const std::optional<std::string> name = args.option("--name");
    const std::optional<std::string> security = args.option("--security");
    const std::optional<std::string> security_if_present = args.option("--security-if-present");
    // NaN: not given (number_option refuses a NaN the user types).
    const double duration = args.number_option("--duration", NAN);
    const double prio = args.number_option("--rt-priority", 80);
    const double cpu = args.number_option("--cpu", NAN);
    args.finish();

    if (o.bus_uri) {
      std::string why;
      if (!can::parse_bus_uri(*o.bus_uri, &why))
        throw cli::UsageError("--bus '" + *o.bus_uri + "': " + why);
      const bool loopback = o.bus_uri->rfind("loopback://", 0) == 0;
      if (!loopback && !o.config && !check)
        throw cli::UsageError("--bus " + *o.bus_uri +
                                " needs --config: without one jointd runs the shipped puma560 on "
                                "its in-process rig and would not use the bus");
      if (!loopback && o.in_process_rig)
        throw cli::UsageError("--in-process-rig and --bus " + *o.bus_uri +
                                " contradict each other: the in-process rig is the bus");
    }
    if (trace) {
      if (trace->empty()) throw cli::UsageError("--can-trace needs a file name, got ''");
      o.can_trace = *trace;
    }
    if (domain < 0 || domain > 232 || !is_integer(domain))
      throw cli::UsageError("--dds-domain wants an integer 0..232, got " + number_text(domain));
    o.dds_domain = static_cast<int>(domain);
    if (profile) {
      if (profile->empty()) throw cli::UsageError("--dds-profile needs a file name, got ''");
      if (access(profile->c_str(), R_OK) != 0)
        throw cli::UsageError("--dds-profile " + *profile + ": " + std::strerror(errno));
      o.dds_profile = *profile;
    }
    if (name) {
      if (name->empty() || name->find_first_of(" \t\n*?[]") != std::string::npos)
        throw cli::UsageError("--name wants a controller name without blanks or wildcards, got '" +
                                *name + "'");
      o.name = *name;
    }
    if (security && security_if_present)
      throw cli::UsageError("--security and --security-if-present: give one");
    if (security) {
      if (security->empty()) throw cli::UsageError("--security needs a directory, got ''");
      o.security_dir = *security;  // checked file by file at start (dds/security.hpp)
    } else if (security_if_present && !security_if_present->empty() &&
               access(security_if_present->c_str(), F_OK) == 0) {
      o.security_dir = *security_if_present;
    }
    if (!o.security_dir.empty() && !o.dds)
      throw cli::UsageError("--security " + o.security_dir + " and --no-dds contradict each other");
    if (!std::isnan(duration)) {
      if (duration < 0)
        throw cli::UsageError("--duration wants seconds >= 0, got " + number_text(duration) +
                                " (leave it out to run until SIGINT/SIGTERM)");
      o.duration = duration;
    }
    if (prio < 0 || prio > 99 || !is_integer(prio))
      throw cli::UsageError(
          "--rt-priority wants an integer 0..99 (0: normal scheduling, no "
          "SCHED_FIFO), got " +
          number_text(prio));
    o.realtime.priority = static_cast<int>(prio);
    if (!std::isnan(cpu)) {
      const long cpus = sysconf(_SC_NPROCESSORS_CONF);
      if (cpu < 0 || !is_integer(cpu) || (cpus > 0 && cpu >= static_cast<double>(cpus)))
        throw cli::UsageError("--cpu wants a CPU number 0.." + std::to_string(cpus - 1) +
                                ", got " + number_text(cpu));
      o.realtime.cpu = static_cast<int>(cpu);
    }
    if (check) {
      daemon::CheckConfigOptions c;
      c.config_file = o.config.value_or("puma560");
      c.bus_uri = o.bus_uri;
      c.in_process_rig = o.in_process_rig || !o.config;
      c.dds = o.dds;
      c.dds_domain = o.dds_domain;
      c.dds_profile = o.dds_profile;
      c.security_dir = o.security_dir;
      c.name = o.name;
      return daemon::check_config(c, std::cout, std::cerr);
    }
    const cli::InterruptScope interrupt;  // SIGINT / SIGTERM: stop cleanly
    return daemon::run_daemon(o, cli::InterruptScope::flag());
  } catch (const cli::UsageError& e) {
    std::cerr << "jointd: " << e.what() << "\n" << kUsage;
    return 2;
  }
}
