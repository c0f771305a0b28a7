// softmotion — velocity interface with a prescribed duration, and the durations a
// velocity-controlled axis can take (ALGORITHM.md §4.3, §6, §7;
// docs/math/velocity_durations.md).
//
// For a fixed T the reachable end velocities with a(T) = af form an interval
// (convexity again). When a0 = 0 or af = 0 a motion can be lengthened by a
// cruise at its start or end, so every T >= T_opt is feasible. When both are
// nonzero it cannot, and blocked intervals exist: from a0 = 1.5, af = 1 a long T
// forces the velocity up by more than a small Δv until T is long enough to dip
// the acceleration below zero.
//
// Shapes tried, softest first (all closed form):
//   1. the time-optimal pulse with a reduced jerk j' (no hold: a quadratic in the
//      peak; hold at the limit: linear in 1/j');
//   2. the time-optimal pulse followed (af = 0) or preceded (a0 = 0) by a cruise;
//   3. full jerk with a hold at a free acceleration a_P between the two ramps
//      (-2 a_P² + 2(jT + a0 + af) a_P - a0² - af² - 2jΔv = 0 for the up shape);
//   4. a single ramp between holds at a0 and af (linear in the first hold);
//   5. pulses to and from a cruise at a level v_c (natural levels, v_min, v_max).
#include <cmath>
#include <limits>

#include "monotone.hpp"
#include "brake.hpp"
#include "families.hpp"
#include "softmotion/detail/roots.hpp"
#include "softmotion/solver/solver.hpp"
#include "validate_internal.hpp"
#include "velocity_step2.hpp"

namespace softmotion {

namespace detail {
namespace {

constexpr double kEpsilon = 2.220446049250313e-16;  // DBL_EPSILON

bool valid_velocity(Candidate& c, const Problem1& q, double T, const Tolerances& tol) noexcept {
  if (!check_limits_and_integrate(c, q, tol)) return false;
  return std::fabs(c.end_v - q.vf) <= tol.v && std::fabs(c.end_a - q.af) <= tol.a &&
         std::fabs(c.duration - T) <= 1e-12 * (T > 1 ? T : 1);
}

// Up shapes (s = +1) written on the problem mirrored by s; jerks are stored unmirrored.
struct Mirror {
  double s, a0, af, dv, A;
  Mirror(const Problem1& q, double sign) noexcept
      : s(sign), a0(sign * q.a0), af(sign * q.af), dv(sign * (q.vf - q.v0)), A(sign > 0 ? q.a_max : -q.a_min) {}
};

bool three_phase(const Problem1& q, double T, const Tolerances& tol, double s, double t1, double j1, double t2,
                 double t3, double j3, Candidate& out) noexcept {
  // A ramp of negative length (a start acceleration rounded past the peak: a brake
  // that ends 1.2e-15 above a_max = 1e-3, before a ramp at a reduced jerk of 2.5e-7)
  // is dropped by push; its length comes off the hold, so that the phases still
  // last T (it was dropped alone, and the profile lasted 4.8e-9 s longer than its
  // 57511.671 s: off the control period's grid, fuzz_sync). The hold is then T less
  // the ramps kept, t2 + t1 + t3 = T in every caller, taken from T itself: where
  // the start lies a rounding past the peak (a brake ending 6.6e-13 above
  // a_max = 0.636, a_f = a_max) the reduced jerk is 1/x for an x of 2 (A T - Δv)
  // over the square of that rounding, the negative ramp is as long as T or longer,
  // and t2 + t1 kept ε of it: 2.4e-9 s past T = 548728.119 s, 5.96e-8 s past
  // 65291.089 s, off the 1-ms grid (fuzz_sync 1040d9e3, 90eaab7f, c5d02a01).
  //
  // Both ramps negative leave nothing but a hold of a0 for T: hold_velocity's shape,
  // decided there with its margin of 1e-6 of each bound. Kept here, it ended right
  // at the velocity tolerance (a0 = a_f = 1 a rounding above a_max, Δv = 0: the
  // reduced jerk of the hold at the limit is 1e-23, both ramps -3e7 s, and the hold
  // of T = 1.00000000502e-8 s drifts by 1.00000000502e-8 against a tolerance of
  // 1e-8, accepted through the rounding of v0 + a0 T at 0.5; fuzz_step2 6291c82c).
  if (t1 < 0 && t3 < 0) return false;
  if (t1 < 0 || t3 < 0) {
    t1 = t1 < 0 ? 0.0 : t1;
    t3 = t3 < 0 ? 0.0 : t3;
    t2 = T - t1 - t3;
  }
  out.n = 0;
  out.family = Family::Velocity;
  out.push(t1, s * j1);
  out.push(t2, 0.0);
  out.push(t3, s * j3);
  return valid_velocity(out, q, T, tol);
}

bool reduced_jerk(const Problem1& q, double T, const Tolerances& tol, Candidate& out) noexcept {
  Candidate best;
  bool found = false;
  double best_jerk = q.j * (1 + 1e-12);
  for (double s : {1.0, -1.0}) {
    const Mirror m(q, s);
    auto consider = [&](double jr, double peak, double hold) {
      if (!(jr > 0) || jr >= best_jerk) return;
      Candidate c;
      if (three_phase(q, T, tol, s, (peak - m.a0) / jr, jr, hold, (peak - m.af) / jr, -jr, c)) {
        best = c;
        best_jerk = jr;
        found = true;
      }
    };
    double r[2];
    const int n = solve_quadratic(2.0, -4 * m.dv / T, 2 * m.dv * (m.a0 + m.af) / T - m.a0 * m.a0 - m.af * m.af, r);
    for (int i = 0; i < n; ++i) {
      if (!(r[i] >= m.a0 && r[i] >= m.af && r[i] <= m.A)) continue;
      // A peak within rounding of both ends (a0 = af and Δv = a0 T: the pulse
      // degenerates to holding a0) gives a ramp height 2 a_P - a0 - af of rounding
      // noise, and with it a jerk of 1e-17, 0 (NaN durations) or -1e-17 at random:
      // the shape passed or failed from one ulp of T to the next wherever holding
      // a0 ends within the tolerances (fuzzing: a0 = af = 5.3e-5, Δv = 1e-15, whose
      // duration set got blocked intervals out of that noise). Holding is decided
      // by hold_velocity below, with a margin.
      const double height = 2 * r[i] - m.a0 - m.af;
      if (height <= 8 * kEpsilon * (std::fabs(r[i]) + std::fabs(m.a0) + std::fabs(m.af))) continue;
      consider(height / T, r[i], 0.0);
    }
    const double den = (m.A - m.a0) * (m.A - m.a0) + (m.A - m.af) * (m.A - m.af);
    if (den > 0) {
      const double x = 2 * (m.A * T - m.dv) / den;  // 1/j'
      if (x > 0) consider(1 / x, m.A, T - (2 * m.A - m.a0 - m.af) * x);
    }
  }
  if (found) out = best;
  return found;
}

bool free_hold(const Problem1& q, double T, const Tolerances& tol, Candidate& out) noexcept {
  for (double s : {1.0, -1.0}) {
    const Mirror m(q, s);
    double r[2];
    const int n = solve_quadratic(-2.0, 2 * (q.j * T + m.a0 + m.af), -m.a0 * m.a0 - m.af * m.af - 2 * q.j * m.dv, r);
    for (int i = 0; i < n; ++i) {
      const double peak = r[i];
      if (peak < m.a0 || peak < m.af || peak > m.A) continue;
      if (three_phase(q, T, tol, s, (peak - m.a0) / q.j, q.j, T - (2 * peak - m.a0 - m.af) / q.j,
                      (peak - m.af) / q.j, -q.j, out)) {
        return true;
      }
    }
  }
  return false;
}

bool ramp_between_holds(const Problem1& q, double T, const Tolerances& tol, Candidate& out) noexcept {
  const double tr = std::fabs(q.af - q.a0) / q.j;
  const double rest = T - tr;
  if (rest < 0 || q.a0 == q.af) return false;
  // Δv = a0 x + (ramp) + af (rest - x)  =>  x = (Δv - ramp - af rest) / (a0 - af)
  const double ramp = (q.af * q.af - q.a0 * q.a0) / (2 * (q.af > q.a0 ? q.j : -q.j));
  const double x = (q.vf - q.v0 - ramp - q.af * rest) / (q.a0 - q.af);
  if (x < 0 || x > rest) return false;
  out.n = 0;
  out.family = Family::Velocity;
  out.push(x, 0.0);
  out.push(tr, q.af > q.a0 ? q.j : -q.j);
  out.push(rest - x, 0.0);
  return valid_velocity(out, q, T, tol);
}

// Holding the start state for T, when that alone ends at the target within the
// tolerances (a0 = af, and the drift a0 T within the velocity tolerance): the
// velocity interface's counterpart of hold_for (prepared.cpp), with the same margin
// of 1e-6 of each bound so that an independent check's rounding does not decide at
// the edge where the drift reaches the tolerance.
bool hold_velocity(const Problem1& q, double T, const Tolerances& tol, Candidate& out) noexcept {
  if (!(std::fabs(q.af - q.a0) <= tol.a)) return false;  // (the common case, at once)
  out.n = 0;
  out.family = Family::Velocity;
  out.push(T, 0.0);
  constexpr double kMargin = 1 - 1e-6;
  return valid_velocity(out, q, T, tol) && std::fabs(out.end_v - q.vf) <= kMargin * tol.v &&
         std::fabs(out.end_a - q.af) <= kMargin * tol.a;
}

bool cruise_level(const Problem1& q, double T, double vc, const Tolerances& tol, Candidate& out) noexcept {
  if (vc > q.v_max || vc < q.v_min) return false;
  Pulse p1, p2;
  velocity_pulse(q.a0, q.v0, 0.0, vc, q.a_max, q.a_min, q.j, p1);
  velocity_pulse(0.0, vc, q.af, q.vf, q.a_max, q.a_min, q.j, p2);
  const double tc = T - p1.duration - p2.duration;
  if (tc < 0) return false;
  out.n = 0;
  out.family = Family::SlowCruise;
  for (int i = 0; i < 3; ++i) out.push(p1.t[i], p1.jerk[i]);
  out.push(tc, 0.0);
  for (int i = 0; i < 3; ++i) out.push(p2.t[i], p2.jerk[i]);
  return valid_velocity(out, q, T, tol);
}

}  // namespace

bool velocity_for_duration(const Problem1& q, double T, const Tolerances& tol, Candidate& out) noexcept {
  Pulse fastest;
  velocity_pulse(q.a0, q.v0, q.af, q.vf, q.a_max, q.a_min, q.j, fastest, ramp_tolerance(q.v_max, q.v_min));
  if (T < fastest.duration * (1 - 1e-12) - 1e-15) return false;
  // The fastest pulse lengthened by a hold of `rest`: before it at (v0, a0), inside
  // it at its peak acceleration (its middle phase, a hold already), or after it at
  // (vf, af).
  enum class Hold { Before, Inside, After };
  auto held_pulse = [&](double rest, Hold where) noexcept {
    out.n = 0;
    out.family = Family::Velocity;
    if (where == Hold::Before) out.push(rest, 0.0);
    for (int i = 0; i < 3; ++i) out.push(fastest.t[i] + (where == Hold::Inside && i == 1 ? rest : 0.0), fastest.jerk[i]);
    if (where == Hold::After) out.push(rest, 0.0);
  };
  // Where a cruise changes nothing the target asks for exactly: at v0 before the
  // pulse when a0 = 0, else at a_f after it (valid when a_f = 0).
  const Hold at_an_end = q.a0 == 0 ? Hold::Before : Hold::After;
  if (T <= fastest.duration * (1 + 1e-12) + 1e-15) {
    // The pulse, and the rest of T (up to 1e-12 T) as a hold where the velocity it
    // adds stays within the tolerance: at an end, or else inside the pulse, whose
    // peak may be far smaller than a_f. Without it the answer fell short of T by up
    // to 1e-12 T: 9.6e-7 s at T = 1e6 s, off a 1-ms grid that calculate() had put T
    // on (fuzz_sync cd081195, 8bcde7ad, 90eaab7f); and with a_f = a_max = 2.9e5
    // after a brake to a_min = -1.07, whose pulse holds a_min for 5.4e5 s, the rest
    // of 1.1e-7 s after it adds 0.031 to a velocity tolerance of 2.9e-3, and the
    // pulse alone lasted 0.11 periods of 1 us short of a T = 6.1e5 s on that grid
    // (fuzz_sync 94f51ba9; inside it adds 1.1e-7). Only a duration past the
    // fastest pulse pays.
    const double rest = T - fastest.duration;
    if (rest > 0) {
      held_pulse(rest, at_an_end);
      if (valid_velocity(out, q, T, tol)) return true;
      held_pulse(rest, Hold::Inside);
      if (valid_velocity(out, q, T, tol)) return true;
    }
    held_pulse(0.0, Hold::Inside);
    return check_limits_and_integrate(out, q, tol);
  }
  if (reduced_jerk(q, T, tol, out)) return true;
  // Lengthen by a cruise at the end (af = 0) or at the start (a0 = 0).
  if (q.af == 0 || q.a0 == 0) {
    held_pulse(T - fastest.duration, at_an_end);
    if (valid_velocity(out, q, T, tol)) return true;
  }
  if (free_hold(q, T, tol, out)) return true;
  if (ramp_between_holds(q, T, tol, out)) return true;
  const double levels[4] = {q.v0 + q.a0 * std::fabs(q.a0) / (2 * q.j), q.vf - q.af * std::fabs(q.af) / (2 * q.j),
                            q.v_max, q.v_min};
  for (double vc : levels) {
    if (cruise_level(q, T, vc, tol, out)) return true;
  }
  return hold_velocity(q, T, tol, out);
}

void velocity_durations(const Problem1& q, const Tolerances& tol, double t_opt, DurationSet& ds) noexcept {
  ds = DurationSet{};
  ds.t_min = t_opt;
  // A target arrived at only by a motion that keeps the sign of its acceleration
  // (docs/math/reachability.md §4) has a longest duration: the scan runs up to a
  // bound on it, and every duration past the last feasible one is blocked.
  const int sign = forced_acceleration_sign(q, tol.v_limit);
  const bool bounded = sign != 0;
  if (!bounded && (q.a0 == 0 || q.af == 0)) return;  // a cruise lengthens any motion
  // Beyond the shortest cruise-through-a-level motion every duration is feasible;
  // below it, scan for the blocked stretches and bisect their edges.
  double t_safe = 1e300;
  if (bounded) {
    double shortest = 0, longest = 0;
    if (!monotone_duration_range(q, sign, shortest, longest)) longest = t_opt;
    // (A scan point past the longest duration by a hair: its edge is then bisected
    // between the last feasible sample and this one.)
    t_safe = longest * (1 + 1e-9) + 1e-15;
  } else {
    const double levels[4] = {q.v0 + q.a0 * std::fabs(q.a0) / (2 * q.j), q.vf - q.af * std::fabs(q.af) / (2 * q.j),
                              q.v_max, q.v_min};
    for (double vc : levels) {
      if (vc > q.v_max || vc < q.v_min) continue;
      Pulse p1, p2;
      velocity_pulse(q.a0, q.v0, 0.0, vc, q.a_max, q.a_min, q.j, p1);
      velocity_pulse(0.0, vc, q.af, q.vf, q.a_max, q.a_min, q.j, p2);
      t_safe = std::fmin(t_safe, p1.duration + p2.duration);
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  if (!(t_safe > t_opt)) {
    if (bounded) {  // the optimum alone
      ds.n_blocked = 1;
      ds.blocked[0] = Interval{t_opt, inf};
    }
    return;
  }
  constexpr int kSamples = 96;
  Candidate scratch;
  auto feasible = [&](double T) { return velocity_for_duration(q, T, tol, scratch); };
  bool prev = true;
  double prev_t = t_opt;
  int nb = 0;
  constexpr int kCapacity = DurationSet::kMaxBlocked + 8;
  Interval blocked[kCapacity];
  for (int k = 1; k <= kSamples; ++k) {
    const double T = t_opt + (t_safe - t_opt) * k / kSamples;
    // (At t_safe itself: feasible, or for a bounded target past its longest duration.)
    const bool f = k == kSamples ? !bounded : feasible(T);
    if (f != prev) {
      double lo = prev_t, hi = T;  // the status changes in (lo, hi]
      for (int it = 0; it < 60 && hi - lo > 1e-14 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        (feasible(mid) == prev ? lo : hi) = mid;
      }
      // Past the capacity a new blocked stretch is merged into the last one, the
      // feasible gap between them included (conservative, like the merge below).
      // (Fuzzing: the 11th stretch was written one past the array, UBSan.)
      if (!f) {
        if (nb < kCapacity) blocked[nb].lo = lo;
      } else if (nb < kCapacity) {
        blocked[nb].hi = hi;
        ++nb;
      } else {
        blocked[kCapacity - 1].hi = hi;
      }
    }
    prev = f;
    prev_t = T;
  }
  if (!prev) {  // (bounded: blocked from the last edge on)
    if (nb < kCapacity) {
      blocked[nb++].hi = inf;
    } else {
      blocked[kCapacity - 1].hi = inf;
    }
  }
  store_blocked(ds, blocked, nb);
}

}  // namespace detail

namespace detail {
namespace {
Result velocity_at_duration(const State& current, double target_velocity, double target_acceleration,
                            const AxisLimits& L, double duration, Profile& profile, bool validated) noexcept {
  if (!std::isfinite(duration) || duration < 0 || duration > tolerance::kMaxDuration) {  // as solve_for_duration
    const Validation v = detail::check_state(current, Field::CurrentPosition, -1);
    return v.ok() ? Result::ErrorInvalidDuration : v.code;
  }
  detail::VelocityPrepared vp;
  const Result r = detail::prepare_velocity(current, target_velocity, target_acceleration, L, vp, validated);
  if (r != Result::Finished) return r;
  double T = duration - vp.brake.duration;
  if (T < 0) {
    if (T < -1e-12 * (duration > 1 ? duration : 1)) return Result::ErrorDurationInfeasible;
    T = 0;
  }
  detail::Candidate c;
  if (!detail::velocity_for_duration(vp.q, T, vp.tol, c)) return Result::ErrorDurationInfeasible;
  detail::build_velocity_profile(current, vp.brake, c, profile);
  return detail::check_velocity_beyond_range(current, vp, Result::Finished, profile);
}
}  // namespace

Result solve_velocity_for_duration_prevalidated(const State& current, double target_velocity,
                                                double target_acceleration, const AxisLimits& limits,
                                                double duration, Profile& profile) noexcept {
  return velocity_at_duration(current, target_velocity, target_acceleration, limits, duration, profile, true);
}
}  // namespace detail

Result solve_velocity_for_duration(const State& current, double target_velocity, double target_acceleration,
                                   const AxisLimits& L, double duration, Profile& profile) noexcept {
  return detail::velocity_at_duration(current, target_velocity, target_acceleration, L, duration, profile, false);
}

}  // namespace softmotion
