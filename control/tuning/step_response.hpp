// What a recorded step response says of a loop (jointctl step; docs/controller.md): rise time
// (10–90 %), overshoot, settling time (2 % band), steady-state error, the period of the
// oscillation, and the ω0 / ξ of the second-order loop (4-23) that has that overshoot and period:
//   ξ = −ln(M) / √(π² + ln² M),  ω0 = 2π / (T √(1 − ξ²)).
// And what a model predicts for the same step: the response of a rational transfer function
// (the DC loop's (4-22), with the zero the D path of a cst loop adds for a velocity step; the
// hydraulic loop's (4-37)) simulated and measured by the same analysis, so both columns mean
// the same thing. Pure functions of samples; no I/O.
#pragma once

#include <optional>
#include <span>
#include <vector>

namespace jointd::control::tuning {

struct StepSample {
  double t = 0.0;  // s, from the step
  double y = 0.0;  // the response (position or velocity), the step's units
};

struct StepFigures {
  double initial = 0.0;   // y before the step (the step's start)
  double target = 0.0;    // what the step asked for
  double final = 0.0;     // y at the end (mean over the last tenth of the record)
  double steady_state_error = 0.0;      // target − final
  std::optional<double> rise_time;      // s, 10 % → 90 % of the final change (none: never reached)
  double overshoot = 0.0;               // (peak − final)/(final − initial), ≥ 0
  double peak_time = 0.0;               // s
  std::optional<double> settling_time;  // s: from then on within 2 % of the change (none: never)
  std::optional<double> period;         // s: of the oscillation about final (none: < 2 crossings)
  int crossings = 0;                    // of the final value, used for the period
  std::optional<double> omega0;         // rad/s, from overshoot and period (none: no overshoot)
  std::optional<double> xi;
  bool settled_in_record = false;       // the record ends inside the 2 % band for its last tenth
};

// The record of one step: samples from the step on (t ≥ 0, increasing), its initial value and
// target. Fewer than 8 samples or a zero step: nullopt.
std::optional<StepFigures> analyse_step(std::span<const StepSample> samples, double initial,
                                        double target);

// The ξ and ω0 of (4-23) with overshoot m (0 < m < 1) and damped period T.
double xi_from_overshoot(double m);
double omega0_from_period(double period, double xi);

// The unit-step response of num(s)/den(s) (coefficients from the highest power; den monic after
// normalisation, deg num < deg den), simulated (RK4 on the controllable canonical form) at dt
// for duration, as samples from t = 0.
std::vector<StepSample> transfer_step(std::span<const double> num, std::span<const double> den,
                                      double duration, double dt);

// The DC loop (4-22): ω0²(1 + τ_z s)/(s² + 2ξω0 s + ω0²), τ_z = 0 for a position step.
std::vector<StepSample> dc_loop_step(double omega0, double xi, double tau_z, double duration,
                                     double dt);
// The hydraulic P loop (4-37): K_v ω_h² / (s³ + 2ζ_h ω_h s² + ω_h² s + K_v ω_h²).
std::vector<StepSample> hydraulic_loop_step(double omega_h, double zeta_h, double K_v,
                                            double duration, double dt);

}  // namespace jointd::control::tuning
