// softmotion tests — fixed-seed random problem generators (STYLE.md §3.6).
//
// std::mt19937_64 is fully specified by the standard; the transforms below are
// our own, so a seed gives the same cases with every standard library.
#pragma once

#include <cstdint>
#include <random>
#include <string>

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

/// The problem as one CSV row of tests/regression/solver_cases.csv (%.17g).
std::string csv_row(const AxisProblem& p);
/// A readable dump (%.17g) for failure messages.
std::string describe_problem(const AxisProblem& p);
/// One number at full precision (%.17g), for failure messages.
std::string g17(double x);

}  // namespace softmotion::testing
