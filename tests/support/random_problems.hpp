// softmotion tests — fixed-seed random problem generators (STYLE.md §3.6).
//
// std::mt19937_64 is fully specified by the standard; the transforms below are
// our own, so a seed gives the same cases with every standard library.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "softmotion/solver/solver.hpp"

namespace softmotion::testing {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  /// Uniform in [lo, hi) with 53 random bits.
  double uniform(double lo, double hi) {
    const double u = static_cast<double>(g_() >> 11) * (1.0 / 9007199254740992.0);
    return lo + (hi - lo) * u;
  }
  /// Log-uniform in [lo, hi), lo > 0.
  double log_uniform(double lo, double hi);
  bool chance(double p) { return uniform(0, 1) < p; }
  int integer(int lo, int hi_inclusive) { return lo + static_cast<int>(g_() % static_cast<std::uint64_t>(hi_inclusive - lo + 1)); }
  std::uint64_t next() { return g_(); }

 private:
  std::mt19937_64 g_;
};

/// Seed of this run: $SOFTMOTION_SEED or the given default. Printed by the tests.
std::uint64_t test_seed(std::uint64_t default_seed = 20261212);
/// Number of random cases: $SOFTMOTION_PROPERTY_CASES (a count) or the default.
long property_cases(long default_count);
/// Multiply the default count by $SOFTMOTION_PROPERTY_SCALE (e.g. 100 for nightly runs).
long scaled_cases(long default_count);

enum class ProblemFamily {
  RestToRest,    // v = a = 0 at both ends
  General,       // arbitrary start inside the limits, arbitrary valid target
  Asymmetric,    // directional limits, including forward-only axes (min_velocity = 0)
  BrakeStart,    // start outside the limits or doomed to leave them
  Edge,          // exact degeneracies: on the limits, zero or tiny displacement, ...
  WideLimits,    // limits spread over six orders of magnitude
  LongDuration,  // motions lasting up to 1e4 s
  Unholdable,    // targets whose acceleration cannot return to zero within the limits after arriving
  SomeStarts,    // targets only some starts reach, from a start built backwards from the target
};
const char* family_name(ProblemFamily f);

AxisLimits random_limits(Rng& rng, bool asymmetric, double lo = 0.5, double hi = 2.0);
/// A state inside the admissible set of the limits (can be continued without violation).
State random_admissible_state(Rng& rng, const AxisLimits& l);
/// A valid target (v, a): reachable from inside the limits and holdable after it.
State random_target_state(Rng& rng, const AxisLimits& l);
/// A target (v, a) with a != 0, arrivable from rest (the velocity just before it
/// stays inside the limits): holdable when `hold`, otherwise one whose velocity
/// would cross the limit it accelerates towards (v + a|a|/(2j) beyond it).
State random_moving_target(Rng& rng, const AxisLimits& l, bool hold);
AxisProblem random_problem(Rng& rng, ProblemFamily family);
/// The target can be arrived at from rest and held after arriving (the classic
/// targets: every start reaches them, docs/math/reachability.md §2).
bool target_approachable_and_holdable(const AxisProblem& p);

/// A state uniform in the box of the limits (possibly doomed to leave them).
State random_box_state(Rng& rng, const AxisLimits& l);

/// A motion of `pieces` constant-jerk pieces run backwards from `target` with the
/// acceleration keeping the sign `sign` (-1 or +1) and every limit held: the start
/// it arrives at (position included) and its duration. Every motion to a target only
/// some starts reach keeps that sign (docs/math/reachability.md §3), so the start is
/// one that reaches the target, by this motion at least. False when the target's
/// acceleration has the other sign or no piece fits.
/// `motion`, when given, receives the pieces in time order as (duration, jerk).
/// `interior`: every jerk strictly inside (-max_jerk, max_jerk), so that the motion is
/// no extremal (its duration lies inside the problem's set, not on an edge of it).
bool backward_start(Rng& rng, const AxisLimits& l, const State& target, int sign, int pieces, State& start,
                    double& duration, std::vector<Phase>* motion = nullptr, bool interior = false);

/// A SomeStarts problem with the duration of the motion it was built by (an upper
/// bound on the time-optimal one).
AxisProblem random_some_starts_problem(Rng& rng, double& built_duration, bool asymmetric,
                                       std::vector<Phase>* motion = nullptr, bool interior = false);

/// The problem as one CSV row of tests/regression/solver_cases.csv (%.17g).
std::string csv_row(const AxisProblem& p);
/// `x` at full precision (%.17g), so that a printed input replays exactly.
std::string g17(double x);
/// A readable dump (%.17g) for failure messages.
std::string describe_problem(const AxisProblem& p);

}  // namespace softmotion::testing
