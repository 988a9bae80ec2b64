#include "daemon/startup.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "controller_config/units_table.hpp"
#include "drivers/canopen/bus_budget.hpp"
#include "kinematics/transmission/transmission_limits.hpp"

namespace jointd::daemon {
namespace {

bool is_loopback(const std::string& uri) { return uri.rfind("loopback://", 0) == 0; }

// A joint limit the motors cannot deliver through the transmission (both at once, anywhere in
// the range) would let the planner ask for what the drives cannot do.
void check_motor_limits(const ControllerConfig& c, std::vector<std::string>& refusals) {
  const auto derived = transmission::joint_limits_from_motors(c.drive_train, c.robot);
  if (!derived) return;
  for (int i = 0; i < c.robot.nq; ++i) {
    const kin::Joint& j = c.robot.joints[static_cast<std::size_t>(i)];
    const double s = j.type == kin::JointType::kRevolute ? 180.0 / M_PI : 1.0;
    std::ostringstream o;
    if (j.limits.velocity > derived->velocity[i] * (1 + 1e-9))
      o << "joint " << j.name << ": velocity limit " << j.limits.velocity * s
        << " exceeds what its motors deliver (" << derived->velocity[i] * s << ")";
    else if (j.limits.effort > derived->effort[i] * (1 + 1e-9))
      o << "joint " << j.name << ": effort limit " << j.limits.effort
        << " exceeds what its motors deliver (" << derived->effort[i] << ")";
    if (!o.str().empty()) refusals.push_back(o.str());
  }
}

// The encoder-jump check (control/safety) faults on a step larger than the fastest motion one
// cycle allows: an encoder whose single count is that coarse at the joint faults at rest.
void check_resolution(const ControllerConfig& c, std::vector<std::string>& refusals) {
  const std::vector<JointUnits> units = joint_units(c);
  for (std::size_t j = 0; j < units.size(); ++j) {
    const double step = c.supervisor.max_step[j];
    if (units[j].count_at_joint < step) continue;
    const double s = 1e3;  // mrad or mm
    const char* u = units[j].unit == "rad" ? " mrad" : " mm";
    std::ostringstream o;
    o << "joint " << units[j].joint << ": one encoder count is " << units[j].count_at_joint * s
      << u << " at the joint, not less than the " << step * s << u
      << " per cycle the encoder-jump check allows (1.5 x velocity limit x (1 + velocity_margin)"
         " x cycle): a count would read as a jump; more counts_per_rev or a larger ratio";
    refusals.push_back(o.str());
  }
}

}  // namespace

Startup prepare_startup(const StartupOptions& o) {
  Startup s;
  const std::string name = o.config.value_or("puma560");
  // The file's buses decide when neither the command line nor a missing --config does: all
  // loopback:// is the in-process rig (a loopback hub has nobody else on it).
  const bool forced = o.in_process_rig || !o.config || (o.bus_uri && is_loopback(*o.bus_uri));
  s.config = load_controller_config(name, forced ? std::nullopt : o.bus_uri);
  const auto& buses = s.config.canopen.buses;
  std::size_t loopbacks = 0;
  for (const auto& b : buses) loopbacks += is_loopback(b.uri) ? 1 : 0;
  s.in_process = forced || (!o.bus_uri && loopbacks == buses.size());
  if (!s.in_process && !o.bus_uri && loopbacks > 0)
    s.refusals.push_back(
        "canopen.buses: " + std::to_string(loopbacks) + " of " + std::to_string(buses.size()) +
        " buses are loopback:// (the in-process rig) and the others are not: the rig serves "
        "all of a file's buses or none");

  check_motor_limits(s.config, s.refusals);
  check_resolution(s.config, s.refusals);
  s.gains = servo_gains(s.config);
  for (std::string& r : unstable_loops(s.gains)) s.refusals.push_back(std::move(r));
  {
    std::ostringstream table;
    std::string errors;
    if (!canopen::check_bus_budgets(buses, s.config.canopen.cycle_rate_hz, table, &errors)) {
      std::istringstream lines(errors);
      for (std::string l; std::getline(lines, l);)
        if (!l.empty()) s.refusals.push_back(l);
    }
    s.bus_budget = table.str();
  }
  if (s.in_process) {
    try {
      s.rig = std::make_unique<InProcessRig>(s.config.file);
      s.rig_notes = s.rig->rig().notes();
    } catch (const std::invalid_argument& e) {
      s.refusals.push_back("in-process rig: " + std::string(e.what()));
    }
  }
  return s;
}

}  // namespace jointd::daemon
