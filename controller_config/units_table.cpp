#include "controller_config/units_table.hpp"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace jointd::daemon {

std::vector<JointUnits> joint_units(const ControllerConfig& c) {
  const int n = c.robot.nq;
  VectorJ mid(n);
  for (int j = 0; j < n; ++j) {
    const auto& l = c.robot.joints[static_cast<std::size_t>(j)].limits;
    mid[j] = 0.5 * (l.position_min + l.position_max);
  }
  MatrixJ dphi_dq;
  if (transmission::motor_per_joint(c.drive_train, mid, dphi_dq) != transmission::Result::kOk)
    return {};
  const MatrixJ dq_dphi = dphi_dq.inverse();
  std::vector<JointUnits> out;
  for (int j = 0; j < n; ++j) {
    const kin::Joint& joint = c.robot.joints[static_cast<std::size_t>(j)];
    JointUnits u;
    u.joint = joint.name;
    u.unit = joint.type == kin::JointType::kRevolute ? "rad" : "m";
    int main = 0;
    for (int m = 0; m < n; ++m)
      if (std::abs(dphi_dq(m, j)) > std::abs(dphi_dq(main, j))) main = m;
    // Counts per motor unit: a drive's encoder per rad, a valve's transducer per metre (or rad).
    const auto counts_per_motor_unit = [&](int m) {
      const DriveBinding& d = c.drives[static_cast<std::size_t>(m)];
      return d.valve ? c.canopen.valves[d.bus][d.node]->scaling.counts_per_unit
                     : c.canopen.drives[d.bus][d.node].scaling.counts_per_rad;
    };
    const auto mk = static_cast<std::size_t>(main);
    const DriveBinding& d = c.drives[mk];
    const auto& node = c.canopen.buses[d.bus].nodes[d.node];
    u.motor = mk < c.drive_train.motors.size() && !c.drive_train.motors[mk].name.empty()
                  ? c.drive_train.motors[mk].name
                  : "motor " + std::to_string(main + 1);
    u.drive = node.name + " (" + c.canopen.buses[d.bus].name + ", node " +
              std::to_string(node.id) + ")";
    u.per_joint = dphi_dq(main, j);
    for (int m = 0; m < n; ++m) {
      if (m != main && std::abs(dphi_dq(m, j)) > 1e-9 * std::abs(u.per_joint))
        u.others.push_back({m, dphi_dq(m, j)});
      // One count of motor m moves joint j by ∂q_j/∂φ_m / its counts per motor unit.
      u.count_at_joint =
          std::max(u.count_at_joint, std::abs(dq_dphi(j, m)) / counts_per_motor_unit(m));
    }
    u.counts_per_unit = u.per_joint * counts_per_motor_unit(main);
    u.valve = d.valve;
    u.rated_torque = d.valve ? 1.0 : c.canopen.drives[d.bus][d.node].scaling.rated_torque_nm;
    u.rated_at_joint = u.rated_torque * u.per_joint;  // τ_q = (∂φ/∂q)ᵀ τ_φ
    out.push_back(std::move(u));
  }
  return out;
}

void print_units_table(std::ostream& out, const std::vector<JointUnits>& units) {
  out << "units and signs (check before power; at mid-range):\n"
         "  joint        motor -> drive                    +q turns the motor          counts per "
         "joint unit   1 count at the joint   rated torque -> at the joint\n";
  for (const JointUnits& u : units) {
    std::ostringstream turn, counts, count, torque;
    turn << (u.per_joint > 0 ? "positive" : "negative") << " (" << std::setprecision(5)
         << u.per_joint << (u.valve ? " " + u.unit : std::string(" rad")) << "/" << u.unit << ")";
    counts << std::setprecision(6) << u.counts_per_unit << " /" << u.unit;
    count << std::setprecision(3)
          << u.count_at_joint * 1e3
          << (u.unit == "rad" ? " mrad" : " mm");
    if (u.valve)
      torque << "spool: full stroke = 1 (its flow, not a torque)";
    else
      torque << std::setprecision(4) << u.rated_torque << " N·m (1000 ‰) -> " << u.rated_at_joint
             << (u.unit == "rad" ? " N·m" : " N");
    out << "  " << std::left << std::setw(13) << u.joint << std::setw(34)
        << (u.motor + " -> " + u.drive) << std::setw(28) << turn.str() << std::setw(24)
        << counts.str() << std::setw(23) << count.str() << torque.str() << '\n';
    for (const MotorShare& s : u.others)
      out << "    +" << u.joint << " also turns motor " << s.motor + 1 << " by "
          << std::setprecision(5) << s.per_joint << " rad/" << u.unit << '\n';
  }
}

}  // namespace jointd::daemon
