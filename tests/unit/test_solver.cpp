// softmotion — solver/solver.hpp: hand-checked one-axis cases with known durations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "softmotion/core/tolerance.hpp"
#include "softmotion/solver/solver.hpp"
#include "support/random_problems.hpp"
#include "support/reference.hpp"

namespace softmotion {
namespace {

using testing::ProfileIsValid;

// The paper's linear limits (§IV): 0.9 m/s³, 0.3 m/s², 0.15 m/s.
constexpr AxisLimits kPaper = AxisLimits::symmetric(0.15, 0.3, 0.9);

AxisProblem problem(State from, State to, AxisLimits l = kPaper) { return AxisProblem{from, to, l}; }

TEST(SolverTest, RestToRestWithoutReachingAnyLimit) {
  // D = 1 with unit limits: neither a_max nor v_max is reached, T_j = cbrt(D/(2j)), T = 4 T_j.
  const AxisProblem p = problem({0, 0, 0}, {1, 0, 0}, AxisLimits::symmetric(1, 1, 1));
  Profile prof;
  ASSERT_EQ(solve_min_time(p, prof), Result::Finished);
  EXPECT_NEAR(prof.duration(), 4 * std::cbrt(0.5), 1e-12);
  EXPECT_TRUE(ProfileIsValid(prof, p));
}

TEST(SolverTest, PaperPointToPointLasts1833Milliseconds) {
  // 0.15 m with the paper's limits: T_j = A/J = 1/3, T_a = V/A - A/J = 1/6,
  // each half covers 0.0625 m, so T_v = 0.025/0.15 = 1/6; T = 4 T_j + 2 T_a + T_v = 11/6.
  const AxisProblem p = problem({0, 0, 0}, {0.15, 0, 0});
  // With a duration set requested, solve_min_time runs the general enumeration
  // (without, a rest-to-rest problem takes the closed form itself).
  Profile general;
  DurationSet set;
  ASSERT_EQ(solve_min_time(p, general, &set), Result::Finished);
  EXPECT_EQ(set.n_blocked, 0);
  EXPECT_NEAR(general.duration(), 11.0 / 6.0, 1e-12);
  EXPECT_TRUE(ProfileIsValid(general, p));

  RestToRestTimes times;
  Profile closed;
  ASSERT_EQ(solve_rest_to_rest(0.0, 0.15, kPaper, times, closed), Result::Finished);
  EXPECT_NEAR(times.t_j_accel, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(times.t_a_accel, 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(times.t_v, 1.0 / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(times.t_j_decel, times.t_j_accel);
  EXPECT_DOUBLE_EQ(times.t_a_decel, times.t_a_accel);
  EXPECT_NEAR(times.duration, general.duration(), 1e-12);
  EXPECT_TRUE(ProfileIsValid(closed, p));
}

TEST(SolverTest, RestToRestClosedFormAgreesWithTheGeneralSolverBackwardsAndAsymmetric) {
  AxisLimits l{2.0, -1.0, 1.5, -0.5, 3.0};
  for (double target : {-3.0, -0.01, 0.02, 0.7, 5.0}) {
    const AxisProblem p = problem({1.0, 0, 0}, {target, 0, 0}, l);
    Profile general, closed, fast;
    RestToRestTimes times;
    DurationSet set;
    ASSERT_EQ(solve_min_time(p, general, &set), Result::Finished) << target;  // the general enumeration
    ASSERT_EQ(solve_min_time(p, fast), Result::Finished) << target;           // the closed form
    EXPECT_NEAR(fast.duration(), general.duration(), 1e-10) << target;
    EXPECT_TRUE(ProfileIsValid(fast, p)) << target;
    ASSERT_EQ(solve_rest_to_rest(1.0, target, l, times, closed), Result::Finished) << target;
    EXPECT_NEAR(closed.duration(), general.duration(), 1e-10) << target;
    EXPECT_TRUE(ProfileIsValid(closed, p)) << target;
  }
}

// solve_min_time answers rest-to-rest problems by the closed form alone (a lane
// before the general set-up); with a duration set requested the general
// enumeration runs instead. Over random limits, asymmetric ones and forward-only
// axes, and displacements from 1e-6 to 1e3 (every regime of the closed form:
// cruise, both halves with and without an acceleration hold, one of each), both
// give the same duration and the lane's profile is valid.
TEST(SolverTest, RestToRestLaneAgreesWithTheGeneralEnumeration) {
  const std::uint64_t seed = testing::test_seed();
  testing::Rng rng(seed);
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  for (int k = 0; k < 20000; ++k) {
    AxisLimits l = testing::random_limits(rng, true, 0.1, 10.0);
    if (rng.chance(0.1)) l.min_velocity = 0;  // forward-only
    const double start = rng.uniform(-10, 10);
    const double D = (rng.chance(0.5) ? 1 : -1) * rng.log_uniform(1e-6, 1e3);
    const AxisProblem p = problem({start, 0, 0}, {start + D, 0, 0}, l);
    Profile lane, general;
    DurationSet set;
    const Result rl = solve_min_time(p, lane);
    const Result rg = solve_min_time(p, general, &set);
    ASSERT_EQ(rl, rg) << testing::describe_problem(p);
    if (rl != Result::Finished) continue;
    EXPECT_NEAR(lane.duration(), general.duration(), 1e-9 * std::fmax(1.0, general.duration()))
        << testing::describe_problem(p);
    ASSERT_TRUE(ProfileIsValid(lane, p)) << testing::describe_problem(p);
  }
}

// The rest-to-rest lane writes its phase-end states itself (rest_to_rest.cpp,
// write_profile) instead of integrating them phase by phase: they must be the
// states Profile::append integrates from the same phases — bit for bit, unless
// the build contracts a·b + c into one rounding (then within a few ulps).
TEST(SolverTest, RestToRestLaneStoresTheStatesAppendIntegrates) {
  const std::uint64_t seed = testing::test_seed();
  testing::Rng rng(seed);
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  int all_seven = 0, fewer = 0;
  for (int k = 0; k < 20000; ++k) {
    AxisLimits l = testing::random_limits(rng, true, 1e-3, 1e3);
    l.max_jerk = rng.log_uniform(1e-3, 1e6);
    if (rng.chance(0.1)) l.min_velocity = 0;  // forward-only
    const double start = rng.uniform(-1e3, 1e3);
    const double D = (rng.chance(0.5) ? 1 : -1) * rng.log_uniform(1e-6, 1e4);
    const AxisProblem p = problem({start, 0, 0}, {start + D, 0, 0}, l);
    Profile lane;
    if (solve_min_time(p, lane) != Result::Finished) continue;
    Profile integrated(p.current);
    for (int i = 0; i < lane.phase_count(); ++i) {
      ASSERT_TRUE(integrated.append(lane.phase(i).duration, lane.phase(i).jerk));
    }
    all_seven += lane.phase_count() == 7;
    fewer += lane.phase_count() < 7;
    ASSERT_EQ(integrated.phase_count(), lane.phase_count()) << testing::describe_problem(p);
    for (int i = 0; i <= lane.phase_count(); ++i) {
      const State& a = lane.phase_start_state(i);
      const State& b = integrated.phase_start_state(i);
#if defined(__FMA__) || defined(__FP_FAST_FMA)
      const double ulps = 8 * std::numeric_limits<double>::epsilon();
      ASSERT_NEAR(a.position, b.position, ulps * (std::fabs(start) + std::fabs(D))) << testing::describe_problem(p);
      ASSERT_NEAR(a.velocity, b.velocity, ulps * l.max_velocity) << testing::describe_problem(p);
      ASSERT_NEAR(a.acceleration, b.acceleration, ulps * l.max_acceleration) << testing::describe_problem(p);
#else
      ASSERT_EQ(a.position, b.position) << i << " " << testing::describe_problem(p);
      ASSERT_EQ(a.velocity, b.velocity) << i << " " << testing::describe_problem(p);
      ASSERT_EQ(a.acceleration, b.acceleration) << i << " " << testing::describe_problem(p);
#endif
      ASSERT_EQ(lane.phase_start_time(i), integrated.phase_start_time(i)) << i << " " << testing::describe_problem(p);
    }
    ASSERT_TRUE(ProfileIsValid(lane, p)) << testing::describe_problem(p);
  }
  // Profiles with every hold and the cruise, and without some of them (whose
  // slots the lane overwrites), both occur.
  std::printf("%d profiles of 7 phases, %d of fewer\n", all_seven, fewer);
  EXPECT_GT(all_seven, 300);
  EXPECT_GT(fewer, 1000);
}

// Without any hold the closed form's jerk time is cbrt(D / (2 j)) (paper
// §III-A.2), which rest_to_rest.cpp computes by its own cube root: the duration
// must be 4 cbrt(D / (2 j)) within a few ulps, over the whole range of D and j.
TEST(SolverTest, RestToRestWithoutHoldsLastsFourCubeRoots) {
  const std::uint64_t seed = testing::test_seed();
  testing::Rng rng(seed);
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  int checked = 0;
  for (int k = 0; k < 20000; ++k) {
    const double j = rng.log_uniform(1e-3, 1e9);
    const double D = rng.log_uniform(1e-7, 1e4);
    const AxisLimits l = AxisLimits::symmetric(1e6, 1e6, j);
    const double t_j = std::cbrt(0.5 * D / j);
    // No hold: the peak acceleration j t_j and the peak velocity j t_j² stay below the limits.
    if (!(j * t_j < 1e6 && j * t_j * t_j < 1e6)) continue;
    Profile prof;
    ASSERT_EQ(solve_min_time(problem({0, 0, 0}, {D, 0, 0}, l), prof), Result::Finished);
    ASSERT_NEAR(prof.duration(), 4 * t_j, 16 * std::numeric_limits<double>::epsilon() * 4 * t_j)
        << "D " << D << " j " << j;
    ++checked;
  }
  EXPECT_GT(checked, 10000);
}

TEST(SolverTest, PaperTransitionXAxisAndItsBlockedInterval) {
  // Paper §IV-C, X axis: from the cruise of segment 1 (v = 0.15) to the cruise of
  // segment 2 (v = 0.15) over D = 0.0625 + 0.0625 = 0.125 m: pure cruise, T_opt = 5/6 s.
  const AxisProblem p = problem({0, 0.15, 0}, {0.125, 0.15, 0});
  Profile prof;
  DurationSet ds;
  ASSERT_EQ(solve_min_time(p, prof, &ds), Result::Finished);
  EXPECT_NEAR(prof.duration(), 5.0 / 6.0, 1e-12);
  // Slowing down and speeding up again by a jerk-only dip (-j τ, +j 2τ, -j τ) loses
  // 2 j τ³ of distance in 4τ, so 0.15 (4τ) - 1.8 τ³ = 0.125 reaches the target only up
  // to the root τ1 of that cubic; the stop-and-go motion (two 5/6 s pulses of 0.0625 m)
  // works from T_stop = 5/3 s on. In between the durations are blocked.
  double lo = 0.0, hi = 1.0 / 3.0;  // the dip without an acceleration hold: j τ <= a_max
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.6 * mid - 1.8 * mid * mid * mid - 0.125 < 0 ? lo : hi) = mid;
  }
  ASSERT_EQ(ds.n_blocked, 1);
  EXPECT_NEAR(ds.blocked[0].lo, 4 * lo, 1e-10);
  EXPECT_NEAR(ds.blocked[0].hi, 5.0 / 3.0, 1e-10);
  Profile fixed;
  EXPECT_EQ(solve_for_duration(p, 1.0, fixed), Result::Finished);
  EXPECT_TRUE(ProfileIsValid(fixed, p));
  EXPECT_EQ(solve_for_duration(p, 1.3, fixed), Result::ErrorDurationInfeasible);
  EXPECT_EQ(solve_for_duration(p, 2.0, fixed), Result::Finished);
  EXPECT_TRUE(ProfileIsValid(fixed, p));
}

TEST(SolverTest, PaperTransitionZAxis) {
  // Z axis: from rest (segment 1 does not move in Z) to the cruise of segment 2
  // (v = 0.15): D is the acceleration half of segment 2, 0.0625 m, and T_opt = 5/6 s.
  // The paper prints 0.0623 m and 0.84 s from its own rounding.
  const AxisProblem p = problem({0, 0, 0}, {0.0625, 0.15, 0});
  Profile prof;
  ASSERT_EQ(solve_min_time(p, prof), Result::Finished);
  EXPECT_NEAR(prof.duration(), 5.0 / 6.0, 1e-12);
  EXPECT_TRUE(ProfileIsValid(prof, p));
}

TEST(SolverTest, CriticalLengthSelectsTheMotionType) {
  double dc = 0;
  // From rest to the cruise velocity: the acceleration half of the point-to-point motion.
  ASSERT_EQ(critical_length(State{0, 0, 0}, 0.15, 0.0, kPaper, dc), Result::Finished);
  EXPECT_NEAR(dc, 0.0625, 1e-14);
  // A target farther than d_c is a type 1 motion (starts with +j), a nearer one type 2.
  Profile far, near;
  ASSERT_EQ(solve_min_time(problem({0, 0, 0}, {0.2, 0.15, 0}), far), Result::Finished);
  ASSERT_EQ(solve_min_time(problem({0, 0, 0}, {0.03, 0.15, 0}), near), Result::Finished);
  EXPECT_GT(far.phase(0).jerk, 0);
  EXPECT_LT(near.phase(0).jerk, 0);
}

TEST(SolverTest, VelocityInterfaceReachesTheCommandedVelocityInMinimumTime) {
  // 0 -> 0.15 m/s: j ramp to 0.3 m/s² (1/3 s), hold 1/6 s, ramp down (1/3 s).
  Profile prof;
  ASSERT_EQ(solve_velocity(State{0.5, 0, 0}, 0.15, 0.0, kPaper, prof), Result::Finished);
  EXPECT_NEAR(prof.duration(), 5.0 / 6.0, 1e-12);
  EXPECT_NEAR(prof.end_state().velocity, 0.15, 1e-15);
  EXPECT_EQ(prof.end_state().acceleration, 0.0);
  EXPECT_NEAR(prof.end_state().position, 0.5 + 0.0625, 1e-14);
}

TEST(SolverTest, StartAboveTheVelocityLimitBrakesFirst) {
  // The limits were lowered under a moving axis: 0.3 m/s against 0.15 m/s.
  const AxisProblem p = problem({0, 0.3, 0}, {1.0, 0, 0});
  Profile prof;
  ASSERT_EQ(solve_min_time(p, prof), Result::Finished);
  EXPECT_GE(prof.brake_phase_count(), 1);
  EXPECT_LT(prof.phase(0).jerk, 0);
  EXPECT_LE(prof.phase_start_state(prof.brake_phase_count()).velocity, 0.15 + 1e-12);
  EXPECT_TRUE(ProfileIsValid(prof, p));  // checks the limits after the brake
}

TEST(SolverTest, StartDoomedToOvershootBrakesFirst) {
  // Inside the limits now, but with a = 0.3 at v = 0.12 the velocity will pass
  // 0.12 + 0.3²/1.8 = 0.17 > 0.15 whatever the jerk does.
  const AxisProblem p = problem({0, 0.12, 0.3}, {0.5, 0, 0});
  Profile prof;
  ASSERT_EQ(solve_min_time(p, prof), Result::Finished);
  EXPECT_GE(prof.brake_phase_count(), 1);
  EXPECT_TRUE(ProfileIsValid(prof, p));
}

TEST(SolverTest, ABrakeHoldIsPlannedFromTheStateItsRampReallyReached) {
  // Fuzzing: above v_max and decelerating at 2.3e5 against a jerk of 1e9, the start
  // dives to v = -25.9 and must hold a_max = 1.57 for 15 s to climb back to v_min.
  // The ramp up to a_max ends 1.5e-11 off it (cancellation at a jerk of 1e9), and a
  // hold planned for a_max exactly ended 2.2e-10 beyond v_min, outside the
  // admissible set: the brake failed and the solver answered error_no_solution.
  const AxisProblem p{{0.0045726327586733569, 1.5892462980480975, -234270.56044940162},
                      {0.0045726327586733569, 0, 0},
                      {1.5848931924611134, -1.5785577381640246, 1.5707016154117341, -1000000, 1000000000}};
  Profile prof;
  DurationSet ds;
  ASSERT_EQ(solve_min_time(p, prof), Result::Finished);
  EXPECT_TRUE(ProfileIsValid(prof, p));
  ASSERT_EQ(solve_min_time(p, prof, &ds), Result::Finished);
  EXPECT_TRUE(ProfileIsValid(prof, p));
}

TEST(SolverTest, AVelocityPulseFromJustBeyondItsLimitRampsDownToIt) {
  // Fuzzing: a = 1.00027e-3 against a_max = 1e-3 lies beyond the limit by less than
  // its tolerance (a_min = -1e6 sets the scale). The pulse's ramp up to the peak
  // a_max had a negative length, which the profile drops, so the hold ran at a0
  // instead of a_max and 927 s of it ended 2.5e-4 off the target velocity; it ramps
  // down to a_max now. The duration-set path (the enumeration, a_min >> a_max) once
  // dropped the time-optimal candidate here for a ramp of -1.4e-14 s clamped to 0
  // and answered a 5e13-s cruise.
  const AxisProblem p{{-250298.84109273998, -0.92781656603399754, 0.0010002746623941406},
                      {-250298.84109273998, 0, 0},
                      {2.1288510000382987, -1.5785577381640246, 0.001, -1000000, 19669676.060855977}};
  Profile prof;
  ASSERT_EQ(solve_velocity(p.current, 0, 0, p.limits, prof), Result::Finished);
  testing::CheckOptions velocity_only;
  velocity_only.check_position = false;
  EXPECT_TRUE(ProfileIsValid(prof, p, velocity_only));
  EXPECT_LT(prof.phase(0).jerk, 0);
  // Its hold counts that ramp's velocity change with its own sign: with a jerk of
  // 0.024 the ramp down changes the velocity by (a0² - a_max²)/(2j) = 1.1e-8, which
  // counted as a ramp up left the end velocity 2.25e-8 off (fuzzing).
  AxisLimits soft = p.limits;
  soft.max_velocity = 0.020097208076342601;
  soft.min_velocity = -0.56843486160486967;
  soft.max_jerk = 0.024401206875837574;
  const State slow{p.current.position, -0.46513304734465777, p.current.acceleration};
  ASSERT_EQ(solve_velocity(slow, 0, 0, soft, prof), Result::Finished);
  EXPECT_TRUE(ProfileIsValid(prof, AxisProblem{slow, {slow.position, 0, 0}, soft}, velocity_only));
  Profile alone, with_set;
  DurationSet ds;
  ASSERT_EQ(solve_min_time(p, alone), Result::Finished);
  ASSERT_EQ(solve_min_time(p, with_set, &ds), Result::Finished);
  EXPECT_TRUE(ProfileIsValid(alone, p));
  EXPECT_TRUE(ProfileIsValid(with_set, p));
  EXPECT_NEAR(with_set.duration(), alone.duration(), 1e-9 * alone.duration());
}

TEST(SolverTest, ForwardOnlyAxisCannotReachBehindItsStoppingDistance) {
  AxisLimits conveyor{1.0, 0.0, 1.0, -1.0, 1.0};
  Profile prof;
  EXPECT_EQ(solve_min_time(problem({0, 0, 0}, {-0.1, 0, 0}, conveyor), prof), Result::ErrorPositionUnreachable);
  // Moving at 1 m/s it needs at least 1 m to stop (j ramp 1 s down to -1, 1 s back: 1 m).
  EXPECT_EQ(solve_min_time(problem({0, 1, 0}, {0.9, 0, 0}, conveyor), prof), Result::ErrorPositionUnreachable);
  ASSERT_EQ(solve_min_time(problem({0, 1, 0}, {1.0, 0, 0}, conveyor), prof), Result::Finished);
  EXPECT_TRUE(ProfileIsValid(prof, problem({0, 1, 0}, {1.0, 0, 0}, conveyor)));
}

TEST(SolverTest, AlreadyAtTheTargetTakesNoTime) {
  const AxisProblem p = problem({0.3, 0.1, 0.0}, {0.3, 0.1, 0.0});
  Profile prof;
  ASSERT_EQ(solve_min_time(p, prof), Result::Finished);
  EXPECT_EQ(prof.duration(), 0.0);
}

TEST(SolverTest, FixedDurationRejectsDurationsBelowTheMinimumAndBadValues) {
  const AxisProblem p = problem({0, 0, 0}, {0.15, 0, 0});
  Profile prof;
  EXPECT_EQ(solve_for_duration(p, 1.8, prof), Result::ErrorDurationInfeasible);
  EXPECT_EQ(solve_for_duration(p, -1.0, prof), Result::ErrorInvalidDuration);
  EXPECT_EQ(solve_for_duration(p, std::nan(""), prof), Result::ErrorInvalidDuration);
  ASSERT_EQ(solve_for_duration(p, 3.0, prof), Result::Finished);
  EXPECT_NEAR(prof.duration(), 3.0, 1e-12);
  EXPECT_TRUE(ProfileIsValid(prof, p));
}

TEST(SolverTest, TimeScaledRestToRestKeepsThePatternWithLowerLimits) {
  // Paper §III-B.1: stretching the optimum in time lowers jerk, acceleration and velocity together.
  const AxisProblem p = problem({0, 0, 0}, {0.15, 0, 0});
  Profile opt, slow;
  ASSERT_EQ(solve_min_time(p, opt), Result::Finished);
  ASSERT_EQ(solve_for_duration(p, 2 * opt.duration(), slow), Result::Finished);
  ASSERT_EQ(slow.phase_count(), opt.phase_count());
  for (int i = 0; i < opt.phase_count(); ++i) {
    EXPECT_NEAR(slow.phase(i).duration, 2 * opt.phase(i).duration, 1e-12);
    EXPECT_NEAR(slow.phase(i).jerk, opt.phase(i).jerk / 8, 1e-12);
  }
}

// The enumeration behind solve_min_time with a duration set must find the optimum
// that the rest-to-rest closed form (and the type-selected search) finds without it.
// Inputs from fuzz_step1 (tests/fuzz/regression/fuzz_step1/), at full precision.
void expect_same_optimum_with_the_duration_set(const AxisProblem& p) {
  Profile alone, with_set;
  DurationSet set;
  ASSERT_EQ(solve_min_time(p, alone), Result::Finished);
  ASSERT_EQ(solve_min_time(p, with_set, &set), Result::Finished);
  EXPECT_NEAR(with_set.duration(), alone.duration(), 1e-9 * (1 + alone.duration()));
  EXPECT_EQ(set.t_min, with_set.duration());
  EXPECT_TRUE(ProfileIsValid(with_set, p));
}

// Fuzzing (fuzz_sync crash-cda088d0…, axis 1): a start at a0 = sqrt(2 j v_max), whose
// ramp to a = 0 ends on v_max (3.8e-15 beyond it), to v_f = 16.28 over a D 2.3e-11
// (1.007e-3 of the position tolerance) short of the critical length. The type 1
// profile (the velocity pulse, 0.12299562505116973 s) ends within 1e-11 of D; the
// type 2 optimum must dip to v = 1.9 and takes 0.3716 s. The duration set's search
// over both types found the former, the critical length's type selection (a band
// of 1e-3 tol_p) only the latter: both types are searched within tol_p of d_c.
TEST(SolverTest, ATargetWithinThePositionToleranceOfTheCriticalLengthTakesTheShorterType) {
  const AxisProblem p{{0.55686274509803924, 5.7735026918962573e-16, 462.48102002617958},
                      {2.3058390705376777, 16.284197971196871, 0},
                      {18.773593351084298, -18.773593351084298, 3442.3663548154759, -3442.3663548154759,
                       5696.5304905813891}};
  expect_same_optimum_with_the_duration_set(p);
  Profile alone;
  ASSERT_EQ(solve_min_time(p, alone), Result::Finished);
  EXPECT_NEAR(alone.duration(), 0.12299562505116973, 1e-12);
  EXPECT_TRUE(ProfileIsValid(alone, p));
}

TEST(SolverTest, EnumerationFindsARootFarFromItsSearchIntervalsMidpoint) {
  // a_max = 1e-3 against a_min = -5.4e5: the acc0 root a_Q = -2.5e-3 lies 1e8 times
  // nearer zero than the search interval's midpoint, where Newton's 64 steps ended
  // 10 % short; the duration set path answered error_no_solution.
  expect_same_optimum_with_the_duration_set(problem({0.039420985200382896, 0, 0}, {0.039421024229965934, 0, 0},
                                                    {1, -1, 0.0010485754357005066, -537890.06468543864, 1}));
  expect_same_optimum_with_the_duration_set(
      problem({0.039420985200382896, 0, 0}, {0.039421236389026046, 0, 0},
              {1, -331466.36054791766, 0.0010485754357005066, -537890.06468543864, 0.57700695540371139}));
  expect_same_optimum_with_the_duration_set(problem({1.0000000000000001e-15, 0, 0}, {2.511886441509577e-07, 0, 0},
                                                    {1.891665896253746, -1.891665896253746, 0.001, -1000000,
                                                     1.5848931924611134}));
}

TEST(SolverTest, TheTypeSearchKeepsBothTypesWhenAPulseRampIsWithinTheVelocityTolerance) {
  // Fuzzing (fuzz_sync crash-16e35e0a…, axis 5, and crash-0435f32c…, axis 0): from
  // v0 = v_max (a0 = 0) to a target a few ulps from the one-ramp stop to (v_f, a_f):
  // the pulse's first ramp lasts 8.2e-8 s (3.0e-10 s), its velocity change 2.4e-15
  // (3.3e-17). D lies 1.4e-7 (1.35e-10) short of the critical length, so only type
  // 2 was searched without a duration set (its optimum 21.08 s, 10.18 s), where a
  // UDU candidate ending 1e-15 off v_f takes 0.3221 s (1.9158e-4 s).
  const AxisProblem a = problem({5.0000000000000009, 4.8669002581189007, 0},
                                {6.5656772398673908, 4.8481578409411972, -0.11637190363122485},
                                {4.8669002581189025, -4.8669002581189025, 4.8669002581189025, -4.8669002581189025,
                                 0.36127730554583332});
  expect_same_optimum_with_the_duration_set(a);
  const AxisProblem b = problem({0, 0.35094491219762697, -0.0},
                                {6.7234106291583608e-05, 0.35093824684851094, -0.069582488453364219},
                                {0.35094491219762697, -0.35094491219762697, 363.2009828032779, -0.069582488453364219,
                                 363.2009828032779});
  expect_same_optimum_with_the_duration_set(b);
  for (const AxisProblem& p : {a, b}) {
    Profile prof;
    ASSERT_EQ(solve_min_time(p, prof), Result::Finished);
    EXPECT_LT(prof.duration(), 0.33);
    EXPECT_TRUE(ProfileIsValid(prof, p));
  }
}

TEST(SolverTest, TheTypeSearchKeepsBothTypesWhenAPulseHoldIsWithinTheVelocityTolerance) {
  // Fuzzing (fuzz_sync crash-0cc6f127…, axis 5, crash-5c3cf14a…, axis 0, crash-4c97c642…,
  // axis 0; beyond the supported range): the pulse to (v_f, a_f) holds an acceleration
  // limit for a velocity change within the velocity tolerance (6.9e-11 s at a_max =
  // 0.84 for an ulp of v = 4.1e5; 5e-4 s at 0.787 for 3.9e-4 against tol_v = 4.1e-3),
  // and D lies 4.6e-6 (1.6e-6, 7.1e-7) from the critical length, so without a duration
  // set one type alone was searched: its optimum is 1.97e6 s (1.04e6 s), the other
  // type's 6.07e-11 s (5e-4 s), and calculate() refused the common duration.
  const AxisProblem cases[3] = {
      problem({16.450475699382817, 413077.4653919093, -0}, {16.450500776349557, 413077.46539190935, -0.83861346422446736},
              {413077.46539190941, -413077.46539190941, 0.83861346422446714, -0.83861346422446714, 838613464224.46716}),
      problem({10.007381113936589, -94961.098981433039, 0}, {10.007375349070383, -94961.098981433053, 0.19278625162432275},
              {94961.098981433053, -94961.098981433053, 0.1927862516243227, -0.1927862516243227, 192786251624.32269}),
      problem({1.0000000000000001e-15, -410764.122870308, 0.78694692993604787},
              {-205.38207109190992, -410764.12247683451, 0.78694692993604753},
              {410764.122870308, -410764.122870308, 0.78694692993604787, -786.94692993604792, 786.94692993604792}),
  };
  for (const AxisProblem& p : cases) {
    Profile alone, with_set;
    DurationSet set;
    ASSERT_EQ(solve_min_time(p, alone), Result::Finished);
    ASSERT_EQ(solve_min_time(p, with_set, &set), Result::Finished);
    EXPECT_LT(alone.duration(), 1e-3);
    EXPECT_NEAR(alone.duration(), with_set.duration(), 1e-9 * (1 + with_set.duration()));
  }
}

TEST(SolverTest, ATargetAtRestIsWaitedAtFromTheOptimumOn) {
  // Fuzzing (fuzz_sync crash-3bed17b0…, axis 1, and crash-42f1b47b…, axis 0): a
  // target at rest a rounding short of the minimal stopping position (1.4e-13 from
  // v0 = -1; 7.9e-14 after a brake from a0 = a_max = 224 at v0 = 0). The optimum
  // within the tolerances stops there; the exact one overshoots and comes back,
  // 3.3e-7 s (3.5e-7 s) later. Step 2 decided at rounding level and refused every
  // duration between the two, and the duration set blocked them, although waiting
  // at the target after the optimum reaches it at each.
  const AxisProblem problems[2] = {
      problem({0.74509803921568629, -0.99999999999999978, 1.0000000000000001e-15}, {0.65045490528973016, -0.0, -0.0},
              {132.14936473037972, -1, 492571.9452571813, -492571.9452571813, 111.64050044866467}),
      problem({0, -0.0, 224.37647417721382}, {154.16467013578949, -0.0, -0.0},
              {0.11561769772097151, -0.11561769772097151, 224.37647417721382, -224.37647417721382,
               224.37647417721382})};
  const double exact_optimum[2] = {0.18928659339814188, 2.4588847582832796};
  for (int k = 0; k < 2; ++k) {
    const AxisProblem& p = problems[k];
    Profile opt, prof;
    DurationSet ds;
    ASSERT_EQ(solve_min_time(p, opt, &ds), Result::Finished);
    EXPECT_EQ(ds.n_blocked, 0) << k;
    const double t_min = opt.duration();
    for (double T : {t_min, t_min + 1e-9, 0.5 * (t_min + exact_optimum[k]), exact_optimum[k], 2 * t_min}) {
      ASSERT_EQ(solve_for_duration(p, T, prof), Result::Finished) << k << " at " << T;
      EXPECT_NEAR(prof.duration(), T, 1e-12 * T) << k;
      EXPECT_TRUE(ProfileIsValid(prof, p)) << k << " at " << T;
      EXPECT_TRUE(ds.contains(T)) << k << " at " << T;
    }
    EXPECT_EQ(solve_for_duration(p, t_min * (1 - 1e-6), prof), Result::ErrorDurationInfeasible) << k;
  }
}

TEST(SolverTest, AStartAtRestIsWaitedAtBeforeItsOptimum) {
  // Fuzzing (fuzz_sync crash-14b9951e…, axis 0): from rest to v_f = v_max + 1.3e-15
  // (accepted within the limit excess) and a_f = 7.7e-16. The optimum, two ramps,
  // ends at a = 1.9e-8, within the acceleration tolerance; no stretched shape reaches
  // (v_f, a_f) for 3.1e-8 s after it, so step 2 refused those durations and the
  // duration set blocked (4.6453414e-3, 4.6453721e-3) s, while calculate() takes
  // every duration from the optimum on for a start at rest. Waiting at the start
  // first reaches the target at each.
  const AxisProblem p = problem({0, 0, 0}, {0.0050062068786215887, 2.1553666187231606, 7.6541825044320912e-16},
                                {2.1553666187231593, -2.1553666187231593, 6162.8438805822416, -5.3268624710543744,
                                 399526.75880923902});
  Profile opt, prof;
  DurationSet ds;
  ASSERT_EQ(solve_min_time(p, opt, &ds), Result::Finished);
  EXPECT_EQ(ds.n_blocked, 0);
  const double t_min = opt.duration();
  for (double T : {t_min + 1e-9, t_min + 1.5e-8, 0.0046453720631298556, 2 * t_min}) {
    ASSERT_EQ(solve_for_duration(p, T, prof), Result::Finished) << "at " << T;
    EXPECT_NEAR(prof.duration(), T, 1e-12 * T);
    EXPECT_TRUE(ProfileIsValid(prof, p)) << "at " << T;
    EXPECT_TRUE(ds.contains(T)) << "at " << T;
  }
}

TEST(SolverTest, EnumerationRampsIntoAHoldCrossingZeroInTwoPhases) {
  // Forward-only axes, a_max = 1.5e5 against a_min = -0.15 at a jerk of 1e9: the
  // acc1 ramp from a peak of 3.1e4 down to a_min, stored as one phase, ended 7e-12
  // off a_min, and the hold of 6.6 s after it took the velocity 3e-11 below v_min =
  // 0: the time-optimal candidate was rejected and the duration-set path answered
  // 6.5897 s instead of 6.5869 s (34.5974 s instead of 34.5826 s).
  expect_same_optimum_with_the_duration_set(problem(
      {0, 0, 0}, {3.1934851178717754, 0, 0}, {3.5597153742291892, 0, 148650.90037502092, -0.14721118037563091, 1e9}));
  expect_same_optimum_with_the_duration_set(problem({71.852704928517127, 0, 0}, {72.53691159993059, 0, 0},
                                                    {1, 0, 148650.90037502092, -0.0011442030206520791, 1e9}));
}

TEST(SolverTest, EnumerationDoesNotClampAGenuinelyNegativeHold) {
  // From a = a_max = 1e6 to a = a_max with a_min = -318: the UDU profile holds a_max
  // for 1.66e-9 s first; its DUD twin needs that hold at its end, -1.66e-9 s long.
  // Clamped to 0 (within 1e-12 of the 3150-s motion), it ended 1.66e-3 off the
  // target velocity, inside the tolerance of 0.01, and 1.05e-5 s sooner.
  expect_same_optimum_with_the_duration_set(problem({0, -1.0000000000000001e-15, 1000000},
                                                    {2.6158263561908699, 0, 1000000},
                                                    {1000000, -999999.99999999965, 1000000, -317.65872199586579,
                                                     1000000}));
}

// Fuzzing (fuzz_step2): velocity-interface starts whose acceleration equals the
// target's and whose velocity is 1e-15 from it: holding a0 = 5.3e-5 ends within the
// velocity tolerance (1.9e-8) for every T up to 3.6e-4 s, and the degenerate
// reduced-jerk pulse (a ramp height of rounding noise) passed or failed from one
// ulp of T to the next there, so the duration set got blocked intervals out of
// that noise and step 2 refused durations inside the set. The hold is now a shape
// of its own, with a margin, and the noise is not.
TEST(SolverTest, VelocityDurationsOfAHeldStartAreNotRoundingNoise) {
  AxisLimits l;
  l.max_velocity = 1.9121136199363757;
  l.min_velocity = -1.9121136199363757;
  l.max_acceleration = 0.0010449344233134164;
  l.min_acceleration = -0.0010449344233134164;
  l.max_jerk = 0.99999999999999956;
  const State start{-0.69701811950830572, -1.0000000000000001e-15, 5.2920383779312286e-05};
  const double vf = 0, af = 5.2920383779312286e-05;
  Profile opt;
  DurationSet ds;
  ASSERT_EQ(solve_velocity(start, vf, af, l, opt, &ds), Result::Finished);
  EXPECT_EQ(ds.n_blocked, 0);  // every duration from the optimum on: held, or the dip of 4 a0 / j
  AxisProblem p;
  p.current = start;
  p.target = State{start.position, vf, af};
  p.limits = l;
  testing::CheckOptions velocity_only;
  velocity_only.check_position = false;
  for (double T : {2.4437142843281355e-05, 2.1894988576727302e-05, 2.6172270890656103e-09, 2.0852109650889704e-04,
                   1e-4, 3e-4, 1e-3}) {
    Profile prof;
    ASSERT_EQ(solve_velocity_for_duration(start, vf, af, l, T, prof), Result::Finished) << T;
    EXPECT_NEAR(prof.duration(), T, 1e-15);
    EXPECT_TRUE(testing::ProfileIsValid(prof, p, velocity_only)) << T;
  }
}

// Fuzzing (fuzz_step2): a start at a = 960 whose ramp into a cruise passes
// a_min = -1.575. That ramp lands on a_min only within a rounding of 960's size
// (5e-14), and the ramp back to a = 0, computed from a_min, ended the pulse at
// a = -5e-14 rather than 0; the cruise of 8700 s turned that into a velocity
// 5e-10 beyond v_min, and step 2 refused the duration that the set contains.
TEST(SolverTest, PulsesIntoALongCruiseEndAtZeroAcceleration) {
  const AxisProblem p{
      {0, 1.0000000000000002e-10, 960.23124930676829},
      {-0.0010364878184875503, -9.7144514654701197e-17, 960.23124978688395},
      {0.10000000000000001, -0.09999999999999995, 1464.7339735840101, -1.575012098204811, 4610220.2653364008}};
  Profile opt;
  DurationSet ds;
  ASSERT_EQ(solve_min_time(p, opt, &ds), Result::Finished);
  for (double T : {8707.5399164598057, 48.179044140600482, 1000.0}) {
    ASSERT_TRUE(ds.contains(T)) << T;
    Profile prof;
    ASSERT_EQ(solve_for_duration(p, T, prof), Result::Finished) << T;
    EXPECT_TRUE(testing::ProfileIsValid(prof, p)) << T;
  }
  // The velocity interface of the same start, into the same target state.
  Profile vopt;
  DurationSet vds;
  ASSERT_EQ(solve_velocity(p.current, p.target.velocity, p.target.acceleration, p.limits, vopt, &vds),
            Result::Finished);
  const double T = 8710.7156353536502;
  ASSERT_TRUE(vds.contains(T));
  Profile prof;
  EXPECT_EQ(solve_velocity_for_duration(p.current, p.target.velocity, p.target.acceleration, p.limits, T, prof),
            Result::Finished);
}

// A one-axis problem and a duration to ask step 2 for.
struct ProblemAt {
  AxisProblem p;
  double T;
};

// Step 1 with the duration set.
::testing::AssertionResult DurationSetOf(const AxisProblem& p, DurationSet& ds) {
  Profile opt;
  const Result r = solve_min_time(p, opt, &ds);
  if (r != Result::Finished) return ::testing::AssertionFailure() << "step 1: " << to_string(r);
  return ::testing::AssertionSuccess();
}

// T lies in the problem's duration set, and step 2 answers it with a valid profile
// lasting T.
::testing::AssertionResult StepTwoAnswersInsideTheSet(const ProblemAt& c) {
  DurationSet ds;
  const ::testing::AssertionResult set = DurationSetOf(c.p, ds);
  if (!set) return set;
  if (!ds.contains(c.T)) return ::testing::AssertionFailure() << "T = " << c.T << " not in the set";
  Profile prof;
  const Result r = solve_for_duration(c.p, c.T, prof);
  if (r != Result::Finished) return ::testing::AssertionFailure() << "T = " << c.T << ": " << to_string(r);
  if (std::fabs(prof.duration() - c.T) > 1e-12 * c.T) {
    return ::testing::AssertionFailure() << "T = " << c.T << ": the profile lasts " << prof.duration();
  }
  const ::testing::AssertionResult valid = testing::ProfileIsValid(prof, c.p);
  if (!valid) return ::testing::AssertionFailure() << "T = " << c.T << ": " << valid.message();
  return ::testing::AssertionSuccess();
}

// Fuzzing (fuzz_step2, 29 findings): a pulse whose first ramp crosses a large
// acceleration (a0 = -61513, 3.7e5, 179) up to a small limit (a_max = 5.22 at a
// jerk of 1e9) lands off the limit by that ramp's rounding (8.8e-12), and a hold
// computed at the limit instead of the acceleration reached carried the velocity
// 3.2e-12 past v_max over 0.362 s, six times the limit tolerance: every cruise at
// v_max was refused, and step 2 refused (or answered error_no_solution for)
// durations the set contains.
TEST(SolverTest, APulseHoldsTheAccelerationItsRampReached) {
  const ProblemAt cases[] = {
      {{{0, 0.94596591102757888, -61513.117658840187},
        {1.0000000000000001e-15, 1.4432899320127035e-15, -43496.34262849189},
        {0.94596591102757899, -0.94596591102757899, 5.220818711376964, -1000000, 1000000000}},
       8672.3698200482686},
      {{{0, 0.94596591102757888, -61513.117658840187},
        {1.0000000000000001e-15, 1.4432899320127035e-15, -43496.34262849189},
        {0.94596591102757899, -0.94596591102757899, 5.220818711376964, -1000000, 1000000000}},
       4.9856467792786203},
      {{{0.21568627450980382, 107.29405990008921, 372080.56689133833},
        {0.48319882823542293, 176.51603402538476, -2.7547349981868172},
        {176.51603402917902, -176.51603402917902, 1000000, -4.5283457021138558, 1000000000}},
       79.049735381518218},
      {{{0.21568627450980382, 107.29405990008921, 166430.15182726787},
        {0.21237847500734491, 176.51603402538476, -2.7547349981868172},
        {176.51603402917902, -176.51603402917902, 1000000, -4.5283457021138558, 1000000000}},
       54.347654460592949},
      {{{0, 1.6426070568912066e-09, 179.19248520375538},
        {-0.0010090351833283492, -1.6426070568912066, 0},
        {1.6426070568912066, -1.6426070568912066, 295.52092352028819, -0.0011994038493299739, 20505.914797853027}},
       4820.9703458700815},
  };
  for (const ProblemAt& c : cases) EXPECT_TRUE(StepTwoAnswersInsideTheSet(c));
}

// Fuzzing (fuzz_step2, 2 findings): the blend of two extremals was checked against
// the rounding of the distance it travels alone, not of the acceleration changes
// that persist after them (as is_valid and the tests' checker allow): its first
// ramps cross a = 80 (2.5e5) and then hold a_min = -0.0083 (-4.5) for 1768 s
// (32 s); it ended 1.1e-8 (1.4e-8) off, within that carried rounding, and step 2
// answered error_no_solution for durations the set contains.
TEST(SolverTest, ABlendCarriesTheRoundingOfItsAccelerationChanges) {
  const ProblemAt cases[] = {
      {{{0, 1.2105727532802877, 79.830984547839236},
        {0, 0, 0},
        {7.9152833868326509, -7.9152833868326509, 521.9718220435642, -0.0082726958741337064, 521.9718220435642}},
       1768.921332590767},
      {{{0, 1.2105727532802877, 79.830984547839236},
        {0, 0, 0},
        {7.9152833868326509, -7.9152833868326509, 521.9718220435642, -0.0082726958741337064, 521.9718220435642}},
       1770},
      {{{-0.50588235294117645, 43.609843701326554, 247058.82352941178},
        {-0.49614960907959493, 43.609843701326554, 247058.82352941178},
        {176.51603402917902, -176.51603402917902, 1000000, -4.5283457021138558, 1000000000}},
       32.740575064626825},
  };
  for (const ProblemAt& c : cases) EXPECT_TRUE(StepTwoAnswersInsideTheSet(c));
}

// Fuzzing (fuzz_step2 crash-f6a9f011…): a target at v_min with a = a_max = 1e-3 at a
// jerk of 1e6 forces every profile through v_min - a_f²/(2j) = v_min - 5e-13, which is
// the solver's whole limit excess (kLimitSolver, 5e-13 at this scale). The optimum
// passed that test by 2e-19 and every extremal cruising at v_min failed it by an ulp,
// so step 2 answered 3.65 and 3.66 s and refused every T >= 3.68 s the set contains.
TEST(SolverTest, ATargetOnTheLimitExcessKeepsItsLowerExtremal) {
  const AxisProblem p{{0, 0, -0.001}, {0.0011489163120986553, -0.001, 0.001}, {0.001, -0.001, 0.001, -0.001, 1000000}};
  for (double T : {3.65, 3.68, 3.6964363761103214, 4.0, 20.0}) EXPECT_TRUE(StepTwoAnswersInsideTheSet({p, T})) << T;
}

// Fuzzing (fuzz_step2 crash-f9b9d9de…): from v0 = -1e-15, a0 = -0.0566 at a jerk of
// 1.568 the ramp to a = 0 ends 2.0e-15 beyond v_min = -1.02e-3 (within the limit
// tolerance), so every motion passes there; the pulse into the cruise at v_min met
// v_min exactly by a detour 7e-8 s longer than the ramp, and step 2 had no lower
// extremal from t_min = 0.10820022154539138 s until then: T = t_min + 5.3e-9 s was
// refused. The cruise now holds the velocity the ramp reaches (cruise_level).
TEST(SolverTest, ACruiseHoldsTheVelocityBeyondItsLimitThatTheStartCannotAvoid) {
  const AxisProblem p{{0, -1.0000000000000001e-15, -0.056550654357932925},
                      {-2.4520547922460664e-05, 0.0010197988883431991, 0},
                      {0.0010197988883431991, -0.0010197988883431991, 0.10000000000000001, -0.10000000000000001,
                       1.5679446922632003}};
  for (double T : {0.10820022688531328, 0.10820022154539138 + 1e-9, 0.10820022154539138 + 3e-8,
                   0.10820022154539138 + 6e-8, 0.1083, 0.2}) {
    EXPECT_TRUE(StepTwoAnswersInsideTheSet({p, T})) << T;
  }
}

// Fuzzing (fuzz_step2 crash-fea81a68…): from a0 = a_max = 9655 to v_f = v_max = 124.2,
// the lower extremal holds a_min = -1.459 for 128.35 s and a_max for 3.2e-3 s; with
// the short hold taken as the duration left over by the long one (t4 = S - t2) its
// rounding, times a_max, ended the velocity 1.1e-10 beyond the target on the limit,
// past the limit tolerance (6.4e-11), and step 2 refused T = t_min + 6.7e-5 s
// (t_min = 128.41432980005624 s). Each hold now has its own formula.
TEST(SolverTest, ALongAndAShortHoldEndOnAVelocityLimitTarget) {
  const AxisProblem p{{0, 0, 9655.4272543380121},
                      {-1.9762625833649862e-323, 124.19887072831304, 0},
                      {124.19887072831304, -124.19887072831304, 9655.4272543380121, -1.4590326260075215,
                       497896.33951220295}};
  for (double T : {128.41439682871794, 128.41432980005624 * (1 + 1e-9), 128.41432980005624 * (1 + 1e-6), 128.5,
                   130.0}) {
    EXPECT_TRUE(StepTwoAnswersInsideTheSet({p, T})) << T;
  }
}

// Fuzzing (fuzz_step2, 5 findings): after a brake the velocity pulse into the cruise
// at a limit insisted on meeting that limit exactly although its direct ramp lands
// within rounding beyond it: a brake of 0.414 s leaves (v, a) = (-0.5, -1) at jerk 1,
// whose ramp to a = 0 ends 2.3e-15 beyond v_min = -1, and the pulse rose to a = 4.7e-8
// instead, 9.4e-8 s longer. Step 2's lower extremal began only that long after the
// optimum, and durations between (2.4e-9 .. 3.4e-8 s after t_min) were refused.
TEST(SolverTest, APulseWithinRoundingOfItsRampIsTheRamp) {
  const ProblemAt cases[] = {
      {{{0, -1.0000000000000001e-15, -1.4142135623730958},
        {-0.94280904158207002, 1, 0},
        {1, -0.99999999999999989, 1, -1, 1}},
       4.4142135676719896},
      {{{0, 0.09999389639124133, 0.099609369039444576},
        {0.14254116298599392, -0.061174922321979817, 0.088119325551232169},
        {0.10000000000000001, -0.10000000000000001, 0.10000000000000001, -0.10000000000000001, 0.10000000000000001}},
       5.3733272361140951},
      {{{0, 0, -301.94424923064446},
        {-1887.0776026217061, 3.5335719431507107, 0},
        {455.85164821728705, -455.85164821728705, 677.17536742436391, -677.17536742436391, 100}},
       7.3060972600386158},
      {{{1.0000000000000001e-15, -1.0000000000000001e-15, 113.53927349610804},
        {8.557463722369535e-05, 0.00013613361996434037, 113.53840724367328},
        {8.9215167844811134, -8.921516784481117, 722.47617403175593, -715.20234722959128, 722.47617403175593}},
       0.62860826878327702},
      {{{0, 0.10745434182848261, 0.099609369039444576},
        {0.14709793455160972, -0.068635823143417124, 0.088119325551232169},
        {0.10746090082143731, -0.10746090082143731, 0.10000000000000001, -0.10000000000000001, 0.10000000000000001}},
       5.5225407103135398},
  };
  for (const ProblemAt& c : cases) EXPECT_TRUE(StepTwoAnswersInsideTheSet(c));
}

// Fuzzing (fuzz_step2, 3 findings): from a0 = a_max = 251 at a jerk of 15849, the
// lower extremal holds a_min = -0.001 for 4037 s and ends 1.26e-8 short of D, beyond
// tol.p = 1e-8 but within the rounding it carries; the upper one lies 9.7e5 beyond D,
// and their blend (1.3e-14 of the far one) was refused: error_no_solution 6e-9 s
// after t_min. The extremal itself is the answer.
TEST(SolverTest, AnExtremalWithinItsCarriedRoundingAnswersWhenTheBlendCannot) {
  const AxisLimits l{241.22460658178898, -241.22460658178898, 251.18864315095772, -0.001, 15848.931924611108};
  const AxisProblem p{{0, 0, 251.18864315095772}, {2.511886431509577e-07, 239.23407072902148, 251.18864315095772}, l};
  for (double T : {4038.4885806697353, 4038.4885806685429}) EXPECT_TRUE(StepTwoAnswersInsideTheSet({p, T})) << T;
  const AxisLimits m{251.18864315095772, -251.18864315095772, 251.18864315095772, -0.001, 15848.931924611108};
  const AxisProblem q{{0, 0, 251.18864315095772}, {2.511886431509577e-07, 249.19810729819022, 251.18864315095772}, m};
  EXPECT_TRUE(StepTwoAnswersInsideTheSet({q, 4043.2553569893621}));
}

// Fuzzing (fuzz_step2, 8 findings): motions smaller than the strict feasibility
// band of step 2 (1e-13 of max(1, |p|)) were answered at durations far below their
// exact optimum: from a0 = -3.9e-6 at rest the velocity pulse alone ends 4e-15 from
// D = 0 after 9.3e-5 s, where the exact optimum takes 1.7e-4 s. The band is now also
// bounded by 1e-13 of what a motion of T can travel; step 2 refuses those durations
// as the duration set does, and still answers at the optimum and beyond.
TEST(SolverTest, MotionsBelowTheStrictBandAreNotAnsweredBeforeTheirOptimum) {
  const ProblemAt cases[] = {
      {{{0, 0, -3.8623344141440371e-06},
        {0, 0, 0},
        {0.10181520011944753, -0.10181520011944753, 0.0010044368485354345, -0.0010044368485354345,
         0.10000000000000001}},
       0.00016757363366736884},
      {{{10000, 0, 0.053309237653752832},
        {10000.000000000005, 0, 0},
        {1000000, -0.10000000000000001, 0.053309237653752853, -0.053309237653752853, 431038345.97898978}},
       1.2141072407548506e-05},
      {{{0.15726343453764227, 0, 4.3620306812431851e-08},
        {0.15726343453764127, 0, 0},
        {8.3401121926345247, -8.3401121926345247, 43.620306812431849, -43.620306812431849, 0.001}},
       0.00022147677232234637},
  };
  for (const ProblemAt& c : cases) {
    DurationSet ds;
    ASSERT_TRUE(DurationSetOf(c.p, ds));
    ASSERT_FALSE(ds.contains(c.T)) << c.T;
    ASSERT_LT(c.T, 0.99 * ds.t_min);
    Profile prof;
    EXPECT_EQ(solve_for_duration(c.p, c.T, prof), Result::ErrorDurationInfeasible) << c.T;
    for (double T : {ds.t_min, ds.t_min * (1 + 1e-9), 1.5 * ds.t_min, ds.t_min + 1}) {
      ASSERT_EQ(solve_for_duration(c.p, T, prof), Result::Finished) << T;
      EXPECT_TRUE(testing::ProfileIsValid(prof, c.p)) << T;
    }
  }
}

// The duration set of p, which must have exactly one blocked stretch.
::testing::AssertionResult OneBlockedStretch(const AxisProblem& p, DurationSet& ds) {
  const ::testing::AssertionResult set = DurationSetOf(p, ds);
  if (!set) return set;
  if (ds.n_blocked != 1) return ::testing::AssertionFailure() << ds.n_blocked << " blocked stretches, not 1";
  return ::testing::AssertionSuccess();
}

// Step 2 at T succeeds exactly when the duration set contains T, with a valid profile.
void ExpectStepTwoAgreesWithTheSet(const AxisProblem& p, const DurationSet& ds, double T) {
  Profile prof;
  const Result r = solve_for_duration(p, T, prof);
  EXPECT_EQ(r == Result::Finished, ds.contains(T)) << T << ": " << to_string(r);
  if (r == Result::Finished) {
    EXPECT_TRUE(testing::ProfileIsValid(prof, p)) << T;
  }
}

// Fuzzing (fuzz_step2, 14 findings): starts already at their target within the
// tolerances that lie on the border of the admissible set within rounding
// (v0 - a0²/(2j) = v_min): after the short hold, every motion must run into v_min,
// cruise, climb to v_max and drop back. At the first duration that allows it
// (0.571 s at a = -0.0143, a jerk of 0.1) the positions reachable are the target's
// within rounding, and no closed form had a root there: the set said every
// duration was feasible. Where one had (23.85 s, 0.351 s), step 2's extremals,
// which reach the limits exactly, opened 1.4e-7 s (2.5e-9 s) later. The set's edge is
// now found on step 2's own feasibility test; and since the pulses into those limits
// take the direct ramp within rounding (APulseWithinRoundingOfItsRampIsTheRamp),
// step 2 opens at the closed form's root itself, which the set then contains.
TEST(SolverTest, AHeldStartOnTheBorderIsFeasibleAgainFromWhereStepTwoOpens) {
  const ProblemAt cases[] = {
      {{{1.0000000000000001e-15, -1.0000000000000001e-15, -0.014281448724441082},
        {-1.0005823344079327e-12, -1.0000000000000001e-15, -0.014281448724441082},
        {0.0010197988883431991, -0.0010197988883431991, 0.10000000000000001, -251.18864315095772,
         0.10000000000000001}},
       0.0025684378686640142},
      {{{-0.34901960784313724, 8.051602998770539e-09, 2.700244391396486},
        {-0.34901960784360875, -1.0658141036401503e-14, 2.7002443927466109},
        {8.0516029987705391, -8.0516029987705391, 1789.3257118711401, -1789.3257118711397, 0.45278684143225095}},
       23.85444241176608},
      {{{0.00059215686274509795, 3.8547145036018651e-12, 0.087803354147175397},
        {0.00059215686274409799, -1.3010426069826053e-18, 0.087803354191077071},
        {0.0038547145036018646, -0.0038547145036018646, 1000, -999.99999999999989, 1}},
       0.35121341920533439},
  };
  for (const ProblemAt& c : cases) {
    DurationSet ds;
    ASSERT_TRUE(OneBlockedStretch(c.p, ds));
    EXPECT_EQ(ds.contains(c.T), &c != &cases[0]) << c.T;  // (the closed forms' roots)
    const double edge = ds.blocked[0].hi;
    for (double T : {c.T, 0.5 * (ds.blocked[0].lo + edge), edge * (1 + 1e-9), edge * 1.01, edge + 1}) {
      ExpectStepTwoAgreesWithTheSet(c.p, ds, T);
    }
  }
}

// Fuzzing (fuzz_step2 crash-e75979a2…): a start at its target within the
// tolerances (3.6e-12 apart at p = 1e4) holding a = -0.766, held for 1.3e-8 s, with
// no other extremal. The come-back motion first fits at 2.068 s, but the
// set probed only 1 s (2h + 1) and said every duration after the hold was blocked,
// while step 2 answers 2.76 s. The opening is now searched fourfold up to
// kMaxDuration.
TEST(SolverTest, AHeldStartComesBackAfterTheFirstProbe) {
  const AxisProblem p{{10000, 0, -0.7663517862210294},
                      {9999.9999999999964, 0, -0.76635178622102873},
                      {0.19813950977556688, -0.19813950977556688, 14.054459394760194, -1.3196840807743968,
                       1.4820241074316591}};
  DurationSet ds;
  ASSERT_TRUE(OneBlockedStretch(p, ds));
  EXPECT_TRUE(std::isfinite(ds.blocked[0].hi));
  for (double T : {1.0, 2.0, 2.7585809458892694, 3.0, 5.0, 100.0, 0.5 * (ds.blocked[0].lo + ds.blocked[0].hi),
                   ds.blocked[0].hi * (1 + 1e-9)}) {
    ExpectStepTwoAgreesWithTheSet(p, ds, T);
  }
}

// Fuzzing (fuzz_step2 crash-aeeabab1…, crash-b5218dab…): a start at its target within
// the tolerances cruising at v0 = v_min (-1.27e-3 at p = 9813, D = -7.3e-12). The
// exact drift onto the target is an extremal of 5.7e-9 s; the hold lasts past it,
// until its drift leaves the position tolerance (9.8e-5): 0.077 s. The set blocked
// everything from 5.7e-9 s to the next extremal (6.75 s), while step 2 holds for
// 1.1e-5 s. The hold's end is now a breakpoint after the drift's extremal.
TEST(SolverTest, AHeldStartHoldsPastTheExactDriftOntoItsTarget) {
  const ProblemAt cases[] = {
      {{{9813.0927855735645, -0.001274883086052167, -0},
        {9813.0927855735572, -0.001274883086052167, 1.0000000000000001e-15},
        {0.0010331065458931404, -0.001274883086052167, 77126.799526261631, -77126.799526261631,
         0.0010112356434359095}},
       1.1176211963705322e-05},
      {{{10000, -0.0010843182976098841, 0},
        {9999.9999999999927, -0.0010843182976098844, -4.9406564584124654e-324},
        {0.0010843182976098852, -0.0010843182976098844, 7.2207013869574039, -7.2207013869574057, 1}},
       1.1176211963705322e-05},
  };
  for (const ProblemAt& c : cases) {
    DurationSet ds;
    ASSERT_TRUE(OneBlockedStretch(c.p, ds));
    EXPECT_TRUE(ds.contains(c.T)) << c.T;
    const double lo = ds.blocked[0].lo;
    for (double T : {c.T, 0.5 * lo, lo * (1 - 1e-6), lo * (1 + 1e-6), 0.5 * (lo + ds.blocked[0].hi)}) {
      ExpectStepTwoAgreesWithTheSet(c.p, ds, T);
    }
  }
}

// Fuzzing (fuzz_step2 crash-300b0493…): a forward-only axis at p = -4.5e5 a ulp above
// v_max = 0.1135 at a0 = a_max, its target D = 1.29e-3 ahead at v_max. The position
// tolerance (4.5e-3) exceeds D, so after the 2.5e-10-s brake the start is held at
// v_max until its drift leaves the tolerance, at 0.0514 s, past both extremals (the
// exact cruise, 0.011410 s, and the deepest dip, 0.011440 s). The set blocked
// everything after 0.011440 s, while step 2 holds through T = 0.011958 s. The hold's
// end is now a breakpoint wherever it falls.
TEST(SolverTest, AHeldStartHoldsPastEveryExtremal) {
  const AxisProblem p{{-453949.67113221582, 0.11347546231212484, 0.10554504700218273},
                      {-453949.66983747057, 0.11347546231212483, 1.0000000000000001e-15},
                      {0.11347546231212483, 0, 0.10554504700218273, -0.10554504700218273, 1000000000}};
  DurationSet ds;
  ASSERT_TRUE(OneBlockedStretch(p, ds));
  EXPECT_TRUE(ds.contains(0.011957716720408428));
  const double lo = ds.blocked[0].lo;
  EXPECT_GT(lo, 0.05);
  for (double T : {0.011440347516052751, 0.011957716720408428, 0.03, lo * (1 - 1e-6), lo * (1 + 1e-6), 2 * lo}) {
    ExpectStepTwoAgreesWithTheSet(p, ds, T);
  }
}

// Fuzzing (fuzz_sync crash-61e4b647…, crash-677a29a2…, crash-7ef27c23…, beyond the
// supported range, durations of 2.7e5-8.0e5 s on a 1e-6-s grid): step 2's
// pulse - cruise - pulse shapes (the slowing velocity motion, and the extremal
// cruising at v_min) took t_c = T - T1 - T2 where the two pulses overlap by
// 7.7e-8 s, 8.4e-8 s and 2.4e-7 s (about 2e-13 of T, within the candidates' negative-
// duration tolerance of 1e-12), clamped it to 0 and lasted T + |t_c|: off the grid of
// the synchronised axes. The overlap now comes off the two ramps about the cruise.
TEST(SolverTest, APulseCruisePulseWhosePulsesOverlapLastsT) {
  const ProblemAt cases[] = {
      {{{1, 5.7723055771314086e-16, 301298.08594875084},
        {-30764454755.512619, -150649.04297437542, 301298.08594875084},
        {301298.08594875084, -301298.08594875084, 301298.08594875084, -1.1065649691126529, 301298.08594875084}},
       408425.49210899998},
      {{{0, 5.7674034666338897e-16, 1.1032968961404575},
        {-41001520460.430519, -301042.20946071448, 1.1032968961404575},
        {301042.20959392597, -301042.20959392597, 1.1032968961404575, -1.1051591645950036, 4568.91437341455}},
       272397.15343499999},
      {{{0, 439228.74604562117, 301756.51656969509},
        {116025372760.49585, -150878.25828484754, 301756.51656969509},
        {301756.51656969509, -301756.51656969509, 301756.51656969509, -1.1082486282182462, 301756.51656969509}},
       804752.39463300002},
  };
  for (const ProblemAt& c : cases) {
    Profile prof;
    ASSERT_EQ(solve_for_duration(c.p, c.T, prof), Result::Finished) << c.T;
    const double ulp = std::nextafter(c.T, 2 * c.T) - c.T;
    EXPECT_NEAR(prof.duration(), c.T, 4 * ulp) << c.T;  // (a sum of up to 8 phases)
    const State& e = prof.end_state();
    EXPECT_NEAR(e.position, c.p.target.position, 1e-8 * std::fabs(c.p.target.position)) << c.T;
    EXPECT_NEAR(e.velocity, c.p.target.velocity, 1e-8 * c.p.limits.max_velocity) << c.T;
    EXPECT_NEAR(e.acceleration, c.p.target.acceleration, 1e-10 * c.p.limits.max_acceleration) << c.T;
  }
}

// Fuzzing (fuzz_sync crash-262b5b0d…, axis 3, beyond the supported range): the
// brake from a = -29.7 ends at a = 0.0010000000000012221, 1.2e-15 above a_max =
// 1e-3; the reduced-jerk shape at T = 57511.671 s then starts with a ramp of
// (a_max - a0) / 2.5e-7 = -4.8e-9 s, which push dropped alone, and the profile lasted
// 57511.671000004812 s: 4.8e-9 s off the control period's grid of the synchronised
// axes. Its length comes off the hold now; the profile lasts T.
TEST(SolverTest, VelocityDurationsLastTWhenARampRoundsToANegativeLength) {
  const State start{3, -4.5238377519015422, -29.728076655353004};
  const AxisLimits l{6.6200166682599741, -6.6200166682599741, 0.001, -0.1000562321184961, 8.6614499554995241};
  const double T = 57511.671000000002;
  Profile prof;
  ASSERT_EQ(solve_velocity_for_duration(start, 0.0, 0.0, l, T, prof), Result::Finished);
  EXPECT_NEAR(prof.duration(), T, 4 * std::nextafter(T, 2 * T) - 4 * T);
  for (int k = 0; k < prof.phase_count(); ++k) EXPECT_GT(prof.phase(k).duration, 0.0) << k;
  EXPECT_NEAR(prof.end_state().velocity, 0.0, tolerance::scaled(tolerance::kVelocity, 6.6200166682599741));
  EXPECT_NEAR(prof.end_state().acceleration, 0.0, tolerance::kAcceleration);
}

// Fuzzing (fuzz_step2 crash-6291c82c…): a0 = a_f = 1.0000000000000002, an ulp above
// a_max, and v_f = v0 = 0.5. The reduced-jerk shape's hold at the limit has both
// ramps negative (-3.3e7 s), and clipped to zero they left the hold of a0 for T =
// 1.00000000502e-8 s: a drift of 1.00000000502e-8 against tol_v = 1e-8, accepted
// through the rounding of v0 + a0 T at 0.5. A pure hold is hold_velocity's, with its
// margin; whatever is answered must end within the tolerance in exact arithmetic.
TEST(SolverTest, VelocityStepTwoKeepsAHoldOffTheToleranceEdge) {
  const State start{0.77254901960784306, 0.49999999999999983, 1.0000000000000002};
  const AxisLimits l{0.99999999999999967, 0, 0.99999999999999967, -0.99999999999999967, 1.0000000000000009};
  const double T = 1.0000000050247586e-08, vf = 0.49999999999999983;
  Profile prof;
  const Result r = solve_velocity_for_duration(start, vf, start.acceleration, l, T, prof);
  ASSERT_TRUE(r == Result::Finished || r == Result::ErrorDurationInfeasible) << to_string(r);
  if (r != Result::Finished) return;
  long double v = start.velocity, a = start.acceleration;
  for (int k = 0; k < prof.phase_count(); ++k) {
    const long double t = prof.phase(k).duration, j = prof.phase(k).jerk;
    v += a * t + j * t * t / 2;
    a += j * t;
  }
  EXPECT_LE(std::fabs(static_cast<double>(v - vf)), tolerance::kVelocity);
}

TEST(SolverTest, VelocityDurationsLastTWhenTheStartIsARoundingPastThePeak) {
  // Fuzzing (fuzz_sync 1040d9e3, 90eaab7f, velocity axes): a brake from a0 = -9913
  // (or 12226) ends 6.6e-13 above a_max = 0.636, and the target holds a_f = a_max.
  // The reduced-jerk shape's first ramp, (A - a0) x for an x over the square of that
  // rounding, came out at least as long as T and negative; its length came off the
  // hold as t2 + t1, which kept epsilon of it, and the profile lasted 2.4e-9 s past
  // T = 548728.119 s (5.96e-8 s past 65291.089 s), off the 1-ms grid calculate() had
  // put T on.
  const AxisLimits l{331816.77458570135, -5100.4410142897987, 0.63569863462477794, -331816.77458570135,
                     635.69863462477792};
  const State starts[2] = {{-4693.5346597559419, 0, -9913.1277764051356},
                           {-4693.5346597559419, 112464.56831416975, 12225.867323813965}};
  const double durations[2] = {548728.11900000006, 65291.089};
  for (int k = 0; k < 2; ++k) {
    const double T = durations[k];
    Profile prof;
    ASSERT_EQ(solve_velocity_for_duration(starts[k], 271522.80793342862, 0.63569863462477794, l, T, prof),
              Result::Finished)
        << k;
    EXPECT_NEAR(prof.duration(), T, 4 * (std::nextafter(T, 2 * T) - T)) << k;
    EXPECT_NEAR(prof.end_state().acceleration, 0.63569863462477794, tolerance::kAcceleration) << k;
  }
}

TEST(SolverTest, VelocityDurationsJustPastTheFastestPulseLastT) {
  // Fuzzing (fuzz_sync cd081195, velocity axes): a duration within 1e-12 T past the
  // fastest pulse was answered with the pulse itself, 9.6e-7 s short of T = 1e6 s
  // (the pulse lasts 999999.99999904213 s), off the 1-ms grid. The rest of T is a
  // hold at v0 before the pulse (a0 = 0 here: 9.9e-324), or at a_f after it.
  const State start{0, -9.8813129168249309e-324, 0.00043226756288871542};
  const AxisLimits l{432.26756288871542, -432.26756288871542, 0.00043226756288871542, -225.63148741135376,
                     225.63148741135376};
  Profile opt, prof;
  ASSERT_EQ(solve_velocity(start, 432.26756288830137, 0.00043226756288871542, l, opt), Result::Finished);
  const double T = 1e6;
  ASSERT_GT(T, opt.duration());
  ASSERT_LE(T, opt.duration() * (1 + 1e-12));
  ASSERT_EQ(solve_velocity_for_duration(start, 432.26756288830137, 0.00043226756288871542, l, T, prof),
            Result::Finished);
  EXPECT_NEAR(prof.duration(), T, 4 * (std::nextafter(T, 2 * T) - T));
  EXPECT_NEAR(prof.end_state().velocity, 432.26756288830137, tolerance::scaled(tolerance::kVelocity, 432.26756288871542));
  EXPECT_NEAR(prof.end_state().acceleration, 0.00043226756288871542, tolerance::kAcceleration);
  // Fuzzing (fuzz_sync 94f51ba9, beyond the supported range): a_f = a_max, so the
  // rest after the pulse adds a_max rest = 0.031 to a tolerance of 2.9e-3, and the
  // pulse alone lasted 1.1e-7 s short of T = 6.1e5 s (0.11 periods of 1 us). The
  // pulse after the brake holds a_min = -1.07 for 5.4e5 s: the rest held there
  // adds 1.1e-7.
  const State fast{-0.99902342259861143, 220130.91797804445, 291057.79702796612};
  const double A = 291057.79702796612;
  const AxisLimits lf{A, -A, A, -1.0685052845120337, A};
  const double Tf = 614615.35104699992;
  Profile held;
  ASSERT_EQ(solve_velocity_for_duration(fast, -145528.89851398306, A, lf, Tf, held), Result::Finished);
  EXPECT_NEAR(held.duration(), Tf, 8 * (std::nextafter(Tf, 2 * Tf) - Tf));
  EXPECT_NEAR(held.end_state().velocity, -145528.89851398306, tolerance::scaled(tolerance::kVelocity, A));
}

// Fuzzing (fuzz_step2): at T = 0.83 t_min the target (D = 0, p = -26375, where the
// position tolerance is 2.6e-4) lies 1.5e-7 beyond the farthest reachable position
// P_max(T). The slowing velocity motion's Newton search stopped within 1e-3 of the
// tolerance, taking the root one step away for granted, but that step had t_c < 0
// (the pulses overlap: no such profile), and step 2 answered a duration the set
// rightly excludes.
TEST(SolverTest, SlowCruiseDoesNotAnswerDurationsShorterThanTheOptimum) {
  const AxisProblem p{{-26375.140477046374, 0, -0.14867475671626845},
                      {-26375.140477046374, 0, 0},
                      {1e6, -1e6, 101.49375188959014, -101.49375188959014, 100.38018098203358}};
  Profile opt;
  DurationSet ds;
  ASSERT_EQ(solve_min_time(p, opt, &ds), Result::Finished);
  const double T = 0.0053805539442753937;
  ASSERT_LT(T, ds.t_min * (1 - 1e-6));
  Profile prof;
  EXPECT_EQ(solve_for_duration(p, T, prof), Result::ErrorDurationInfeasible);
  ASSERT_EQ(solve_for_duration(p, ds.t_min, prof), Result::Finished);
  EXPECT_TRUE(testing::ProfileIsValid(prof, p));
}

// Fuzzing (fuzz_step2): forward-only axes (v_min = 0) whose target lies within the
// position tolerance of where stopping leaves them. Step 2 takes the stop-and-go
// motion at every T from its duration on, but the duration set knew only the exact
// families: it began at a later optimum (3.6e-4 s, a dip 1e-8 below v = 0 that the
// velocity tolerance of v_max = 3.8e5 allows, against a stop-and-go motion of
// 2.0e-4 s), or, with a brake, said nothing of the gap between the exact optimum
// and the stop-and-go motion, where no profile reaches the target.
TEST(SolverTest, ForwardOnlyStopAndGoIsInTheDurationSet) {
  const AxisProblem p{{0, -4.9406564584124654e-324, 0.00019735837146650663},
                      {0, 0, 0},
                      {377112.2049424196, 0, 0.0010525619200893158, -0.0010525619200893155, 2.4160630457682362}};
  Profile opt, prof;
  DurationSet ds;
  ASSERT_EQ(solve_min_time(p, opt, &ds), Result::Finished);
  EXPECT_TRUE(testing::ProfileIsValid(opt, p));
  const double T = 0.00034101148649999145;
  ASSERT_EQ(solve_for_duration(p, T, prof), Result::Finished);
  EXPECT_TRUE(ds.contains(T));

  AxisProblem b;  // a brake first, then a gap before the stop-and-go motion
  b.current = State{-0.93051041428244452, 0, -0.0023385210729265763};
  b.target = State{-0.92863590007665364, 0.047406355796025541, -0.13409956777563337};
  b.limits.max_velocity = 0.10332154468364542;
  b.limits.min_velocity = 0;
  b.limits.max_acceleration = 1.596406026190033;
  b.limits.min_acceleration = -1.596406026190033;
  b.limits.max_jerk = 37.280427864617131;
  ASSERT_EQ(solve_min_time(b, opt, &ds), Result::Finished);
  for (double t : {0.075160452625184171, 0.075190558202665236, 0.08, 1.0}) {
    const Result r = solve_for_duration(b, t, prof);
    EXPECT_EQ(ds.contains(t), r == Result::Finished) << t;
    if (r == Result::Finished) {
      EXPECT_TRUE(testing::ProfileIsValid(prof, b)) << t;
    }
  }
}

// Fuzzing (fuzz_step2 e08650f5): a forward-only axis at rest whose start
// acceleration -6.1 against a jerk of 9.6e8 dips it to v = -a0²/(2j) = -1.9e-8,
// within the limit tolerance (5e-7 of v_max = 1e6), and a target 2.9e-7 behind it.
// Step 1 rightly says ErrorPositionUnreachable; step 2's lower extremal cruised at
// the dip's -1.9e-8 for all of T = 2501 s, 4.9e-5 backwards, and step 2 answered a
// profile creeping back to the target.
TEST(SolverTest, AForwardOnlyAxisDoesNotCruiseBackwardsWithinTheLimitTolerance) {
  const AxisProblem p{{4.9406564584124654e-324, 0, -6.1016722566176158},
                      {-2.9226825284246333e-07, 0, 0},
                      {1000000, -0.0, 7.3592662569463236, -7.3592662569463236, 957906140.40506756}};
  Profile opt, prof;
  DurationSet ds;
  ASSERT_EQ(solve_min_time(p, opt, &ds), Result::ErrorPositionUnreachable);
  for (double T : {1.0, 100.0, 2501.038147554742, 9000.0}) {
    const Result r = solve_for_duration(p, T, prof);
    EXPECT_TRUE(r == Result::ErrorDurationInfeasible || r == Result::ErrorPositionUnreachable)
        << T << ": " << to_string(r);
  }
}

// Fuzzing (fuzz_step2 25b1ffa7): D lies 1.33e-12 short of the critical length, the
// displacement of the pulse to v_f = v_max, within tol.p = 4.5e-5, so the optimum is
// that pulse. For 8e-8 s past it step 2's lower extremal ended 1.33e-12 beyond D,
// beyond the strict band of 1.03e-12, and step 2 refused durations the duration set
// contains (its gap's midpoint ends within the band). Durations before the optimum
// stay refused.
TEST(SolverTest, AnExtremalWithinThePositionToleranceAnswersWhereTheSetContainsT) {
  const AxisProblem p{{4500.4297448333627, 2.5013180517327564e-08, 0},
                      {4502.0352059710449, 25.013180517327562, 0},
                      {25.013180517327562, -33.501399011651785, 366.44092212571854, -366.44092212571854,
                       6096.2310353487674}};
  Profile opt, prof;
  DurationSet ds;
  ASSERT_EQ(solve_min_time(p, opt, &ds), Result::Finished);
  const double t_min = ds.t_min;
  for (double T : {t_min, 0.12836921457755737, t_min + 3e-8, t_min + 6e-8, t_min + 1e-7}) {
    ASSERT_TRUE(ds.contains(T)) << T;
    const Result r = solve_for_duration(p, T, prof);
    ASSERT_EQ(r, Result::Finished) << T;
    EXPECT_TRUE(testing::ProfileIsValid(prof, p)) << T;
    EXPECT_NEAR(prof.duration(), T, 1e-12) << T;
  }
  EXPECT_NE(solve_for_duration(p, t_min * (1 - 1e-6), prof), Result::Finished);
}

}  // namespace
}  // namespace softmotion
