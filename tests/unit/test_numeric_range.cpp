// softmotion — the numerical range of docs/reliability.md ("Numerical range") at its
// edges: millimetre units with jerks of 1e7, velocities of 1e-15, states one ulp
// either side of a limit, target accelerations exactly on the border of the
// admissible set, motions of more than two hours, magnitudes at the documented
// maximum — all solved and valid (tests/support/reference.hpp) — and one step
// beyond, where each input gets a clear code.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "softmotion/softmotion.hpp"
#include "support/reference.hpp"

namespace softmotion {
namespace {

using testing::ProfileIsValid;

constexpr double kInf = std::numeric_limits<double>::infinity();

double up(double x) { return std::nextafter(x, kInf); }
double down(double x) { return std::nextafter(x, -kInf); }

/// Solve step 1 and expect a valid profile; returns its duration.
double solved(const AxisProblem& p) {
  Profile prof;
  DurationSet ds;
  const Result r = solve_min_time(p, prof, &ds);
  EXPECT_EQ(r, Result::Finished) << describe(validate(p));
  if (r != Result::Finished) return 0;
  EXPECT_TRUE(ProfileIsValid(prof, p));
  EXPECT_EQ(ds.t_min, prof.duration());
  return prof.duration();
}

/// A problem in SI units scaled to other units by `k` (metres -> k units).
AxisProblem scaled(const AxisProblem& p, double k) {
  AxisProblem q = p;
  for (State* s : {&q.current, &q.target}) {
    s->position *= k;
    s->velocity *= k;
    s->acceleration *= k;
  }
  q.limits = AxisLimits{p.limits.max_velocity * k, p.limits.min_velocity * k, p.limits.max_acceleration * k,
                        p.limits.min_acceleration * k, p.limits.max_jerk * k};
  return q;
}

TEST(NumericRangeTest, MillimetreUnitsWithJerksOf1e7TakeTheSameTimeAsMetres) {
  // 1 m/s, 10 m/s², 1e4 m/s³ = 1000 mm/s, 1e4 mm/s², 1e7 mm/s³.
  const AxisProblem si_cases[] = {
      {{0, 0, 0}, {0.3505, 0, 0}, AxisLimits::symmetric(1, 10, 1e4)},
      {{0.012, 0.4, -3}, {-0.25, -0.2, 1.5}, AxisLimits{1, -0.8, 10, -6, 1e4}},
      {{-1.5, 0.999, 9.5}, {2.0, 0.5, 0}, AxisLimits::symmetric(1, 10, 1e4)},  // doomed start (v + a²/2j > 1): brakes
  };
  for (const AxisProblem& si : si_cases) {
    const AxisProblem mm = scaled(si, 1e3);
    EXPECT_EQ(mm.limits.max_jerk, 1e7);
    const double t_si = solved(si), t_mm = solved(mm);
    EXPECT_NEAR(t_mm, t_si, 1e-12 * t_si);
    Profile a, b;
    ASSERT_EQ(solve_min_time(si, a), Result::Finished);
    ASSERT_EQ(solve_min_time(mm, b), Result::Finished);
    for (int k = 0; k <= 16; ++k) {
      const double t = t_si * k / 16;
      EXPECT_NEAR(b.at_time(t).position, 1e3 * a.at_time(t).position, 1e-9 * (1 + std::fabs(b.at_time(t).position)));
      EXPECT_NEAR(b.at_time(t).velocity, 1e3 * a.at_time(t).velocity, 1e-9 * 1e3);
    }
    // Step 2 at the same stretched duration in both units.
    Profile fa, fb;
    ASSERT_EQ(solve_for_duration(si, 1.7 * t_si, fa), Result::Finished);
    ASSERT_EQ(solve_for_duration(mm, 1.7 * t_si, fb), Result::Finished);
    EXPECT_TRUE(ProfileIsValid(fb, mm));
  }
}

TEST(NumericRangeTest, VelocitiesAndDisplacementsOf1e15AreSolved) {
  const AxisLimits l = AxisLimits::symmetric(1, 1, 1);
  solved(AxisProblem{{0, 1e-15, 0}, {1, 0, 0}, l});
  solved(AxisProblem{{0, 0, 0}, {1, 1e-15, 0}, l});
  solved(AxisProblem{{0, -1e-15, 1e-15}, {-1, -1e-15, 0}, l});
  // A displacement below the position tolerance: already there.
  EXPECT_EQ(solved(AxisProblem{{0, 0, 0}, {1e-15, 0, 0}, l}), 0.0);
  // Step 2 of a motion that only has to creep 1e-15.
  const AxisProblem creep{{5, 1e-15, 0}, {5 + 1e-9, 1e-15, 0}, l};
  Profile prof;
  ASSERT_EQ(solve_for_duration(creep, 3.0, prof), Result::Finished);
  EXPECT_TRUE(ProfileIsValid(prof, creep));
}

TEST(NumericRangeTest, StatesOneUlpEitherSideOfALimitAreSolved) {
  const AxisLimits l{1.25, -0.75, 2, -1.5, 3};
  for (double v0 : {up(l.max_velocity), down(l.max_velocity), up(l.min_velocity), down(l.min_velocity)}) {
    solved(AxisProblem{{0, v0, 0}, {1, 0, 0}, l});
    solved(AxisProblem{{0, v0, 0}, {-1, 0.5, 0}, l});
  }
  for (double a0 : {up(l.max_acceleration), down(l.max_acceleration), up(l.min_acceleration), down(l.min_acceleration)}) {
    solved(AxisProblem{{0, 0, a0}, {1, 0, 0}, l});
  }
  // One ulp above a limit is within kLimit: no brake is needed.
  Profile prof;
  ASSERT_EQ(solve_min_time(AxisProblem{{0, up(l.max_velocity), 0}, {10, 0, 0}, l}, prof), Result::Finished);
  EXPECT_EQ(prof.brake_phase_count(), 0);
  // Targets: one ulp above the velocity limit is accepted, 1e-9 above is not.
  solved(AxisProblem{{0, 0, 0}, {2, up(l.max_velocity), 0}, l});
  solved(AxisProblem{{0, 0, 0}, {-2, down(l.min_velocity), 0}, l});
  EXPECT_EQ(validate(AxisProblem{{0, 0, 0}, {2, l.max_velocity + 1e-9, 0}, l}).code, Result::ErrorTargetOutsideLimits);
  EXPECT_EQ(validate(AxisProblem{{0, 0, 0}, {2, 0, l.min_acceleration - 1e-9}, l}).code,
            Result::ErrorTargetOutsideLimits);
}

TEST(NumericRangeTest, TargetAccelerationsExactlyOnTheirBorderAreSolved) {
  const AxisLimits l{1.25, -0.75, 2, -1.5, 3};
  const double j = l.max_jerk;
  for (double vf : {0.0, 0.5, 1.0, -0.5}) {
    const double up_room = std::sqrt(2 * j * (l.max_velocity - vf));   // a²/(2j) = v_max - vf
    const double down_room = std::sqrt(2 * j * (vf - l.min_velocity));  // a²/(2j) = vf - v_min
    // Arriving from the limit (a < 0 from above, a > 0 from below), and holdable
    // exactly up to it after arriving (a > 0 toward v_max, a < 0 toward v_min).
    for (double af : {-up_room, down_room, up_room, -down_room}) {
      if (af > l.max_acceleration || af < l.min_acceleration) continue;
      const AxisProblem p{{0, 0, 0}, {0.7, vf, af}, l};
      ASSERT_TRUE(validate(p).ok()) << "vf " << vf << " af " << af << ": " << describe(validate(p));
      solved(p);
      solved(AxisProblem{{0.3, -0.2, 0.4}, {-0.4, vf, af}, l});
    }
    // A millionth beyond the border: unreachable from rest (the velocity before it
    // would exceed v_max), and unholdable, which is planned unless holdable targets
    // are required.
    const AxisProblem unreachable{{0, 0, 0}, {0.7, vf, -up_room * (1 + 1e-6)}, l};
    AxisProblem unholdable{{0, 0, 0}, {0.7, vf, up_room * (1 + 1e-6)}, l};
    if (up_room * (1 + 1e-6) <= -l.min_acceleration) {
      EXPECT_EQ(validate(unreachable).code, Result::ErrorTargetUnreachable) << vf;
    }
    if (up_room * (1 + 1e-6) <= l.max_acceleration) {
      EXPECT_TRUE(validate(unholdable).ok()) << vf;
      solved(unholdable);
      unholdable.require_holdable_target = true;
      EXPECT_EQ(validate(unholdable).code, Result::ErrorTargetUnholdable) << vf;
    }
  }
}

TEST(NumericRangeTest, MotionsOfMoreThanTwoHoursAreSolved) {
  // 4000 units at 0.5/s: 8000 s.
  const AxisProblem slow{{0, 0, 0}, {4000, 0, 0}, AxisLimits::symmetric(0.5, 0.2, 0.1)};
  EXPECT_GT(solved(slow), 7200.0);
  // A general state far from the target (a long cruise after a brake).
  EXPECT_GT(solved(AxisProblem{{-3, 1.4, 0.9}, {-5500, 0.3, -0.1}, AxisLimits{0.6, -0.7, 1, -0.9, 2}}), 7200.0);
  // Step 2 stretched to 2.5 hours.
  const AxisProblem p{{0, 0.3, 0}, {2, 0, 0}, AxisLimits::symmetric(1, 1, 1)};
  Profile prof;
  ASSERT_EQ(solve_for_duration(p, 9000.0, prof), Result::Finished);
  EXPECT_TRUE(ProfileIsValid(prof, p));
  EXPECT_NEAR(prof.duration(), 9000.0, 1e-9 * 9000);
  // Three synchronised axes with a minimum duration of 2.5 hours.
  Input<3> in;
  in.current_velocity << 0.2, 0, -0.1;
  in.target_position << 3, -2, 0.5;
  in.target_velocity << 0, 0.1, 0;
  in.max_velocity.setConstant(1);
  in.max_acceleration.setConstant(1);
  in.max_jerk.setConstant(1);
  in.minimum_duration = 9000;
  Trajectory<3> t;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  EXPECT_NEAR(t.duration(), 9000.0, 1e-9 * 9000);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(ProfileIsValid(t.profile(i), detail::axis_problem(in, i))) << i;
}

TEST(NumericRangeTest, MagnitudesAtTheDocumentedMaximumAreSolved) {
  const double M = tolerance::kMaxMagnitude;
  // Positions at 1e12 (the tolerances scale with them), the widest limits.
  solved(AxisProblem{{M, 0, 0}, {M - 1e4, 0, 0}, AxisLimits::symmetric(1e6, 1e6, 1e9)});
  solved(AxisProblem{{-M, 0, 0}, {-M + 100, 0, 0}, AxisLimits::symmetric(1, 1, 1)});
  solved(AxisProblem{{M - 1e4, 5e5, -2e5}, {M, 1e5, 0}, AxisLimits::symmetric(1e6, 1e6, 1e9)});
  // The narrowest limits and the widest ratio between them.
  solved(AxisProblem{{0, 0, 0}, {1, 0, 0}, AxisLimits::symmetric(1e-3, 1e-3, 1e-3)});
  solved(AxisProblem{{0, 0, 0}, {1e4, 0, 0}, AxisLimits::symmetric(1e-3, 1e6, 1e9)});
  solved(AxisProblem{{0, 1e6, 0}, {1e4, 0, 0}, AxisLimits::symmetric(1e6, 1e6, 1e9)});
}

TEST(NumericRangeTest, BeyondTheRangeEveryInputGetsAClearCode) {
  const double M = tolerance::kMaxMagnitude;
  const AxisLimits l = AxisLimits::symmetric(1, 1, 1);
  EXPECT_EQ(validate(AxisProblem{{up(M), 0, 0}, {0, 0, 0}, l}).code, Result::ErrorOutOfRange);
  EXPECT_EQ(validate(AxisProblem{{0, 0, 0}, {-up(M), 0, 0}, l}).code, Result::ErrorOutOfRange);
  EXPECT_EQ(validate(AxisProblem{{0, 0, 0}, {1, 0, 0}, AxisLimits::symmetric(1, 1, 2e12)}).code, Result::ErrorOutOfRange);
  // A start state whose brake travels beyond 1e12.
  const AxisProblem brake{{0, 0, 1856206.829323021},
                          {-5.8930002759646264e-05, 0, 0},
                          {2.0697006226862764, -0.018740688171416407, 493871.6528617533, -10.91657791101219,
                           0.63175592659062185}};
  const Validation v = validate(brake, 0);
  EXPECT_EQ(v.code, Result::ErrorOutOfRange);
  EXPECT_EQ(v.field, Field::CurrentAcceleration);
  // A start that covers more than 1e4 before it can turn lies beyond the range,
  // whatever its target: from rest at a = J·(1.5e4)^(1/3) it covers exactly
  // (2/3) a³/J² = 1e4 with the jerk at its limit against it (fuzzing: a = 1.16e6
  // against a jerk of 2e6 covers 2.5e5, and double precision missed its target).
  Profile prof;
  const AxisLimits slow{1e3, -1e3, 100, -100, 1};
  EXPECT_FALSE(detail::beyond_supported_range(AxisProblem{{0, 0, 24}, {0, 0, 0}, slow}, 0));   // covers 9216
  EXPECT_TRUE(detail::beyond_supported_range(AxisProblem{{0, 0, 25}, {0, 0, 0}, slow}, 0));    // covers 10417
  EXPECT_TRUE(detail::beyond_supported_range(AxisProblem{{0, 0, -25}, {0, 0, 0}, slow}, 0));   // the same backwards
  EXPECT_FALSE(detail::beyond_supported_range(AxisProblem{{0, -10, 24}, {0, 0, 0}, slow}, 0)); // heading back first
  // Beyond the range: a valid profile or ErrorOutOfRange, never a wrong answer.
  auto refused_or_valid = [&prof](const AxisProblem& p) {
    const Result r = solve_min_time(p, prof);
    EXPECT_TRUE(r == Result::ErrorOutOfRange || (r == Result::Finished && ProfileIsValid(prof, p))) << to_string(r);
  };
  const AxisProblem momentum{{0, -1.0000000000000001e-15, 1161396.6007815965},
                             {-0.25435027516071085, 0.26051572131065631, -1.0000000000000001e-15},
                             {0.56532774159251198, -331466.36054791766, 3.5236288563323668, -1000000,
                              2034659.0557144254}};
  EXPECT_TRUE(detail::beyond_supported_range(momentum, 0));
  refused_or_valid(momentum);
  // And a start whose velocity, once its acceleration is gone, takes more than 1e4
  // to stop at the acceleration limit (fuzzing): from rest at a = -5.2e4 against a
  // jerk of 1.4e6 it heads for v = -1000, which a_max = 1.08 stops over 4.6e5.
  EXPECT_FALSE(detail::beyond_supported_range(AxisProblem{{0, 0, -1}, {0, 0, 0}, slow}, 0));  // heads for -0.5
  const AxisProblem heading{{0, 0, -52430.616028775024},
                            {-1.0069102649404451, 0, 0},
                            {567.71632159231831, -999.96486542088076, 1.0815787272499298, -1000000,
                             1374533.0422183438}};
  EXPECT_TRUE(detail::beyond_supported_range(heading, 0));
  refused_or_valid(heading);
  // A motion of 2e12 s (stopping from -9.4e5 at 0.25): refused, not answered wrongly.
  refused_or_valid(AxisProblem{{-0.078026259426228595, -938992.08468538302, -0.089166425972412422},
                               {-0.84569854180483994, 0, 0},
                               {1.0068041365642, -963983.45730335242, 0.25029004694830398, -0.25029004694830387,
                                0.25073013289501128}});
  // Durations: requested beyond kMaxDuration.
  EXPECT_EQ(solve_for_duration(AxisProblem{{0, 0, 0}, {1, 0, 0}, l}, up(tolerance::kMaxDuration), prof),
            Result::ErrorInvalidDuration);
  EXPECT_EQ(solve_velocity_for_duration(State{}, 0.5, 0, l, up(tolerance::kMaxDuration), prof),
            Result::ErrorInvalidDuration);
  // Limits far below the range (1e-9) or above it (1e9 velocities): a valid profile
  // or a clear code, never a wrong answer.
  for (const AxisProblem& p : {AxisProblem{{0, 0, 0}, {1e-6, 0, 0}, AxisLimits::symmetric(1e-9, 1e-9, 1e-9)},
                               AxisProblem{{0, 1e9, 0}, {0, -1e9, 0}, AxisLimits::symmetric(1e9, 1e9, 1e11)}}) {
    const Result rr = solve_min_time(p, prof);
    if (rr == Result::Finished) {
      EXPECT_TRUE(std::isfinite(prof.duration()));
      EXPECT_TRUE(std::isfinite(prof.end_state().position));
    } else {
      EXPECT_TRUE(rr == Result::ErrorOutOfRange) << to_string(rr);
    }
  }
}

}  // namespace
}  // namespace softmotion
