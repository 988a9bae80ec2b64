// Robot description YAML → kin::Model, validated (every problem reported with file, line, key
// path, expected and found). Schema: docs/robot-description.md.
#pragma once

#include <string>
#include <vector>

#include "config/yaml_node.hpp"
#include "kinematics/model.hpp"

namespace jointd::config {

// Reads the robot part of a parsed description; problems go into root.diagnostics().
// Top-level keys owned by other readers (transmission, drives, ...) are allowed and left alone.
kin::Model read_robot_model(const YamlNode& root);
// A joint's velocity, acceleration or jerk limit (> 0; a revolute joint's may be "90 deg"): the
// loader's reading, shared with the live parameters.
double read_rate_limit(const YamlNode& n, bool revolute);

// Parse + read + throw ConfigError listing every problem.
kin::Model load_robot_model(const std::string& file);
kin::Model load_robot_model_from_string(const std::string& text, const std::string& name);

// A shipped robot's name (shipped_robot_names: puma560, ...) → its file; anything else as is.
// Looks in $JOINTD_ROBOTS, then the installed share/jointd/robots, then the source tree.
std::string resolve_robot_path(const std::string& name_or_path);
// The names resolve_robot_path takes (NAME.yaml in its directories), sorted, each once.
std::vector<std::string> shipped_robot_names();

// Reads a pose {xyz: [x, y, z], rpy: [roll_x, pitch_y, yaw_z]}: R = Rz(yaw) Ry(pitch) Rx(roll),
// the book's (2-14) with ψ = roll, θ = pitch, φ = yaw. Both keys optional.
Pose read_pose(const YamlNode& node);

}  // namespace jointd::config
