#include "control/tuning/step_response.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/tuning/dc_position_loop.hpp"

namespace jointd::control::tuning {
namespace {

// The closed form of the unit-step response of (4-23), under-damped: the reference the analysis
// is checked against (written out here, not taken from the library).
double second_order(double w0, double xi, double t) {
  const double r = std::sqrt(1.0 - xi * xi), wd = w0 * r, s = xi * w0;
  return 1.0 - std::exp(-s * t) * (std::cos(wd * t) + s / wd * std::sin(wd * t));
}

// A record of a step from y0 by amp, sampled every dt for duration; counts > 0 quantises y to
// that resolution (an encoder).
std::vector<StepSample> record(double w0, double xi, double y0, double amp, double dt,
                               double duration, double resolution = 0.0) {
  std::vector<StepSample> s;
  for (int k = 0; k * dt <= duration; ++k) {
    const double t = k * dt;
    double y = y0 + amp * second_order(w0, xi, t);
    if (resolution > 0) y = std::round(y / resolution) * resolution;
    s.push_back({t, y});
  }
  return s;
}

// The figures by brute force on the closed form at 1 µs: the true values.
struct Truth {
  double rise = 0, settling = 0;
};
Truth truth(double w0, double xi, double duration) {
  Truth r;
  double t10 = -1;
  for (double t = 0; t <= duration; t += 1e-6) {
    const double y = second_order(w0, xi, t);
    if (t10 < 0 && y >= 0.1) t10 = t;
    if (r.rise == 0 && y >= 0.9) r.rise = t - t10;
    if (std::abs(y - 1.0) > 0.02) r.settling = t;
  }
  return r;
}

struct Case {
  double w0, xi, dt;
};

class KnownLoop : public ::testing::TestWithParam<Case> {};

TEST_P(KnownLoop, FiguresAndImpliedOmega0XiAreTheLoops) {
  const Case c = GetParam();
  const double duration = 10.0 / (c.xi * c.w0);  // e^-10: settled well inside 2 %
  const auto s = record(c.w0, c.xi, 0.3, -0.01, c.dt, duration);
  const auto f = analyse_step(s, 0.3, 0.29);
  ASSERT_TRUE(f);
  const SecondOrderStep model = second_order_step(c.w0, c.xi);
  const Truth tr = truth(c.w0, c.xi, duration);
  EXPECT_NEAR(f->overshoot, model.overshoot, 0.003 * model.overshoot + 1e-4);
  ASSERT_TRUE(f->period);
  EXPECT_NEAR(*f->period, model.period, 0.002 * model.period);
  ASSERT_TRUE(f->xi && f->omega0);
  EXPECT_NEAR(*f->xi, c.xi, 0.005 * c.xi);
  EXPECT_NEAR(*f->omega0, c.w0, 0.005 * c.w0);
  ASSERT_TRUE(f->rise_time);
  // Linear interpolation between samples: within a tenth of a sample (3.5 samples a rise at
  // 80 rad/s and 4 ms).
  EXPECT_NEAR(*f->rise_time, tr.rise, 0.1 * c.dt + 0.002 * tr.rise);
  ASSERT_TRUE(f->settling_time);
  EXPECT_NEAR(*f->settling_time, tr.settling, c.dt);
  EXPECT_NEAR(f->steady_state_error, 0.0, 1e-6);
  EXPECT_TRUE(f->settled_in_record);
  EXPECT_GE(f->crossings, 2);
}

// ω0 as the waist's and a PUMA joint's; ξ from lightly damped to well damped; sampled at 1 kHz
// and 250 Hz (4 ms: 20 samples a period at 80 rad/s).
INSTANTIATE_TEST_SUITE_P(Loops, KnownLoop,
                         ::testing::Values(Case{80.0, 0.113, 0.004}, Case{80.0, 0.113, 0.001},
                                           Case{20.0, 0.3, 0.001}, Case{20.0, 0.3, 0.004},
                                           Case{12.0, 0.5, 0.001}, Case{40.0, 0.05, 0.001}));

TEST(StepResponse, AnEncodersCountsDoNotMakeCrossingsOfTheirOwn) {
  // 0.01 rad step read in 1.5e-5 rad counts (PUMA j1 through its reducer): within 2 %.
  const double w0 = 20.0, xi = 0.3;
  const auto s = record(w0, xi, 0.0, 0.01, 0.001, 2.0, 1.5e-5);
  const auto f = analyse_step(s, 0.0, 0.01);
  ASSERT_TRUE(f && f->xi && f->omega0 && f->period);
  EXPECT_NEAR(*f->xi, xi, 0.02 * xi);
  EXPECT_NEAR(*f->omega0, w0, 0.02 * w0);
  EXPECT_LE(f->crossings, 8);  // e^-ξω0t falls to 0.5 % in ≈ 4 periods: no count noise after
}

TEST(StepResponse, OverdampedHasNoOvershootPeriodOrImpliedXi) {
  const double w0 = 20.0, xi = 1.3;
  const auto s = dc_loop_step(w0, xi, 0.0, 2.0, 0.001);
  const auto f = analyse_step(s, 0.0, 1.0);
  ASSERT_TRUE(f);
  EXPECT_LT(f->overshoot, 1e-6);
  EXPECT_FALSE(f->period);
  EXPECT_FALSE(f->xi);
  EXPECT_FALSE(f->omega0);
  ASSERT_TRUE(f->rise_time);
  ASSERT_TRUE(f->settling_time);
  EXPECT_GT(*f->settling_time, *f->rise_time);
}

TEST(StepResponse, SteadyStateErrorIsTargetLessFinal) {
  // A loop that settles 2 % short (a P loop against a constant load, say).
  auto s = record(20.0, 0.4, 1.0, 0.098, 0.001, 3.0);
  const auto f = analyse_step(s, 1.0, 1.1);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->final, 1.098, 1e-5);
  EXPECT_NEAR(f->steady_state_error, 0.002, 1e-5);
  // The overshoot is against the change the loop made, as (4-23)'s.
  EXPECT_NEAR(f->overshoot, second_order_step(20.0, 0.4).overshoot, 1e-3);
}

TEST(StepResponse, TooShortOrZeroStepIsNoAnalysis) {
  const auto s = record(20.0, 0.3, 0.0, 0.01, 0.001, 0.005);
  EXPECT_FALSE(analyse_step(s, 0.0, 0.01));  // 6 samples
  const auto l = record(20.0, 0.3, 0.0, 0.01, 0.001, 1.0);
  EXPECT_FALSE(analyse_step(l, 0.5, 0.5));
}

TEST(StepResponse, ASettlingThatOutlastsTheRecordSaysSo) {
  const auto s = record(20.0, 0.05, 0.0, 0.01, 0.001, 1.0);  // e^-1 left at the end
  const auto f = analyse_step(s, 0.0, 0.01);
  ASSERT_TRUE(f);
  EXPECT_FALSE(f->settled_in_record);
}

TEST(TransferStep, TheDcLoopIsTheClosedFormAndItsZeroAddsOvershoot) {
  const double w0 = 30.0, xi = 0.3;
  const auto s = dc_loop_step(w0, xi, 0.0, 1.0, 1e-4);
  double worst = 0;
  for (const StepSample& p : s) worst = std::max(worst, std::abs(p.y - second_order(w0, xi, p.t)));
  EXPECT_LT(worst, 1e-8);
  // With a zero (the D path a cst loop's velocity step goes through): more overshoot, the same
  // final value.
  const auto z = analyse_step(dc_loop_step(w0, xi, 0.02, 2.0, 1e-4), 0.0, 1.0);
  ASSERT_TRUE(z);
  EXPECT_GT(z->overshoot, second_order_step(w0, xi).overshoot + 0.05);
  EXPECT_NEAR(z->final, 1.0, 1e-6);
}

TEST(TransferStep, TheHydraulicLoopSettlesBelowItsLimitAndGrowsAbove) {
  // reach of hydraulic2: ω_h 278.6 rad/s, ζ_h 0.0253, limit 2 ζ_h ω_h = 14.1 1/s.
  const double wh = 278.6, zh = 0.0253, limit = 2 * zh * wh;
  const auto below = analyse_step(hydraulic_loop_step(wh, zh, 0.5 * limit, 3.0, 1e-5), 0, 1);
  ASSERT_TRUE(below);
  EXPECT_NEAR(below->final, 1.0, 1e-3);
  // Dominated by the pole near −K_v: a first-order rise 10→90 % of ln 9 / K_v.
  ASSERT_TRUE(below->rise_time);
  EXPECT_NEAR(*below->rise_time, std::log(9.0) / (0.5 * limit), 0.05 * std::log(9.0) / (0.5 * limit));
  const auto above = hydraulic_loop_step(wh, zh, 1.5 * limit, 3.0, 1e-5);
  double late = 0;
  for (const StepSample& p : above)
    if (p.t > 2.5) late = std::max(late, std::abs(p.y - 1.0));
  EXPECT_GT(late, 1.0);
}

TEST(TransferStep, BadShapesGiveNoSamples) {
  const double num[] = {1.0, 2.0};
  const double den[] = {1.0, 1.0};
  EXPECT_TRUE(transfer_step(num, den, 1.0, 0.01).empty());  // not strictly proper
  const double ok[] = {1.0};
  EXPECT_TRUE(transfer_step(ok, den, 1.0, 0.0).empty());
  EXPECT_EQ(transfer_step(ok, den, 1.0, 0.01).size(), 101u);
}

}  // namespace
}  // namespace jointd::control::tuning
