#include "drivers/canopen/frame_text.hpp"

#include <cstdio>

#include "drivers/can/bus_state.hpp"
#include "drivers/canopen/cob_id.hpp"
#include "drivers/canopen/emcy.hpp"
#include "drivers/canopen/heartbeat.hpp"
#include "drivers/canopen/nmt.hpp"
#include "drivers/canopen/sdo_abort.hpp"

namespace jointd::canopen {

namespace {
std::string bytes_text(const can::CanFrame& f, std::size_t from = 0) {
  std::string s;
  char b[4];
  for (std::size_t i = from; i < f.len; ++i) {
    std::snprintf(b, sizeof b, i == from ? "%02X" : " %02X", f.data[i]);
    s += b;
  }
  return s;
}

std::string sdo_text(const can::CanFrame& f, bool request) {
  if (f.len != 8) return "malformed (length " + std::to_string(f.len) + ")";
  const std::uint8_t cmd = f.data[0];
  const unsigned cs = cmd >> 5;
  const unsigned index = f.data[1] | (f.data[2] << 8);
  char mux[24];
  std::snprintf(mux, sizeof mux, "0x%04X:%u", index, f.data[3]);
  if (cs == 4) {
    const std::uint32_t code =
        f.data[4] | (f.data[5] << 8) | (f.data[6] << 16) | (std::uint32_t{f.data[7]} << 24);
    char b[32];
    std::snprintf(b, sizeof b, "abort %s 0x%08X ", mux, code);
    return b + std::string(sdo_abort_text(code));
  }
  if (request) {
    switch (cs) {
      case 2:
        return std::string("upload ") + mux;
      case 1:
        return std::string("download ") + mux + ((cmd & 2) ? " expedited " : " segmented ") +
               bytes_text(f, 4);
      case 3:
        return std::string("upload segment toggle ") + ((cmd & 0x10) ? "1" : "0");
      case 0:
        return std::string("download segment toggle ") + ((cmd & 0x10) ? "1" : "0") +
               ((cmd & 1) ? " last " : " ") + bytes_text(f, 1);
      default:
        return "command 0x" + std::to_string(cmd);
    }
  }
  switch (cs) {
    case 2:
      return std::string("upload ") + mux + ((cmd & 2) ? " expedited " : " segmented size ") +
             bytes_text(f, 4);
    case 3:
      return std::string("download ") + mux + " ok";
    case 0:
      return std::string("upload segment toggle ") + ((cmd & 0x10) ? "1" : "0") +
             ((cmd & 1) ? " last " : " ") + bytes_text(f, 1);
    case 1:
      return std::string("download segment ok toggle ") + ((cmd & 0x10) ? "1" : "0");
    default:
      return "command " + std::to_string(cmd);
  }
}
}  // namespace

std::string raw_frame_text(const can::CanFrame& f) {
  char b[24];
  if (f.extended() || f.error())
    std::snprintf(b, sizeof b, "%08X#", can::to_linux_can_id(f) & 0x3FFFFFFFu);
  else
    std::snprintf(b, sizeof b, "%03X#", f.id);
  std::string s = b;
  if (f.fd()) s += "#";
  if (f.rtr()) return s + "R";
  for (std::size_t i = 0; i < f.len; ++i) {
    std::snprintf(b, sizeof b, "%02X", f.data[i]);
    s += b;
  }
  return s;
}

std::string describe_frame(const can::CanFrame& f) {
  if (f.error()) {
    const can::ErrorFrameInfo e = can::decode_error_frame(f);
    char b[48];
    std::snprintf(b, sizeof b, "error frame class 0x%03X", f.id);
    std::string s = b;
    if (e.bus_off) s += " bus-off";
    if (e.restarted) s += " restarted";
    if (e.passive) s += " error-passive";
    else if (e.warning) s += " error-warning";
    if (e.back_to_active) s += " back to error-active";
    if (e.rx_overflow) s += " controller overflow";
    if (f.id & can::err::kAck) s += " no ACK";
    if (f.id & can::err::kProt) s += " protocol violation";
    if (f.id & can::err::kTxTimeout) s += " tx timeout";
    if (e.has_counters) {
      std::snprintf(b, sizeof b, " (TEC %u, REC %u)", e.tx_error_counter, e.rx_error_counter);
      s += b;
    }
    return s;
  }
  const FrameClass c = classify(f);
  const std::string node = " node " + std::to_string(c.node);
  switch (c.kind) {
    case FrameKind::kNmt: {
      NmtCommand cmd;
      std::uint8_t target;
      if (!decode_nmt_command(f, &cmd, &target)) return "NMT malformed " + bytes_text(f);
      return "NMT " + std::string(to_string(cmd)) +
             (target ? " node " + std::to_string(target) : std::string(" all nodes"));
    }
    case FrameKind::kSync:
      return f.len ? "SYNC counter " + std::to_string(f.data[0]) : std::string("SYNC");
    case FrameKind::kEmcy: {
      EmcyMessage m;
      if (decode_emcy(f, &m) != DecodeResult::kOk) return "EMCY" + node + " malformed";
      return describe(m);
    }
    case FrameKind::kTpdo:
    case FrameKind::kRpdo:
      return std::string(c.kind == FrameKind::kTpdo ? "TPDO" : "RPDO") +
             std::to_string(c.pdo_number) + node + (f.len ? " " : "") + bytes_text(f);
    case FrameKind::kSdoRequest:
      return "SDO request" + node + " " + sdo_text(f, true);
    case FrameKind::kSdoResponse:
      return "SDO response" + node + " " + sdo_text(f, false);
    case FrameKind::kHeartbeat: {
      Heartbeat hb;
      if (decode_heartbeat(f, &hb) != DecodeResult::kOk) return "heartbeat" + node + " malformed";
      return (hb.state == NmtState::kBootUp ? "boot-up" : "heartbeat") + node + " " +
             std::string(to_string(hb.state));
    }
    case FrameKind::kOther:
      break;
  }
  return "other " + raw_frame_text(f);
}

std::string hex_text(std::uint32_t v, int digits) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%0*X", digits, v);
  return b;
}

std::string_view device_kind(std::uint32_t device_type) {
  switch (device_type & 0xFFFF) {
    case 401:
      return "I/O module";
    case 402:
      return "drive";
    case 406:
      return "encoder";
    case 408:
      return "valve";
    default:
      return "device";
  }
}

}  // namespace jointd::canopen
