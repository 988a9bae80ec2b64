#include "daemon/controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "control/planner/stop_distance.hpp"
#include "controller_config/param_table.hpp"
#include "daemon/command_check.hpp"
#include "daemon/valve_axis.hpp"

namespace jointd::daemon {

using namespace protocol;

namespace planner = control::planner;
namespace safety = control::safety;
using cia402::DriveRequest;
using cia402::PowerState;

namespace {
constexpr std::int64_t kResetWindowNs = 500'000'000;  // a fault reset may take this long
std::int64_t seconds_to_ns(double s) {
  return static_cast<std::int64_t>(std::llround(s * 1e9));
}
}  // namespace

Controller::Controller(ControllerConfig config, std::vector<can::Bus*> buses)
    : config_(std::move(config)),
      buses_(std::move(buses)),
      planner_(config_.period),
      probe_(config_.period),
      supervisor_(config_.supervisor) {
  if (buses_.size() != config_.canopen.buses.size())
    throw std::invalid_argument("controller: " + std::to_string(config_.canopen.buses.size()) +
                                " buses configured, " + std::to_string(buses_.size()) + " given");
  const int n = config_.robot.nq;
  servo_model_.robot = &config_.robot;
  servo_model_.drive_train = &config_.drive_train;
  servo_model_.n = n;
  servo_model_.period = config_.period;
  servo_model_.mode = config_.mode;
  servo_model_.pid = config_.pid;
  servo_model_.dynamics_feedforward = config_.feedforward;
  servo_model_.velocity_filter = config_.velocity_filter;
  servo_ = std::make_unique<control::servo::ServoData>(servo_model_);
  cartesian_ = std::make_unique<CartesianMotion>(config_.robot);
  port_planner_ = std::make_unique<CartesianPlanner>(config_.robot);
  for (VectorJ* v :
       {&feedback_.position, &feedback_.velocity, &feedback_.torque, &setpoint_.position,
        &setpoint_.velocity, &setpoint_.acceleration, &motor_command_.position,
        &motor_command_.velocity, &motor_command_.torque, &feedback_.sample_interval})
    v->setZero(n);
  for (const DriveBinding& d : config_.drives) {
    drives_.emplace_back(config_.canopen.drives[d.bus][d.node]);
    valves_.emplace_back(d.valve ? *config_.canopen.valves[d.bus][d.node] : cia408::ValveConfig{});
  }

  info_.robot = config_.robot.name;
  info_.cycle_period_s = config_.period;
  for (int j = 0; j < n; ++j) {
    const kin::Joint& joint = config_.robot.joints[static_cast<std::size_t>(j)];
    const DriveBinding& d = config_.drives[static_cast<std::size_t>(j)];
    info_.joint_names.push_back(joint.name);
    info_.motor_names.push_back(config_.canopen.buses[d.bus].nodes[d.node].name);
    info_.motor_profiles.push_back(d.valve ? 408 : 402);
    info_.position_min.push_back(joint.limits.position_min);
    info_.position_max.push_back(joint.limits.position_max);
    info_.max_velocity.push_back(joint.limits.velocity);
    info_.max_acceleration.push_back(joint.limits.acceleration);
    info_.max_jerk.push_back(joint.limits.jerk);
    info_.min_following_error.push_back(
        config_.supervisor.min_following_error[static_cast<std::size_t>(j)]);
  }

  for (const kin::CoupledLimit& l : config_.robot.coupled_limits) {
    CoupledLimitInfo c{l.name,
                       std::vector<double>(l.coefficients.data(), l.coefficients.data() + n), l.min,
                       l.max};
    info_.coupled_limits.push_back(std::move(c));
  }

  for (const ParamSpec& p : param_table(config_)) info_.param_names.push_back(p.name);

  input_.dofs = n;
  input_.has_position_limits = true;
  for (int j = 0; j < n; ++j) {
    input_.position_min[static_cast<std::size_t>(j)] =
        info_.position_min[static_cast<std::size_t>(j)];
    input_.position_max[static_cast<std::size_t>(j)] =
        info_.position_max[static_cast<std::size_t>(j)];
  }
  set_limits(input_, 1.0);
  set_path_stop_limits();
  for (int m = 0; m < n; ++m) set_homed(m, true);
  for (int m : config_.homing_order) set_homed(m, false);
  for (VectorJ& q : q_history_) q.setZero(n);
  q_step_.setZero(n);
  qd_supervised_.setZero(n);
  status_.dofs = n;
  loop_.period_ns = seconds_to_ns(config_.period);
}

Controller::~Controller() = default;

// --- start-up -----------------------------------------------------------------------------

void Controller::start_boot(std::int64_t now_ns) {
  boots_.clear();
  masters_.clear();
  for (const canopen::BusConfig& b : config_.canopen.buses) {
    boots_.push_back(std::make_unique<canopen::BootSequence>(b));
    boots_.back()->start(now_ns);
  }
  boot_ok_ = false;
  boot_report_.clear();
  enter(ControllerState::kBooting, now_ns);
}

bool Controller::boot_step(std::int64_t now_ns) {
  if (state_ != ControllerState::kBooting) return true;
  bool finished = true;
  for (std::size_t b = 0; b < boots_.size(); ++b) {
    can::CanFrame f;
    while (buses_[b]->receive(f, now_ns) == can::BusResult::kOk) boots_[b]->on_frame(f, now_ns);
    boots_[b]->step(now_ns, *buses_[b]);
    buses_[b]->flush();
    finished = finished && boots_[b]->finished();
  }
  if (!finished) return false;
  boot_ok_ = true;
  for (std::size_t b = 0; b < boots_.size(); ++b) {
    boot_ok_ = boot_ok_ && boots_[b]->all_ok();
    boot_report_ += boots_[b]->report_text();
  }
  if (!boot_ok_) {
    enter(ControllerState::kUnconfigured, now_ns);
    return true;
  }
  for (std::size_t b = 0; b < boots_.size(); ++b)
    masters_.push_back(
        std::make_unique<canopen::Master>(config_.canopen.buses[b], *buses_[b], config_.period));
  // The valves find their set point and transducer in the process images the PDO maps made.
  for (std::size_t m = 0; m < valves_.size(); ++m) {
    const DriveBinding& d = config_.drives[m];
    if (!d.valve) continue;
    const canopen::Master& master = *masters_[d.bus];
    std::string why;
    if (!valves_[m].bind(master.slots(d.node),
                         d.transducer_node ? &master.slots(*d.transducer_node) : nullptr, &why)) {
      boot_ok_ = false;
      boot_report_ += "valve " + config_.canopen.buses[d.bus].nodes[d.node].name + ": " + why + "\n";
    }
  }
  if (!boot_ok_) {
    masters_.clear();
    enter(ControllerState::kUnconfigured, now_ns);
    return true;
  }
  recovery_.attach(masters_, config_.drives);
  boots_.clear();
  enter(ControllerState::kInactive, now_ns);
  return true;
}

// --- the port -----------------------------------------------------------------------------

std::optional<CommandAck> Controller::submit(const Command& command) {
  if (command.kind == CommandKind::kSetParams) {  // only through submit_change
    CommandAck a;
    a.id = command.id;
    a.code = AckCode::kInvalidParameter;
    constexpr char kWhy[] = "a parameter change goes through set_parameter (name and value)";
    std::copy(std::begin(kWhy), std::end(kWhy), a.text.begin());
    return a;
  }
  if (auto refused = check_command(command, info_)) return refused;
  Command c = command;
  c.planned = false;
  const bool cartesian = c.kind == CommandKind::kMoveLinear || c.kind == CommandKind::kMoveCircular;
  if (cartesian && planned_id_ == 0) c.planned = plan_on_port(c);
  if (!commands_.push(c)) {
    CommandAck a;
    a.id = command.id;
    a.code = AckCode::kBusy;
    return a;
  }
  if (c.planned) planned_id_ = c.id;
  return std::nullopt;
}

bool Controller::plan_on_port(const Command& c) {
  planning_view_.take(port_view_);  // the newest, else the last one taken
  const PlanningView& v = port_view_;
  if (v.state != ControllerState::kActive || v.q.size() != config_.robot.nq) return false;
  PlannedMove& p = planned_;
  p.id = c.id;
  p.scale = c.speed_scale * v.speed_override;
  p.blend_radius = c.cartesian.blend_radius;
  p.blend = {};
  p.adopted = false;
  if (v.motion == MotionState::kIdle) {
    p.after = 0;
    p.q_start = v.q;
    p.refusal = port_planner_->plan_from(c, v.q, p.scale, p.path);
    return true;
  }
  if (v.motion != MotionState::kMoving || !v.can_queue || !port_last_valid_ ||
      v.cartesian_id != port_last_.id)
    return false;
  const control::cartesian::PlannedPath& a = port_last_.path;
  p.after = port_last_.id;
  p.q_start = a.q_end;
  // The running move's clock is not known here (0): the loop drops a blend it is already past.
  p.refusal = port_planner_->plan_after(c, a, port_last_.blend_radius, 0.0, p.scale, p.path, p.blend);
  return true;
}

void Controller::took_plan(const CommandAck& ack) {
  planned_id_ = 0;
  if (!planned_.adopted || !ack.accepted()) return;
  port_last_ = planned_;
  port_last_valid_ = true;
}

void Controller::publish_planning_view() {
  PlanningView& v = planning_view_.write_slot();
  v.state = state_;
  v.motion = motion_;
  v.q = setpoint_.position;
  v.speed_override = config_.speed_override;
  const bool path = cartesian_->active() && !cartesian_->jogging();
  v.cartesian_id = path ? cartesian_->current_id() : 0;
  v.can_queue = cartesian_->can_queue();
  planning_view_.publish();
}

std::optional<CommandAck> Controller::submit_change(std::uint64_t id, const ParamChange& change) {
  CommandAck busy;
  busy.id = id;
  busy.code = AckCode::kBusy;
  if (param_change_id_ != 0) return busy;
  param_change_ = change;  // published to the loop by the ring's push below
  Command c;
  c.id = id;
  c.kind = CommandKind::kSetParams;
  if (!commands_.push(c)) return busy;
  param_change_id_ = id;
  return std::nullopt;
}

// --- the cycle ----------------------------------------------------------------------------

void Controller::cycle(std::int64_t now_ns, const CycleTiming& timing) {
  if (masters_.empty()) return;  // not booted
  for (auto& m : masters_) m->process_rx(now_ns);
  read_drives();
  measure_result_ = control::servo::measure(servo_model_, *servo_, feedback_);
  // The supervisor's speed: the slope over the last kVelocityWindow cycles (one sample's
  // timing error on the drive's grid is spread over the window).
  // One sample's step, where every drive sent a new sample this cycle (one period apart).
  q_step_valid_ = q_history_count_ > 0;
  for (int i = 0; i < feedback_.sample_interval.size(); ++i)
    q_step_valid_ = q_step_valid_ && feedback_.sample_interval[i] == config_.period;
  if (q_step_valid_) {
    q_step_ =
        servo_->q - q_history_[static_cast<std::size_t>((q_history_count_ - 1) % kVelocityWindow)];
    // A late cycle (the loop woke late, or jointsim runs on its own clock) spans more than a
    // period of real motion: judge the step per period of the time that really passed.
    const double gap =
        last_cycle_ns_ < 0 ? config_.period : static_cast<double>(now_ns - last_cycle_ns_) * 1e-9;
    // While the arm moves, a sample taken early or late by a drive on its own clock (jointsim
    // --realtime, a descheduled rig) can cover a few periods of motion: judge it against three
    // times the bound then. At rest the tight bound holds (measured on jointsim --realtime at
    // full speed: the tight bound alone faulted once in 25 moves).
    q_step_ /= std::max(1.0, gap / config_.period) * (motion_ != MotionState::kIdle ? 3.0 : 1.0);
  }
  q_history_[static_cast<std::size_t>(q_history_count_ % kVelocityWindow)] = servo_->q;
  ++q_history_count_;
  if (q_history_count_ > kVelocityWindow) {
    const VectorJ& oldest =
        q_history_[static_cast<std::size_t>(q_history_count_ % kVelocityWindow)];
    qd_supervised_ = (servo_->q - oldest) / (config_.period * (kVelocityWindow - 1));
  } else {
    qd_supervised_ = servo_->qd;
  }
  Command c;
  while (commands_.pop(c)) handle(c, now_ns);
  if (shutdown_requested_ && state_ != ControllerState::kShutdown) {
    // A service stop is a controlled stop: a motion in progress stops on its path first.
    if (state_ == ControllerState::kFault && fault_stop_ == FaultStop::kPath) {
      // the fault's own stop finishes first
    } else if (tracking() && motion_ != MotionState::kIdle) {
      start_path_stop(true);
      enter(ControllerState::kStopping, now_ns);
    } else {
      enter(ControllerState::kShutdown, now_ns);
    }
  }
  step_lifecycle(now_ns);
  supervise(timing, now_ns);
  plan_setpoint(now_ns);
  write_drives(now_ns);
  for (auto& m : masters_) m->send_cycle(now_ns);
  publish(now_ns, timing);
  last_cycle_ns_ = now_ns;
  // A wake-up more than two periods late is worth a line (at most one a second): the drives
  // held their last setpoint that long.
  if (timing.latency_ns > 2 * loop_.period_ns && now_ns - last_late_event_ns_ >= 1'000'000'000) {
    last_late_event_ns_ = now_ns;
    Event e;
    e.stamp_ns = now_ns;
    e.kind = EventKind::kLateCycle;
    e.value = static_cast<double>(timing.latency_ns) * 1e-9;
    emit(e);
  }
}

void Controller::read_drives() {
  feedback_seen_ = true;
  for (std::size_t m = 0; m < drives_.size(); ++m) {
    const DriveBinding& d = config_.drives[m];
    canopen::Master& master = *masters_[d.bus];
    const canopen::NodeStatus& ns = master.status(d.node);
    cia402::DriveFeedback& fb = drive_feedback_[m];
    fb = d.valve ? as_drive_feedback(valves_[m].read(
                       master.feedback(d.node),
                       d.transducer_node ? &master.feedback(*d.transducer_node) : nullptr))
                 : drives_[m].read(master.feedback(d.node));
    const int i = static_cast<int>(m);
    feedback_.position[i] = fb.position;
    feedback_.velocity[i] = fb.velocity;
    feedback_.torque[i] = fb.torque;
    feedback_seen_ = feedback_seen_ && ns.tpdos_received > 0;
    // A new sample stands for the drive's motion over the cycles since the previous one: one
    // period per SYNC the loop sent (a lost TPDO spans two; a late one arriving with the next is
    // superseded by it) — never the wall time between arrivals, which a lagging rig or bus
    // compresses into bursts.
    ++cycles_since_sample_[m];
    if (ns.tpdos_received != tpdo_count_[m]) {
      tpdo_count_[m] = ns.tpdos_received;
      feedback_.sample_interval[i] = static_cast<double>(cycles_since_sample_[m]) * config_.period;
      cycles_since_sample_[m] = 0;
    } else {
      feedback_.sample_interval[i] = 0.0;
    }
    safety::AxisHealth& h = health_[m];
    h.drive_fault = ns.tpdos_received > 0 && (fb.state == PowerState::kFault ||
                                              fb.state == PowerState::kFaultReactionActive);
    h.comm_fault = ns.comm_fault();
    h.emergency = ns.emcy_active;
    h.emcy_code = ns.emcy_active ? ns.last_emcy.error_code : fb.error_code;
    h.pressure_loss =
        d.valve && ns.emcy_active && h.emcy_code == cia408::emcy_code::kSupplyPressure;
    if (d.transducer_node) {
      // The piston read by an encoder node: that node's silence or EMCY is this axis' fault
      // (the valve itself stays ACTIVE on a frozen reading).
      const canopen::NodeStatus& ts = master.status(*d.transducer_node);
      h.comm_fault = h.comm_fault || ts.comm_fault();
      if (ts.emcy_active && !h.emergency) {
        h.emergency = true;
        h.emcy_code = ts.last_emcy.error_code;
      }
      feedback_seen_ = feedback_seen_ && ts.tpdos_received > 0;
    }
  }
  feedback_.has_velocity = std::all_of(config_.drives.begin(), config_.drives.end(),
                                       [](const DriveBinding& d) { return d.has_velocity; });
}

bool Controller::tracking() const {
  return state_ == ControllerState::kActive || state_ == ControllerState::kStopping;
}

void Controller::renew_jog(std::int64_t now_ns) {
  jog_deadline_ns_ = now_ns + seconds_to_ns(config_.jog_timeout);
}

void Controller::set_limits(planner::InputParameter& in, double s) const {
  const int n = config_.robot.nq;
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const kin::JointLimits& l = config_.robot.joints[k].limits;
    in.max_velocity[k] = l.velocity * s;
    in.max_acceleration[k] = l.acceleration * s;
    in.max_jerk[k] = l.jerk * s;
  }
}

void Controller::hold_here() {
  const int n = config_.robot.nq;
  setpoint_.position = servo_->q;
  setpoint_.velocity.setZero(n);
  setpoint_.acceleration.setZero(n);
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    // An arm parked outside a joint's range holds where it is: that joint's limit is widened to
    // here (planner and supervisor) until a move has brought it back inside.
    const double q = servo_->q[j];
    const kin::JointLimits& l = config_.robot.joints[k].limits;
    input_.position_min[k] = std::min(l.position_min, q);
    input_.position_max[k] = std::max(l.position_max, q);
    if (homed_[k]) {  // an unreferenced joint has no limit to widen (set_homed)
      supervisor_.position_min[k] = input_.position_min[k];
      supervisor_.position_max[k] = input_.position_max[k];
    }
    input_.current_position[k] = q;
    input_.target_position[k] = q;
    setpoint_.position[j] = q;
    input_.current_velocity[k] = input_.current_acceleration[k] = 0;
    input_.target_velocity[k] = input_.target_acceleration[k] = 0;
  }
  input_.control_interface = planner::ControlInterface::kPosition;
  input_.waypoint_count = 0;
  planner_.reset();
  cartesian_->clear();
  motion_ = MotionState::kIdle;
}

void Controller::restore_limits() {
  for (int j = 0; j < config_.robot.nq; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const kin::JointLimits& l = config_.robot.joints[k].limits;
    const double q = input_.current_position[k];
    if (input_.position_min[k] < l.position_min && q >= l.position_min) {
      input_.position_min[k] = l.position_min;
      if (homed_[k]) supervisor_.position_min[k] = l.position_min;
    }
    if (input_.position_max[k] > l.position_max && q <= l.position_max) {
      input_.position_max[k] = l.position_max;
      if (homed_[k]) supervisor_.position_max[k] = l.position_max;
    }
  }
}

void Controller::ack(const Command& c, AckCode code, int joint, double value, std::uint8_t detail,
                     const char* text) {
  CommandAck a;
  for (std::size_t k = 0; text && k + 1 < a.text.size() && text[k] != '\0'; ++k)
    a.text[k] = text[k];
  a.id = c.id;
  a.code = code;
  a.joint = joint;
  a.value = value;
  a.state = static_cast<std::uint8_t>(state_);
  a.detail = code == AckCode::kWrongState ? static_cast<std::uint8_t>(c.kind) : detail;
  last_command_id_ = c.id;
  (void)acks_.push(a);  // a client that never drains acks loses them, the loop goes on
}

void Controller::start_path_stop(bool then_disable) {
  disable_after_stop_ = disable_after_stop_ || then_disable;
  if (motion_ == MotionState::kStepping) {
    // A step has no planned path to keep to: each joint brakes from where the step has it
    // (at rest already after a position step: the stop ends at once, holding the step).
    planner_.reset();
    start_velocity_stop();
    return;
  }
  if (motion_ == MotionState::kIdle || path_stopping_) return;
  // The trajectory keeps its request; only its clock slows (path_stop.hpp), so input_ stays
  // as it is until the arm is at rest.
  path_stop_ = {};
  path_stopping_ = true;
  motion_ = MotionState::kStopping;
}

void Controller::start_velocity_stop() {
  if (motion_ == MotionState::kIdle) return;
  input_.control_interface = planner::ControlInterface::kVelocity;
  input_.target_velocity.fill(0.0);
  input_.target_acceleration.fill(0.0);
  input_.waypoint_count = 0;
  motion_ = MotionState::kStopping;
}

void Controller::handle(const Command& c, std::int64_t now_ns) {
  const int n = config_.robot.nq;
  switch (c.kind) {
    case CommandKind::kEnable:
      if (state_ != ControllerState::kInactive) return ack(c, AckCode::kWrongState);
      control::servo::reset(servo_model_, *servo_);
      hold_here();  // this cycle's pose: limits widened to it before the supervisor looks
      enable_deadline_ns_ = now_ns + seconds_to_ns(config_.enable_timeout);
      enter(ControllerState::kEnabling, now_ns);
      return ack(c, AckCode::kAccepted);
    case CommandKind::kDisable:
      if (state_ == ControllerState::kEnabling) {
        enter(ControllerState::kInactive, now_ns);
        return ack(c, AckCode::kAccepted);
      }
      if (!tracking()) return ack(c, AckCode::kWrongState);
      if (motion_ == MotionState::kIdle) {
        enter(ControllerState::kInactive, now_ns);
      } else {
        start_path_stop(true);
        enter(ControllerState::kStopping, now_ns);
      }
      return ack(c, AckCode::kAccepted);
    case CommandKind::kStop:
      if (!tracking()) return ack(c, AckCode::kWrongState);
      if (motion_ != MotionState::kIdle) {
        start_path_stop(false);
        enter(ControllerState::kStopping, now_ns);
      }
      return ack(c, AckCode::kAccepted);
    case CommandKind::kQuickStop:
      if (state_ == ControllerState::kUnconfigured || state_ == ControllerState::kShutdown)
        return ack(c, AckCode::kWrongState);
      fault({safety::FaultKind::kQuickStop, -1, 0}, now_ns);
      return ack(c, AckCode::kAccepted);
    case CommandKind::kResetFault:
      if (state_ != ControllerState::kFault) return ack(c, AckCode::kWrongState);
      if (fault_stop_ == FaultStop::kPath) return ack(c, AckCode::kStillStopping);
      if (reset_deadline_ns_ >= 0) finish_reset(fault_);  // the newer reset replaces it
      reset_sent_.fill(false);  // each drive found in fault during the window is reset once
      recovery_.begin();
      reset_deadline_ns_ = now_ns + kResetWindowNs;
      pending_reset_ = c;  // answered when the reset took, or with what still holds
      last_command_id_ = c.id;
      return;
    case CommandKind::kSetParams:
      return set_params(c, now_ns);
    case CommandKind::kHome:
      if (state_ != ControllerState::kActive || motion_ != MotionState::kIdle)
        return ack(c, AckCode::kWrongState);
      motion_command_ = c.id;
      start_homing(now_ns);
      return ack(c, AckCode::kAccepted);
    case CommandKind::kStep:
      return start_step(c, now_ns);
    case CommandKind::kMoveLinear:
    case CommandKind::kMoveCircular:
    case CommandKind::kJogCartesian:
      return handle_cartesian(c, now_ns);
    case CommandKind::kMoveJoints:
    case CommandKind::kJog: {
      if (state_ != ControllerState::kActive) return ack(c, AckCode::kWrongState);
      // A Cartesian move runs to its end (or a stop) before joint motion takes over.
      if (motion_ == MotionState::kHoming || cartesian_->active())
        return ack(c, AckCode::kWrongState);
      if (const int m = first_unhomed(); m >= 0) return ack(c, AckCode::kNotHomed, m);
      if (c.dofs != n) return ack(c, AckCode::kBadShape, -1, c.dofs);
      if (c.kind == CommandKind::kJog && motion_ == MotionState::kJogging &&
          c.velocities == input_.target_velocity && c.speed_scale == jog_speed_scale_) {
        // The same jog again: the client is still there (deadman renewal), nothing to plan.
        renew_jog(now_ns);
        motion_command_ = c.id;
        return ack(c, AckCode::kAccepted);
      }
      planner::InputParameter next = input_;
      // The operator's override scales every motion's own fraction.
      set_limits(next, c.speed_scale * config_.speed_override);
      next.synchronization =
          c.synchronization == SyncMode::kPhase  ? planner::Synchronization::kPhase
          : c.synchronization == SyncMode::kNone ? planner::Synchronization::kNone
                                                 : planner::Synchronization::kTime;
      if (c.kind == CommandKind::kMoveJoints) {
        next.control_interface = planner::ControlInterface::kPosition;
        next.target_position = c.positions;
        if (c.has_velocities)
          next.target_velocity = c.velocities;
        else
          next.target_velocity.fill(0.0);
        next.target_acceleration.fill(0.0);
        next.waypoint_count = c.waypoint_count;
        next.waypoints = c.waypoints;
      } else {
        next.control_interface = planner::ControlInterface::kVelocity;
        next.target_velocity = c.velocities;
        next.target_acceleration.fill(0.0);
        next.waypoint_count = 0;
      }
      const PathCheck check = check_path(next);
      if (planner::is_error(check.result))
        return ack(c, AckCode::kPlannerRefused, probe_.failed_joint(), 0,
                   static_cast<std::uint8_t>(check.result));
      if (c.kind == CommandKind::kMoveJoints && check.coupled >= 0)
        return ack(c, AckCode::kPathOutsideLimits, check.coupled, 0);
      input_ = next;
      motion_ = c.kind == CommandKind::kJog ? MotionState::kJogging : MotionState::kMoving;
      jog_speed_scale_ = c.speed_scale;
      renew_jog(now_ns);
      motion_command_ = c.id;
      disable_after_stop_ = false;
      return ack(c, AckCode::kAccepted);
    }
  }
}

void Controller::set_path_stop_limits() {
  path_stop_limits_.dofs = config_.robot.nq;
  for (int j = 0; j < config_.robot.nq; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const kin::JointLimits& l = config_.robot.joints[k].limits;
    path_stop_limits_.max_acceleration[k] = l.acceleration;
    path_stop_limits_.max_jerk[k] = l.jerk;
  }
}

void Controller::set_params(const Command& c, std::int64_t now_ns) {
  const ParamChange& change = param_change_;
  const bool moving = motion_ != MotionState::kIdle || state_ == ControllerState::kStopping;
  if (change.at_rest_only && moving) return ack(c, AckCode::kMoving, -1, change.param);
  apply_tunables(change.values, config_);
  // What the loop derived from them at start.
  servo_model_.pid = config_.pid;
  servo_model_.dynamics_feedforward = first_unhomed() < 0 ? config_.feedforward : 0.0;
  const auto& s = config_.supervisor;
  supervisor_.following_error = s.following_error;
  supervisor_.min_following_error = s.min_following_error;
  supervisor_.max_velocity = s.max_velocity;
  supervisor_.max_step = s.max_step;
  set_path_stop_limits();
  Event e;
  e.stamp_ns = now_ns;
  e.kind = EventKind::kParamChanged;
  e.joint = change.param;
  e.value = change.value;
  e.previous = change.previous;
  e.command_id = c.id;
  emit(e);
  ack(c, AckCode::kAccepted);
}

void Controller::start_step(const Command& c, std::int64_t now_ns) {
  if (state_ != ControllerState::kActive) return ack(c, AckCode::kWrongState);
  if (motion_ != MotionState::kIdle)
    return ack(c, AckCode::kNotAtRest, -1, static_cast<double>(motion_));
  if (const int m = first_unhomed(); m >= 0) return ack(c, AckCode::kNotHomed, m);
  const int n = config_.robot.nq;
  // From rest: every joint slower than 1 % of its limit (the supervisor's windowed speed).
  for (int j = 0; j < n; ++j)
    if (std::abs(qd_supervised_[j]) >
        0.01 * config_.robot.joints[static_cast<std::size_t>(j)].limits.velocity)
      return ack(c, AckCode::kNotAtRest, j, qd_supervised_[j]);
  const int j = c.step_joint;
  const auto k = static_cast<std::size_t>(j);
  const kin::JointLimits& l = config_.robot.joints[k].limits;
  // Where the step leaves the joint: the new setpoint, or after a velocity step its travel
  // and the jerk-limited stop that ends it.
  const double v = c.step_amplitude;
  double end = setpoint_.position[j] + v;
  if (c.step_mode == StepMode::kVelocity) {
    end = setpoint_.position[j] + v * c.step_duration +
          planner::stop_distance(v, 0.0, l.acceleration, l.jerk);
  }
  if (!(end >= l.position_min && end <= l.position_max))
    return ack(c, AckCode::kStepOutsideLimits, j, end);
  planner::JointArray q_end{};
  for (int i = 0; i < n; ++i) q_end[static_cast<std::size_t>(i)] = setpoint_.position[i];
  q_end[k] = end;
  const auto& m = config_.supervisor;
  for (int i = 0; i < m.coupled_count; ++i) {
    const double value = safety::coupled_value(m, i, q_end);
    if (value < m.coupled_min[static_cast<std::size_t>(i)] ||
        value > m.coupled_max[static_cast<std::size_t>(i)])
      return ack(c, AckCode::kStepOutsideLimits, j, end);
  }
  planner_.reset();  // the next request plans from where the step leaves the joint
  step_joint_ = j;
  step_velocity_ = c.step_mode == StepMode::kVelocity ? v : 0.0;
  step_end_ns_ = now_ns + seconds_to_ns(c.step_duration);
  if (c.step_mode == StepMode::kPosition) {
    setpoint_.position[j] += v;
    input_.current_position[k] = input_.target_position[k] = setpoint_.position[j];
  }
  motion_ = MotionState::kStepping;
  motion_command_ = c.id;
  disable_after_stop_ = false;
  ack(c, AckCode::kAccepted);
}

void Controller::step_setpoint(std::int64_t now_ns) {
  const int j = step_joint_;
  const auto k = static_cast<std::size_t>(j);
  if (step_velocity_ != 0.0) {
    // The velocity setpoint steps; the position setpoint integrates it, so the loop's
    // following error is what it would be on a ramp.
    setpoint_.position[j] += step_velocity_ * config_.period;
    setpoint_.velocity[j] = step_velocity_;
    setpoint_.acceleration[j] = 0.0;
    input_.current_position[k] = input_.target_position[k] = setpoint_.position[j];
    input_.current_velocity[k] = step_velocity_;
    input_.current_acceleration[k] = 0.0;
  }
  if (now_ns < step_end_ns_) return;
  motion_finished(now_ns, motion_command_);
  if (step_velocity_ != 0.0) {
    // The held velocity ends in a jerk-limited stop (the planner again).
    start_path_stop(false);
    enter(ControllerState::kStopping, now_ns);
  } else {
    motion_ = MotionState::kIdle;  // holding the step's setpoint
  }
}

Controller::PathCheck Controller::check_path(const planner::InputParameter& in) {
  // The path as the online planner will run it: segment by segment through the waypoints,
  // each from the previous one's end state. The joints move on different schedules (time
  // synchronization), so a segment between two allowed poses may cut across a coupled limit:
  // sample each (a few hundred points, no allocation) and refuse a path that leaves the region.
  PathCheck check;
  planner::InputParameter segment = in;
  segment.waypoint_count = 0;
  for (int w = 0; w <= in.waypoint_count; ++w) {
    if (w < in.waypoint_count) {
      segment.target_position = in.waypoints[static_cast<std::size_t>(w)];
      planner::waypoint_pass_velocity(in, w, segment.target_velocity);
      segment.target_acceleration.fill(0.0);
    } else {
      segment.target_position = in.target_position;
      segment.target_velocity = in.target_velocity;
      segment.target_acceleration = in.target_acceleration;
    }
    check.result = probe_.calculate(segment, probe_trajectory_);
    if (planner::is_error(check.result)) return check;
    if (check.coupled < 0) check.coupled = first_coupled_violation(probe_trajectory_);
    if (w < in.waypoint_count) {
      planner::JointArray p{}, v{}, a{}, j{};
      probe_trajectory_.at_time(probe_trajectory_.duration, p, v, a, j);
      segment.current_position = p;
      segment.current_velocity = v;
      segment.current_acceleration = a;
    }
  }
  return check;
}

int Controller::first_coupled_violation(const planner::Trajectory& t) const {
  const auto& m = config_.supervisor;
  if (m.coupled_count == 0) return -1;
  constexpr int kSamples = 256;
  planner::JointArray p{}, v{}, a{}, j{};
  for (int i = 0; i <= kSamples; ++i) {
    t.at_time(t.duration * i / kSamples, p, v, a, j);
    for (int k = 0; k < m.coupled_count; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const double value = safety::coupled_value(m, k, p);
      if (value < m.coupled_min[kk] - 1e-9 || value > m.coupled_max[kk] + 1e-9) return k;
    }
  }
  return -1;
}

int Controller::first_unhomed() const {
  for (int m : config_.homing_order)
    if (!homed_[static_cast<std::size_t>(m)]) return m;
  return -1;
}

void Controller::set_homed(int m, bool homed) {
  // An unreferenced joint's position means nothing: no limit applies to it until homed, and
  // no coupled limit while any joint is unreferenced.
  const auto k = static_cast<std::size_t>(m);
  homed_[k] = homed;
  const kin::JointLimits& l = config_.robot.joints[k].limits;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  supervisor_.position_min[k] = homed ? l.position_min : -kInf;
  supervisor_.position_max[k] = homed ? l.position_max : kInf;
  supervisor_.coupled_count = first_unhomed() < 0 ? config_.supervisor.coupled_count : 0;
  // Nor is the dynamics' feed-forward of an unreferenced pose anything but a wrong torque.
  servo_model_.dynamics_feedforward = first_unhomed() < 0 ? config_.feedforward : 0.0;
}

void Controller::start_homing(std::int64_t now_ns) {
  homing_step_ = 0;
  home_next(now_ns);
}

void Controller::home_next(std::int64_t now_ns) {
  while (homing_step_ < config_.homing_order.size() &&
         homed_[static_cast<std::size_t>(config_.homing_order[homing_step_])])
    ++homing_step_;
  if (homing_step_ >= config_.homing_order.size()) {
    motion_finished(now_ns, motion_command_);  // every joint referenced
    return;
  }
  motion_ = MotionState::kHoming;
  homing_started_ = false;
  homing_deadline_ns_ = now_ns + seconds_to_ns(config_.homing_timeout);
}

void Controller::motion_finished(std::int64_t now_ns, std::uint64_t id) {
  motion_ended(now_ns, id, EventKind::kMotionFinished);
}

void Controller::motion_ended(std::int64_t now_ns, std::uint64_t id, EventKind kind) {
  Event e;
  e.stamp_ns = now_ns;
  e.kind = kind;
  e.command_id = id;
  emit(e);
}

void Controller::step_homing(std::int64_t now_ns) {
  const int m = config_.homing_order[homing_step_];
  const auto k = static_cast<std::size_t>(m);
  const cia402::DriveFeedback& fb = drive_feedback_[k];
  // The homing axis moves on its own: its setpoint follows it (no following error), the
  // others hold where they are.
  setpoint_.position[m] = servo_->q[m];
  setpoint_.velocity[m] = 0;
  setpoint_.acceleration[m] = 0;
  if (!homing_started_) {
    homing_started_ = fb.mode_display == cia402::Mode::kHoming;  // start bit after the mode
    return;
  }
  if (fb.homing_error) {
    fault({safety::FaultKind::kHoming, m, 0}, now_ns);
    return;
  }
  if (now_ns > homing_deadline_ns_) {
    fault({safety::FaultKind::kHoming, m, config_.homing_timeout}, now_ns);
    return;
  }
  if (!(fb.homing_attained && fb.target_reached)) return;
  // Referenced: the measured position jumped to the true one. Start over from it: setpoint,
  // velocity estimate and the supervisor's sample history.
  set_homed(m, true);
  control::servo::reset(servo_model_, *servo_);
  q_history_count_ = 0;
  hold_here();  // motion_ idle
  home_next(now_ns);
}

void Controller::enter(ControllerState s, std::int64_t now_ns) {
  if (s == state_) return;
  Event e;
  e.stamp_ns = now_ns;
  e.kind = EventKind::kStateChanged;
  e.from = state_;
  e.to = s;
  state_ = s;
  state_since_ns_ = now_ns;
  if (s == ControllerState::kInactive || s == ControllerState::kEnabling ||
      s == ControllerState::kShutdown) {
    motion_ = MotionState::kIdle;
    path_stopping_ = false;
  }
  emit(e);
}

void Controller::emit(const Event& e) {
  if (events_lost_ > 0) {
    Event lost;
    lost.stamp_ns = e.stamp_ns;
    lost.kind = EventKind::kEventsLost;
    lost.value = static_cast<double>(events_lost_);
    if (!events_.push(lost)) {
      ++events_lost_;
      return;
    }
    events_lost_ = 0;
  }
  if (!events_.push(e)) ++events_lost_;
}

void Controller::fault(safety::Verdict v, std::int64_t now_ns) {
  if (state_ == ControllerState::kFault) return;  // the first cause stays latched
  fault_ = v;
  reaction_ = config_.reactions[v.fault];
  if (v.fault == safety::FaultKind::kDriveFault) {
    const auto k =
        static_cast<std::size_t>(canopen::emcy_class(static_cast<std::uint16_t>(v.value)));
    if (k < config_.drive_fault_by_emcy_class.size() && config_.drive_fault_by_emcy_class[k])
      reaction_ = *config_.drive_fault_by_emcy_class[k];
  }
  // A reaction for this drive's faults (its node: communication, drive fault) comes first.
  if (v.joint >= 0 && v.joint < config_.robot.nq) {
    const auto& by_drive = config_.reaction_by_drive[static_cast<std::size_t>(v.fault)]
                                                    [static_cast<std::size_t>(v.joint)];
    if (by_drive) reaction_ = *by_drive;
  }
  bool moving = tracking() && motion_ != MotionState::kIdle;
  if (moving && v.fault == safety::FaultKind::kOverrun && drives_hold_their_last_target()) {
    // The loop stood still and the drives held their last target: the arm already stopped
    // there, on the path. Going on with the path's stop would set it moving again (the clock
    // still runs at speed): it holds the last setpoint instead.
    moving = false;
    setpoint_.velocity.setZero();
    setpoint_.acceleration.setZero();
  }
  if (reaction_.category == 0) {
    fault_stop_ = FaultStop::kPowerOff;
  } else if (!reaction_.path || (moving && !path_stopping_ && motion_ == MotionState::kStopping)) {
    // The drives' own quick stop: asked for, or a jog already braking joint by joint.
    fault_stop_ = FaultStop::kDrives;
  } else if (moving) {
    start_path_stop(false);
    fault_stop_ = FaultStop::kPath;
  } else if (tracking()) {
    fault_stop_ = reaction_.category == 1 ? FaultStop::kPowerOff : FaultStop::kHold;
  } else {
    fault_stop_ = FaultStop::kPowerOff;  // not enabled yet: nothing to hold
  }
  if (fault_stop_ != FaultStop::kPath) {
    motion_ = MotionState::kIdle;
    path_stopping_ = false;
  }
  drives_at_rest_cycles_ = 0;
  disable_after_stop_ = false;
  own_stop_.fill(false);
  enter(ControllerState::kFault, now_ns);
  Event e = fault_event(v, reaction_.category, fault_stop_ == FaultStop::kPath, now_ns);
  e.at_rest = !moving;
  emit(e);
}

bool Controller::drives_hold_their_last_target() const {
  // A CSP drive given no new target stays on the last one when its interpolation period ends
  // (the rig's do; a velocity or torque drive goes on with its last command instead). The first
  // cycle after a gap has no sample from after it yet (no SYNC went out meanwhile), so this is
  // known from the modes, not measured.
  for (int j = 0; j < config_.robot.nq; ++j)
    if (servo_model_.mode[static_cast<std::size_t>(j)] != control::servo::AxisMode::kPosition)
      return false;
  return true;
}

Event Controller::fault_event(const safety::Verdict& v, std::uint8_t category, bool path,
                              std::int64_t now_ns) const {
  Event e;
  e.stamp_ns = now_ns;
  e.kind = EventKind::kFault;
  e.fault = v.fault;
  e.joint = v.joint;
  e.value = v.value;
  e.coupled = v.coupled;
  e.category = category;
  e.path = path;
  if (v.fault == safety::FaultKind::kDriveFault || v.fault == safety::FaultKind::kPressureLoss)
    e.code = static_cast<std::uint32_t>(v.value);
  return e;
}

void Controller::finish_reset(const std::optional<safety::Verdict>& still) {
  reset_deadline_ns_ = -1;
  if (!still)
    ack(pending_reset_, AckCode::kAccepted);
  else
    ack(pending_reset_, AckCode::kFaultActive, still->joint, still->value,
        static_cast<std::uint8_t>(still->fault), recovery_.failure());
}

bool Controller::commandable(std::size_t m) const {
  // TPDOs late count as lost: a bus that stopped carrying frames shows first as every node's
  // TPDOs late, and commands sent along the path then would arrive, if at all, far ahead of
  // where the drive held (measured: 88 mrad off the path after a 0.1 s bus-off, against 16 mrad
  // with the drives' own ramps; with only 20 ms of frame delay the trade goes the other way).
  return !health_[m].comm_fault && !health_[m].drive_fault && !health_[m].emergency &&
         drive_feedback_[m].state == PowerState::kOperationEnabled;
}

void Controller::step_lifecycle(std::int64_t now_ns) {
  switch (state_) {
    case ControllerState::kEnabling: {
      bool all = feedback_seen_;
      for (std::size_t m = 0; m < drives_.size(); ++m)
        all = all && drive_feedback_[m].state == PowerState::kOperationEnabled;
      // Moves start once the brakes have had release_delay to open.
      if (all && !brakes_engaged_ &&
          now_ns - brakes_released_ns_ >= seconds_to_ns(config_.brake_release_delay)) {
        enter(ControllerState::kActive, now_ns);
        hold_here();
        if (config_.home_on_enable && first_unhomed() >= 0) start_homing(now_ns);
      } else if (now_ns > enable_deadline_ns_) {
        int late = -1;
        for (std::size_t m = 0; m < drives_.size() && late < 0; ++m)
          if (drive_feedback_[m].state != PowerState::kOperationEnabled) late = static_cast<int>(m);
        fault(
            {safety::FaultKind::kEnableTimeout, late,
             late >= 0 ? static_cast<double>(drive_feedback_[static_cast<std::size_t>(late)].state)
                       : 0.0},
            now_ns);
      }
      break;
    }
    case ControllerState::kFault:
      if (reset_deadline_ns_ >= 0) {
        // Nodes that rebooted or lost their heartbeat are booted again first, the others
        // cycling on (node_recovery.hpp): the window lasts while they boot; a boot that fails
        // answers the reset at once, naming the step.
        const NodeRecovery::Progress p = recovery_.step(masters_, now_ns);
        if (p == NodeRecovery::Progress::kWorking)
          reset_deadline_ns_ = std::max(reset_deadline_ns_, now_ns + kResetWindowNs);
        else if (p == NodeRecovery::Progress::kFailed)
          reset_deadline_ns_ = now_ns - 1;
        if (recovery_.finished_one()) reset_sent_.fill(false);  // a booted drive may be in fault
        for (std::size_t k = 0; k < recovery_.finished_count(); ++k) {
          const Event booted = recovery_.finished_event(k, now_ns);
          // A drive that homes has lost its reference with its power: home it again.
          if (booted.joint >= 0 &&
              std::find(config_.homing_order.begin(), config_.homing_order.end(), booted.joint) !=
                  config_.homing_order.end())
            set_homed(booted.joint, false);
          emit(booted);
        }
        // Every cause must be gone, whatever was latched first (a silent node also faults its
        // drive's own heartbeat watch: one reset clears both, or says what still holds): the
        // bus answering, every drive heard from, none in fault or an EMCY. TPDOs that stalled
        // and flow again are forgiven here, on the operator's reset.
        bool comm_ok = true, drives_ok = feedback_seen_;
        for (std::size_t m = 0; m < drives_.size(); ++m) {
          if (health_[m].comm_fault) {
            const DriveBinding& d = config_.drives[m];
            health_[m].comm_fault = !masters_[d.bus]->clear_tpdo_stale(d.node);
          }
          if (health_[m].drive_fault && !reset_sent_[m]) {
            drives_[m].request_fault_reset();  // one edge: a drive that faulted later included
            valves_[m].request_fault_reset();
            reset_sent_[m] = true;
          }
          comm_ok = comm_ok && !health_[m].comm_fault;
          drives_ok = drives_ok && !health_[m].drive_fault && !health_[m].emergency;
        }
        for (can::Bus* b : buses_) comm_ok = comm_ok && b->state() != can::BusState::kBusOff;
        if (comm_ok && drives_ok) {
          Event e;
          e.stamp_ns = now_ns;
          e.kind = EventKind::kFaultCleared;
          e.fault = fault_.fault;
          e.joint = fault_.joint;
          fault_ = {};
          finish_reset(std::nullopt);
          enter(ControllerState::kInactive, now_ns);
          emit(e);
        } else if (now_ns > reset_deadline_ns_) {
          // The reset did not take: the client is told what still holds, and so is everyone.
          safety::Verdict still = fault_;
          for (std::size_t m = 0; m < drives_.size(); ++m) {
            const safety::AxisHealth& h = health_[m];
            if (h.comm_fault || h.drive_fault || h.emergency) {
              still = {h.comm_fault      ? safety::FaultKind::kCommunication
                       : h.pressure_loss ? safety::FaultKind::kPressureLoss
                                         : safety::FaultKind::kDriveFault,
                       static_cast<int>(m), h.comm_fault ? 0.0 : static_cast<double>(h.emcy_code)};
              break;
            }
          }
          finish_reset(still);
          emit(fault_event(still, reaction_.category, false, now_ns));
        }
      }
      if (fault_stop_ == FaultStop::kDrives && reaction_.category == 1) {
        // The drives' own ramps: power off once every joint is at rest.
        bool rest = true;
        for (int j = 0; j < config_.robot.nq; ++j)
          rest =
              rest && std::abs(qd_supervised_[j]) <=
                          1e-3 * config_.robot.joints[static_cast<std::size_t>(j)].limits.velocity;
        drives_at_rest_cycles_ = rest ? drives_at_rest_cycles_ + 1 : 0;
        if (drives_at_rest_cycles_ * config_.period >= 0.05) fault_stop_ = FaultStop::kPowerOff;
      }
      break;
    default:
      break;
  }
}

void Controller::supervise(const CycleTiming& timing, std::int64_t now_ns) {
  consecutive_overruns_ = timing.overrun ? consecutive_overruns_ + 1 : 0;
  if (state_ == ControllerState::kShutdown || state_ == ControllerState::kUnconfigured ||
      state_ == ControllerState::kBooting)
    return;
  safety::SupervisorInput in;
  in.axes = health_;
  in.transmission_ok = measure_result_ == transmission::Result::kOk;
  bool bus_off = false;
  for (can::Bus* b : buses_) bus_off = bus_off || b->state() == can::BusState::kBusOff;
  in.bus_off = bus_off;
  in.q = &servo_->q;
  in.q_step = q_step_valid_ && measure_result_ == transmission::Result::kOk ? &q_step_ : nullptr;
  if (state_ == ControllerState::kInactive) {
    // Power off: only what makes enabling impossible (bus, drives) is a fault; where the arm
    // stands and how the loop keeps time are not yet.
    safety::SupervisorModel m = supervisor_;
    for (std::size_t j = 0; j < kMaxJoints; ++j) {
      m.position_min[j] = -INFINITY;
      m.position_max[j] = INFINITY;
      m.max_velocity[j] = INFINITY;
    }
    m.max_consecutive_overruns = 0;
    m.max_cycle_gap = 0;
    const safety::Verdict v = safety::supervise(m, in);
    // An unreferenced or out-of-range map is no fault yet (homing, moving back); a jump is.
    if (!v.ok() && (v.fault != safety::FaultKind::kTransmission || v.joint >= 0)) fault(v, now_ns);
    return;
  }
  const bool stopping_on_fault =
      state_ == ControllerState::kFault &&
      (fault_stop_ == FaultStop::kPath || fault_stop_ == FaultStop::kHold);
  if (state_ == ControllerState::kFault && !stopping_on_fault) return;
  const bool homing = motion_ == MotionState::kHoming;  // a reference jump is no motion
  in.qd = homing ? nullptr : &qd_supervised_;
  if (homing) {
    in.q_step = nullptr;
    // The homing axis moves on its own and jumps when referenced: nothing for it to follow.
    const int m = config_.homing_order[homing_step_];
    setpoint_.position[m] = servo_->q[m];
  }
  in.q_setpoint = tracking() || stopping_on_fault ? &setpoint_.position : nullptr;
  in.qd_setpoint = &setpoint_.velocity;
  in.consecutive_overruns = consecutive_overruns_;
  in.cycle_gap = last_cycle_ns_ < 0 ? 0.0 : static_cast<double>(now_ns - last_cycle_ns_) * 1e-9;
  const safety::Verdict v = safety::supervise(supervisor_, in);
  if (v.ok()) return;
  if (!stopping_on_fault) {
    fault(v, now_ns);
    return;
  }
  // While the fault's stop runs on the path, only what demands power off now changes it; a
  // drive lost meanwhile falls back to its own quick stop (write_drives) and the others go on.
  if (config_.reactions[v.fault].category == 0) {
    fault_stop_ = FaultStop::kPowerOff;
    motion_ = MotionState::kIdle;
    path_stopping_ = false;
    emit(fault_event(v, 0, false, now_ns));
  }
}

void Controller::plan_setpoint(std::int64_t now_ns) {
  const int n = config_.robot.nq;
  const bool fault_follows = state_ == ControllerState::kFault &&
                             (fault_stop_ == FaultStop::kPath || fault_stop_ == FaultStop::kHold);
  if (!tracking() && !fault_follows) {
    // Not following a plan: command where the arm is, so enabling never jumps.
    hold_here();
    return;
  }
  if (cartesian_->active()) {
    step_cartesian(now_ns);
    return;
  }
  if (path_stopping_) {
    step_path_stop(now_ns);
    return;
  }
  restore_limits();
  if (motion_ == MotionState::kHoming) {
    step_homing(now_ns);
    return;
  }
  if (motion_ == MotionState::kIdle) return;  // holding setpoint_
  if (motion_ == MotionState::kStepping) {
    step_setpoint(now_ns);
    return;
  }
  if (motion_ == MotionState::kJogging) {
    if (now_ns > jog_deadline_ns_) {
      // Deadman: the client stopped renewing its jog (gone, or let go): stop on the path.
      start_path_stop(false);
      enter(ControllerState::kStopping, now_ns);
      step_path_stop(now_ns);
      return;
    }
    // Stop in time before a position limit: the braking distance at the current speed.
    for (int j = 0; j < n; ++j) {
      const auto k = static_cast<std::size_t>(j);
      const double v = input_.current_velocity[k];
      const double q = input_.current_position[k];
      const double end = q + planner::stop_distance(v, input_.current_acceleration[k],
                                                    input_.max_acceleration[k], input_.max_jerk[k]);
      if ((v > 0 && end >= input_.position_max[k]) || (v < 0 && end <= input_.position_min[k])) {
        start_velocity_stop();
        enter(ControllerState::kStopping, now_ns);
        break;
      }
      jog_stop_point_[k] = end;
    }
    const auto& m = config_.supervisor;
    for (int k = 0; k < m.coupled_count && motion_ == MotionState::kJogging; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const double value = safety::coupled_value(m, k, jog_stop_point_);
      if (value <= m.coupled_min[kk] || value >= m.coupled_max[kk]) {
        start_velocity_stop();
        enter(ControllerState::kStopping, now_ns);
      }
    }
  }
  const planner::Result r = planner_.update(input_, output_);
  if (planner::is_error(r)) {
    // Accepted requests were checked; a failure here means the state left the planner's
    // domain: there is no path left to stop on.
    fault({safety::FaultKind::kPlanner, planner_.failed_joint(), static_cast<double>(r)}, now_ns);
    return;
  }
  output_.pass_to_input(input_);
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    setpoint_.position[j] = output_.new_position[k];
    setpoint_.velocity[j] = output_.new_velocity[k];
    setpoint_.acceleration[j] = output_.new_acceleration[k];
  }
  if (r == planner::Result::kFinished) {
    if (motion_ == MotionState::kStopping) {
      stopped_on_path(now_ns);  // the velocity stop at rest: the same hold
    } else if (motion_ == MotionState::kMoving) {
      motion_ = MotionState::kIdle;
      motion_finished(now_ns, motion_command_);
    }
  }
}

void Controller::step_path_stop(std::int64_t now_ns) {
  const int n = config_.robot.nq;
  planner::PathAhead<planner::Trajectory> at{&planner_.trajectory(), output_.time};
  // A position move with no waypoint left ends at rest: its own end is a stop on the path.
  bool ends_at_rest = input_.control_interface == planner::ControlInterface::kPosition &&
                      input_.waypoint_count == 0;
  for (int j = 0; j < n; ++j)
    ends_at_rest = ends_at_rest && input_.target_velocity[static_cast<std::size_t>(j)] == 0.0 &&
                   input_.target_acceleration[static_cast<std::size_t>(j)] == 0.0;
  if (ends_at_rest) at.time_to_rest = std::max(0.0, output_.duration - output_.time);
  const planner::PathStopStep step =
      planner::path_stop_step(path_stop_limits_, at, config_.period, path_stop_);
  const planner::Result r = planner_.update(input_, output_, step.time_step);
  if (planner::is_error(r)) {
    fault({safety::FaultKind::kPlanner, planner_.failed_joint(), static_cast<double>(r)}, now_ns);
    fault_stop_ = FaultStop::kDrives;  // no path to stop on: the drives' own ramps
    path_stopping_ = false;
    motion_ = MotionState::kIdle;
    return;
  }
  planner::JointArray v{}, a{};
  planner::scaled_motion(path_stop_, n, output_.new_velocity, output_.new_acceleration, v, a);
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    setpoint_.position[j] = output_.new_position[k];
    setpoint_.velocity[j] = v[k];
    setpoint_.acceleration[j] = a[k];
  }
  if (path_stop_.done) stopped_on_path(now_ns);
}

void Controller::stopped_on_path(std::int64_t now_ns) {
  // At rest short of the target: say so, for whoever waits for that move's end.
  motion_ended(now_ns, motion_command_, EventKind::kMotionStopped);
  // At rest: hold here, exactly still, with the position interface.
  const int n = config_.robot.nq;
  for (int j = 0; j < n; ++j)
    input_.current_position[static_cast<std::size_t>(j)] = setpoint_.position[j];
  input_.current_velocity.fill(0.0);
  input_.current_acceleration.fill(0.0);
  setpoint_.velocity.setZero(n);
  setpoint_.acceleration.setZero(n);
  input_.control_interface = planner::ControlInterface::kPosition;
  input_.target_position = input_.current_position;
  input_.target_velocity.fill(0.0);
  input_.target_acceleration.fill(0.0);
  input_.waypoint_count = 0;
  motion_ = MotionState::kIdle;
  path_stopping_ = false;
  if (state_ == ControllerState::kFault) {
    fault_stop_ = reaction_.category == 1 ? FaultStop::kPowerOff : FaultStop::kHold;
  } else if (disable_after_stop_) {
    disable_after_stop_ = false;
    enter(ControllerState::kInactive, now_ns);
  } else {
    enter(ControllerState::kActive, now_ns);
  }
}

void Controller::write_drives(std::int64_t now_ns) {
  const bool fault_follows = state_ == ControllerState::kFault &&
                             (fault_stop_ == FaultStop::kPath || fault_stop_ == FaultStop::kHold);
  bool follow = tracking() || state_ == ControllerState::kEnabling || fault_follows;
  DriveRequest request = DriveRequest::kDisabled;
  switch (state_) {
    case ControllerState::kEnabling:
    case ControllerState::kActive:
    case ControllerState::kStopping:
      request = DriveRequest::kOperationEnabled;
      break;
    case ControllerState::kFault:
      request = fault_follows                       ? DriveRequest::kOperationEnabled
                : fault_stop_ == FaultStop::kDrives ? DriveRequest::kQuickStop
                                                    : DriveRequest::kDisabled;
      break;
    default:
      request = DriveRequest::kDisabled;
      break;
  }
  // Holding brakes: released once every drive holds torque, engaged before the power goes
  // (controller-managed: held powered engage_delay with the brake set; at once on category 0).
  bool all_enabled = feedback_seen_, any_enabled = false;
  for (std::size_t m = 0; m < drives_.size(); ++m) {
    const bool on = drive_feedback_[m].state == PowerState::kOperationEnabled;
    all_enabled = all_enabled && on;
    any_enabled = any_enabled || on;
  }
  if (request == DriveRequest::kOperationEnabled) {
    if (all_enabled && brakes_engaged_) {
      brakes_engaged_ = false;  // drive-managed brakes open with the power: the same moment
      brakes_released_ns_ = now_ns;
    }
  } else if (!brakes_engaged_) {
    brakes_engaged_ = true;
    brakes_engaged_ns_ = now_ns;
  }
  const bool power_off_now = state_ == ControllerState::kFault &&
                             fault_stop_ == FaultStop::kPowerOff && reaction_.category == 0;
  if (config_.brake_control == ControllerConfig::BrakeControl::kController &&
      request == DriveRequest::kDisabled && any_enabled && !power_off_now &&
      now_ns - brakes_engaged_ns_ < seconds_to_ns(config_.brake_engage_delay)) {
    request = DriveRequest::kOperationEnabled;  // hold here while the brakes close
    follow = true;
  }
  transmission::Result r = transmission::Result::kOk;
  if (follow)
    r = control::servo::command(servo_model_, *servo_, setpoint_, feedback_, motor_command_);
  for (std::size_t m = 0; m < drives_.size(); ++m) {
    const int i = static_cast<int>(m);
    cia402::DriveCommand dc;
    dc.request = request;
    dc.brake = brakes_engaged_;
    // A drive that can no longer follow (silent, in fault, fallen out of operation) stops on
    // its own quick-stop ramp; the others go on stopping on the path.
    // Once on its own ramp a drive stays there for this fault (taking it back onto a path the
    // others have moved along meanwhile would be a jump).
    own_stop_[m] = fault_follows && (own_stop_[m] || !commandable(m));
    const bool own_stop = own_stop_[m];
    if (own_stop) dc.request = DriveRequest::kQuickStop;
    const bool homing_this =
        state_ == ControllerState::kActive && motion_ == MotionState::kHoming &&
        homing_step_ < config_.homing_order.size() && config_.homing_order[homing_step_] == i;
    if (homing_this) {
      dc.mode = cia402::Mode::kHoming;
      dc.start_homing = homing_started_;
    }
    if (follow && !own_stop && r == transmission::Result::kOk) {
      dc.position = motor_command_.position[i];
      dc.velocity = motor_command_.velocity[i];
      dc.torque = motor_command_.torque[i];
    } else {
      // Not following (or the map failed): stay where the motor is, no feed-forward.
      dc.position = feedback_.position[i];
      dc.velocity = 0;
      dc.torque = 0;
      motor_command_.position[i] = dc.position;
      motor_command_.velocity[i] = 0;
      motor_command_.torque[i] = 0;
    }
    const DriveBinding& d = config_.drives[m];
    canopen::Master& master = *masters_[d.bus];
    if (d.valve)
      valves_[m].write(as_valve_command(dc), master.feedback(d.node), master.command(d.node));
    else
      drives_[m].write(dc, master.feedback(d.node), master.command(d.node));
  }
}

void Controller::publish(std::int64_t now_ns, const CycleTiming& timing) {
  const int n = config_.robot.nq;
  loop_.cycles += 1;
  if (timing.overrun) loop_.overruns += 1;
  loop_.last_latency_ns = timing.latency_ns;
  loop_.max_latency_ns = std::max(loop_.max_latency_ns, timing.latency_ns);
  loop_.last_exec_ns = timing.exec_ns;
  loop_.max_exec_ns = std::max(loop_.max_exec_ns, timing.exec_ns);

  Status& s = status_;
  s.stamp_ns = now_ns;
  s.sequence += 1;
  s.state = state_;
  s.motion = motion_;
  s.fault = fault_.fault;
  s.fault_joint = fault_.joint;
  s.fault_value = fault_.value;
  s.last_command_id = last_command_id_;
  s.trajectory_time = tracking() ? output_.time : 0.0;
  s.trajectory_duration = tracking() ? output_.duration : 0.0;
  s.dofs = n;
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    JointStatus& js = s.joints[k];
    js.position = servo_->q[j];
    js.velocity = servo_->qd[j];
    js.effort = servo_->tau[j];
    js.setpoint_position = setpoint_.position[j];
    js.setpoint_velocity = setpoint_.velocity[j];
    js.setpoint_acceleration = setpoint_.acceleration[j];
    js.following_error = setpoint_.position[j] - servo_->q[j];
    MotorStatus& ms = s.motors[k];
    const cia402::DriveFeedback& fb = drive_feedback_[k];
    ms.position = fb.position;
    ms.velocity = servo_->motor.velocity[j];
    ms.torque = fb.torque;
    ms.command_position = motor_command_.position[j];
    ms.command_velocity = motor_command_.velocity[j];
    ms.command_torque = motor_command_.torque[j];
    ms.statusword = fb.statusword;
    ms.drive_state = static_cast<std::uint8_t>(fb.state);
    ms.error_code = health_[k].emcy_code;
    ms.comm_fault = health_[k].comm_fault;
  }
  s.loop = loop_;
  snapshots_.write_slot() = s;
  snapshots_.publish();
  publish_planning_view();
}

}  // namespace jointd::daemon
