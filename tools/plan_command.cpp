// jointctl plan: offline jerk-limited time-optimal trajectories (interfaces.md), JSON Lines.
//   {"current_position": [...], ..., "max_jerk": [...], "synchronization"?: "time"|"phase"|"none"}
//   -> {"result": "ok", "duration", "samples"? (with --sample DT)}, or when the planner refuses
//      {"error": "line N: the planner refused: joint 2: <why>", "result": <name>, "joint": 2}
#include <cmath>
#include <string>
#include <vector>

#include "control/planner/planner.hpp"
#include "tools/commands.hpp"
#include "tools/json.hpp"
#include "tools/jsonl.hpp"

namespace jointd::tools {

namespace {

namespace cp = jointd::control::planner;

// At most this many samples per line, so a tiny --sample cannot stall or exhaust memory.
constexpr double kMaxSamples = 1e6;

void fill(cp::JointArray& dst, const std::vector<double>& src) {
  for (std::size_t i = 0; i < src.size(); ++i) dst[i] = src[i];
}

json::Value joint_values(const cp::JointArray& a, int n) {
  return to_json(std::vector<double>(a.begin(), a.begin() + n));
}

json::Value plan_line(const json::Value& line, double sample_dt) {
  check_keys(line, {"current_position", "current_velocity", "current_acceleration",
                    "target_position", "target_velocity", "target_acceleration", "max_velocity",
                    "max_acceleration", "max_jerk", "min_velocity", "min_acceleration",
                    "synchronization"});
  const std::vector<double> p0 = get_vector(line, "current_position");
  const std::size_t n = p0.size();
  if (n == 0 || n > static_cast<std::size_t>(cp::kMaxDofs))
    throw InputError("current_position: expected 1 to " + std::to_string(cp::kMaxDofs) +
                     " joints, found " + std::to_string(n));
  cp::InputParameter in;
  in.dofs = static_cast<int>(n);
  fill(in.current_position, p0);
  fill(in.current_velocity, get_vector(line, "current_velocity", n));
  fill(in.current_acceleration, get_vector(line, "current_acceleration", n));
  fill(in.target_position, get_vector(line, "target_position", n));
  fill(in.target_velocity, get_vector(line, "target_velocity", n));
  fill(in.target_acceleration, get_vector(line, "target_acceleration", n));
  fill(in.max_velocity, get_vector(line, "max_velocity", n));
  fill(in.max_acceleration, get_vector(line, "max_acceleration", n));
  fill(in.max_jerk, get_vector(line, "max_jerk", n));
  if (auto v = get_optional_vector(line, "min_velocity", n)) {
    in.has_min_velocity = true;
    fill(in.min_velocity, *v);
  }
  if (auto v = get_optional_vector(line, "min_acceleration", n)) {
    in.has_min_acceleration = true;
    fill(in.min_acceleration, *v);
  }
  if (auto s = get_optional_string(line, "synchronization")) {
    if (*s == "time")
      in.synchronization = cp::Synchronization::kTime;
    else if (*s == "phase")
      in.synchronization = cp::Synchronization::kPhase;
    else if (*s == "none")
      in.synchronization = cp::Synchronization::kNone;
    else
      throw InputError("synchronization: expected \"time\", \"phase\" or \"none\", found \"" + *s +
                       "\"");
  }
  cp::Planner planner(sample_dt > 0 ? sample_dt : 1e-3);
  cp::Trajectory traj;
  const cp::Result r = planner.calculate(in, traj);
  json::Value out = json::Value::object();
  if (cp::is_error(r)) {
    // The one error shape (docs/jointctl.md), with the result name kept beside the sentence;
    // joints numbered from 1, as every other command does.
    json::Value fields = json::Value::object();
    fields["result"] = json::Value(cp::to_string(r));
    std::string what = cp::explain(r);
    if (planner.failed_joint() >= 0) {
      fields["joint"] = json::Value(planner.failed_joint() + 1);
      what = "joint " + std::to_string(planner.failed_joint() + 1) + ": " + what;
    }
    throw LineRefused("the planner refused: " + what, std::move(fields));
  }
  out["result"] = json::Value("ok");
  out["duration"] = json::Value(traj.duration);
  if (sample_dt > 0.0) {
    if (traj.duration / sample_dt > kMaxSamples)
      throw InputError("--sample " + std::to_string(sample_dt) + " gives more than 1e6 samples for duration " +
                       std::to_string(traj.duration) + " s");
    json::Value samples = json::Value::array();
    const long steps = static_cast<long>(std::ceil(traj.duration / sample_dt - 1e-9));
    cp::JointArray p{}, v{}, a{}, j{};
    for (long k = 0; k <= steps; ++k) {
      const double t = std::min(static_cast<double>(k) * sample_dt, traj.duration);
      traj.at_time(t, p, v, a, j);
      json::Value s = json::Value::object();
      s["t"] = json::Value(t);
      s["position"] = joint_values(p, in.dofs);
      s["velocity"] = joint_values(v, in.dofs);
      s["acceleration"] = joint_values(a, in.dofs);
      s["jerk"] = joint_values(j, in.dofs);
      samples.push_back(std::move(s));
    }
    out["samples"] = std::move(samples);
  }
  return out;
}

}  // namespace

int run_plan(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& /*err*/) {
  double dt = args.number_option("--sample", NAN);
  if (std::isnan(dt)) {
    dt = 0.0;  // no sampling
  } else if (!(dt > 0.0)) {
    throw cli::UsageError("--sample: expected a positive time step in seconds");
  }
  args.finish();
  return run_jsonl(in, out, [dt](const json::Value& line) { return plan_line(line, dt); });
}

}  // namespace jointd::tools
