// Brings every node of a bus from whatever state it is in to operational, all nodes in parallel,
// each through the same steps with its own timeouts from config:
//   reset communication → boot-up message → read 0x1000 device type (checked if configured)
//   → SDO configuration (PDO mappings, heartbeat times, profile objects) → NMT start
//   → heartbeat "operational".
// Driven by frames (on_frame) and time (step); nothing blocks, so it runs in virtual time in
// tests and under a plain poll loop in the daemon. The report names, for each node that failed,
// the step, the object being written and why (timeout, or the SDO abort code with its meaning).
//
// One node may also be booted again on its own (restart_node: a re-boot on reset_fault, from the
// real-time cycle, while the master keeps cycling the others): after the constructor, which
// builds every node's SDO writes, nothing here allocates — a failure keeps its facts and is put
// into words only when a report is asked for (format_node_report writes into a caller's buffer).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/can/bus.hpp"
#include "drivers/canopen/node_config.hpp"
#include "drivers/canopen/sdo_client.hpp"

namespace jointd::canopen {

enum class BootStep : std::uint8_t {
  kResetCommunication,
  kWaitBootUp,
  kReadDeviceType,
  kConfigure,
  kStart,
  kWaitOperational,
  kDone,
  kFailed,
};
std::string_view to_string(BootStep s);

struct NodeBootReport {
  std::uint8_t node = 0;
  std::string name;
  bool ok = false;
  BootStep failed_step = BootStep::kDone;  // the step that failed (when !ok)
  std::string detail;                      // why
  std::uint32_t device_type = 0;           // as read from 0x1000
  double elapsed_s = 0;                    // start → operational (or failure)
};

// All the SDO writes a node's boot performs, in order: PDO mappings, heartbeat producer 0x1017,
// consumer 0x1016:1 (watching the master), then the node's extra writes.
std::vector<SdoWrite> boot_writes(const NodeConfig& node, std::uint8_t master_node_id);

class BootSequence {
 public:
  explicit BootSequence(BusConfig bus);  // keeps its own copy
  BootSequence(const BootSequence&) = delete;
  BootSequence& operator=(const BootSequence&) = delete;

  void start(std::int64_t now_ns);
  void on_frame(const can::CanFrame& f, std::int64_t now_ns);
  // Sends what is due on `bus` and runs timeouts, then flushes the bus.
  void step(std::int64_t now_ns, can::Bus& bus);

  // --- one node again (allocation-free) ---
  // Boots node i (index in BusConfig::nodes) from reset communication on, the others left as
  // they are (a sequence never start()ed runs only the nodes restarted).
  void restart_node(std::size_t i, std::int64_t now_ns);
  // Like step() without the flush: the caller's cycle sends everything in one flush.
  void send_due(std::int64_t now_ns, can::Bus& bus);
  std::size_t node_count() const { return nodes_.size(); }
  // kDone or kFailed once node i has finished; the step it is at otherwise.
  BootStep node_step(std::size_t i) const { return nodes_[i].step; }
  // Node i's report line, as report_text() words it ("bus can0 node 4 (j4): failed at wait for
  // boot-up: ..."), without the newline, into buf (truncated to size); returns its length.
  std::size_t format_node_report(std::size_t i, char* buf, std::size_t size) const;

  bool finished() const;
  bool all_ok() const;
  std::vector<NodeBootReport> reports() const;
  // Multi-line summary: one line per node ("node 3 (joint3): failed at configure: writing
  // RPDO1 mapping entry 2 (0x1600:2): SDO abort 0x06040041 object cannot be mapped to the PDO").
  std::string report_text() const;

 private:
  // Why a node failed, kept as facts (worded by format_detail).
  enum class Failure : std::uint8_t { kNone, kNoBootUp, kDeviceType, kSdo, kNotOperational };
  struct Node {
    const NodeConfig* config = nullptr;
    std::vector<SdoWrite> writes;
    std::size_t next_write = 0;
    SdoClient sdo;
    bool running = false;  // part of the current boot (start(), or restart_node())
    BootStep step = BootStep::kResetCommunication;
    BootStep failed_step = BootStep::kDone;
    std::int64_t step_deadline_ns = 0;
    std::int64_t started_ns = 0, ended_ns = 0;
    bool sdo_started = false;
    std::uint32_t device_type = 0;
    Failure failure = Failure::kNone;
    // The SDO transfer that failed (the client's own state is reset by the next transfer).
    SdoState sdo_state = SdoState::kIdle;
    std::uint32_t sdo_abort = 0;
    std::uint16_t sdo_index = 0;
    std::uint8_t sdo_sub = 0;
    int sdo_attempts = 0;
  };
  void begin(Node& n, std::int64_t now_ns);
  void fail(Node& n, Failure why, std::int64_t now_ns);
  void enter(Node& n, BootStep s, std::int64_t now_ns);
  // The failure's words ("no boot-up message (0x703) within 0.25 s ..."); returns the length.
  std::size_t format_detail(const Node& n, char* buf, std::size_t size) const;

  BusConfig bus_;
  std::vector<Node> nodes_;
  bool started_ = false;
};

}  // namespace jointd::canopen
