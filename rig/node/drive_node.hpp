// One simulated CiA 301/402 servo amplifier on the wire: object dictionary, SDO server, NMT slave
// with boot-up message, heartbeat producer (0x1017) and consumer of the master (0x1016: when the
// master goes silent the drive reacts by 0x6007 — by default a fault, stopped by its 0x605E
// reaction — and sends EMCY 0x8130), PDOs from the mapping objects (synchronous RPDOs latched at
// SYNC, synchronous TPDOs after SYNC, event-driven ones on change), the power state machine with
// quick stop and fault reaction, the cyclic modes CST, CSV, CSP closed by the drive's own
// inner loops (PID, control/pid) around an AxisPlant, software position limits (0x607D) and
// homing (mode 6: methods 33/34 on the encoder's index pulse, 35/37 on the current position).
//
// With `valve` set the node is a CiA 408 valve instead (rig/node/valve_device.hpp: the device
// state machine, spool and axis position modes, fail-safe spool on a fault and when the master's
// heartbeat is lost); with `position_encoder` a CiA 406 linear encoder (position value 0x6004
// from the plant it watches, which it never drives).
//
// Time is injected: on_frame(now) and step(now, h). Frames go out on the Bus given to each call.
// Everything after construction runs without allocation, except rebuilding the PDO layouts after
// a mapping is changed by SDO (configuration phase).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "control/pid/pid.hpp"
#include "drivers/can/bus.hpp"
#include "drivers/canopen/heartbeat.hpp"
#include "drivers/canopen/nmt.hpp"
#include "drivers/canopen/pdo.hpp"
#include "drivers/canopen/process_data.hpp"
#include "drivers/cia402/modes.hpp"
#include "drivers/cia402/power_state.hpp"
#include "drivers/cia402/scaling.hpp"
#include "rig/node/axis_plant.hpp"
#include "rig/node/object_dictionary.hpp"
#include "rig/node/sdo_server.hpp"
#include "rig/node/valve_device.hpp"
#include "rig/plants/encoder.hpp"

namespace jointd::rig {

struct DriveNodeOptions {
  std::uint8_t node = 1;
  std::uint32_t device_type = 0x00020192;  // CiA 402, servo drive
  std::string device_name = "jointsim servo";
  std::uint32_t vendor = 0x000004D2, product = 0x00006A73, revision = 0x00010000, serial = 1;
  std::uint16_t heartbeat_ms = 0;  // 0x1017 default
  // Units at the edge: encoder counts per motor revolution (0x6064), velocity units per rad/s
  // (0x606C / 0x60FF), rated torque (0x6076 in mN·m; 0x6071/0x6077 in per mille of it).
  std::int64_t counts_per_rev = 4096;
  double velocity_units_per_rad_s = 4096.0 / 6.283185307179586;
  double rated_torque_nm = 1.0;
  double max_torque_nm = 3.0;  // the amplifier's limit (also the current-limit stop)
  // Inner loops (SI): CSP position P(+I) → velocity, velocity PI → torque.
  control::PidParameters position_loop{.pgain = 50.0};
  control::PidParameters velocity_loop{.pgain = 0.05, .igain = 1.0};
  double stop_velocity = 0.02;   // rad/s: below this a stopping ramp counts as done
  double max_stop_time_s = 5.0;  // a stop that takes longer ends anyway
  double fault_reaction_min_s =
      0.002;                // the reaction lasts at least this long (visible on the wire)
  EncoderParams encoder{};  // counts_per_rev is taken from above
  // Homing gives up with homing error (statusword bit 13) after searching this far or long.
  double homing_max_revolutions = 2.0;
  double homing_timeout_s = 30.0;
  // A node described by an EDS (rig/sim/eds_node.hpp fills these from the file): its objects
  // are the dictionary. On a CiA 402 drive they go over the rig's own (the same index:sub
  // replaced, the others added, so a short EDS still makes a working drive); otherwise they are
  // the whole dictionary and the node is CiA 301 only: NMT, SDO, heartbeats, EMCY and PDOs over
  // its objects' values, no device state machine and nothing driven (a CiA 408 valve's DSM is
  // not simulated yet).
  std::vector<ObjectEntry> dictionary;
  bool cia402 = true;
  // A CiA 408 valve (cia402 false, device_type 0x…0198) or a CiA 406 encoder (0x…0196) whose
  // 0x6004 reads the plant's position in these counts (spool_full_scale unused).
  std::optional<ValveDeviceOptions> valve;
  std::optional<cia408::ValveScaling> position_encoder;
};

struct DriveNodeStats {
  std::uint64_t rpdos = 0, tpdos = 0, syncs = 0, sdo_requests = 0, emcys = 0;
  std::uint64_t master_losses = 0;
};

class DriveNode {
 public:
  DriveNode(DriveNodeOptions options, AxisPlant& plant);
  DriveNode(const DriveNode&) = delete;
  DriveNode& operator=(const DriveNode&) = delete;

  void on_frame(const can::CanFrame& f, std::int64_t now_ns, can::Bus& out);
  // Timers, controlword, inner loops, plant over h seconds, actual values, event TPDOs.
  void step(std::int64_t now_ns, double h, can::Bus& out);

  // Fault injection.
  void inject_fault(std::uint16_t emcy_code, std::int64_t now_ns, can::Bus& out);
  void clear_fault_cause() {
    fault_cause_ = false;
    if (valve_) valve_->set_external_cause(false);
  }
  void set_silent(bool silent) { silent_ = silent; }
  bool silent() const { return silent_; }
  // Power cycle. Off: nothing sent or heard, amplifier off (the holding brake closes). On: boots
  // as at power-on — every object back to its default (the PDO mapping, heartbeat times, mode
  // and ramps a master wrote are gone), boot-up message, pre-operational, switch on disabled,
  // no fault. The encoder keeps its reading (an absolute encoder; the shaft did not move).
  void power_off();
  void power_on(std::int64_t now_ns, can::Bus& out);
  bool powered_off() const { return off_; }
  void add_encoder_offset(std::int64_t counts) { encoder_offset_ += counts; }
  // Transducer failure (a valve's piston transducer input, or this encoder node's sensor): the
  // reading freezes and the node reports it (EMCY 0x7300; a valve faults).
  void set_transducer_failed(bool failed);
  // The valve's profile half (nullptr unless options.valve).
  const ValveDevice* valve() const { return valve_ ? &*valve_ : nullptr; }
  // Encoder fault: the index pulse stops (homing on it then fails).
  void set_index_pulse_lost(bool lost) { index_lost_ = lost; }
  // Whether 0x6064 is referenced to the shaft (absolute encoder, or homed).
  bool referenced() const { return referenced_; }
  // Re-reads the plant into the actual-value objects (after a shared plant moved).
  void refresh_actuals() { update_actuals(); }
  // An informational EMCY that is not a drive fault (0x8140 recovered from bus-off): it carries
  // the error register as it stands (0 when nothing else is wrong) and changes neither 0x1001
  // nor the error history.
  void report_emcy(std::uint16_t code, std::int64_t now_ns, can::Bus& out);

  std::uint8_t node() const { return options_.node; }
  // What the node was built with (its loops, limits, units).
  const DriveNodeOptions& options() const { return options_; }
  canopen::NmtState nmt() const { return nmt_; }
  cia402::PowerState power() const { return power_; }
  std::uint16_t statusword() const;
  cia402::Mode mode() const { return mode_; }
  const ObjectDictionary& od() const { return od_; }
  ObjectDictionary& od() { return od_; }
  const AxisMeasurement& measured() const { return measured_; }
  double torque_command() const { return torque_command_; }
  bool master_lost() const { return master_lost_; }
  // When the master's heartbeat was last heard (−1: never, or not watched), and how long the
  // node waits for it (0x1016:1, s; 0: not watched).
  std::int64_t master_last_heard_ns() const {
    return master_id_ != 0 ? consumer_.last_seen_ns(master_id_) : -1;
  }
  double master_timeout_s() const {
    return master_id_ != 0 ? static_cast<double>(consumer_setting_ & 0xFFFF) * 1e-3 : 0.0;
  }
  const DriveNodeStats& stats() const { return stats_; }
  const cia402::DriveScaling& scaling() const { return scaling_; }

 private:
  static std::uint32_t validate(void* self, const ObjectEntry& e, std::int64_t v);
  std::uint32_t validate_write(const ObjectEntry& e, std::int64_t v);
  void install_objects();
  void install_communication_objects();
  void install_cia402_objects();
  void step_cia402(std::int64_t now_ns, double h, can::Bus& out);
  void step_valve(std::int64_t now_ns, double h, can::Bus& out);
  void send(can::Bus& out, const can::CanFrame& f);
  void boot(std::int64_t now_ns, can::Bus& out, bool reset_application);
  void emcy(std::uint16_t code, std::uint8_t extra_register_bits, std::int64_t now_ns,
            can::Bus& out);
  void on_nmt(const can::CanFrame& f, std::int64_t now_ns, can::Bus& out);
  void on_sync(std::int64_t now_ns, can::Bus& out);
  void rebuild_pdos();
  void apply_rpdo(std::size_t k, const can::CanFrame& f);
  void send_tpdo(std::size_t k, std::int64_t now_ns, can::Bus& out);
  void apply_communication_settings(std::int64_t now_ns);
  void master_lost(std::int64_t now_ns, can::Bus& out);
  void run_state_machine(std::int64_t now_ns, can::Bus& out);
  void start_stop(int option, std::int64_t now_ns);
  void update_homing(std::uint16_t cw, std::uint16_t previous_cw, std::int64_t now_ns);
  void homing_reference_at(double angle);
  double homing_velocity(double h);
  bool beyond_limit(double command) const;
  double control(double h);
  bool stopping_done(std::int64_t now_ns) const;
  void update_actuals();

  DriveNodeOptions options_;
  AxisPlant& plant_;
  std::optional<ValveDevice> valve_;
  bool encoder_failed_ = false, encoder_reported_ = false;  // a CiA 406 node's sensor
  ObjectDictionary od_;
  SdoServer sdo_;
  cia402::DriveScaling scaling_;
  EncoderState encoder_state_;
  std::int64_t encoder_offset_ = 0;

  canopen::NmtState nmt_ = canopen::NmtState::kBootUp;
  bool booted_ = false;
  bool silent_ = false;
  bool off_ = false;  // power_off() until power_on()
  canopen::HeartbeatProducer producer_;
  std::int64_t producer_ms_ = -1;
  canopen::HeartbeatConsumer consumer_;
  std::uint32_t consumer_setting_ = 0xFFFFFFFFu;
  std::uint8_t master_id_ = 0;
  bool master_lost_ = false;

  // PDOs (layouts from the mapping objects; the process image mirrors mapped objects).
  bool pdos_dirty_ = true;
  canopen::ObjectSlots slots_;
  std::array<canopen::PdoLayout, 4> rpdo_{}, tpdo_{};
  std::array<bool, 4> rpdo_valid_{}, tpdo_valid_{};
  std::array<bool, 4> rpdo_pending_{};
  std::array<can::CanFrame, 4> rpdo_frame_{};
  std::array<std::uint32_t, 4> tpdo_sync_count_{};
  std::array<can::CanFrame, 4> tpdo_last_{};
  std::array<std::int64_t, 4> tpdo_last_ns_{};
  canopen::ProcessData image_;

  // Drive.
  cia402::PowerState power_ = cia402::PowerState::kNotReadyToSwitchOn;
  cia402::Mode mode_ = cia402::Mode::kNone;
  std::uint16_t last_cw_ = 0;
  bool fault_cause_ = false;
  enum class Stop : std::uint8_t { kNone, kCoast, kRamp, kCurrentLimit } stop_ = Stop::kNone;
  double stop_deceleration_ = 0.0;  // rad/s²
  double ramp_velocity_ = 0.0;
  // The torque offset (0x60B2) the ramp keeps: what the axis was holding when the stop began
  // (bumpless: dropping a gravity feed-forward at the stop would let the axis sag).
  double ramp_torque_ = 0.0;
  std::int64_t stop_started_ns_ = 0;
  bool quick_stop_stays_ = false;
  bool following_error_ = false;
  bool limit_active_ = false;  // 0x607D clamped or stopped the command (statusword bit 11)
  // Homing: search (ramp to the zero-search speed until the index), stop (ramp down at 0x609A),
  // then done (holding). Attained/error are the statusword's bits 12/13 in mode 6.
  enum class Homing : std::uint8_t { kIdle, kSearch, kStop, kDone } homing_ = Homing::kIdle;
  bool homing_attained_ = false, homing_error_ = false;
  double homing_direction_ = 1.0, homing_ramp_ = 0.0;
  double homing_start_position_ = 0.0, hold_position_ = 0.0;
  std::int64_t homing_started_ns_ = 0;
  bool referenced_ = true;
  bool index_lost_ = false;
  double index_seen_position_ = 0.0;  // shaft angle up to which index pulses were looked for
  // Latched setpoints (SI) and the interpolation of CSP targets between SYNCs.
  double target_position_ = 0.0, target_velocity_ = 0.0, target_torque_ = 0.0;
  double previous_target_position_ = 0.0, target_rate_ = 0.0;
  std::int64_t last_sync_ns_ = -1, sync_period_ns_ = 0, now_ns_ = 0;
  bool have_target_ = false;
  control::PidState position_pid_, velocity_pid_;
  double torque_command_ = 0.0;
  AxisMeasurement measured_;
  DriveNodeStats stats_;
};

}  // namespace jointd::rig
