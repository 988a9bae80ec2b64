#include "drivers/canopen/boot_sequence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "drivers/canopen/heartbeat.hpp"
#include "drivers/canopen/nmt.hpp"
#include "drivers/canopen/sdo_abort.hpp"

namespace jointd::canopen {

namespace {
std::int64_t to_ns(double s) {
  return static_cast<std::int64_t>(std::llround(s * 1e9));
}
std::uint32_t to_ms(double s) {
  return static_cast<std::uint32_t>(std::llround(s * 1e3));
}
}  // namespace

std::string_view to_string(BootStep s) {
  switch (s) {
    case BootStep::kResetCommunication:
      return "reset communication";
    case BootStep::kWaitBootUp:
      return "wait for boot-up";
    case BootStep::kReadDeviceType:
      return "read device type";
    case BootStep::kConfigure:
      return "configure";
    case BootStep::kStart:
      return "start";
    case BootStep::kWaitOperational:
      return "wait for operational";
    case BootStep::kDone:
      return "done";
    case BootStep::kFailed:
      return "failed";
  }
  return "?";
}

std::vector<SdoWrite> boot_writes(const NodeConfig& node, std::uint8_t master_node_id) {
  std::vector<SdoWrite> w;
  for (const PdoConfig& p : node.rpdos) append_pdo_configuration(p, node.id, &w);
  for (const PdoConfig& p : node.tpdos) append_pdo_configuration(p, node.id, &w);
  w.push_back(
      sdo_write_value(0x1017, 0, to_ms(node.heartbeat_producer_s), 2, "heartbeat producer time"));
  if (node.master_timeout_s > 0) {
    const std::uint32_t v =
        (std::uint32_t{master_node_id} << 16) | (to_ms(node.master_timeout_s) & 0xFFFF);
    w.push_back(sdo_write_value(0x1016, 1, v, 4, "heartbeat consumer time (master)"));
  }
  for (const SdoWrite& x : node.extra_writes) w.push_back(x);
  return w;
}

BootSequence::BootSequence(BusConfig bus) : bus_(std::move(bus)) {
  nodes_.resize(bus_.nodes.size());
  for (std::size_t i = 0; i < bus_.nodes.size(); ++i) {
    Node& n = nodes_[i];
    n.config = &bus_.nodes[i];
    n.writes = boot_writes(bus_.nodes[i], bus_.master_node_id);
    n.sdo.configure(n.config->id,
                    SdoTiming{to_ns(n.config->timeouts.sdo_s), n.config->timeouts.sdo_retries});
  }
}

void BootSequence::start(std::int64_t now_ns) {
  started_ = true;
  for (Node& n : nodes_) begin(n, now_ns);
}

void BootSequence::restart_node(std::size_t i, std::int64_t now_ns) {
  started_ = true;
  begin(nodes_[i], now_ns);
}

void BootSequence::begin(Node& n, std::int64_t now_ns) {
  n.running = true;
  n.started_ns = now_ns;
  n.next_write = 0;
  n.failure = Failure::kNone;
  n.failed_step = BootStep::kDone;
  n.sdo.reset();
  n.sdo_started = false;
  enter(n, BootStep::kResetCommunication, now_ns);
}

void BootSequence::enter(Node& n, BootStep s, std::int64_t now_ns) {
  n.step = s;
  n.sdo_started = false;
  switch (s) {
    case BootStep::kWaitBootUp:
      n.step_deadline_ns = now_ns + to_ns(n.config->timeouts.boot_up_s);
      break;
    case BootStep::kWaitOperational:
      n.step_deadline_ns = now_ns + to_ns(n.config->timeouts.operational_s);
      break;
    case BootStep::kDone:
      n.ended_ns = now_ns;
      break;
    default:
      break;
  }
}

void BootSequence::fail(Node& n, Failure why, std::int64_t now_ns) {
  n.failed_step = n.step;
  n.step = BootStep::kFailed;
  n.failure = why;
  n.sdo_state = n.sdo.state();
  n.sdo_abort = n.sdo.abort_code();
  n.sdo_index = n.sdo.index();
  n.sdo_sub = n.sdo.sub();
  n.sdo_attempts = n.sdo.attempts();
  n.ended_ns = now_ns;
}

std::size_t BootSequence::format_detail(const Node& n, char* buf, std::size_t size) const {
  const NodeConfig& c = *n.config;
  int len = 0;
  switch (n.failure) {
    case Failure::kNone:
      len = std::snprintf(buf, size, "%s", "");
      break;
    case Failure::kNoBootUp:
      len = std::snprintf(buf, size,
                          "no boot-up message (0x%03X) within %.3g s after NMT reset communication",
                          0x700 + c.id, c.timeouts.boot_up_s);
      break;
    case Failure::kDeviceType:
      len = std::snprintf(buf, size,
                          "device type 0x%08X does not match the configured 0x%08X (mask 0x%08X)",
                          n.device_type, c.expected_device_type.value_or(0), c.device_type_mask);
      break;
    case Failure::kSdo: {
      const bool reading = n.failed_step == BootStep::kReadDeviceType;
      const char* what = reading ? "reading device type" : n.writes[n.next_write].what.c_str();
      const char* verb = reading ? "" : "writing ";
      const std::string_view text = sdo_abort_text(n.sdo_abort);
      if (n.sdo_state == SdoState::kAborted)
        len = std::snprintf(buf, size, "%s%s (0x%04X:%u): SDO abort 0x%08X %.*s", verb, what,
                            n.sdo_index, n.sdo_sub, n.sdo_abort, static_cast<int>(text.size()),
                            text.data());
      else if (n.sdo_abort == sdo_abort::kTimeout)
        len = std::snprintf(buf, size,
                            "%s%s (0x%04X:%u): no SDO response within %.3g s (%d attempts)", verb,
                            what, n.sdo_index, n.sdo_sub, c.timeouts.sdo_s, n.sdo_attempts);
      else
        len = std::snprintf(
            buf, size, "%s%s (0x%04X:%u): SDO protocol error, sent abort 0x%08X %.*s", verb, what,
            n.sdo_index, n.sdo_sub, n.sdo_abort, static_cast<int>(text.size()), text.data());
      break;
    }
    case Failure::kNotOperational:
      len =
          std::snprintf(buf, size, "no heartbeat reporting operational within %.3g s of NMT start",
                        c.timeouts.operational_s);
      break;
  }
  if (len < 0) len = 0;
  return size == 0 ? 0 : std::min(static_cast<std::size_t>(len), size - 1);
}

void BootSequence::on_frame(const can::CanFrame& f, std::int64_t now_ns) {
  Heartbeat hb;
  const bool is_hb = decode_heartbeat(f, &hb) == DecodeResult::kOk;
  for (Node& n : nodes_) {
    if (!n.running) continue;
    if (is_hb && hb.node == n.config->id) {
      if (n.step == BootStep::kWaitBootUp && hb.state == NmtState::kBootUp)
        enter(n, BootStep::kReadDeviceType, now_ns);
      else if (n.step == BootStep::kWaitOperational && hb.state == NmtState::kOperational)
        enter(n, BootStep::kDone, now_ns);
      continue;
    }
    n.sdo.on_frame(f, now_ns);
  }
}

void BootSequence::step(std::int64_t now_ns, can::Bus& bus) {
  if (!started_) start(now_ns);
  send_due(now_ns, bus);
  bus.flush();
}

void BootSequence::send_due(std::int64_t now_ns, can::Bus& bus) {
  for (Node& n : nodes_) {
    if (!n.running) continue;
    const NodeConfig& c = *n.config;
    switch (n.step) {
      case BootStep::kResetCommunication:
        bus.send(make_nmt_command(NmtCommand::kResetCommunication, c.id, now_ns));
        enter(n, BootStep::kWaitBootUp, now_ns);
        break;
      case BootStep::kWaitBootUp:
        if (now_ns >= n.step_deadline_ns) fail(n, Failure::kNoBootUp, now_ns);
        break;
      case BootStep::kReadDeviceType:
        if (!n.sdo_started) {
          n.sdo.upload(0x1000, 0, now_ns);
          n.sdo_started = true;
        } else if (n.sdo.state() == SdoState::kDone) {
          n.device_type = n.sdo.data_u32();
          if (c.expected_device_type && (n.device_type & c.device_type_mask) !=
                                            (*c.expected_device_type & c.device_type_mask)) {
            fail(n, Failure::kDeviceType, now_ns);
          } else {
            n.sdo.reset();
            enter(n, n.writes.empty() ? BootStep::kStart : BootStep::kConfigure, now_ns);
          }
        } else if (n.sdo.finished()) {
          fail(n, Failure::kSdo, now_ns);
        }
        break;
      case BootStep::kConfigure: {
        const SdoWrite& w = n.writes[n.next_write];
        if (!n.sdo_started) {
          n.sdo.download(w.index, w.sub, w.data, now_ns);
          n.sdo_started = true;
        } else if (n.sdo.state() == SdoState::kDone) {
          n.sdo.reset();
          n.sdo_started = false;
          if (++n.next_write == n.writes.size()) enter(n, BootStep::kStart, now_ns);
        } else if (n.sdo.finished()) {
          fail(n, Failure::kSdo, now_ns);
        }
        break;
      }
      case BootStep::kStart:
        bus.send(make_nmt_command(NmtCommand::kStart, c.id, now_ns));
        if (c.heartbeat_producer_s > 0)
          enter(n, BootStep::kWaitOperational, now_ns);
        else
          enter(n, BootStep::kDone, now_ns);
        break;
      case BootStep::kWaitOperational:
        if (now_ns >= n.step_deadline_ns) fail(n, Failure::kNotOperational, now_ns);
        break;
      case BootStep::kDone:
      case BootStep::kFailed:
        break;
    }
    // SDO frames (requests, retries, aborts) of this node.
    can::CanFrame f;
    while (n.sdo.poll(now_ns, &f)) bus.send(f);
  }
}

bool BootSequence::finished() const {
  for (const Node& n : nodes_)
    if (n.running && n.step != BootStep::kDone && n.step != BootStep::kFailed) return false;
  return started_;
}

bool BootSequence::all_ok() const {
  for (const Node& n : nodes_)
    if (n.running && n.step != BootStep::kDone) return false;
  return true;
}

std::vector<NodeBootReport> BootSequence::reports() const {
  std::vector<NodeBootReport> r;
  for (const Node& n : nodes_) {
    NodeBootReport x;
    x.node = n.config->id;
    x.name = n.config->name;
    x.ok = n.step == BootStep::kDone;
    x.failed_step = n.step == BootStep::kFailed ? n.failed_step : n.step;
    if (n.step == BootStep::kFailed) {
      char b[320];
      x.detail.assign(b, format_detail(n, b, sizeof b));
    } else {
      x.detail = x.ok ? "operational" : "still at " + std::string(to_string(n.step));
    }
    x.device_type = n.device_type;
    x.elapsed_s = static_cast<double>(n.ended_ns - n.started_ns) * 1e-9;
    r.push_back(std::move(x));
  }
  return r;
}

std::size_t BootSequence::format_node_report(std::size_t i, char* buf, std::size_t size) const {
  if (size == 0) return 0;
  const Node& n = nodes_[i];
  std::size_t len = 0;
  const auto put = [&](int written) {
    if (written > 0) len = std::min(len + static_cast<std::size_t>(written), size - 1);
  };
  put(std::snprintf(buf, size, "bus %s node %u", bus_.name.c_str(), n.config->id));
  if (!n.config->name.empty())
    put(std::snprintf(buf + len, size - len, " (%s)", n.config->name.c_str()));
  if (n.step == BootStep::kDone) {
    put(std::snprintf(buf + len, size - len, ": operational after %.3f s, device type 0x%08X",
                      static_cast<double>(n.ended_ns - n.started_ns) * 1e-9, n.device_type));
  } else if (n.step == BootStep::kFailed) {
    const std::string_view step = to_string(n.failed_step);
    put(std::snprintf(buf + len, size - len, ": failed at %.*s: ", static_cast<int>(step.size()),
                      step.data()));
    len += format_detail(n, buf + len, size - len);
  } else {
    const std::string_view step = to_string(n.step);
    put(std::snprintf(buf + len, size - len, ": failed at %.*s: still at %.*s",
                      static_cast<int>(step.size()), step.data(), static_cast<int>(step.size()),
                      step.data()));
  }
  return len;
}

std::string BootSequence::report_text() const {
  std::string s;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    char line[512];
    s.append(line, format_node_report(i, line, sizeof line));
    s += '\n';
  }
  return s;
}

}  // namespace jointd::canopen
