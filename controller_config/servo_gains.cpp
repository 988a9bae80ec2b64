#include "controller_config/servo_gains.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

#include "controller_config/units_table.hpp"
#include "kinematics/data.hpp"
#include "kinematics/mass_matrix.hpp"
#include "kinematics/transmission/compliance.hpp"
#include "rig/plants/hydraulic_servo.hpp"

namespace jointd::daemon {

namespace tuning = control::tuning;
using control::servo::AxisMode;

namespace {

tuning::DcMotor dc_motor(const rig::DcMotorParams& m) {
  return {.R_a = m.resistance,
          .K_a = m.torque_constant,
          .K_b = m.back_emf_constant,
          .J_m = m.rotor_inertia,
          .f = m.viscous_friction};
}

// What an electric axis' row needs of its plant: an arm axis' (drives: plants: axes:) or a
// drive's own (drives: plants: drives:, a motor turning its joint without a modelled spring).
struct ElectricPlant {
  const rig::DcMotorParams* motor = nullptr;
  rig::FlexsplineParams flexspline{};   // stiffness 0: none
  std::optional<double> position_gain;  // V/rad, the book's voltage P loop (arm axes only)
};

ElectricPlant electric_plant(const rig::AxisPlantConfig& a) {
  return {&a.electric.motor, a.electric.flexspline, a.position_gain};
}

ElectricPlant electric_plant(const rig::DrivePlantConfig& d) {
  return {&d.motor, {}, std::nullopt};
}

void electric_row(const ControllerConfig& c, const ElectricPlant& plant, double J_L, AxisGains& r) {
  const auto k = static_cast<std::size_t>(r.joint);
  tuning::DcAxis axis;
  axis.motor = dc_motor(*plant.motor);
  axis.i = r.per_joint;
  axis.J_L = J_L;
  const double i2 = r.per_joint * r.per_joint;
  // The spring: the transmission's stiffness at the motor, else the plant's flexspline.
  r.spring = c.has_transmission && r.joint < static_cast<int>(c.drive_train.motors.size())
                 ? transmission::motor_side_stiffness(c.drive_train, r.joint)
                 : 0.0;
  if (r.spring <= 0.0 && plant.flexspline.stiffness > 0.0)
    r.spring = plant.flexspline.stiffness / (plant.flexspline.ratio * plant.flexspline.ratio);
  r.omega_mech = tuning::lowest_mechanical_mode(r.spring, J_L / i2);
  const control::PidParameters& pid = c.pid[k];
  if (plant.position_gain) {
    r.loop = AxisGains::Loop::kDcVoltage;
    r.source = "drives.plants.axes[" + std::to_string(r.joint) + "].position_loop.kp";
    axis.amplifier = tuning::DcAmplifier::kVoltage;
    r.dc_gains = {.K_p = *plant.position_gain, .K_D = 0.0};
  } else if (c.mode[k] == AxisMode::kTorque) {
    r.loop = AxisGains::Loop::kDcTorque;
    r.source = "controller.pid." + r.drive;
    axis.amplifier = tuning::DcAmplifier::kCurrent;
    r.dc_gains = {.K_p = pid.pgain, .K_D = pid.dgain};
  } else {
    // csv / csp: what a cst loop would be is still what `jointctl tune` proposes.
    axis.amplifier = tuning::DcAmplifier::kCurrent;
  }
  r.dc_axis = axis;
  if (r.loop == AxisGains::Loop::kDcVoltage || r.loop == AxisGains::Loop::kDcTorque) {
    r.dc = tuning::dc_position_loop(axis, r.dc_gains);
    r.resonance = tuning::resonance_margin(r.omega_mech, r.dc->omega0);
  }
}

void hydraulic_row(const ControllerConfig& c, const rig::HydraulicServoParams& plant,
                   AxisGains& r) {
  const auto k = static_cast<std::size_t>(r.joint);
  r.cylinder = rig::hydraulic_cylinder(plant);
  r.loop = AxisGains::Loop::kHydraulic;
  // A cst drive's "torque" on a valve is the valve command (1 = full spool, its rated torque
  // 1.0: rig/node/axis_plant.hpp), so Pgain per motor unit × motor units per metre is K_1.
  double K_1 = 0.0;
  if (c.mode[k] == AxisMode::kTorque || c.mode[k] == AxisMode::kSpool) {
    K_1 = c.pid[k].pgain * std::abs(r.per_joint);
    r.has_velocity_gain = true;
    r.source = "controller.pid." + r.drive + ".Pgain";
  } else {
    r.source = "the drive's own loop";
  }
  r.hydraulic = tuning::hydraulic_position_loop(*r.cylinder, K_1);
}

}  // namespace

std::vector<AxisGains> servo_gains(const ControllerConfig& c, const VectorJ* pose) {
  const int n = c.robot.nq;
  const std::vector<JointUnits> units = joint_units(c);
  VectorJ mid(n);
  for (int j = 0; j < n; ++j) {
    const auto& l = c.robot.joints[static_cast<std::size_t>(j)].limits;
    mid[j] = 0.5 * (l.position_min + l.position_max);
  }
  kin::Data data(c.robot);
  const MatrixJ M = kin::mass_matrix(c.robot, data, pose && pose->size() == n ? *pose : mid);
  std::vector<AxisGains> rows;
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    AxisGains r;
    r.joint = j;
    r.name = c.robot.joints[k].name;
    r.unit = c.robot.joints[k].type == kin::JointType::kRevolute ? "rad" : "m";
    const DriveBinding& d = c.drives[k];
    r.drive = c.canopen.buses[d.bus].nodes[d.node].name;
    if (k < units.size()) r.per_joint = units[k].per_joint;
    r.omega_mech = std::numeric_limits<double>::infinity();
    // The axis' plant: the arm's axes: entry, else its drive's own entry (a mixed arm).
    const rig::AxisPlantConfig* plant =
        c.plants && k < c.plants->axes.size() ? &c.plants->axes[k] : nullptr;
    const rig::DrivePlantConfig* own = nullptr;
    if (!plant && c.plants)
      for (const rig::DrivePlantConfig& entry : c.plants->drives)
        if (entry.name == r.drive && entry.kind) own = &entry;
    const bool hydraulic = plant ? plant->kind == rig::PlantKind::kHydraulic
                                 : own && *own->kind == rig::PlantKind::kHydraulic;
    if (hydraulic) {
      hydraulic_row(c, plant ? plant->hydraulic : own->hydraulic, r);
    } else {
      if (plant) electric_row(c, electric_plant(*plant), M(j, j), r);
      if (own) electric_row(c, electric_plant(*own), M(j, j), r);
      if (c.mode[k] == AxisMode::kVelocity && r.loop != AxisGains::Loop::kDcVoltage) {
        r.loop = AxisGains::Loop::kVelocity;
        r.source = "controller.pid." + r.drive + ".Pgain";
        r.velocity_bandwidth = c.pid[k].pgain;
        r.resonance = tuning::resonance_margin(r.omega_mech, r.velocity_bandwidth);
      } else if (c.mode[k] == AxisMode::kPosition && r.loop == AxisGains::Loop::kNone) {
        r.loop = AxisGains::Loop::kDrive;
        r.source = "the drive's own loop";
      }
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

namespace {

const char* loop_name(AxisGains::Loop l) {
  switch (l) {
    case AxisGains::Loop::kNone: return "no model";
    case AxisGains::Loop::kDrive: return "drive (csp)";
    case AxisGains::Loop::kVelocity: return "P -> csv";
    case AxisGains::Loop::kDcVoltage: return "P voltage";
    case AxisGains::Loop::kDcTorque: return "PD torque";
    case AxisGains::Loop::kHydraulic: return "P valve";
  }
  return "";
}

std::string fixed(double v, int precision) {
  if (std::isinf(v)) return "rigid";
  std::ostringstream o;
  o << std::setprecision(precision) << v;
  return o.str();
}

}  // namespace

void print_servo_gains(std::ostream& out, const std::vector<AxisGains>& rows) {
  bool any_dc = false, any_hydraulic = false;
  for (const AxisGains& r : rows) {
    any_hydraulic |= r.loop == AxisGains::Loop::kHydraulic;
    any_dc |= r.loop != AxisGains::Loop::kHydraulic;
  }
  out << "servo loops from the models (ch. 4 §5; load at mid-range; docs/controller.md, \"Gains "
         "from the models\"):\n";
  if (any_dc) {
    out << "  joint        loop         J motor kg.m2  K N.m/rad   C N.m.s/rad  w0 rad/s  xi      "
           "w_mech rad/s  w_mech/w0  gains from\n";
    for (const AxisGains& r : rows) {
      if (r.loop == AxisGains::Loop::kHydraulic) continue;
      out << "  " << std::left << std::setw(13) << r.name << std::setw(13) << loop_name(r.loop)
          << std::right;
      const double J = r.dc_axis ? tuning::motor_side_inertia(*r.dc_axis) : 0.0;
      out << std::setw(13) << (r.dc_axis ? fixed(J, 4) : "-");
      if (r.dc) {
        out << std::setw(11) << fixed(r.dc->K, 4) << std::setw(13) << fixed(r.dc->C, 4)
            << std::setw(10) << fixed(r.dc->omega0, 4) << std::setw(8) << fixed(r.dc->xi, 3);
      } else if (r.loop == AxisGains::Loop::kVelocity) {
        out << std::setw(11) << "-" << std::setw(13) << "-" << std::setw(10)
            << fixed(r.velocity_bandwidth, 4) << std::setw(8) << "1st";
      } else {
        out << std::setw(11) << "-" << std::setw(13) << "-" << std::setw(10) << "-"
            << std::setw(8) << "-";
      }
      out << std::setw(14) << (r.dc_axis ? fixed(r.omega_mech, 4) : "-") << std::setw(11)
          << (r.resonance ? fixed(r.resonance->ratio, 3) : "-") << "  " << r.source;
      if (r.resonance && !r.resonance->ok) out << "  (below 2: the loop excites the spring)";
      out << '\n';
    }
  }
  if (any_hydraulic) {
    out << "  joint        w_h rad/s  zeta_h   tau1 s      K_v 1/s   limit 2 zeta_h w_h 1/s  "
           "gains from\n";
    for (const AxisGains& r : rows) {
      if (r.loop != AxisGains::Loop::kHydraulic) continue;
      const tuning::HydraulicLoop& h = *r.hydraulic;
      out << "  " << std::left << std::setw(13) << r.name << std::right << std::setw(9)
          << fixed(h.plant.omega_h, 4) << std::setw(9) << fixed(h.plant.zeta_h, 3)
          << std::setw(10) << fixed(h.plant.tau1, 3) << std::setw(11)
          << (r.has_velocity_gain ? fixed(h.K_v, 4) : "-") << std::setw(24)
          << fixed(h.K_v_limit, 4) << "  " << r.source << '\n';
    }
  }
}

std::vector<std::string> unstable_loops(const std::vector<AxisGains>& rows) {
  std::vector<std::string> out;
  for (const AxisGains& r : rows) {
    std::ostringstream o;
    o << std::setprecision(4);
    if (r.loop == AxisGains::Loop::kHydraulic && r.has_velocity_gain && !r.hydraulic->stable) {
      const tuning::HydraulicLoop& h = *r.hydraulic;
      o << "joint " << r.name << ": " << r.source << " " << h.K_1 / std::abs(r.per_joint)
        << " gives the velocity gain K_v = " << h.K_v << " 1/s, not below the stability limit "
        << "2 zeta_h w_h = " << h.K_v_limit << " 1/s of (4-37) (w_h " << h.plant.omega_h
        << " rad/s, zeta_h " << h.plant.zeta_h
        << "): the loop oscillates with growing amplitude; Pgain below "
        << tuning::hydraulic_gain_for(*r.cylinder, h.K_v_limit) / std::abs(r.per_joint);
    } else if (r.dc && (r.dc_gains.K_p < 0.0 || r.dc->C <= 0.0)) {
      if (r.dc_gains.K_p < 0.0)
        o << "joint " << r.name << ": " << r.source << " gain " << r.dc_gains.K_p
          << " is negative: the position loop (4-22) is positive feedback";
      else
        o << "joint " << r.name << ": " << r.source << " gives the damping C = " << r.dc->C
          << " N.m.s/rad, not above 0: the position loop (4-22) oscillates with growing "
             "amplitude; Dgain above "
          << r.dc_gains.K_D - r.dc->C;
    }
    if (!o.str().empty()) out.push_back(o.str());
  }
  return out;
}

}  // namespace jointd::daemon
