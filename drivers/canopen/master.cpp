#include "drivers/canopen/master.hpp"

#include <cmath>
#include <stdexcept>

#include "drivers/canopen/cob_id.hpp"

namespace jointd::canopen {

namespace {
std::int64_t to_ns(double s) {
  return static_cast<std::int64_t>(std::llround(s * 1e9));
}
}  // namespace

Master::Master(BusConfig config_in, can::Bus& bus, double cycle_period_s)
    : config_(std::move(config_in)), bus_(bus) {
  const BusConfig& config = config_;
  std::string problems;
  index_of_.fill(-1);
  if (!(cycle_period_s > 0)) problems += "cycle period must be > 0; ";
  const std::size_t max_bytes = config.data_bitrate > 0 ? 64 : 8;
  nodes_.resize(config.nodes.size());
  for (std::size_t i = 0; i < config.nodes.size(); ++i) {
    const NodeConfig& c = config.nodes[i];
    Node& n = nodes_[i];
    n.id = c.id;
    if (!valid_node_id(c.id)) {
      problems += "node " + std::to_string(c.id) + ": id must be 1..127; ";
      continue;
    }
    if (index_of_[c.id] >= 0) problems += "node " + std::to_string(c.id) + " listed twice; ";
    index_of_[c.id] = static_cast<std::int16_t>(i);
    if (c.rpdos.size() > kMaxPdosPerNode || c.tpdos.size() > kMaxPdosPerNode)
      problems += "node " + std::to_string(c.id) + ": more than 4 RPDOs or TPDOs; ";
    std::string error;
    for (const PdoConfig& p : c.rpdos) {
      if (n.rpdo_count == kMaxPdosPerNode) break;
      if (!build_pdo_layout(p, c.id, n.slots, &n.rpdo[n.rpdo_count], &error, max_bytes)) {
        problems += error + "; ";
        continue;
      }
      n.rpdo_every[n.rpdo_count] =
          (p.transmission_type >= 1 && p.transmission_type <= 240) ? p.transmission_type : 1;
      ++n.rpdo_count;
    }
    for (const PdoConfig& p : c.tpdos) {
      if (n.tpdo_count == kMaxPdosPerNode) break;
      if (!build_pdo_layout(p, c.id, n.slots, &n.tpdo[n.tpdo_count], &error, max_bytes)) {
        problems += error + "; ";
        continue;
      }
      ++n.tpdo_count;
    }
    n.sdo.configure(c.id, SdoTiming{to_ns(c.timeouts.sdo_s), c.timeouts.sdo_retries});
    n.heartbeat_timeout_ns = to_ns(c.heartbeat_timeout_s);
    n.heartbeat_expected = c.heartbeat_producer_s > 0;
    consumer_.watch(c.id, n.heartbeat_timeout_ns);
  }
  if (!problems.empty())
    throw std::invalid_argument("CANopen bus " + config.name + ": " +
                                problems.substr(0, problems.size() - 2));
  reboot_ = std::make_unique<BootSequence>(config_);
  bus_off_events_seen_ = bus_.counters().bus_off_events;
  cycle_ns_ = to_ns(cycle_period_s);
  sync_ = SyncProducer(cycle_ns_, config.sync_counter_overflow);
  heartbeat_ = HeartbeatProducer(config.master_node_id, to_ns(config.master_heartbeat_s));
}

int Master::node_index(std::uint8_t id) const {
  return id < 128 ? index_of_[id] : -1;
}

Master::Node* Master::find(std::uint8_t id) {
  const int i = node_index(id);
  return i < 0 ? nullptr : &nodes_[static_cast<std::size_t>(i)];
}

void Master::process_rx(std::int64_t now_ns) {
  can::CanFrame f;
  // Bounded: never more than the inbox could hold in a few cycles, so a flood cannot stall us.
  for (int budget = 4096; budget > 0 && bus_.receive(f, now_ns) == can::BusResult::kOk; --budget) {
    ++stats_.rx_frames;
    if (f.error()) {
      ++stats_.error_frames;
      continue;
    }
    const FrameClass c = classify(f);
    Node* n = c.node ? find(c.node) : nullptr;
    if (reboots_running_ > 0 &&
        (c.kind == FrameKind::kHeartbeat || c.kind == FrameKind::kSdoResponse))
      reboot_->on_frame(f, now_ns);  // a node being booted again: its boot-up, SDO answers
    switch (c.kind) {
      case FrameKind::kTpdo:
        if (n) {
          bool matched = false;
          for (std::size_t k = 0; k < n->tpdo_count; ++k) {
            if (n->tpdo[k].cob_id != f.id) continue;
            matched = true;
            if (decode_pdo(n->tpdo[k], f, n->feedback) == PdoResult::kOk) {
              ++n->status.tpdos_received;
              n->status.last_tpdo_ns = now_ns;
              n->syncs_at_last_tpdo = sync_.sent();
              if (n->reboot_awaits_tpdo) finish_reboot(*n);  // a fresh image: trusted again
            } else {
              ++n->status.tpdo_errors;
            }
          }
          if (!matched) ++stats_.rx_unexpected;
        } else {
          ++stats_.rx_unexpected;
        }
        break;
      case FrameKind::kHeartbeat: {
        const auto ev = consumer_.on_frame(f);
        if (n) {
          n->status.nmt = consumer_.state(c.node);
          n->status.heartbeat_lost = false;
          n->status.unheard_since_bus_off = false;
          if (ev == HeartbeatConsumer::Event::kBootUp) {
            n->status.rebooted = true;
            // Booted again on purpose: what it reported before is history.
            if (n->reboot == RebootResult::kRunning) n->status.emcy_active = false;
          }
        }
        break;
      }
      case FrameKind::kEmcy: {
        EmcyMessage m;
        if (decode_emcy(f, &m) == DecodeResult::kOk) {
          emcy_log_[emcy_total_ % kEmcyLogSize] = m;
          ++emcy_total_;
          if (n) {
            ++n->status.emcy_count;
            n->status.last_emcy = m;
            n->status.emcy_active = emcy_active_after(n->status.emcy_active, m);
          }
        }
        break;
      }
      case FrameKind::kSdoResponse:
        if (n) n->sdo.on_frame(f, now_ns);
        break;
      default:
        // Our own traffic echoed by some back-ends, other masters' frames: not for us.
        ++stats_.rx_unexpected;
        break;
    }
  }
  // Back from bus-off (the back-end's own recovery: the kernel's restart, a reopened socket):
  // every node's state is unknown until its heartbeat is heard again.
  const can::BusCounters& counters = bus_.counters();
  if (counters.bus_off_events != bus_off_events_seen_ && bus_.state() != can::BusState::kBusOff) {
    bus_off_events_seen_ = counters.bus_off_events;
    for (Node& n : nodes_)
      if (n.heartbeat_expected) n.status.unheard_since_bus_off = true;
  }
  for (Node& n : nodes_) {
    // Operational again but no TPDO within the allowed SYNCs: the re-boot ends with the stall.
    if (n.reboot_awaits_tpdo && sync_.sent() - n.syncs_at_reboot > config_.tpdo_timeout_syncs + 1) {
      finish_reboot(n);
      n.status.tpdo_stale = true;
      ++n.status.tpdo_stalls;
    }
    // TPDOs answer every SYNC: more than tpdo_timeout_syncs SYNCs without an answer (after they
    // started) is a fault even while heartbeats still arrive (a drive that lost SYNC, a mapping
    // gone wrong).
    // Counted in SYNCs, not time: a late master sent no SYNC, so no TPDO was owed.
    if (n.tpdo_count == 0 || n.status.last_tpdo_ns < 0 || n.status.tpdo_stale) continue;
    if (sync_.sent() - n.syncs_at_last_tpdo > config_.tpdo_timeout_syncs) {
      n.status.tpdo_stale = true;
      ++n.status.tpdo_stalls;
    }
  }
  if (consumer_.check(now_ns) > 0) {
    const auto lost = consumer_.take_new_timeouts();
    for (Node& n : nodes_) {
      if ((lost[n.id / 64] >> (n.id % 64)) & 1u) {
        n.status.heartbeat_lost = true;
        ++n.status.heartbeat_losses;
      }
    }
  }
}

void Master::send_cycle(std::int64_t now_ns) {
  can::CanFrame f;
  if (rpdo_enabled_) {
    for (Node& n : nodes_) {
      for (std::size_t k = 0; k < n.rpdo_count; ++k) {
        if (n.rpdo_every[k] > 1 && (sync_.sent() % n.rpdo_every[k]) != 0) continue;
        encode_pdo(n.rpdo[k], n.command, now_ns, &f);
        if (bus_.send(f) != can::BusResult::kOk) ++stats_.tx_failures;
      }
    }
  }
  f = sync_.make(now_ns);
  if (bus_.send(f) != can::BusResult::kOk) ++stats_.tx_failures;
  if (heartbeat_.poll(now_ns, NmtState::kOperational, &f) && bus_.send(f) != can::BusResult::kOk)
    ++stats_.tx_failures;
  for (Node& n : nodes_)
    while (n.sdo.poll(now_ns, &f))
      if (bus_.send(f) != can::BusResult::kOk) ++stats_.tx_failures;
  if (reboots_running_ > 0) step_reboots(now_ns);
  if (bus_.flush() != can::BusResult::kOk) ++stats_.tx_failures;
  ++stats_.cycles;
}

bool Master::needs_reboot(std::size_t i) const {
  const Node& n = nodes_[i];
  const NodeStatus& s = n.status;
  return s.rebooted || s.heartbeat_losses != n.heartbeat_losses_at_boot ||
         (s.nmt != NmtState::kOperational && s.nmt != NmtState::kUnknown);
}

void Master::start_reboot(std::size_t i, std::int64_t now_ns) {
  Node& n = nodes_[i];
  if (n.reboot == RebootResult::kRunning) return;
  n.reboot = RebootResult::kRunning;
  n.reboot_awaits_tpdo = false;
  n.status.rebooting = true;
  ++reboots_running_;
  reboot_->restart_node(i, now_ns);
}

void Master::step_reboots(std::int64_t now_ns) {
  reboot_->send_due(now_ns, bus_);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    Node& n = nodes_[i];
    if (n.reboot != RebootResult::kRunning || n.reboot_awaits_tpdo) continue;
    const BootStep step = reboot_->node_step(i);
    if (step == BootStep::kFailed) {
      n.reboot = RebootResult::kFailed;
      n.status.rebooting = false;
      --reboots_running_;
    } else if (step == BootStep::kDone) {
      // Operational again: monitoring from scratch, nothing stale carried over.
      NodeStatus& s = n.status;
      s.heartbeat_lost = false;
      s.tpdo_stale = false;
      s.rebooted = false;
      s.unheard_since_bus_off = false;
      s.last_tpdo_ns = -1;
      s.nmt = NmtState::kOperational;
      consumer_.watch(n.id, n.heartbeat_timeout_ns, now_ns);
      n.heartbeat_losses_at_boot = s.heartbeat_losses;
      n.syncs_at_reboot = sync_.sent();
      ++s.reboots;
      if (n.tpdo_count > 0)
        n.reboot_awaits_tpdo = true;
      else
        finish_reboot(n);
    }
  }
}

void Master::finish_reboot(Node& n) {
  n.reboot_awaits_tpdo = false;
  n.reboot = RebootResult::kOk;
  n.status.rebooting = false;
  --reboots_running_;
}

void Master::clear_comm_fault(std::size_t i) {
  NodeStatus& s = nodes_[i].status;
  s.heartbeat_lost = false;
  s.tpdo_stale = false;
  s.rebooted = false;
  s.unheard_since_bus_off = false;
  s.last_tpdo_ns = -1;
}

bool Master::clear_tpdo_stale(std::size_t i) {
  Node& n = nodes_[i];
  NodeStatus& s = n.status;
  if (s.heartbeat_lost || s.rebooted || s.rebooting || needs_reboot(i)) return false;
  if (s.tpdo_stale && sync_.sent() - n.syncs_at_last_tpdo <= config_.tpdo_timeout_syncs)
    s.tpdo_stale = false;
  return !s.comm_fault();
}

std::size_t Master::emcy_log_size() const {
  return emcy_total_ < kEmcyLogSize ? static_cast<std::size_t>(emcy_total_) : kEmcyLogSize;
}

const EmcyMessage& Master::emcy_log(std::size_t k) const {
  const std::uint64_t first = emcy_total_ < kEmcyLogSize ? 0 : emcy_total_ - kEmcyLogSize;
  return emcy_log_[(first + k) % kEmcyLogSize];
}

}  // namespace jointd::canopen
