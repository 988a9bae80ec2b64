#include "daemon/cartesian_planner.hpp"

#include <algorithm>

#include "kinematics/euler.hpp"
#include "kinematics/forward_kinematics.hpp"

namespace jointd::daemon {

using namespace protocol;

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

cart::Refusal cartesian_limits(const kin::Model& model, const Command& c, double scale,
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
    if (a.asked > *a.limit) return cart::tool_limit_refusal(a.key, a.asked, *a.limit);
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

CartesianPlanner::CartesianPlanner(const kin::Model& model)
    : model_(model), ik_(cart::make_arm_ik(model)), scratch_(model) {}

cart::Refusal CartesianPlanner::plan(const Command& c, const Pose& start, const VectorJ& q,
                                     double scale, cart::PlannedPath& out) {
  cart::Segment segment;
  cart::Refusal refused;
  refused.result = cartesian_segment(model_, c, start, segment);
  cart::CartesianLimits limits;
  cart::JointRateLimits joints;
  if (refused.ok()) refused = cartesian_limits(model_, c, scale, limits, joints);
  if (!refused.ok()) {
    refused.position = start.p;
    return refused;
  }
  return cart::plan_path(model_, ik_, segment, q, joints, limits, scratch_, out);
}

cart::Refusal CartesianPlanner::plan_from(const Command& c, const VectorJ& q, double scale,
                                          cart::PlannedPath& out) {
  return plan(c, kin::tool_pose(model_, scratch_.data, q), q, scale, out);
}

cart::Refusal CartesianPlanner::plan_after(const Command& c, const cart::PlannedPath& a,
                                           double radius, double now, double scale,
                                           cart::PlannedPath& out, Blend& blend_out) {
  const cart::Refusal refused = plan(c, a.segment.end, a.q_end, scale, out);
  if (refused.ok()) blend_out = blend(a, out, radius, now, scale);
  return refused;
}

Blend CartesianPlanner::blend(const cart::PlannedPath& a, const cart::PlannedPath& b,
                              double radius, double now, double scale) {
  Blend out;
  out.at = a.duration;
  double r = std::min({radius, 0.5 * a.segment.length, 0.5 * b.segment.length});
  for (int k = 0; k < 4 && r > 0.0; ++k, r *= 0.5) {
    const double t = cart::time_to_go(a, r);
    if (t <= now) break;
    if (within_limits(a, b, t, scale)) {
      out.at = t;
      out.radius = r;
      break;
    }
  }
  return out;
}

bool CartesianPlanner::within_limits(const cart::PlannedPath& a, const cart::PlannedPath& b,
                                     double t, double scale) {
  constexpr int kSamples = 24;
  VectorJ q = a.q_end;
  cart::PathMotion ma, mb, m;
  control::planner::JointArray s{}, sd{}, sdd{}, jerk{};
  const auto at = [&](const cart::PlannedPath& path, double time, cart::PathMotion& pm) {
    path.timing.at_time(std::min(time, path.duration), s, sd, sdd, jerk);
    if (time >= path.duration) sd[0] = sdd[0] = 0.0;
    cart::path_motion(path.segment, s[0], sd[0], sdd[0], point_, pm);
  };
  const double overlap = a.duration - t;
  for (int i = 0; i <= kSamples; ++i) {
    const double dt = overlap * i / kSamples;
    at(a, t + dt, ma);
    at(b, dt, mb);
    cart::compose(ma, mb, b.segment.start, m);
    if (cart::solve_near(model_, scratch_.data, ik_, a.branch, m.pose, q, scratch_.ik).result !=
        cart::Result::kOk)
      return false;
    cart::joint_rates(model_, scratch_.data, q, m.xd, m.xdd, ik_.rows, scratch_.rates);
    for (int j = 0; j < model_.nq; ++j) {
      const kin::JointLimits& l = model_.joints[static_cast<std::size_t>(j)].limits;
      if (std::abs(scratch_.rates.d1[j]) > l.velocity * scale ||
          std::abs(scratch_.rates.d2[j]) > l.acceleration * scale)
        return false;
    }
  }
  return true;
}

}  // namespace jointd::daemon
