#include "control/cartesian/joint_rates.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "kinematics/jacobian.hpp"
#include "kinematics/velocity_propagation.hpp"

namespace jointd::control::cartesian {
namespace {

constexpr double kDamping2 = 1e-14;  // λ²: no effect away from a singularity

// x = J_rows⁺ b for the first Rows rows of J: Jᵀ (J Jᵀ + λ²)⁻¹ b.
template <int Rows>
void solve(const Jacobian& J, const Vector6& b, VectorJ& x) {
  const int n = static_cast<int>(J.cols());
  Eigen::Matrix<double, Rows, Eigen::Dynamic, 0, Rows, kMaxJoints> Jr = J.topRows<Rows>();
  Eigen::Matrix<double, Rows, Rows> A = Jr * Jr.transpose();
  A.diagonal().array() += kDamping2;
  const Eigen::LDLT<Eigen::Matrix<double, Rows, Rows>> ldlt(A);
  const Eigen::Matrix<double, Rows, 1> y = ldlt.solve(b.head<Rows>());
  x.resize(n);
  x.noalias() = Jr.transpose() * y;
}

// x from the point rows of J and YG-1's two held rows (pitch q2 + q3 + q4, roll q5): 5 × 5.
void solve_wrist_held(const Jacobian& J, const Vector6& b, VectorJ& x) {
  Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
  A.topRows<3>() = J.topLeftCorner<3, 5>();
  A(3, 1) = A(3, 2) = A(3, 3) = 1.0;
  A(4, 4) = 1.0;
  Eigen::Matrix<double, 5, 1> rhs = Eigen::Matrix<double, 5, 1>::Zero();
  rhs.head<3>() = b.head<3>();
  x.resize(5);
  x = A.partialPivLu().solve(rhs);
}

void solve_rows(const Jacobian& J, const Vector6& b, RateRows rows, VectorJ& x) {
  switch (rows) {
    case RateRows::kPose: return solve<6>(J, b, x);
    case RateRows::kPoint: return solve<3>(J, b, x);
    case RateRows::kPointWristHeld: return solve_wrist_held(J, b, x);
  }
}

}  // namespace

void joint_rates(const kin::Model& model, kin::Data& data, const VectorJ& q, const Vector6& x1,
                 const Vector6& x2, RateRows rows, JointRates& out) {
  Jacobian J(6, model.nq);
  kin::jacobian(model, data, q, J, kin::ReferenceFrame::kBase);
  solve_rows(J, x1, rows, out.d1);
  // The bias: the tool's acceleration at q̇ = q', q̈ = 0 (world frame).
  kin::LinkMotion m;
  VectorJ zero = VectorJ::Zero(model.nq);
  kin::propagate_motion(model, data, q, out.d1, zero, m);
  const int n = model.nq;
  const Eigen::Matrix3d& Rn = data.oMi[static_cast<std::size_t>(n)].R;
  const Eigen::Vector3d r = model.tool.p;
  Vector6 bias;
  bias.head<3>() = Rn * kin::point_acceleration(m, n, r);
  bias.tail<3>() = Rn * m.domega[static_cast<std::size_t>(n)];
  solve_rows(J, x2 - bias, rows, out.d2);
}

}  // namespace jointd::control::cartesian
