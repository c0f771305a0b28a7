// softmotion — problem set-up shared by the solver entry points.
#include "prepared.hpp"
#include "slow_cruise.hpp"
#include "validate_internal.hpp"

#include <cmath>
#include <limits>

namespace softmotion::detail {

SolverStats& stats() noexcept {
  thread_local SolverStats s;
  return s;
}

Result prepare(const AxisProblem& problem, Prepared& out, bool validated) noexcept {
  if (!validated) {
    const Validation v = validate(problem);
    if (!v.ok()) return v.code;
  }
  const AxisLimits& L = problem.limits;
  out.start = problem.current;
  out.lim = lim_of(L);
  Problem1 q = with_limits(L);
  // (Not std::fmax, a library call: the positions are validated finite.)
  const double ps0 = std::fabs(problem.current.position), ps1 = std::fabs(problem.target.position);
  const double pscale = ps0 > ps1 ? ps0 : ps1;
  out.tol = make_tolerances(q, pscale);
  widen_for_start(out.tol, problem.current.velocity, problem.current.acceleration, q.j);
  if (!compute_brake(problem.current.velocity, problem.current.acceleration, out.lim, out.tol, out.brake)) {
    return brake_failure(q, problem.current, problem.target.position, problem.target.velocity, out.brake);
  }
  q.vf = problem.target.velocity;
  q.af = problem.target.acceleration;
  widen_for_target(out.tol, q.vf, q.af, q.j);  // (after the brake, which concerns the start alone)
  const double tol_p = out.tol.p;
  auto after_brake = [&](Prepared& p) {
    p.q = q;
    p.q.v0 = p.brake.v;
    p.q.a0 = p.brake.a;
    // Relative position from the post-brake state: D = pf - (p0 + brake displacement).
    p.q.D = (problem.target.position - problem.current.position) - p.brake.p;
    // A brake that overshoots far (a start acceleration far above the limit with a
    // small jerk) leaves a displacement D much longer than |p0| and |pf|; rounding
    // then grows with D (tolerance::kTravelRelative), and a tolerance scaled by the
    // end points alone (1e-8 for a D of 8e10, fuzzing) admits no closed form at all.
    p.tol.p = tol_p + tolerance::kTravelRelative * std::fabs(p.brake.p);
  };
  after_brake(out);
  // Every successful return records whether the problem itself is in range.
  auto prepared = [&out] {
    out.inside_range = !beyond_supported_range(out, 0);
    return Result::Finished;
  };
  if (out.brake.n == 0) return prepared();
  // A start inside the limits but doomed to leave them, whose target a motion that
  // keeps the sign of its acceleration reaches first: planned without the brake when
  // that motion also reaches the target position (docs/math/reachability.md §3), so
  // that it never leaves the limits.
  if (doomed_start_arrives(problem.current, q.vf, q.af, L)) {
    Prepared direct = out;
    direct.brake = Brake{};
    direct.brake.v0 = direct.brake.v = problem.current.velocity;
    direct.brake.a0 = direct.brake.a = problem.current.acceleration;
    after_brake(direct);
    Profile scratch;
    if (min_time_prepared(direct, scratch, nullptr) == Result::Finished) {
      out = direct;
      return prepared();
    }
  }
  // Outside the limits: also try the brake that ends at the corner (the limit with
  // zero acceleration) and keep whichever gives the shorter whole motion.
  Prepared corner = out;
  // (Only within the supported range: validate() checked the fastest-entry brake.)
  if (!compute_brake(problem.current.velocity, problem.current.acceleration, out.lim, out.tol, corner.brake,
                     BrakeKind::Corner) ||
      corner.brake.duration == out.brake.duration || std::fabs(corner.brake.p) > tolerance::kMaxMagnitude) {
    return prepared();
  }
  after_brake(corner);
  CandidateList a, b;
  const int na = sorted_candidates(out, a, optimal_type(out.q, out.tol), true);
  const int nb = sorted_candidates(corner, b, optimal_type(corner.q, corner.tol), true);
  const double inf = std::numeric_limits<double>::infinity();
  const double ta = na > 0 ? out.brake.duration + a.c[0].duration : inf;
  const double tb = nb > 0 ? corner.brake.duration + b.c[0].duration : inf;
  if (tb < ta) out = corner;
  return prepared();
}

bool reaches_target(const Prepared& pr, const Profile& profile, double extra_travel, bool check_position) noexcept {
  // The rounding the stored states may carry, as is_valid allows a candidate's
  // (candidate.cpp, carried_rounding) and the tests' checker a profile's: a part
  // of the distance and of the velocity change travelled, and of each phase's
  // acceleration change for the time left after it (PersistingAccelerationChanges). A
  // blend of 1770 s whose first ramps cross a = 80 and then hold a_min = -0.0083
  // for 1768 s carries 1e-14 of 80 for that hold, 1.3e-6 in the position; checked
  // against the distance alone it was refused and step 2 answered error_no_solution
  // for durations the set contains (fuzzing).
  double path = extra_travel, velocity_change = 0, drift = 0;
  PersistingAccelerationChanges changes;
  for (int k = 0; k < profile.phase_count(); ++k) {
    const State& s = profile.phase_start_state(k);
    const State& e = profile.phase_start_state(k + 1);
    const double d = profile.phase(k).duration;
    path += std::fmax(std::fabs(e.position - s.position), 0.5 * (std::fabs(s.velocity) + std::fabs(e.velocity)) * d);
    drift += velocity_change * d;
    velocity_change += std::fabs(e.velocity - s.velocity);
    changes.add(profile.phase(k).jerk, d, profile.phase_start_time(k + 1));
  }
  const double T = profile.duration();
  const double carried_v = changes.on_velocity(T);
  const double carried_p = drift + changes.on_position(T);
  const State& e = profile.end_state();
  const double pf = pr.start.position + pr.brake.p + pr.q.D;
  return (!check_position ||
          std::fabs(e.position - pf) <= pr.tol.p + tolerance::kTravelRelative * (path + carried_p)) &&
         std::fabs(e.velocity - pr.q.vf) <= pr.tol.v + tolerance::kTravelRelative * (velocity_change + carried_v) &&
         std::fabs(e.acceleration - pr.q.af) <= pr.tol.a;
}

bool beyond_supported_range(const Problem1& q, const State& start, double target_position, double brake_p,
                            double brake_duration, double duration) noexcept {
  // ALGORITHM.md §8 and docs/reliability.md "The supported range": limits in
  // [1e-3, 1e6] (jerk up to 1e9), positions up to 1e6, displacements, the brake's
  // travel and the braking distances of the start and target velocities up to 1e4,
  // durations up to 1e4 s, and a start outside the limits by at most three times
  // the larger limit's magnitude (the sweeps' brake_start family lies inside).
  const double vs = q.v_max > -q.v_min ? q.v_max : -q.v_min;
  const double as = q.a_max > -q.a_min ? q.a_max : -q.a_min;
  const double travel = braking_travel(start.velocity, q.vf, q.a_max, q.a_min);
  // (Every caller's limits are validated: finite and of the right signs.)
  return duration > 1e4 || travel > 1e4 || std::fabs(q.D + brake_p) > 1e4 || std::fabs(brake_p) > 1e4 ||
         !limits_in_supported_range(q) || std::fabs(start.position) > 1e6 || std::fabs(target_position) > 1e6 ||
         start.velocity > q.v_max + 3 * vs || start.velocity < q.v_min - 3 * vs ||
         start.acceleration > q.a_max + 3 * as || start.acceleration < q.a_min - 3 * as || brake_duration > 1e4;
}

bool beyond_supported_range_for_position(const Problem1& q, const State& start, double target_position,
                                         double brake_p, double brake_duration, double duration) noexcept {
  // A position target also asks the start to turn, and to stop from the velocity
  // it heads for, within 1e4 (start_travels_beyond). The velocity interface's
  // answers are judged on their velocity, which that travel does not disturb.
  return beyond_supported_range(q, start, target_position, brake_p, brake_duration, duration) ||
         start_travels_beyond(start.velocity, start.acceleration, q.j, q.a_max, q.a_min, 1e4);
}

bool start_travels_beyond(double v, double a, double j, double a_max, double a_min, double limit) noexcept {
  // The start's own momentum, along the velocity it heads for once its
  // acceleration is gone, c = v + a|a|/(2j) (signs flipped when c < 0):
  //  * with the jerk at its limit against it and no acceleration limit at all,
  //    v(t) = v + a t - j t²/2 turns at t = (a + sqrt(a² + 2 j v)) / j, after
  //    covering v t + a t²/2 - j t³/6 (a start at a = 1.16e6 against a jerk of 2e6
  //    covers 2.5e5, even with a_min = -1e6: fuzzing);
  //  * and it passes through c, from which stopping at the acceleration limit takes
  //    c²/(2 A) (from rest at a = -5.2e4 against a jerk of 1.4e6, c = -1000, and an
  //    a_max of 1.08 takes 4.6e5: fuzzing).
  // Both written with j·t and 2j·c, without a division. (Bounds, not answers:
  // where c is about 0 rounding may pick either heading, and both cover nothing.)
  const double twice_jc = 2 * j * v + a * std::fabs(a);
  const double heading = twice_jc < 0 ? -1.0 : 1.0;
  v *= heading;
  a *= heading;
  const double stop_accel = twice_jc < 0 ? a_max : -a_min;
  const double r = a * a + 2 * j * v;
  const double jt = a + std::sqrt(r > 0 ? r : 0.0);
  const double turning_j2 = jt * (v * j + jt * (0.5 * a - jt * (1.0 / 6)));  // j² times the distance
  return turning_j2 > limit * j * j || twice_jc * twice_jc > 8 * limit * stop_accel * j * j;
}

bool beyond_supported_range(const Prepared& pr, double duration) noexcept {
  if (pr.inside_range) return duration > 1e4;  // the only term that depends on the duration
  return beyond_supported_range_for_position(pr.q, pr.start, pr.start.position + pr.brake.p + pr.q.D, pr.brake.p,
                                             pr.brake.duration, duration);
}

bool beyond_supported_range(const AxisProblem& p, double duration) noexcept {
  Problem1 q = with_limits(p.limits);
  q.vf = p.target.velocity;
  q.af = p.target.acceleration;
  q.D = p.target.position - p.current.position;
  return beyond_supported_range_for_position(q, p.current, p.target.position, 0, 0, duration);
}

Result brake_failure(const Problem1& q, const State& start, double target_position, double target_velocity,
                     const Brake& b) noexcept {
  // compute_brake could not bring the start into the admissible set within the
  // tolerances. Beyond the supported range that is double precision's limit (a
  // start whose acceleration, against a small jerk limit, carries it 1e9 past its
  // velocity limit before it can turn: fuzzing), not a bug.
  Problem1 r = q;
  r.D = target_position - start.position - b.p;
  r.vf = target_velocity;
  return beyond_supported_range_for_position(r, start, target_position, b.p, b.duration, b.duration)
             ? Result::ErrorOutOfRange
             : Result::ErrorNoSolution;
}

Result fallback_failure(const Prepared& pr, double duration) noexcept {
  const Problem1& q = pr.q;
  // No motion is shorter than its velocity change at the largest acceleration, or
  // its displacement at the largest velocity (when the fall-back found no duration).
  const double fastest = std::fmax(std::fabs(q.vf - q.v0) / (q.vf > q.v0 ? q.a_max : -q.a_min),
                                   std::fabs(q.D) / std::fmax(q.v_max, -q.v_min));
  duration = std::fmax(duration, pr.brake.duration + fastest);
  return beyond_supported_range(pr, duration) ? Result::ErrorOutOfRange : Result::ErrorNoSolution;
}

namespace {
// The limits on the stored states after the brake, at phase ends and at the
// velocity extremum inside a phase, with the excess the tests allow (kLimit)
// plus the rounding carried on (kTravelRelative of the changes so far).
bool holds_limits(const Prepared& pr, const Profile& profile) noexcept {
  const Problem1& q = pr.q;
  double dv = 0, da = 0;
  for (int k = profile.brake_phase_count(); k < profile.phase_count(); ++k) {
    const State& s = profile.phase_start_state(k);
    const State& e = profile.phase_start_state(k + 1);
    const double j = profile.phase(k).jerk;
    dv += std::fabs(e.velocity - s.velocity);
    da += std::fabs(e.acceleration - s.acceleration);
    const double tv = 2 * pr.tol.v_limit + tolerance::kTravelRelative * (dv + da * profile.phase(k).duration);
    const double ta = 2 * pr.tol.a_limit + tolerance::kTravelRelative * da;
    auto bad_v = [&](double v) { return v > q.v_max + tv || v < q.v_min - tv; };
    if (bad_v(e.velocity) || e.acceleration > q.a_max + ta || e.acceleration < q.a_min - ta) return false;
    if (j != 0 && s.acceleration != 0 && (s.acceleration < 0) != (j < 0) &&
        -s.acceleration / j < profile.phase(k).duration && bad_v(s.velocity - 0.5 * s.acceleration * s.acceleration / j)) {
      return false;
    }
  }
  return true;
}
}  // namespace

namespace {
// The end state of the stored states against the target, as docs/reliability.md
// states the contract beyond the range: the tolerances of core/tolerance.hpp scaled
// by the end points and limits, plus four times kTravelRelative of the distance and
// of the velocity change travelled (the brake and the motion after it, or a blend's
// two extremals, each carry their own rounding). Not the solver's working
// tolerances, which a long brake widens (fuzzing: 5e-7 off with 3e-7 allowed).
bool stored_states_reach_target(const Prepared& pr, const Profile& profile, bool check_position) noexcept {
  double path = 0, vtravel = 0;
  for (int k = 0; k < profile.phase_count(); ++k) {
    const State& s = profile.phase_start_state(k);
    const State& e = profile.phase_start_state(k + 1);
    const double d = profile.phase(k).duration;
    path += std::fmax(std::fabs(e.position - s.position), 0.5 * (std::fabs(s.velocity) + std::fabs(e.velocity)) * d);
    vtravel += std::fmax(std::fabs(e.velocity - s.velocity),
                         0.5 * (std::fabs(s.acceleration) + std::fabs(e.acceleration)) * d);
  }
  const Problem1& q = pr.q;
  const double pf = pr.start.position + pr.brake.p + q.D;
  const double vs = std::fmax(q.v_max, -q.v_min), as = std::fmax(q.a_max, -q.a_min);
  const double tp = tolerance::scaled(tolerance::kPosition, std::fmax(std::fabs(pr.start.position), std::fabs(pf))) +
                    4 * tolerance::kTravelRelative * path;
  const double tv = tolerance::scaled(tolerance::kVelocity, vs) + 4 * tolerance::kTravelRelative * vtravel;
  const State& e = profile.end_state();
  return (!check_position || std::fabs(e.position - pf) <= tp) && std::fabs(e.velocity - q.vf) <= tv &&
         std::fabs(e.acceleration - q.af) <= tolerance::scaled(tolerance::kAcceleration, as);
}
}  // namespace

Result check_beyond_range(const Prepared& pr, Result r, const Profile& profile, bool check_position) noexcept {
  if (r != Result::Finished || !beyond_supported_range(pr, profile.duration())) return r;
  return stored_states_reach_target(pr, profile, check_position) && holds_limits(pr, profile) ? r
                                                                                             : Result::ErrorOutOfRange;
}

void settle_duration_set(DurationSet& ds) noexcept {
  int m = 0;
  double prev = ds.t_min;
  for (int i = 0; i < ds.n_blocked; ++i) {
    Interval iv = ds.blocked[i];
    if (iv.lo < prev) iv.lo = prev;
    if (!(iv.hi > iv.lo)) continue;
    ds.blocked[m++] = iv;
    prev = iv.hi;
  }
  ds.n_blocked = m;
}

void store_blocked(DurationSet& ds, Interval* blocked, int nb) noexcept {
  if (nb > DurationSet::kMaxBlocked) {
    ++stats().merged_blocked;
    blocked[DurationSet::kMaxBlocked - 1].hi = blocked[nb - 1].hi;
    nb = DurationSet::kMaxBlocked;
  }
  ds.n_blocked = nb;
  for (int i = 0; i < nb; ++i) ds.blocked[i] = blocked[i];
}

void build_profile(const Prepared& pr, const Candidate& c, Profile& profile) noexcept {
  profile.reset(pr.start);
  profile.append(pr.brake.t, pr.brake.jerk, pr.brake.n);
  profile.set_brake_phase_count(profile.phase_count());
  profile.append(c.t, c.jerk, c.n);
}

bool reachable_range(const Prepared& pr, double T, Candidate& lo, Candidate& hi) noexcept {
  CandidateList list;
  duration_candidates(pr.q, T, pr.tol, list);
  if (list.n == 0) return false;
  int ilo = 0, ihi = 0;
  for (int i = 1; i < list.n; ++i) {
    if (list.c[i].end_p < list.c[ilo].end_p) ilo = i;
    if (list.c[i].end_p > list.c[ihi].end_p) ihi = i;
  }
  lo = list.c[ilo];
  hi = list.c[ihi];
  return true;
}

bool hold_for(const Problem1& q, double T, const Tolerances& tol, Candidate& c) noexcept {
  if (!(std::fabs(q.D) <= 2 * tol.p)) return false;  // (the common case, at once)
  c.n = 0;
  c.family = Family::Scaled;
  c.push(T, 0.0);
  // A held start drifts toward the tolerances' bound, and the duration set puts
  // an edge where the hold stops being accepted (fill_duration_set), which the
  // fuzzers probe: at the bound itself the rounding of an independent check (5e-17
  // on an error of 1e-8) decided. The hold keeps a margin of 1e-6 of each bound.
  constexpr double kMargin = 1 - 1e-6;
  return is_valid(c, q, tol) && std::fabs(c.end_p - q.D) <= kMargin * tol.p &&
         std::fabs(c.end_v - q.vf) <= kMargin * tol.v && std::fabs(c.end_a - q.af) <= kMargin * tol.a;
}

bool wait_at_rest(const Prepared& pr, double T, Profile& profile) noexcept {
  const Problem1& q = pr.q;
  // (The common case, at once: neither end at rest.)
  const bool start_at_rest = (q.v0 == 0) & (q.a0 == 0) & (pr.brake.n == 0);
  if (!((q.vf == 0 && q.af == 0) || start_at_rest)) return false;
  // A motion with an end at rest can be waited at from the optimum on, so every
  // longer duration is feasible; step 2's shapes decide at rounding level and can
  // refuse some of them:
  //  * a target a rounding short of the minimal stopping position (strict_position;
  //    fuzz_sync: 1.4e-13 short of it from v0 = -1, where the exact optimum, with an
  //    overshoot and return, takes 3.3e-7 s longer than the optimum within the
  //    tolerances; calculate() answered ErrorNoSolution for durations between);
  //  * from rest to a target on the velocity limit a rounding above it (fuzz_sync
  //    14b9951e: v_f = v_max + 1.3e-15, whose optimum's two ramps end at
  //    a = 1.9e-8, within the tolerance of a_f = 7.7e-16): no stretched shape
  //    reaches (v_f, a_f) for 3.1e-8 s after the optimum of 4.6453e-3 s, and the
  //    duration set blocked that stretch while calculate() takes every duration
  //    from the optimum on for a start at rest (resting_set_is_known).
  // A start at rest waits there first: its state does not move, so the optimum
  // after it ends exactly where the optimum does. A target at rest is waited at
  // after the optimum, whose end a = 0 within the tolerance the hold carries.
  CandidateList list;
  if (optimum_candidates(pr, list) == 0) return false;
  const Candidate& c = list.c[0];
  const double wait = T - c.duration;
  if (!(wait >= 0)) return false;  // (at the optimum itself: the optimum)
  Profile waited;  // (built aside: a refusal leaves the caller's profile untouched)
  bool built;
  if (start_at_rest) {
    waited.reset(pr.start);
    built = (wait == 0 || waited.append(wait, 0.0)) && waited.append(c.t, c.jerk, c.n);
  } else {
    build_profile(pr, c, waited);
    const State& e = waited.end_state();
    const double v = e.velocity + e.acceleration * wait;  // held through the wait
    built = !(v > q.v_max + pr.tol.v_limit) && !(v < q.v_min - pr.tol.v_limit) &&
            (wait == 0 || waited.append(wait, 0.0));
  }
  if (!built || !reaches_target(pr, waited)) return false;
  profile = waited;
  return true;
}

bool feasible_after_brake(const Prepared& pr, double T) noexcept {
  Candidate c;
  if (hold_for(pr.q, T, pr.tol, c)) return true;
  // A valid profile of duration T exists. (Newton only: the gaps this does not
  // decide are decided by the extremals below, which the bracketed search would
  // mostly fail to spare.)
  if (slow_cruise_within_limits(pr.q, T, pr.tol, c, false)) return true;
  Candidate lo, hi;
  if (reachable_range(pr, T, lo, hi)) {
    const double strict = strict_position(pr.q, pr.tol, T);
    if (pr.q.D >= lo.end_p - strict && pr.q.D <= hi.end_p + strict) return true;
  }
  Profile waited;  // as step 2 answers it (profile_for_duration)
  return wait_at_rest(pr, T, waited);
}

namespace {
// The velocity pulse (the fastest change to (vf, af) with the position free, the
// critical length's motion) when it ends within `band` of the target position: no
// profile is shorter. sorted_candidates asks it within the strict band of
// fixed-duration feasibility (strict_position, as step 2 and the duration set decide
// at rounding level; band < 0 stands for it). The closed forms solve for D exactly
// and find it only as a degenerate root (a double root where the profile is a
// single jerk ramp along which the target lies), which rounding may lose: the ramp
// into a target on the start's own jerk arc was found only as a detour 40 % longer.
// optimal_type searches both types exactly when D lies within rounding of the
// critical length, so only those searches (and the duration sets, which take every
// extremal) ask for it.
void add_direct_pulse(const Prepared& pr, CandidateList& list, double band) noexcept {
  const Problem1& q = pr.q;
  Pulse direct;
  velocity_pulse(q.a0, q.v0, q.af, q.vf, q.a_max, q.a_min, q.j, direct);
  if (band < 0) band = strict_position(q, pr.tol, direct.duration);
  if (!(std::fabs(direct.displacement - q.D) <= band)) return;
  Candidate c;
  c.n = 0;
  c.family = Family::Velocity;
  for (int i = 0; i < 3; ++i) c.push(direct.t[i], direct.jerk[i]);
  if (is_valid(c, q, pr.tol)) list.add(c);
}

// A forward-only axis's stop-and-go candidates (sorted_candidates). Out of line:
// only such axes pay for its pulses and candidates on the stack.
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
void add_stop_and_go(const Prepared& pr, CandidateList& list) noexcept {
  const Problem1& q = pr.q;
  // A forward-only axis whose target lies within the position tolerance of where
  // stopping leaves it: the stop-and-go motion (the cruise at v_min = 0 for no
  // time) is a valid profile, and step 2 takes it at every T from its duration on
  // (slow_cruise_within_limits), but the cruise family skips a cruise at rest and
  // the exact families solve for D itself, which may need a dip 1e-8 below v = 0
  // (allowed by a velocity tolerance scaled by v_max = 3.8e5) and come later:
  // the set began at that later duration, or said nothing of the gap between the
  // exact optimum and the stop-and-go motion, where nothing reaches the target
  // (fuzzing: both directions of disagreement with step 2).
  Pulse p1, p2;
  velocity_pulse(q.a0, q.v0, 0.0, 0.0, q.a_max, q.a_min, q.j, p1);
  velocity_pulse(0.0, 0.0, q.af, q.vf, q.a_max, q.a_min, q.j, p2);
  if (std::fabs(p1.displacement + p2.displacement - q.D) <= pr.tol.p) {
    Candidate stop;
    stop.n = 0;
    stop.family = Family::CruiseMin;
    for (int i = 0; i < 3; ++i) stop.push(p1.t[i], p1.jerk[i]);
    stop.push(0.0, 0.0);
    for (int i = 0; i < 3; ++i) stop.push(p2.t[i], p2.jerk[i]);
    if (is_valid(stop, q, pr.tol)) {
      list.add(stop);
      // The direct velocity pulse too, when it ends within the tolerance: it is then
      // shorter than any profile, and the stop-and-go candidate must not hide it
      // from step 1 (which otherwise takes it only when no candidate is found).
      add_direct_pulse(pr, list, pr.tol.p);
    }
  }
}

}  // namespace

int sorted_candidates(const Prepared& pr, CandidateList& list, Types types, bool best_only) noexcept {
  const Problem1& q = pr.q;
  list.n = 0;
  if (std::fabs(q.D) <= pr.tol.p && std::fabs(q.vf - q.v0) <= pr.tol.v && std::fabs(q.af - q.a0) <= pr.tol.a) {
    Candidate zero{};  // already at the target
    zero.family = Family::CruiseMax;
    zero.end_p = 0;
    zero.end_v = q.v0;
    zero.end_a = q.a0;
    list.add(zero);
  }
  if (q.v_min == 0) add_stop_and_go(pr, list);
  if (types == Types::Both) add_direct_pulse(pr, list, -1.0);
  position_candidates(q, pr.tol, list, types);
  if (best_only) {
    // The time-optimal profile alone: one pass and at most one copy (a candidate
    // is 150 bytes, and sorting them by copies cost 10 % of a solve).
    int best = 0;
    for (int i = 1; i < list.n; ++i) {
      if (list.c[i].duration < list.c[best].duration) best = i;
    }
    if (list.n > 0) {
      if (best != 0) list.c[0] = list.c[best];
      list.n = 1;
    }
    return list.n;
  }
  // Insertion sort by duration (a handful of entries).
  for (int i = 1; i < list.n; ++i) {
    Candidate x = list.c[i];
    int k = i - 1;
    while (k >= 0 && list.c[k].duration > x.duration) {
      list.c[k + 1] = list.c[k];
      --k;
    }
    list.c[k + 1] = x;
  }
  // The same profile is often found by two families at their common border.
  int m = 0;
  for (int i = 0; i < list.n; ++i) {
    const double d = list.c[i].duration;
    if (m > 0 && d - list.c[m - 1].duration <= 1e-9 * (d > 1 ? d : 1)) continue;
    list.c[m++] = list.c[i];
  }
  list.n = m;
  return m;
}

}  // namespace softmotion::detail
