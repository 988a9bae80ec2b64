// jointctl transmission --robot FILE|NAME (interfaces.md): motor side ↔ joint side of the robot's
// drive train, one JSON object per line.
//   {"motor": φ, "motor_velocity"?: φ̇, "motor_acceleration"?: φ̈, "joint_effort"?: τ_q}
//     → {"joint": q, "joint_velocity"?, "joint_acceleration"?, "motor_effort"?: τ_φ, "jacobian"}
//   {"joint": q, "joint_velocity"?: q̇, "joint_acceleration"?: q̈, "motor_effort"?: τ_φ}
//     → {"motor": φ, "motor_velocity"?, "motor_acceleration"?, "joint_effort"?: τ_q, "jacobian"}
// Efforts go the other way round (τ_φ = (∂q/∂φ)ᵀ τ_q), so each side takes the other's effort.
// "jacobian" is ∂q/∂φ at that state (rows joints, columns motors).
// With --units it reads nothing and prints the units-and-signs table
// (controller_config/units_table.hpp). With --limits it reads nothing and prints one object: per
// motor the angle range the joint ranges need and the speed/acceleration/torque they demand (worst
// case over the range), per joint the velocity/acceleration/effort the motors' limits guarantee
// (null: no motor limit).
#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "config/robot_loader.hpp"
#include "config/transmission_loader.hpp"
#include "controller_config/units_table.hpp"
#include "kinematics/transmission/transmission.hpp"
#include "kinematics/transmission/transmission_limits.hpp"
#include "tools/commands.hpp"
#include "tools/jsonl.hpp"
#include "tools/robot_input.hpp"

namespace jointd::tools {

namespace {

namespace tr = jointd::transmission;

VectorJ optional_vector(const json::Value& line, std::string_view key, int n) {
  return get_optional_joint_vector(line, key, n).value_or(VectorJ());
}

std::string motor_label(const tr::Transmission& t, int j) {
  std::string s = "motor " + std::to_string(j + 1);
  const std::string& name = t.motors[static_cast<std::size_t>(j)].name;
  if (!name.empty()) s += " (" + name + ")";
  return s;
}

// Why a map failed, naming the motor whose element refused (the maps only say that one did).
[[noreturn]] void fail_motor_side(const tr::Transmission& t, const VectorJ& phi, tr::Result r) {
  for (int j = 0; j < t.n; ++j) {
    tr::ScalarMap g;
    const tr::Result rj = tr::element_forward(t.elements[static_cast<std::size_t>(j)], phi[j], g);
    if (rj != tr::Result::kOk) {
      throw InputError("key 'motor': " + motor_label(t, j) + " reading " +
                       json::describe(json::Value(phi[j])) + " is outside its " +
                       t.motors[static_cast<std::size_t>(j)].element + "'s valid range (" +
                       tr::to_string(rj) + ")");
    }
  }
  throw InputError(std::string("key 'motor': ") + tr::to_string(r));
}

[[noreturn]] void fail_joint_side(const tr::Transmission& t, const VectorJ& q, tr::Result r) {
  const VectorJ a = t.coupling_inverse * (q - t.q0);
  for (int j = 0; j < t.n; ++j) {
    double phi = 0.0;
    const tr::Result rj = tr::element_inverse(t.elements[static_cast<std::size_t>(j)], a[j], phi);
    if (rj != tr::Result::kOk) {
      throw InputError("key 'joint': drive angle " + json::describe(json::Value(a[j])) + " rad of " +
                       motor_label(t, j) + " is outside what its " +
                       t.motors[static_cast<std::size_t>(j)].element + " can reach (" +
                       tr::to_string(rj) + ")");
    }
  }
  throw InputError(std::string("key 'joint': ") + tr::to_string(r));
}

json::Value from_motor_side(const tr::Transmission& t, const json::Value& line) {
  const int n = t.n;
  tr::MotorState m;
  m.position = get_joint_vector(line, "motor", n);
  m.velocity = optional_vector(line, "motor_velocity", n);
  m.acceleration = optional_vector(line, "motor_acceleration", n);
  const VectorJ joint_effort = optional_vector(line, "joint_effort", n);
  tr::JointState j;
  const tr::Result r = tr::to_joint(t, m, j);
  if (r != tr::Result::kOk) fail_motor_side(t, m.position, r);
  MatrixJ jac;
  (void)tr::jacobian(t, m.position, jac);
  json::Value out = json::Value::object();
  out["joint"] = to_json(j.position);
  if (j.velocity.size()) out["joint_velocity"] = to_json(j.velocity);
  if (j.acceleration.size()) out["joint_acceleration"] = to_json(j.acceleration);
  if (joint_effort.size()) {
    const VectorJ motor_effort = jac.transpose() * joint_effort;  // τ_φ = diag(g') Cᵀ τ_q
    out["motor_effort"] = to_json(motor_effort);
  }
  out["jacobian"] = to_json(jac);
  return out;
}

json::Value from_joint_side(const tr::Transmission& t, const json::Value& line) {
  const int n = t.n;
  tr::JointState j;
  j.position = get_joint_vector(line, "joint", n);
  j.velocity = optional_vector(line, "joint_velocity", n);
  j.acceleration = optional_vector(line, "joint_acceleration", n);
  tr::MotorState m;
  const tr::Result r = tr::to_motor(t, j, m);
  if (r != tr::Result::kOk) fail_joint_side(t, j.position, r);
  tr::MotorState effort_in;
  effort_in.position = m.position;
  effort_in.effort = optional_vector(line, "motor_effort", n);
  tr::JointState effort_out;
  if (tr::to_joint(t, effort_in, effort_out) != tr::Result::kOk) {
    fail_motor_side(t, m.position, tr::Result::kOutOfRange);
  }
  MatrixJ jac;
  (void)tr::jacobian(t, m.position, jac);
  json::Value out = json::Value::object();
  out["motor"] = to_json(m.position);
  if (m.velocity.size()) out["motor_velocity"] = to_json(m.velocity);
  if (m.acceleration.size()) out["motor_acceleration"] = to_json(m.acceleration);
  if (effort_out.effort.size()) out["joint_effort"] = to_json(effort_out.effort);
  out["jacobian"] = to_json(jac);
  return out;
}

json::Value limits_report(const tr::Transmission& t, const kin::Model& model) {
  const std::optional<tr::MotorRequirements> req = tr::motor_requirements(t, model);
  const std::optional<tr::DerivedJointLimits> lim = tr::joint_limits_from_motors(t, model);
  if (!req || !lim) throw cli::UsageError("the joint ranges leave a linkage's valid range");
  json::Value out = json::Value::object();
  json::Value motors = json::Value::array();
  for (int j = 0; j < t.n; ++j) {
    const tr::MotorInfo& info = t.motors[static_cast<std::size_t>(j)];
    json::Value m = json::Value::object();
    m["name"] = info.name;
    m["element"] = info.element;
    json::Value range = json::Value::array();
    range.push_back(req->position[static_cast<std::size_t>(j)].min);
    range.push_back(req->position[static_cast<std::size_t>(j)].max);
    m["position"] = range;
    m["required_velocity"] = req->velocity[j];
    m["required_acceleration"] = req->acceleration[j];
    m["required_torque"] = req->torque[j];
    m["velocity_limit"] =
        info.limits.velocity > 0 ? json::Value(info.limits.velocity) : json::Value();
    m["torque_limit"] = info.limits.torque > 0 ? json::Value(info.limits.torque) : json::Value();
    motors.push_back(std::move(m));
  }
  out["motors"] = std::move(motors);
  json::Value joints = json::Value::array();
  for (int i = 0; i < t.n; ++i) {
    json::Value q = json::Value::object();
    q["name"] = model.joints[static_cast<std::size_t>(i)].name;
    q["velocity"] = json::finite_or_null(lim->velocity[i]);
    q["velocity_alone"] = json::finite_or_null(lim->velocity_alone[i]);
    q["acceleration"] = json::finite_or_null(lim->acceleration[i]);
    q["effort"] = json::finite_or_null(lim->effort[i]);
    q["effort_alone"] = json::finite_or_null(lim->effort_alone[i]);
    joints.push_back(std::move(q));
  }
  out["joints_from_motor_limits"] = std::move(joints);
  return out;
}

}  // namespace

int run_transmission(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& /*err*/) {
  const bool limits = args.flag("--limits");
  const bool units = args.flag("--units");
  const std::string path = robot_path_option(args);
  args.finish();
  if (limits && units) throw cli::UsageError("--limits and --units: one table at a time");
  if (units) {
    // The drives' scaling and binding are the controller's (one loader, one table).
    daemon::print_units_table(out, daemon::joint_units(daemon::load_controller_config(path)));
    return 0;
  }
  const kin::Model model = config::load_robot_model(path);
  const std::optional<tr::Transmission> t = config::load_transmission(path, model);
  if (!t) throw cli::UsageError(path + " has no 'transmission:' section");
  if (limits) {
    out << json::dump(limits_report(*t, model)) << '\n';
    return 0;
  }
  return run_jsonl(in, out, [&](const json::Value& line) {
    check_keys(line, {"motor", "motor_velocity", "motor_acceleration", "joint_effort", "joint",
                      "joint_velocity", "joint_acceleration", "motor_effort"});
    const bool motor = line.contains("motor"), joint = line.contains("joint");
    if (motor == joint) {
      throw InputError(motor ? "give either 'motor' or 'joint', not both"
                             : "missing key 'motor' or 'joint'");
    }
    if (motor) {
      for (const char* k : {"joint_velocity", "joint_acceleration", "motor_effort"}) {
        if (line.contains(k)) {
          throw InputError(std::string("key '") + k + "' belongs with 'joint', not 'motor'");
        }
      }
      return from_motor_side(*t, line);
    }
    for (const char* k : {"motor_velocity", "motor_acceleration", "joint_effort"}) {
      if (line.contains(k)) {
        throw InputError(std::string("key '") + k + "' belongs with 'motor', not 'joint'");
      }
    }
    return from_joint_side(*t, line);
  });
}

}  // namespace jointd::tools
