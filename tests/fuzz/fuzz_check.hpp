// softmotion fuzzing — what every harness checks on every answer, and how it reports.
//
// A finding prints what was wrong and the whole input at %.17g (one-axis problems
// as a row of tests/regression/solver_cases.csv), then aborts: libFuzzer saves the
// bytes as crash-<sha1> and the input can be replayed with `<harness> crash-<sha1>`.
//
// Validity is judged by the same independent checker as the unit and property
// tests (tests/support/reference.hpp: long-double re-integration, the limits at
// dense samples and at the velocity extrema inside phases, the end state against
// the target within core/tolerance.hpp), so a fuzz finding and a test failure
// mean the same thing.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "softmotion/core/integrate.hpp"
#include "softmotion/core/result.hpp"
#include "softmotion/core/tolerance.hpp"
#include "softmotion/profile/duration_set.hpp"
#include "softmotion/profile/profile.hpp"
#include "softmotion/solver/solver.hpp"
#include "support/random_problems.hpp"
#include "support/reference.hpp"
#include "support/tolerated_target.hpp"

namespace softmotion::fuzz {

/// Print the finding and the input, then abort (libFuzzer keeps the input).
[[noreturn]] inline void finding(const std::string& what, const std::string& input) {
  std::fprintf(stderr, "\n==== softmotion fuzz finding ====\n%s\ninput:\n%s\n================================\n",
               what.c_str(), input.c_str());
  std::fflush(stderr);
  std::abort();
}

/// With SOFTMOTION_FUZZ_DUMP set in the environment, print the problem a harness
/// decoded from its bytes (at %.17g, before it is checked) to stderr. The libFuzzer
/// harness and the replay built with the default compiler must print the same for
/// the same file (fuzz_input.hpp says why they once did not).
inline void decoded(const std::string& problem) {
  static const bool on = std::getenv("SOFTMOTION_FUZZ_DUMP") != nullptr;
  if (!on) return;
  std::fprintf(stderr, "==== decoded ====\n%s\n", problem.c_str());
  std::fflush(stderr);
}

inline std::string number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

/// One-axis problem as a solver_cases.csv problem (p0 … j_max at %.17g).
inline std::string row(const AxisProblem& p) { return "p0,v0,a0,pf,vf,af,v_max,v_min,a_max,a_min,j_max = " + testing::csv_row(p); }

/// -1xx: the input was refused.
inline bool is_input_error(Result r) noexcept { return static_cast<int>(r) <= -100 && static_cast<int>(r) > -200; }

/// |a - b| within the relative rounding the synchronisation layer allows (1e-9).
inline bool close(double a, double b) noexcept { return std::fabs(a - b) <= 1e-9 * (1 + std::fabs(b)); }

/// The message of a validation report names its field (and axis, when it has one).
inline std::string message_problem(const Validation& v) {
  const std::string m = describe(v);
  if (m.empty()) return "empty message";
  if (v.field != Field::None) {
    std::string f = field_name(v.field);
    if (v.axis >= 0) f += "[" + std::to_string(v.axis) + "]";
    if (m.find(f) == std::string::npos) return "message \"" + m + "\" does not name " + f;
  }
  if (m.find("nan") != std::string::npos && std::isfinite(v.value) && std::isfinite(v.bound)) {
    return "message \"" + m + "\" prints a NaN";
  }
  return {};
}

/// An input validate() rejects: the planner must answer with the same code and
/// report (field and axis), and the message must name them.
inline void check_rejection(const Validation& v, Result r, const Validation& details, const char* planner,
                            const std::string& input) {
  if (r != v.code || details.code != v.code || details.field != v.field || details.axis != v.axis) {
    finding(std::string("validate() says ") + to_string(v.code) + " (" + describe(v) + "), " + planner + " " +
                to_string(r) + " (" + describe(details) + ")",
            input);
  }
  const std::string m = message_problem(v);
  if (!m.empty()) finding(m, input);
}

/// Every phase finite, every stored state finite, duration finite and >= 0.
inline std::string profile_finite(const Profile& p) {
  if (!std::isfinite(p.duration()) || p.duration() < 0) return "duration " + number(p.duration());
  for (int i = 0; i <= p.phase_count(); ++i) {
    const State& s = p.phase_start_state(i);
    if (!std::isfinite(s.position) || !std::isfinite(s.velocity) || !std::isfinite(s.acceleration)) {
      return "state at phase " + std::to_string(i) + " not finite";
    }
    if (i < p.phase_count() && !(std::isfinite(p.phase(i).duration) && std::isfinite(p.phase(i).jerk))) {
      return "phase " + std::to_string(i) + " not finite";
    }
  }
  return {};
}

/// Distance and velocity change a profile travels (from its stored states).
struct Travel {
  double path = 0, velocity = 0;
};
inline Travel travel(const Profile& prof) noexcept {
  Travel t;
  for (int k = 0; k < prof.phase_count(); ++k) {
    const State& s = prof.phase_start_state(k);
    const State& e = prof.phase_start_state(k + 1);
    const double d = prof.phase(k).duration;
    t.path += std::fmax(std::fabs(e.position - s.position), 0.5 * (std::fabs(s.velocity) + std::fabs(e.velocity)) * d);
    t.velocity += std::fmax(std::fabs(e.velocity - s.velocity), 0.5 * (std::fabs(s.acceleration) + std::fabs(e.acceleration)) * d);
  }
  return t;
}

/// The supported range of docs/reliability.md (ALGORITHM.md §8 as the floor):
/// limits in [1e-3, 1e6] (jerk up to 1e9; min_velocity may be 0), positions up to
/// 1e6, displacements up to 1e4, durations up to 1e4 s, braking distances of the
/// start and target velocities up to 1e4, the distance the start covers before it
/// can turn at the jerk limit, and the braking distance of the velocity it heads
/// for, up to 1e4; a start within the limits or outside
/// them by at most three times the larger limit's magnitude, targets within 1e6.
/// The same bounds as the solver's own (src/solver/prepared.cpp), written out
/// independently.
inline bool in_supported_range(const AxisProblem& p, double duration, bool check_position = true) noexcept {
  const AxisLimits& l = p.limits;
  auto within = [](double x, double lo, double hi) { return std::fabs(x) >= lo && std::fabs(x) <= hi; };
  const double vs = std::fmax(l.max_velocity, -l.min_velocity), as = std::fmax(l.max_acceleration, -l.min_acceleration);
  const State& s = p.current;
  // Braking distances at the acceleration limits: stopping from the start velocity,
  // and reaching the target velocity from rest.
  const double stop = s.velocity * s.velocity / (2 * (s.velocity > 0 ? -l.min_acceleration : l.max_acceleration));
  const double vf = p.target.velocity;
  const double start = vf * vf / (2 * (vf > 0 ? l.max_acceleration : -l.min_acceleration));
  // The start's momentum: even with unlimited acceleration and the jerk at its
  // limit against the velocity it heads for, it covers this much before turning.
  const long double J = l.max_jerk, a = s.acceleration, v = s.velocity;
  const long double heading = v + a * std::fabs(a) / (2 * J) >= 0 ? 1 : -1;
  const long double turn = (heading * a + std::sqrt(a * a + 2 * J * heading * v)) / J;  // v(turn) = 0
  const long double turning = heading * v * turn + heading * a * turn * turn / 2 - J * turn * turn * turn / 6;
  // And from the velocity it heads for, once its acceleration is gone, it must
  // still stop at the acceleration limit.
  const long double c = v + a * std::fabs(a) / (2 * J);
  const long double stop_c = c * c / (2 * (c > 0 ? -l.min_acceleration : l.max_acceleration));
  return stop + start <= 1e4 && turning <= 1e4L && stop_c <= 1e4L && within(l.max_velocity, 1e-3, 1e6) && (l.min_velocity == 0 || within(l.min_velocity, 1e-3, 1e6)) &&
         within(l.max_acceleration, 1e-3, 1e6) && within(l.min_acceleration, 1e-3, 1e6) &&
         within(l.max_jerk, 1e-3, 1e9) && (!check_position || std::fabs(p.target.position - s.position) <= 1e4) &&
         std::fabs(s.position) <= 1e6 && (!check_position || std::fabs(p.target.position) <= 1e6) &&
         s.velocity <= l.max_velocity + 3 * vs && s.velocity >= l.min_velocity - 3 * vs &&
         s.acceleration <= l.max_acceleration + 3 * as && s.acceleration >= l.min_acceleration - 3 * as &&
         std::fabs(p.target.velocity) <= 1e6 && std::fabs(p.target.acceleration) <= 1e6 && duration <= 1e4;
}

/// The limits alone lie beyond the supported range (any start and target).
inline bool limits_beyond_range(const AxisLimits& l) noexcept {
  AxisProblem p;
  p.limits = l;
  return !in_supported_range(p, 0);
}

/// ErrorOutOfRange for an input validate() accepted is a clean answer only beyond
/// the supported range: the problem's values, or the motion, which must then last
/// longer than 1e4 s. The latter is checked independently of the step-1 code that
/// refused: step 2 must find no profile at any of 1e4, 5e3, 2.5e3, ... 10 s
/// (a feasible set is [t_min, ∞) minus blocked intervals, so some probe hits it when
/// t_min is well below 1e4).
/// The motion of `p` must keep the sign of its acceleration all the way
/// (docs/math/reachability.md §3): its target cannot be arrived at from a = 0 inside
/// the velocity limits, or its start inside them is doomed to leave them. Such a
/// motion covers a bounded range of durations and displacements, so a refusal of its
/// target position (ErrorTargetUnreachable on target_position) and a duration set
/// that ends are its nature, not a failure (tests/oracle checks them against the LP).
inline bool keeps_acceleration_sign(const AxisProblem& p) noexcept {
  const AxisLimits& l = p.limits;
  const double vs = std::fmax(l.max_velocity, -l.min_velocity);
  const double tv = 1e-12 * std::fmax(1.0, vs);  // the limits' tolerance, kLimit
  const State& t = p.target;
  const State& s = p.current;
  const double rt = t.acceleration * t.acceleration / (2 * l.max_jerk);
  const double rs = s.acceleration * s.acceleration / (2 * l.max_jerk);
  const bool target_only_some = (t.acceleration < 0 && t.velocity + rt > l.max_velocity - tv) ||
                                (t.acceleration > 0 && t.velocity - rt < l.min_velocity + tv);
  const bool start_doomed = (s.acceleration < 0 && s.velocity - rs < l.min_velocity + tv) ||
                            (s.acceleration > 0 && s.velocity + rs > l.max_velocity - tv);
  return target_only_some || start_doomed;
}

inline bool out_of_range_allowed(const AxisProblem& p) noexcept {
  if (!in_supported_range(p, 0)) return true;
  Profile prof;
  for (double T = 1e4; T >= 10; T *= 0.5) {
    if (solve_for_duration(p, T, prof) == Result::Finished) return false;
  }
  return true;
}

/// out_of_range_allowed for the velocity interface (p.target.position ignored):
/// beyond the supported range, or no profile at any probe duration up to 1e4 s.
inline bool velocity_out_of_range_allowed(const AxisProblem& p) noexcept {
  if (!in_supported_range(p, 0, false)) return true;
  Profile prof;
  for (double T = 1e4; T >= 10; T *= 0.5) {
    if (solve_velocity_for_duration(p.current, p.target.velocity, p.target.acceleration, p.limits, T, prof) ==
        Result::Finished) {
      return false;
    }
  }
  return true;
}

/// Validity as a user sees it (at_time on the stored double states), for answers
/// beyond the supported range, where "a valid profile or a clear error" is the
/// contract (ALGORITHM.md §8): the limits hold after the brake at phase borders,
/// quarter points and the velocity extrema; the end state is the target within the
/// scaled tolerances plus kTravelRelative times the distance (and velocity change)
/// travelled. Unlike the reference checker it does not re-integrate in long double:
/// out there the exact-arithmetic reading of the phases drifts from the double
/// states by ε·|Δa|·T², which for a 1e10-s motion is no longer small.
/// own_arithmetic_problem with the end position's tolerance scaled by `pscale`.
inline std::string own_arithmetic_problem_at(const Profile& prof, const AxisProblem& p, bool check_position,
                                             double pscale) {
  const AxisLimits& l = p.limits;
  const double vs = std::fmax(l.max_velocity, -l.min_velocity), as = std::fmax(l.max_acceleration, -l.min_acceleration);
  const double tv = tolerance::scaled(tolerance::kLimit, vs), ta = tolerance::scaled(tolerance::kLimit, as);
  const State& s0 = prof.start_state();
  if (s0.position != p.current.position || s0.velocity != p.current.velocity || s0.acceleration != p.current.acceleration) {
    return "the profile does not start at the current state";
  }
  const Travel tr = travel(prof);
  const double path = tr.path, vtravel = tr.velocity;
  // Velocity and acceleration change before phase k, starting from the solver's own
  // allowance for rounding of the start values (widen_for_start in src/solver/problem.hpp).
  double v_so_far = std::fabs(p.current.velocity) + p.current.acceleration * p.current.acceleration / (2 * l.max_jerk);
  double a_so_far = std::fabs(p.current.acceleration);
  for (int k = 0; k < prof.phase_count(); ++k) {
    const Phase ph = prof.phase(k);
    const State& s = prof.phase_start_state(k);
    const State& e = prof.phase_start_state(k + 1);
    if (!(std::fabs(ph.jerk) <= l.max_jerk * (1 + 1e-12))) return "|jerk| of phase " + std::to_string(k) + " above max_jerk";
    // The rounding carried from earlier phases, as in the reference checker (and the
    // solver's own limit tolerances after a brake from far outside).
    // An acceleration error (kTravelRelative of the change) also moves the velocity
    // for as long as it is carried: bounded here by the whole elapsed time.
    const double elapsed = prof.phase_start_time(k + 1);
    const double tvk = tv + tolerance::kTravelRelative * (v_so_far + (a_so_far + std::fabs(ph.jerk) * ph.duration) * elapsed);
    const double tak = ta + tolerance::kTravelRelative * a_so_far;
    v_so_far += std::fabs(e.velocity - s.velocity) + 0.5 * (std::fabs(s.acceleration) + std::fabs(e.acceleration)) * ph.duration;
    a_so_far += std::fabs(ph.jerk) * ph.duration;
    if (k < prof.brake_phase_count()) continue;
    double probes[6] = {0, 0.25 * ph.duration, 0.5 * ph.duration, 0.75 * ph.duration, ph.duration, 0};
    int m = 5;
    if (ph.jerk != 0 && -s.acceleration / ph.jerk > 0 && -s.acceleration / ph.jerk < ph.duration) {
      probes[m++] = -s.acceleration / ph.jerk;
    }
    for (int q = 0; q < m; ++q) {
      const Sample x = integrate_sample(s, probes[q], ph.jerk);
      if (x.velocity > l.max_velocity + tvk || x.velocity < l.min_velocity - tvk ||
          x.acceleration > l.max_acceleration + tak || x.acceleration < l.min_acceleration - tak) {
        return "phase " + std::to_string(k) + " at +" + number(probes[q]) + " s: velocity " + number(x.velocity) +
               ", acceleration " + number(x.acceleration) + " outside the limits";
      }
    }
  }
  const State& e = prof.end_state();
  // The travel terms with a factor 4: the solver bounds the travel of the brake and of
  // the candidate after it separately (a brake that overshoots 5e6 and comes back).
  const double tp = tolerance::scaled(tolerance::kPosition, pscale) + 4 * tolerance::kTravelRelative * path;
  const double tvv = tolerance::scaled(tolerance::kVelocity, vs) + 4 * tolerance::kTravelRelative * vtravel;
  const double taa = tolerance::scaled(tolerance::kAcceleration, as);
  if (check_position && std::fabs(e.position - p.target.position) > tp) {
    return "end position " + number(e.position) + ", target " + number(p.target.position) + " (tolerance " + number(tp) + ")";
  }
  if (std::fabs(e.velocity - p.target.velocity) > tvv) {
    return "end velocity " + number(e.velocity) + ", target " + number(p.target.velocity) + " (tolerance " + number(tvv) + ")";
  }
  if (std::fabs(e.acceleration - p.target.acceleration) > taa) {
    return "end acceleration " + number(e.acceleration) + ", target " + number(p.target.acceleration);
  }
  return {};
}

inline std::string own_arithmetic_problem(const Profile& prof, const AxisProblem& p, bool check_position) {
  return own_arithmetic_problem_at(prof, p, check_position,
                                   std::fmax(std::fabs(p.current.position), std::fabs(p.target.position)));
}

/// The profile is valid for the problem: within the supported range by the reference
/// checker (long-double re-integration, 16 samples per phase), beyond it as a user
/// sees it (own_arithmetic_problem). Finite everywhere in both cases.
inline std::string profile_problem(const Profile& prof, const AxisProblem& p, bool check_position = true) {
  const std::string f = profile_finite(prof);
  if (!f.empty()) return f;
  if (!in_supported_range(p, prof.duration(), check_position)) {
    const std::string e = own_arithmetic_problem(prof, p, check_position);
    return e.empty() ? e : "(beyond the supported range) " + e;
  }
  const ::testing::AssertionResult ok = testing::ProfileIsValid(prof, p, testing::CheckOptions{16, true, check_position});
  return ok ? std::string() : std::string(ok.message());
}

/// DurationSet invariant (profile/duration_set.hpp) and t_min equal to the optimum.
inline std::string duration_set_problem(const DurationSet& ds, double t_opt) {
  if (!std::isfinite(ds.t_min) || ds.t_min < 0) return "t_min = " + number(ds.t_min);
  if (!close(ds.t_min, t_opt)) return "t_min = " + number(ds.t_min) + " but the optimal profile lasts " + number(t_opt);
  if (ds.n_blocked < 0 || ds.n_blocked > DurationSet::kMaxBlocked) return "n_blocked = " + std::to_string(ds.n_blocked);
  double prev = ds.t_min;
  for (int i = 0; i < ds.n_blocked; ++i) {
    const Interval& iv = ds.blocked[i];
    if (!(iv.lo >= prev) || !(iv.hi > iv.lo) || std::isnan(iv.lo) || std::isnan(iv.hi) ||
        (!std::isfinite(iv.hi) && i + 1 < ds.n_blocked)) {
      return "blocked interval " + std::to_string(i) + " (" + number(iv.lo) + ", " + number(iv.hi) +
             ") breaks the order after " + number(prev);
    }
    prev = iv.hi;
  }
  return {};
}

/// Distance from T to the nearest edge of the set (t_min and every interval end).
inline double distance_to_edge(const DurationSet& ds, double T) noexcept {
  double d = std::fabs(T - ds.t_min);
  for (int i = 0; i < ds.n_blocked; ++i) {
    d = std::fmin(d, std::fabs(T - ds.blocked[i].lo));
    if (std::isfinite(ds.blocked[i].hi)) d = std::fmin(d, std::fabs(T - ds.blocked[i].hi));
  }
  return d;
}

/// The exact optimum `opt` never leaves the end tolerance of its start: every
/// position it passes lies within tol_p = kPosition·max(1, |p0|, |pf|) of p0
/// (docs/reliability.md, "Tolerances and how they scale"; position_extrema covers
/// the phase interiors). Step 1's t_min is the exact optimum, which must land on D
/// itself; for such a motion the position plays no part in what the tolerances
/// accept (staying put is within them), so a valid profile that matches the end
/// velocity and acceleration may be shorter than t_min by as much as t_min: the
/// set is conservative there by construction, not wrong, and a step-2 answer below
/// t_min is a valid trajectory (the reference checker still judges it). Fuzzing:
/// D = 1e-15 from a0 = 1.5e-6 at j = 0.84, whose optimum (3.6e-5 s) spans 1e-15,
/// finished 9.4e-16 from its target at 1.5e-5 s; D = 1e-15 from a0 = 1.19e-3 at
/// j = 1e5 at 3.1e-8 s against t_min = 2.0e-6 s. (A band of the kind
/// (c·tol_p/j)^(1/3) for every |D| <= tol_p would be 9e-3 s at j = 0.84, and would
/// also cover starts with momentum, v0 = 1 leaving and coming back to D = 0, where
/// the tolerance buys only tol_p/|v| = 1e-8 s; the optimum's own extent decides.)
inline bool optimum_within_position_tolerance(const Profile& opt, const AxisProblem& p) noexcept {
  const double pscale = std::fmax(std::fabs(p.current.position), std::fabs(p.target.position));
  const double tol_p = tolerance::scaled(tolerance::kPosition, pscale);
  const PositionExtrema x = opt.position_extrema();
  return x.max_position - p.current.position <= tol_p && p.current.position - x.min_position <= tol_p;
}

/// A step-2 answer `prof` of duration T below t_min is explained by the end
/// tolerances when the exact duration set of a target within them contains T (up to
/// the 1e-6-relative band of fuzz_step2): of the end state the profile reaches (its
/// own p, v, a; the reference checker holds it to the real target's tolerances), or
/// of the target position moved by (1 - 1e-6)·tol_p either way, tol_p =
/// kPosition·max(1, |p0|, |pf|) as in optimum_within_position_tolerance. Each is the
/// library's step 1 (checked by fuzz_step1) saying that an exact motion of duration
/// T to a target the tolerances accept exists, so the set of the real target, exact
/// by construction, is conservative there, not wrong. t_min is not continuous in the
/// target where the motion has to turn back, and the velocity tolerance can exceed
/// the start velocity. Fuzzing: v0 = v_min = -1254, a0 = a_max = 1187, jerk 9.2e8,
/// D = -662.35 lies about 1e-13 short of where the start stops; its exact optimum,
/// 1.0563489 s, overshoots by 2.6e-5 in velocity and turns back at a_min = -3.5 for
/// 7.4e-6 s, covering 9.5e-14, while a target 1e-12 farther is reached in
/// 1.0563415 s. Step 2 finished 1.0564e-6 s before t_min, 8.5e-11 from D (tol_p =
/// 6.6e-6), beyond the 1e-6 band (1.0563e-6 s) that was argued from the position
/// tolerance over the end velocity; the set for D - tol_p contains it (and not the
/// set of its end state itself: at that kink the 1e-13 rounding of its end position
/// decides). And v0 = 1e-6 at j = 0.0066 with v_max = 1000, so tol_v = 1e-5 above the
/// start velocity: a coast at v0 ends within the tolerances of (D = 1.23e-8, v = 0)
/// from 2.3e-3 to 2.2e-2 s, against the exact t_min = 0.0245 s; step 2 finished at
/// 0.0124 s, and the set of its end state (p = 1.2427e-8, v = 1e-6) begins at
/// 0.01206 s. Called only where the check would otherwise report.
inline bool tolerance_admits_earlier(const AxisProblem& p, const Profile& prof, double T) {
  auto contains = [T](const DurationSet& ds) {
    return ds.contains(T) || distance_to_edge(ds, T) <= 1e-6 * (T > 1 ? T : 1);
  };
  AxisProblem reached = p;
  reached.target = prof.end_state();
  if (validate(reached).ok()) {
    Profile opt;
    DurationSet ds;
    if (solve_min_time(reached, opt, &ds) == Result::Finished && contains(ds)) return true;
  }
  return testing::some_tolerated_target_set(p, contains);
}

/// Within this distance of an edge, contains(T) and step 2 may disagree by rounding
/// (the synchronisation layer treats T within 1e-9 relative of an optimum as it).
inline double edge_band(double T) noexcept { return 1e-9 * (T > 1 ? T : 1); }

}  // namespace softmotion::fuzz
