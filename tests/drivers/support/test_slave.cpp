#include "tests/drivers/support/test_slave.hpp"

#include <algorithm>

#include "drivers/canopen/cob_id.hpp"
#include "drivers/canopen/emcy.hpp"
#include "drivers/canopen/heartbeat.hpp"
#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/cia402/objects.hpp"
#include "rig/node/drive_state_machine.hpp"

namespace jointd::test {

using canopen::NmtState;
using cia402::PowerState;
namespace abort = canopen::sdo_abort;

namespace {
std::vector<std::uint8_t> le(std::uint64_t v, int bytes) {
  std::vector<std::uint8_t> b;
  for (int i = 0; i < bytes; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  return b;
}
std::uint64_t from_le(const std::vector<std::uint8_t>& b) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < b.size() && i < 8; ++i) v |= std::uint64_t{b[i]} << (8 * i);
  return v;
}
// PDO-mappable: the profile's process data (drivers/cia402/objects.hpp).
bool mappable(std::uint16_t index, std::uint8_t sub) {
  return cia402::find_object(index, sub) != nullptr;
}
}  // namespace

TestSlave::TestSlave(TestSlaveOptions options) : opt_(std::move(options)) {
  install_defaults();
}

void TestSlave::install_defaults() {
  od_.clear();
  const std::uint8_t n = opt_.node;
  set_u(0x1000, 0, opt_.device_type, 4, false);
  set_u(0x1001, 0, 0, 1, false);
  set(0x1008, 0, std::vector<std::uint8_t>(opt_.device_name.begin(), opt_.device_name.end()),
      false);
  set_u(0x1016, 0, 1, 1, false);
  set_u(0x1016, 1, 0, 4);
  set_u(0x1017, 0, opt_.heartbeat_ms, 2);
  set_u(0x1018, 0, 4, 1, false);
  set_u(0x1018, 1, opt_.vendor, 4, false);
  set_u(0x1018, 2, opt_.product, 4, false);
  set_u(0x1018, 3, opt_.revision, 4, false);
  set_u(0x1018, 4, opt_.serial, 4, false);
  for (int k = 0; k < 4; ++k) {
    const std::uint16_t rc = static_cast<std::uint16_t>(0x1400 + k),
                        tc = static_cast<std::uint16_t>(0x1800 + k);
    set_u(rc, 0, 2, 1, false);
    set_u(rc, 1, (canopen::kRpdoBase[k] + n) | 0x80000000u, 4);
    set_u(rc, 2, 255, 1);
    set_u(tc, 0, 2, 1, false);
    set_u(tc, 1, (canopen::kTpdoBase[k] + n) | 0x80000000u, 4);
    set_u(tc, 2, 255, 1);
    const std::uint16_t rm = static_cast<std::uint16_t>(0x1600 + k),
                        tm = static_cast<std::uint16_t>(0x1A00 + k);
    set_u(rm, 0, 0, 1);
    set_u(tm, 0, 0, 1);
    for (std::uint8_t s = 1; s <= 8; ++s) {
      set_u(rm, s, 0, 4);
      set_u(tm, s, 0, 4);
    }
  }
  const std::string user = "initial user data";
  set(0x2000, 0, std::vector<std::uint8_t>(user.begin(), user.end()), true);  // a writable string
  for (const cia402::ProfileObject& o : cia402::kObjects)  // the process data
    set_u(o.index, o.sub, 0, o.bits / 8, o.master_writes);
  set_u(0x6007, 0, 1, 2);
  set_u(0x605A, 0, 2, 2);
  set_u(0x605E, 0, 2, 2);
  set_u(0x6076, 0, 1000, 4);
}

bool TestSlave::has(std::uint16_t index, std::uint8_t sub) const {
  return od_.count(key(index, sub));
}

std::vector<std::uint8_t> TestSlave::get(std::uint16_t index, std::uint8_t sub) const {
  auto it = od_.find(key(index, sub));
  return it == od_.end() ? std::vector<std::uint8_t>{} : it->second.value;
}

std::uint32_t TestSlave::get_u32(std::uint16_t index, std::uint8_t sub) const {
  return static_cast<std::uint32_t>(from_le(get(index, sub)));
}

void TestSlave::set(std::uint16_t index, std::uint8_t sub, std::vector<std::uint8_t> value,
                    bool writable) {
  od_[key(index, sub)] = Entry{std::move(value), writable};
}

void TestSlave::set_u(std::uint16_t index, std::uint8_t sub, std::uint32_t v, int bytes,
                      bool writable) {
  set(index, sub, le(v, bytes), writable);
}

std::uint16_t TestSlave::statusword() const {
  std::uint16_t s = cia402::sw::for_state(power_) | cia402::sw::kRemote;
  if (power_ == PowerState::kSwitchedOn || power_ == PowerState::kOperationEnabled ||
      power_ == PowerState::kQuickStopActive)
    s |= cia402::sw::kVoltageEnabled;
  if (power_ == PowerState::kOperationEnabled && target_position_ == position_)
    s |= cia402::sw::kTargetReached;
  if (following_error_) s |= cia402::sw::kOpMode13;
  if (mode_ == 6 && homed_) s |= cia402::sw::kOpMode12 | cia402::sw::kTargetReached;
  return s;
}

void TestSlave::send(can::Bus& out, const can::CanFrame& f) {
  if (!silent_) out.send(f);
}

void TestSlave::reset_communication(std::int64_t now_ns, can::Bus& out) {
  // Communication objects back to defaults (CiA 301: reset communication), keep the rest.
  const auto saved = od_;
  install_defaults();
  for (const auto& [k, e] : saved) {
    const std::uint16_t index = static_cast<std::uint16_t>(k >> 8);
    if (index >= 0x6000) od_[k] = e;
  }
  sdo_phase_ = SdoPhase::kIdle;
  for (bool& p : rpdo_pending_) p = false;
  master_last_ns_ = -1;
  master_lost_ = false;
  next_heartbeat_ns_ = -1;
  nmt_ = NmtState::kBootUp;
  send(out, canopen::make_heartbeat(opt_.node, NmtState::kBootUp, now_ns));
  nmt_ = NmtState::kPreOperational;
  if (power_ == PowerState::kNotReadyToSwitchOn) power_ = PowerState::kSwitchOnDisabled;
}

void TestSlave::power_on(std::int64_t now_ns, can::Bus& out) {
  if (powered_on_) return;
  powered_on_ = true;
  if (opt_.send_boot_up_at_power_on) {
    reset_communication(now_ns, out);
  } else {
    nmt_ = NmtState::kPreOperational;
    power_ = PowerState::kSwitchOnDisabled;
  }
}

void TestSlave::step(std::int64_t now_ns, can::Bus& out) {
  power_on(now_ns, out);
  const std::uint32_t hb_ms = static_cast<std::uint32_t>(from_le(get(0x1017, 0)));
  if (hb_ms > 0) {
    if (next_heartbeat_ns_ < 0 || now_ns >= next_heartbeat_ns_) {
      send(out, canopen::make_heartbeat(opt_.node, nmt_, now_ns));
      next_heartbeat_ns_ = now_ns + std::int64_t{hb_ms} * 1'000'000;
    }
  }
  const std::uint32_t consumer = get_u32(0x1016, 1);
  const std::uint32_t timeout_ms = consumer & 0xFFFF;
  if (timeout_ms > 0 && master_last_ns_ >= 0 && !master_lost_ &&
      now_ns - master_last_ns_ > std::int64_t{timeout_ms} * 1'000'000) {
    master_lost_ = true;
    // Heartbeat error: EMCY 0x8130, and the drive stops (0x6007 = 1: fault).
    send(out, canopen::make_emcy(opt_.node, 0x8130, 0x11, {}, now_ns));
    if (power_ == PowerState::kOperationEnabled || power_ == PowerState::kSwitchedOn ||
        power_ == PowerState::kReadyToSwitchOn || power_ == PowerState::kQuickStopActive) {
      power_ = PowerState::kFault;
      fault_cause_ = false;
    }
  }
}

void TestSlave::inject_fault(std::uint16_t emcy_code, std::int64_t now_ns, can::Bus& out) {
  fault_cause_ = true;
  power_ = PowerState::kFaultReactionActive;
  fault_reaction_left_ = 2;
  set_u(0x603F, 0, emcy_code, 2, false);
  set_u(0x1001, 0, 0x01, 1, false);
  send(out, canopen::make_emcy(opt_.node, emcy_code, 0x01, {0xDE, 0xAD, 0x00, 0x00, 0x01}, now_ns));
}

void TestSlave::on_frame(const can::CanFrame& f, std::int64_t now_ns, can::Bus& out) {
  if (silent_ || f.error() || f.extended()) return;
  const std::uint8_t n = opt_.node;
  if (f.id == canopen::kNmtCobId) {
    canopen::NmtCommand cmd;
    std::uint8_t target;
    if (!canopen::decode_nmt_command(f, &cmd, &target) || (target != 0 && target != n)) return;
    switch (cmd) {
      case canopen::NmtCommand::kStart:
        nmt_ = NmtState::kOperational;
        break;
      case canopen::NmtCommand::kStop:
        nmt_ = NmtState::kStopped;
        break;
      case canopen::NmtCommand::kEnterPreOperational:
        nmt_ = NmtState::kPreOperational;
        break;
      case canopen::NmtCommand::kResetNode:
        power_ = PowerState::kSwitchOnDisabled;
        reset_communication(now_ns, out);
        break;
      case canopen::NmtCommand::kResetCommunication:
        reset_communication(now_ns, out);
        break;
    }
    return;
  }
  if (nmt_ == NmtState::kStopped) return;  // stopped: only NMT
  if (f.id == canopen::kSyncCobId) {
    if (nmt_ == NmtState::kOperational) on_sync(now_ns, out);
    return;
  }
  if (f.id == canopen::kSdoRxBase + n) {
    on_sdo(f, out);
    return;
  }
  canopen::Heartbeat hb;
  if (canopen::decode_heartbeat(f, &hb) == canopen::DecodeResult::kOk) {
    const std::uint32_t consumer = get_u32(0x1016, 1);
    if (((consumer >> 16) & 0x7F) == hb.node) {
      master_last_ns_ = now_ns;
      master_lost_ = false;
    }
    return;
  }
  if (nmt_ != NmtState::kOperational) return;
  for (int k = 0; k < 4; ++k) {
    const std::uint32_t cob = get_u32(static_cast<std::uint16_t>(0x1400 + k), 1);
    if (cob & 0x80000000u) continue;
    if ((cob & 0x7FF) == f.id) {
      const std::uint32_t type = get_u32(static_cast<std::uint16_t>(0x1400 + k), 2);
      if (type <= 240) {
        rpdo_frame_[k] = f;  // synchronous: applied at the next SYNC
        rpdo_pending_[k] = true;
      } else {
        apply_rpdo(k, f);
      }
    }
  }
}

std::int64_t TestSlave::object_value(std::uint16_t index, std::uint8_t sub) const {
  if (sub == 0) {
    switch (index) {
      case 0x6041:
        return statusword();
      case 0x6061:
        return mode_;
      case 0x6064:
        return position_;
      case 0x606C:
        return velocity_;
      case 0x6077:
        return torque_;
      default:
        break;
    }
  }
  return static_cast<std::int64_t>(from_le(get(index, sub)));
}

void TestSlave::store_object(std::uint16_t index, std::uint8_t sub, std::int64_t v, int bits) {
  set(index, sub, le(static_cast<std::uint64_t>(v), (bits + 7) / 8), true);
}

void TestSlave::apply_rpdo(int k, const can::CanFrame& f) {
  const std::uint16_t map = static_cast<std::uint16_t>(0x1600 + k);
  const std::uint32_t count = get_u32(map, 0);
  std::size_t bit = 0;
  for (std::uint8_t s = 1; s <= count; ++s) {
    const std::uint32_t e = get_u32(map, s);
    const std::uint16_t index = static_cast<std::uint16_t>(e >> 16);
    const std::uint8_t sub = static_cast<std::uint8_t>(e >> 8);
    const int bits = static_cast<int>(e & 0xFF);
    std::uint64_t v = 0;
    for (int b = 0; b < bits; ++b) {
      const std::size_t pos = bit + static_cast<std::size_t>(b);
      if (pos / 8 < f.len && ((f.data[pos / 8] >> (pos % 8)) & 1u)) v |= std::uint64_t{1} << b;
    }
    bit += static_cast<std::size_t>(bits);
    store_object(index, sub, static_cast<std::int64_t>(v), bits);
  }
  ++rpdos_applied_;
}

void TestSlave::send_tpdo(int k, can::Bus& out, std::int64_t now_ns) {
  const std::uint16_t map = static_cast<std::uint16_t>(0x1A00 + k);
  const std::uint32_t count = get_u32(map, 0);
  can::CanFrame f;
  f.id = get_u32(static_cast<std::uint16_t>(0x1800 + k), 1) & 0x7FF;
  f.timestamp_ns = now_ns;
  std::size_t bit = 0;
  for (std::uint8_t s = 1; s <= count; ++s) {
    const std::uint32_t e = get_u32(map, s);
    const std::uint64_t v = static_cast<std::uint64_t>(
        object_value(static_cast<std::uint16_t>(e >> 16), static_cast<std::uint8_t>(e >> 8)));
    const int bits = static_cast<int>(e & 0xFF);
    for (int b = 0; b < bits; ++b) {
      const std::size_t pos = bit + static_cast<std::size_t>(b);
      if ((v >> b) & 1u) f.data[pos / 8] |= static_cast<std::uint8_t>(1u << (pos % 8));
    }
    bit += static_cast<std::size_t>(bits);
  }
  f.len = static_cast<std::uint8_t>((bit + 7) / 8);
  send(out, f);
  ++tpdos_sent_;
}

void TestSlave::on_sync(std::int64_t now_ns, can::Bus& out) {
  ++syncs_;
  for (int k = 0; k < 4; ++k) {
    if (rpdo_pending_[k]) {
      apply_rpdo(k, rpdo_frame_[k]);
      rpdo_pending_[k] = false;
    }
  }
  mode_ = static_cast<std::int8_t>(from_le(get(0x6060, 0)));
  apply_controlword(static_cast<std::uint16_t>(from_le(get(0x6040, 0))), now_ns, out);
  // Plant: ideal drive.
  target_position_ = static_cast<std::int32_t>(from_le(get(0x607A, 0)));
  target_velocity_ = static_cast<std::int32_t>(from_le(get(0x60FF, 0)));
  target_torque_ = static_cast<std::int16_t>(from_le(get(0x6071, 0)));
  if (power_ == PowerState::kOperationEnabled) {
    if (mode_ == 8) {
      velocity_ = target_position_ - position_;
      position_ = target_position_;
    } else if (mode_ == 9) {
      velocity_ = target_velocity_;
      position_ += velocity_ / 1000;
    } else if (mode_ == 10) {
      torque_ = target_torque_;
    } else if (mode_ == 6) {
      if (homing_ && --homing_left_ <= 0) {
        homing_ = false;
        homed_ = true;
        position_ = 0;
      }
    }
  } else {
    velocity_ = 0;
    torque_ = 0;
  }
  for (int k = 0; k < 4; ++k) {
    const std::uint16_t comm = static_cast<std::uint16_t>(0x1800 + k);
    const std::uint32_t cob = get_u32(comm, 1);
    const std::uint32_t type = get_u32(comm, 2);
    if ((cob & 0x80000000u) || type == 0 || type > 240) continue;
    if (syncs_ % type == 0) send_tpdo(k, out, now_ns);
  }
}

void TestSlave::apply_controlword(std::uint16_t cw, std::int64_t now_ns, can::Bus& out) {
  (void)now_ns;
  (void)out;
  const bool edge7 = (cw & 0x80) && !(last_cw_ & 0x80);
  last_cw_ = cw;
  const int qs_option = static_cast<int>(static_cast<std::int16_t>(from_le(get(0x605A, 0))));
  // Homing start: rising edge of bit 4 in homing mode.
  if (mode_ == 6 && power_ == PowerState::kOperationEnabled && (cw & 0x10) && !homing_ && !homed_) {
    homing_ = true;
    homing_left_ = 5;
  }
  switch (power_) {
    case PowerState::kNotReadyToSwitchOn:
      power_ = PowerState::kSwitchOnDisabled;
      break;
    case PowerState::kFaultReactionActive:
      if (--fault_reaction_left_ <= 0) power_ = PowerState::kFault;
      break;
    case PowerState::kFault:
      if (edge7 && !fault_cause_) {
        power_ = PowerState::kSwitchOnDisabled;
        set_u(0x603F, 0, 0, 2, false);
        set_u(0x1001, 0, 0, 1, false);
      }
      break;
    default: {
      // Controlword transitions: the rig's drive-side state machine (one implementation).
      const PowerState before = power_;
      const rig::DriveTransition t = rig::drive_transition(power_, cw, edge7, qs_option >= 5);
      power_ = t.next;
      if (t.quick_stop_started) {
        ramp_left_ = opt_.quick_stop_cycles;
      } else if (before == PowerState::kQuickStopActive && power_ == PowerState::kQuickStopActive &&
                 ramp_left_ > 0 && --ramp_left_ == 0 && qs_option <= 4) {
        power_ = PowerState::kSwitchOnDisabled;  // ramp done; options 0..4 leave quick stop
      }
      break;
    }
  }
}

void TestSlave::sdo_abort(can::Bus& out, std::uint16_t index, std::uint8_t sub,
                          std::uint32_t code) {
  can::CanFrame f;
  f.id = canopen::kSdoTxBase + opt_.node;
  f.len = 8;
  f.data[0] = 0x80;
  f.data[1] = static_cast<std::uint8_t>(index);
  f.data[2] = static_cast<std::uint8_t>(index >> 8);
  f.data[3] = sub;
  for (int i = 0; i < 4; ++i) f.data[4 + i] = static_cast<std::uint8_t>(code >> (8 * i));
  send(out, f);
  sdo_phase_ = SdoPhase::kIdle;
}

std::uint32_t TestSlave::check_write(std::uint16_t index, std::uint8_t sub,
                                     const std::vector<std::uint8_t>& v) {
  auto it = od_.find(key(index, sub));
  if (it == od_.end()) {
    bool any = false;
    for (const auto& [k, e] : od_) any |= (k >> 8) == index;
    return any ? abort::kNoSubIndex : abort::kNoObject;
  }
  if (!it->second.writable) return abort::kReadOnly;
  if (v.size() != it->second.value.size())
    return v.size() > it->second.value.size() ? abort::kLengthTooHigh : abort::kLengthTooLow;
  const std::uint32_t value = static_cast<std::uint32_t>(from_le(v));
  // PDO mapping objects (CiA 301 7.4.8): entries only while the PDO is disabled and the count
  // is 0; entries must name mappable objects; the count must fit in 64 bits.
  if ((index >= 0x1600 && index <= 0x1603) || (index >= 0x1A00 && index <= 0x1A03)) {
    const std::uint16_t comm = static_cast<std::uint16_t>(index - 0x200);
    if (!(get_u32(comm, 1) & 0x80000000u)) return abort::kDeviceState;
    if (sub >= 1) {
      if (get_u32(index, 0) != 0) return abort::kDeviceState;
      const std::uint16_t obj = static_cast<std::uint16_t>(value >> 16);
      if (!has(obj, static_cast<std::uint8_t>(value >> 8))) return abort::kNoObject;
      if (!mappable(obj, static_cast<std::uint8_t>(value >> 8))) return abort::kNotMappable;
    } else {
      if (value > 8) return abort::kValueRange;
      std::uint32_t bits = 0;
      for (std::uint8_t s = 1; s <= value; ++s) bits += get_u32(index, s) & 0xFF;
      if (bits > 64) return abort::kPdoLengthExceeded;
    }
  }
  if (index == 0x605A && static_cast<std::int16_t>(value) > 8) return abort::kValueRange;
  if (index == 0x605E && static_cast<std::int16_t>(value) > 4) return abort::kValueRange;
  return 0;
}

void TestSlave::on_sdo(const can::CanFrame& f, can::Bus& out) {
  if (f.len != 8) return;
  ++sdo_requests_;
  const std::uint8_t cmd = f.data[0];
  const std::uint8_t ccs = cmd >> 5;
  const std::uint16_t index = static_cast<std::uint16_t>(f.data[1] | (f.data[2] << 8));
  const std::uint8_t sub = f.data[3];
  can::CanFrame r;
  r.id = canopen::kSdoTxBase + opt_.node;
  r.len = 8;
  if (ccs == 4) {  // abort from the client
    sdo_phase_ = SdoPhase::kIdle;
    return;
  }
  if (ccs == 2 || ccs == 1) {  // initiate upload / download: any old transfer is forgotten
    if (auto fa = forced_aborts_.find(index); fa != forced_aborts_.end())
      return sdo_abort(out, index, sub, fa->second);
  }
  switch (ccs) {
    case 2: {  // initiate upload
      auto it = od_.find(key(index, sub));
      if (it == od_.end()) {
        bool any = false;
        for (const auto& [k, e] : od_) any |= (k >> 8) == index;
        return sdo_abort(out, index, sub, any ? abort::kNoSubIndex : abort::kNoObject);
      }
      std::vector<std::uint8_t> v = it->second.value;
      if (sub == 0 && index == 0x6041) v = le(statusword(), 2);
      if (sub == 0 && index == 0x6064) v = le(static_cast<std::uint32_t>(position_), 4);
      r.data[1] = f.data[1];
      r.data[2] = f.data[2];
      r.data[3] = sub;
      if (v.size() <= 4) {
        r.data[0] = static_cast<std::uint8_t>(0x43 | ((4 - v.size()) << 2));
        std::copy(v.begin(), v.end(), r.data.begin() + 4);
        sdo_phase_ = SdoPhase::kIdle;
      } else {
        r.data[0] = 0x41;
        const std::uint32_t s = static_cast<std::uint32_t>(v.size());
        for (int i = 0; i < 4; ++i) r.data[4 + i] = static_cast<std::uint8_t>(s >> (8 * i));
        sdo_phase_ = SdoPhase::kUpload;
        sdo_buf_ = v;
        sdo_pos_ = 0;
        sdo_toggle_ = false;
        sdo_index_ = index;
        sdo_sub_ = sub;
      }
      send(out, r);
      return;
    }
    case 3: {  // upload segment request
      if (sdo_phase_ != SdoPhase::kUpload)
        return sdo_abort(out, sdo_index_, sdo_sub_, abort::kInvalidCommand);
      const bool t = cmd & 0x10;
      if (t != sdo_toggle_)
        return sdo_abort(out, sdo_index_, sdo_sub_, abort::kToggleNotAlternated);
      const std::size_t k = std::min<std::size_t>(7, sdo_buf_.size() - sdo_pos_);
      const bool last = sdo_pos_ + k == sdo_buf_.size();
      r.data[0] = static_cast<std::uint8_t>((t ? 0x10 : 0) | ((7 - k) << 1) | (last ? 1 : 0));
      std::copy_n(sdo_buf_.begin() + static_cast<std::ptrdiff_t>(sdo_pos_), k, r.data.begin() + 1);
      sdo_pos_ += k;
      sdo_toggle_ = !sdo_toggle_;
      if (last) sdo_phase_ = SdoPhase::kIdle;
      send(out, r);
      return;
    }
    case 1: {  // initiate download
      const bool expedited = cmd & 0x02, sized = cmd & 0x01;
      if (expedited) {
        const std::size_t n = sized ? 4 - ((cmd >> 2) & 3) : 4;
        std::vector<std::uint8_t> v(f.data.begin() + 4,
                                    f.data.begin() + 4 + static_cast<std::ptrdiff_t>(n));
        if (const std::uint32_t code = check_write(index, sub, v))
          return sdo_abort(out, index, sub, code);
        od_[key(index, sub)].value = v;
        r.data[0] = 0x60;
        r.data[1] = f.data[1];
        r.data[2] = f.data[2];
        r.data[3] = sub;
        send(out, r);
        sdo_phase_ = SdoPhase::kIdle;
        return;
      }
      if (!has(index, sub)) return sdo_abort(out, index, sub, abort::kNoObject);
      sdo_phase_ = SdoPhase::kDownload;
      sdo_index_ = index;
      sdo_sub_ = sub;
      sdo_buf_.clear();
      sdo_size_ = sized ? (std::size_t{f.data[4]} | (std::size_t{f.data[5]} << 8) |
                           (std::size_t{f.data[6]} << 16) | (std::size_t{f.data[7]} << 24))
                        : 0;
      sdo_toggle_ = false;
      r.data[0] = 0x60;
      r.data[1] = f.data[1];
      r.data[2] = f.data[2];
      r.data[3] = sub;
      send(out, r);
      return;
    }
    case 0: {  // download segment
      if (sdo_phase_ != SdoPhase::kDownload)
        return sdo_abort(out, sdo_index_, sdo_sub_, abort::kInvalidCommand);
      const bool t = cmd & 0x10;
      if (t != sdo_toggle_)
        return sdo_abort(out, sdo_index_, sdo_sub_, abort::kToggleNotAlternated);
      const std::size_t k = 7 - ((cmd >> 1) & 7);
      sdo_buf_.insert(sdo_buf_.end(), f.data.begin() + 1,
                      f.data.begin() + 1 + static_cast<std::ptrdiff_t>(k));
      if (cmd & 0x01) {
        if (sdo_size_ && sdo_buf_.size() != sdo_size_)
          return sdo_abort(out, sdo_index_, sdo_sub_, abort::kLengthMismatch);
        auto it = od_.find(key(sdo_index_, sdo_sub_));
        if (it->second.writable == false)
          return sdo_abort(out, sdo_index_, sdo_sub_, abort::kReadOnly);
        // Variable-length objects (strings, domains) take any length.
        it->second.value = sdo_buf_;
        sdo_phase_ = SdoPhase::kIdle;
      }
      r.data[0] = static_cast<std::uint8_t>(0x20 | (t ? 0x10 : 0));
      sdo_toggle_ = !sdo_toggle_;
      send(out, r);
      return;
    }
    default:
      return sdo_abort(out, index, sub, abort::kInvalidCommand);
  }
}

TestSlave& TestSlaveSet::add(TestSlaveOptions options) {
  slaves_.push_back(std::make_unique<TestSlave>(std::move(options)));
  return *slaves_.back();
}

void TestSlaveSet::pump(std::int64_t now_ns) {
  // Powered on before the first frame is heard: a request that arrived before (the master does
  // not wait for the boot-up) is answered by a booted node, not wiped by its boot (a segmented
  // SDO upload begun and then reset gave abort 0x05040001 at the next segment).
  for (auto& s : slaves_) s->power_on(now_ns, bus_);
  can::CanFrame f;
  while (bus_.receive(f, now_ns) == can::BusResult::kOk)
    for (auto& s : slaves_) s->on_frame(f, now_ns, bus_);
  for (auto& s : slaves_) s->step(now_ns, bus_);
  bus_.flush();
}

}  // namespace jointd::test
