#include "daemon/cartesian_motion.hpp"

#include <algorithm>

#include "control/planner/stop_distance.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "kinematics/joint_limits.hpp"

namespace jointd::daemon {

using namespace protocol;

namespace cart = control::cartesian;

CartesianMotion::CartesianMotion(const kin::Model& model)
    : model_(model), planner_(model), follow_(model), jog_scratch_(model) {}

cart::Refusal CartesianMotion::start(const Command& c, const VectorJ& q, double scale) {
  const cart::Refusal refused = planner_.plan_from(c, q, scale, paths_[0]);
  if (refused.ok()) begin(c);
  return refused;
}

void CartesianMotion::start_planned(const Command& c, const cart::PlannedPath& path) {
  paths_[0] = path;
  begin(c);
}

void CartesianMotion::begin(const Command& c) {
  cur_ = 0;
  cart::start_follow(paths_[0], states_[0]);
  active_ = true;
  jogging_ = has_next_ = next_started_ = false;
  current_id_ = c.id;
  blend_radius_ = c.cartesian.blend_radius;
}

bool CartesianMotion::can_queue() const {
  return active_ && !jogging_ && !has_next_ && !states_[cur_].stopping;
}

cart::Refusal CartesianMotion::queue(const Command& c, double scale) {
  Blend blend;
  const cart::Refusal refused = planner_.plan_after(c, paths_[cur_], blend_radius_,
                                                    states_[cur_].time, scale, paths_[1 - cur_],
                                                    blend);
  if (refused.ok()) enqueue(c, blend);
  return refused;
}

void CartesianMotion::queue_planned(const Command& c, const cart::PlannedPath& path,
                                    const Blend& blend) {
  paths_[1 - cur_] = path;
  Blend b = blend;
  if (b.at <= states_[cur_].time) b = {paths_[cur_].duration, 0.0};  // past the zone meanwhile
  enqueue(c, b);
}

void CartesianMotion::enqueue(const Command& c, const Blend& blend) {
  blend_at_ = blend.at;
  blend_used_ = blend.radius;
  has_next_ = true;
  next_started_ = false;
  next_id_ = c.id;
  next_blend_radius_ = c.cartesian.blend_radius;
}

void CartesianMotion::stop() {
  states_[0].stopping = states_[1].stopping = jog_state_.stopping = true;
  if (has_next_ && !next_started_) {  // the next move never starts
    has_next_ = false;
    dropped_id_ = next_id_;
  }
}

bool CartesianMotion::same_jog(const Command& c, double scale) const {
  return jogging() && !jog_state_.stopping && c.cartesian == jog_command_.cartesian &&
         scale == jog_scale_;
}

cart::Refusal CartesianMotion::jog(const Command& c, const VectorJ& q, double scale) {
  cart::CartesianLimits tool;
  cart::JointRateLimits joints;
  cart::Refusal refused = cartesian_limits(model_, c, scale, tool, joints);
  const Pose here = kin::tool_pose(model_, jog_scratch_.data, jogging() ? jog_state_.q : q);
  refused.position = here.p;
  if (!refused.ok()) return refused;
  const std::array<double, 6>& w = c.cartesian.twist;
  const double v = Eigen::Vector3d(w[0], w[1], w[2]).norm();
  const double omega = Eigen::Vector3d(w[3], w[4], w[5]).norm();
  if (planner_.ik().position_only && omega > 0) {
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
      refused = cart::tool_limit_refusal(a.key, a.asked, a.limit);
      refused.position = here.p;
      return refused;
    }
  if (!jogging()) {
    has_next_ = next_started_ = false;
    cart::start_twist_jog(model_, planner_.ik(), q, jog_scratch_, jog_state_);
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
    return cart::follow_step(model_, planner_.ik(), paths_[cur_], dt, states_[cur_], follow_, out);
  }
  jog_time_ += dt;
  const cart::JogStep r =
      cart::twist_jog_step(model_, planner_.ik(), jog_tool_, jog_joints_, dt, jog_state_, jog_scratch_,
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
  if (!next_started_) return cart::follow_step(model_, planner_.ik(), a, dt, sa, follow_, out);
  cart::FollowOutput ob;
  const cart::FollowResult ra = cart::advance_path(a, dt, sa, out);
  const cart::FollowResult rb = cart::advance_path(b, dt, sb, ob);
  cart::PathMotion ma, mb, m;
  cart::path_motion(a.segment, out.s, out.sd, out.sdd, follow_.point, ma);
  cart::path_motion(b.segment, ob.s, ob.sd, ob.sdd, follow_.point, mb);
  cart::compose(ma, mb, b.segment.start, m);
  out.pose = m.pose;
  out.q = sa.q;
  out.ik = cart::solve_near(model_, follow_.data, planner_.ik(), a.branch, m.pose, out.q, follow_.ik);
  if (out.ik.result != cart::Result::kOk) return cart::FollowResult::kFailed;
  // With x1 = ẋ and x2 = ẍ the rates are q̇ and q̈ themselves (ṡ = 1).
  cart::joint_rates(model_, follow_.data, out.q, m.xd, m.xdd, planner_.ik().rows, follow_.rates);
  out.qd = follow_.rates.d1;
  out.qdd = follow_.rates.d2;
  sa.q = sb.q = out.q;
  if (ra == cart::FollowResult::kMoving) return cart::FollowResult::kMoving;
  if (ra == cart::FollowResult::kStopped && rb == cart::FollowResult::kStopped) {
    has_next_ = false;
    dropped_id_ = next_id_;  // stopped in the blend: the next move ends there too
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
