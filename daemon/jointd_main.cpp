// jointd: the joint servo daemon (docs/architecture.md). Parses the command line (interfaces.md)
// and runs either --check-config or the daemon until SIGINT/SIGTERM.
#include <signal.h>

#include <atomic>
#include <iostream>

#include "daemon/check_config.hpp"
#include "daemon/daemon_run.hpp"
#include "tools/args.hpp"

namespace {
constexpr const char* kUsage =
    "usage: jointd [--config FILE|NAME] [--bus URI] [--in-process-rig] [--can-trace FILE.pcap]\n"
    "              [--dds-domain N] [--dds-profile FILE] [--no-dds] [--duration S]\n"
    "              [--rt-priority N] [--cpu N] [--check-config]\n"
    "  --config        robot YAML (transmission:, canopen:, controller:, safety: sections);\n"
    "                  default: the shipped puma560 on the in-process rig\n"
    "  --bus URI       override the bus of a single-bus config (socketcan://can0,\n"
    "                  udp://127.0.0.1:15001?local=15000; loopback://NAME: in-process rig)\n"
    "  --in-process-rig  serve the config's drives from a rig inside jointd (no jointsim)\n"
    "  --can-trace F   record every CAN frame to a pcap file (LINKTYPE_CAN_SOCKETCAN)\n"
    "  --dds-domain N  DDS domain id (default 0); DDS is loopback-only unless --dds-profile\n"
    "  --dds-profile F Fast DDS XML profiles file (participant profile \"jointd\")\n"
    "  --no-dds        no DDS interface (the journal still gets events)\n"
    "  --duration S    stop after S seconds (demos, tests)\n"
    "  --rt-priority N SCHED_FIFO priority of the loop (default 80; 0: normal scheduling)\n"
    "  --cpu N         pin the loop to CPU N\n"
    "  --check-config  validate, print the derived limits and the bus-load budget, exit\n";

std::atomic<bool> g_stop{false};
void on_signal(int) {
  g_stop.store(true);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace jointd;
  try {
    tools::Args args(argc - 1, argv + 1);
    if (args.wants_help()) {
      std::cout << kUsage;
      return 0;
    }
    daemon::DaemonOptions o;
    o.config = args.option("--config");
    o.bus_uri = args.option("--bus");
    const bool check = args.flag("--check-config");
    o.in_process_rig = args.flag("--in-process-rig");
    o.can_trace = args.option("--can-trace").value_or("");
    const double domain = args.number_option("--dds-domain", 0);
    if (domain < 0 || domain > 232 || domain != static_cast<int>(domain))
      throw tools::UsageError("--dds-domain wants an integer 0..232, got " +
                              std::to_string(domain));
    o.dds_domain = static_cast<int>(domain);
    o.dds_profile = args.option("--dds-profile").value_or("");
    o.dds = !args.flag("--no-dds");
    o.duration = args.number_option("--duration", -1);
    const double prio = args.number_option("--rt-priority", 80);
    if (prio < 0 || prio > 99 || prio != static_cast<int>(prio))
      throw tools::UsageError("--rt-priority wants an integer 0..99");
    o.realtime.priority = static_cast<int>(prio);
    const double cpu = args.number_option("--cpu", -1);
    if (cpu != static_cast<int>(cpu) || cpu < -1)
      throw tools::UsageError("--cpu wants a CPU number");
    o.realtime.cpu = static_cast<int>(cpu);
    args.finish();
    if (check) {
      daemon::CheckConfigOptions c;
      c.config_file = o.config.value_or("puma560");
      c.bus_uri = o.bus_uri;
      return daemon::check_config(c, std::cout, std::cerr);
    }
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    return daemon::run_daemon(o, g_stop);
  } catch (const tools::UsageError& e) {
    std::cerr << "jointd: " << e.what() << "\n" << kUsage;
    return 2;
  }
}
