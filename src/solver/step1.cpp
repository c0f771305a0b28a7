// softmotion — step 1: the time-optimal profile and the set of feasible durations
// (ALGORITHM.md §4.2, §6; docs/math/seven_segment.md, docs/math/duration_sets.md).
#include <cmath>
#include <limits>

#include "monotone.hpp"
#include "prepared.hpp"
#include "softmotion/core/tolerance.hpp"
#include "rest_to_rest.hpp"

namespace softmotion {

namespace detail {
namespace {

// Forward-only axes (v_min = 0) cannot reach positions behind the stop-and-go
// motion: brake to rest as fast as possible, then reach the target (v, a).
bool position_reachable(const Prepared& pr) noexcept {
  const Problem1& q = pr.q;
  if (q.v_min < 0) return true;
  Pulse p1, p2;
  velocity_pulse(q.a0, q.v0, 0, 0, q.a_max, q.a_min, q.j, p1);
  velocity_pulse(0, 0, q.af, q.vf, q.a_max, q.a_min, q.j, p2);
  return q.D >= p1.displacement + p2.displacement - pr.tol.p;
}

// Safety net (ALGORITHM.md §4.2): the smallest feasible duration by scanning and
// bisecting on the exact fixed-duration feasibility test. Never expected to run;
// the tests count its firings through stats().
bool safety_net_duration(const Prepared& pr, double& T_out) noexcept {
  const Problem1& q = pr.q;
  const double scale = q.a_max / q.j + std::fmax(q.v_max, -q.v_min) / q.a_max +
                       std::fabs(q.D) / std::fmax(q.v_max, -q.v_min) + 1e-9;
  double prev = 0;
  if (feasible_after_brake(pr, 0)) {
    T_out = 0;
    return true;
  }
  for (int k = -40; k <= 40; ++k) {
    const double T = scale * std::ldexp(1.0, k);
    // Between prev and T, probe a few intermediate points too: feasible windows can be narrow.
    for (int s = 1; s <= 8; ++s) {
      const double t = prev + (T - prev) * s / 8.0;
      if (feasible_after_brake(pr, t)) {
        double lo = prev + (T - prev) * (s - 1) / 8.0, hi = t;
        for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
          const double mid = 0.5 * (lo + hi);
          if (feasible_after_brake(pr, mid)) hi = mid; else lo = mid;
        }
        T_out = hi;
        return true;
      }
    }
    prev = T;
  }
  return false;
}

// The longest duration for which holding the start state (hold_for) stays within
// the end tolerances, for a start already at its target within them (the zero
// candidate of sorted_candidates); 0 when it cannot be held at all.
double hold_end(const Prepared& pr, double limit) noexcept {
  Candidate c;
  if (hold_for(pr.q, limit, pr.tol, c)) return limit;
  double lo = 0, hi = limit;  // the drift grows with the duration: one crossing
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (hold_for(pr.q, mid, pr.tol, c) ? lo : hi) = mid;
  }
  return lo;
}

// For a held start: the first duration after `from` (infeasible, or the hold's
// end) from which a motion reaches the target, or 0 when none does by `upper`.
// Such a start lies on the border of the admissible set within rounding
// (v0 - a0²/(2j) = v_min), and so may its target, the same state: every motion
// from it must first run into v_min, cruise, climb to v_max and drop back, and the
// positions reachable at the first duration that allows it, T_o, are the target's
// within rounding. No closed form solving for D exactly need have a root there
// (fuzzing: a = -0.0143 at v = -1e-15 against v_max = 1.02e-3 and a jerk of 0.1,
// D = -1e-12: the hold ends after 7e-7 s, T_o = 0.571 s, and the set said every
// duration was feasible), and where one has, the extremals of step 2, which reach
// the limits exactly, open a sliver later: the rounding δv of the border costs
// pulses of sqrt(δv/j) (fuzzing: 2e-14 at a jerk of 0.45, T_o 1.4e-7 s after the
// root at 23.85 s). Bisection on the feasibility test itself, so the set's edge is
// step 2's; out of line, since only such starts get here.
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
double opening_after(const Prepared& pr, double from, double upper) noexcept {
  double lo = from, hi = upper;
  if (!(hi > lo) || !feasible_after_brake(pr, hi)) return 0;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (feasible_after_brake(pr, mid) ? hi : lo) = mid;
  }
  return hi;
}

// For a held start with no other extremal (the zero candidate alone), the first
// duration after the hold's end `h` from which a motion comes back to the target,
// or 0 when none does by kMaxDuration. The first probe is tail_blocked's (2h + 1);
// when it is infeasible the probes grow fourfold, since the motion away and back
// has no fixed scale (fuzzing: a = -0.766 held at p = 1e4 against a jerk of 1.48,
// a_min = -1.32: nothing fits by 1.0 s, step 2 opens at 2.068 s, and the set said every
// duration after the 1.3e-8-s hold was blocked). Out of line: only such starts
// get here, and only an infeasible first probe costs more than before.
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
double held_opening(const Prepared& pr, double h) noexcept {
  for (double upper = 2 * h + 1; upper <= tolerance::kMaxDuration; upper *= 4) {
    if (feasible_after_brake(pr, upper)) return opening_after(pr, h, upper);
  }
  return 0;
}

// The durations at which the feasibility of a problem can change: its extremal
// durations (the sorted candidates), and, for a start already at its target
// within the tolerances (the zero candidate, duration 0) that moves, the end of
// the hold of its state: it can hold only while its drift stays within them
// (fuzzing: v = v_max = 1e-3 at p = 1e4, where the position tolerance is 1e-4,
// holds for 0.097 s, and the first exact motion takes 0.147 s).
int duration_breakpoints(const Prepared& pr, const CandidateList& list, double* at) noexcept {
  int n = 0;
  double first_exact = 0, hold_past = 0;
  for (int i = 0; i < list.n; ++i) {
    at[n++] = list.c[i].duration;
    if (i == 0 && list.c[0].duration == 0 && (pr.q.v0 != 0 || pr.q.a0 != 0)) {
      const double next = list.n > 1 ? list.c[1].duration : 1.0;
      const double after_next = list.n > 2 ? list.c[2].duration : 2 * next + 1;  // the gap's other end
      const double h = hold_end(pr, next);
      if (h == next && list.n > 1) {
        // The hold outlasts the next extremal (the exact drift onto the target,
        // D / v0), and its end inside the following gap is a breakpoint too
        // (fuzzing: v0 = v_min = -1.27e-3 at p = 9813, D = -7.3e-12: the exact drift
        // takes 5.7e-9 s, the hold lasts 0.077 s within the position tolerance 9.8e-5,
        // and the set blocked everything from 5.7e-9 s to the next extremal, 6.75 s).
        const double e = hold_end(pr, after_next);
        if (e > next && e < after_next) {
          hold_past = e;
        } else if (e == after_next) {
          // It outlasts that gap too, and ends further on (fuzz_step2 300b0493: v0 = v_max
          // = 0.1135 at p = -4.5e5, D = 1.29e-3 against tol_p = 4.5e-3 on a forward-only
          // axis: the extremals end at 0.011410 and 0.011440 s, the hold at 0.0514 s, and
          // the set blocked everything after 0.011440 s that step 2 held through). Rare:
          // a held start whose hold outlasts two extremals.
          const double far = hold_end(pr, tolerance::kMaxDuration);
          if (far > after_next && far < tolerance::kMaxDuration) hold_past = far;
        }
      }
      if (h > 0 && h < next) {
        at[n++] = h;
        if (list.n == 1) {
          const double open = held_opening(pr, h);
          if (open > h) at[n++] = open;
        } else {
          // The first exact motion, within rounding of the border too: step 2 may
          // open a sliver later (below), beyond the rounding band of an edge (1e-9
          // relative, fuzz_step2.cpp), and may take the exact duration itself as an
          // isolated point (dropped, as fill_duration_set drops such points).
          const double past = next + 2e-9 * (next > 1 ? next : 1);
          if (!feasible_after_brake(pr, past)) {
            const double open = opening_after(pr, past, after_next);
            if (open > past) first_exact = open;
          }
        }
      }
    }
    if (i == 1 && first_exact > at[n - 1]) at[n - 1] = first_exact;
  }
  if (hold_past > 0) {  // in order among the extremals' durations (a duplicate is harmless)
    int k = n++;
    for (; k > 0 && at[k - 1] > hold_past; --k) at[k] = at[k - 1];
    at[k] = hold_past;
  }
  return n;
}

// Beyond the last breakpoint the status no longer changes. It is feasible, except
// on a forward-only axis whose target lies nearer than the stop-and-go motion
// (that axis cannot wait, so its feasible set is bounded), for a target arrived at
// only by a motion that keeps the sign of its acceleration (its durations are
// bounded, docs/math/reachability.md §4), or for a moving start held within the
// tolerances without any exact motion (after the hold nothing is feasible either).
bool tail_blocked(const Prepared& pr, const CandidateList& list, const double* at, int n) noexcept {
  // (And a motion that must keep the sign of its acceleration,
  // forced_acceleration_sign: it has a longest duration, an extremal's.)
  if (!(pr.q.v_min == 0 || (n == 2 && list.n == 1) || forced_acceleration_sign(pr.q, pr.tol.v_limit) != 0)) {
    return false;
  }
  return !feasible_after_brake(pr, 2 * at[n - 1] + 1);
}

// Whether the motion reaches the target at T within half the position tolerance:
// feasible_after_brake, or the extremals of duration T end that close to it. The
// duration sets of the motions that must keep the sign of their acceleration are
// decided by it, and step 2 answers what they contain (extremal_within_tolerance).
bool reaches_within_tolerance(const Prepared& pr, double T) noexcept {
  if (feasible_after_brake(pr, T)) return true;
  Candidate lo, hi;
  const double margin = 0.5 * pr.tol.p;
  return reachable_range(pr, T, lo, hi) && pr.q.D >= lo.end_p - margin && pr.q.D <= hi.end_p + margin;
}

// The set of a motion that must keep the sign of its acceleration
// (forced_acceleration_sign): its durations lie in the range of the velocity motion
// between the same states (monotone_duration_range), and where its windows are
// narrow (a target within rounding of a jerk ramp of the start) the position
// equations may miss an extremal, whose duration would be an edge of the set. The
// breakpoints are therefore the candidates' durations and 32 equal steps of that
// range; each gap is decided by its midpoint (reaches_within_tolerance), every change
// of status between neighbouring midpoints (or the optimum and the first one) is
// bisected to its edge, and everything past the range is blocked
// (docs/math/reachability.md §4). False when not such a motion.
bool bounded_duration_set(const Prepared& pr, const CandidateList& list, DurationSet& ds) noexcept {
  const int sign = forced_acceleration_sign(pr.q, pr.tol.v_limit);
  double shortest = 0, longest = 0;
  if (!(sign == -1 || sign == 1) || !monotone_duration_range(pr.q, sign, shortest, longest)) return false;
  constexpr int kSteps = 32;
  double at[CandidateList::kMax + kSteps + 2];
  int n = 0;
  const double t0 = list.c[0].duration;
  for (int i = 0; i < list.n; ++i) at[n++] = list.c[i].duration;
  for (int k = 0; k <= kSteps; ++k) {
    const double t = shortest + (longest - shortest) * k / kSteps;
    if (t > t0) at[n++] = t;  // (nothing before the optimum is feasible)
  }
  for (int i = 1; i < n; ++i) {  // insertion sort (a few dozen entries)
    const double x = at[i];
    int k = i - 1;
    for (; k >= 0 && at[k] > x; --k) at[k + 1] = at[k];
    at[k + 1] = x;
  }
  ds = DurationSet{};
  ds.t_min = t0;
  const double inf = std::numeric_limits<double>::infinity();
  Interval blocked[CandidateList::kMax + kSteps + 2];
  int nb = 0;
  double prev_mid = t0;       // the last point whose status is known ...
  bool prev_feasible = true;  // ... and that status (t_min itself is feasible)
  double open = t0;           // where the current feasible stretch or blocked interval began
  for (int i = 0; i + 1 < n; ++i) {
    const double lo = at[i], hi = at[i + 1];
    if (!(hi > lo)) continue;
    const double mid = 0.5 * (lo + hi);
    const bool feasible = reaches_within_tolerance(pr, mid);
    if (feasible != prev_feasible) {
      double a = prev_mid, b = mid;  // a has prev_feasible, b has feasible
      for (int it = 0; it < 100 && b - a > 1e-15 * b; ++it) {
        const double m = 0.5 * (a + b);
        (reaches_within_tolerance(pr, m) == prev_feasible ? a : b) = m;
      }
      const double edge = feasible ? b : a;
      if (!feasible) {
        open = edge;
      } else if (edge > open) {
        blocked[nb++] = Interval{open, edge};
      }
    }
    prev_mid = mid;
    prev_feasible = feasible;
  }
  // Past the range nothing is feasible: the last blocked interval runs to infinity.
  if (prev_feasible) {
    double a = prev_mid, b = longest * (1 + 1e-9) + 1e-15;
    if (!reaches_within_tolerance(pr, b)) {
      for (int it = 0; it < 100 && b - a > 1e-15 * b; ++it) {
        const double m = 0.5 * (a + b);
        (reaches_within_tolerance(pr, m) ? a : b) = m;
      }
    }
    open = a;
  }
  blocked[nb++] = Interval{open, inf};
  store_blocked(ds, blocked, nb);
  return true;
}

void fill_duration_set(const Prepared& pr, const CandidateList& list, DurationSet& ds) noexcept {
  if (bounded_duration_set(pr, list, ds)) return;
  ds = DurationSet{};
  ds.t_min = list.c[0].duration;
  // Each gap between consecutive breakpoints is either wholly feasible or wholly
  // blocked (docs/math/duration_sets.md); its midpoint decides which.
  double at[CandidateList::kMax + 1];
  const int n = duration_breakpoints(pr, list, at);
  Interval blocked[CandidateList::kMax + 1];
  int nb = 0;
  for (int i = 0; i + 1 < n; ++i) {
    const double lo = at[i], hi = at[i + 1];
    if (feasible_after_brake(pr, 0.5 * (lo + hi))) continue;
    if (nb > 0 && blocked[nb - 1].hi == lo) {
      // Two blocked gaps around one extremal duration: an isolated feasible
      // point. Dropping it keeps contains() conservative.
      blocked[nb - 1].hi = hi;
      ++stats().isolated_points;
    } else {
      blocked[nb++] = Interval{lo, hi};
    }
  }
  if (tail_blocked(pr, list, at, n)) {
    const double last = at[n - 1];
    const double inf = std::numeric_limits<double>::infinity();
    if (nb > 0 && blocked[nb - 1].hi == last) {
      blocked[nb - 1].hi = inf;
      ++stats().isolated_points;
    } else {
      blocked[nb++] = Interval{last, inf};
    }
  }
  store_blocked(ds, blocked, nb);
}

// The blocked stretch of the duration set that contains T (after the brake), with
// the feasibility tests of the gaps from T's on only, as fill_duration_set would
// find it: 1 with the stretch (its upper end exact, its lower end that of T's gap),
// 0 when T is feasible (a breakpoint itself, or in a feasible gap), -1 when T lies
// before the first breakpoint.
int blocked_stretch(const Prepared& pr, const CandidateList& list, double T, Interval& out) noexcept {
  if (DurationSet set; bounded_duration_set(pr, list, set)) {
    if (T < set.t_min) return -1;
    for (int b = 0; b < set.n_blocked; ++b) {
      if (T > set.blocked[b].lo && T < set.blocked[b].hi) {
        out = set.blocked[b];
        return 1;
      }
    }
    return 0;
  }
  double at[CandidateList::kMax + 1];
  const int n = duration_breakpoints(pr, list, at);
  if (T < at[0]) return -1;
  const double inf = std::numeric_limits<double>::infinity();
  if (T > at[n - 1]) {
    if (!tail_blocked(pr, list, at, n)) return 0;
    out = Interval{at[n - 1], inf};
    return 1;
  }
  int k = 0;
  while (k + 1 < n && !(T < at[k + 1])) ++k;
  if (T == at[k] || k + 1 == n) return 0;
  if (feasible_after_brake(pr, 0.5 * (at[k] + at[k + 1]))) return 0;
  out = Interval{at[k], at[k + 1]};
  int j = k + 1;
  while (j + 1 < n && !feasible_after_brake(pr, 0.5 * (at[j] + at[j + 1]))) out.hi = at[++j];
  if (j + 1 == n && tail_blocked(pr, list, at, n)) out.hi = inf;
  return 1;
}

}  // namespace

bool duration_set_contains_after_brake(const Prepared& pr, double T) noexcept {
  CandidateList list;
  if (sorted_candidates(pr, list, Types::Both, false) == 0) return false;
  Interval stretch;
  return blocked_stretch(pr, list, T, stretch) == 0;
}

}  // namespace detail

namespace detail {
namespace {
// Step 1 found no profile. The problem's values may all lie in the supported
// range while its motion does not: a start far outside the limits with a_min =
// -1e-3 must travel for more than 1e4 s before it can turn (fuzzing). Whether a
// motion within 1e4 s exists is decided by step 2 at 1e4, 5e3, ..., 10 s (a
// feasible set is [t_min, inf) minus at most two blocked intervals, so one of
// these hits it when t_min is well below 1e4): none means ErrorOutOfRange.
Result step1_failure(const Prepared& pr, double duration) noexcept {
  const Result r = fallback_failure(pr, duration);
  if (r != Result::ErrorNoSolution) return r;
  Profile scratch;
  for (double T = 1e4; T >= 10; T *= 0.5) {
    if (profile_for_duration(pr, T, scratch) == Result::Finished) return Result::ErrorNoSolution;
  }
  return Result::ErrorOutOfRange;
}

// A motion that must keep the sign of its acceleration (forced_acceleration_sign)
// whose target no closed form reached: its durations lie in the range of the
// velocity motion between the same states (monotone_duration_range), and where
// that range is narrow (a target on, or within rounding of, a jerk ramp of the
// start) the position equations may have no root that rounding keeps, while the
// extremals of a fixed duration are still there. The first duration of the range
// at which they reach the target within half the position tolerance, by a scan
// and a bisection; its profile by step 2, or the nearer extremal itself when the
// target lies just outside the reachable positions. ErrorTargetUnreachable when no
// duration reaches it (docs/math/reachability.md §4). The duration set is that
// duration alone (conservative: the set's blocked interval starts there).
Result bounded_min_time(const detail::Prepared& pr, int sign, Profile& profile, DurationSet* durations) noexcept {
  double shortest = 0, longest = 0;
  if (!detail::monotone_duration_range(pr.q, sign, shortest, longest)) return Result::ErrorTargetUnreachable;
  const double margin = 0.5 * pr.tol.p;
  detail::Candidate lo, hi;
  auto reaches = [&](double T) {
    return detail::reachable_range(pr, T, lo, hi) && pr.q.D >= lo.end_p - margin && pr.q.D <= hi.end_p + margin;
  };
  constexpr int kSamples = 64;
  double T = -1, prev = shortest;
  for (int k = 0; k <= kSamples && T < 0; ++k) {
    const double t = shortest + (longest - shortest) * k / kSamples;
    if (!reaches(t)) {
      prev = t;
      continue;
    }
    double a = prev, b = t;
    for (int it = 0; it < 100 && k > 0 && b - a > 1e-15 * b; ++it) {
      const double mid = 0.5 * (a + b);
      (reaches(mid) ? b : a) = mid;
    }
    T = b;
  }
  if (T < 0 || !reaches(T)) return Result::ErrorTargetUnreachable;
  ++detail::stats().safety_net;  // a miss of the closed forms, as the general safety net counts it
  Profile found;  // (aside: a failure leaves the caller's profile untouched)
  if (detail::profile_for_duration(pr, T, found) != Result::Finished) {
    detail::build_profile(pr, pr.q.D < lo.end_p ? lo : hi, found);
    if (!detail::reaches_target(pr, found)) return Result::ErrorTargetUnreachable;
  }
  profile = found;
  if (durations) {
    *durations = DurationSet{};
    durations->t_min = profile.duration();
    durations->n_blocked = 1;
    durations->blocked[0] = Interval{profile.duration(), std::numeric_limits<double>::infinity()};
  }
  return Result::Finished;
}

}  // namespace

Result min_time_prepared(const detail::Prepared& pr, Profile& profile, DurationSet* durations) noexcept {
  const detail::Problem1& q = pr.q;
  // (Not for a displacement within the position tolerance: the enumeration returns
  // the empty profile there, already at the target; fuzzing found this path giving
  // 6e-4 s for D = -1e-9 where the duration-set path gives 0.)
  if (!durations && pr.brake.n == 0 && q.v0 == 0 && q.a0 == 0 && q.vf == 0 && q.af == 0 &&
      std::fabs(q.D) > pr.tol.p) {
    // Rest to rest: the paper's closed form (§III-A.2), no enumeration. With a
    // duration set requested the general enumeration runs instead, which the
    // tests compare against this closed form.
    detail::Candidate c;
    if (!detail::rest_to_rest_candidate(q, c)) return Result::ErrorPositionUnreachable;
    detail::build_profile(pr, c, profile);
    return Result::Finished;
  }
  detail::CandidateList list;
  // The duration set needs every extremal; the optimum alone only the selected type.
  if (durations) {
    detail::sorted_candidates(pr, list, detail::Types::Both, false);
  } else {
    detail::optimum_candidates(pr, list);
  }
  if (list.n == 0) {
    // A target within the position tolerance of where the velocity change alone
    // ends: at positions of 1e12 that tolerance is 1e4, and the closed forms, which
    // solve for the exact displacement, find nothing (fuzzing: a forward-only axis
    // asked to end 3 ulps behind its start while accelerating to v_max). The
    // velocity pulse is then a valid, time-optimal answer.
    detail::Pulse pulse;
    detail::velocity_pulse(q.a0, q.v0, q.af, q.vf, q.a_max, q.a_min, q.j, pulse);
    detail::Candidate c;
    c.n = 0;
    c.family = detail::Family::Velocity;
    for (int i = 0; i < 3; ++i) c.push(pulse.t[i], pulse.jerk[i]);
    if (detail::is_valid(c, q, pr.tol)) {
      detail::build_profile(pr, c, profile);
      if (durations) {
        // The pulse is the only extremal; whether longer durations are feasible
        // (a forward-only axis that cannot wait: fuzzing) is decided as for any set.
        detail::CandidateList single;
        single.n = 0;
        single.add(c);
        detail::fill_duration_set(pr, single, *durations);
        *durations = durations->shifted(pr.brake.duration);
        durations->t_min = profile.duration();
        detail::settle_duration_set(*durations);
      }
      return Result::Finished;
    }
    if (const int sign = detail::forced_acceleration_sign(q, pr.tol.v_limit); sign == -1 || sign == 1) {
      return detail::bounded_min_time(pr, sign, profile, durations);
    }
    if (!detail::position_reachable(pr)) return Result::ErrorPositionUnreachable;
    ++detail::stats().safety_net;
    double T;
    if (!detail::safety_net_duration(pr, T)) return detail::step1_failure(pr, 0.0);
    Profile found;  // (aside: a failure leaves the caller's profile untouched)
    const Result r2 = detail::profile_for_duration(pr, T, found);
    // (ErrorOutOfRange passes through: the blend could not be computed accurately.)
    if (r2 != Result::Finished) return r2 == Result::ErrorOutOfRange ? r2 : detail::step1_failure(pr, T);
    profile = found;
    if (durations) {
      *durations = DurationSet{};
      durations->t_min = profile.duration();
    }
    return Result::Finished;
  }
  detail::build_profile(pr, list.c[0], profile);
  if (durations) {
    detail::fill_duration_set(pr, list, *durations);
    *durations = durations->shifted(pr.brake.duration);
    // The sum of the phases may differ from brake + extremal duration by an ulp;
    // callers compare T against t_min, so it must be the returned profile's duration.
    durations->t_min = profile.duration();
    // That can move t_min an ulp past a blocked interval starting at the optimum;
    // keep the invariant t_min <= blocked[0].lo (fuzzing).
    detail::settle_duration_set(*durations);
  }
  return Result::Finished;
}

namespace {
Result min_time(const AxisProblem& problem, Profile& profile, DurationSet* durations, bool validated,
                PreparedAxis* keep = nullptr) noexcept {
  if (!validated) {
    const Validation v = validate(problem);
    if (!v.ok()) return v.code;
  }
  if (keep) keep->ready = false;
  Result lane = Result::Finished;
  if (!durations && rest_to_rest_lane(problem, profile, lane)) return lane;
  detail::Prepared local;
  detail::Prepared& pr = keep ? *::new (static_cast<void*>(keep->bytes)) detail::Prepared : local;
  const Result r = detail::prepare(problem, pr, true);
  if (r != Result::Finished) return r;
  if (keep) keep->ready = true;
  return detail::check_beyond_range(pr, min_time_prepared(pr, profile, durations), profile);
}

}  // namespace
}  // namespace detail

Result solve_min_time(const AxisProblem& problem, Profile& profile, DurationSet* durations) noexcept {
  return detail::min_time(problem, profile, durations, false);
}

Result detail::solve_min_time_prevalidated(const AxisProblem& problem, Profile& profile,
                                           DurationSet* durations) noexcept {
  return detail::min_time(problem, profile, durations, true);
}

Result detail::solve_min_time_keep(const AxisProblem& problem, Profile& profile, DurationSet* durations,
                                   PreparedAxis& keep) noexcept {
  return detail::min_time(problem, profile, durations, true, &keep);
}

int detail::blocked_stretch_kept(const PreparedAxis& prepared, double duration, Interval& stretch) noexcept {
  const Prepared& pr = kept(prepared);
  CandidateList list;
  if (sorted_candidates(pr, list, Types::Both, false) == 0) return -1;
  const int r = blocked_stretch(pr, list, duration - pr.brake.duration, stretch);
  if (r == 1) {
    stretch.lo += pr.brake.duration;
    stretch.hi += pr.brake.duration;
    // The shift by the brake rounds: T - b, tested after the brake, can lie an ulp
    // inside a stretch whose end, shifted back, is T itself. The caller then moved T
    // to that end, was told again that T is blocked, and never moved it (the long
    // sweep: a 7-axis calculation answered ErrorNoSolution at T = 16.2166 s, the end
    // of one axis's stretch, where step 2 succeeds). Only a T strictly inside the
    // shifted stretch is blocked.
    if (!(duration > stretch.lo && duration < stretch.hi)) return 0;
  }
  return r;
}

Result detail::solve_min_time_kept(const PreparedAxis& prepared, Profile& profile, DurationSet* durations) noexcept {
  const Prepared& pr = kept(prepared);
  return detail::check_beyond_range(pr, detail::min_time_prepared(pr, profile, durations), profile);
}

}  // namespace softmotion
