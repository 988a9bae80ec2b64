// The controller: one arm on its CANopen buses. Start-up (not real-time) boots every bus — NMT,
// SDO configuration, operational — then cycle() runs the control cycle of architecture.md once
// per period:
//   CAN rx → drive feedback → joints (transmission) → commands from clients → lifecycle
//   → safety supervisor → setpoint (planner) → motors (transmission⁻¹, feed-forward, PID)
//   → CiA 402 drive commands → CAN tx + SYNC → status snapshot, events, acks.
// cycle() allocates nothing, takes no lock, throws nothing; time is injected (now_ns), so tests
// and the in-process rig run it in virtual time, lock-step and deterministic.
// The non-real-time side talks to it only through ControllerPort (one thread: the DDS bridge).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/planner/path_stop.hpp"
#include "control/planner/planner.hpp"
#include "control/safety/reaction.hpp"
#include "control/safety/supervisor.hpp"
#include "control/servo/servo_cycle.hpp"
#include "controller_config/controller_config.hpp"
#include "controller_config/tunables.hpp"
#include "daemon/cartesian_motion.hpp"
#include "daemon/node_recovery.hpp"
#include "drivers/can/bus.hpp"
#include "drivers/canopen/boot_sequence.hpp"
#include "drivers/canopen/master.hpp"
#include "drivers/cia402/drive.hpp"
#include "drivers/cia408/valve.hpp"
#include "drivers/util/pacer.hpp"
#include "drivers/util/spsc_ring.hpp"
#include "drivers/util/triple_buffer.hpp"
#include "protocol/controller_port.hpp"

namespace jointd::daemon {

// What the loop runner measured about this cycle's timing (its pacer's).
using util::CycleTiming;

class Controller final : public protocol::ControllerPort {
 public:
  // The buses in the order of config.canopen.buses; not owned, must outlive the controller.
  Controller(ControllerConfig config, std::vector<can::Bus*> buses);
  ~Controller() override;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  // --- start-up, not real-time ---
  void start_boot(std::int64_t now_ns);
  // Drives the boot; true once it has finished (then boot_ok() says how). On success the
  // controller is kInactive and cycle() may run.
  bool boot_step(std::int64_t now_ns);
  bool boot_ok() const { return boot_ok_; }
  const std::string& boot_report() const { return boot_report_; }
  // Motor m is on its own quick-stop ramp for the latched fault (it could not follow the
  // path: silent, in fault, out of operation enabled).
  bool drive_on_own_stop(int m) const { return own_stop_[static_cast<std::size_t>(m)]; }

  // --- the real-time cycle ---
  void cycle(std::int64_t now_ns, const CycleTiming& timing = {});
  // From the loop's thread: leave in a controlled way — a motion in progress stops on its path,
  // then the drives are disabled and the controller enters kShutdown (keep cycling until
  // state() is kShutdown, then a few periods more so the drives see it).
  void shutdown() { shutdown_requested_ = true; }

  protocol::ControllerState state() const { return state_; }
  const protocol::Status& status() const { return status_; }  // the loop thread's copy
  const ControllerConfig& config() const { return config_; }
  double period() const { return config_.period; }

  // --- ControllerPort (the non-real-time side) ---
  const protocol::ControllerInfo& info() const override { return info_; }
  bool latest_status(protocol::Status& out) override { return snapshots_.take(out); }
  bool pop_event(protocol::Event& out) override { return events_.pop(out); }
  std::optional<protocol::CommandAck> submit(const protocol::Command& command) override;
  bool pop_ack(protocol::CommandAck& out) override {
    if (!acks_.pop(out)) return false;
    if (out.id == param_change_id_) param_change_id_ = 0;  // the loop is done with param_change_
    if (out.id == planned_id_) took_plan(out);             // ... and with planned_
    return true;
  }
  // A checked live-parameter change (daemon/params/live_parameters.hpp) as command `id`, taken
  // between two cycles; at most one in flight (the caller waits for its ack), else busy.
  std::optional<protocol::CommandAck> submit_change(std::uint64_t id, const ParamChange& change);

 private:
  void read_drives();
  void handle(const protocol::Command& c, std::int64_t now_ns);
  void step_lifecycle(std::int64_t now_ns);
  void supervise(const CycleTiming& timing, std::int64_t now_ns);
  void plan_setpoint(std::int64_t now_ns);
  void write_drives(std::int64_t now_ns);
  void publish(std::int64_t now_ns, const CycleTiming& timing);

  void enter(protocol::ControllerState s, std::int64_t now_ns);
  void fault(control::safety::Verdict v, std::int64_t now_ns);
  // Every drive stays on its last target when no new one comes (all CSP): after a loop gap
  // the arm already stands where the last setpoint put it.
  bool drives_hold_their_last_target() const;
  // The event that tells clients of verdict v and the stop it gets.
  protocol::Event fault_event(const control::safety::Verdict& v, std::uint8_t category, bool path,
                              std::int64_t now_ns) const;
  void emit(const protocol::Event& e);
  // The jog's deadman: renewed by each jog command, a stop when it passes.
  void renew_jog(std::int64_t now_ns);
  // The Cartesian motion's joints as the setpoint and the joint planner's current state.
  void take_setpoint(const control::cartesian::FollowOutput& o);
  // A Cartesian jog handing over to the joint planner: each joint brakes from o.
  void brake_joints_from(const control::cartesian::FollowOutput& o, double scale,
                         std::int64_t now_ns);
  void ack(const protocol::Command& c, protocol::AckCode code, int joint = -1, double value = 0,
           std::uint8_t detail = 0, const char* text = nullptr);
  bool tracking() const;
  void hold_here();       // setpoint := measured joint state, at rest
  void restore_limits();  // a joint back inside its range gets its own limits again
  // The planner limits of `in`: the file's velocity, acceleration and jerk, times speed_scale.
  void set_limits(control::planner::InputParameter& in, double speed_scale) const;
  void set_params(const protocol::Command& c, std::int64_t now_ns);  // kSetParams
  void set_path_stop_limits();  // from the joints' acceleration and jerk limits (no allocation)
  // A stop that keeps to the planned path (path_stop.hpp); then_disable: inactive once at rest.
  void start_path_stop(bool then_disable);
  // Each joint braked on its own (velocity interface): a jog reaching a limit.
  void start_velocity_stop();
  // The step test (CommandKind::kStep): checks and starts it; each cycle of it.
  void start_step(const protocol::Command& c, std::int64_t now_ns);
  void step_setpoint(std::int64_t now_ns);
  void step_path_stop(std::int64_t now_ns);
  void stopped_on_path(std::int64_t now_ns);
  // The drive of motor m still follows commands (heard from, not in fault, enabled).
  bool commandable(std::size_t m) const;
  // Answers the pending reset_fault: accepted (nullopt), or refused with what still holds.
  void finish_reset(const std::optional<control::safety::Verdict>& still);
  // Homing (CiA 402 homing mode), one drive after another in config_.homing_order.
  void start_homing(std::int64_t now_ns);
  void home_next(std::int64_t now_ns);  // the next unhomed drive in order, or finished
  void motion_finished(std::int64_t now_ns, std::uint64_t id);  // its kMotionFinished event
  void motion_ended(std::int64_t now_ns, std::uint64_t id, protocol::EventKind kind);
  void step_homing(std::int64_t now_ns);
  void set_homed(int motor, bool homed);
  int first_unhomed() const;  // −1: every joint referenced
  // A request's whole path (every waypoint segment): the planner's verdict, and the first
  // coupled limit it leaves (−1: none).
  struct PathCheck {
    control::planner::Result result = control::planner::Result::kWorking;
    int coupled = -1;
  };
  PathCheck check_path(const control::planner::InputParameter& in);
  // Index of the first coupled limit the planned trajectory leaves (−1: none).
  int first_coupled_violation(const control::planner::Trajectory& t) const;
  // Cartesian moves (controller_cartesian.cpp): plan the command's path or refuse it; follow it
  // one cycle (braking on the path while path_stopping_).
  void handle_cartesian(const protocol::Command& c, std::int64_t now_ns);
  void step_cartesian(std::int64_t now_ns);

  ControllerConfig config_;
  protocol::ControllerInfo info_;
  std::vector<can::Bus*> buses_;
  std::vector<std::unique_ptr<canopen::BootSequence>> boots_;
  std::vector<std::unique_ptr<canopen::Master>> masters_;
  std::vector<cia402::Drive> drives_;  // one per motor (unused for a valve's motor)
  std::vector<cia408::Valve> valves_;  // one per motor (used for a valve's motor: valve_axis.hpp)
  bool boot_ok_ = false;
  std::string boot_report_;

  control::servo::ServoModel servo_model_;
  std::unique_ptr<control::servo::ServoData> servo_;
  control::servo::MotorFeedback feedback_;
  control::servo::JointSetpoint setpoint_;
  control::servo::MotorCommand motor_command_;
  transmission::Result measure_result_ = transmission::Result::kOk;
  std::array<control::safety::AxisHealth, kMaxJoints> health_{};
  std::array<cia402::DriveFeedback, kMaxJoints> drive_feedback_{};
  bool feedback_seen_ = false;                          // every drive has sent a TPDO
  std::array<std::uint64_t, kMaxJoints> tpdo_count_{};  // TPDOs seen per motor's node
  std::array<std::uint32_t, kMaxJoints> cycles_since_sample_{};

  control::planner::Planner planner_;
  control::planner::InputParameter input_;
  control::planner::OutputParameter output_;
  control::planner::Planner probe_;  // checks a new request before it replaces the current one
  control::planner::Trajectory probe_trajectory_;
  control::safety::SupervisorModel supervisor_;  // the config's, with limits widened to a
                                                 // pose parked outside them (until back inside)
  std::uint64_t motion_command_ = 0;
  bool disable_after_stop_ = false;
  control::planner::PathStopLimits path_stop_limits_;  // the joints' own acceleration and jerk limits
  control::planner::PathStopState path_stop_;
  bool path_stopping_ = false;    // motion_ kStopping on the path (else the velocity stop)
  bool shutdown_requested_ = false;
  std::int64_t jog_deadline_ns_ = 0;  // a jog not renewed by then stops (deadman)
  std::array<bool, kMaxJoints> homed_{};  // the drive's position is referenced
  std::size_t homing_step_ = 0;           // index into config_.homing_order
  bool homing_started_ = false;           // the homing drive was given its start bit
  std::int64_t homing_deadline_ns_ = 0;
  bool brakes_engaged_ = true;  // what the drives are told (0x60FE:1 bit 0) / assumed to do
  std::int64_t brakes_released_ns_ = 0, brakes_engaged_ns_ = 0;
  double jog_speed_scale_ = 1.0;
  int step_joint_ = 0;              // the joint a step moves
  double step_velocity_ = 0.0;      // a velocity step's setpoint velocity (0: a position step)
  std::int64_t step_end_ns_ = 0;    // the step's window ends
  control::planner::JointArray jog_stop_point_{};  // where each joint would stop if braking now
  std::unique_ptr<CartesianMotion> cartesian_;  // the Cartesian move in progress, if active()

  protocol::ControllerState state_ = protocol::ControllerState::kUnconfigured;
  protocol::MotionState motion_ = protocol::MotionState::kIdle;
  control::safety::Verdict fault_;
  // What the latched fault does to the drives: the stop it runs, then power off or hold.
  enum class FaultStop : std::uint8_t { kPath, kDrives, kHold, kPowerOff };
  control::safety::Reaction reaction_;
  FaultStop fault_stop_ = FaultStop::kPowerOff;
  int drives_at_rest_cycles_ = 0;  // kDrives, category 1: at rest this long → power off
  protocol::Command pending_reset_;  // answered once the reset took or the window closed
  std::array<bool, kMaxJoints> reset_sent_{};
  std::array<bool, kMaxJoints> own_stop_{};  // this fault: the drive stops on its own ramp
  NodeRecovery recovery_;  // re-boots of nodes during a reset (node_recovery.hpp)
  std::int64_t state_since_ns_ = 0;
  std::int64_t enable_deadline_ns_ = 0;
  std::int64_t reset_deadline_ns_ = -1;  // a fault reset is being tried until then
  int consecutive_overruns_ = 0;
  std::int64_t last_cycle_ns_ = -1;
  // Joint positions of the last kVelocityWindow cycles: the supervisor's speed is their slope
  // over the window, so a position sampled early or late by the drive is no overspeed.
  static constexpr int kVelocityWindow = 8;
  std::array<VectorJ, kVelocityWindow> q_history_;
  int q_history_count_ = 0;
  VectorJ qd_supervised_;
  VectorJ q_step_;  // this sample's step, when every drive sent one this cycle
  bool q_step_valid_ = false;
  std::uint64_t last_command_id_ = 0;
  std::uint64_t events_lost_ = 0;
  std::int64_t last_late_event_ns_ = -2'000'000'000;

  protocol::Status status_;
  protocol::LoopStats loop_;
  util::TripleBuffer<protocol::Status> snapshots_;
  util::SpscRing<protocol::Command, 32> commands_;
  // Written by submit_change before its kSetParams command is queued, read by the loop when it
  // takes that command; untouched by submit_change until that command's ack (one in flight).
  ParamChange param_change_;
  std::uint64_t param_change_id_ = 0;  // the port's thread: the change in flight (0: none)

  // Cartesian moves planned off the loop (docs/cartesian.md, "In the cycle"): submit() plans a
  // move_linear / move_circular on the port's thread from the loop's last PlanningView, writes
  // planned_ and queues the command marked `planned`; the loop takes the plan only if what it
  // was planned from still holds (the same rest pose, or the same running move's end), copying
  // it, else plans itself. One in flight, like param_change_.
  struct PlanningView {  // the loop's, each cycle: what a plan starts from
    protocol::ControllerState state = protocol::ControllerState::kUnconfigured;
    protocol::MotionState motion = protocol::MotionState::kIdle;
    VectorJ q;                       // the setpoint
    double speed_override = 1.0;
    std::uint64_t cartesian_id = 0;  // the running Cartesian move (0: none)
    bool can_queue = false;          // a next move may be queued behind it
  };
  struct PlannedMove {
    std::uint64_t id = 0;     // the command's
    std::uint64_t after = 0;  // the running move it follows (0: from rest)
    double scale = 0.0;       // speed_scale × override planned with
    double blend_radius = 0.0;  // its command's (for a move queued behind it)
    VectorJ q_start;
    control::cartesian::Refusal refusal;
    control::cartesian::PlannedPath path;
    Blend blend;
    bool adopted = false;     // the loop's: it took the plan (read by the port after the ack)
  };
  bool plan_on_port(const protocol::Command& c);
  void took_plan(const protocol::CommandAck& ack);
  void publish_planning_view();
  // The loop's: the plan of c (c.planned) if what it was planned from still holds.
  const PlannedMove* usable_plan(const protocol::Command& c, double scale, bool next) const;
  util::TripleBuffer<PlanningView> planning_view_;
  PlannedMove planned_;                // written by the port before its command's push
  std::uint64_t planned_id_ = 0;       // the port's: the plan in flight (0: none)
  std::unique_ptr<CartesianPlanner> port_planner_;  // the port's thread's
  PlanningView port_view_;             // the port's last view
  PlannedMove port_last_;              // the port's: its last plan the loop took
  bool port_last_valid_ = false;
  util::SpscRing<protocol::CommandAck, 64> acks_;
  util::SpscRing<protocol::Event, 256> events_;
};

}  // namespace jointd::daemon
