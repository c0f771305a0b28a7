// softmotion — the paper's "slowing velocity motion" (§III-B.2): a profile of
// given duration T that cruises at a level v_c below the velocity limit.
//
// Shape: time-optimal pulse (a0, v0) -> (0, v_c), cruise for t_c = T - T1 - T2,
// time-optimal pulse (0, v_c) -> (af, vf). Its displacement is
//   dist(v_c) = v_c T - A1(v_c) - A2(v_c),
// A_k being the area between the cruise level and the pulse's velocity. Raising
// v_c raises the pulses' velocities pointwise, so d dist / d v_c = t_c + I1 + I2
// with I_k >= 0: the displacement is increasing wherever t_c >= 0, and a
// bracketed root search on dist(v_c) = D is safe. The bracket comes from the two
// extremal profiles of duration T: the farthest one is this shape at v_c = v_max
// (or at the velocity where its middle -j arc crosses a = 0, with t_c = 0), the
// nearest one at v_min (or its crossing). docs/math/step2.md.
#include <cmath>

#include "families.hpp"
#include "prepared.hpp"
#include "slow_cruise.hpp"

namespace softmotion::detail {

namespace {

struct Level {
  double v = 0, dist = 0, tc = 0;
  Pulse p1, p2;
};

void evaluate(const Problem1& q, double T, double v, Level& out) noexcept {
  out.v = v;
  velocity_pulse(q.a0, q.v0, 0.0, v, q.a_max, q.a_min, q.j, out.p1);
  velocity_pulse(0.0, v, q.af, q.vf, q.a_max, q.a_min, q.j, out.p2);
  out.tc = T - out.p1.duration - out.p2.duration;
  out.dist = out.p1.displacement + out.p2.displacement + v * out.tc;
}

// The cruise level at which an extremal profile of duration T is itself of this
// shape: a cruise family's level, or the velocity where a UDU/DUD profile's middle
// arc crosses a = 0 (then t_c = 0). False when the extremal never has a = 0 there.
bool level_of(const Candidate& c, const Problem1& q, double& v) noexcept {
  if (c.family == Family::CruiseMax) {
    v = q.v_max;
    return true;
  }
  if (c.family == Family::CruiseMin) {
    v = q.v_min;
    return true;
  }
  // Walk the phases; the crossing must lie strictly inside the middle arc (not the
  // first or last phase, whose zero crossings belong to the start or end pulse).
  double vv = q.v0, a = q.a0;
  for (int i = 0; i < c.n; ++i) {
    const double t = c.t[i], jk = c.jerk[i];
    if (i > 0 && i + 1 < c.n && jk != 0) {
      const double tau = -a / jk;
      if (tau >= 0 && tau <= t) {
        v = vv - 0.5 * a * a / jk;
        return v >= q.v_min && v <= q.v_max;
      }
    }
    vv += t * (a + 0.5 * jk * t);
    a += jk * t;
  }
  return false;
}

// The profile of a level: pulse, cruise, pulse; false unless valid.
bool level_candidate(const Problem1& q, const Level& m, const Tolerances& tol, Candidate& out) noexcept {
  out.n = 0;
  out.family = Family::SlowCruise;
  for (int i = 0; i < 3; ++i) out.push(m.p1.t[i], m.p1.jerk[i]);
  out.push(m.tc, 0.0);
  for (int i = 0; i < 3; ++i) out.push(m.p2.t[i], m.p2.jerk[i]);
  if (m.tc < 0) {  // (solve_level and newton_level accept t_c down to -1e-12 T)
    absorb_cruise_overlap(out);
    if (out.t[3] < 0) out.t[3] = 0;
  }
  return is_valid(out, q, tol);
}

// Safeguarded Newton on dist(v_c) = D inside a bracket a.v < b.v with
// dist(a) <= D <= dist(b). The derivative is exact and cheap: lengthening the
// cruise level by dv moves the end of pulse 1 and the start of pulse 2, and
//   d dist / d v_c = t_c + (t1_last + t2_first) / 2,
// t1_last being pulse 1's phase into the cruise and t2_first pulse 2's phase out
// of it (docs/math/step2.md derives it). A Newton step that leaves the bracket,
// or does not halve the residual, is replaced by a bisection. Stops within
// `accuracy` of the target position.
bool solve_level(const Problem1& q, double T, const Level& a, const Level& b, const Tolerances& tol, double accuracy,
                 Candidate& out) noexcept {
  const double tc_tol = -1e-12 * (T > 1 ? T : 1);
  if (a.tc < tc_tol || b.tc < tc_tol) return false;
  double v_lo = a.v, v_hi = b.v;
  const double fa = a.dist - q.D, fb = b.dist - q.D;
  if (fa > 0 || fb < 0) return false;
  double v = (fb * a.v - fa * b.v) / (fb - fa);  // the secant point first
  if (!(v > v_lo && v < v_hi)) v = 0.5 * (v_lo + v_hi);
  Level m;
  if (-fa <= accuracy) m = a;
  if (fb <= accuracy) m = b;
  double last = std::fabs(fa) > std::fabs(fb) ? std::fabs(fa) : std::fabs(fb);
  for (int it = 0; it < 100 && -fa > accuracy && fb > accuracy; ++it) {
    evaluate(q, T, v, m);
    const double fm = m.dist - q.D;
    if (std::fabs(fm) <= accuracy) break;
    if (fm < 0) v_lo = v; else v_hi = v;
    if (v_hi - v_lo <= 4e-16 * (std::fabs(v) + 1e-300)) break;
    const double slope = m.tc + 0.5 * (m.p1.t[2] + m.p2.t[0]);
    double next = v - fm / slope;
    if (!(next > v_lo && next < v_hi) || std::fabs(fm) > 0.5 * last) next = 0.5 * (v_lo + v_hi);
    last = std::fabs(fm);
    v = next;
  }
  if (m.tc < tc_tol) return false;  // the root lies where the pulses overlap
  return level_candidate(q, m, tol, out);
}

}  // namespace

bool slow_cruise(const Problem1& q, double T, const Candidate& lo, const Candidate& hi, const Tolerances& tol,
                 Candidate& out) noexcept {
  double v_lo, v_hi;
  if (!level_of(lo, q, v_lo) || !level_of(hi, q, v_hi) || !(v_lo < v_hi)) return false;
  Level a, b;
  evaluate(q, T, v_lo, a);
  evaluate(q, T, v_hi, b);
  return solve_level(q, T, a, b, tol, 1e-3 * tol.p, out);
}

namespace {
// The root of dist(v_c) = D by Newton from D / T, without evaluating the bracket
// ends first: a synchronised axis's level is usually found in two or three
// evaluations, where bracketing by v_min and v_max first cost two more (the
// slowing velocity motion was a fifth of a 7-axis calculation). dist is
// increasing wherever t_c >= 0, so the root there is unique and this finds the
// same level as the bracketed search; a bound is evaluated only when a step
// leaves it (the target beyond reach: dist(v_max) < D or dist(v_min) > D).
// Returns 1 with the level, 0 when the bracketed search would refuse too, -1
// when undecided (a level with t_c < 0 met, or slow progress): then the caller
// runs the bracketed search.
// True when a level moved by dv keeps t_c >= 0, judged by the pulses' rates of
// change at m (twice over, for the curvature): |d(T1 + T2) / dv_c| = 1 / |a_P1| +
// 1 / |a_P2|, and |a_Pk| = j times the ramp between pulse k's peak and the cruise.
bool tc_covers(const Level& m, double dv, double j) noexcept {
  const double r1 = j * m.p1.t[2], r2 = j * m.p2.t[0];
  if (!(r1 > 0) || !(r2 > 0)) return dv == 0 && m.tc >= 0;
  return m.tc * r1 * r2 >= 2 * dv * (r1 + r2);  // (without divisions: the Newton loop is hot)
}

int newton_level(const Problem1& q, double T, const Tolerances& tol, double accuracy, Candidate& out) noexcept {
  const double tc_tol = -1e-12 * (T > 1 ? T : 1);
  double lo = q.v_min, hi = q.v_max;
  bool lo_known = false, hi_known = false;
  double v = q.D / T;
  if (!(v > lo)) v = lo;
  if (!(v < hi)) v = hi;
  Level m;
  for (int it = 0; it < 8; ++it) {
    evaluate(q, T, v, m);
    if (!(m.tc >= tc_tol)) return v == q.v_min || v == q.v_max ? 0 : -1;
    const double fm = m.dist - q.D;
    if (std::fabs(fm) <= accuracy) return level_candidate(q, m, tol, out) ? 1 : -1;
    if (fm < 0) {
      if (v == q.v_max) return 0;
      lo = v;
      lo_known = true;
    } else {
      if (v == q.v_min) return 0;
      hi = v;
      hi_known = true;
    }
    const double slope = m.tc + 0.5 * (m.p1.t[2] + m.p2.t[0]);
    double next = v - fm / slope;
    // Within 1e-3 of the position tolerance, with the root (one Newton step away,
    // to the square of this residual) strictly inside the velocity limits: the
    // target is reachable at T, so this level is the answer the strict test would
    // give, and the last evaluation is spared.
    // The root must also keep t_c >= 0 (where the pulses overlap the shape does
    // not exist: the target lies beyond the extremals). Moving the level by dv
    // changes each pulse's duration by dv / |a_P|, its peak, and the ramp between
    // the peak and the cruise lasts |a_P| / j: the step is taken only when t_c
    // covers twice that change (fuzzing: D 1.5e-7 beyond P_max(T) at T = 0.83 t_min,
    // within 1e-3 of a tolerance of 2.6e-4, was answered although the duration set
    // rightly excludes T; the next level had t_c < 0).
    if (std::fabs(fm) <= 1e-3 * tol.p && next > q.v_min && next < q.v_max &&
        tc_covers(m, std::fabs(next - v), q.j)) {
      return level_candidate(q, m, tol, out) ? 1 : -1;
    }
    if (!(next > lo && next < hi)) {
      if (fm < 0 && !hi_known) {
        next = q.v_max;
      } else if (fm > 0 && !lo_known) {
        next = q.v_min;
      } else {
        return -1;
      }
    }
    v = next;
  }
  return -1;
}
}  // namespace

bool slow_cruise_within_limits(const Problem1& q, double T, const Tolerances& tol, Candidate& out,
                               bool bracket_fallback) noexcept {
  Level a, b;
  // A forward-only axis whose target lies within the position tolerance of where
  // stopping leaves it: stop, wait at rest and go on (the level v_c = 0) reaches it
  // at every T from the two pulses' durations on, whatever the wait. The strict
  // bracket below refused such a target 5e-13 behind the stop at every duration
  // while the duration set (rightly) took them all (fuzzing).
  if (q.v_min == 0) {
    evaluate(q, T, q.v_min, a);
    if (a.tc >= 0 && std::fabs(a.dist - q.D) <= tol.p && level_candidate(q, a, tol, out)) return true;
  }
  // Without the extremals the bracket ends need not be valid profiles: only the
  // root is checked. Converging to the strict feasibility level keeps the answer
  // that of the full test (D within strict_position of a reachable position).
  const double accuracy = strict_position(q, tol, T);
  const int found = newton_level(q, T, tol, accuracy, out);
  if (found >= 0 || !bracket_fallback) return found == 1;
  if (q.v_min != 0) evaluate(q, T, q.v_min, a);
  evaluate(q, T, q.v_max, b);
  return solve_level(q, T, a, b, tol, accuracy, out);
}

}  // namespace softmotion::detail
