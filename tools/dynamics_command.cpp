// jointctl dynamics --robot FILE|NAME [--terms]: {"q", "qd"?, "qdd"?, "wrench"?} → {"tau"} and with
// --terms "mass_matrix", "gravity", "coriolis" (and "balancer" when the robot has one).
// wrench = [fx, fy, fz, mx, my, mz]: what the tool exerts on its surroundings, world frame, moment
// about the tool point. tau is the joint torque the drives supply: H q̈ + C + G + Jᵀ·wrench minus
// the balancer's torque. qd and qdd default to zero (at rest: tau is the holding torque).
#include <ostream>

#include "kinematics/balancer.hpp"
#include "kinematics/mass_matrix.hpp"
#include "kinematics/rnea.hpp"
#include "tools/commands.hpp"
#include "tools/jsonl.hpp"
#include "tools/robot_input.hpp"

namespace jointd::tools {

int run_dynamics(cli::Args& args, std::istream& in, std::ostream& out, std::ostream&) {
  const kin::Model model = load_robot_option(args);
  const bool terms = args.flag("--terms");
  args.finish();
  kin::Data data(model);
  const int n = model.nq;
  return run_jsonl(in, out, [&](const json::Value& line) {
    check_keys(line, {"q", "qd", "qdd", "wrench"});
    const VectorJ q = get_joint_vector(line, "q", n);
    // At rest unless told: {"q": [...]} alone is the gravity (holding) torque.
    const VectorJ qd = get_optional_joint_vector(line, "qd", n).value_or(VectorJ::Zero(n));
    const VectorJ qdd = get_optional_joint_vector(line, "qdd", n).value_or(VectorJ::Zero(n));
    std::optional<Vector6> wrench;
    if (auto w = get_optional_vector(line, "wrench", 6)) wrench = Eigen::Map<const Vector6>(w->data());
    VectorJ balancer;
    kin::balancer_torque(model, q, balancer);
    const VectorJ tau = kin::rnea(model, data, q, qd, qdd, wrench ? &*wrench : nullptr) - balancer;
    json::Value result = json::Value::object();
    result["tau"] = to_json(tau);
    if (terms) {
      result["mass_matrix"] = to_json(kin::mass_matrix(model, data, q));
      result["gravity"] = to_json(kin::gravity_torque(model, data, q));
      result["coriolis"] = to_json(kin::coriolis_torque(model, data, q, qd));
      if (model.balancer) result["balancer"] = to_json(balancer);
    }
    return result;
  });
}

}  // namespace jointd::tools
