// softmotion — property tests of the targets a start can reach (docs/math/reachability.md):
// unholdable targets, targets only some starts reach (each built with a start from
// which a motion within the limits is known, run backwards from the target), starts
// doomed to leave the limits, and targets anywhere inside the limits; one axis and
// the velocity interface. Every answer is checked by independent long-double
// integration; the time-optimal duration never exceeds the known motion's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "softmotion/sync/synchronizer.hpp"
#include "support/random_problems.hpp"
#include "support/reference.hpp"

namespace softmotion::testing {
namespace {

// The time-optimal answer is never longer than a valid motion known to exist (the
// one the problem was built by), up to 1e-9 s per second of motion (at least 1e-9 s):
// the resolution within which calculate() takes two durations as the same
// (lasting_band), far below what the end-state tolerances resolve.
bool no_longer_than(double t_star, double known) { return t_star <= known + 1e-9 * std::fmax(1.0, known); }

TEST(ReachabilityProperty, UnholdableTargetsArePlannedAndReported) {
  const std::uint64_t seed = test_seed() + 900;
  const long cases = scaled_cases(20000);
  std::printf("seed %llu, %ld cases\n", static_cast<unsigned long long>(seed), cases);
  Rng rng(seed);
  long solved = 0, behind = 0, failures = 0;
  Trajectory<1> t;
  for (long i = 0; i < cases && failures < 10; ++i) {
    AxisProblem p = random_problem(rng, ProblemFamily::Unholdable);
    Profile prof;
    const Result r = solve_min_time(p, prof);
    if (r == Result::ErrorPositionUnreachable && p.limits.min_velocity == 0) {
      ++behind;  // a forward-only axis behind its target
      continue;
    }
    if (r != Result::Finished) {
      ADD_FAILURE() << "case " << i << ": " << to_string(r) << "\n  " << describe_problem(p);
      ++failures;
      continue;
    }
    const ::testing::AssertionResult ok = ProfileIsValid(prof, p);
    if (!ok || holdable(prof.end_state(), p.limits)) {
      ADD_FAILURE() << "case " << i << ": " << (ok ? "the end state is holdable" : ok.message()) << "\n  "
                    << describe_problem(p);
      ++failures;
      continue;
    }
    // The N-axis layer reports it, and refuses it when holdable targets are required.
    Input<1> in;
    in.current_position[0] = p.current.position;
    in.current_velocity[0] = p.current.velocity;
    in.current_acceleration[0] = p.current.acceleration;
    in.target_position[0] = p.target.position;
    in.target_velocity[0] = p.target.velocity;
    in.target_acceleration[0] = p.target.acceleration;
    in.max_velocity[0] = p.limits.max_velocity;
    in.min_velocity = Vector<1>::Constant(p.limits.min_velocity);
    in.max_acceleration[0] = p.limits.max_acceleration;
    in.min_acceleration = Vector<1>::Constant(p.limits.min_acceleration);
    in.max_jerk[0] = p.limits.max_jerk;
    EXPECT_EQ(calculate(in, t), Result::Finished) << describe_problem(p);
    EXPECT_FALSE(t.end_state_holdable(0)) << describe_problem(p);
    in.require_holdable_target = true;
    EXPECT_EQ(calculate(in, t), Result::ErrorTargetUnholdable) << describe_problem(p);
    ++solved;
  }
  std::printf("%ld solved, %ld behind a forward-only axis\n", solved, behind);
  EXPECT_GT(solved, cases / 2);
}

TEST(ReachabilityProperty, TargetsOnlySomeStartsReachAreSolvedNoLongerThanAKnownMotion) {
  const std::uint64_t seed = test_seed() + 901;
  const long cases = scaled_cases(20000);
  std::printf("seed %llu, %ld cases\n", static_cast<unsigned long long>(seed), cases);
  Rng rng(seed);
  long doomed_starts = 0, failures = 0;
  for (long i = 0; i < cases && failures < 10; ++i) {
    double built = 0;
    const AxisProblem p = random_some_starts_problem(rng, built, rng.chance(0.3));
    doomed_starts += !holdable(p.current, p.limits);
    Profile prof;
    const Result r = solve_min_time(p, prof);
    std::string why;
    if (r != Result::Finished) {
      why = to_string(r);
    } else if (const ::testing::AssertionResult ok = ProfileIsValid(prof, p); !ok) {
      why = ok.message();
    } else if (prof.brake_phase_count() != 0) {
      why = "braked, although a motion within the limits reaches the target";
    } else if (!no_longer_than(prof.duration(), built)) {
      why = "lasts " + g17(prof.duration()) + " s, longer than the motion it was built by, " + g17(built) + " s";
    }
    if (!why.empty()) {
      ADD_FAILURE() << "case " << i << ": " << why << "\n  " << describe_problem(p) << "\n  built in " << g17(built)
                    << " s";
      ++failures;
    }
  }
  std::printf("%ld of them from starts doomed to leave the limits\n", doomed_starts);
  EXPECT_GT(doomed_starts, cases / 50);  // the family exercises them
}

// Whether a duration set holds T: inside it, or within rounding of one of its edges
// (t_min, or where a blocked interval starts: the known motion may be the longest
// one, an extremal's duration, as the set's edge is).
bool holds(const DurationSet& set, double T) {
  auto near = [T](double x) { return std::fabs(T - x) <= 1e-9 * (1 + T); };
  if (set.contains(T) || near(set.t_min)) return true;
  for (int b = 0; b < set.n_blocked; ++b) {
    if (near(set.blocked[b].lo)) return true;
  }
  return false;
}

// A duration of the set between its optimum and T, away from rounding of its edges
// (T itself when the set contains it), or -1 when there is none.
double inner_duration(const DurationSet& set, double T) {
  if (set.contains(T)) return T;
  const double mid = 0.5 * (set.t_min + T);
  return mid - set.t_min > 1e-7 * (1 + T) && set.contains(mid) ? mid : -1.0;
}

// The problem's motion must keep the sign of its acceleration: a target that cannot
// be approached from rest, or a start that is doomed to leave the limits.
bool must_keep_sign(const AxisProblem& p) {
  const State& t = p.target;
  const double r = t.acceleration * t.acceleration / (2 * p.limits.max_jerk);
  const bool from_rest = !(t.acceleration < 0 && t.velocity + r > p.limits.max_velocity) &&
                         !(t.acceleration > 0 && t.velocity - r < p.limits.min_velocity);
  return !from_rest || !holdable(p.current, p.limits);
}

TEST(ReachabilityProperty, DurationSetsOfSuchTargetsContainTheKnownMotionAndEnd) {
  // The known motion is built with jerks strictly inside the limit, so it is no
  // extremal and its duration lies inside the set, away from the set's edges.
  const std::uint64_t seed = test_seed() + 902;
  const long cases = scaled_cases(4000);
  std::printf("seed %llu, %ld cases\n", static_cast<unsigned long long>(seed), cases);
  Rng rng(seed);
  long bounded = 0, step2_checks = 0, failures = 0;
  for (long i = 0; i < cases && failures < 10; ++i) {
    double built = 0;
    const AxisProblem p = random_some_starts_problem(rng, built, rng.chance(0.3), nullptr, true);
    Profile prof;
    DurationSet set;
    std::string why;
    const bool keep_sign = must_keep_sign(p);
    if (solve_min_time(p, prof, &set) != Result::Finished) {
      why = "refused";
    } else if (!holds(set, built)) {
      why = "the set does not contain the known motion's " + g17(built) + " s";
    } else if (keep_sign && (set.n_blocked == 0 || std::isfinite(set.blocked[set.n_blocked - 1].hi))) {
      why = "the set is not bounded";
    } else {
      bounded += keep_sign;
      Profile at;
      const double T = inner_duration(set, built);
      if (T > 0) {
        ++step2_checks;
        const Result r2 = solve_for_duration(p, T, at);
        if (r2 != Result::Finished) {
          why = "step 2 refuses " + g17(T) + " s, which the set contains: " + to_string(r2);
        } else if (const ::testing::AssertionResult ok = ProfileIsValid(at, p); !ok) {
          why = ok.message();
        } else if (std::fabs(at.duration() - T) > 1e-9 * (1 + T)) {
          why = "step 2 lasts " + g17(at.duration()) + " s, asked for " + g17(T);
        }
      }
      // Past the set's end step 2 refuses.
      if (keep_sign && why.empty()) {
        const double past = set.blocked[set.n_blocked - 1].lo * 1.5 + 1e-3;
        if (solve_for_duration(p, past, at) == Result::Finished) {
          why = "step 2 answers " + g17(past) + " s, which the set blocks";
        }
      }
    }
    if (!why.empty()) {
      ADD_FAILURE() << "case " << i << ": " << why << "\n  " << describe_problem(p) << "\n  built in " << g17(built)
                    << " s";
      ++failures;
    }
  }
  std::printf("%ld bounded sets, %ld step-2 checks inside them\n", bounded, step2_checks);
  EXPECT_GT(bounded, cases / 2);
  EXPECT_GT(step2_checks, cases / 4);
}

TEST(ReachabilityProperty, TheVelocityInterfaceReachesSuchTargetsTheSameWay) {
  const std::uint64_t seed = test_seed() + 903;
  const long cases = scaled_cases(20000);
  std::printf("seed %llu, %ld cases\n", static_cast<unsigned long long>(seed), cases);
  Rng rng(seed);
  long failures = 0, sets = 0;
  for (long i = 0; i < cases && failures < 10; ++i) {
    double built = 0;
    // (Sets are checked on motions built with interior jerks, as above.)
    const bool with_set = i % 5 == 0;
    AxisProblem p = random_some_starts_problem(rng, built, rng.chance(0.3), nullptr, with_set);
    p.target.position = p.current.position;  // free
    Profile prof;
    DurationSet set;
    const Result r = solve_velocity(p.current, p.target.velocity, p.target.acceleration, p.limits, prof,
                                    with_set ? &set : nullptr);
    std::string why;
    CheckOptions free_position;
    free_position.check_position = false;
    if (r != Result::Finished) {
      why = to_string(r);
    } else if (const ::testing::AssertionResult ok = ProfileIsValid(prof, p, free_position); !ok) {
      why = ok.message();
    } else if (prof.brake_phase_count() != 0) {
      why = "braked, although a motion within the limits reaches the target";
    } else if (!no_longer_than(prof.duration(), built)) {
      why = "lasts " + g17(prof.duration()) + " s, longer than the motion it was built by, " + g17(built) + " s";
    } else if (with_set) {
      ++sets;
      Profile at;
      const double T = inner_duration(set, built);
      if (!holds(set, built)) {
        why = "the set does not contain the known motion's " + g17(built) + " s";
      } else if (must_keep_sign(p) && (set.n_blocked == 0 || std::isfinite(set.blocked[set.n_blocked - 1].hi))) {
        why = "the set is not bounded";
      } else if (T > 0 && solve_velocity_for_duration(p.current, p.target.velocity, p.target.acceleration, p.limits,
                                                      T, at) != Result::Finished) {
        why = "step 2 refuses " + g17(T) + " s, which the set contains";
      } else if (T > 0 && !ProfileIsValid(at, p, free_position)) {
        why = ProfileIsValid(at, p, free_position).message();
      }
    }
    if (!why.empty()) {
      ADD_FAILURE() << "case " << i << ": " << why << "\n  " << describe_problem(p) << "\n  built in " << g17(built)
                    << " s";
      ++failures;
    }
  }
  EXPECT_GT(sets, 0);
}

TEST(ReachabilityProperty, TargetsAnywhereInsideTheLimitsAreSolvedOrRefusedWithTheirReason) {
  // Starts and targets uniform in the box of the limits (half the starts in the
  // admissible set), the displacement uniform: every answer valid, every refusal one
  // of the codes that say the target cannot be reached from this start. Whether no
  // motion exists is checked by the LP oracle (tests/oracle/test_reachability_oracle.cpp).
  const std::uint64_t seed = test_seed() + 904;
  const long cases = scaled_cases(20000);
  std::printf("seed %llu, %ld cases\n", static_cast<unsigned long long>(seed), cases);
  Rng rng(seed);
  std::map<std::string, long> outcomes;
  long failures = 0;
  for (long i = 0; i < cases && failures < 10; ++i) {
    AxisProblem p;
    p.limits = random_limits(rng, rng.chance(0.3));
    do {
      p.current = random_box_state(rng, p.limits);
    } while (i % 2 == 0 && !holdable(p.current, p.limits));
    p.target = random_box_state(rng, p.limits);
    p.current.position = rng.uniform(-4, 4);
    p.target.position = rng.uniform(-4, 4);
    const bool velocity = i % 4 == 3;
    if (velocity) p.target.position = p.current.position;
    Profile prof;
    const Result r = velocity ? solve_velocity(p.current, p.target.velocity, p.target.acceleration, p.limits, prof)
                              : solve_min_time(p, prof);
    ++outcomes[to_string(r)];
    if (r == Result::Finished) {
      CheckOptions options;
      options.check_position = !velocity;
      const ::testing::AssertionResult ok = ProfileIsValid(prof, p, options);
      if (!ok) {
        ADD_FAILURE() << "case " << i << ": " << ok.message();
        ++failures;
      }
      continue;
    }
    const bool explained = r == Result::ErrorTargetUnreachable ||
                           (r == Result::ErrorPositionUnreachable && p.limits.min_velocity == 0 && !velocity);
    if (!explained) {
      ADD_FAILURE() << "case " << i << ": " << to_string(r) << (velocity ? " (velocity interface)" : "") << "\n  "
                    << describe_problem(p);
      ++failures;
    }
  }
  for (const auto& [code, count] : outcomes) std::printf("  %s: %ld\n", code.c_str(), count);
  EXPECT_GT(outcomes["finished"], cases / 2);
}

TEST(ReachabilityProperty, ExamplesOfTheDerivation) {
  const AxisLimits unit = AxisLimits::symmetric(1, 1, 1);
  // Velocity interface: from (v, a) = (1, -1) to (0.9, -1), 0.1 s at zero jerk.
  Profile prof;
  ASSERT_EQ(solve_velocity(State{0, 1, -1}, 0.9, -1, unit, prof), Result::Finished);
  EXPECT_NEAR(prof.duration(), 0.1, 1e-12);
  EXPECT_NEAR(prof.end_state().velocity, 0.9, tolerance::kVelocity);
  // Position interface: the same hold covers 0.1 - 0.1²/2 = 0.095.
  const AxisProblem hold{{0, 1, -1}, {0.095, 0.9, -1}, unit};
  ASSERT_EQ(solve_min_time(hold, prof), Result::Finished);
  EXPECT_NEAR(prof.duration(), 0.1, 1e-9);
  EXPECT_TRUE(ProfileIsValid(prof, hold));
  // From rest to a target whose acceleration cannot return to zero within v_max:
  // planned, not refused.
  const AxisProblem unholdable{{0, 0, 0}, {1, 0.9, 0.5}, unit};
  ASSERT_EQ(solve_min_time(unholdable, prof), Result::Finished);
  EXPECT_TRUE(ProfileIsValid(prof, unholdable));
  EXPECT_FALSE(holdable(prof.end_state(), unit));
}

}  // namespace
}  // namespace softmotion::testing
