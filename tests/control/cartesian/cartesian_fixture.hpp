// The shipped PUMA 560 for the Cartesian tests, with its IK along paths and helpers to build
// tool poses from joint angles.
#pragma once

#include <string>

#include "config/robot_loader.hpp"
#include "control/cartesian/arm_ik.hpp"
#include "control/cartesian/path_timing.hpp"
#include "kinematics/forward_kinematics.hpp"

namespace jointd::control::cartesian {

inline kin::Model shipped_robot(const std::string& name) {
  return config::load_robot_model(std::string(JOINTD_SOURCE_DIR) + "/config/robots/" + name +
                                  ".yaml");
}

inline VectorJ joints(std::initializer_list<double> v) {
  VectorJ q(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

inline Pose fk(const kin::Model& m, const VectorJ& q) {
  kin::Data d(m);
  return kin::tool_pose(m, d, q);
}

inline JointRateLimits robot_limits(const kin::Model& m, double scale = 1.0) {
  JointRateLimits l;
  l.dofs = m.nq;
  for (int j = 0; j < m.nq; ++j) {
    const auto k = static_cast<std::size_t>(j);
    l.velocity[k] = m.joints[k].limits.velocity * scale;
    l.acceleration[k] = m.joints[k].limits.acceleration * scale;
    l.jerk[k] = m.joints[k].limits.jerk * scale;
  }
  return l;
}

// A pose of the tool: position and the orientation of joints q.
inline Pose at(const kin::Model& m, const VectorJ& q, const Eigen::Vector3d& p) {
  Pose T = fk(m, q);
  T.p = p;
  return T;
}

// A line of the PUMA 560 past a wrist singularity, from joints kNearWristStart: the wrist bent
// mostly in the arm's plane, a little sideways, the line turns the forearm through the tool's
// axis (the elbow opens 0.6 rad, orientation kept), so q5 passes close to 0 half way and
// joints 4 and 6 turn fast there.
inline const VectorJ kNearWristStart = joints({0.0, -0.6, 0.2, 0.1, 0.4, 0.0});
inline Segment line_past_wrist_singularity(const kin::Model& m) {
  VectorJ q1 = kNearWristStart;
  q1[2] += 0.6;
  Segment g;
  make_line(fk(m, kNearWristStart), at(m, kNearWristStart, fk(m, q1).p), g);
  return g;
}

}  // namespace jointd::control::cartesian
