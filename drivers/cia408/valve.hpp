// One CiA 408 valve axis over the master's process images, beside cia402::Drive: reads the device
// status word, the spool actual value and the transducer's position (SI out: per-unit spool, m or
// rad), writes the device control word and, by control mode, the spool set point (modes 1, 2:
// the caller closes the position loop) or the axis position demand (mode 9: the valve closes it).
// Per cycle, allocation-free and exception-free; configuration (device mode, control mode, hold
// set point) becomes SDO writes for the boot sequence, and bind() resolves the process-image
// slots of the configured PDO entries once (Master::slots).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "drivers/canopen/pdo.hpp"
#include "drivers/canopen/process_data.hpp"
#include "drivers/canopen/sdo_write.hpp"
#include "drivers/cia408/control_mode.hpp"
#include "drivers/cia408/device_state.hpp"
#include "drivers/cia408/objects.hpp"
#include "drivers/cia408/scaling.hpp"

namespace jointd::cia408 {

// Where the piston position comes from: the valve's own transducer input (mapped in the valve's
// TPDO, 0x6601:1 by default) or a separate encoder node (CiA 406, its position value 0x6004).
enum class TransducerSource : std::uint8_t { kValve, kNode };

struct TransducerConfig {
  TransducerSource source = TransducerSource::kValve;
  std::uint8_t node = 0;  // kNode: the encoder's node id (on the valve's bus)
  canopen::PdoEntry entry{obj::kAxisPositionActual, obj::kChannel, 32, true};
};

inline constexpr canopen::PdoEntry kEncoderPositionValue{0x6004, 0, 32, false};  // CiA 406
inline constexpr std::uint16_t kEncoderProfile = 406;

struct ValveConfig {
  ControlMode mode = ControlMode::kSpoolClosedLoop;
  ValveScaling scaling;
  double hold_spool = 0.0;  // per unit, 0x6314:1: the spool in HOLD
  // The spool's overlap (per unit of stroke, 0..0.5): the lands cover the ports that far around
  // centre, so no oil flows there. A command is sent past it (overlap_compensated) so that flow
  // starts with the first bit of command; 0: a zero-lapped (servo) valve, nothing added.
  double overlap = 0.0;
  // The RPDO entry that carries the set point (modes 1, 2: spool; 9: axis demand) and the TPDO
  // entry that carries the spool actual value (optional: not every valve maps it).
  canopen::PdoEntry set_point{obj::kSpoolSetPoint, obj::kChannel, 16, true};
  canopen::PdoEntry spool_actual{obj::kSpoolActual, obj::kChannel, 16, true};
  TransducerConfig transducer;
};

// The spool sent for a commanded c ∈ [−1, 1]: 0 for 0, else sign(c)·overlap + c·(1 − overlap) —
// continuous in c away from 0, full stroke at ±1, the deadband jumped at the first step.
double overlap_compensated(double spool, double overlap);

// The default set point entry for a mode (spool set point, or the axis demand for mode 9).
canopen::PdoEntry default_set_point(ControlMode mode);

// The SDO writes that put this configuration on the valve: device mode 0x6042 = 1 (set points
// via the bus), control mode 0x6043, hold set point 0x6314:1. Checked: a supported mode, a spool
// scale in 1..32767, a hold spool within ±1, transducer counts positive, axis position mode with
// the transducer on the valve. Throws std::invalid_argument naming the bad value.
std::vector<canopen::SdoWrite> valve_boot_writes(const ValveConfig& config);

struct ValveFeedback {
  DeviceState state = DeviceState::kNotReady;
  std::uint16_t status_word = 0;
  double spool = 0.0;  // per unit of full stroke (when mapped)
  bool has_spool = false;
  double position = 0.0;  // m (or rad), from the transducer
  bool has_position = false;
  bool ramp_running = false, limit_touched = false, control_deviation = false;  // bits 9..11
};

struct ValveCommand {
  ValveRequest request = ValveRequest::kDisabled;
  double spool = 0.0;     // per unit (modes 1, 2), saturated at ±1
  double position = 0.0;  // m or rad (mode 9)
};

class Valve {
 public:
  Valve() = default;
  explicit Valve(const ValveConfig& config) : config_(config) {}

  // Resolves the configured entries to slots: the valve's own, and the encoder node's for a
  // separate transducer (nullptr otherwise). False with *error naming the entry not mapped.
  bool bind(const canopen::ObjectSlots& valve, const canopen::ObjectSlots* transducer,
            std::string* error);

  // `transducer`: the encoder node's feedback image (kNode), else ignored (nullptr is fine).
  ValveFeedback read(const canopen::ProcessData& feedback,
                     const canopen::ProcessData* transducer = nullptr) const;
  // Runs the device state machine on the latest status word and fills the command image.
  // Outside ACTIVE the set point is 0 (spool) or the actual position (axis demand), so going
  // ACTIVE never jumps.
  void write(const ValveCommand& command, const canopen::ProcessData& feedback,
             canopen::ProcessData& out);

  void request_fault_reset() { machine_.request_fault_reset(); }
  const DeviceStateMachine& machine() const { return machine_; }
  const ValveConfig& config() const { return config_; }

 private:
  ValveConfig config_;
  DeviceStateMachine machine_;
  int set_point_slot_ = -1, spool_slot_ = -1, position_slot_ = -1;
  bool bound_ = false;
};

}  // namespace jointd::cia408
