// The cyclic half of the CANopen master for one bus. Per cycle, from the real-time thread:
//   process_rx(now)  — drain the bus: TPDOs into each node's feedback image, heartbeats into the
//                      consumer, EMCYs into a fixed log, SDO responses to the node's SDO client;
//   ...control computes the nodes' command images...
//   send_cycle(now)  — RPDOs, then SYNC (drives latch the new setpoints on it), the master's
//                      heartbeat when due, pending SDO frames; one flush.
// Both allocate nothing, lock nothing and never block (configuration happens in the constructor,
// which throws std::invalid_argument with every problem found).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "drivers/can/bus.hpp"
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
  // The axis on this node must not be trusted: fault it (and re-boot the node to recover).
  bool comm_fault() const { return heartbeat_lost || tpdo_stale || rebooted; }
};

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
  SdoClient& sdo(std::size_t i) { return nodes_[i].sdo; }
  // Stops sending RPDOs for this cycle onward (e.g. while a node reboots).
  void set_rpdo_enabled(bool enabled) { rpdo_enabled_ = enabled; }
  // After the node was booted again: forget the faults (heartbeat loss, stale TPDOs, reboot).
  void clear_comm_fault(std::size_t i);
  // A stall that is over (the node never stopped its heartbeat, never rebooted, and its TPDOs
  // answer the recent SYNCs again): forget the stale flag. Returns whether the node's
  // communication is now without fault; nothing changes otherwise.
  bool clear_tpdo_stale(std::size_t i);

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
  };
  Node* find(std::uint8_t id);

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
};

}  // namespace jointd::canopen
