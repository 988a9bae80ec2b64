#include "drivers/cia402/drive.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace jointd::cia402 {

using canopen::ProcessData;
namespace slot = canopen::slot;

std::vector<canopen::SdoWrite> drive_boot_writes(const DriveConfig& c) {
  std::vector<canopen::SdoWrite> w;
  auto u16 = [](std::int16_t v) {
    return static_cast<std::uint32_t>(static_cast<std::uint16_t>(v));
  };
  if (c.abort_connection_option) {
    if (*c.abort_connection_option > 3)
      throw std::invalid_argument("abort connection option code 0x6007 must be <= 3");
    w.push_back(canopen::sdo_write_value(0x6007, 0, u16(*c.abort_connection_option), 2,
                                         "abort connection option code (0x6007)"));
  }
  if (c.quick_stop_option) {
    const int v = *c.quick_stop_option;
    if (v < 0 || v > 8)
      throw std::invalid_argument("quick-stop option code 0x605A must be 0..8, got " +
                                  std::to_string(v));
    w.push_back(canopen::sdo_write_value(0x605A, 0, u16(*c.quick_stop_option), 2,
                                         "quick-stop option code (0x605A)"));
  }
  if (c.fault_reaction_option) {
    const int v = *c.fault_reaction_option;
    if (v < 0 || v > 4)
      throw std::invalid_argument("fault reaction option code 0x605E must be 0..4, got " +
                                  std::to_string(v));
    w.push_back(canopen::sdo_write_value(0x605E, 0, u16(*c.fault_reaction_option), 2,
                                         "fault reaction option code (0x605E)"));
  }
  // Rates in velocity units (per second), as the drive counts them.
  auto rate = [&](double v, const char* name, std::uint16_t index, std::uint8_t sub) {
    if (!std::isfinite(v) || v <= 0)
      throw std::invalid_argument(std::string(name) + " must be positive, got " +
                                  std::to_string(v));
    const auto units = velocity_to_units(c.scaling, v);
    if (units <= 0)
      throw std::invalid_argument(std::string(name) +
                                  " is below one velocity unit: " + std::to_string(v));
    return canopen::sdo_write_value(index, sub, static_cast<std::uint32_t>(units), 4, name);
  };
  if (c.quick_stop_deceleration)
    w.push_back(rate(*c.quick_stop_deceleration, "quick-stop deceleration (0x6085)",
                     obj::kQuickStopDeceleration, 0));
  if (c.homing) {
    const HomingConfig& h = *c.homing;
    w.push_back(canopen::sdo_write_value(obj::kHomingMethod, 0, static_cast<std::uint8_t>(h.method),
                                         1, "homing method (0x6098)"));
    w.push_back(rate(h.switch_speed, "homing speed during search for switch (0x6099:1)",
                     obj::kHomingSpeeds, obj::kHomingSpeedSwitch));
    w.push_back(rate(h.zero_speed, "homing speed during search for zero (0x6099:2)",
                     obj::kHomingSpeeds, obj::kHomingSpeedZero));
    w.push_back(rate(h.acceleration, "homing acceleration (0x609A)", obj::kHomingAcceleration, 0));
    w.push_back(canopen::sdo_write_value(
        obj::kHomeOffset, 0, static_cast<std::uint32_t>(h.home_offset), 4, "home offset (0x607C)"));
  }
  if (c.position_limits) {
    const PositionLimits& l = *c.position_limits;
    if (!(l.min <= l.max))
      throw std::invalid_argument("software position limits 0x607D need min <= max, got " +
                                  std::to_string(l.min) + " > " + std::to_string(l.max));
    // Max first: from the default full range, each write then keeps min <= max on the drive.
    w.push_back(
        canopen::sdo_write_value(obj::kSoftwarePositionLimit, 2,
                                 static_cast<std::uint32_t>(position_to_counts(c.scaling, l.max)),
                                 4, "max position limit (0x607D:2)"));
    w.push_back(
        canopen::sdo_write_value(obj::kSoftwarePositionLimit, 1,
                                 static_cast<std::uint32_t>(position_to_counts(c.scaling, l.min)),
                                 4, "min position limit (0x607D:1)"));
  }
  if (c.rated_torque_mnm)
    w.push_back(
        canopen::sdo_write_value(0x6076, 0, *c.rated_torque_mnm, 4, "rated torque (0x6076)"));
  w.push_back(canopen::sdo_write_value(0x6060, 0,
                                       static_cast<std::uint8_t>(static_cast<std::int8_t>(c.mode)),
                                       1, "modes of operation (0x6060)"));
  return w;
}

DriveFeedback Drive::read(const ProcessData& fb) const {
  DriveFeedback f;
  f.statusword = static_cast<std::uint16_t>(fb[slot::kStatusword]);
  f.state = decode_statusword(f.statusword);
  f.mode_display = static_cast<Mode>(static_cast<std::int8_t>(fb[slot::kModeDisplay]));
  f.position = counts_to_position(config_.scaling, fb[slot::kPositionActual]);
  f.velocity = units_to_velocity(config_.scaling, fb[slot::kVelocityActual]);
  f.torque = per_mille_to_torque(config_.scaling, fb[slot::kTorqueActual]);
  f.warning = f.statusword & sw::kWarning;
  f.target_reached = f.statusword & sw::kTargetReached;
  const bool homing = f.mode_display == Mode::kHoming;
  f.following_error = !homing && (f.statusword & sw::kOpMode13);
  f.homing_attained = homing && (f.statusword & sw::kHomingAttained);
  f.homing_error = homing && (f.statusword & sw::kHomingError);
  f.error_code = static_cast<std::uint16_t>(fb[slot::kErrorCode]);
  return f;
}

void Drive::write(const DriveCommand& c, const ProcessData& fb, ProcessData& out) {
  machine_.request(c.request);
  std::uint16_t word = machine_.step(static_cast<std::uint16_t>(fb[slot::kStatusword]));
  const Mode mode = c.mode.value_or(config_.mode);
  if (c.halt) word |= cw::kHalt;
  if (mode == Mode::kHoming && c.start_homing && machine_.enabled()) word |= cw::kHomingStart;
  out[slot::kControlword] = word;
  out[slot::kDigitalOutputs] = c.brake ? 1 : 0;
  out[slot::kModeOfOperation] = static_cast<std::int8_t>(mode);
  const DriveScaling& s = config_.scaling;
  // Hold position while not enabled so enabling never jumps: target = actual.
  const bool following = machine_.enabled();
  out[slot::kTargetPosition] =
      following ? position_to_counts(s, c.position) : fb[slot::kPositionActual];
  out[slot::kTargetVelocity] = following ? velocity_to_units(s, c.velocity) : 0;
  out[slot::kTargetTorque] = following ? torque_to_per_mille(s, c.torque) : 0;
  out[slot::kVelocityOffset] =
      following && mode == Mode::kCyclicPosition ? velocity_to_units(s, c.velocity) : 0;
  out[slot::kTorqueOffset] =
      following && mode != Mode::kCyclicTorque ? torque_to_per_mille(s, c.torque) : 0;
}

}  // namespace jointd::cia402
