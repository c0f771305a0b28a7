// softmotion — the targets a start can reach (docs/math/reachability.md), checked
// against the independent discretised LP of lp_oracle.hpp:
//  - a refusal (ErrorTargetUnreachable) is right: the LP finds no profile at any
//    duration of a scan (an LP Feasible answer is a valid profile, so a refusal it
//    contradicts is wrong; lp_oracle.hpp says why that direction has no false alarm);
//  - the newly accepted classes (unholdable targets, targets only some starts reach,
//    starts doomed to leave the limits that reach them first, targets anywhere in
//    the limits) are time-optimal: no LP profile is shorter than T*;
//  - the oracle has power: at the duration of a motion known to exist (built with
//    jerks strictly inside the limit, so not an extremal) it finds a profile.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "oracle/lp_oracle.hpp"
#include "support/random_problems.hpp"

namespace softmotion::testing {
namespace {

constexpr int kSteps = 100;

// A problem with its start and target anywhere in the box of the limits.
AxisProblem box_problem(Rng& rng) {
  AxisProblem p;
  p.limits = random_limits(rng, rng.chance(0.3));
  p.current = random_box_state(rng, p.limits);
  p.target = random_box_state(rng, p.limits);
  p.current.position = rng.uniform(-2, 2);
  p.target.position = rng.uniform(-2, 2);
  return p;
}

TEST(ReachabilityOracle, RefusalsAreRight) {
  const std::uint64_t seed = test_seed() + 910;
  const long wanted = scaled_cases(40);
  std::printf("seed %llu, %ld refusals\n", static_cast<unsigned long long>(seed), wanted);
  Rng rng(seed);
  long refusals = 0, lp_solves = 0, position_refusals = 0;
  for (long i = 0; refusals < wanted && i < 100000; ++i) {
    // Every other one a target only some starts reach, from a start that reaches its
    // velocity and acceleration, with the target position moved: mostly a refusal of
    // the position, whose motion covers a bounded range of displacements.
    AxisProblem p = box_problem(rng);
    if (refusals % 2 == 1) {
      double built = 0;
      p = random_some_starts_problem(rng, built, rng.chance(0.3));
      p.target.position += rng.uniform(-0.5, 0.5);
    }
    Profile prof;
    const Result r = solve_min_time(p, prof);
    if (r != Result::ErrorTargetUnreachable) continue;
    ++refusals;
    // The durations to scan: those of the velocity motion alone when it exists (a
    // refusal of the position: its set is bounded), else a geometric range.
    Profile velocity_only;
    DurationSet set;
    double lo = 0.02, hi = 20;
    if (solve_velocity(p.current, p.target.velocity, p.target.acceleration, p.limits, velocity_only, &set) ==
        Result::Finished) {
      ++position_refusals;
      lo = set.t_min;
      hi = set.n_blocked > 0 ? set.blocked[set.n_blocked - 1].lo : 20;
    }
    for (int k = 0; k <= 24; ++k) {
      const double T = lo * std::pow(hi / lo * 1.2, k / 24.0);
      ++lp_solves;
      const LpStatus s = lp_feasible(p, T, kSteps);
      EXPECT_NE(s, LpStatus::Error) << describe_problem(p) << " at T = " << g17(T);
      EXPECT_NE(s, LpStatus::Feasible) << "refused, but the LP finds a profile of T = " << g17(T) << "\n  "
                                       << describe_problem(p);
    }
  }
  std::printf("%ld refusals (%ld of the position), %ld LP solves\n", refusals, position_refusals, lp_solves);
  EXPECT_EQ(refusals, wanted);
  EXPECT_GT(position_refusals, wanted / 4);
}

// T* against the LP below it: 0.5, 0.9 and (1 - 2e-3) T* must be infeasible.
void expect_optimal(const AxisProblem& p, double t_star, const char* family, long index) {
  for (double f : {0.5, 0.9, 1 - 2e-3}) {
    const LpStatus s = lp_feasible(p, f * t_star, kSteps);
    EXPECT_EQ(s, LpStatus::Infeasible) << family << " case " << index << ": the LP finds a profile of "
                                       << g17(f * t_star) << " s, shorter than T* = " << g17(t_star) << "\n  "
                                       << describe_problem(p);
  }
}

TEST(ReachabilityOracle, NewlyAcceptedClassesAreTimeOptimal) {
  const std::uint64_t seed = test_seed() + 911;
  const long cases = scaled_cases(120);
  std::printf("seed %llu, %ld cases per class\n", static_cast<unsigned long long>(seed), cases);
  Rng rng(seed);
  long checked = 0;
  for (long i = 0; i < cases; ++i) {
    // An unholdable target from a start inside the admissible set.
    const AxisProblem u = random_problem(rng, ProblemFamily::Unholdable);
    Profile prof;
    if (solve_min_time(u, prof) == Result::Finished && prof.duration() > 1e-3) {
      expect_optimal(u, prof.duration(), "unholdable", i);
      ++checked;
    }
    // A target only some starts reach, from a start that reaches it (maybe doomed).
    double built = 0;
    const AxisProblem s = random_some_starts_problem(rng, built, rng.chance(0.3));
    if (solve_min_time(s, prof) == Result::Finished && prof.duration() > 1e-3) {
      expect_optimal(s, prof.duration(), "some_starts", i);
      ++checked;
    }
    // Anything inside the box that is answered.
    const AxisProblem b = box_problem(rng);
    if (solve_min_time(b, prof) == Result::Finished && prof.brake_phase_count() == 0 && prof.duration() > 1e-3) {
      expect_optimal(b, prof.duration(), "box", i);
      ++checked;
    }
  }
  std::printf("%ld answers checked\n", checked);
  EXPECT_GT(checked, cases);
}

TEST(ReachabilityOracle, TheOracleFindsTheKnownMotions) {
  const std::uint64_t seed = test_seed() + 912;
  const long cases = scaled_cases(100);
  Rng rng(seed);
  long found = 0, tried = 0;
  for (long i = 0; i < cases; ++i) {
    double built = 0;
    const AxisProblem p = random_some_starts_problem(rng, built, rng.chance(0.3), nullptr, true);
    if (built < 1e-2) continue;  // too short for the grid's velocity margin
    ++tried;
    found += lp_feasible(p, built, kSteps) == LpStatus::Feasible;
  }
  std::printf("seed %llu: the LP finds %ld of %ld known motions\n", static_cast<unsigned long long>(seed), found,
              tried);
  EXPECT_GT(tried, cases / 2);
  EXPECT_GE(found, tried / 2);  // the oracle is not blind: most interior durations are found
}

}  // namespace
}  // namespace softmotion::testing
