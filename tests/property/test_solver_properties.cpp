// softmotion — property tests of the one-axis solver (step 1) on random problem families.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <iomanip>

#include "solver/brake.hpp"
#include "solver/prepared.hpp"
#include "solver/validate_internal.hpp"
#include "support/random_problems.hpp"
#include "support/reference.hpp"

namespace softmotion::testing {
namespace {

// A value on, one ulp beside, or near one of the bounds `b`, or anywhere in [-2m, 2m]:
// the branch-free admissibility tests must agree with the field-by-field ones
// exactly at the borders, where rounding decides.
double near_a_bound(Rng& rng, std::initializer_list<double> bounds, double m) {
  if (rng.chance(0.3)) return rng.uniform(-2 * m, 2 * m);
  const double b = *(bounds.begin() + rng.integer(0, static_cast<int>(bounds.size()) - 1));
  switch (rng.integer(0, 3)) {
    case 0: return b;
    case 1: return std::nextafter(b, 2 * b + 1);
    case 2: return std::nextafter(b, -2 * b - 1);
    default: return b * (1 + rng.uniform(-1e-12, 1e-12));
  }
}

// The one-axis lanes ask target_kinematics_ok and in_admissible_set in one pass of
// comparisons without branches; each must give the answer of the checks written
// out case by case (check_target_kinematics; the set S of ALGORITHM.md §5).
TEST(LanePredicates, EqualTheCaseByCaseChecks) {
  const std::uint64_t seed = test_seed() + 77;
  const long cases = scaled_cases(200000);
  std::printf("seed %llu, %ld cases\n", static_cast<unsigned long long>(seed), cases);
  Rng rng(seed);
  long disagreements = 0, refused = 0;
  for (long i = 0; i < cases && disagreements < 10; ++i) {
    AxisLimits l;
    l.max_velocity = rng.log_uniform(1e-3, 1e6);
    l.min_velocity = rng.chance(0.2) ? 0.0 : -rng.log_uniform(1e-3, 1e6);
    l.max_acceleration = rng.log_uniform(1e-3, 1e6);
    l.min_acceleration = -rng.log_uniform(1e-3, 1e6);
    l.max_jerk = rng.log_uniform(1e-3, 1e9);
    const double m = std::fmax(l.max_velocity, -l.min_velocity);
    const double am = std::fmax(l.max_acceleration, -l.min_acceleration);
    // The acceleration at which the braking ramp a²/(2j) spans the velocity range.
    const double a_ramp = std::sqrt(2 * l.max_jerk * (l.max_velocity - l.min_velocity));
    const double v = near_a_bound(rng, {l.max_velocity, l.min_velocity, 0.0}, m);
    const double a = near_a_bound(rng, {l.max_acceleration, l.min_acceleration, a_ramp, -a_ramp, 0.0}, am);
    // The lane's one-pass test is the case-by-case checks of a target that needs no
    // start-aware test: inside the limits (holdable when required) and approachable
    // from rest.
    const bool holdable_required = rng.chance(0.5);
    const bool fast = detail::target_kinematics_ok(v, a, l, holdable_required);
    const bool slow = detail::check_target_kinematics(v, a, l, 0, holdable_required).ok() &&
                      detail::approachable_from_rest(v, a, l);
    refused += slow ? 0 : 1;
    if (fast != slow) {
      ++disagreements;
      ADD_FAILURE() << std::setprecision(17) << "target_kinematics_ok " << fast << " but the case-by-case checks "
                    << slow << " for vf " << v << " af " << a << " limits " << l.max_velocity << " "
                    << l.min_velocity << " " << l.max_acceleration << " " << l.min_acceleration << " " << l.max_jerk
                    << (holdable_required ? " (holdable required)" : "");
    }
    const detail::Lim lim{l.max_velocity, l.min_velocity, l.max_acceleration, l.min_acceleration, l.max_jerk};
    const detail::Tolerances tol =
        rng.chance(0.5) ? detail::Tolerances{} : detail::Tolerances{0, 0, 0, 1e-12 * m, 1e-12 * am};
    bool in_s = !(a > lim.a_max + tol.a_limit || a < lim.a_min - tol.a_limit) &&
                !(v > lim.v_max + tol.v_limit || v < lim.v_min - tol.v_limit);
    if (in_s && a > 0 && v + a * a / (2 * lim.j) > lim.v_max + tol.v_limit) in_s = false;
    if (in_s && a < 0 && v - a * a / (2 * lim.j) < lim.v_min - tol.v_limit) in_s = false;
    if (detail::in_admissible_set(v, a, lim, tol) != in_s) {
      ++disagreements;
      ADD_FAILURE() << std::setprecision(17) << "in_admissible_set differs for v " << v << " a " << a;
    }
  }
  std::printf("%ld targets refused\n", refused);
  EXPECT_GT(refused, cases / 10);  // the borders are exercised from both sides
  EXPECT_LT(refused, cases - cases / 10);
  const detail::Lim lim{1, -1, 1, -1, 1};
  EXPECT_FALSE(detail::in_admissible_set(std::nan(""), 0, lim, detail::Tolerances{}));
  EXPECT_FALSE(detail::in_admissible_set(0, std::nan(""), lim, detail::Tolerances{}));
}

class MinTimeProperty : public ::testing::TestWithParam<ProblemFamily> {};

TEST_P(MinTimeProperty, ProfilesAreValidAndReachTheTarget) {
  const ProblemFamily family = GetParam();
  const std::uint64_t seed = test_seed() + static_cast<std::uint64_t>(family);
  const long cases = scaled_cases(100000);
  std::printf("[ family %s ] seed %llu, %ld cases\n", family_name(family), static_cast<unsigned long long>(seed), cases);
  Rng rng(seed);
  const long long net_before = detail::stats().safety_net;
  long unreachable = 0, failures = 0;
  for (long i = 0; i < cases && failures < 10; ++i) {
    const AxisProblem p = random_problem(rng, family);
    Profile profile;
    const Result r = solve_min_time(p, profile);
    if (r == Result::ErrorPositionUnreachable && p.limits.min_velocity == 0) {
      ++unreachable;
      continue;
    }
    if (r != Result::Finished) {
      ADD_FAILURE() << "case " << i << ": " << to_string(r) << "\n  " << describe_problem(p);
      ++failures;
      continue;
    }
    const ::testing::AssertionResult ok = ProfileIsValid(profile, p);
    if (!ok) {
      ADD_FAILURE() << "case " << i << ": " << ok.message();
      ++failures;
    }
    // The optimum alone searches only the type the critical length selects; the
    // duration set searches every family. Both must find the same minimum.
    Profile all;
    DurationSet ds;
    if (solve_min_time(p, all, &ds) != Result::Finished ||
        std::fabs(all.duration() - profile.duration()) > 1e-12 * (1 + profile.duration()) ||
        std::fabs(ds.t_min - all.duration()) > 1e-12 * (1 + all.duration())) {
      ADD_FAILURE() << "case " << i << ": type-selected duration " << profile.duration()
                    << " differs from the all-families duration " << all.duration() << "\n  " << describe_problem(p);
      ++failures;
    }
  }
  const long long net = detail::stats().safety_net - net_before;
  std::printf("[ family %s ] unreachable (forward-only) %ld, safety net fired %lld\n", family_name(family), unreachable,
              net);
  EXPECT_EQ(net, 0) << "the safety net fired: a closed form missed a solution";
}

INSTANTIATE_TEST_SUITE_P(Families, MinTimeProperty,
                         ::testing::Values(ProblemFamily::RestToRest, ProblemFamily::General,
                                           ProblemFamily::Asymmetric, ProblemFamily::BrakeStart, ProblemFamily::Edge,
                                           ProblemFamily::WideLimits, ProblemFamily::LongDuration),
                         [](const auto& param_info) { return std::string(family_name(param_info.param)); });

}  // namespace
}  // namespace softmotion::testing
