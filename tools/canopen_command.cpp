// jointctl canopen scan|sdo|monitor: commissioning tools for the person bringing up a bus.
// Not real-time: these drive the same non-blocking state machines as the daemon (Scanner,
// SdoClient) from a plain poll loop on the steady clock.
#include <poll.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/interrupt.hpp"
#include "drivers/can/bus_uri.hpp"
#include "drivers/canopen/cob_id.hpp"
#include "drivers/canopen/frame_text.hpp"
#include "drivers/canopen/heartbeat.hpp"
#include "drivers/canopen/od_address.hpp"
#include "drivers/canopen/scanner.hpp"
#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/canopen/sdo_client.hpp"
#include "drivers/cia408/device_state.hpp"
#include "drivers/trace/trace_recorder.hpp"
#include "tools/canopen_io.hpp"
#include "tools/commands.hpp"
#include "tools/json.hpp"

namespace jointd::tools {

namespace {

using canopen::NmtState;

// The bus is there but cannot be used the way asked (held by another process, a tap that cannot
// be had): not a usage error, jointctl canopen exits 1 with the sentence.
struct BusUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The bus named by --bus, optionally recorded with --trace (pcap; candump log if it ends in .log).
// A command that only listens (monitor, scan --passive) may open it as a read-only tap: asked
// for with tap=1, or taken on its own when a udp bus's local port is held by another process
// (jointd, jointsim), which then forwards a copy of its traffic (drivers/can/udp_bus.hpp).
class Session {
 public:
  explicit Session(cli::Args& args) {
    const auto uri = args.option("--bus");
    if (!uri)
      throw cli::UsageError(
          "--bus URI is required (socketcan://can0, udp://127.0.0.1:15001?local=15000, "
          "loopback://NAME)");
    trace_path_ = args.option("--trace").value_or("");
    std::string e;
    auto parsed = can::parse_bus_uri(*uri, &e);
    if (!parsed) throw cli::UsageError(e);
    uri_ = *parsed;
  }
  // Opened after args.finish() so usage errors come first. `listen_only`: the command never
  // sends, so a tap will do; `command` names it in the sentences.
  void open(bool listen_only, std::string_view command, std::ostream& err) {
    std::string e;
    if (uri_.tap && !listen_only)
      throw cli::UsageError(std::string(command) + " sends frames, and tap=1 is a read-only listener");
    if (uri_.tap && uri_.kind == can::BusUri::Kind::kLoopback)
      throw BusUnavailable(uri_.text +
                           ": a loopback bus lives inside one process (jointd's in-process rig), "
                           "so no other process can tap it; record it with jointd --can-trace "
                           "FILE.pcap instead");
    bool in_use = false;
    raw_ = can::open_bus(uri_, &e, &in_use);
    if (!raw_ && in_use && listen_only) {
      can::BusUri tap = uri_;
      tap.tap = true;
      std::string te;
      raw_ = can::open_bus(tap, &te);
      if (!raw_)
        throw BusUnavailable(e + "; and as a read-only tap: " + te);
      err << "canopen " << command << ": local port " << uri_.local_port
          << " is held by another process (jointd?): listening as a read-only tap of its "
             "traffic\n";
      uri_.tap = true;
    }
    if (!raw_ && in_use)
      throw BusUnavailable(e + "; " + std::string(command) +
                           " has to send, which a read-only tap never does: stop the process "
                           "holding the port (jointctl monitor and scan --passive can listen "
                           "beside it)");
    if (!raw_) throw BusUnavailable(e);
    if (!trace_path_.empty()) {
      trace::TraceOptions o;
      const bool log =
          trace_path_.size() > 4 && trace_path_.substr(trace_path_.size() - 4) == ".log";
      (log ? o.candump_path : o.pcap_path) = trace_path_;
      o.interface = std::string(raw_->name());
      o.wall_clock = true;  // frames stamped by steady_ns(): CLOCK_MONOTONIC
      if (!recorder_.start(o, &e)) throw cli::UsageError(e);
      traced_ = std::make_unique<trace::TracingBus>(*raw_, recorder_);
    }
  }
  bool tap() const { return uri_.tap; }
  can::Bus& bus() { return traced_ ? static_cast<can::Bus&>(*traced_) : *raw_; }
  // Waits up to 1 ms for traffic.
  void wait() { wait_for_traffic(*raw_); }
  ~Session() { recorder_.stop(); }

 private:
  can::BusUri uri_;
  std::string trace_path_;
  std::unique_ptr<can::Bus> raw_;
  trace::TraceRecorder recorder_;
  std::unique_ptr<trace::TracingBus> traced_;
};

enum class ValueType { kAuto, kU8, kU16, kU32, kI8, kI16, kI32, kString, kHex };

ValueType parse_type(const std::optional<std::string>& t) {
  if (!t) return ValueType::kAuto;
  static const std::pair<const char*, ValueType> kTypes[] = {
      {"u8", ValueType::kU8},         {"u16", ValueType::kU16}, {"u32", ValueType::kU32},
      {"i8", ValueType::kI8},         {"i16", ValueType::kI16}, {"i32", ValueType::kI32},
      {"string", ValueType::kString}, {"hex", ValueType::kHex}};
  for (const auto& [name, type] : kTypes)
    if (*t == name) return type;
  throw cli::UsageError("--type '" + *t + "' is not one of u8 u16 u32 i8 i16 i32 string hex");
}

std::vector<std::uint8_t> encode_value(const std::string& v, ValueType type) {
  auto integer = [&](long long lo, long long hi, int bytes) {
    std::size_t used = 0;
    long long x = 0;
    bool ok = true;
    try {
      x = std::stoll(v, &used, 0);
    } catch (...) {
      ok = false;
    }
    if (!ok || used != v.size() || x < lo || x > hi)
      throw cli::UsageError("value '" + v + "' is not an integer in " + std::to_string(lo) + ".." +
                       std::to_string(hi));
    std::vector<std::uint8_t> b;
    for (int i = 0; i < bytes; ++i)
      b.push_back(static_cast<std::uint8_t>(static_cast<unsigned long long>(x) >> (8 * i)));
    return b;
  };
  switch (type) {
    case ValueType::kU8:
      return integer(0, 0xFF, 1);
    case ValueType::kU16:
      return integer(0, 0xFFFF, 2);
    case ValueType::kU32:
      return integer(0, 0xFFFFFFFFLL, 4);
    case ValueType::kI8:
      return integer(-128, 127, 1);
    case ValueType::kI16:
      return integer(-32768, 32767, 2);
    case ValueType::kI32:
      return integer(-2147483648LL, 2147483647LL, 4);
    case ValueType::kString:
      if (v.empty()) throw cli::UsageError("an empty string cannot be written by SDO");
      return {v.begin(), v.end()};
    case ValueType::kHex: {
      std::vector<std::uint8_t> b;
      std::string digits;
      for (char c : v)
        if (c != ' ' && c != ':') digits += c;
      if (digits.empty() || digits.size() % 2)
        throw cli::UsageError("hex value '" + v + "' needs an even number of hex digits");
      for (std::size_t i = 0; i < digits.size(); i += 2) {
        const std::string pair = digits.substr(i, 2);
        if (pair.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
          throw cli::UsageError("hex value '" + v + "' has a non-hex character");
        b.push_back(static_cast<std::uint8_t>(std::stoul(pair, nullptr, 16)));
      }
      return b;
    }
    case ValueType::kAuto:
      break;
  }
  throw cli::UsageError(
      "sdo write needs --type (u8 u16 u32 i8 i16 i32 string hex): the object's size matters");
}

json::Value value_json(std::span<const std::uint8_t> d, ValueType type) {
  json::Value o = json::Value::object();
  std::string bytes;
  char b[4];
  for (std::size_t i = 0; i < d.size(); ++i) {
    std::snprintf(b, sizeof b, i ? " %02X" : "%02X", d[i]);
    bytes += b;
  }
  o["bytes"] = bytes;
  std::uint64_t u = 0;
  for (std::size_t i = 0; i < d.size() && i < 8; ++i) u |= std::uint64_t{d[i]} << (8 * i);
  auto sign = [&](int bits) {
    const std::uint64_t m = std::uint64_t{1} << (bits - 1);
    return static_cast<std::int64_t>((u ^ m) - m);
  };
  switch (type) {
    case ValueType::kI8:
      o["value"] = sign(8);
      break;
    case ValueType::kI16:
      o["value"] = sign(16);
      break;
    case ValueType::kI32:
      o["value"] = sign(32);
      break;
    case ValueType::kString:
      o["value"] = std::string(d.begin(), d.end());
      break;
    case ValueType::kHex:
      break;
    default:
      if (d.size() <= 4 && type != ValueType::kString) o["value"] = u;
      bool printable = d.size() > 4;
      for (std::uint8_t c : d) printable = printable && ((c >= 0x20 && c < 0x7F) || c == 0);
      if (printable) {
        std::string s(d.begin(), d.end());
        while (!s.empty() && s.back() == '\0') s.pop_back();
        o["text"] = s;
      }
  }
  return o;
}

std::string transfer_error(const canopen::SdoClient& c) {
  const std::string code =
      hex(c.abort_code(), 8) + " " + std::string(canopen::sdo_abort_text(c.abort_code()));
  if (c.state() == canopen::SdoState::kAborted) return "SDO abort " + code;
  if (c.abort_code() == canopen::sdo_abort::kTimeout)
    return "no SDO response (" + std::to_string(c.attempts()) + " attempts); is node " +
           std::to_string(c.node()) + " on the bus?";
  return "SDO protocol error, sent abort " + code;
}

// A scan that only listens (--passive, or a tap of a bus another process holds): which nodes
// are heard, by heartbeat (their NMT state) or by any other frame they send (PDO, EMCY, SDO
// answers to the bus's master). Device type and identity need SDO requests, so stay unknown.
int run_passive_scan(Session& s, const std::vector<std::uint8_t>& asked, double listen,
                     bool as_json, std::ostream& out, std::ostream& err) {
  std::array<NmtState, 128> nmt{};
  nmt.fill(NmtState::kUnknown);
  std::array<std::string, 128> seen{};
  std::array<bool, 128> wanted{};
  for (std::uint8_t n : asked) wanted[n] = true;
  can::Bus& bus = s.bus();
  const std::int64_t end = steady_ns() + static_cast<std::int64_t>(listen * 1e9);
  while (steady_ns() < end && !cli::InterruptScope::requested()) {
    can::CanFrame f;
    bool any = false;
    while (bus.receive(f, steady_ns()) == can::BusResult::kOk) {
      any = true;
      canopen::Heartbeat hb;
      if (canopen::decode_heartbeat(f, &hb) == canopen::DecodeResult::kOk) {
        nmt[hb.node] = hb.state == NmtState::kBootUp ? NmtState::kPreOperational : hb.state;
        continue;
      }
      const canopen::FrameClass c = canopen::classify(f);
      if (c.node == 0 || c.kind == canopen::FrameKind::kRpdo ||
          c.kind == canopen::FrameKind::kSdoRequest)
        continue;  // sent to the node by the master: says nothing about the node being there
      const std::string kind(canopen::to_string(c.kind));
      if (seen[c.node].find(kind) == std::string::npos)
        seen[c.node] += (seen[c.node].empty() ? "" : ", ") + kind;
    }
    if (!any) s.wait();
  }
  const std::string why = s.tap() ? "read-only tap of a bus another process holds"
                                  : "passive scan (--passive)";
  std::vector<std::uint8_t> found;
  for (unsigned n = 1; n <= canopen::kMaxNodeId; ++n)
    if (wanted[n] && (nmt[n] != NmtState::kUnknown || !seen[n].empty()))
      found.push_back(static_cast<std::uint8_t>(n));
  if (as_json) {
    json::Value r = json::Value::object();
    r["bus"] = std::string(bus.name());
    r["asked"] = asked.size();
    r["passive"] = why;
    json::Value nodes = json::Value::array();
    for (std::uint8_t n : found) {
      json::Value e = json::Value::object();
      e["node"] = n;
      e["nmt"] = std::string(canopen::to_string(nmt[n]));
      e["heartbeat_heard"] = nmt[n] != NmtState::kUnknown;
      if (!seen[n].empty()) e["heard"] = seen[n];
      nodes.push_back(e);
    }
    r["nodes"] = nodes;
    out << json::dump(r) << "\n";
  } else {
    char line[160];
    std::snprintf(line, sizeof line, "%4s  %-16s %s\n", "node", "nmt", "also heard");
    out << line;
    for (std::uint8_t n : found) {
      std::snprintf(line, sizeof line, "%4u  %-16s %s\n", n,
                    std::string(canopen::to_string(nmt[n])).c_str(),
                    seen[n].empty() ? "-" : seen[n].c_str());
      out << line;
    }
    out << found.size() << " of " << asked.size() << " nodes heard on " << bus.name() << " in "
        << listen << " s (" << why
        << ": nothing was sent, so device type and identity were not read)\n";
  }
  if (found.empty()) err << "canopen scan: no node heard on " << bus.name() << "\n";
  return found.empty() ? 1 : 0;
}

int run_scan(cli::Args& args, std::ostream& out, std::ostream& err) {
  Session s(args);
  const bool as_json = args.flag("--json");
  const bool passive = args.flag("--passive");
  canopen::ScanOptions o;
  if (auto n = args.option("--nodes")) o.nodes = parse_nodes(*n);
  const double timeout = args.number_option("--timeout", 0.05);
  if (!(timeout > 0 && timeout <= 10)) throw cli::UsageError("--timeout must be in (0, 10] seconds");
  o.timing.timeout_ns = static_cast<std::int64_t>(timeout * 1e9);
  o.timing.retries = static_cast<int>(args.number_option("--retries", 0));
  // Passive, the whole scan is listening: long enough for slow heartbeats.
  const double listen = args.number_option("--listen", NAN);
  if (!std::isnan(listen) && !(listen >= 0 && listen <= 3600))
    throw cli::UsageError("--listen must be in [0, 3600] seconds");
  o.listen_ns = static_cast<std::int64_t>((std::isnan(listen) ? 0.2 : listen) * 1e9);
  args.finish();
  s.open(/*listen_only=*/true, "scan", err);
  if (passive || s.tap()) {
    std::vector<std::uint8_t> asked = o.nodes;
    if (asked.empty())
      for (unsigned n = 1; n <= canopen::kMaxNodeId; ++n)
        asked.push_back(static_cast<std::uint8_t>(n));
    return run_passive_scan(s, asked, std::isnan(listen) ? 1.0 : listen, as_json, out, err);
  }
  canopen::Scanner scan(o);
  can::Bus& bus = s.bus();
  while (!scan.finished() && !cli::InterruptScope::requested()) {
    const std::int64_t now = steady_ns();
    can::CanFrame f;
    while (bus.receive(f, now) == can::BusResult::kOk) scan.on_frame(f, now);
    scan.step(now, bus);
    if (!scan.finished()) s.wait();
  }
  const auto found = scan.results();
  if (as_json) {
    json::Value r = json::Value::object();
    r["bus"] = std::string(bus.name());
    r["asked"] = scan.candidates();
    json::Value nodes = json::Value::array();
    for (const auto& e : found) {
      json::Value n = json::Value::object();
      n["node"] = e.node;
      n["nmt"] = std::string(canopen::to_string(e.nmt));
      n["heartbeat_heard"] = e.nmt != NmtState::kUnknown;
      n["device_type"] = hex(e.device_type, 8);
      n["profile"] = e.device_type & 0xFFFF;
      n["device_name"] = e.device_name;
      n["device"] = std::string(canopen::device_kind(e.device_type));
      if (e.has_status_word) {
        n["status_word"] = hex(e.status_word, 4);
        n["device_state"] =
            std::string(cia408::to_string(cia408::decode_status_word(e.status_word)));
      }
      if (e.has_identity) {
        json::Value id = json::Value::object();
        id["vendor"] = hex(e.vendor, 8);
        id["product"] = hex(e.product, 8);
        id["revision"] = hex(e.revision, 8);
        id["serial"] = hex(e.serial, 8);
        n["identity"] = id;
      }
      if (!e.notes.empty()) n["notes"] = e.notes;
      nodes.push_back(n);
    }
    r["nodes"] = nodes;
    out << json::dump(r) << "\n";
  } else {
    char line[256];
    std::snprintf(line, sizeof line, "%4s  %-16s %-11s %-24s %-10s %-10s %-10s %-10s %s\n", "node",
                  "nmt", "device type", "device name", "vendor", "product", "revision", "serial",
                  "device");
    out << line;
    for (const auto& e : found) {
      // "valve (CiA 408) ACTIVE": the profile's kind, and a valve's device state.
      char device[64];
      std::snprintf(
          device, sizeof device, "%s (CiA %u)%s%s",
          std::string(canopen::device_kind(e.device_type)).c_str(), e.device_type & 0xFFFFu,
          e.has_status_word ? " " : "",
          e.has_status_word
              ? std::string(cia408::to_string(cia408::decode_status_word(e.status_word))).c_str()
              : "");
      std::snprintf(line, sizeof line, "%4u  %-16s 0x%08X  %-24s %-10s %-10s %-10s %-10s %s\n",
                    e.node, std::string(canopen::to_string(e.nmt)).c_str(), e.device_type,
                    e.device_name.c_str(), e.has_identity ? hex(e.vendor, 8).c_str() : "-",
                    e.has_identity ? hex(e.product, 8).c_str() : "-",
                    e.has_identity ? hex(e.revision, 8).c_str() : "-",
                    e.has_identity ? hex(e.serial, 8).c_str() : "-", device);
      out << line;
      if (e.nmt == NmtState::kUnknown)
        out << "      note: no heartbeat heard (0x1017 = 0?); the node answers SDO, so it is "
               "pre-operational or operational\n";
      if (!e.notes.empty()) out << "      note: " << e.notes << "\n";
    }
    out << found.size() << " of " << scan.candidates() << " nodes answered on " << bus.name()
        << " (SDO timeout " << timeout << " s)\n";
  }
  if (found.empty()) err << "canopen scan: no node answered on " << bus.name() << "\n";
  return found.empty() ? 1 : 0;
}

int run_sdo(cli::Args& args, std::ostream& out, std::ostream& err) {
  // Options first, so their values are not taken for positionals.
  Session s(args);
  const bool as_json = args.flag("--json");
  const ValueType type = parse_type(args.option("--type"));
  const double timeout = args.number_option("--timeout", 0.5);
  if (!(timeout > 0 && timeout <= 60)) throw cli::UsageError("--timeout must be in (0, 60] seconds");
  const int retries = static_cast<int>(args.number_option("--retries", 1));
  const auto verb = args.positional(1);
  if (!verb || (*verb != "read" && *verb != "write"))
    throw cli::UsageError("usage: jointctl canopen sdo read|write NODE INDEX[:SUB] [VALUE] --bus URI");
  const bool write = *verb == "write";
  const auto node_s = args.positional(2), obj_s = args.positional(3);
  const auto value_s = write ? args.positional(4) : std::nullopt;
  if (!node_s || !obj_s || (write && !value_s))
    throw cli::UsageError(std::string("usage: jointctl canopen sdo ") + *verb + " NODE INDEX[:SUB]" +
                     (write ? " VALUE --type T" : "") + " --bus URI");
  const std::uint8_t node = parse_node(*node_s);
  std::string bad;
  const auto object = canopen::parse_od_address(*obj_s, &bad);
  if (!object) throw cli::UsageError(bad);
  const std::uint16_t index = object->index;
  const std::uint8_t sub = object->sub;
  std::vector<std::uint8_t> data;
  if (write) data = encode_value(*value_s, type);
  args.finish();
  s.open(/*listen_only=*/false, "sdo", err);
  canopen::SdoClient c(node, canopen::SdoTiming{static_cast<std::int64_t>(timeout * 1e9), retries});
  if (write) {
    if (c.download(index, sub, data, steady_ns()) != canopen::SdoStart::kOk)
      throw cli::UsageError("value too long for one SDO transfer (max " +
                       std::to_string(canopen::SdoClient::kMaxData) + " bytes)");
  } else {
    c.upload(index, sub, steady_ns());
  }
  run_transfer(s.bus(), c, [&] { s.wait(); });
  const std::string where =
      "node " + std::to_string(node) + " " + hex(index, 4) + ":" + std::to_string(sub);
  if (c.state() != canopen::SdoState::kDone) {
    const std::string why =
        cli::InterruptScope::requested() ? std::string("interrupted") : transfer_error(c);
    if (as_json) {
      json::Value r = json::Value::object();
      r["error"] = where + ": " + why;
      if (c.abort_code()) r["abort_code"] = hex(c.abort_code(), 8);
      out << json::dump(r) << "\n";
    }
    err << "canopen sdo " << *verb << ": " << where << ": " << why << "\n";
    return 1;
  }
  json::Value r = write ? json::Value::object() : value_json(c.data(), type);
  if (as_json) {
    json::Value head = json::Value::object();
    head["node"] = node;
    head["index"] = hex(index, 4);
    head["sub"] = sub;
    if (write) head["written"] = data.size();
    for (const auto& [k, v] : r.items()) head[k] = v;
    out << json::dump(head) << "\n";
  } else if (write) {
    out << where << ": wrote " << data.size() << " bytes\n";
  } else {
    out << where << " = ";
    const json::Value* v = json::find(r, "value");
    const json::Value* t = json::find(r, "text");
    if (t)
      out << '"' << t->get<std::string>() << "\" ";
    else if (v && v->is_number())
      out << static_cast<long long>(v->get<double>()) << " ";
    else if (v && v->is_string())
      out << '"' << v->get<std::string>() << "\" ";
    out << "[" << r.at("bytes").get<std::string>() << "] (" << c.data().size() << " bytes)\n";
  }
  return 0;
}

int run_monitor(cli::Args& args, std::ostream& out, std::ostream& err) {
  Session s(args);
  const bool as_json = args.flag("--json");
  const double duration = args.number_option("--duration", 0);
  const double count = args.number_option("--count", 0);
  if (duration < 0 || count < 0)
    throw cli::UsageError("--duration and --count must be >= 0 (0: no limit)");
  args.finish();
  s.open(/*listen_only=*/true, "monitor", err);
  can::Bus& bus = s.bus();
  const std::int64_t start = steady_ns();
  const std::int64_t end = duration > 0 ? start + static_cast<std::int64_t>(duration * 1e9) : -1;
  std::uint64_t n = 0;
  while (!cli::InterruptScope::requested() && (end < 0 || steady_ns() < end) &&
         (count == 0 || n < count)) {
    can::CanFrame f;
    const std::int64_t now = steady_ns();
    bool any = false;
    while ((count == 0 || n < count) && bus.receive(f, now) == can::BusResult::kOk) {
      any = true;
      ++n;
      const double t = static_cast<double>(f.timestamp_ns - start) * 1e-9;
      const canopen::FrameClass c = canopen::classify(f);
      if (as_json) {
        json::Value r = json::Value::object();
        r["t"] = t;
        r["id"] = hex(f.id, f.extended() ? 8 : 3);
        r["frame"] = canopen::raw_frame_text(f);
        r["kind"] = std::string(canopen::to_string(c.kind));
        if (c.node) r["node"] = c.node;
        r["text"] = canopen::describe_frame(f);
        out << json::dump(r) << "\n";
      } else {
        char ts[32];
        std::snprintf(ts, sizeof ts, "%12.6f  ", t);
        out << ts;
        std::string raw = canopen::raw_frame_text(f);
        raw.resize(std::max<std::size_t>(raw.size(), 22), ' ');
        out << raw << " " << canopen::describe_frame(f) << "\n";
      }
    }
    if (any)
      out.flush();
    else
      s.wait();
  }
  if (!as_json) err << "canopen monitor: " << n << " frames\n";
  return 0;
}

}  // namespace

int run_canopen(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err) {
  (void)in;
  const cli::InterruptScope interrupt;  // Ctrl-C ends a scan or a monitor cleanly
  const auto sub = args.positional(0);
  if (!sub)
    throw cli::UsageError(
        "usage: jointctl canopen scan|sdo|monitor --bus URI ... (see jointctl canopen --help)");
  try {
    if (*sub == "scan") return run_scan(args, out, err);
    if (*sub == "sdo") return run_sdo(args, out, err);
    if (*sub == "monitor") return run_monitor(args, out, err);
    if (*sub == "eds") return run_canopen_eds(args, out, err);
  } catch (const BusUnavailable& e) {
    err << "canopen " << *sub << ": " << e.what() << "\n";
    return 1;
  }
  throw cli::UsageError("canopen: unknown subcommand '" + *sub + "' (scan, sdo, monitor, eds)");
}

}  // namespace jointd::tools
