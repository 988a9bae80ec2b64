// The cyclic half of the CANopen master for one bus. Per cycle, from the real-time thread:
//   process_rx(now)  — drain the bus: TPDOs into each node's feedback image, heartbeats into the
//                      consumer, EMCYs into a fixed log, SDO responses to the node's SDO client;
//   ...control computes the nodes' command images...
//   send_cycle(now)  — RPDOs, then SYNC (drives latch the new setpoints on it), the master's
//                      heartbeat when due, pending SDO frames; one flush.
// Both allocate nothing, lock nothing and never block (configuration happens in the constructor,
// which throws std::invalid_argument with every problem found).
//
// Recovery (reset_fault): start_reboot(i) boots one node again — NMT reset communication of that
// node only, boot-up, the start-up's SDO writes (boot_writes), NMT start, heartbeat
// "operational", then its first TPDO — through a BootSequence built in the constructor, inside
// the same two calls: process_rx hands it the node's heartbeats and SDO responses, send_cycle
// sends its frames before the one flush. The other nodes keep their RPDOs, SYNC and heartbeats
// meanwhile. The loop thread owns the bus throughout; nothing allocates.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "drivers/can/bus.hpp"
#include "drivers/canopen/boot_sequence.hpp"
#include "drivers/canopen/emcy.hpp"
#include "drivers/canopen/heartbeat.hpp"
#include "drivers/canopen/node_config.hpp"
#include "drivers/canopen/pdo.hpp"
#include "drivers/canopen/process_data.hpp"
#include "drivers/canopen/sdo_client.hpp"
#include "drivers/canopen/sync_producer.hpp"

namespace jointd::canopen {

inline constexpr std::size_t kMaxPdosPerNode = 4;
inline constexpr std::size_t kEmcyLogSize = 64;

struct NodeStatus {
  std::uint64_t tpdos_received = 0;
  std::uint64_t tpdo_errors = 0;  // too short for the mapping
  std::int64_t last_tpdo_ns = -1;
  bool heartbeat_lost = false;  // set on timeout, cleared when heartbeats return
  std::uint64_t heartbeat_losses = 0;
  bool rebooted = false;  // a boot-up message arrived while running
  NmtState nmt = NmtState::kUnknown;
  std::uint64_t emcy_count = 0;
  EmcyMessage last_emcy;
  // An emergency is active (canopen::emcy_active_after): the latest EMCY with a non-zero error
  // register and a code other than 0x0000 / 0x8140 set it, one with register 0 or code 0x0000
  // cleared it. last_emcy is the latest of any kind, for reporting.
  bool emcy_active = false;
  bool tpdo_stale = false;  // tpdo_timeout_syncs SYNCs unanswered after TPDOs started
  std::uint64_t tpdo_stalls = 0;
  bool rebooting = false;     // being booted again (Master::start_reboot) until its first TPDO
  std::uint64_t reboots = 0;  // re-boots that reached operational
  // The bus came back from bus-off and this node's heartbeat has not been heard since.
  bool unheard_since_bus_off = false;
  // The axis on this node must not be trusted: fault it (and re-boot the node to recover).
  bool comm_fault() const {
    return heartbeat_lost || tpdo_stale || rebooted || rebooting || unheard_since_bus_off;
  }
};

enum class RebootResult : std::uint8_t { kNone, kRunning, kOk, kFailed };

struct MasterStats {
  std::uint64_t cycles = 0;
  std::uint64_t rx_frames = 0;
  std::uint64_t rx_unexpected = 0;
  std::uint64_t tx_failures = 0;
  std::uint64_t error_frames = 0;
};

class Master {
 public:
  Master(BusConfig config, can::Bus& bus, double cycle_period_s);  // keeps its own copy
  Master(const Master&) = delete;
  Master& operator=(const Master&) = delete;

  void process_rx(std::int64_t now_ns);
  void send_cycle(std::int64_t now_ns);

  std::size_t node_count() const { return nodes_.size(); }
  std::uint8_t node_id(std::size_t i) const { return nodes_[i].id; }
  // -1 if not configured.
  int node_index(std::uint8_t node_id) const;
  ProcessData& command(std::size_t i) { return nodes_[i].command; }
  const ProcessData& feedback(std::size_t i) const { return nodes_[i].feedback; }
  const NodeStatus& status(std::size_t i) const { return nodes_[i].status; }
  // Which slot of node i's images holds which mapped object (a profile driver binds to it once,
  // e.g. cia408::Valve::bind).
  const ObjectSlots& slots(std::size_t i) const { return nodes_[i].slots; }
  SdoClient& sdo(std::size_t i) { return nodes_[i].sdo; }
  // Stops sending RPDOs for this cycle onward (e.g. while a node reboots).
  void set_rpdo_enabled(bool enabled) { rpdo_enabled_ = enabled; }
  // After the node was booted again: forget the faults (heartbeat loss, stale TPDOs, reboot).
  void clear_comm_fault(std::size_t i);
  // A stall that is over (the node never stopped its heartbeat, never rebooted, needs no
  // re-boot, and its TPDOs answer the recent SYNCs again): forget the stale flag. Returns whether
  // the node's communication is now without fault; nothing changes otherwise.
  bool clear_tpdo_stale(std::size_t i);

  // --- recovery, from the loop (allocation-free) ---
  // Node i must be booted again before it is trusted: it rebooted (boot-up seen), its heartbeat
  // was lost since it was last booted (its drive may have faulted, its state is unknown), or it
  // reports an NMT state other than operational.
  bool needs_reboot(std::size_t i) const;
  // Starts node i's re-boot (nothing happens if one is running). When the node is operational
  // again its monitoring starts afresh: faults forgotten, heartbeat watched from then, TPDOs
  // counted from its first new one, no emergency active (a booted node has none until it says
  // so); status(i).rebooting until that first TPDO.
  void start_reboot(std::size_t i, std::int64_t now_ns);
  RebootResult reboot_result(std::size_t i) const { return nodes_[i].reboot; }
  // The re-boot's report line in BootSequence's words ("bus can0 node 4 (j4): failed at wait
  // for boot-up: no boot-up message (0x704) within 2 s after NMT reset communication") into buf
  // (truncated to size); returns its length.
  std::size_t format_reboot_report(std::size_t i, char* buf, std::size_t size) const {
    return reboot_->format_node_report(i, buf, size);
  }

  // EMCYs received, oldest first; the log keeps the newest kEmcyLogSize.
  std::size_t emcy_log_size() const;
  const EmcyMessage& emcy_log(std::size_t k) const;

  const SyncProducer& sync() const { return sync_; }
  const MasterStats& stats() const { return stats_; }
  const BusConfig& config() const { return config_; }
  can::Bus& bus() { return bus_; }

 private:
  struct Node {
    std::uint8_t id = 0;
    ObjectSlots slots;
    std::array<PdoLayout, kMaxPdosPerNode> rpdo{}, tpdo{};
    std::size_t rpdo_count = 0, tpdo_count = 0;
    std::array<std::uint8_t, kMaxPdosPerNode> rpdo_every{};  // send every Nth SYNC
    ProcessData command, feedback;
    NodeStatus status;
    SdoClient sdo;
    std::uint64_t syncs_at_last_tpdo = 0;  // SYNCs sent when the last TPDO arrived
    std::int64_t heartbeat_timeout_ns = 0;
    bool heartbeat_expected = false;  // the node produces heartbeats (0x1017 > 0)
    std::uint64_t heartbeat_losses_at_boot = 0;
    RebootResult reboot = RebootResult::kNone;
    bool reboot_awaits_tpdo = false;    // operational again, its first TPDO not yet in
    std::uint64_t syncs_at_reboot = 0;  // SYNCs sent when it became operational again
  };
  Node* find(std::uint8_t id);
  void step_reboots(std::int64_t now_ns);
  void finish_reboot(Node& n);

  BusConfig config_;
  can::Bus& bus_;
  std::vector<Node> nodes_;
  std::array<std::int16_t, 128> index_of_{};
  SyncProducer sync_;
  HeartbeatProducer heartbeat_;
  HeartbeatConsumer consumer_;
  std::array<EmcyMessage, kEmcyLogSize> emcy_log_{};
  std::uint64_t emcy_total_ = 0;
  MasterStats stats_;
  bool rpdo_enabled_ = true;
  std::int64_t cycle_ns_ = 1'000'000;
  std::unique_ptr<BootSequence> reboot_;  // every node's boot, to re-boot nodes singly
  int reboots_running_ = 0;
  std::uint64_t bus_off_events_seen_ = 0;
};

}  // namespace jointd::canopen
