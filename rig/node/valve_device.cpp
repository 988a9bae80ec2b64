#include "rig/node/valve_device.hpp"

#include <algorithm>
#include <cmath>

#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/cia408/objects.hpp"
#include "rig/node/valve_state_machine.hpp"

namespace jointd::rig {

using cia408::DeviceState;
namespace obj = cia408::obj;
namespace ab = canopen::sdo_abort;

namespace {
bool controlling(DeviceState s) {
  return s == DeviceState::kHold || s == DeviceState::kActive;
}
}  // namespace

void ValveDevice::install(ObjectDictionary& od) const {
  for (const cia408::ProfileObject& o : cia408::kObjects) {
    if (o.sub != 0 && !od.find(o.index, 0)) od.add(o.index, 0, DataType::kU8, Access::kConst, 1);
    od.add(o.index, o.sub, integer_type(o.bits, o.is_signed),
           o.master_writes ? Access::kRw : Access::kRo, 0, o.pdo);
  }
  od.put(obj::kDeviceMode, 0, cia408::kDeviceModeSetPointViaBus);
  od.find(obj::kDeviceMode, 0)->default_value = cia408::kDeviceModeSetPointViaBus;
  const auto closed = static_cast<std::int64_t>(cia408::ControlMode::kSpoolClosedLoop);
  od.put(obj::kControlMode, 0, closed);
  od.find(obj::kControlMode, 0)->default_value = closed;
}

std::uint32_t ValveDevice::validate(const ObjectEntry& e, std::int64_t v) const {
  if (e.index == obj::kDeviceMode || e.index == obj::kControlMode) {
    if (controlling(state_)) return ab::kDeviceState;  // not while the loop runs
    if (e.index == obj::kDeviceMode)
      return v == cia408::kDeviceModeSetPointViaBus ? 0 : ab::kValueRange;
    const auto m = static_cast<cia408::ControlMode>(v);
    return cia408::takes_spool_set_point(m) || m == cia408::ControlMode::kAxisPosition
               ? 0
               : ab::kValueRange;
  }
  return 0;
}

void ValveDevice::reset() {
  state_ = DeviceState::kInit;
  last_cw_ = 0;
  external_cause_ = transducer_failed_ = false;
  supply_low_ = deviation_ = deviation_fault_ = false;
  deviation_s_ = 0.0;
  spool_command_ = o_.fail_safe_spool;
  limit_ = false;
}

bool ValveDevice::cause_present() const {
  return external_cause_ || supply_low_ || deviation_fault_ ||
         (transducer_failed_ && o_.transducer);
}

void ValveDevice::queue_emcy(std::uint16_t code) {
  if (emcy_count_ == emcy_.size()) return;  // a burst beyond 8: the oldest are what matters
  emcy_[(emcy_head_ + emcy_count_) % emcy_.size()] = code;
  ++emcy_count_;
}

bool ValveDevice::take_emcy(std::uint16_t* code) {
  if (emcy_count_ == 0) return false;
  *code = emcy_[emcy_head_];
  emcy_head_ = (emcy_head_ + 1) % emcy_.size();
  --emcy_count_;
  return true;
}

void ValveDevice::fault(std::uint16_t code, std::int64_t now_ns) {
  queue_emcy(code);
  if (cia408::is_fault(state_) || state_ == DeviceState::kNotReady) return;
  state_ = DeviceState::kFaultReaction;
  reaction_started_ns_ = now_ns;
}

double ValveDevice::step(ObjectDictionary& od, const AxisMeasurement& m, const HydraulicReadings& r,
                         std::int64_t now_ns, double h) {
  const auto cw = static_cast<std::uint16_t>(od.get(obj::kDeviceControlWord, 0));
  const bool reset_edge = (cw & cia408::cw::kReset) && !(last_cw_ & cia408::cw::kReset);
  last_cw_ = cw;
  const DeviceState before = state_;
  const bool watching = state_ != DeviceState::kNotReady && state_ != DeviceState::kInit;

  // Monitoring: each a fault on its first detection; the cause stays while it lasts.
  const bool supply_low = r.supply_pressure < o_.supply_pressure_min * r.nominal_supply_pressure;
  if (watching && supply_low && !supply_low_) fault(cia408::emcy_code::kSupplyPressure, now_ns);
  supply_low_ = supply_low;
  if (watching && o_.transducer && transducer_failed_ && !cia408::is_fault(state_))
    fault(cia408::emcy_code::kTransducer, now_ns);
  deviation_ = std::abs(spool_command_ - r.spool) > o_.deviation_limit;
  deviation_s_ = deviation_ ? deviation_s_ + h : 0.0;
  const bool stuck = deviation_s_ >= o_.deviation_time_s;
  if (watching && stuck && !deviation_fault_) fault(cia408::emcy_code::kSpoolDeviation, now_ns);
  deviation_fault_ = stuck;

  if (state_ == DeviceState::kFaultReaction) {
    if (static_cast<double>(now_ns - reaction_started_ns_) * 1e-9 >= o_.fault_reaction_s)
      state_ = DeviceState::kFaultDisabled;
  } else {
    state_ = valve_transition(state_, cw, reset_edge, cause_present());
    if (cia408::is_fault(before) && !cia408::is_fault(state_)) queue_emcy(0x0000);  // reset
  }
  if (state_ == DeviceState::kHold && before != DeviceState::kHold) hold_position_ = m.position;

  // The spool command: the bus set point (ACTIVE), the hold set point (HOLD), else fail-safe.
  const auto mode = static_cast<cia408::ControlMode>(od.get(obj::kControlMode, 0));
  double spool = o_.fail_safe_spool;
  if (controlling(state_)) {
    if (mode == cia408::ControlMode::kAxisPosition) {
      const double demand =
          state_ == DeviceState::kActive
              ? cia408::counts_to_position(o_.scaling, od.get(obj::kAxisDemand, obj::kChannel))
              : hold_position_;
      spool = o_.axis_position_gain * (demand - m.position);
    } else {
      spool = cia408::set_point_to_spool(
          o_.scaling,
          od.get(state_ == DeviceState::kActive ? obj::kSpoolSetPoint : obj::kSpoolHoldSetPoint,
                 obj::kChannel));
    }
  }
  limit_ = std::abs(spool) >= 1.0;
  spool_command_ = std::clamp(spool, -1.0, 1.0);
  return spool_command_;
}

std::uint16_t ValveDevice::status_word() const {
  std::uint16_t w = cia408::sw::for_state(state_);
  if (limit_) w |= cia408::sw::kLimitTouched;
  if (deviation_) w |= cia408::sw::kControlDeviation;
  return w;
}

void ValveDevice::update_actuals(ObjectDictionary& od, const AxisMeasurement& m,
                                 const HydraulicReadings& r) const {
  od.put(obj::kDeviceStatusWord, 0, status_word());
  const std::int16_t actual = cia408::spool_to_set_point(o_.scaling, r.spool);
  od.put(obj::kSpoolActual, obj::kChannel, actual);
  od.put(obj::kSpoolDeviation, obj::kChannel,
         cia408::spool_to_set_point(o_.scaling, spool_command_) - actual);
  if (!o_.transducer || transducer_failed_) return;
  od.put(obj::kAxisPositionActual, obj::kChannel,
         cia408::position_to_counts(o_.scaling, m.position));
  od.put(obj::kAxisVelocityActual, obj::kChannel,
         static_cast<std::int32_t>(std::lround(m.velocity * o_.scaling.counts_per_unit)));
}

}  // namespace jointd::rig
