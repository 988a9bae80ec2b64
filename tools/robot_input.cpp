#include "tools/robot_input.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "cli/suggest.hpp"
#include "config/robot_loader.hpp"
#include "tools/jsonl.hpp"

namespace jointd::tools {

std::string robot_path(const std::string& robot) {
  const std::string path = config::resolve_robot_path(robot);
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) return path;
  const std::vector<std::string> names = config::shipped_robot_names();
  throw cli::UsageError("--robot: '" + robot + "' is neither a shipped robot (" +
                        cli::listed(names) + ") nor a readable file" +
                        cli::did_you_mean(robot, names));
}

std::string robot_path_option(cli::Args& args) {
  return robot_path(args.required_option("--robot"));
}

kin::Model load_robot_option(cli::Args& args) { return config::load_robot_model(robot_path_option(args)); }

VectorJ to_vector(const std::vector<double>& v) {
  VectorJ out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) out[static_cast<Eigen::Index>(i)] = v[i];
  return out;
}

VectorJ get_joint_vector(const json::Value& line, std::string_view key, int n) {
  return to_vector(get_vector(line, key, static_cast<std::size_t>(n)));
}

std::optional<VectorJ> get_optional_joint_vector(const json::Value& line, std::string_view key,
                                                 int n) {
  const auto v = get_optional_vector(line, key, static_cast<std::size_t>(n));
  if (!v) return std::nullopt;
  return to_vector(*v);
}

Pose get_pose(const json::Value& line, std::string_view key) {
  const Eigen::MatrixXd m = get_matrix(line, key, 4, 4);
  const Pose p = Pose::from_matrix(m);
  const double orth = (p.R.transpose() * p.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  std::ostringstream os;
  os.precision(3);
  if (orth > 1e-6 || p.R.determinant() < 0.0) {
    os << "key '" << key << "': expected a rotation (orthonormal, det +1) in rows 1-3, found "
       << "|RᵀR − I| = " << orth << ", det " << p.R.determinant();
    throw InputError(os.str());
  }
  if (m(3, 0) != 0.0 || m(3, 1) != 0.0 || m(3, 2) != 0.0 || m(3, 3) != 1.0)
    throw InputError("key '" + std::string(key) + "': expected the last row [0, 0, 0, 1]");
  return p;
}

}  // namespace jointd::tools
