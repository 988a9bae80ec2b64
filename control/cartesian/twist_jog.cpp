#include "control/cartesian/twist_jog.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "kinematics/forward_kinematics.hpp"

namespace jointd::control::cartesian {
namespace {

// One part of the twist (the point's velocity or the angular velocity) one cycle towards its
// target with acceleration ≤ A and jerk ≤ J: the acceleration wanted points at the target and
// is no more than √(2 J |e|), from which it can ramp down to zero just as the error e closes.
void ramp(Eigen::Ref<Eigen::Vector3d> v, Eigen::Ref<Eigen::Vector3d> a,
          const Eigen::Vector3d& target, double A, double J, double dt) {
  const Eigen::Vector3d e = target - v;
  const double en = e.norm();
  Eigen::Vector3d wanted = Eigen::Vector3d::Zero();
  if (en > 0.0) wanted = e / en * std::min(A, std::sqrt(2.0 * J * en));
  Eigen::Vector3d da = wanted - a;
  const double step = J * dt;
  if (da.norm() > step) da *= step / da.norm();
  a += da;
  const Eigen::Vector3d next = v + a * dt;
  if (en == 0.0 || (target - next).dot(e) <= 0.0) {  // reached or passed: on it, at rest
    v = target;
    a.setZero();
    return;
  }
  v = next;
}

}  // namespace

void start_twist_jog(const kin::Model& model, const ArmIk& ik, const VectorJ& q,
                     JogScratch& scratch, TwistJogState& state) {
  state.reference = kin::tool_pose(model, scratch.data, q);
  state.q = q;
  state.qd = VectorJ::Zero(model.nq);
  state.branch = branch_of(model, scratch.data, ik, q, scratch.ik);
  state.twist.setZero();
  state.twist_rate.setZero();
  state.stopping = false;
}

JogStep twist_jog_step(const kin::Model& model, const ArmIk& ik, const CartesianLimits& tool,
                       const JointRateLimits& joints, double dt, TwistJogState& state,
                       JogScratch& scratch, JogOutput& out) {
  const int n = model.nq;
  // The target in the base frame; a tool-frame twist turns with the tool.
  Vector6 target = Vector6::Zero();
  if (!state.stopping) {
    target = state.target;
    if (state.frame == TwistFrame::kTool) {
      target.head<3>() = state.reference.R * state.target.head<3>();
      target.tail<3>() = state.reference.R * state.target.tail<3>();
    }
  }
  if (ik.position_only) target.tail<3>().setZero();
  const Vector6 before = state.twist;
  Vector6 twist = state.twist;
  ramp(twist.head<3>(), state.twist_rate.head<3>(), target.head<3>(), tool.acceleration, tool.jerk,
       dt);
  ramp(twist.tail<3>(), state.twist_rate.tail<3>(), target.tail<3>(), tool.angular_acceleration,
       tool.angular_jerk, dt);

  // The largest share k ≤ 1 of the ramped twist that keeps every joint within 95 % of its speed
  // and within its acceleration from the last cycle's rates (the speed wins if both cannot):
  // first from the rates where the joints are, then again from those where the step lands
  // (near a singularity they grow along the way), stepping once more if they ask less.
  const auto share = [&](const VectorJ& rates, double at, double k, int& joint) {
    for (int j = 0; j < n; ++j) {
      const auto i = static_cast<std::size_t>(j);
      const double w = std::abs(rates[j]) / at;  // the rate at the whole twist
      if (w <= 0.0) continue;
      const double speed = kJointLimitShare * joints.velocity[i] / w;
      const double accel =
          (std::copysign(1.0, rates[j]) * state.qd[j] + joints.acceleration[i] * dt) / w;
      const double bound = std::min(speed, std::max(accel, 0.0));
      if (bound < k) {
        k = bound;
        joint = j;
      }
    }
    return std::clamp(k, 0.0, 1.0);
  };
  const Vector6 zero = Vector6::Zero();
  joint_rates(model, scratch.data, state.q, twist, zero, ik.rows, scratch.rates);
  out.limiting_joint = -1;
  double k = share(scratch.rates.d1, 1.0, 1.0, out.limiting_joint);
  const Pose from = state.reference;
  // One step of the reference by k × twist, the IK there, the rates there (in scratch.rates).
  const auto step_by = [&](double share_k) {
    const Vector6 t = twist * share_k;
    state.reference = from;
    state.reference.p += t.head<3>() * dt;
    const Eigen::Vector3d turn = t.tail<3>() * dt;
    if (turn.norm() > 0.0)
      state.reference.R = Eigen::AngleAxisd(turn.norm(), turn / turn.norm()).toRotationMatrix() *
                          state.reference.R;
    out.q = state.q;
    out.ik = solve_near(model, scratch.data, ik, state.branch, state.reference, out.q, scratch.ik);
    for (int j = 0; j < n && out.ik.result == Result::kOk; ++j) {
      // A solution that jumps (the wrist turning over at a singularity) is no way to follow it.
      const double most = 1.5 * joints.velocity[static_cast<std::size_t>(j)] * dt + 1e-9;
      if (std::abs(out.q[j] - state.q[j]) > most) {
        out.ik.result = Result::kBranchChange;
        out.ik.joint = j;
      }
    }
    if (out.ik.result == Result::kOk)
      joint_rates(model, scratch.data, out.q, t, zero, ik.rows, scratch.rates);
    return out.ik.result == Result::kOk;
  };
  bool ok = step_by(k);
  if (ok && k > 0.0) {
    const double again = share(scratch.rates.d1, k, k, out.limiting_joint);
    if (again < k) {
      k = again;
      ok = step_by(k);
    }
  }
  out.scale = k;
  if (!ok) {
    state.reference = from;
    out.q = state.q;
    out.qd = state.qd;
    out.qdd = VectorJ::Zero(n);
    return JogStep::kFailed;
  }
  if (k < 1.0) {
    twist *= k;
    // The ramp goes on from what was done, not from what was wanted.
    state.twist_rate = (twist - before) / dt;
  }
  if (ik.position_only) state.reference.R = kin::tool_pose(model, scratch.data, out.q).R;
  out.qd = scratch.rates.d1;
  out.qdd = (out.qd - state.qd) / dt;
  state.q = out.q;
  state.qd = out.qd;
  state.twist = twist;
  if (state.stopping && twist.isZero(0.0) && state.twist_rate.isZero(0.0)) {
    out.qd.setZero(n);
    state.qd.setZero(n);
    return JogStep::kStopped;
  }
  return JogStep::kMoving;
}

}  // namespace jointd::control::cartesian
