// The rest-to-rest profile through speed zones: one zone is the planner's own profile; with
// several, every sampled state keeps the limits of the zone it is in, the motion is continuous,
// and it ends at rest at the last zone's end.
#include "control/planner/zoned_profile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "control/planner/planner.hpp"
#include "planner_checks.hpp"
#include "tests/support/alloc_counter.hpp"

namespace jointd::control::planner {
namespace {

SpeedZones zones_of(std::initializer_list<SpeedZone> list) {
  SpeedZones z;
  for (const SpeedZone& s : list) z.zone[static_cast<std::size_t>(z.count++)] = s;
  return z;
}

const SpeedZone& zone_at(const SpeedZones& z, double s) {
  for (int k = 0; k < z.count; ++k)
    if (s <= z.zone[static_cast<std::size_t>(k)].end) return z.zone[static_cast<std::size_t>(k)];
  return z.zone[static_cast<std::size_t>(z.count - 1)];
}

// Samples the profile every dt: the worst share of the limits of the zone each sample is in
// (speed, acceleration, jerk) and the largest jump between samples beyond what the limits allow.
struct Sampled {
  double speed = 0, acceleration = 0, jerk = 0;
  bool monotone = true, continuous = true;
  double end_position = 0, end_speed = 0;
};

Sampled sample(const SpeedZones& z, const ZonedProfile& p, double dt = 1e-4) {
  Sampled r;
  double last_s = 0, last_v = 0, last_a = 0;
  double amax = 0, jmax = 0;
  for (int k = 0; k < z.count; ++k) {
    amax = std::max(amax, z.zone[static_cast<std::size_t>(k)].acceleration);
    jmax = std::max(jmax, z.zone[static_cast<std::size_t>(k)].jerk);
  }
  for (double t = 0; t <= p.duration + dt; t += dt) {
    double s, v, a, j;
    p.state_at(t, s, v, a, j);
    const SpeedZone& at = zone_at(z, s);
    r.speed = std::max(r.speed, v / at.speed);
    r.acceleration = std::max(r.acceleration, std::abs(a) / at.acceleration);
    r.jerk = std::max(r.jerk, std::abs(j) / at.jerk);
    if (s < last_s - 1e-12 || v < -1e-12) r.monotone = false;
    if (std::abs(v - last_v) > amax * dt * 1.001 || std::abs(a - last_a) > jmax * dt * 1.001)
      r.continuous = false;
    last_s = s;
    last_v = v;
    last_a = a;
  }
  double s, v, a, j;
  p.state_at(p.duration, s, v, a, j);
  r.end_position = s;
  r.end_speed = v;
  return r;
}

void expect_within(const Sampled& r, double length) {
  EXPECT_LE(r.speed, 1 + 1e-9);
  EXPECT_LE(r.acceleration, 1 + 1e-9);
  EXPECT_LE(r.jerk, 1 + 1e-9);
  EXPECT_TRUE(r.monotone);
  EXPECT_TRUE(r.continuous);
  EXPECT_NEAR(r.end_position, length, 1e-12 * std::max(1.0, length));
  EXPECT_EQ(r.end_speed, 0.0);
}

TEST(ZonedProfile, OneZoneIsThePlannersRestToRestProfile) {
  Planner planner(1e-3);
  test::Rng rng(7);
  for (int n = 0; n < 500; ++n) {
    const double L = rng.uniform(1e-3, 2.0), V = rng.uniform(0.05, 2.0);
    const double A = rng.uniform(0.1, 10.0), J = rng.uniform(1.0, 100.0);
    ZonedProfile p;
    ASSERT_EQ(plan_zoned(zones_of({{L, V, A, J}}), p), Result::kWorking);
    InputParameter in;
    in.dofs = 1;
    in.target_position[0] = L;
    in.max_velocity[0] = V;
    in.max_acceleration[0] = A;
    in.max_jerk[0] = J;
    Trajectory t;
    ASSERT_FALSE(is_error(planner.calculate(in, t)));
    EXPECT_NEAR(p.duration, t.duration, 1e-9 * t.duration) << L << " " << V << " " << A << " " << J;
    for (double f : {0.1, 0.3, 0.5, 0.8}) {
      JointArray a{}, b{}, c{}, d{};
      t.at_time(f * t.duration, a, b, c, d);
      double s, v, acc, j;
      p.state_at(f * t.duration, s, v, acc, j);
      EXPECT_NEAR(s, a[0], 1e-8 * L);
      EXPECT_NEAR(v, b[0], 1e-7 * V);
    }
  }
}

TEST(ZonedProfile, ASlowZoneIsReachedSlowedAndLeftOnlyInside) {
  // Fast, slow, fast: the motion is at the slow speed by the slow zone's start and speeds up
  // only after its end; elsewhere it reaches the fast zones' speed.
  const SpeedZones z =
      zones_of({{0.3, 0.5, 2.0, 20.0}, {0.4, 0.1, 0.5, 5.0}, {0.8, 0.5, 2.0, 20.0}});
  ZonedProfile p;
  ASSERT_EQ(plan_zoned(z, p), Result::kWorking);
  expect_within(sample(z, p), 0.8);
  EXPECT_NEAR(p.top_speed, 0.5, 1e-12);
  // At the slow zone's borders (found by the position) the speed is the slow one.
  for (double border : {0.3, 0.4}) {
    double lo = 0, hi = p.duration;
    for (int k = 0; k < 100; ++k) {
      const double mid = 0.5 * (lo + hi);
      double s, v, a, j;
      p.state_at(mid, s, v, a, j);
      (s < border ? lo : hi) = mid;
    }
    double s, v, a, j;
    p.state_at(hi, s, v, a, j);
    EXPECT_NEAR(v, 0.1, 1e-6) << border;
    EXPECT_NEAR(a, 0.0, 1e-6) << border;
  }
  // Faster than the whole path at the slow zone's speed (one profile, its lowest limits).
  ZonedProfile uniform;
  ASSERT_EQ(plan_zoned(zones_of({{0.8, 0.1, 0.5, 5.0}}), uniform), Result::kWorking);
  EXPECT_LT(p.duration, 0.5 * uniform.duration);
}

TEST(ZonedProfile, ZonesTooShortToReachTheirSpeedLowerTheBorders) {
  // A short fast zone between slow ones, and short zones at both ends: the passes lower the
  // border speeds so that each change still fits its zone.
  const SpeedZones z = zones_of({{0.002, 1.0, 1.0, 10.0},
                                 {0.05, 0.2, 1.0, 10.0},
                                 {0.051, 2.0, 5.0, 50.0},
                                 {0.3, 0.3, 1.0, 10.0},
                                 {0.3005, 1.0, 1.0, 10.0}});
  ZonedProfile p;
  ASSERT_EQ(plan_zoned(z, p), Result::kWorking);
  expect_within(sample(z, p, 2e-5), 0.3005);
}

TEST(ZonedProfile, RandomZonesKeepTheirLimits) {
  test::Rng rng(11);
  for (int n = 0; n < 300; ++n) {
    SpeedZones z;
    z.count = 1 + static_cast<int>(rng.uniform(0, kMaxSpeedZones - 1e-9));
    double end = 0;
    for (int k = 0; k < z.count; ++k) {
      SpeedZone& s = z.zone[static_cast<std::size_t>(k)];
      end += rng.uniform(1e-4, 0.1);
      s.end = end;
      s.speed = rng.uniform(0.01, 1.0);
      s.acceleration = rng.uniform(0.1, 5.0);
      s.jerk = rng.uniform(1.0, 50.0);
    }
    ZonedProfile p;
    ASSERT_EQ(plan_zoned(z, p), Result::kWorking) << n;
    SCOPED_TRACE(n);
    expect_within(sample(z, p, 5e-5), end);
  }
}

TEST(ZonedProfile, SlowingToAThirdCanTakeLongerThanStopping) {
  // Why each pass bisects on the higher speed: D(u, w) is not monotone in the lower one.
  const double A = 10.0, J = 1.0;  // ramps of ±J only (Δv < A²/J)
  EXPECT_GT(ramp_length(1.0, 1.0 / 3.0, A, J), ramp_length(1.0, 0.0, A, J));
}

TEST(ZonedProfile, BadZonesAreRefused) {
  ZonedProfile p;
  EXPECT_EQ(plan_zoned(SpeedZones{}, p), Result::kErrorInvalidInput);
  EXPECT_EQ(plan_zoned(zones_of({{0.2, 1, 1, 1}, {0.2, 1, 1, 1}}), p),
            Result::kErrorNonPositiveLimit);
  EXPECT_EQ(plan_zoned(zones_of({{0.2, 0, 1, 1}}), p), Result::kErrorNonPositiveLimit);
  EXPECT_EQ(plan_zoned(zones_of({{0.2, 1, NAN, 1}}), p), Result::kErrorNaN);
}

TEST(ZonedProfile, LimitsBetweenTakeTheLowestZonesTouched) {
  const SpeedZones z =
      zones_of({{0.3, 0.5, 2.0, 20.0}, {0.4, 0.1, 0.5, 5.0}, {0.8, 0.5, 3.0, 30.0}});
  EXPECT_EQ(limits_between(z, 0.0, 0.2).acceleration, 2.0);
  EXPECT_EQ(limits_between(z, 0.2, 0.35).jerk, 5.0);
  EXPECT_EQ(limits_between(z, 0.5, 0.6).acceleration, 3.0);
}

TEST(ZonedProfile, PlanningAndEvaluationAllocateNothing) {
  const SpeedZones z =
      zones_of({{0.3, 0.5, 2.0, 20.0}, {0.4, 0.1, 0.5, 5.0}, {0.8, 0.5, 2.0, 20.0}});
  ZonedProfile p;
  double s, v, a, j;
  if (!jointd::test::allocation_counting_available()) GTEST_SKIP() << "sanitizers own malloc";
  jointd::test::AllocationCounter count;
  ASSERT_EQ(plan_zoned(z, p), Result::kWorking);
  p.state_at(0.5 * p.duration, s, v, a, j);
  EXPECT_EQ(count.count(), 0u);
}

}  // namespace
}  // namespace jointd::control::planner
