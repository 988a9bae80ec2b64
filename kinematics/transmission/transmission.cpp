#include "kinematics/transmission/transmission.hpp"

#include <cmath>

#include <Eigen/LU>

namespace jointd::transmission {

namespace {

bool all_finite(const VectorJ& v) noexcept {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

// Size of an optional input: 0 (absent) or n.
bool optional_size_ok(const VectorJ& v, int n) noexcept {
  return v.size() == 0 || v.size() == n;
}

// y = M·x for the leading n×n block; plain loops beat Eigen's dynamic-size dispatch at n ≤ 8.
void multiply(const MatrixJ& m, const double* x, int n, double* y) noexcept {
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int k = 0; k < n; ++k) s += m(i, k) * x[k];
    y[i] = s;
  }
}

void multiply_transposed(const MatrixJ& m, const double* x, int n, double* y) noexcept {
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int k = 0; k < n; ++k) s += m(k, i) * x[k];
    y[i] = s;
  }
}

struct Maps {
  std::array<ScalarMap, kMaxJoints> g;
};

Result evaluate(const Transmission& t, const VectorJ& phi, Maps& m) noexcept {
  for (int j = 0; j < t.n; ++j) {
    const Result r = element_forward(t.elements[j], phi[j], m.g[j]);
    if (r != Result::kOk) return r;
  }
  return Result::kOk;
}

}  // namespace

Transmission identity_transmission(int n) {
  Transmission t;
  t.n = n;
  t.coupling = MatrixJ::Identity(n, n);
  t.coupling_inverse = MatrixJ::Identity(n, n);
  t.q0 = VectorJ::Zero(n);
  t.motors.resize(static_cast<std::size_t>(n));
  return t;
}

bool set_coupling(Transmission& t, const MatrixJ& coupling) {
  if (coupling.rows() != t.n || coupling.cols() != t.n) return false;
  const Eigen::FullPivLU<MatrixJ> lu(coupling);
  if (!lu.isInvertible()) return false;
  t.coupling = coupling;
  t.coupling_inverse = lu.inverse();
  return true;
}

Result motor_angles_from_counts(const Transmission& t,
                                const std::array<EncoderReference, kMaxJoints>& refs,
                                const std::array<std::int64_t, kMaxJoints>& counts,
                                VectorJ& phi) noexcept {
  std::array<double, kMaxJoints> out;
  for (int j = 0; j < t.n; ++j) {
    const std::size_t u = static_cast<std::size_t>(j);
    const Result r = counts_to_angle(t.motors[u].encoder, refs[u], counts[u], out[u]);
    if (r != Result::kOk) return r;
  }
  phi.resize(t.n);
  for (int j = 0; j < t.n; ++j) phi[j] = out[static_cast<std::size_t>(j)];
  return Result::kOk;
}

Result joint_position(const Transmission& t, const VectorJ& phi, VectorJ& q) noexcept {
  const int n = t.n;
  if (phi.size() != n) return Result::kSizeMismatch;
  std::array<double, kMaxJoints> a;
  for (int j = 0; j < n; ++j) {
    ScalarMap g;
    const Result r = element_forward(t.elements[j], phi[j], g);
    if (r != Result::kOk) return r;
    a[j] = g.value;
  }
  q.resize(n);
  multiply(t.coupling, a.data(), n, q.data());
  q += t.q0;
  return Result::kOk;
}

Result motor_position(const Transmission& t, const VectorJ& q, VectorJ& phi) noexcept {
  const int n = t.n;
  if (q.size() != n) return Result::kSizeMismatch;
  if (!all_finite(q)) return Result::kNotFinite;
  std::array<double, kMaxJoints> dq, a, out;
  for (int i = 0; i < n; ++i) dq[i] = q[i] - t.q0[i];
  multiply(t.coupling_inverse, dq.data(), n, a.data());
  for (int j = 0; j < n; ++j) {
    const Result r = element_inverse(t.elements[j], a[j], out[j]);
    if (r != Result::kOk) return r;
  }
  phi.resize(n);
  for (int j = 0; j < n; ++j) phi[j] = out[j];
  return Result::kOk;
}

Result jacobian(const Transmission& t, const VectorJ& phi, MatrixJ& dq_dphi) noexcept {
  const int n = t.n;
  if (phi.size() != n) return Result::kSizeMismatch;
  Maps m;
  for (int j = 0; j < n; ++j) {
    const Result r = element_forward<false>(t.elements[j], phi[j], m.g[j]);
    if (r != Result::kOk) return r;
  }
  dq_dphi.resize(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) dq_dphi(i, j) = t.coupling(i, j) * m.g[j].d1;
  }
  return Result::kOk;
}

Result motor_per_joint(const Transmission& t, const VectorJ& q, MatrixJ& dphi_dq) {
  VectorJ phi;
  if (const Result r = motor_position(t, q, phi); r != Result::kOk) return r;
  MatrixJ dq_dphi;
  if (const Result r = jacobian(t, phi, dq_dphi); r != Result::kOk) return r;
  dphi_dq = dq_dphi.inverse();
  return dphi_dq.allFinite() ? Result::kOk : Result::kNotFinite;
}

Result to_joint(const Transmission& t, const MotorState& motor, JointState& joint) noexcept {
  const int n = t.n;
  if (motor.position.size() != n || !optional_size_ok(motor.velocity, n) ||
      !optional_size_ok(motor.acceleration, n) || !optional_size_ok(motor.effort, n)) {
    return Result::kSizeMismatch;
  }
  if (!all_finite(motor.velocity) || !all_finite(motor.acceleration) || !all_finite(motor.effort)) {
    return Result::kNotFinite;
  }
  Maps m;
  const Result r = evaluate(t, motor.position, m);
  if (r != Result::kOk) return r;

  std::array<double, kMaxJoints> x;
  for (int j = 0; j < n; ++j) x[j] = m.g[j].value;
  joint.position.resize(n);
  multiply(t.coupling, x.data(), n, joint.position.data());
  joint.position += t.q0;

  const bool has_v = motor.velocity.size() == n;
  joint.velocity.resize(has_v ? n : 0);
  if (has_v) {
    for (int j = 0; j < n; ++j) x[j] = m.g[j].d1 * motor.velocity[j];
    multiply(t.coupling, x.data(), n, joint.velocity.data());
  }
  const bool has_a = motor.acceleration.size() == n;
  joint.acceleration.resize(has_a ? n : 0);
  if (has_a) {
    for (int j = 0; j < n; ++j) {
      const double v = has_v ? motor.velocity[j] : 0.0;
      x[j] = m.g[j].d1 * motor.acceleration[j] + m.g[j].d2 * v * v;
    }
    multiply(t.coupling, x.data(), n, joint.acceleration.data());
  }
  const bool has_e = motor.effort.size() == n;
  joint.effort.resize(has_e ? n : 0);
  if (has_e) {
    for (int j = 0; j < n; ++j) x[j] = motor.effort[j] / m.g[j].d1;
    multiply_transposed(t.coupling_inverse, x.data(), n, joint.effort.data());
  }
  return Result::kOk;
}

Result to_motor(const Transmission& t, const JointState& joint, MotorState& motor) noexcept {
  const int n = t.n;
  if (joint.position.size() != n || !optional_size_ok(joint.velocity, n) ||
      !optional_size_ok(joint.acceleration, n) || !optional_size_ok(joint.effort, n)) {
    return Result::kSizeMismatch;
  }
  if (!all_finite(joint.velocity) || !all_finite(joint.acceleration) || !all_finite(joint.effort)) {
    return Result::kNotFinite;
  }
  VectorJ phi;
  const Result r = motor_position(t, joint.position, phi);
  if (r != Result::kOk) return r;
  Maps m;  // derivatives only: the position is known
  for (int j = 0; j < n; ++j) {
    if (element_forward<false>(t.elements[j], phi[j], m.g[j]) != Result::kOk) {
      return Result::kOutOfRange;  // unreachable: φ came from a valid inverse
    }
  }
  motor.position = phi;

  std::array<double, kMaxJoints> x;
  const bool has_v = joint.velocity.size() == n;
  motor.velocity.resize(has_v ? n : 0);
  if (has_v) {
    multiply(t.coupling_inverse, joint.velocity.data(), n, x.data());
    for (int j = 0; j < n; ++j) motor.velocity[j] = x[j] / m.g[j].d1;
  }
  const bool has_a = joint.acceleration.size() == n;
  motor.acceleration.resize(has_a ? n : 0);
  if (has_a) {
    multiply(t.coupling_inverse, joint.acceleration.data(), n, x.data());
    for (int j = 0; j < n; ++j) {
      const double v = has_v ? motor.velocity[j] : 0.0;
      motor.acceleration[j] = (x[j] - m.g[j].d2 * v * v) / m.g[j].d1;
    }
  }
  const bool has_e = joint.effort.size() == n;
  motor.effort.resize(has_e ? n : 0);
  if (has_e) {
    multiply_transposed(t.coupling, joint.effort.data(), n, x.data());
    for (int j = 0; j < n; ++j) motor.effort[j] = m.g[j].d1 * x[j];
  }
  return Result::kOk;
}

}  // namespace jointd::transmission
