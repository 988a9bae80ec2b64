// The CiA 408 half of a simulated valve node (rig/node/drive_node.hpp holds the CiA 301 half:
// NMT, SDO, PDOs, heartbeats, EMCY): the profile's objects (drivers/cia408/objects.hpp), the
// device state machine on the device control word, the control modes (spool open / closed loop:
// the bus set point is the spool command, the plant's spool lag stands for the valve's inner
// loop; axis position: the valve closes a P loop on its transducer) and the valve's monitoring:
// supply pressure (its P-port sensor), spool control deviation (a stuck spool), the transducer,
// each a fault with its EMCY (cia408::emcy_code). Out of HOLD and ACTIVE, and in every fault,
// the spool goes to its fail-safe position. Allocation-free.
#pragma once

#include <array>
#include <cstdint>

#include "drivers/cia408/control_mode.hpp"
#include "drivers/cia408/device_state.hpp"
#include "drivers/cia408/scaling.hpp"
#include "rig/node/axis_plant.hpp"
#include "rig/node/object_dictionary.hpp"

namespace jointd::rig {

struct ValveDeviceOptions {
  // The device's spool scale (the robot file's spool_full_scale) and its transducer's counts.
  cia408::ValveScaling scaling{16384.0, 100000.0, 0};
  bool transducer = true;            // a piston transducer is wired to the valve (0x6601:1)
  double fail_safe_spool = 0.0;      // per unit: the spool out of HOLD/ACTIVE and in a fault
  double axis_position_gain = 10.0;  // mode 9: spool (per unit) per metre (or rad) of error
  double supply_pressure_min = 0.5;  // fraction of the nominal supply: below it, a fault
  double deviation_limit = 0.25;     // per unit |spool set − actual| (status bit 11) ...
  double deviation_time_s = 0.05;    // ... this long: the spool does not follow (fault)
  double fault_reaction_s = 0.002;   // FAULT_REACTION lasts this long (visible on the wire)
};

class ValveDevice {
 public:
  explicit ValveDevice(const ValveDeviceOptions& options) : o_(options) {}

  // The profile's objects into the dictionary (the CiA 301 ones are the node's).
  void install(ObjectDictionary& od) const;
  // SDO write rules: the modes change only out of HOLD and ACTIVE; supported values only.
  // 0 or the abort code.
  std::uint32_t validate(const ObjectEntry& e, std::int64_t value) const;
  // Power-on / reset application: INIT, no fault, spool fail-safe.
  void reset();
  void power_off() { state_ = cia408::DeviceState::kNotReady; }

  // One step: the control word from od, the plant's readings → state; returns the spool command
  // (per unit) for the plant.
  double step(ObjectDictionary& od, const AxisMeasurement& m, const HydraulicReadings& r,
              std::int64_t now_ns, double h);
  // The actual values into their objects (status word, spool, transducer; a failed transducer's
  // input keeps its last reading).
  void update_actuals(ObjectDictionary& od, const AxisMeasurement& m,
                      const HydraulicReadings& r) const;

  // A fault with its EMCY code (sent by the node): FAULT_REACTION, then FAULT_DISABLED.
  void fault(std::uint16_t code, std::int64_t now_ns);
  void set_external_cause(bool present) { external_cause_ = present; }
  void set_transducer_failed(bool failed) { transducer_failed_ = failed; }
  bool transducer_failed() const { return transducer_failed_; }

  cia408::DeviceState state() const { return state_; }
  std::uint16_t status_word() const;
  double spool_command() const { return spool_command_; }
  // The EMCYs to send, oldest first (code 0x0000: error reset); each taken once.
  bool take_emcy(std::uint16_t* code);

 private:
  void queue_emcy(std::uint16_t code);
  bool cause_present() const;

  ValveDeviceOptions o_;
  cia408::DeviceState state_ = cia408::DeviceState::kNotReady;
  std::uint16_t last_cw_ = 0;
  std::int64_t reaction_started_ns_ = 0;
  bool external_cause_ = false, transducer_failed_ = false;
  bool supply_low_ = false, deviation_ = false, deviation_fault_ = false;
  double deviation_s_ = 0.0;
  double spool_command_ = 0.0, hold_position_ = 0.0;
  bool limit_ = false;
  std::array<std::uint16_t, 8> emcy_{};
  std::size_t emcy_head_ = 0, emcy_count_ = 0;
};

}  // namespace jointd::rig
