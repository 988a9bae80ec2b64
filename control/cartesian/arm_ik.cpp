#include "control/cartesian/arm_ik.hpp"

#include <cmath>

#include "kinematics/forward_kinematics.hpp"
#include "kinematics/ik_numeric.hpp"
#include "kinematics/joint_limits.hpp"

namespace jointd::control::cartesian {

ArmIk make_arm_ik(const kin::Model& model) {
  ArmIk ik;
  ik.puma = kin::puma560_geometry(model);
  ik.yg1 = kin::yg1_geometry(model);
  ik.position_only = model.nq < 6;
  ik.rows = ik.yg1 ? RateRows::kPointWristHeld : ik.position_only ? RateRows::kPoint : RateRows::kPose;
  ik.unlimited = model;
  for (kin::Joint& j : ik.unlimited.joints) {
    j.limits.position_min = -1e3;
    j.limits.position_max = 1e3;
  }
  ik.unlimited.coupled_limits.clear();
  return ik;
}

kin::IkFlags branch_of(const kin::Model& model, kin::Data& data, const ArmIk& ik, const VectorJ& q,
                        kin::IkSolutions& s) {
  if (!ik.puma) return {};
  const Pose T = kin::tool_pose(model, data, q);
  kin::puma560_ik(model, *ik.puma, T, &q, s);
  return s.count > 0 ? s.flags[0] : kin::IkFlags{};
}

IkStep solve_near(const kin::Model& model, kin::Data& data, const ArmIk& ik,
                  const kin::IkFlags& branch, const Pose& target, VectorJ& q,
                  kin::IkSolutions& s) {
  IkStep step;
  if (ik.puma) {
    kin::puma560_ik(model, *ik.puma, target, &q, s);
    if (s.result == kin::IkResult::kInvalidInput) {
      step.result = Result::kInvalidInput;
      return step;
    }
    // Nearest the previous joints first: the first in the move's arm and elbow branch is the
    // continuous one (the wrist flag turns over by itself through a wrist singularity).
    for (int i = 0; i < s.count; ++i) {
      const kin::IkFlags& f = s.flags[static_cast<std::size_t>(i)];
      if (f.arm == branch.arm && f.elbow == branch.elbow) {
        q = s.q[static_cast<std::size_t>(i)];
        return step;
      }
    }
    // None in the branch: where would it be without the limits?
    const bool others = s.count > 0;
    kin::puma560_ik(ik.unlimited, *ik.puma, target, &q, s);
    for (int i = 0; i < s.count; ++i) {
      const kin::IkFlags& f = s.flags[static_cast<std::size_t>(i)];
      if (f.arm != branch.arm || f.elbow != branch.elbow) continue;
      VectorJ wanted = s.q[static_cast<std::size_t>(i)];
      if (!kin::wrap_into_limits(model, wanted, &q) ||
          kin::first_joint_outside_limits(model, wanted) >= 0) {
        step.result = Result::kJointLimit;
        step.joint = kin::first_joint_outside_limits(model, wanted);
      } else {
        step.result = Result::kCoupledLimit;
        step.joint = kin::first_coupled_limit_violated(model, wanted);
      }
      return step;
    }
    step.result = others ? Result::kBranchChange : Result::kUnreachable;
    step.other_branch = others;
    return step;
  }
  if (ik.yg1) {
    // The wrist held: the orientation the previous joints' pitch and roll give in the arm's
    // plane through the target point (the waist turned to it, the nearer of its two ways).
    const Eigen::Vector3d p = model.base.R.transpose() * (target.p - model.base.p);
    VectorJ held = q;
    if (std::hypot(p.x(), p.y()) > 1e-12) {
      const double waist = std::atan2(-p.x(), p.y()) + M_PI / 2 - ik.yg1->waist_offset;
      const double turn = std::remainder(waist - q[0], M_PI);  // the arm either way round
      held[0] = q[0] + turn;
    }
    Pose wanted = target;
    wanted.R = kin::tool_pose(model, data, held).R;
    kin::yg1_ik(model, *ik.yg1, wanted, &q, s, 1e-9);
    if (s.count > 0) {
      q = s.q[0];  // nearest the previous joints
      return step;
    }
    step.result = s.result == kin::IkResult::kOutsideJointLimits ? Result::kJointLimit
                                                                  : Result::kUnreachable;
    step.joint = s.result == kin::IkResult::kOutsideJointLimits ? s.limiting_joint : -1;
    return step;
  }
  kin::NumericIkOptions o;
  o.position_only = ik.position_only;
  o.max_iterations = ik.numeric_iterations;
  o.position_tolerance = 1e-9;
  o.orientation_tolerance = 1e-9;
  const kin::NumericIkReport r = kin::numeric_ik(model, data, target, q, o);
  if (r.status == kin::NumericIkStatus::kInvalidInput) {
    step.result = Result::kInvalidInput;
  } else if (r.status != kin::NumericIkStatus::kConverged) {
    step.result = r.at_limit ? Result::kJointLimit : Result::kUnreachable;
    if (r.at_limit) step.joint = kin::first_joint_outside_limits(model, q, 1e-9);
    if (r.at_limit && step.joint < 0) {
      // The solver stopped on a bound: name the joint standing on it.
      for (int j = 0; j < model.nq && step.joint < 0; ++j) {
        const kin::JointLimits& l = model.joints[static_cast<std::size_t>(j)].limits;
        if (q[j] <= l.position_min + 1e-9 || q[j] >= l.position_max - 1e-9) step.joint = j;
      }
    }
  } else if (const int k = kin::first_coupled_limit_violated(model, q, 1e-9); k >= 0) {
    step.result = Result::kCoupledLimit;
    step.joint = k;
  }
  return step;
}

}  // namespace jointd::control::cartesian
