// The constant robot model: a serial chain in modified DH (2-18), link inertias, limits, frames.
// Built once from config; algorithms take it by const reference with a preallocated Data.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/types.hpp"

namespace jointd::kin {

enum class JointType { kRevolute, kPrismatic };

struct JointLimits {
  double position_min = 0.0;  // rad or m
  double position_max = 0.0;
  double velocity = 0.0;      // > 0
  double acceleration = 0.0;  // > 0
  double jerk = 0.0;          // > 0
  double effort = 0.0;        // N·m or N, > 0
};

// Modified DH parameters of joint i: T_i^{i-1} = RotX(alpha) TransX(a) TransZ(d) RotZ(theta).
// For a revolute joint theta is the constant part (θ_i = q_i + offset + theta); for a prismatic
// joint d is (d_i = q_i + offset + d).
struct DhParameters {
  double alpha = 0.0;  // α_{i-1}
  double a = 0.0;      // a_{i-1}
  double d = 0.0;      // d_i
  double theta = 0.0;  // θ_i
};

// Inertial parameters of link i (the body moved by joint i), in frame i.
struct LinkInertia {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          // centre of mass in frame i
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      // about the COM, axes of frame i
};

struct Joint {
  std::string name;
  JointType type = JointType::kRevolute;
  DhParameters dh;
  double offset = 0.0;
  JointLimits limits;
  LinkInertia link;
  // Precomputed from dh.alpha for the hot path.
  double cos_alpha = 1.0;
  double sin_alpha = 0.0;
};

// A limit on a linear combination of joints: min <= Σ c_i q_i <= max (YG-1's arm angles α, β).
struct CoupledLimit {
  std::string name;
  VectorJ coefficients;
  double min = 0.0;
  double max = 0.0;
};

// Lower-arm spring balancer (6-15, 6-16): M̄ = K (l0 − l') h1 sin θ, l' = √(h1² + (l2−h2)² − 2h1(l2−h2)cos θ).
// θ is the balanced joint's angle measured from the vertical as in fig. 6-x: θ = q_joint + angle_offset.
struct SpringBalancer {
  int joint = 0;            // 0-based index of the balanced joint
  double stiffness = 0.0;   // K, N/m
  double free_length = 0.0; // l0, m
  double h1 = 0.0;          // m
  double h2 = 0.0;          // m
  double l2 = 0.0;          // m
  double angle_offset = 0.0;  // rad
};

// The tool's Cartesian limits (base frame): its point's, and its orientation's for a rotation.
// Cartesian moves run within them (docs/cartesian.md); a command may ask less, not more.
struct ToolLimits {
  double speed = 0.5;          // m/s
  double acceleration = 2.0;   // m/s²
  double jerk = 20.0;          // m/s³
  double angular_speed = 1.5;  // rad/s
  double angular_acceleration = 6.0;  // rad/s²
  double angular_jerk = 60.0;         // rad/s³
};

struct Model {
  std::string name;
  int nq = 0;
  std::vector<Joint> joints;  // nq entries; sized once at load time
  Pose base;                  // frame 0 in the world
  Pose tool;                  // tool frame in frame n
  ToolLimits tool_limits;     // the tool's Cartesian limits
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  // in the world frame
  std::vector<CoupledLimit> coupled_limits;
  std::optional<SpringBalancer> balancer;

  // Fills cos_alpha / sin_alpha; call after changing dh.alpha.
  void finalize();
};

}  // namespace jointd::kin
