#include "daemon/cartesian_motion.hpp"

#include <algorithm>

#include "control/planner/stop_distance.hpp"
#include "kinematics/euler.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "kinematics/joint_limits.hpp"

namespace jointd::daemon {

namespace cart = control::cartesian;

namespace {

Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// The command's end orientation in the world: its rpy (in the frame `frame`), or the start's.
Eigen::Matrix3d end_rotation(const Eigen::Matrix3d& frame, const CartesianTarget& t,
                             const Eigen::Matrix3d& start) {
  if (!t.has_rpy) return start;
  // ROS / URDF rpy = (roll about x, pitch about y, yaw about z), R = Rz(yaw)·Ry(pitch)·Rx(roll).
  const kin::RollPitchYaw e{t.rpy[2], t.rpy[1], t.rpy[0]};
  return frame * kin::rotation_from_rpy(e);
}

// The tool's limits for c (the robot file's, or less where the command asks less) and the
// joints', all × scale. Asking more than the file's is refused.
cart::Refusal limits_for(const kin::Model& model, const Command& c, double scale,
                         cart::CartesianLimits& tool, cart::JointRateLimits& joints) {
  cart::Refusal refused;
  joints.dofs = model.nq;
  for (int j = 0; j < model.nq; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const kin::JointLimits& l = model.joints[k].limits;
    joints.velocity[k] = l.velocity * scale;
    joints.acceleration[k] = l.acceleration * scale;
    joints.jerk[k] = l.jerk * scale;
  }
  tool = cart::CartesianLimits{};
  static_cast<kin::ToolLimits&>(tool) = model.tool_limits;
  const CartesianTarget& t = c.cartesian;
  const struct {
    double asked;
    double* limit;
    cart::ToolLimitKey key;
  } asks[] = {{t.max_speed, &tool.speed, cart::kToolSpeed},
              {t.max_acceleration, &tool.acceleration, cart::kToolAcceleration},
              {t.max_jerk, &tool.jerk, cart::kToolJerk}};
  for (const auto& a : asks) {
    if (!(a.asked > 0)) continue;
    if (a.asked > *a.limit) {
      refused.result = cart::Result::kToolLimit;
      refused.joint = a.key;
      refused.value = a.asked;
      refused.limit = *a.limit;
      return refused;
    }
    *a.limit = a.asked;
  }
  tool.speed *= scale;
  tool.acceleration *= scale;
  tool.jerk *= scale;
  tool.angular_speed *= scale;
  tool.angular_acceleration *= scale;
  tool.angular_jerk *= scale;
  tool.trapezoid = t.trapezoid;
  return refused;
}

}  // namespace

cart::Result cartesian_segment(const kin::Model& model, const Command& c, const Pose& start,
                               cart::Segment& out) {
  const CartesianTarget& t = c.cartesian;
  // The command's numbers in the world: from the base frame, or from the tool's at the start.
  const bool tool = t.frame == CartesianFrame::kTool;
  const Eigen::Matrix3d& R = tool ? start.R : model.base.R;
  const Eigen::Vector3d& origin = tool ? start.p : model.base.p;
  const auto world = [&](const std::array<double, 3>& p) -> Eigen::Vector3d {
    return R * vec(p) + origin;
  };
  const cart::Orientation o =
      t.orientation_follows_path ? cart::Orientation::kFollowPath : cart::Orientation::kInterpolated;
  Pose end;
  end.p = world(t.xyz);
  end.R = end_rotation(R, t, start.R);
  if (c.kind == CommandKind::kMoveLinear) return cart::make_line(start, end, out);
  if (t.has_via) return cart::make_arc_via(start, world(t.via), end, o, out);
  return cart::make_arc_centre(start, world(t.centre), R * vec(t.axis), t.angle, end.R, o, out);
}

CartesianMotion::CartesianMotion(const kin::Model& model)
    : model_(model),
      ik_(cart::make_arm_ik(model)),
      plan_(model),
      follow_(model),
      jog_scratch_(model) {}

cart::Refusal CartesianMotion::plan(const Command& c, const Pose& start, const VectorJ& q,
                                    double scale, cart::PlannedPath& out) {
  cart::Segment segment;
  cart::Refusal refused;
  refused.result = cartesian_segment(model_, c, start, segment);
  cart::CartesianLimits limits;
  cart::JointRateLimits joints;
  if (refused.ok()) refused = limits_for(model_, c, scale, limits, joints);
  if (!refused.ok()) {
    refused.position = start.p;
    return refused;
  }
  limit_joints_ = joints;
  return cart::plan_path(model_, ik_, segment, q, joints, limits, plan_, out);
}

cart::Refusal CartesianMotion::start(const Command& c, const VectorJ& q, double scale) {
  const Pose start = kin::tool_pose(model_, plan_.data, q);
  cur_ = 0;
  const cart::Refusal refused = plan(c, start, q, scale, paths_[0]);
  if (!refused.ok()) return refused;
  cart::start_follow(paths_[0], states_[0]);
  active_ = true;
  jogging_ = has_next_ = next_started_ = false;
  current_id_ = c.id;
  blend_radius_ = c.cartesian.blend_radius;
  return refused;
}

bool CartesianMotion::can_queue() const {
  return active_ && !jogging_ && !has_next_ && !states_[cur_].stopping;
}

cart::Refusal CartesianMotion::queue(const Command& c, double scale) {
  const cart::PlannedPath& a = paths_[cur_];
  cart::PlannedPath& b = paths_[1 - cur_];
  const cart::JointRateLimits running = limit_joints_;
  const cart::Refusal refused = plan(c, a.segment.end, a.q_end, scale, b);
  if (!refused.ok()) {
    limit_joints_ = running;
    return refused;
  }
  // The zone: at most half of either segment, halved until the joints keep their limits
  // through the overlap; none if the running move is already past it.
  double r = std::min({blend_radius_, 0.5 * a.segment.length, 0.5 * b.segment.length});
  blend_at_ = a.duration;
  blend_used_ = 0.0;
  for (int k = 0; k < 4 && r > 0.0; ++k, r *= 0.5) {
    const double t = cart::time_to_go(a, r);
    if (t <= states_[cur_].time) break;
    if (blend_within_limits(a, b, t)) {
      blend_at_ = t;
      blend_used_ = r;
      break;
    }
  }
  limit_joints_ = running;
  has_next_ = true;
  next_started_ = false;
  next_id_ = c.id;
  next_blend_radius_ = c.cartesian.blend_radius;
  return refused;
}

bool CartesianMotion::blend_within_limits(const cart::PlannedPath& a, const cart::PlannedPath& b,
                                          double t) {
  constexpr int kSamples = 24;
  VectorJ q = a.q_end;
  cart::PathMotion ma, mb, m;
  control::planner::JointArray s{}, sd{}, sdd{}, jerk{};
  const auto at = [&](const cart::PlannedPath& path, double time, cart::PathMotion& pm) {
    path.trajectory.at_time(std::min(time, path.duration), s, sd, sdd, jerk);
    if (time >= path.duration) sd[0] = sdd[0] = 0.0;
    cart::path_motion(path.segment, s[0], sd[0], sdd[0], follow_.point, pm);
  };
  const double overlap = a.duration - t;
  for (int i = 0; i <= kSamples; ++i) {
    const double dt = overlap * i / kSamples;
    at(a, t + dt, ma);
    at(b, dt, mb);
    cart::compose(ma, mb, b.segment.start, m);
    if (cart::solve_near(model_, plan_.data, ik_, a.branch, m.pose, q, plan_.ik).result !=
        cart::Result::kOk)
      return false;
    cart::joint_rates(model_, plan_.data, q, m.xd, m.xdd, ik_.position_only, plan_.rates);
    for (int j = 0; j < model_.nq; ++j) {
      const auto k = static_cast<std::size_t>(j);
      if (std::abs(plan_.rates.d1[j]) > limit_joints_.velocity[k] ||
          std::abs(plan_.rates.d2[j]) > limit_joints_.acceleration[k])
        return false;
    }
  }
  return true;
}

void CartesianMotion::stop() {
  states_[0].stopping = states_[1].stopping = jog_state_.stopping = true;
  if (has_next_ && !next_started_) has_next_ = false;  // the next move never starts
}

bool CartesianMotion::same_jog(const Command& c, double scale) const {
  return jogging() && !jog_state_.stopping && c.cartesian == jog_command_.cartesian &&
         scale == jog_scale_;
}

cart::Refusal CartesianMotion::jog(const Command& c, const VectorJ& q, double scale) {
  cart::CartesianLimits tool;
  cart::JointRateLimits joints;
  cart::Refusal refused = limits_for(model_, c, scale, tool, joints);
  const Pose here = kin::tool_pose(model_, plan_.data, jogging() ? jog_state_.q : q);
  refused.position = here.p;
  if (!refused.ok()) return refused;
  const std::array<double, 6>& w = c.cartesian.twist;
  const double v = Eigen::Vector3d(w[0], w[1], w[2]).norm();
  const double omega = Eigen::Vector3d(w[3], w[4], w[5]).norm();
  if (ik_.position_only && omega > 0) {
    refused.result = cart::Result::kPositionOnly;
    return refused;
  }
  // The file's speeds bound the twist asked (before the speed scale, which slows it).
  const struct {
    double asked, limit;
    cart::ToolLimitKey key;
  } asks[] = {{v, model_.tool_limits.speed, cart::kJogSpeed},
              {omega, model_.tool_limits.angular_speed, cart::kJogAngularSpeed}};
  for (const auto& a : asks)
    if (a.asked > a.limit) {
      refused.result = cart::Result::kToolLimit;
      refused.joint = a.key;
      refused.value = a.asked;
      refused.limit = a.limit;
      return refused;
    }
  if (!jogging()) {
    has_next_ = next_started_ = false;
    cart::start_twist_jog(model_, ik_, q, jog_scratch_, jog_state_);
    jog_time_ = 0.0;
  }
  for (int k = 0; k < 6; ++k) jog_state_.target[k] = w[static_cast<std::size_t>(k)] * scale;
  jog_state_.frame = c.cartesian.frame == CartesianFrame::kTool ? cart::TwistFrame::kTool
                                                                : cart::TwistFrame::kBase;
  jog_state_.stopping = false;
  jog_tool_ = tool;
  jog_joints_ = joints;
  jog_command_ = c;
  jog_scale_ = scale;
  active_ = jogging_ = true;
  return refused;
}

cart::FollowResult CartesianMotion::step(double dt, cart::FollowOutput& out) {
  if (!jogging_) {
    if (has_next_) return step_blended(dt, out);
    return cart::follow_step(model_, ik_, paths_[cur_], dt, states_[cur_], follow_, out);
  }
  jog_time_ += dt;
  const cart::JogStep r =
      cart::twist_jog_step(model_, ik_, jog_tool_, jog_joints_, dt, jog_state_, jog_scratch_,
                           jog_out_);
  out.q = jog_out_.q;
  out.qd = jog_out_.qd;
  out.qdd = jog_out_.qdd;
  out.ik = jog_out_.ik;
  if (r == cart::JogStep::kFailed) return cart::FollowResult::kBrakeJoints;
  if (r == cart::JogStep::kStopped) return cart::FollowResult::kStopped;
  // Brake in time before a joint's range ends (or a coupled limit): the distance the joint
  // needs at its own limits, as a joint jog does; the joints then brake where they are.
  VectorJ ahead = out.q;
  for (int j = 0; j < model_.nq; ++j) {
    const auto k = static_cast<std::size_t>(j);
    ahead[j] += control::planner::stop_distance(out.qd[j], out.qdd[j], jog_joints_.acceleration[k],
                                                jog_joints_.jerk[k]);
  }
  if (kin::first_joint_outside_limits(model_, ahead) >= 0 ||
      kin::first_coupled_limit_violated(model_, ahead) >= 0) {
    out.ik.result = cart::Result::kJointLimit;
    out.ik.joint = kin::first_joint_outside_limits(model_, ahead);
    return cart::FollowResult::kBrakeJoints;
  }
  return cart::FollowResult::kMoving;
}

cart::FollowResult CartesianMotion::step_blended(double dt, cart::FollowOutput& out) {
  const cart::PlannedPath& a = paths_[cur_];
  const cart::PlannedPath& b = paths_[1 - cur_];
  cart::FollowState& sa = states_[cur_];
  cart::FollowState& sb = states_[1 - cur_];
  if (!next_started_ && sa.time + dt >= blend_at_ - 1e-9) {
    cart::start_follow(b, sb);
    sb.stopping = sa.stopping;
    next_started_ = true;
  }
  if (!next_started_) return cart::follow_step(model_, ik_, a, dt, sa, follow_, out);
  cart::FollowOutput ob;
  const cart::FollowResult ra = cart::advance_path(a, dt, sa, out);
  const cart::FollowResult rb = cart::advance_path(b, dt, sb, ob);
  cart::PathMotion ma, mb, m;
  cart::path_motion(a.segment, out.s, out.sd, out.sdd, follow_.point, ma);
  cart::path_motion(b.segment, ob.s, ob.sd, ob.sdd, follow_.point, mb);
  cart::compose(ma, mb, b.segment.start, m);
  out.pose = m.pose;
  out.q = sa.q;
  out.ik = cart::solve_near(model_, follow_.data, ik_, a.branch, m.pose, out.q, follow_.ik);
  if (out.ik.result != cart::Result::kOk) return cart::FollowResult::kFailed;
  // With x1 = ẋ and x2 = ẍ the rates are q̇ and q̈ themselves (ṡ = 1).
  cart::joint_rates(model_, follow_.data, out.q, m.xd, m.xdd, ik_.position_only, follow_.rates);
  out.qd = follow_.rates.d1;
  out.qdd = follow_.rates.d2;
  sa.q = sb.q = out.q;
  if (ra == cart::FollowResult::kMoving) return cart::FollowResult::kMoving;
  if (ra == cart::FollowResult::kStopped && rb == cart::FollowResult::kStopped) {
    has_next_ = false;
    return cart::FollowResult::kStopped;
  }
  if (ra == cart::FollowResult::kFinished) {
    // A is at its end: the sum is B alone from here, and B becomes the running move.
    finished_id_ = current_id_;
    cur_ = 1 - cur_;
    has_next_ = next_started_ = false;
    current_id_ = next_id_;
    blend_radius_ = next_blend_radius_;
    if (rb != cart::FollowResult::kMoving) return rb;
  }
  return cart::FollowResult::kMoving;
}

}  // namespace jointd::daemon
