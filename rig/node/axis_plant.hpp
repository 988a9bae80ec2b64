// What a drive node drives: a plant with one actuator input and a measured shaft. The node's
// inner loops produce a torque command (N·m at the motor shaft; for a hydraulic axis the valve
// command in per-unit of full spool travel scaled by the rated "torque" 1.0); the plant reports
// position (rad, or m for a cylinder), velocity and the torque it actually delivered. rig/plants'
// models implement it through the adapters below; tests may implement it directly.
#pragma once

#include "rig/plants/dc_motor.hpp"
#include "rig/plants/hydraulic_servo.hpp"

namespace jointd::rig {

struct AxisCommand {
  double torque = 0.0;   // N·m (DC motor) or −1..1 valve command (hydraulic)
  bool enabled = false;  // false: amplifier off (no torque, the axis coasts)
  bool brake = false;    // holding brake engaged (a plant with one holds its shaft)
};

struct AxisMeasurement {
  double position = 0.0;
  double velocity = 0.0;
  double torque = 0.0;
};

// What a valve's own sensors read on a hydraulic axis (a CiA 408 valve node uses them).
struct HydraulicReadings {
  double spool = 0.0;                    // actual spool, per unit of full stroke
  double supply_pressure = 0.0;          // at the valve's P port, Pa
  double nominal_supply_pressure = 0.0;  // as configured, Pa
};

class AxisPlant {
 public:
  virtual ~AxisPlant() = default;
  virtual void step(const AxisCommand& command, double h) = 0;
  virtual AxisMeasurement measure() const = 0;
  // Fault hooks; plants without such a part ignore them.
  virtual void set_locked(bool locked) { (void)locked; }  // stuck brake / locked rotor
  virtual void set_valve_saturated(bool saturated) { (void)saturated; }  // spool stuck at full
  virtual void set_spool_stuck(bool stuck) { (void)stuck; }              // spool stuck where it is
  virtual void set_supply_lost(bool lost) { (void)lost; }  // supply pressure falls to tank
  // A hydraulic plant's valve readings (false: not hydraulic).
  virtual bool hydraulic(HydraulicReadings* out) const {
    (void)out;
    return false;
  }
};

// A DC motor with its amplifier's current loop turning its own rotor (+ a reflected load
// inertia in params.rotor_inertia) against an optional constant load torque.
class DcMotorAxis final : public AxisPlant {
 public:
  DcMotorAxis(DcMotorParams motor, CurrentLoopParams loop, double load_torque = 0.0)
      : motor_(motor), loop_(loop), load_(load_torque) {}
  void step(const AxisCommand& command, double h) override;
  AxisMeasurement measure() const override;
  void set_locked(bool locked) override { locked_ = locked; }
  const DcMotorAxisState& state() const { return state_; }

 private:
  DcMotorParams motor_;
  CurrentLoopParams loop_;
  double load_;
  DcMotorAxisState state_;
  bool locked_ = false;
};

// An electro-hydraulic cylinder: the command is the valve opening (−1..1).
class HydraulicAxis final : public AxisPlant {
 public:
  explicit HydraulicAxis(HydraulicServoParams params)
      : params_(params), state_(hydraulic_centred_state(params)) {}
  void step(const AxisCommand& command, double h) override;
  AxisMeasurement measure() const override;
  void set_valve_saturated(bool saturated) override { faults_.saturated = saturated; }
  void set_spool_stuck(bool stuck) override { faults_.stuck = stuck; }
  void set_supply_lost(bool lost) override { faults_.supply_lost = lost; }
  bool hydraulic(HydraulicReadings* out) const override;
  void set_locked(bool locked) override { locked_ = locked; }
  const HydraulicServoState& state() const { return state_; }
  const HydraulicServoParams& params() const { return params_; }

 private:
  HydraulicServoParams params_;
  HydraulicServoState state_;
  double last_command_ = 0.0;
  bool locked_ = false;
  ValveFaults faults_;
};

}  // namespace jointd::rig
