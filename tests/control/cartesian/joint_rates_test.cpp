// The joints' rates along a path through the Jacobian against finite differences of the IK
// solutions themselves: q' = dq/ds, q'' = d²q/ds².
#include "control/cartesian/joint_rates.hpp"

#include <gtest/gtest.h>

#include "control/cartesian/segment.hpp"
#include "kinematics/jacobian.hpp"
#include "tests/control/cartesian/cartesian_fixture.hpp"

namespace jointd::control::cartesian {
namespace {

void expect_rates_match_ik(const kin::Model& m, const Segment& g, const VectorJ& q0) {
  const ArmIk ik = make_arm_ik(m);
  kin::Data data(m);
  kin::IkSolutions scratch;
  const kin::IkFlags branch = branch_of(m, data, ik, q0, scratch);
  const auto solve = [&](double s, VectorJ& q) {
    PathPoint p;
    evaluate(g, s, p);
    ASSERT_EQ(solve_near(m, data, ik, branch, p.pose, q, scratch).result, Result::kOk);
  };
  const double h = 1e-4;
  for (double f : {0.2, 0.5, 0.8}) {
    const double s = f * g.length;
    VectorJ qa = q0, qb, qc;
    solve(s - h, qa);
    qb = qa;
    solve(s, qb);
    qc = qb;
    solve(s + h, qc);
    PathPoint p;
    evaluate(g, s, p);
    JointRates r;
    joint_rates(m, data, qb, p.d1, p.d2, ik.rows, r);
    const VectorJ d1 = (qc - qa) / (2 * h), d2 = (qc - 2 * qb + qa) / (h * h);
    EXPECT_LT((r.d1 - d1).cwiseAbs().maxCoeff(), 1e-5 * (1 + d1.cwiseAbs().maxCoeff())) << f;
    EXPECT_LT((r.d2 - d2).cwiseAbs().maxCoeff(), 1e-3 * (1 + d2.cwiseAbs().maxCoeff())) << f;
  }
}

TEST(JointRates, Puma560LineMatchesTheIkSolutions) {
  const kin::Model m = shipped_robot("puma560");
  const VectorJ q0 = joints({0.2, -0.5, 0.6, 0.1, 0.7, 0.2});
  const Pose a = fk(m, q0);
  Pose b = fk(m, joints({0.5, -0.3, 0.4, 0.4, 0.5, -0.2}));
  Segment g;
  ASSERT_EQ(make_line(a, b, g), Result::kOk);
  expect_rates_match_ik(m, g, q0);
}

TEST(JointRates, Puma560ArcTurningWithThePathMatchesTheIkSolutions) {
  const kin::Model m = shipped_robot("puma560");
  const VectorJ q0 = joints({0.2, -0.5, 0.6, 0.1, 0.7, 0.2});
  const Pose a = fk(m, q0);
  Segment g;
  ASSERT_EQ(make_arc_centre(a, a.p + Eigen::Vector3d(-0.1, 0.05, 0), {0, 0, 1}, 1.2, a.R,
                            Orientation::kFollowPath, g),
            Result::kOk);
  expect_rates_match_ik(m, g, q0);
}

// YG-1 (5 joints, its closed form): the rates are those of the closed-form solutions along the
// line, and those solutions hold the wrist's pitch q2 + q3 + q4 and roll q5.
TEST(JointRates, Yg1LineMatchesItsClosedFormWithTheWristHeld) {
  const kin::Model m = shipped_robot("yg1");
  const ArmIk ik = make_arm_ik(m);
  ASSERT_TRUE(ik.yg1.has_value());
  ASSERT_EQ(ik.rows, RateRows::kPointWristHeld);
  const VectorJ q0 = joints({0.4, 0.3, -0.2, 0.3, -0.5});
  const Pose a = fk(m, q0);
  Pose b = a;
  b.p += Eigen::Vector3d(0.1, -0.15, 0.05);
  Segment g;
  ASSERT_EQ(make_line(a, b, g), Result::kOk);
  expect_rates_match_ik(m, g, q0);
  kin::Data data(m);
  kin::IkSolutions scratch;
  VectorJ q = q0;
  for (double f : {0.25, 0.5, 1.0}) {
    PathPoint p;
    evaluate(g, f * g.length, p);
    ASSERT_EQ(solve_near(m, data, ik, {}, p.pose, q, scratch).result, Result::kOk);
    EXPECT_LT((fk(m, q).p - p.pose.p).norm(), 1e-9) << f;
    EXPECT_NEAR(q[1] + q[2] + q[3], q0[1] + q0[2] + q0[3], 1e-9) << "pitch held, " << f;
    EXPECT_NEAR(q[4], q0[4], 1e-9) << "roll held, " << f;
  }
}

TEST(JointRates, FiveJointArmFollowsThePointOnly) {
  // The arc welder (5 joints): position only, by the minimum-norm rates.
  const kin::Model m = shipped_robot("arcwelder5");
  const VectorJ q0 = joints({0.1, 0.2, -0.1, 0.3, 0.0});
  const Pose a = fk(m, q0);
  Segment g;
  ASSERT_EQ(make_arc_via(a, a.p + Eigen::Vector3d(0.1, 0.1, 0),
                         a * Pose{Eigen::Matrix3d::Identity(), {0.2, 0, 0}},
                         Orientation::kInterpolated, g),
            Result::kOk);
  const ArmIk ik = make_arm_ik(m);
  ASSERT_TRUE(ik.position_only);
  kin::Data data(m);
  PathPoint p;
  evaluate(g, 0.0, p);
  JointRates r;
  joint_rates(m, data, q0, p.d1, p.d2, RateRows::kPoint, r);
  Jacobian J(6, m.nq);
  kin::jacobian(m, data, q0, J);
  EXPECT_LT((J.topRows<3>() * r.d1 - p.d1.head<3>()).norm(), 1e-9);
}

}  // namespace
}  // namespace jointd::control::cartesian
