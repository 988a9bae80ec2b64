#include "daemon/cartesian_motion.hpp"

#include "kinematics/euler.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "control/planner/stop_distance.hpp"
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

cart::Refusal CartesianMotion::start(const Command& c, const VectorJ& q, double scale) {
  const Pose start = kin::tool_pose(model_, plan_.data, q);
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
  refused = cart::plan_path(model_, ik_, segment, q, joints, limits, plan_, path_);
  if (!refused.ok()) return refused;
  cart::start_follow(path_, state_);
  active_ = true;
  jogging_ = false;
  return refused;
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
  if (!jogging_) return cart::follow_step(model_, ik_, path_, dt, state_, follow_, out);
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

}  // namespace jointd::daemon
