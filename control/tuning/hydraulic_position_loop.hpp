// The electro-hydraulic position loop as the book models it (ch. 4 §5.2, fig. 4-20): an amplifier
// of gain K_1 opens a four-way spool valve, the valve feeds a double-acting cylinder, the
// cylinder moves the load. Linearised about the centred piston and closed spool (x = 0), the
// valve-to-position transfer is third order (4-36)
//   Y/X = (1/τ1) ω_h² / (s (s² + 2ζ_h ω_h s + ω_h²))
// with V the total oil volume, M = m + m_p, c1 = K√((P_s − P_t)/2) the flow gain (4-27) and
// c_t = c2 + 2L_m the flow-pressure and leakage coefficient (c2 = 0 at x = 0):
//   ω_h² = 2B(2A² + b c_t)/(V M),  2ζ_h ω_h = b/M + 2B c_t/V,  τ1 = (2A² + b c_t)/(2 A c1).
// (The book prints ω_h without the square root; spec §7 erratum.) Closed with a P loop, the
// velocity gain is K_v = K_1 x_max/τ1 (1/s) and the third-order loop (4-37) is stable only for
//   K_v < 2 ζ_h ω_h   (Routh–Hurwitz on s³ + 2ζ_h ω_h s² + ω_h² s + K_v ω_h²; the valve's own
// lag is not in it).
#pragma once

namespace jointd::control::tuning {

struct HydraulicCylinder {
  double B = 1.4e9;     // bulk modulus, Pa
  double A = 2e-3;      // piston area, m² (symmetric cylinder)
  double V = 1e-3;      // total oil volume of both chambers with the piston centred, m³
  double M = 100.0;     // m + m_p, kg
  double b = 0.0;       // viscous friction, N·s/m
  double L_m = 0.0;     // leakage across the piston, m³/(s·Pa)
  double c1 = 0.0;      // flow gain at x = 0 (4-27), m²/s
  double x_max = 1e-3;  // spool travel at a full valve command, m
};

struct HydraulicLinear {
  double omega_h = 0.0;  // rad/s
  double zeta_h = 0.0;
  double tau1 = 0.0;  // s: ẏ = x/τ1 (m/s per m of spool) below ω_h
};

HydraulicLinear hydraulic_linear(const HydraulicCylinder& c);

struct HydraulicLoop {
  HydraulicLinear plant;
  double K_1 = 0.0;        // valve command (fraction of full spool) per metre of error
  double K_v = 0.0;        // 1/s
  double K_v_limit = 0.0;  // 2 ζ_h ω_h, 1/s
  bool stable = true;      // K_v < K_v_limit
};

HydraulicLoop hydraulic_position_loop(const HydraulicCylinder& c, double K_1);

// The K_1 that gives the velocity gain K_v.
double hydraulic_gain_for(const HydraulicCylinder& c, double K_v);

}  // namespace jointd::control::tuning
