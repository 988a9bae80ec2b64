// jointctl ik --robot FILE|NAME: {"pose": 4×4, "q_seed"?: [...], "flags"?: {"arm": ±1,
// "elbow": ±1, "wrist": ±1}} → {"solutions": [{"q", "flags"}...], "method"}: every analytic branch
// within the joint (and coupled) limits, nearest to q_seed first. PUMA-560-type and YG-1-type
// chains are solved in closed form; any other chain by damped least squares from q_seed (then a
// single solution, with "converged", "iterations" and the residual errors). A pose with no
// solution is an answer, not an input error: "solutions": [] and "reason" say why.
#include <ostream>

#include "kinematics/ik_numeric.hpp"
#include "kinematics/ik_puma560.hpp"
#include "kinematics/ik_yg1.hpp"
#include "tools/commands.hpp"
#include "tools/jsonl.hpp"
#include "tools/robot_input.hpp"

namespace jointd::tools {

namespace {

std::optional<std::int8_t> flag_sign(const json::Value& flags, std::string_view key) {
  const std::optional<double> v = get_optional_number(flags, key);
  if (!v) return std::nullopt;
  if (*v != 1.0 && *v != -1.0)
    throw InputError("key 'flags." + std::string(key) + "': expected 1 or -1, found " +
                     json::describe(json::Value(*v)));
  return static_cast<std::int8_t>(*v);
}

std::string reason(const kin::Model& model, const kin::IkSolutions& s) {
  switch (s.result) {
    case kin::IkResult::kPositionOutOfReach:
      return "position_out_of_reach: the tool point is outside the arm's reach";
    case kin::IkResult::kOrientationUnreachable:
      return "orientation_unreachable: a " + std::to_string(model.nq) +
             "-axis arm cannot take this orientation at this position (5-DOF condition off by " +
             json::describe(json::Value(s.residual)) + ")";
    case kin::IkResult::kOutsideJointLimits: {
      std::string r = "outside_joint_limits: every branch violates ";
      if (s.limiting_joint >= model.nq)
        r += "the coupled limit '" +
             model.coupled_limits[static_cast<std::size_t>(s.limiting_joint - model.nq)].name + "'";
      else if (s.limiting_joint >= 0)
        r += "a limit (last: joint '" + model.joints[static_cast<std::size_t>(s.limiting_joint)].name + "')";
      else
        r += "a limit";
      return r;
    }
    case kin::IkResult::kInvalidInput: return "invalid_input";
    case kin::IkResult::kOk: break;
  }
  return "ok";
}

}  // namespace

int run_ik(cli::Args& args, std::istream& in, std::ostream& out, std::ostream&) {
  const kin::Model model = load_robot_option(args);
  args.finish();
  const auto puma = kin::puma560_geometry(model);
  const auto yg1 = kin::yg1_geometry(model);
  kin::Data data(model);
  return run_jsonl(in, out, [&](const json::Value& line) {
    check_keys(line, {"pose", "q_seed", "flags"});
    const Pose T = get_pose(line, "pose");
    const std::optional<VectorJ> seed = get_optional_joint_vector(line, "q_seed", model.nq);
    std::optional<std::int8_t> want_arm, want_elbow, want_wrist;
    if (const json::Value* f = json::find(line, "flags")) {
      if (!f->is_object()) throw InputError("key 'flags': expected an object");
      check_keys(*f, {"arm", "elbow", "wrist"});
      want_arm = flag_sign(*f, "arm");
      want_elbow = flag_sign(*f, "elbow");
      want_wrist = flag_sign(*f, "wrist");
    }
    json::Value result = json::Value::object();
    json::Value solutions = json::Value::array();
    if (puma || yg1) {
      kin::IkSolutions s;
      if (puma) {
        kin::puma560_ik(model, *puma, T, seed ? &*seed : nullptr, s);
      } else {
        kin::yg1_ik(model, *yg1, T, seed ? &*seed : nullptr, s);
      }
      for (int i = 0; i < s.count; ++i) {
        const kin::IkFlags& f = s.flags[static_cast<std::size_t>(i)];
        if ((want_arm && *want_arm != f.arm) || (want_elbow && *want_elbow != f.elbow) ||
            (want_wrist && *want_wrist != f.wrist))
          continue;
        json::Value sol = json::Value::object();
        sol["q"] = to_json(s.q[static_cast<std::size_t>(i)]);
        json::Value flags = json::Value::object();
        flags["arm"] = static_cast<int>(f.arm);
        flags["elbow"] = static_cast<int>(f.elbow);
        if (puma) flags["wrist"] = static_cast<int>(f.wrist);
        sol["flags"] = std::move(flags);
        solutions.push_back(std::move(sol));
      }
      result["method"] = puma ? "analytic_puma560" : "analytic_yg1";
      if (s.count == 0) result["reason"] = reason(model, s);
      else if (solutions.empty()) result["reason"] = "no branch has the requested flags";
    } else {
      VectorJ q = seed.value_or(VectorJ::Zero(model.nq));
      kin::NumericIkOptions o;
      o.position_only = model.nq < 6;
      const kin::NumericIkReport r = kin::numeric_ik(model, data, T, q, o);
      json::Value sol = json::Value::object();
      sol["q"] = to_json(q);
      sol["converged"] = r.status == kin::NumericIkStatus::kConverged;
      sol["iterations"] = r.iterations;
      sol["position_error"] = r.position_error;
      sol["orientation_error"] = r.orientation_error;
      result["method"] = o.position_only ? "numeric_dls_position" : "numeric_dls";
      if (r.status == kin::NumericIkStatus::kConverged) {
        solutions.push_back(std::move(sol));
      } else {
        result["reason"] = std::string(kin::to_string(r.status)) + (r.at_limit ? " (at a joint limit)" : "");
        result["best"] = std::move(sol);
      }
    }
    result["solutions"] = std::move(solutions);
    return result;
  });
}

}  // namespace jointd::tools
