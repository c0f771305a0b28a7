// softmotion — solver/solver.hpp: settle_acceleration, the motion after a
// trajectory's end that brings its acceleration to zero within the limits
// (docs/online.md "After the end").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "softmotion/core/tolerance.hpp"
#include "softmotion/solver/solver.hpp"
#include "support/random_problems.hpp"

namespace softmotion {
namespace {

using testing::g17;

// The paper's linear limits (§IV): 0.9 m/s³, 0.3 m/s², 0.15 m/s.
constexpr AxisLimits kPaper = AxisLimits::symmetric(0.15, 0.3, 0.9);

std::string describe(const State& s, const AxisLimits& l) {
  return "end {" + g17(s.position) + ", " + g17(s.velocity) + ", " + g17(s.acceleration) + "}, limits {" +
         g17(l.max_velocity) + ", " + g17(l.min_velocity) + ", " + g17(l.max_acceleration) + ", " +
         g17(l.min_acceleration) + ", " + g17(l.max_jerk) + "}";
}

// Checks the settling profile of `end`, sampled at 2000 instants and at every phase
// border: it starts at `end`, |jerk| = max_jerk, the acceleration stays within its
// limits, the velocity never passes the larger of its limit and the state's own peak
// v ± a²/(2 max_jerk), and it ends at a = 0 exactly — on the velocity it settles at
// when the state is holdable, on the velocity limit it would cross otherwise — after
// which at_time continues at that velocity.
void expect_settles(const State& end, const AxisLimits& l) {
  const std::string what = describe(end, l);
  Profile p;
  ASSERT_EQ(settle_acceleration(end, l, p), Result::Finished) << what;
  const double a0 = end.acceleration, v0 = end.velocity, j = l.max_jerk;
  const double peak = v0 + a0 * std::fabs(a0) / (2 * j);  // where a single ramp to a = 0 ends
  const double tv = tolerance::scaled(tolerance::kLimit, std::fmax(l.max_velocity, -l.min_velocity));
  const double ta = tolerance::scaled(tolerance::kLimit, std::fmax(l.max_acceleration, -l.min_acceleration));
  const bool hold = holdable(end, l);
  EXPECT_EQ(p.start_state().position, end.position) << what;
  EXPECT_EQ(p.start_state().velocity, end.velocity) << what;
  EXPECT_EQ(p.start_state().acceleration, end.acceleration) << what;
  EXPECT_EQ(p.end_state().acceleration, 0.0) << what;
  if (a0 == 0) {
    EXPECT_EQ(p.phase_count(), 0) << what;
  }
  if (hold) {
    EXPECT_LE(p.phase_count(), 1) << what;
    EXPECT_EQ(p.brake_phase_count(), 0) << what;
    EXPECT_NEAR(p.end_state().velocity, peak, 1e-12 * (1 + std::fabs(peak))) << what;
  } else {
    EXPECT_GT(p.brake_phase_count(), 0) << what;
    EXPECT_NEAR(p.end_state().velocity, a0 > 0 ? l.max_velocity : l.min_velocity, tv) << what;
  }
  const double v_hi = std::fmax(l.max_velocity, peak) + tv, v_lo = std::fmin(l.min_velocity, peak) - tv;
  const int samples = 2000;
  for (int k = 0; k <= samples + p.phase_count(); ++k) {
    const double t = k <= samples ? p.duration() * k / samples : p.phase_start_time(k - samples - 1);
    const Sample s = p.at_time(t);
    ASSERT_LE(std::fabs(s.jerk), j) << what << " t " << g17(t);
    ASSERT_LE(s.acceleration, l.max_acceleration + ta) << what << " t " << g17(t);
    ASSERT_GE(s.acceleration, l.min_acceleration - ta) << what << " t " << g17(t);
    ASSERT_LE(s.velocity, v_hi) << what << " t " << g17(t);
    ASSERT_GE(s.velocity, v_lo) << what << " t " << g17(t);
    if (hold) {
      ASSERT_LE(s.velocity, l.max_velocity + tv) << what << " t " << g17(t);
      ASSERT_GE(s.velocity, l.min_velocity - tv) << what << " t " << g17(t);
    }
  }
  // Then the velocity it ended with, exactly, for as long as one likes.
  for (const double after : {1e-3, 1.0, 1e4}) {
    const Sample s = p.at_time(p.duration() + after);
    EXPECT_EQ(s.acceleration, 0.0) << what;
    EXPECT_EQ(s.jerk, 0.0) << what;
    EXPECT_EQ(s.velocity, p.end_state().velocity) << what;
  }
}

TEST(SettleAccelerationTest, AZeroAccelerationIsKeptAsItIs) {
  Profile p;
  ASSERT_EQ(settle_acceleration(State{1.5, 0.1, 0.0}, kPaper, p), Result::Finished);
  EXPECT_EQ(p.phase_count(), 0);
  const Sample s = p.at_time(10.0);
  EXPECT_EQ(s.position, 1.5 + 10.0 * 0.1);
  EXPECT_EQ(s.velocity, 0.1);
  EXPECT_EQ(s.acceleration, 0.0);
}

TEST(SettleAccelerationTest, AHoldableEndStateRampsItsAccelerationToZero) {
  // v + a²/(2j) = 0.05 + 0.04/1.8 < 0.15: one ramp of a/j at -j.
  Profile p;
  ASSERT_EQ(settle_acceleration(State{0.0, 0.05, 0.2}, kPaper, p), Result::Finished);
  ASSERT_EQ(p.phase_count(), 1);
  EXPECT_EQ(p.phase(0).jerk, -0.9);
  EXPECT_DOUBLE_EQ(p.phase(0).duration, 0.2 / 0.9);
  EXPECT_NEAR(p.end_state().velocity, 0.05 + 0.04 / 1.8, 1e-15);
  expect_settles(State{0.0, 0.05, 0.2}, kPaper);
  expect_settles(State{0.0, 0.05, -0.2}, kPaper);    // decelerating: down to 0.05 - 0.04/1.8
  expect_settles(State{0.0, 0.14, -0.3}, kPaper);    // from high, away from the limit it is near
  expect_settles(State{0.0, -0.15, 0.0}, kPaper);    // on the limit
}

TEST(SettleAccelerationTest, AnUnholdableEndStateBrakesOntoTheVelocityLimit) {
  // v + a²/(2j) = 0.14 + 0.04/1.8 = 0.162 > 0.15: the velocity rises to 0.162 while
  // a falls to zero at -j, goes on falling to -sqrt(j (0.162 - 0.15)), then returns to
  // zero at +j exactly at 0.15.
  Profile p;
  ASSERT_EQ(settle_acceleration(State{2.0, 0.14, 0.2}, kPaper, p), Result::Finished);
  ASSERT_EQ(p.phase_count(), 2);
  EXPECT_EQ(p.phase(0).jerk, -0.9);
  EXPECT_EQ(p.phase(1).jerk, 0.9);
  const double c = 0.14 + 0.04 / 1.8;
  EXPECT_NEAR(p.phase(1).duration, std::sqrt(0.9 * (c - 0.15)) / 0.9, 1e-14);
  EXPECT_NEAR(p.end_state().velocity, 0.15, 1e-15);
  EXPECT_NEAR(p.at_time(0.2 / 0.9).velocity, c, 1e-15);  // the peak, as a = 0 is crossed
  expect_settles(State{2.0, 0.14, 0.2}, kPaper);
  expect_settles(State{2.0, -0.14, -0.2}, kPaper);  // the mirror, onto min_velocity
  // A peak deceleration beyond min_acceleration: -j, a hold at a_min, +j.
  const AxisLimits narrow{1.0, -1.0, 1.0, -0.2, 1.0};
  ASSERT_EQ(settle_acceleration(State{0.0, 0.9, 0.9}, narrow, p), Result::Finished);
  EXPECT_EQ(p.phase_count(), 3);
  EXPECT_EQ(p.phase(1).jerk, 0.0);
  expect_settles(State{0.0, 0.9, 0.9}, narrow);
  // A forward-only axis decelerating towards 0 faster than it can stop there.
  expect_settles(State{0.0, 0.02, -0.3}, AxisLimits{0.15, 0.0, 0.3, -0.3, 0.9});
}

TEST(SettleAccelerationTest, RandomEndStatesSettleWithinTheLimits) {
  testing::Rng rng(testing::test_seed() + 720);
  const long runs = testing::scaled_cases(2000);
  std::printf("[ settle ] seed %llu, %ld states\n", static_cast<unsigned long long>(testing::test_seed() + 720), runs);
  long unholdable = 0;
  for (long run = 0; run < runs; ++run) {
    AxisLimits l = testing::random_limits(rng, rng.chance(0.3));
    if (rng.chance(0.2)) l.max_jerk *= rng.log_uniform(1.0, 1e8);
    State s{rng.uniform(-5, 5), rng.uniform(l.min_velocity, l.max_velocity),
            rng.uniform(l.min_acceleration, l.max_acceleration)};
    if (rng.chance(0.1)) s.velocity = rng.chance(0.5) ? l.max_velocity : l.min_velocity;
    unholdable += !holdable(s, l);
    expect_settles(s, l);
    if (::testing::Test::HasFatalFailure()) return;
  }
  std::printf("[ settle ] %ld of them unholdable\n", unholdable);
  EXPECT_GT(unholdable, runs / 20);
}

TEST(SettleAccelerationTest, AnInvalidInputIsRefusedAndLeavesTheProfile) {
  Profile p(State{7.0, 0.0, 0.0});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(settle_acceleration(State{0.0, nan, 0.1}, kPaper, p), Result::ErrorNotFinite);
  EXPECT_EQ(settle_acceleration(State{2e12, 0.0, 0.1}, kPaper, p), Result::ErrorOutOfRange);
  EXPECT_EQ(settle_acceleration(State{0.0, 0.0, 0.1}, AxisLimits::symmetric(0.15, 0.3, -1.0), p),
            Result::ErrorInvalidLimit);
  EXPECT_EQ(p.start_state().position, 7.0);
}

}  // namespace
}  // namespace softmotion
