// What the robot calculators (fk, ik, jacobian, dynamics, transmission) read: the --robot model
// and joint-space vectors or poses from a JSON line, each checked with the key named in errors.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kinematics/model.hpp"
#include "cli/args.hpp"
#include "tools/json.hpp"

namespace jointd::tools {

// --robot FILE|NAME (a shipped name resolves to config/robots/NAME.yaml): the file's path;
// cli::UsageError if the option is absent or names nothing readable.
std::string robot_path_option(cli::Args& args);
// The same of a --robot value already read.
std::string robot_path(const std::string& robot);
// The same, loaded; config::ConfigError if the file is bad.
kin::Model load_robot_option(cli::Args& args);

VectorJ to_vector(const std::vector<double>& v);
// Exactly n numbers under key; InputError otherwise.
VectorJ get_joint_vector(const json::Value& line, std::string_view key, int n);
std::optional<VectorJ> get_optional_joint_vector(const json::Value& line, std::string_view key, int n);

// A 4×4 homogeneous transform: the rotation must be orthonormal with determinant +1 (1e-6) and
// the last row [0 0 0 1]; InputError naming the key otherwise.
Pose get_pose(const json::Value& line, std::string_view key);

}  // namespace jointd::tools
