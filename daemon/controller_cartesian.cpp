// The controller's Cartesian moves (docs/cartesian.md): the command's path planned from the
// held joints or refused with its sentence (nothing moves), then followed each cycle through
// CartesianMotion into the same joint setpoint the planner would fill; a stop or a fault's path
// stop brakes the path parameter, so the tool comes to rest on the path.
#include <array>
#include <cstdio>

#include "daemon/controller.hpp"

namespace jointd::daemon {

using namespace protocol;

namespace cart = control::cartesian;
namespace safety = control::safety;

void Controller::handle_cartesian(const Command& c, std::int64_t now_ns) {
  const bool jog = c.kind == CommandKind::kJogCartesian;
  // A Cartesian jog takes a new twist while it runs; everything else starts from rest.
  const bool retarget = jog && motion_ == MotionState::kJogging && cartesian_->jogging();
  // A move while a move runs is the next one (one at a time), from the running one's end.
  const bool next = !jog && motion_ == MotionState::kMoving && cartesian_->can_queue();
  if (state_ != ControllerState::kActive || (motion_ != MotionState::kIdle && !retarget && !next))
    return ack(c, AckCode::kWrongState);
  if (const int m = first_unhomed(); m >= 0) return ack(c, AckCode::kNotHomed, m);
  // The operator's override scales every motion's own fraction.
  const double scale = c.speed_scale * config_.speed_override;
  if (retarget && cartesian_->same_jog(c, scale)) {
    // The same jog again: the client is still there (deadman renewal), nothing to plan.
    renew_jog(now_ns);
    motion_command_ = c.id;
    return ack(c, AckCode::kAccepted);
  }
  // Planned on the command port's thread, the plan (or its refusal) is copied; otherwise, or if
  // the arm is no longer where it was planned from, it is planned here.
  cart::Refusal r;
  if (const PlannedMove* p = usable_plan(c, scale, next)) {
    planned_.adopted = true;
    r = p->refusal;
    if (r.ok() && next) cartesian_->queue_planned(c, p->path, p->blend);
    if (r.ok() && !next) cartesian_->start_planned(c, p->path);
    ++loop_.cartesian_plans_taken;
  } else {
    r = jog    ? cartesian_->jog(c, setpoint_.position, scale)
        : next ? cartesian_->queue(c, scale)
               : cartesian_->start(c, setpoint_.position, scale);
    if (!jog) ++loop_.cartesian_plans_in_loop;
  }
  if (!r.ok()) {
    const int n = config_.robot.nq;
    std::array<const char*, kMaxJoints> names{};
    for (int j = 0; j < n; ++j)
      names[static_cast<std::size_t>(j)] = info_.joint_names[static_cast<std::size_t>(j)].c_str();
    std::array<char, 224> text{};
    cart::describe(r, names.data(), n, text.data(), text.size());
    // joint / value: the joint and the path point, or for a tool limit none and what was asked.
    const bool tool = r.result == cart::Result::kToolLimit;
    return ack(c, AckCode::kCartesianRefused, tool ? -1 : r.joint, tool ? r.value : r.point,
               static_cast<std::uint8_t>(r.result), text.data());
  }
  // The blend taken (m) in the ack's value: the running move's zone, shrunk to fit or 0.
  if (next) {
    std::array<char, 224> text{};
    const double zone = cartesian_->blend_used();
    if (zone > 0)
      std::snprintf(text.data(), text.size(),
                    "accepted: next after move %llu, blended in %.3g m before its end",
                    static_cast<unsigned long long>(cartesian_->current_id()), zone);
    else
      std::snprintf(text.data(), text.size(), "accepted: next after move %llu, from its end",
                    static_cast<unsigned long long>(cartesian_->current_id()));
    return ack(c, AckCode::kAccepted, -1, zone, 0, text.data());
  }
  planner_.reset();
  motion_ = jog ? MotionState::kJogging : MotionState::kMoving;
  motion_command_ = c.id;
  if (jog) {
    jog_speed_scale_ = scale;
    renew_jog(now_ns);
  }
  disable_after_stop_ = false;
  return ack(c, AckCode::kAccepted);
}

void Controller::step_cartesian(std::int64_t now_ns) {
  if (motion_ == MotionState::kIdle) {  // a fault took the motion away: hold the setpoint
    cartesian_->clear();
    return;
  }
  if (motion_ == MotionState::kJogging && now_ns > jog_deadline_ns_) {
    // Deadman: the client stopped renewing its jog (gone, or let go): the twist to zero.
    start_path_stop(false);
    enter(ControllerState::kStopping, now_ns);
  }
  if (path_stopping_) cartesian_->stop();
  cart::FollowOutput o;
  const cart::FollowResult r = cartesian_->step(config_.period, o);
  // A queued move a stop ended before its target (dropped, or stopped in the blend).
  if (const std::uint64_t dropped = cartesian_->take_dropped())
    motion_ended(now_ns, dropped, EventKind::kMotionStopped);
  if (const std::uint64_t ended = cartesian_->take_finished()) {
    // A move blended into (or followed by) the next one: its end, then the next one's motion.
    motion_finished(now_ns, ended);
    motion_command_ = cartesian_->current_id();
  }
  if (r == cart::FollowResult::kBrakeJoints) {
    // A jog at a joint's range (or where the IK lost its pose): each joint brakes from where
    // the jog has it, at its own limits, as a joint jog does.
    brake_joints_from(o, jog_speed_scale_, now_ns);
    return;
  }
  if (r == cart::FollowResult::kFailed) {
    // The path was checked when planned; losing it here leaves no path to stop on.
    cartesian_->clear();
    fault({safety::FaultKind::kPlanner, o.ik.joint, static_cast<double>(o.ik.result)}, now_ns);
    fault_stop_ = FaultStop::kDrives;
    path_stopping_ = false;
    motion_ = MotionState::kIdle;
    return;
  }
  const int n = config_.robot.nq;
  take_setpoint(o);
  input_.target_velocity.fill(0.0);
  input_.target_acceleration.fill(0.0);
  input_.control_interface = control::planner::ControlInterface::kPosition;
  input_.waypoint_count = 0;
  output_.time = cartesian_->time();
  output_.duration = cartesian_->path().duration;
  if (r == cart::FollowResult::kMoving) return;
  cartesian_->clear();
  if (r == cart::FollowResult::kStopped || path_stopping_) {
    stopped_on_path(now_ns);
    return;
  }
  setpoint_.velocity.setZero(n);
  setpoint_.acceleration.setZero(n);
  input_.current_velocity.fill(0.0);
  input_.current_acceleration.fill(0.0);
  motion_ = MotionState::kIdle;
  motion_finished(now_ns, motion_command_);
}

void Controller::brake_joints_from(const cart::FollowOutput& o, double scale,
                                   std::int64_t now_ns) {
  cartesian_->clear();
  take_setpoint(o);
  set_limits(input_, scale);
  input_.synchronization = control::planner::Synchronization::kNone;
  planner_.reset();
  path_stopping_ = false;
  if (motion_ == MotionState::kIdle) motion_ = MotionState::kJogging;
  start_velocity_stop();
  if (state_ == ControllerState::kActive) enter(ControllerState::kStopping, now_ns);
}

const Controller::PlannedMove* Controller::usable_plan(const Command& c, double scale,
                                                        bool next) const {
  if (!c.planned || planned_.id != c.id || planned_.scale != scale) return nullptr;
  const PlannedMove& p = planned_;
  if (next) {
    const bool same_end = cartesian_->current_id() == p.after && p.after != 0 &&
                          p.q_start == cartesian_->path().q_end;
    return same_end ? &p : nullptr;
  }
  return p.after == 0 && p.q_start == setpoint_.position ? &p : nullptr;
}

void Controller::take_setpoint(const cart::FollowOutput& o) {
  setpoint_.position = o.q;
  setpoint_.velocity = o.qd;
  setpoint_.acceleration = o.qdd;
  // The planner's state follows the Cartesian motion, so joint motion after it starts here.
  for (int j = 0; j < config_.robot.nq; ++j) {
    const auto k = static_cast<std::size_t>(j);
    input_.current_position[k] = input_.target_position[k] = o.q[j];
    input_.current_velocity[k] = o.qd[j];
    input_.current_acceleration[k] = o.qdd[j];
  }
}

}  // namespace jointd::daemon
