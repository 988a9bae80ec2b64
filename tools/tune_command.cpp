// jointctl tune --robot FILE|NAME [--omega W] [--zeta Z] [--joint N] (docs/jointctl.md): per axis
// one JSON object with what the book's models say of its loop now
// (controller_config/servo_gains.hpp, the table `jointd --check-config` prints) and the gains that
// give the wanted loop, kept within the limits:
//   DC axes: ω0 = √(K/J), ξ = C/(2√(JK)); ω0 ≤ ½ the lowest mechanical mode, ξ ≥ what the motor's
//     own damping gives. Defaults: ω0 at that bound, ξ = 0.7.
//   hydraulic axes: --omega is the velocity gain K_v (1/s, the loop's bandwidth); K_v below
//     ½ of 2 ζ_h ω_h (a gain margin of 2). Default: that. ζ is the oil column's, not a gain's.
// A wanted loop outside the limits gets an "error" sentence beside the proposal at the limit,
// and exit status 1.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cli/joint_option.hpp"
#include "controller_config/controller_config.hpp"
#include "controller_config/servo_gains.hpp"
#include "tools/commands.hpp"
#include "tools/json.hpp"
#include "tools/robot_input.hpp"

namespace jointd::tools {

namespace {

namespace tuning = control::tuning;
using Loop = daemon::AxisGains::Loop;

constexpr double kDefaultXi = 0.7;
constexpr double kHydraulicMargin = 0.5;  // K_v ≤ this × 2 ζ_h ω_h

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::string label(const daemon::AxisGains& r) {
  return "joint " + std::to_string(r.joint + 1) + " (" + r.name + ")";
}

json::Value dc_axis(const daemon::AxisGains& r, std::optional<double> omega,
                    std::optional<double> zeta, bool& refused) {
  json::Value o = json::Value::object();
  const tuning::DcAxis& a = *r.dc_axis;
  o["J_motor"] = tuning::motor_side_inertia(a);
  o["omega_mech"] = json::finite_or_null(r.omega_mech);
  if (r.dc) {
    o["now"] = json::Value::object();
    o["now"]["omega0"] = r.dc->omega0;
    o["now"]["xi"] = r.dc->xi;
  } else if (r.loop == Loop::kVelocity) {
    o["now"] = json::Value::object();
    o["now"]["bandwidth"] = r.velocity_bandwidth;
  }
  const double w_max = tuning::kResonanceFraction * r.omega_mech;
  std::string error;
  if (!omega && !std::isfinite(w_max)) {
    o["error"] = label(r) + ": a rigid drive train (no stiffness): give --omega";
    refused = true;
    return o;
  }
  double w = omega.value_or(w_max);
  if (w > w_max) {
    error = label(r) + ": the wanted omega0 " + fmt(w) + " rad/s is above " + fmt(w_max) +
            " rad/s, half the lowest mechanical mode (" + fmt(r.omega_mech) +
            " rad/s): the loop would excite the drive train's spring";
    w = w_max;
  }
  json::Value p = json::Value::object();
  if (r.loop == Loop::kVelocity) {
    p["Pgain"] = w;  // the csv loop is first order: its bandwidth is Pgain
    p["bandwidth"] = w;
  } else {
    const double xi = zeta.value_or(kDefaultXi);
    tuning::DcGainProposal g = tuning::dc_gains_for(a, w, xi);
    if (!g.xi_reachable && error.empty())
      error = label(r) + ": the wanted xi " + fmt(xi) + " is below " + fmt(g.xi_min) +
              ", the damping the motor has at omega0 " + fmt(w) +
              " rad/s without a D gain (that would need a negative Dgain)";
    const bool voltage = a.amplifier == tuning::DcAmplifier::kVoltage;
    p[voltage ? "kp" : "Pgain"] = g.gains.K_p;
    p[voltage ? "kd" : "Dgain"] = g.gains.K_D;
    p["omega0"] = g.loop.omega0;
    p["xi"] = g.loop.xi;
    if (voltage && g.gains.K_D > 0.0)
      p["note"] = "drives.plants position_loop has kp only: without kd the loop's xi is " +
                  fmt(tuning::dc_position_loop(a, {.K_p = g.gains.K_p}).xi);
    if (r.loop == Loop::kDrive)
      p["note"] = "drive " + r.drive + " closes its own loop (csp): these are jointd's gains "
                  "for it in cst (controller.pid." + r.drive + ")";
  }
  o["proposed"] = std::move(p);
  if (!error.empty()) {
    o["error"] = error;
    refused = true;
  }
  return o;
}

json::Value hydraulic_axis(const daemon::AxisGains& r, std::optional<double> omega,
                           bool& refused) {
  json::Value o = json::Value::object();
  const tuning::HydraulicLoop& h = *r.hydraulic;
  o["omega_h"] = h.plant.omega_h;
  o["zeta_h"] = h.plant.zeta_h;
  o["K_v_limit"] = h.K_v_limit;
  if (r.has_velocity_gain) {
    o["now"] = json::Value::object();
    o["now"]["K_v"] = h.K_v;
  }
  const double kv_max = kHydraulicMargin * h.K_v_limit;
  double kv = omega.value_or(kv_max);
  if (kv > kv_max) {
    o["error"] = label(r) + ": the wanted K_v " + fmt(kv) + " 1/s is above " + fmt(kv_max) +
                 " 1/s, half the stability limit 2 zeta_h w_h = " + fmt(h.K_v_limit) +
                 " 1/s of (4-37)" + (kv >= h.K_v_limit ? ": the loop would be unstable" : "");
    refused = true;
    kv = kv_max;
  }
  json::Value p = json::Value::object();
  p["Pgain"] = tuning::hydraulic_gain_for(*r.cylinder, kv) / std::abs(r.per_joint);
  p["K_v"] = kv;
  o["proposed"] = std::move(p);
  return o;
}

}  // namespace

int run_tune(cli::Args& args, std::istream& /*in*/, std::ostream& out, std::ostream& /*err*/) {
  const std::string path = robot_path_option(args);
  const std::optional<std::string> joint_text = args.option("--joint");
  const auto positive = [&](const char* name, double max) -> std::optional<double> {
    const double v = args.number_option(name, std::numeric_limits<double>::quiet_NaN());
    if (std::isnan(v)) return std::nullopt;  // not given
    if (!(v > 0.0) || v > max)
      throw cli::UsageError(std::string(name) + ": expected a number in (0, " + fmt(max) + "], got " +
                       fmt(v));
    return v;
  };
  const std::optional<double> omega = positive("--omega", 1e6);
  const std::optional<double> zeta = positive("--zeta", 10.0);
  args.finish();
  const daemon::ControllerConfig c = daemon::load_controller_config(path);
  int only = -1;
  if (joint_text) {
    std::vector<std::string> names;
    for (const kin::Joint& joint : c.robot.joints) names.push_back(joint.name);
    only = cli::joint_index("--joint", *joint_text, names);
  }
  bool refused = false;
  for (const daemon::AxisGains& r : daemon::servo_gains(c)) {
    if (only >= 0 && r.joint != only) continue;
    json::Value o = json::Value::object();
    o["joint"] = r.joint + 1;
    o["name"] = r.name;
    o["drive"] = r.drive;
    o["gains_from"] = r.source;
    json::Value body;
    if (r.loop == Loop::kHydraulic) {
      o["kind"] = "hydraulic";
      body = hydraulic_axis(r, omega, refused);
    } else if (r.dc_axis) {
      o["kind"] = "dc";
      body = dc_axis(r, omega, zeta, refused);
    } else {
      o["kind"] = "none";
      body = json::Value::object();
      body["error"] = label(r) + ": " + daemon::kNoAxisModel;
      refused = true;
    }
    for (const auto& [k, v] : body.items()) o[k] = v;
    out << json::dump(o) << '\n';
  }
  return refused ? 1 : 0;
}

}  // namespace jointd::tools
