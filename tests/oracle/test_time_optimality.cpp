// softmotion — property test: step 1 is time-optimal and its DurationSet is
// right, checked against the independent discretised LP of lp_oracle.hpp.
//
// Which direction each check can be trusted in:
//  - LP Feasible at T is (up to an O(h²) velocity excursion in the first and
//    last step, and GLPK's 1e-7 feasibility tolerance) a valid continuous
//    profile of duration T. So "Feasible below T*" proves the solver
//    suboptimal, and "Feasible inside a blocked interval" proves the interval
//    wrong. These checks have no false alarms from the discretisation.
//  - LP Infeasible at T may be an artefact of the grid (switch times rounded to
//    multiples of h, velocity band tightened by j h²/8). The checks that expect
//    Feasible therefore stay away from every boundary of the duration set by
//    more than the LP's measured loss (see kSteps), skip the oracle's blind
//    zone (in_blind_zone), and measure the oracle's power: an oracle that
//    always answered Infeasible would fail them.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "oracle/lp_oracle.hpp"
#include "support/random_problems.hpp"

namespace softmotion::testing {
namespace {

// Steps of the discretisation. The checks that expect Feasible need the LP's
// own minimum duration T*_N to stay below their margin (2.5 % above T* for the
// power check). Since the LP may use fractional jerks |u_k| < j_max, a step
// holding a continuous switch is averaged rather than rounded, and the loss is
// far below one step: measured T*_N / T* - 1 at N = 100 over ~1000 general
// cases (outside the blind zone): median 0.02 %, 99th percentile 0.4 %,
// maximum 0.9 %. N = 100 keeps one LP at ~2.5 ms, the whole test at ~30 s.
constexpr int kSteps = 100;
// Larger grid used only to re-examine a failing query in the report.
constexpr int kRecheckSteps = 4 * kSteps;
constexpr int kMaxReportedFailures = 20;

struct Counts {
  long cases = 0;
  long unreachable = 0;     // ErrorPositionUnreachable (forward-only axis), skipped
  long outside = 0;         // start outside the limits (brake needed), skipped
  long trivial = 0;         // T* == 0, nothing to check
  long optimality = 0;      // LP queries below T* (check 1)
  long power = 0;           // applicable power checks at 1.025 T* (check 2)
  long blocked = 0;         // blocked-interval midpoints (check 3a)
  long stretch = 0;         // feasible-stretch midpoints (check 3b)
  long blind = 0;           // Feasible-expecting queries skipped in the oracle's blind zone
  long narrow = 0;          // blocked intervals or stretches too narrow to check, skipped
  long lp_errors = 0;       // GLPK failures
  long failing_cases = 0;
  long lp_solves = 0;
};

std::string describe_durations(const DurationSet& d) {
  std::string s = "t_min " + g17(d.t_min) + ", blocked";
  if (d.n_blocked == 0) s += " none";
  for (int i = 0; i < d.n_blocked; ++i) {
    s += " (" + g17(d.blocked[i].lo) + ", " + g17(d.blocked[i].hi) + ")";
  }
  return s;
}

// Integrates an LP solution again, continuously and in long double, and says
// how far it is from a valid profile: that is what makes an unexpected
// Feasible answer believable (or exposes the oracle).
std::string describe_lp_solution(const AxisProblem& p, double T, const std::vector<double>& u) {
  const AxisLimits& l = p.limits;
  const long double h = static_cast<long double>(T) / static_cast<long double>(u.size());
  long double pos = p.current.position, v = p.current.velocity, a = p.current.acceleration;
  long double jerk_excess = 0, v_excess = 0, a_excess = 0;
  auto note_v = [&](long double x) {
    v_excess = std::fmax(v_excess, std::fmax(x - l.max_velocity, l.min_velocity - x));
  };
  for (double uk : u) {
    const long double j = uk;
    jerk_excess = std::fmax(jerk_excess, std::fabs(j) - l.max_jerk);
    // Interior extremum of v(τ) = v + a τ + j τ²/2 at τ = -a/j.
    if (j != 0) {
      const long double tau = -a / j;
      if (tau > 0 && tau < h) note_v(v - a * a / (2 * j));
    }
    pos += h * (v + h * (a / 2 + h * j / 6));
    v += h * (a + h * j / 2);
    a += h * j;
    note_v(v);
    a_excess = std::fmax(a_excess, std::fmax(a - l.max_acceleration, l.min_acceleration - a));
  }
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "LP solution (N = %zu, h = %.6g, margin j h^2/8 = %.3g): jerk excess %.3g, velocity excess %.3g, "
                "acceleration excess %.3g, end error p %.3g v %.3g a %.3g",
                u.size(), static_cast<double>(h), l.max_jerk * static_cast<double>(h * h) / 8,
                static_cast<double>(jerk_excess), static_cast<double>(v_excess), static_cast<double>(a_excess),
                static_cast<double>(std::fabs(pos - p.target.position)),
                static_cast<double>(std::fabs(v - p.target.velocity)),
                static_cast<double>(std::fabs(a - p.target.acceleration)));
  return buf;
}

struct Case {
  long index;
  AxisProblem problem;
  double t_star;
  DurationSet durations;
};

// One oracle query with its expected answer. A GLPK error and a wrong answer
// are both test failures; the message carries everything needed to replay it.
bool expect_lp(const Case& c, const char* check, double T, LpStatus expected, Counts& n) {
  ++n.lp_solves;
  const LpStatus got = lp_feasible(c.problem, T, kSteps);
  if (got == LpStatus::Error) ++n.lp_errors;
  if (got == expected) return true;
  std::vector<double> jerks;
  const LpStatus fine = lp_feasible(c.problem, T, kRecheckSteps, &jerks);
  std::string detail = "at N = " + std::to_string(kRecheckSteps) + " the LP is " + to_string(fine);
  if (fine == LpStatus::Feasible) detail += "; " + describe_lp_solution(c.problem, T, jerks);
  EXPECT_TRUE(got != LpStatus::Error) << "case " << c.index << ", " << check << ": GLPK failed at T = "
                                      << g17(T) << "\n  " << describe_problem(c.problem);
  EXPECT_TRUE(got == expected) << "case " << c.index << ", " << check << ": LP at T = " << g17(T)
                               << " (= " << g17(T / c.t_star) << " T*) with N = " << kSteps << " is "
                               << to_string(got) << ", expected " << to_string(expected) << "\n  "
                               << describe_problem(c.problem) << "\n  solver: T* = " << g17(c.t_star)
                               << ", " << describe_durations(c.durations) << "\n  " << detail;
  return false;
}

// True when the oracle cannot be expected to find a profile at T although one
// exists (lp_oracle.hpp, forced_velocity_headroom): the headroom must exceed
// the margin m for the LP to be feasible at all; twice m leaves room for the
// grid's time loss near the forced peak.
bool in_blind_zone(const AxisProblem& p, double T) {
  return forced_velocity_headroom(p) < 2.0 * lp_velocity_margin(p, T, kSteps);
}

// True when the duration set contains every T in [lo, hi] (blocked intervals are open).
bool contains_all(const DurationSet& d, double lo, double hi) {
  if (!(lo >= d.t_min)) return false;
  for (int i = 0; i < d.n_blocked; ++i) {
    if (d.blocked[i].lo < hi && d.blocked[i].hi > lo) return false;
  }
  return true;
}

// The current state is inside the limits and can stay there (no brake
// pre-profile, which the oracle does not model): a start that is inside but
// doomed to overshoot has a negative forced headroom.
bool starts_inside(const AxisProblem& p) {
  const AxisLimits& l = p.limits;
  const State& s = p.current;
  return s.velocity >= l.min_velocity && s.velocity <= l.max_velocity && s.acceleration >= l.min_acceleration &&
         s.acceleration <= l.max_acceleration && forced_velocity_headroom(l, s, true) >= 0.0;
}

bool check_case(const Case& c, Counts& n) {
  const double T = c.t_star;
  const DurationSet& d = c.durations;
  bool ok = true;

  // 1. Optimality: no discretised (hence valid) profile is shorter than T*.
  for (double f : {0.5, 0.9, 1.0 - 2e-3}) {
    ++n.optimality;
    ok &= expect_lp(c, "optimality", T * f, LpStatus::Infeasible, n);
  }

  // 2. Power: at 1.025 T*, where the set claims feasibility 1.5 % of T* either
  //    side, the LP must find a profile (a 2.5 % suboptimal oracle would not).
  if (contains_all(d, 1.01 * T, 1.04 * T)) {
    if (in_blind_zone(c.problem, 1.025 * T)) {
      ++n.blind;
    } else {
      ++n.power;
      ok &= expect_lp(c, "power at 1.025 T*", 1.025 * T, LpStatus::Feasible, n);
    }
  }

  // 3a. A blocked interval contains no valid profile.
  for (int i = 0; i < d.n_blocked; ++i) {
    const Interval& b = d.blocked[i];
    if (b.hi - b.lo > 0.02 * b.hi) {
      ++n.blocked;
      ok &= expect_lp(c, "blocked-interval midpoint", 0.5 * (b.lo + b.hi), LpStatus::Infeasible, n);
    } else {
      ++n.narrow;
    }
  }

  // 3b. Every wide feasible stretch — before, between and after the blocked
  //     intervals, the last one cut at 2 T* + 1 — contains valid profiles.
  double from = d.t_min;
  for (int i = 0; i <= d.n_blocked; ++i) {
    const double to = i < d.n_blocked ? d.blocked[i].lo : 2 * T + 1;
    const double mid = 0.5 * (from + to);
    if (to - from > 0.1 * T) {
      if (in_blind_zone(c.problem, mid)) {
        ++n.blind;
      } else {
        ++n.stretch;
        ok &= expect_lp(c, "feasible-stretch midpoint", mid, LpStatus::Feasible, n);
      }
    } else {
      ++n.narrow;
    }
    if (i < d.n_blocked) from = d.blocked[i].hi;
  }
  return ok;
}

void run_family(ProblemFamily family, long cases) {
  const std::uint64_t seed = test_seed() + static_cast<std::uint64_t>(family);
  std::printf("[ oracle %s ] seed %llu, %ld cases, N = %d\n", family_name(family),
              static_cast<unsigned long long>(seed), cases, kSteps);
  Rng rng(seed);
  Counts n;
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i < cases && n.failing_cases < kMaxReportedFailures; ++i) {
    const AxisProblem p = random_problem(rng, family);
    ++n.cases;
    if (!starts_inside(p)) {
      ++n.outside;
      continue;
    }
    Profile profile;
    DurationSet durations;
    const Result r = solve_min_time(p, profile, &durations);
    if (r == Result::ErrorPositionUnreachable) {
      ++n.unreachable;
      continue;
    }
    if (r != Result::Finished) {
      ADD_FAILURE() << "case " << i << ": solve_min_time returned " << to_string(r) << "\n  " << describe_problem(p);
      ++n.failing_cases;
      continue;
    }
    const double t_star = profile.duration();
    if (!(t_star > 0.0)) {
      ++n.trivial;
      continue;
    }
    if (!check_case(Case{i, p, t_star, durations}, n)) ++n.failing_cases;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const long checked = n.cases - n.unreachable - n.outside - n.trivial;
  std::printf("[ oracle %s ] %ld cases: %ld checked, %ld unreachable (skipped), %ld outside the limits (skipped), "
              "%ld trivial\n",
              family_name(family), n.cases, checked, n.unreachable, n.outside, n.trivial);
  const double power_share = checked > 0 ? 100.0 * static_cast<double>(n.power) / static_cast<double>(checked) : 0.0;
  std::printf("[ oracle %s ] checks: %ld optimality, %ld power (applicable in %.1f %% of the checked cases), "
              "%ld blocked midpoints, %ld feasible-stretch midpoints; skipped: %ld in the oracle's blind zone, "
              "%ld too narrow; %ld GLPK errors, %ld failing cases\n",
              family_name(family), n.optimality, n.power, power_share, n.blocked, n.stretch, n.blind, n.narrow,
              n.lp_errors, n.failing_cases);
  std::printf("[ oracle %s ] %.2f s, %.2f ms per case, %.2f ms per LP (%ld LPs)\n", family_name(family), seconds,
              1e3 * seconds / static_cast<double>(n.cases), 1e3 * seconds / static_cast<double>(n.lp_solves),
              n.lp_solves);
  EXPECT_EQ(n.lp_errors, 0) << "GLPK failed on some queries (see above)";
  EXPECT_EQ(n.outside, 0) << "the generator produced starts outside the limits: the oracle cannot check them";
  EXPECT_GT(n.power, checked / 2) << "the power check applied too rarely to mean anything";
}

TEST(TimeOptimality, GeneralProblemsAgainstLpOracle) { run_family(ProblemFamily::General, scaled_cases(2000)); }

TEST(TimeOptimality, AsymmetricProblemsAgainstLpOracle) { run_family(ProblemFamily::Asymmetric, scaled_cases(500)); }

}  // namespace
}  // namespace softmotion::testing
