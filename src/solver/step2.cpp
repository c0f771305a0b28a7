// softmotion — step 2: a valid profile of a given duration (ALGORITHM.md §7,
// docs/math/step2.md).
//
// For a fixed duration T the valid jerk functions form a convex set and the end
// position is linear in the jerk, so the reachable positions are the interval
// [P_min(T), P_max(T)] spanned by the extremal profiles of that duration
// (duration_candidates). The target is reachable at T exactly when it lies in
// that interval. The profile returned is, in order of preference:
//   0. rest-to-rest motions: the closed-form optimum (paper §III-A.2) stretched
//      in time (§III-B.1: jerk, acceleration and velocity all scaled down), for
//      every T from the optimum on;
//   1. otherwise first, without computing any extremal profile, the paper's
//      slowing velocity motion bracketed by the cruise levels v_min and v_max (the
//      common case of a synchronised axis, at a fraction of the cost);
//   2. the extremal profile itself when the target is an end of the interval;
//   3. the slowing velocity motion bracketed by the extremals' cruise levels
//      (slow_cruise.cpp), 7 phases at most;
//   4. the convex blend (1-λ) u_lo + λ u_hi of the two extremal jerk functions,
//      valid by convexity, with λ chosen to reach the target position exactly.
#include <cmath>

#include "prepared.hpp"
#include "rest_to_rest.hpp"
#include "slow_cruise.hpp"

namespace softmotion {

namespace detail {
namespace {

// Exact running sums of phase durations (Knuth's TwoSum): the merged phases of a
// blend are differences of these, so each keeps the relative accuracy of its own
// length. With plain double sums a jerk phase would inherit the rounding of the
// whole elapsed time (1e-13 s at 1e3 s), and that acceleration error, integrated
// over the rest of a long motion, moves the end position by far more than 1e-8.
struct Exact {
  double hi = 0, lo = 0;
};
Exact add(Exact a, double b) noexcept {
  const double s = a.hi + b;
  const double bb = s - a.hi;
  const double err = (a.hi - (s - bb)) + (b - bb);
  const double lo = a.lo + err;
  const double hi = s + lo;
  return Exact{hi, lo - (hi - s)};
}
bool less(const Exact& a, const Exact& b) noexcept { return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo); }
double minus(const Exact& a, const Exact& b) noexcept { return (a.hi - b.hi) + (a.lo - b.lo); }

constexpr double kEpsilon = 2.220446049250313e-16;  // DBL_EPSILON

bool blend(const Prepared& pr, const Candidate& lo, const Candidate& hi, Profile& profile) noexcept {
  const double span = hi.end_p - lo.end_p;
  const double lambda = span > 0 ? (pr.q.D - lo.end_p) / span : 0.5;
  // Breakpoints of both piecewise-constant jerk functions, merged.
  Exact tl[Candidate::kMax + 1], th[Candidate::kMax + 1];
  for (int i = 0; i < lo.n; ++i) tl[i + 1] = add(tl[i], lo.t[i]);
  for (int i = 0; i < hi.n; ++i) th[i + 1] = add(th[i], hi.t[i]);
  // The two durations agree to rounding; the shorter one continues with zero
  // jerk (truncating the longer one instead would change its end acceleration).
  const Exact end = less(tl[lo.n], th[hi.n]) ? th[hi.n] : tl[lo.n];
  profile.reset(pr.start);
  profile.append(pr.brake.t, pr.brake.jerk, pr.brake.n);
  profile.set_brake_phase_count(profile.phase_count());
  int il = 0, ih = 0;
  Exact t;
  while (less(t, end)) {
    while (il < lo.n && !less(t, tl[il + 1])) ++il;
    while (ih < hi.n && !less(t, th[ih + 1])) ++ih;
    const Exact next_l = il < lo.n ? tl[il + 1] : end;
    const Exact next_h = ih < hi.n ? th[ih + 1] : end;
    Exact next = less(next_l, next_h) ? next_l : next_h;
    if (less(end, next)) next = end;
    const double jl = il < lo.n ? lo.jerk[il] : 0.0;
    const double jh = ih < hi.n ? hi.jerk[ih] : 0.0;
    // Opposite jerks blended about half and half cancel to rounding noise (1e-17 of
    // a jerk of 0.05), not to 0. Such a phase leaves an acceleration residue of
    // 1e-16 that no later phase snaps away (core/integrate.hpp snaps relative to
    // the summands), and a long cruise turns it into a drift: fuzzing found a blend
    // ending 3e3 units off its target after a cruise of 1.3e10 s. Noise is zero.
    const double jb = (1 - lambda) * jl + lambda * jh;
    const double jerk = std::fabs(jb) <= 8 * kEpsilon * (std::fabs(jl) + std::fabs(jh)) ? 0.0 : jb;
    if (!profile.append(minus(next, t), jerk)) return false;
    t = next;
  }
  return true;
}

// A target beyond the strict band of the reachable positions at T (strict_position)
// but within the position tolerance of the extremal `c` nearest it. The strict band
// keeps durations shorter than the optimum of a tiny motion out; the duration set
// decides each gap between its breakpoints by the gap's midpoint, and where the
// extremal's distance to the target crosses the band inside a gap the two disagree.
// Fuzzing (fuzz_step2 25b1ffa7): D lies 1.33e-12 short of the critical length (the
// displacement of the pulse to v_f = v_max), within tol.p = 4.5e-5, so the optimum
// of 0.12836921198 s is that pulse; the exact type 2 optimum, a dip of j tau² into
// the lower extremal, takes 1.7e-7 s longer. Just past the pulse the lower extremal
// ends 1.33e-12 beyond D against a band of 1.03e-12, and only from 8e-8 s on within
// it, while the gap's midpoint, 8.5e-8 s on, ends 1.00e-12 beyond: the set took the
// whole gap, step 2 refused its first half. Here the extremal answers T when the set
// contains T. Out of line: only such refusals enumerate the extremals for the set.
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
Result extremal_within_tolerance(const Prepared& pr, double T, const Candidate& c, Profile& profile) noexcept {
  if (!(std::fabs(pr.q.D - c.end_p) <= pr.tol.p) || !duration_set_contains_after_brake(pr, T)) {
    return Result::ErrorDurationInfeasible;
  }
  Profile built;  // (aside: a refusal leaves the caller's profile untouched)
  build_profile(pr, c, built);
  if (!reaches_target(pr, built)) return Result::ErrorDurationInfeasible;
  profile = built;
  return Result::Finished;
}

bool is_rest_to_rest(const Problem1& q) noexcept { return q.v0 == 0 && q.a0 == 0 && q.vf == 0 && q.af == 0; }

// Step 2 by the profile shapes (closed forms, the slowing velocity motion, the blend).
// `cheap_only`: Working instead of computing the extremal profiles when the closed
// forms and the slowing velocity motion within the limits do not fit.
Result shaped_profile_for_duration(const Prepared& pr, double T, Profile& profile, bool cheap_only) noexcept {
  const Problem1& q = pr.q;
  if (T == 0) {
    if (std::fabs(q.D) <= pr.tol.p && std::fabs(q.vf - q.v0) <= pr.tol.v && std::fabs(q.af - q.a0) <= pr.tol.a) {
      build_profile(pr, Candidate{}, profile);
      return Result::Finished;
    }
    return Result::ErrorDurationInfeasible;
  }
  const bool rest_to_rest = is_rest_to_rest(q);
  // A displacement within the position tolerance counts as done for the duration
  // set (every duration from 0 on), so durations shorter than the closed form's
  // go to the general search, which finds the motion already at its target
  // (fuzzing: D = 1e-15 refused at T = 3e-9 s).
  const bool within_tolerance = std::fabs(q.D) <= pr.tol.p;
  if (rest_to_rest) {
    // A rest-to-rest motion takes every duration from its optimum on (it can wait
    // at rest) and no shorter one; the softest profile of duration T is the
    // closed-form optimum stretched in time, x(t) -> x(t k) with k = T_opt / T <= 1:
    // velocity scales by k, acceleration by k², jerk by k³ (paper §III-B.1).
    Candidate c;
    const bool closed_form = rest_to_rest_candidate(q, c) && c.duration > 0;
    if (closed_form && T < c.duration * (1 - 1e-12)) {
      if (!within_tolerance) return Result::ErrorDurationInfeasible;
    } else if (closed_form) {
      const double k = c.duration < T ? c.duration / T : 1.0;
      for (int i = 0; i < c.n; ++i) {
        c.t[i] /= k;
        c.jerk[i] *= k * k * k;
      }
      if (is_valid(c, q, pr.tol)) {
        c.family = Family::Scaled;
        build_profile(pr, c, profile);
        return Result::Finished;
      }
    }
  }
  Candidate slow;
  // Cheap first try (no extremal profiles): the slowing velocity motion bracketed
  // by v_min and v_max. Rest-to-rest motions prefer the time-scaled optimum below.
  // (Cheap only: Newton alone; the bracketed search it falls back to is decided
  // by the duration set just as well.)
  if (!rest_to_rest && slow_cruise_within_limits(q, T, pr.tol, slow, !cheap_only)) {
    ++stats().slow_cruise;
    build_profile(pr, slow, profile);
    return Result::Finished;
  }
  if (cheap_only) return Result::Working;
  Candidate lo, hi;
  if (!reachable_range(pr, T, lo, hi)) return Result::ErrorDurationInfeasible;
  const double strict = strict_position(q, pr.tol, T);
  if (q.D < lo.end_p - strict) return extremal_within_tolerance(pr, T, lo, profile);
  if (q.D > hi.end_p + strict) return extremal_within_tolerance(pr, T, hi, profile);
  if (std::fabs(q.D - lo.end_p) <= pr.tol.p) {
    build_profile(pr, lo, profile);
    return Result::Finished;
  }
  if (std::fabs(q.D - hi.end_p) <= pr.tol.p) {
    build_profile(pr, hi, profile);
    return Result::Finished;
  }
  if (slow_cruise(q, T, lo, hi, pr.tol, slow)) {
    ++stats().slow_cruise;
    build_profile(pr, slow, profile);
    return Result::Finished;
  }
  ++stats().blend;
  // The blend is valid by convexity in exact arithmetic; in floating point it must
  // still be checked. Fuzzing found blends of motions travelling 1e12 (a start at
  // -9.4e5 with accelerations of 0.25) that ended 406 away from their target.
  // (Built aside: a refused blend leaves the caller's profile untouched.)
  Profile blended;
  // (The blend (1-λ) lo + λ hi carries the rounding of both extremals' end positions:
  // at T = 9654 s they lie 5e9 apart around a target at 0, fuzzing.)
  if (!blend(pr, lo, hi, blended) || !reaches_target(pr, blended, std::fabs(lo.end_p) + std::fabs(hi.end_p))) {
    // An extremal beyond the plain position tolerance but within the rounding it
    // carries (is_valid's allowance) is itself the answer: from a0 = a_max = 251 at a
    // jerk of 15849, a hold at a_min = -0.001 for 4037 s ends 1.26e-8 short of D
    // (tol.p = 1e-8), the other extremal lies 9.7e5 beyond it, and the blend of the
    // two, 1.3e-14 of the far one, was refused: step 2 answered error_no_solution
    // 6e-9 s after t_min (fuzzing). Only on this failure path.
    for (const Candidate* c : {&lo, &hi}) {
      build_profile(pr, *c, blended);
      if (reaches_target(pr, blended, 0)) {
        profile = blended;
        return Result::Finished;
      }
    }
    return fallback_failure(pr, T + pr.brake.duration);
  }
  profile = blended;
  return Result::Finished;
}

}  // namespace

Result profile_for_duration(const Prepared& pr, double T, Profile& profile, bool cheap_only) noexcept {
  const Result r = shaped_profile_for_duration(pr, T, profile, cheap_only);
  // None of the shapes, but the start is at its target within the tolerances for
  // the whole of T: hold it (a forward-only axis 1e-12 past its target at rest has
  // no closed form; a start holding a = 5e-5 at its target has no room for pulses
  // in 2e-5 s; fuzzing). feasible_after_brake counts the hold too.
  Candidate hold;
  if (r == Result::ErrorDurationInfeasible && hold_for(pr.q, T, pr.tol, hold)) {
    build_profile(pr, hold, profile);
    return Result::Finished;
  }
  // Nor an end at rest waited at, before or after the optimum (wait_at_rest;
  // counted by feasible_after_brake too).
  if (r == Result::ErrorDurationInfeasible && wait_at_rest(pr, T, profile)) return Result::Finished;
  return r;
}

}  // namespace detail

namespace detail {
namespace {
Result for_duration_prepared(const Prepared& pr, double duration, Profile& profile, bool cheap_only) noexcept {
  double T = duration - pr.brake.duration;
  if (T < 0) {
    if (T < -1e-12 * (duration > 1 ? duration : 1)) return Result::ErrorDurationInfeasible;
    T = 0;
  }
  return detail::check_beyond_range(pr, detail::profile_for_duration(pr, T, profile, cheap_only), profile);
}

Result for_duration(const AxisProblem& problem, double duration, Profile& profile, bool validated) noexcept {
  if (!std::isfinite(duration) || duration < 0) return Result::ErrorInvalidDuration;
  detail::Prepared pr;
  const Result r = detail::prepare(problem, pr, validated);
  if (r != Result::Finished) return r;
  return for_duration_prepared(pr, duration, profile, false);
}

}  // namespace
}  // namespace detail

Result solve_for_duration(const AxisProblem& problem, double duration, Profile& profile) noexcept {
  // A caller may impose at most tolerance::kMaxDuration (a requested 1e300 s is a
  // units mistake, not a motion). The N-axis layer, which may have to stretch an
  // axis to another axis's longer optimum, checks that bound itself.
  if (duration > tolerance::kMaxDuration) return Result::ErrorInvalidDuration;
  return detail::for_duration(problem, duration, profile, false);
}

Result detail::solve_for_duration_prevalidated(const AxisProblem& problem, double duration, Profile& profile) noexcept {
  return detail::for_duration(problem, duration, profile, true);
}

Result detail::solve_for_duration_kept(const PreparedAxis& prepared, double duration, Profile& profile,
                                       bool cheap_only) noexcept {
  if (!std::isfinite(duration) || duration < 0) return Result::ErrorInvalidDuration;
  return detail::for_duration_prepared(kept(prepared), duration, profile, cheap_only);
}

}  // namespace softmotion
