// Inverse kinematics along a path: the arm's analytic solver (PUMA 560) keeping the branch the
// move started in (the solution nearest the previous cycle's joints among those with the same
// arm and elbow flags), or damped least squares from the previous joints (any other chain;
// position only below 6 joints — a 5-DOF arm cannot take every orientation).
#pragma once

#include <optional>

#include "control/cartesian/joint_rates.hpp"
#include "control/cartesian/result.hpp"
#include "kinematics/data.hpp"
#include "kinematics/ik_puma560.hpp"
#include "kinematics/ik_solution.hpp"
#include "kinematics/ik_yg1.hpp"

namespace jointd::control::cartesian {

struct ArmIk {
  std::optional<kin::Puma560Geometry> puma;
  // YG-1: its closed form, the tool point followed with the wrist's pitch q2 + q3 + q4 and roll
  // q5 held at the previous joints' (a 5-DOF arm cannot take every orientation).
  std::optional<kin::Yg1Geometry> yg1;
  bool position_only = false;  // fewer than 6 joints: the tool point only
  RateRows rows = RateRows::kPose;  // the rows the joints' rates follow (joint_rates.hpp)
  int numeric_iterations = 30;
  // The model without position or coupled limits: where the move's branch went when the
  // limited solver has none for it, to name the joint that excluded it.
  kin::Model unlimited;
};

ArmIk make_arm_ik(const kin::Model& model);

// The branch a pose q is in (analytic solvers; default flags otherwise).
kin::IkFlags branch_of(const kin::Model& model, kin::Data& data, const ArmIk& ik, const VectorJ& q,
                        kin::IkSolutions& scratch);

struct IkStep {
  Result result = Result::kOk;
  int joint = -1;  // kJointLimit: the joint; kCoupledLimit: the limit's index
  bool other_branch = false;  // kBranchChange: only other branches reach the pose
};

// q: in the previous joints (the seed), out the solution near them. Allocation-free.
IkStep solve_near(const kin::Model& model, kin::Data& data, const ArmIk& ik,
                  const kin::IkFlags& branch, const Pose& target, VectorJ& q,
                  kin::IkSolutions& scratch);

}  // namespace jointd::control::cartesian
