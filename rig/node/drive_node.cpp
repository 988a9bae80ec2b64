#include "rig/node/drive_node.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "drivers/canopen/cob_id.hpp"
#include "drivers/canopen/emcy.hpp"
#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/cia402/objects.hpp"
#include "drivers/cia408/objects.hpp"
#include "rig/node/drive_state_machine.hpp"

namespace jointd::rig {

using canopen::NmtState;
using cia402::Mode;
using cia402::PowerState;
namespace ab = canopen::sdo_abort;
namespace obj = cia402::obj;
namespace hm = cia402::homing_method;

namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr std::uint32_t kPdoInvalid = 0x80000000u;
bool is_mapping(std::uint16_t i) {
  return (i >= 0x1600 && i <= 0x1603) || (i >= 0x1A00 && i <= 0x1A03);
}
bool is_pdo_comm(std::uint16_t i) {
  return (i >= 0x1400 && i <= 0x1403) || (i >= 0x1800 && i <= 0x1803);
}
// Error register 0x1001 bits for an EMCY code's class (CiA 301 table 48): generic, plus current,
// voltage, temperature or communication.
std::uint8_t register_bits(std::uint16_t code) {
  using canopen::EmcyClass;
  switch (canopen::emcy_class(code)) {
    case EmcyClass::kCurrent:
      return 0x03;
    case EmcyClass::kVoltage:
      return 0x05;
    case EmcyClass::kTemperature:
      return 0x09;
    case EmcyClass::kCommunication:
    case EmcyClass::kProtocol:
      return 0x11;
    default:
      return 0x01;
  }
}
}  // namespace

DriveNode::DriveNode(DriveNodeOptions options, AxisPlant& plant)
    : options_(std::move(options)), plant_(plant), sdo_(od_, options_.node) {
  scaling_.counts_per_rad = static_cast<double>(options_.counts_per_rev) / kTwoPi;
  scaling_.velocity_units_per_rad_s = options_.velocity_units_per_rad_s;
  scaling_.rated_torque_nm = options_.rated_torque_nm;
  options_.encoder.counts_per_rev = options_.counts_per_rev;
  encoder_state_ = make_encoder_state(options_.encoder);
  // An incremental encoder reads from wherever its counter stood at power-on until homed.
  referenced_ = !options_.encoder.incremental;
  scaling_.position_offset_counts = encoder_power_on_offset(options_.encoder);
  index_seen_position_ = plant_.measure().position;
  if (options_.valve) valve_.emplace(*options_.valve);
  install_objects();
  od_.set_validator(&DriveNode::validate, this);
  update_actuals();
}

void DriveNode::install_objects() {
  if (options_.cia402 || valve_ || options_.position_encoder) install_communication_objects();
  if (options_.cia402) install_cia402_objects();
  if (valve_) valve_->install(od_);
  if (options_.position_encoder)  // CiA 406 position value
    od_.add(0x6004, 0, DataType::kU32, Access::kRo, 0, true);
  for (const ObjectEntry& e : options_.dictionary) od_.set_entry(e);
}

// CiA 301: identity, error objects, heartbeats, the PDO communication and mapping records.
void DriveNode::install_communication_objects() {
  using A = Access;
  using T = DataType;
  const std::uint8_t n = options_.node;
  od_.add(0x1000, 0, T::kU32, A::kConst, options_.device_type);
  od_.add(0x1001, 0, T::kU8, A::kRo, 0);
  od_.add_ranged(0x1003, 0, T::kU8, A::kRw, 0, 0, 0);  // only 0 may be written: clears the list
  for (std::uint8_t s = 1; s <= 8; ++s) od_.add(0x1003, s, T::kU32, A::kRo, 0);
  od_.add(0x1005, 0, T::kU32, A::kRo, canopen::kSyncCobId);
  od_.add_string(0x1008, 0, options_.device_name, A::kConst);
  od_.add(0x1014, 0, T::kU32, A::kRo, canopen::kEmcyBase + n);
  od_.add(0x1016, 0, T::kU8, A::kConst, 1);
  od_.add(0x1016, 1, T::kU32, A::kRw, 0);
  od_.add(0x1017, 0, T::kU16, A::kRw, options_.heartbeat_ms);
  od_.add(0x1018, 0, T::kU8, A::kConst, 4);
  od_.add(0x1018, 1, T::kU32, A::kConst, options_.vendor);
  od_.add(0x1018, 2, T::kU32, A::kConst, options_.product);
  od_.add(0x1018, 3, T::kU32, A::kConst, options_.revision);
  od_.add(0x1018, 4, T::kU32, A::kConst, options_.serial);
  for (std::uint16_t k = 0; k < 4; ++k) {
    for (const bool rx : {true, false}) {
      const std::uint16_t comm = static_cast<std::uint16_t>((rx ? 0x1400 : 0x1800) + k);
      const std::uint16_t map = static_cast<std::uint16_t>((rx ? 0x1600 : 0x1A00) + k);
      const std::uint32_t base = rx ? canopen::kRpdoBase[k] : canopen::kTpdoBase[k];
      od_.add(comm, 0, T::kU8, A::kConst, 2);
      od_.add(comm, 1, T::kU32, A::kRw, (base + n) | kPdoInvalid);
      od_.add(comm, 2, T::kU8, A::kRw, 255);
      od_.add_ranged(map, 0, T::kU8, A::kRw, 0, 0, 8);
      for (std::uint8_t s = 1; s <= 8; ++s) od_.add(map, s, T::kU32, A::kRw, 0);
    }
  }
}

void DriveNode::install_cia402_objects() {
  using A = Access;
  using T = DataType;
  const auto rated_mnm = static_cast<std::int64_t>(std::lround(options_.rated_torque_nm * 1000.0));
  // 0x6072 is 16 bits: a motor stronger than 65.5 × its rated torque tops out there.
  const auto max_pm = std::min<std::int64_t>(
      65535, std::lround(1000.0 * options_.max_torque_nm / options_.rated_torque_nm));
  const auto decel =
      static_cast<std::int64_t>(std::lround(100.0 * options_.velocity_units_per_rad_s));
  // The process data (controlword, statusword, targets, actual values): the profile's table.
  for (const cia402::ProfileObject& o : cia402::kObjects)
    od_.add(o.index, o.sub, integer_type(o.bits, o.is_signed), o.master_writes ? A::kRw : A::kRo, 0,
            o.pdo);
  od_.add_ranged(0x6007, 0, T::kI16, A::kRw, 1, 0, 3);
  od_.add_ranged(0x605A, 0, T::kI16, A::kRw, 2, 0, 8);
  od_.add_ranged(0x605E, 0, T::kI16, A::kRw, 2, 0, 4);
  od_.add(0x6065, 0, T::kU32, A::kRw, 0xFFFFFFFFll);  // following error window (max = off)
  od_.add_ranged(0x6072, 0, T::kU16, A::kRw, std::min<std::int64_t>(max_pm, 0xFFFF), 0, 0xFFFF,
                 true);
  od_.add_ranged(0x6076, 0, T::kU32, A::kRw, rated_mnm, 1, 0xFFFFFFFFll);
  od_.add(obj::kHomeOffset, 0, T::kI32, A::kRw, 0);
  // Software position limits: the full INTEGER32 range is "no limit" (the default).
  od_.add(obj::kSoftwarePositionLimit, 0, T::kU8, A::kConst, 2);
  od_.add(obj::kSoftwarePositionLimit, 1, T::kI32, A::kRw, INT32_MIN);
  od_.add(obj::kSoftwarePositionLimit, 2, T::kI32, A::kRw, INT32_MAX);
  od_.add_ranged(0x6084, 0, T::kU32, A::kRw, decel, 1, 0xFFFFFFFFll);
  od_.add_ranged(obj::kQuickStopDeceleration, 0, T::kU32, A::kRw, 4 * decel, 1, 0xFFFFFFFFll);
  od_.add(obj::kHomingMethod, 0, T::kI8, A::kRw, hm::kNone);
  od_.add(obj::kHomingSpeeds, 0, T::kU8, A::kConst, 2);
  const std::int64_t half_rev_s = cia402::velocity_to_units(scaling_, kTwoPi / 2);
  od_.add_ranged(obj::kHomingSpeeds, obj::kHomingSpeedSwitch, T::kU32, A::kRw, 2 * half_rev_s, 1,
                 0xFFFFFFFFll);
  od_.add_ranged(obj::kHomingSpeeds, obj::kHomingSpeedZero, T::kU32, A::kRw, half_rev_s, 1,
                 0xFFFFFFFFll);
  od_.add_ranged(obj::kHomingAcceleration, 0, T::kU32, A::kRw, decel, 1, 0xFFFFFFFFll);
  // Digital outputs: bit 0 sets the holding brake (0x60FE:1, a process-data row). Sub 2's bit 0
  // lets the master hold it while the motor is powered; unpowered, the drive always holds it.
  od_.add(0x60FE, 2, T::kU32, A::kRw, 0, false);
  od_.add(obj::kSupportedDriveModes, 0, T::kU32, A::kConst,
          (1u << 5) | (1u << 7) | (1u << 8) | (1u << 9));  // homing, CSP, CSV, CST
}

std::uint32_t DriveNode::validate(void* self, const ObjectEntry& e, std::int64_t v) {
  return static_cast<DriveNode*>(self)->validate_write(e, v);
}

// Object-specific rules beyond type, access and range (CiA 301 7.4.8, CiA 402).
std::uint32_t DriveNode::validate_write(const ObjectEntry& e, std::int64_t v) {
  if (is_mapping(e.index)) {
    const std::uint16_t comm = static_cast<std::uint16_t>(e.index - 0x200);
    if (!(od_.get(comm, 1) & kPdoInvalid)) return ab::kDeviceState;  // disable the PDO first
    const bool rx = e.index < 0x1A00;
    if (e.sub >= 1) {
      if (od_.get(e.index, 0) != 0) return ab::kDeviceState;  // set the count to 0 first
      if (v == 0) return 0;                                   // clearing an entry
      const auto index = static_cast<std::uint16_t>(v >> 16);
      const auto sub = static_cast<std::uint8_t>(v >> 8);
      const auto bits = static_cast<std::size_t>(v & 0xFF);
      const ObjectEntry* obj = od_.find(index, sub);
      if (!obj) return ab::kNoObject;
      if (!obj->mappable || (rx && obj->access != Access::kRw)) return ab::kNotMappable;
      if (bits != 8 * type_size(obj->type)) return ab::kLengthMismatch;
    } else {
      std::size_t bits = 0;
      for (std::uint8_t s = 1; s <= v; ++s) {
        const std::int64_t entry = od_.get(e.index, s);
        if (entry == 0) return ab::kValueRange;  // counting an empty entry
        bits += static_cast<std::size_t>(entry & 0xFF);
      }
      if (bits > 64) return ab::kPdoLengthExceeded;
    }
    pdos_dirty_ = true;
    return 0;
  }
  if (is_pdo_comm(e.index)) {
    if (e.sub == 1) {
      const std::int64_t old = od_.get(e.index, 1);
      // While the PDO is valid only bit 31 may change (CiA 301).
      if (!(old & kPdoInvalid) && !(v & kPdoInvalid) && (old & 0x7FF) != (v & 0x7FF))
        return ab::kValueRange;
      if ((v & 0x7FF) == 0 || (v & 0x3FFFF800) != 0) return ab::kValueRange;
    } else if (e.sub == 2) {
      if (v > 240 && v < 252) return ab::kValueRange;
    }
    pdos_dirty_ = true;
    return 0;
  }
  if (valve_)
    if (const std::uint32_t abort = valve_->validate(e, v)) return abort;
  switch (e.index) {
    case 0x1016:
      if (((v >> 16) & 0xFF) > canopen::kMaxNodeId || (v >> 24) != 0) return ab::kValueRange;
      return 0;
    case 0x1003: {  // writing 0 clears the error history
      for (std::uint8_t s = 1; s <= 8; ++s) od_.put(0x1003, s, 0);
      return 0;
    }
    case obj::kModesOfOperation:
      if (v != 0 && v != static_cast<int>(Mode::kHoming) &&
          v != static_cast<int>(Mode::kCyclicPosition) &&
          v != static_cast<int>(Mode::kCyclicVelocity) &&
          v != static_cast<int>(Mode::kCyclicTorque))
        return ab::kValueRange;  // this drive supports homing, CSP, CSV and CST only (0x6502)
      return 0;
    case obj::kSoftwarePositionLimit:  // min <= max after every write
      if (e.sub == 1 ? v > od_.get(e.index, 2) : v < od_.get(e.index, 1)) return ab::kValueRange;
      return 0;
    case obj::kHomingMethod:
      if (v != hm::kNone && v != hm::kIndexNegative && v != hm::kIndexPositive &&
          v != hm::kCurrentPositionOld && v != hm::kCurrentPosition)
        return ab::kValueRange;  // no limit or home switches: index and current-position methods
      return 0;
    case 0x6076:
      scaling_.rated_torque_nm = static_cast<double>(v) / 1000.0;
      return 0;
    default:
      return 0;
  }
}

void DriveNode::send(can::Bus& out, const can::CanFrame& f) {
  if (!silent_) out.send(f);
}

void DriveNode::emcy(std::uint16_t code, std::uint8_t extra, std::int64_t now_ns, can::Bus& out) {
  const std::uint8_t reg = code == 0 ? 0 : static_cast<std::uint8_t>(register_bits(code) | extra);
  od_.put(0x1001, 0, reg);
  if (code != 0) {
    // 0x1003: newest first, at most 8.
    for (std::uint8_t s = 8; s > 1; --s)
      od_.put(0x1003, s, od_.get(0x1003, static_cast<std::uint8_t>(s - 1)));
    od_.put(0x1003, 1, code);
    od_.put(0x1003, 0, std::min<std::int64_t>(od_.get(0x1003, 0) + 1, 8));
  }
  if (nmt_ == NmtState::kStopped) return;  // EMCY is not sent in stopped (CiA 301 table 55)
  send(out, canopen::make_emcy(options_.node, code, reg, {}, now_ns));
  ++stats_.emcys;
}

void DriveNode::report_emcy(std::uint16_t code, std::int64_t now_ns, can::Bus& out) {
  if (!booted_ || silent_ || nmt_ == NmtState::kStopped) return;
  send(out, canopen::make_emcy(options_.node, code, static_cast<std::uint8_t>(od_.get(0x1001, 0)),
                               {}, now_ns));
  ++stats_.emcys;
}

void DriveNode::boot(std::int64_t now_ns, can::Bus& out, bool reset_application) {
  if (reset_application) {
    od_.restore_defaults(0x2000, 0xFFFF);
    power_ = PowerState::kSwitchOnDisabled;
    last_cw_ = 0;
    if (valve_) valve_->reset();
  }
  if (valve_ && valve_->state() == cia408::DeviceState::kNotReady) valve_->reset();  // → INIT
  od_.restore_defaults(0x1000, 0x1FFF);
  sdo_.reset();
  pdos_dirty_ = true;
  rpdo_pending_ = {};
  consumer_setting_ = 0xFFFFFFFFu;
  master_lost_ = false;
  producer_ms_ = -1;
  nmt_ = NmtState::kBootUp;
  send(out, canopen::make_heartbeat(options_.node, NmtState::kBootUp, now_ns));
  nmt_ = NmtState::kPreOperational;
  if (options_.cia402 && power_ == PowerState::kNotReadyToSwitchOn)
    power_ = PowerState::kSwitchOnDisabled;
  apply_communication_settings(now_ns);
}

void DriveNode::apply_communication_settings(std::int64_t now_ns) {
  const std::int64_t ms = od_.get(0x1017, 0);
  if (ms != producer_ms_) {
    producer_ms_ = ms;
    producer_ = canopen::HeartbeatProducer(options_.node, ms * 1'000'000);
  }
  const auto consumer = static_cast<std::uint32_t>(od_.get(0x1016, 1));
  if (consumer != consumer_setting_) {
    if (master_id_ != 0) consumer_.watch(master_id_, 0);
    consumer_setting_ = consumer;
    master_id_ = static_cast<std::uint8_t>((consumer >> 16) & 0x7F);
    const std::int64_t timeout_ms = consumer & 0xFFFF;
    // Arms on the master's first heartbeat (CiA 301), not at the moment it is configured.
    if (master_id_ != 0 && timeout_ms > 0) consumer_.watch(master_id_, timeout_ms * 1'000'000);
    master_lost_ = false;
  }
  (void)now_ns;
}

void DriveNode::on_nmt(const can::CanFrame& f, std::int64_t now_ns, can::Bus& out) {
  canopen::NmtCommand cmd;
  std::uint8_t target;
  if (!canopen::decode_nmt_command(f, &cmd, &target)) return;
  if (target != 0 && target != options_.node) return;
  switch (cmd) {
    case canopen::NmtCommand::kStart:
      if (pdos_dirty_) rebuild_pdos();
      nmt_ = NmtState::kOperational;
      break;
    case canopen::NmtCommand::kStop:
      nmt_ = NmtState::kStopped;
      break;
    case canopen::NmtCommand::kEnterPreOperational:
      nmt_ = NmtState::kPreOperational;
      break;
    case canopen::NmtCommand::kResetNode:
      boot(now_ns, out, true);
      break;
    case canopen::NmtCommand::kResetCommunication:
      boot(now_ns, out, false);
      break;
  }
}

void DriveNode::power_off() {
  off_ = true;
  power_ = PowerState::kNotReadyToSwitchOn;
  stop_ = Stop::kNone;
  torque_command_ = 0.0;
  if (valve_) valve_->power_off();
}

void DriveNode::power_on(std::int64_t now_ns, can::Bus& out) {
  if (!off_) power_off();  // a reboot of no duration
  off_ = false;
  fault_cause_ = false;
  following_error_ = false;
  limit_active_ = false;
  homing_ = Homing::kIdle;
  homing_attained_ = homing_error_ = false;
  have_target_ = false;
  last_sync_ns_ = -1;
  control::pid_reset(position_pid_);
  control::pid_reset(velocity_pid_);
  boot(now_ns, out, true);  // every object to its default, boot-up, pre-operational
}

void DriveNode::on_frame(const can::CanFrame& f, std::int64_t now_ns, can::Bus& out) {
  if (silent_ || off_ || f.error() || f.extended() || f.rtr()) return;
  if (!booted_) {  // a frame before the first step: power-on happens now, then the frame counts
    booted_ = true;
    boot(now_ns, out, false);
  }
  const std::uint8_t n = options_.node;
  if (f.id == canopen::kNmtCobId) return on_nmt(f, now_ns, out);
  if (nmt_ == NmtState::kStopped) return;  // stopped: NMT only (and our own heartbeat)
  if (f.id == canopen::kSdoRxBase + n) {
    ++stats_.sdo_requests;
    can::CanFrame r;
    if (sdo_.on_request(f, &r)) send(out, r);
    apply_communication_settings(now_ns);
    return;
  }
  if (f.id == canopen::kSyncCobId) {
    if (nmt_ == NmtState::kOperational) on_sync(now_ns, out);
    return;
  }
  if (f.id > canopen::kHeartbeatBase && f.id <= canopen::kHeartbeatBase + canopen::kMaxNodeId) {
    canopen::Heartbeat hb;
    if (canopen::decode_heartbeat(f, &hb) == canopen::DecodeResult::kOk && hb.node == master_id_) {
      can::CanFrame stamped = f;
      stamped.timestamp_ns = now_ns;
      consumer_.on_frame(stamped);
      master_lost_ = false;
    }
    return;
  }
  if (nmt_ != NmtState::kOperational) return;
  if (pdos_dirty_) rebuild_pdos();
  for (std::size_t k = 0; k < 4; ++k) {
    if (!rpdo_valid_[k] || rpdo_[k].cob_id != f.id) continue;
    if (rpdo_[k].transmission_type <= 240) {
      rpdo_frame_[k] = f;  // synchronous: takes effect at the next SYNC
      rpdo_pending_[k] = true;
    } else {
      apply_rpdo(k, f);
    }
  }
}

void DriveNode::rebuild_pdos() {
  pdos_dirty_ = false;
  for (std::size_t k = 0; k < 4; ++k) {
    for (const bool rx : {true, false}) {
      const std::uint16_t comm = static_cast<std::uint16_t>((rx ? 0x1400 : 0x1800) + k);
      const std::uint16_t map = static_cast<std::uint16_t>((rx ? 0x1600 : 0x1A00) + k);
      canopen::PdoConfig cfg;
      cfg.direction = rx ? canopen::PdoDirection::kRx : canopen::PdoDirection::kTx;
      cfg.number = static_cast<std::uint16_t>(k + 1);
      const std::int64_t cob = od_.get(comm, 1);
      cfg.cob_id = static_cast<std::uint32_t>(cob & 0x7FF);
      cfg.transmission_type = static_cast<std::uint8_t>(od_.get(comm, 2));
      const std::int64_t count = od_.get(map, 0);
      for (std::uint8_t s = 1; s <= count; ++s) {
        const std::int64_t e = od_.get(map, s);
        canopen::PdoEntry pe;
        pe.index = static_cast<std::uint16_t>(e >> 16);
        pe.sub = static_cast<std::uint8_t>(e >> 8);
        pe.bits = static_cast<std::uint8_t>(e & 0xFF);
        const ObjectEntry* obj = od_.find(pe.index, pe.sub);
        pe.is_signed = obj && (obj->type == DataType::kI8 || obj->type == DataType::kI16 ||
                               obj->type == DataType::kI32);
        cfg.entries.push_back(pe);
      }
      canopen::PdoLayout layout;
      std::string error;
      const bool ok = !(cob & kPdoInvalid) &&
                      canopen::build_pdo_layout(cfg, options_.node, slots_, &layout, &error);
      (rx ? rpdo_ : tpdo_)[k] = layout;
      (rx ? rpdo_valid_ : tpdo_valid_)[k] = ok;
      if (!rx) tpdo_sync_count_[k] = 0;
    }
  }
}

void DriveNode::apply_rpdo(std::size_t k, const can::CanFrame& f) {
  if (canopen::decode_pdo(rpdo_[k], f, image_) != canopen::PdoResult::kOk) {
    return;  // too short for the mapping: ignored (a real drive would send EMCY 0x8210)
  }
  const std::uint16_t map = static_cast<std::uint16_t>(0x1600 + k);
  for (std::uint8_t s = 1; s <= rpdo_[k].count; ++s) {
    const std::int64_t e = od_.get(map, s);
    od_.put(static_cast<std::uint16_t>(e >> 16), static_cast<std::uint8_t>(e >> 8),
            image_[rpdo_[k].entries[s - 1].slot]);
  }
  ++stats_.rpdos;
}

void DriveNode::send_tpdo(std::size_t k, std::int64_t now_ns, can::Bus& out) {
  const std::uint16_t map = static_cast<std::uint16_t>(0x1A00 + k);
  for (std::uint8_t s = 1; s <= tpdo_[k].count; ++s) {
    const std::int64_t e = od_.get(map, s);
    image_[tpdo_[k].entries[s - 1].slot] =
        od_.get(static_cast<std::uint16_t>(e >> 16), static_cast<std::uint8_t>(e >> 8));
  }
  can::CanFrame f;
  if (canopen::encode_pdo(tpdo_[k], image_, now_ns, &f) != canopen::PdoResult::kOk) return;
  const std::uint8_t type = tpdo_[k].transmission_type;
  if (type > 240) {  // event-driven: only on change, at most once per millisecond
    if (f == tpdo_last_[k] || now_ns - tpdo_last_ns_[k] < 1'000'000) return;
  }
  tpdo_last_[k] = f;
  tpdo_last_ns_[k] = now_ns;
  send(out, f);
  ++stats_.tpdos;
}

void DriveNode::on_sync(std::int64_t now_ns, can::Bus& out) {
  ++stats_.syncs;
  if (pdos_dirty_) rebuild_pdos();
  for (std::size_t k = 0; k < 4; ++k) {
    if (rpdo_pending_[k]) {
      apply_rpdo(k, rpdo_frame_[k]);
      rpdo_pending_[k] = false;
    }
  }
  // Latch the targets: CSP targets become a ramp to the new point over one SYNC period.
  if (last_sync_ns_ >= 0) sync_period_ns_ = now_ns - last_sync_ns_;
  last_sync_ns_ = now_ns;
  // CSP targets beyond the software limits are clamped to them (once the position means
  // something: absolute, or homed).
  const std::int64_t target_counts = od_.get(0x607A, 0);
  std::int64_t clamped = target_counts;
  if (referenced_)
    clamped = std::clamp(clamped, od_.get(obj::kSoftwarePositionLimit, 1),
                         od_.get(obj::kSoftwarePositionLimit, 2));
  if (mode_ == Mode::kCyclicPosition) limit_active_ = clamped != target_counts;
  // The drive closes its loop on its own encoder: a jump of that encoder (a fault) moves the
  // drive's idea of where the shaft is, not the shaft.
  const double p = cia402::counts_to_position(scaling_, clamped - encoder_offset_);
  if (!have_target_)
    previous_target_position_ = p;
  else
    previous_target_position_ = target_position_;
  target_position_ = p;
  have_target_ = true;
  target_rate_ = sync_period_ns_ > 0 ? (target_position_ - previous_target_position_) /
                                           (static_cast<double>(sync_period_ns_) * 1e-9)
                                     : 0.0;
  target_velocity_ = cia402::units_to_velocity(scaling_, od_.get(0x60FF, 0));
  target_torque_ = cia402::per_mille_to_torque(scaling_, od_.get(0x6071, 0));
  // TPDOs carry the state at this SYNC.
  update_actuals();
  for (std::size_t k = 0; k < 4; ++k) {
    if (!tpdo_valid_[k]) continue;
    const std::uint8_t type = tpdo_[k].transmission_type;
    if (type == 0 || type > 240) continue;
    if (++tpdo_sync_count_[k] >= type) {
      tpdo_sync_count_[k] = 0;
      send_tpdo(k, now_ns, out);
    }
  }
}

void DriveNode::inject_fault(std::uint16_t emcy_code, std::int64_t now_ns, can::Bus& out) {
  fault_cause_ = true;
  if (valve_) {
    valve_->set_external_cause(true);
    valve_->fault(emcy_code, now_ns);
    std::uint16_t code;
    while (valve_->take_emcy(&code)) emcy(code, 0, now_ns, out);
    return;
  }
  od_.put(0x603F, 0, emcy_code);
  emcy(emcy_code, 0, now_ns, out);
  if (power_ != PowerState::kFault && power_ != PowerState::kFaultReactionActive) {
    power_ = PowerState::kFaultReactionActive;  // transition 13
    start_stop(static_cast<int>(od_.get(0x605E, 0)), now_ns);
  }
}

void DriveNode::master_lost(std::int64_t now_ns, can::Bus& out) {
  master_lost_ = true;
  ++stats_.master_losses;
  if (valve_) {  // CiA 408: the spool goes to its fail-safe position (FAULT_DISABLED)
    valve_->fault(cia408::emcy_code::kHeartbeat, now_ns);
    std::uint16_t code;
    while (valve_->take_emcy(&code)) emcy(code, 0x10, now_ns, out);
    return;
  }
  od_.put(0x603F, 0, 0x8130);
  emcy(0x8130, 0x10, now_ns, out);
  switch (od_.get(0x6007, 0)) {
    case 1:  // fault signal: the fault reaction 0x605E stops the motor
      if (power_ != PowerState::kFault && power_ != PowerState::kFaultReactionActive) {
        power_ = PowerState::kFaultReactionActive;
        start_stop(static_cast<int>(od_.get(0x605E, 0)), now_ns);
      }
      break;
    case 2:  // disable voltage
      power_ = PowerState::kSwitchOnDisabled;
      break;
    case 3:  // quick stop
      if (power_ == PowerState::kOperationEnabled) {
        power_ = PowerState::kQuickStopActive;
        start_stop(static_cast<int>(od_.get(0x605A, 0)), now_ns);
      }
      break;
    default:
      break;
  }
}

// Sets up how the motor is brought to rest for a quick-stop (0x605A) or fault-reaction (0x605E)
// option code: 0 coast (amplifier off), 1/5 slow-down ramp (0x6084), 2/6 quick-stop ramp
// (0x6085), 3/7 and 4/8 at the current limit.
void DriveNode::start_stop(int option, std::int64_t now_ns) {
  stop_started_ns_ = now_ns;
  quick_stop_stays_ = option >= 5;
  const int base = option >= 5 ? option - 4 : option;
  ramp_velocity_ = measured_.velocity;
  ramp_torque_ = mode_ == Mode::kCyclicPosition || mode_ == Mode::kCyclicVelocity
                     ? cia402::per_mille_to_torque(scaling_, od_.get(0x60B2, 0))
                     : 0.0;
  switch (base) {
    case 0:
      stop_ = Stop::kCoast;
      break;
    case 1:
      stop_ = Stop::kRamp;
      stop_deceleration_ = cia402::units_to_velocity(scaling_, od_.get(0x6084, 0));
      break;
    case 2:
      stop_ = Stop::kRamp;
      stop_deceleration_ = cia402::units_to_velocity(scaling_, od_.get(0x6085, 0));
      break;
    default:
      stop_ = Stop::kCurrentLimit;
      break;
  }
  // The ramp drives the same velocity loop: in CSP and CSV it was running, and its integral
  // holds the load (gravity) — keep it (bumpless; resetting it let a loaded joint sag until the
  // integral built up again). From any other mode it starts afresh.
  if (mode_ != Mode::kCyclicPosition && mode_ != Mode::kCyclicVelocity)
    control::pid_reset(velocity_pid_);
}

bool DriveNode::stopping_done(std::int64_t now_ns) const {
  const double elapsed = static_cast<double>(now_ns - stop_started_ns_) * 1e-9;
  if (elapsed >= options_.max_stop_time_s) return true;
  if (stop_ == Stop::kCoast) return elapsed >= options_.fault_reaction_min_s;
  return elapsed >= options_.fault_reaction_min_s && ramp_velocity_ == 0.0 &&
         std::abs(measured_.velocity) < options_.stop_velocity;
}

void DriveNode::run_state_machine(std::int64_t now_ns, can::Bus& out) {
  const auto cw = static_cast<std::uint16_t>(od_.get(0x6040, 0));
  const bool reset_edge = (cw & 0x80) && !(last_cw_ & 0x80);
  const std::uint16_t previous_cw = last_cw_;
  last_cw_ = cw;
  const PowerState before = power_;
  if (power_ == PowerState::kFaultReactionActive) {
    if (stopping_done(now_ns)) power_ = PowerState::kFault;  // 14
  } else if (power_ == PowerState::kFault) {
    if (reset_edge && !fault_cause_) {
      power_ = PowerState::kSwitchOnDisabled;  // 15
      od_.put(0x603F, 0, 0);
      emcy(0x0000, 0, now_ns, out);  // error reset
      master_lost_ = false;
    }
  } else {
    const DriveTransition t =
        drive_transition(power_, cw, reset_edge, static_cast<int>(od_.get(0x605A, 0)) >= 5);
    power_ = t.next;
    if (t.quick_stop_started) start_stop(static_cast<int>(od_.get(0x605A, 0)), now_ns);
    if (power_ == PowerState::kQuickStopActive && before == PowerState::kQuickStopActive &&
        !quick_stop_stays_ && stopping_done(now_ns))
      power_ = PowerState::kSwitchOnDisabled;  // options 1..4 leave quick stop when stopped
  }
  if (power_ == PowerState::kOperationEnabled && before != PowerState::kOperationEnabled) {
    // Enabling: follow from where the axis is, without a jump or a derivative kick.
    control::pid_reset(position_pid_);
    control::pid_reset(velocity_pid_);
    stop_ = Stop::kNone;
    hold_position_ = measured_.position;
    const auto pos_counts = od_.get(0x6064, 0);
    if (mode_ == Mode::kCyclicPosition && od_.get(0x607A, 0) != pos_counts && !have_target_) {
      target_position_ = previous_target_position_ =
          cia402::counts_to_position(scaling_, pos_counts - encoder_offset_);
      target_rate_ = 0.0;
    }
  }
  update_homing(cw, previous_cw, now_ns);
}

// Controlword bit 4 in homing mode: a rising edge starts the method in 0x6098, a falling edge
// while searching interrupts it. Leaving operation enabled or the mode abandons the search.
void DriveNode::update_homing(std::uint16_t cw, std::uint16_t previous_cw, std::int64_t now_ns) {
  const bool running = homing_ == Homing::kSearch || homing_ == Homing::kStop;
  if (mode_ != Mode::kHoming || power_ != PowerState::kOperationEnabled) {
    if (running) homing_ = Homing::kIdle;
    return;
  }
  const bool start = (cw & cia402::cw::kHomingStart) && !(previous_cw & cia402::cw::kHomingStart);
  if (!(cw & cia402::cw::kHomingStart)) {
    if (homing_ == Homing::kSearch) homing_ = Homing::kStop;  // interrupted: stop, not attained
    return;
  }
  if (!start) return;
  homing_attained_ = homing_error_ = false;
  homing_started_ns_ = now_ns;
  homing_start_position_ = measured_.position;
  homing_ramp_ = measured_.velocity;
  control::pid_reset(velocity_pid_);
  switch (od_.get(obj::kHomingMethod, 0)) {
    case hm::kIndexNegative:
    case hm::kIndexPositive:
      homing_direction_ = od_.get(obj::kHomingMethod, 0) == hm::kIndexPositive ? 1.0 : -1.0;
      index_seen_position_ = measured_.position;
      homing_ = Homing::kSearch;
      break;
    case hm::kCurrentPositionOld:
    case hm::kCurrentPosition:
      homing_reference_at(measured_.position);
      homing_ = Homing::kStop;  // done once standing still
      break;
    default:  // 0: no method chosen
      homing_error_ = true;
      homing_ = Homing::kStop;
      break;
  }
}

// The home position is `angle` (the index pulse's, latched exactly as an encoder's hardware
// does): from now on 0x6064 reads the home offset there (CiA 402: the zero position lies the
// home offset away from home), and readings jumped by a fault are set right.
void DriveNode::homing_reference_at(double angle) {
  EncoderParams exact = options_.encoder;
  exact.noise_counts = 0.0;
  EncoderState unused;
  const std::int64_t raw = encoder_counts(exact, unused, angle);
  scaling_.position_offset_counts = od_.get(obj::kHomeOffset, 0) - raw;
  encoder_offset_ = 0;
  referenced_ = true;
  homing_attained_ = true;
}

// Search: ramp to the zero-search speed 0x6099:2 at 0x609A in the method's direction until the
// index pulse (update_actuals latches it) or the search limits; stop: ramp to zero. Returns the
// velocity reference (rad/s) while moving.
double DriveNode::homing_velocity(double h) {
  const double accel = cia402::units_to_velocity(scaling_, od_.get(obj::kHomingAcceleration, 0));
  double goal = 0.0;
  if (homing_ == Homing::kSearch) {
    goal = homing_direction_ *
           cia402::units_to_velocity(scaling_, od_.get(obj::kHomingSpeeds, obj::kHomingSpeedZero));
    const double travelled = std::abs(measured_.position - homing_start_position_);
    const double elapsed = static_cast<double>(now_ns_ - homing_started_ns_) * 1e-9;
    if (travelled > options_.homing_max_revolutions * kTwoPi ||
        elapsed > options_.homing_timeout_s) {
      homing_error_ = true;  // no index pulse where there must have been one
      homing_ = Homing::kStop;
      goal = 0.0;
    }
  }
  const double dv = accel * h;
  homing_ramp_ = std::clamp(goal, homing_ramp_ - dv, homing_ramp_ + dv);
  if (homing_ == Homing::kStop && homing_ramp_ == 0.0 &&
      std::abs(measured_.velocity) < options_.stop_velocity) {
    homing_ = Homing::kDone;
    hold_position_ = measured_.position;
  }
  return homing_ramp_;
}

// CSV/CST: at or beyond a software limit, a command further out is not followed (CiA 402 lets
// the drive stop there; real servos hold zero velocity and keep accepting commands back in).
bool DriveNode::beyond_limit(double command) const {
  if (!referenced_) return false;
  const std::int64_t p = od_.get(0x6064, 0);
  return (command > 0 && p >= od_.get(obj::kSoftwarePositionLimit, 2)) ||
         (command < 0 && p <= od_.get(obj::kSoftwarePositionLimit, 1));
}

double DriveNode::control(double h) {
  const double max_torque =
      std::min(options_.max_torque_nm, cia402::per_mille_to_torque(scaling_, od_.get(0x6072, 0)));
  auto velocity_loop = [&](double v_ref, double ff) {
    control::PidInput in;
    in.command = v_ref;
    in.feedback = measured_.velocity;
    in.feedforward = ff;
    control::PidParameters p = options_.velocity_loop;
    p.maxoutput = max_torque;
    return control::pid_step(p, velocity_pid_, in, h).output;
  };
  following_error_ = false;
  switch (power_) {
    case PowerState::kOperationEnabled:
      break;
    case PowerState::kQuickStopActive:
    case PowerState::kFaultReactionActive:
      if (stop_ == Stop::kCoast) return 0.0;
      if (stop_ == Stop::kCurrentLimit) {
        ramp_velocity_ = 0.0;
        return std::clamp(velocity_loop(0.0, 0.0) * 1e3, -max_torque, max_torque);
      }
      // Ramp the velocity reference to zero at the stop deceleration.
      if (ramp_velocity_ > 0)
        ramp_velocity_ = std::max(0.0, ramp_velocity_ - stop_deceleration_ * h);
      else
        ramp_velocity_ = std::min(0.0, ramp_velocity_ + stop_deceleration_ * h);
      return velocity_loop(ramp_velocity_, ramp_torque_);
    default:
      return 0.0;
  }
  const double torque_ff = cia402::per_mille_to_torque(scaling_, od_.get(0x60B2, 0));
  auto position_loop = [&](double ref, double v_ff, double t_ff) {
    control::PidInput in;
    in.command = ref;
    in.feedback = measured_.position;
    const double v_ref =
        control::pid_step(options_.position_loop, position_pid_, in, h).output + v_ff;
    return velocity_loop(v_ref, t_ff);
  };
  if (mode_ != Mode::kCyclicPosition) limit_active_ = false;
  switch (mode_) {
    case Mode::kCyclicTorque:
      if (beyond_limit(target_torque_)) {
        limit_active_ = true;
        return velocity_loop(0.0, 0.0);
      }
      return std::clamp(target_torque_, -max_torque, max_torque);
    case Mode::kCyclicVelocity:
      if (beyond_limit(target_velocity_)) {
        limit_active_ = true;
        return velocity_loop(0.0, 0.0);
      }
      return velocity_loop(target_velocity_, torque_ff);
    case Mode::kCyclicPosition: {
      // The reference moves from the previous target to the new one over one SYNC period.
      double ref = target_position_;
      double rate = 0.0;
      if (sync_period_ns_ > 0) {
        const double since = static_cast<double>(now_ns_ - last_sync_ns_) * 1e-9;
        const double period = static_cast<double>(sync_period_ns_) * 1e-9;
        const double a = std::clamp(since / period, 0.0, 1.0);
        ref = previous_target_position_ + a * (target_position_ - previous_target_position_);
        rate = a < 1.0 ? target_rate_ : 0.0;
      }
      const double v_ff = rate + cia402::units_to_velocity(scaling_, od_.get(0x60B1, 0));
      const double window = static_cast<double>(od_.get(0x6065, 0));
      const double err_counts = std::abs(ref - measured_.position) * scaling_.counts_per_rad;
      od_.put(0x60F4, 0,
              static_cast<std::int64_t>(
                  std::lround((ref - measured_.position) * scaling_.counts_per_rad)));
      following_error_ = od_.get(0x6065, 0) != 0xFFFFFFFFll && err_counts > window;
      return position_loop(ref, v_ff, torque_ff);
    }
    case Mode::kHoming:
      if (homing_ == Homing::kSearch || homing_ == Homing::kStop)
        return velocity_loop(homing_velocity(h), 0.0);
      return position_loop(hold_position_, 0.0, 0.0);  // standing where homing left the axis
    default:
      return 0.0;
  }
}

std::uint16_t DriveNode::statusword() const {
  if (valve_) return valve_->status_word();
  std::uint16_t extra = 0;
  if (following_error_) extra |= cia402::sw::kOpMode13;
  if (limit_active_) extra |= cia402::sw::kInternalLimit;
  if (mode_ == Mode::kHoming) {
    // CiA 402 homing: 12 attained, 13 error; 10 once the axis stands (done, failed or halted).
    if (homing_attained_) extra |= cia402::sw::kHomingAttained;
    if (homing_error_) extra |= cia402::sw::kHomingError;
    if (power_ == PowerState::kOperationEnabled && homing_ != Homing::kSearch &&
        homing_ != Homing::kStop)
      extra |= cia402::sw::kTargetReached;
  } else if (power_ == PowerState::kOperationEnabled) {
    if (mode_ == Mode::kCyclicPosition || mode_ == Mode::kCyclicVelocity)
      extra |= cia402::sw::kOpMode12;  // CSP/CSV: target value followed (drive follows the command)
    const double e =
        mode_ == Mode::kCyclicPosition ? std::abs(target_position_ - measured_.position) : 0.0;
    if (e * scaling_.counts_per_rad < 10.0) extra |= cia402::sw::kTargetReached;
  }
  if (od_.get(0x1001, 0) != 0 && power_ != PowerState::kFault &&
      power_ != PowerState::kFaultReactionActive)
    extra |= cia402::sw::kWarning;
  return drive_statusword(power_, extra);
}

void DriveNode::update_actuals() {
  measured_ = plant_.measure();
  if (valve_) {
    HydraulicReadings r;
    plant_.hydraulic(&r);
    valve_->update_actuals(od_, measured_, r);
    return;
  }
  if (options_.position_encoder) {
    if (!encoder_failed_)
      od_.put(0x6004, 0,
              static_cast<std::uint32_t>(
                  cia408::position_to_counts(*options_.position_encoder, measured_.position)));
    return;
  }
  if (!options_.cia402) return;  // a CiA 301-only node's objects keep their values
  // The index pulse is latched wherever the shaft passed it since the last look (a shared arm
  // plant moves between the nodes' steps).
  double mark = 0.0;
  if (homing_ == Homing::kSearch && !index_lost_ &&
      encoder_index_crossed(options_.encoder, index_seen_position_, measured_.position, &mark)) {
    homing_reference_at(mark);
    homing_ = Homing::kStop;
  }
  index_seen_position_ = measured_.position;
  od_.put(0x6041, 0, statusword());
  od_.put(0x6061, 0, static_cast<std::int8_t>(mode_));
  const std::int64_t counts = encoder_counts(options_.encoder, encoder_state_, measured_.position);
  od_.put(0x6064, 0,
          static_cast<std::int32_t>(counts + scaling_.position_offset_counts + encoder_offset_));
  od_.put(0x606C, 0, cia402::velocity_to_units(scaling_, measured_.velocity));
  od_.put(0x6077, 0, cia402::torque_to_per_mille(scaling_, measured_.torque));
  od_.put(0x6078, 0, cia402::torque_to_per_mille(scaling_, measured_.torque));
}

void DriveNode::step(std::int64_t now_ns, double h, can::Bus& out) {
  now_ns_ = now_ns;
  if (off_) {  // no power: the plant goes on with the amplifier off and the brake closed
    if (!options_.position_encoder) plant_.step({0.0, false}, h);  // an encoder drives nothing
    update_actuals();
    return;
  }
  if (!booted_) {
    booted_ = true;
    boot(now_ns, out, false);  // power-on: boot-up message, pre-operational
  }
  if (!silent_) {
    can::CanFrame hb;
    if (producer_.poll(now_ns, nmt_, &hb)) send(out, hb);
    if (consumer_.check(now_ns) > 0) {
      consumer_.take_new_timeouts();
      if (!master_lost_) master_lost(now_ns, out);
    }
  }
  if (valve_) {
    step_valve(now_ns, h, out);
  } else if (options_.position_encoder) {  // watches the plant a valve drives
    if (encoder_failed_ != encoder_reported_) {
      encoder_reported_ = encoder_failed_;
      emcy(encoder_failed_ ? cia408::emcy_code::kTransducer : 0x0000, 0, now_ns, out);
    }
    update_actuals();
  } else if (!options_.cia402) {  // nothing driven: the plant rests with its brake closed
    plant_.step({0.0, false, true}, h);
  } else {
    step_cia402(now_ns, h, out);
  }
  if (nmt_ == NmtState::kOperational && !silent_) {
    for (std::size_t k = 0; k < 4; ++k)
      if (tpdo_valid_[k] && tpdo_[k].transmission_type > 240) send_tpdo(k, now_ns, out);
  }
}

void DriveNode::step_cia402(std::int64_t now_ns, double h, can::Bus& out) {
  const auto requested_mode = static_cast<Mode>(static_cast<std::int8_t>(od_.get(0x6060, 0)));
  if (requested_mode != mode_) {
    mode_ = requested_mode;
    control::pid_reset(position_pid_);
    control::pid_reset(velocity_pid_);
    have_target_ = false;
    hold_position_ = measured_.position;
  }
  run_state_machine(now_ns, out);
  torque_command_ = control(h);
  const bool powered =
      power_ == PowerState::kOperationEnabled ||
      ((power_ == PowerState::kQuickStopActive || power_ == PowerState::kFaultReactionActive) &&
       stop_ != Stop::kCoast);
  // Fail-safe: the brake holds whenever the motor is not powered; the master (0x60FE:2 bit 0
  // given) may also hold it while powered — it never opens a brake the drive would close.
  const bool master_brake = (od_.get(0x60FE, 2) & 1) != 0;
  const bool brake = !powered || (master_brake && (od_.get(0x60FE, 1) & 1) != 0);
  plant_.step({torque_command_, powered, brake}, h);
  update_actuals();
}

void DriveNode::step_valve(std::int64_t now_ns, double h, can::Bus& out) {
  HydraulicReadings r;
  plant_.hydraulic(&r);
  const double spool = valve_->step(od_, measured_, r, now_ns, h);
  std::uint16_t code;
  while (valve_->take_emcy(&code)) emcy(code, 0, now_ns, out);
  plant_.step({spool, true, false}, h);  // the valve drives its spool in every state
  update_actuals();
}

void DriveNode::set_transducer_failed(bool failed) {
  if (valve_) valve_->set_transducer_failed(failed);
  encoder_failed_ = failed;
}

}  // namespace jointd::rig
