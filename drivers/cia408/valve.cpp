#include "drivers/cia408/valve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace jointd::cia408 {

using canopen::ProcessData;
namespace slot = canopen::slot;

canopen::PdoEntry default_set_point(ControlMode mode) {
  if (mode == ControlMode::kAxisPosition) return {obj::kAxisDemand, obj::kChannel, 32, true};
  return {obj::kSpoolSetPoint, obj::kChannel, 16, true};
}

std::vector<canopen::SdoWrite> valve_boot_writes(const ValveConfig& c) {
  if (!takes_spool_set_point(c.mode) && c.mode != ControlMode::kAxisPosition)
    throw std::invalid_argument("control mode " + std::to_string(static_cast<int>(c.mode)) + " (" +
                                std::string(to_string(c.mode)) +
                                ") is not one jointd drives (spool_open_loop 1, "
                                "spool_closed_loop 2, axis_position 9)");
  const double fs = c.scaling.spool_full_scale;
  if (!(fs >= 1.0 && fs <= 32767.0))
    throw std::invalid_argument(
        "spool full scale must be 1..32767 (the INT16 value at 100 % "
        "spool), got " +
        std::to_string(fs));
  if (!(std::abs(c.hold_spool) <= 1.0))
    throw std::invalid_argument("hold spool must be within -1..1 of full stroke, got " +
                                std::to_string(c.hold_spool));
  if (!(c.scaling.counts_per_unit > 0.0) || !std::isfinite(c.scaling.counts_per_unit))
    throw std::invalid_argument("transducer counts per unit must be positive, got " +
                                std::to_string(c.scaling.counts_per_unit));
  if (c.mode == ControlMode::kAxisPosition && c.transducer.source != TransducerSource::kValve)
    throw std::invalid_argument(
        "axis_position mode needs the transducer on the valve (the valve closes the loop on it)");
  std::vector<canopen::SdoWrite> w;
  w.push_back(canopen::sdo_write_value(obj::kDeviceMode, 0,
                                       static_cast<std::uint8_t>(kDeviceModeSetPointViaBus), 1,
                                       "device mode (0x6042)"));
  w.push_back(canopen::sdo_write_value(obj::kControlMode, 0,
                                       static_cast<std::uint8_t>(static_cast<std::int8_t>(c.mode)),
                                       1, "control mode (0x6043)"));
  w.push_back(canopen::sdo_write_value(
      obj::kSpoolHoldSetPoint, obj::kChannel,
      static_cast<std::uint16_t>(spool_to_set_point(c.scaling, c.hold_spool)), 2,
      "spool hold set point (0x6314:1)"));
  return w;
}

double overlap_compensated(double spool, double overlap) {
  if (spool == 0.0 || overlap <= 0.0) return spool;
  const double c = std::clamp(spool, -1.0, 1.0);
  return (c > 0 ? overlap : -overlap) + c * (1.0 - overlap);
}

bool Valve::bind(const canopen::ObjectSlots& valve, const canopen::ObjectSlots* transducer,
                 std::string* error) {
  const auto name = [](const canopen::PdoEntry& e) {
    char b[32];
    std::snprintf(b, sizeof b, "0x%04X:%u", e.index, e.sub);
    return std::string(b);
  };
  set_point_slot_ = valve.find(config_.set_point.index, config_.set_point.sub);
  spool_slot_ = valve.find(config_.spool_actual.index, config_.spool_actual.sub);
  const bool own = config_.transducer.source == TransducerSource::kValve;
  const canopen::ObjectSlots* ts = own ? &valve : transducer;
  position_slot_ = ts ? ts->find(config_.transducer.entry.index, config_.transducer.entry.sub) : -1;
  bound_ = set_point_slot_ >= 0 && position_slot_ >= 0;
  if (!bound_ && error) {
    *error = set_point_slot_ < 0
                 ? "set point " + name(config_.set_point) + " is not mapped in an RPDO"
                 : "transducer position " + name(config_.transducer.entry) + " is not mapped in " +
                       (own ? "a TPDO of the valve" : "a TPDO of the encoder node");
  }
  return bound_;
}

ValveFeedback Valve::read(const ProcessData& fb, const ProcessData* transducer) const {
  ValveFeedback f;
  f.status_word = static_cast<std::uint16_t>(fb[slot::kStatusword]);
  f.state = decode_status_word(f.status_word);
  f.ramp_running = f.status_word & sw::kRampRunning;
  f.limit_touched = f.status_word & sw::kLimitTouched;
  f.control_deviation = f.status_word & sw::kControlDeviation;
  if (spool_slot_ >= 0) {
    f.has_spool = true;
    f.spool = set_point_to_spool(config_.scaling, fb[static_cast<std::size_t>(spool_slot_)]);
  }
  const ProcessData* p = config_.transducer.source == TransducerSource::kValve ? &fb : transducer;
  if (position_slot_ >= 0 && p) {
    f.has_position = true;
    f.position =
        counts_to_position(config_.scaling, (*p)[static_cast<std::size_t>(position_slot_)]);
  }
  return f;
}

void Valve::write(const ValveCommand& c, const ProcessData& fb, ProcessData& out) {
  machine_.request(c.request);
  out[slot::kControlword] = machine_.step(static_cast<std::uint16_t>(fb[slot::kStatusword]));
  if (set_point_slot_ < 0) return;  // not bound: nothing but the control word
  const auto sp = static_cast<std::size_t>(set_point_slot_);
  const bool following = machine_.active();
  if (config_.mode == ControlMode::kAxisPosition) {
    // The valve's own transducer (mode 9 requires it): hold where the axis is until ACTIVE.
    out[sp] = following ? position_to_counts(config_.scaling, c.position)
                        : fb[static_cast<std::size_t>(position_slot_)];
  } else {
    out[sp] = following ? spool_to_set_point(config_.scaling,
                                             overlap_compensated(c.spool, config_.overlap))
                        : 0;
  }
}

}  // namespace jointd::cia408
