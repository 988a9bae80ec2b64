#include "daemon/cartesian_motion.hpp"

#include "kinematics/euler.hpp"
#include "kinematics/forward_kinematics.hpp"

namespace jointd::daemon {

namespace cart = control::cartesian;

namespace {

Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// The command's end orientation in the world: its rpy (base frame), or the start's.
Eigen::Matrix3d end_rotation(const kin::Model& model, const CartesianTarget& t,
                             const Eigen::Matrix3d& start) {
  if (!t.has_rpy) return start;
  // ROS / URDF rpy = (roll about x, pitch about y, yaw about z), R = Rz(yaw)·Ry(pitch)·Rx(roll).
  const kin::RollPitchYaw e{t.rpy[2], t.rpy[1], t.rpy[0]};
  return model.base.R * kin::rotation_from_rpy(e);
}

}  // namespace

cart::Result cartesian_segment(const kin::Model& model, const Command& c, const Pose& start,
                               cart::Segment& out) {
  const CartesianTarget& t = c.cartesian;
  const auto world = [&](const std::array<double, 3>& p) -> Eigen::Vector3d {
    return model.base.R * vec(p) + model.base.p;
  };
  const cart::Orientation o =
      t.orientation_follows_path ? cart::Orientation::kFollowPath : cart::Orientation::kInterpolated;
  Pose end;
  end.p = world(t.xyz);
  end.R = end_rotation(model, t, start.R);
  if (c.kind == CommandKind::kMoveLinear) return cart::make_line(start, end, out);
  if (t.has_via) return cart::make_arc_via(start, world(t.via), end, o, out);
  return cart::make_arc_centre(start, world(t.centre), model.base.R * vec(t.axis), t.angle, end.R,
                               o, out);
}

CartesianMotion::CartesianMotion(const kin::Model& model)
    : model_(model), ik_(cart::make_arm_ik(model)), plan_(model), follow_(model) {}

cart::Refusal CartesianMotion::start(const Command& c, const VectorJ& q) {
  const Pose start = kin::tool_pose(model_, plan_.data, q);
  cart::Segment segment;
  cart::Refusal refused;
  refused.result = cartesian_segment(model_, c, start, segment);
  if (!refused.ok()) {
    refused.position = start.p;
    return refused;
  }
  cart::JointRateLimits joints;
  joints.dofs = model_.nq;
  for (int j = 0; j < model_.nq; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const kin::JointLimits& l = model_.joints[k].limits;
    joints.velocity[k] = l.velocity * c.speed_scale;
    joints.acceleration[k] = l.acceleration * c.speed_scale;
    joints.jerk[k] = l.jerk * c.speed_scale;
  }
  cart::CartesianLimits limits;
  static_cast<kin::ToolLimits&>(limits) = model_.tool_limits;
  const CartesianTarget& t = c.cartesian;
  // A command may ask less than the tool's limits, never more.
  const struct {
    double asked;
    double* limit;
    cart::ToolLimitKey key;
  } asks[] = {{t.max_speed, &limits.speed, cart::kToolSpeed},
              {t.max_acceleration, &limits.acceleration, cart::kToolAcceleration},
              {t.max_jerk, &limits.jerk, cart::kToolJerk}};
  for (const auto& a : asks) {
    if (!(a.asked > 0)) continue;
    if (a.asked > *a.limit) {
      refused.result = cart::Result::kToolLimit;
      refused.joint = a.key;
      refused.value = a.asked;
      refused.limit = *a.limit;
      refused.position = start.p;
      return refused;
    }
    *a.limit = a.asked;
  }
  limits.speed *= c.speed_scale;
  limits.acceleration *= c.speed_scale;
  limits.jerk *= c.speed_scale;
  limits.angular_speed *= c.speed_scale;
  limits.angular_acceleration *= c.speed_scale;
  limits.angular_jerk *= c.speed_scale;
  limits.trapezoid = t.trapezoid;
  refused = cart::plan_path(model_, ik_, segment, q, joints, limits, plan_, path_);
  if (!refused.ok()) return refused;
  cart::start_follow(path_, state_);
  active_ = true;
  return refused;
}

cart::FollowResult CartesianMotion::step(double dt, cart::FollowOutput& out) {
  return cart::follow_step(model_, ik_, path_, dt, state_, follow_, out);
}

}  // namespace jointd::daemon
