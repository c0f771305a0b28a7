// softmotion — the velocity-interface pulse (ALGORITHM.md §4.3, paper §IV-B).
//
// Up-pulse (s = +1): +j from a_s to the peak a_P, hold a_P, -j to a_e, with
//   v_e - v_s = (2 a_P² - a_s² - a_e²) / (2 j) + a_P t_hold.
// Without a hold a_P = sqrt(j Δv + (a_s² + a_e²)/2); when that exceeds a_max the
// peak is a_max and the hold absorbs the rest. The down-pulse is the mirror.
// The up-pulse is needed exactly when Δv exceeds the change of the direct ramp
// from a_s to a_e, |a_e - a_s| (a_e + a_s) / (2 j).
#include <cmath>

#include "families.hpp"
#include "softmotion/core/integrate.hpp"
#include "softmotion/core/tolerance.hpp"

namespace softmotion::detail {

namespace {
// A start or end acceleration this far (relative) beyond its limit lies on it
// within rounding (the brake's snapped end states); farther out it is a caller's
// state beyond the limit, which the pulse must not hold.
constexpr double kOnLimit = 1e-9;
}  // namespace

void velocity_pulse_shape(double a_s, double v_s, double a_e, double v_e, double a_max, double a_min, double j,
                          Pulse& out, double v_tolerance) noexcept {
  // One division: the pulse is evaluated inside the slowing-velocity Newton
  // iterations of step 2, a fifth of a 7-axis calculation, and divisions
  // dominate its latency.
  const double ij = 1 / j, half_ij = 0.5 * ij;
  const double dv = v_e - v_s;
  // The direction test dv >= ramp = |a_e - a_s| (a_e + a_s) / (2j), multiplied by
  // j > 0 so that it does not wait for the division: the square root below waits for
  // the direction, and the division's latency was on that chain.
  const double ramp_j = std::fabs(a_e - a_s) * (a_e + a_s) * 0.5;
  const double sq = 0.5 * (a_s * a_s + a_e * a_e);
  // The down-pulse is the up-pulse of the mirrored problem (ALGORITHM.md §2): in
  // the direction s of the pulse, accelerations s·a, the velocity change s·Δv, the
  // limit A. Negation is exact, so this is bit for bit the two pulses written out
  // apart, in one copy of the code. (gcc still branches on the direction; selecting
  // s and A by indexing instead, without the branch, measured 4 % slower.)
  const double dvj = dv * j;
  const bool up = dvj >= ramp_j;
  const double s = up ? 1.0 : -1.0;
  const double A = up ? a_max : -a_min;
  const double as = s * a_s, ae = s * a_e, dvs = s * dv;
  // x > 0 ? x : 0 rather than std::fmax, a library call; both give 0 for NaN.
  const double p2 = (up ? dvj : -dvj) + sq;  // j·dvs, negation being exact
  // At the ramp boundary the peak is the larger end acceleration, and the direct
  // ramp is the pulse. Within the rounding of the velocities there too: near an end
  // acceleration of 0 the square root magnifies a gap δ in p2 into a peak of √δ, a
  // detour of 2√(δ)/j. A brake leaves (v, a) = (-0.5, -1) at jerk 1, whose ramp to
  // a = 0 lands 2.3e-15 beyond v_min = -1 (the brake's rounding), and the pulse into
  // the cruise at v_min then rose to a = 4.7e-8 to meet v_min exactly, 9.4e-8 s
  // longer than the ramp: the lower extremal of step 2 began only that long after
  // the optimum, and step 2 refused the durations between (fuzzing: 5 brake-start
  // slivers, 2.4e-9..3.4e-8 s after t_min). The band is kTravelRelative of the
  // terms of p2, j|Δv| and sq = (a_s² + a_e²)/2, so the ramp ends off v_e by at most
  // that over j: the velocity rounding the tolerances carry (tolerance.hpp). Where
  // the test decides, p2 ≈ top² <= 2 sq, so j|Δv| <= 2 sq and 3 sq bounds both terms.
  // (The band from sq alone and the root of an argument known >= 0, so that the
  // peak is a select: a first form, the root of p2 chosen by a branch and a band of
  // j|Δv| + sq, cost 3-4 % of a 7-axis calculation; this one is within the noise.)
  // Both end accelerations opposite to the pulse (top < 0) take the ramp too: the
  // root, |top|, was a detour up to +|top| and back, 4|top|/j longer for the same
  // velocity change.
  const double top = larger(as, ae);
  const double band = 3 * tolerance::kTravelRelative * sq;
  const double root = std::sqrt(p2 > 0 ? p2 : 0.0);
  // (Or the ramp ends within the caller's velocity tolerance: |j Δv - ramp_j| is j
  // times what the ramp misses v_e by.)
  const bool ramp_within_tolerance = std::fabs(dvj - ramp_j) <= v_tolerance * j;
  double peak = p2 > top * top + band && !ramp_within_tolerance ? root : top;
  const bool held = peak > A;
  if (held) {
    // Never below a start or end acceleration that lies on the limit within
    // rounding: a peak an ulp under a_s gave t[0] = -2e-18, clamped to 0 later, and
    // left a_s - a_max (4e-13, fuzzing) after the pulse, which a following cruise
    // of 1000 s turned into a velocity-limit violation.
    peak = A;
    const double on_limit = A + kOnLimit * (A > 1 ? A : 1);
    if (peak < as && as <= on_limit) peak = as;
    if (peak < ae && ae <= on_limit) peak = ae;
  }
  // A start beyond the limit by less than the tolerance (a = 1.00027e-3 against
  // a_max = 1e-3 where a_min = -1e6 sets the scale) ramps down to the peak: with the
  // ramp up of a negative length, dropped by the profile, the hold ran at a_s
  // instead, and 927 s of it ended 2.5e-4 off the target velocity (fuzzing).
  const double rise = peak - as;
  out.t[0] = std::fabs(rise) * ij;
  out.jerk[0] = rise >= 0 ? s * j : -s * j;
  // The last ramp starts from the acceleration the first one reaches as the phases
  // are integrated (core/integrate.hpp), not from the ideal peak: a ramp from
  // a_s = 960 down to a_min = -1.575 lands 5e-14 off a_min (a rounding of 960's
  // size), and a last ramp computed from a_min then ended a pulse into a cruise at
  // a = -5e-14 instead of 0 (not snapped: 250 ulps of 1.575), which a cruise of
  // 8700 s turned into a velocity 5e-10 beyond its limit (fuzzing: step 2 refused
  // durations the duration set contains). From the reached value the last ramp
  // lands within an ulp or two of its own size, which accumulate_acceleration snaps
  // to a = 0. (s · accumulate_acceleration(a_s, t, s j) is the mirrored value
  // exactly: the snap is symmetric.)
  const double reached = out.t[0] > 0 ? s * accumulate_acceleration(a_s, out.t[0], out.jerk[0]) : as;
  double hold = 0;
  if (held) {
    // The hold runs at the reached acceleration too: it lies off the limit by the
    // rounding of a ramp of a_s's size, 8.8e-12 after a ramp from a_s = -61513 up to
    // a_max = 5.22, and a hold of 0.362 s computed at a_max then carried the
    // velocity 3.2e-12 past v_max, six times the limit tolerance (fuzzing: every
    // cruise at v_max refused, step 2 refused durations the set contains). The
    // ramps change the velocity by (r² - as²)/(2j) + (r² - ae²)/(2j) for the
    // reached r; from a start beyond the limit the first ramps down, by
    // (as² - r²)/(2j). (A reached value snapped to 0, a limit below the rounding
    // of a_s, keeps the ideal peak.)
    const double r = reached > 0 ? reached : peak;
    const double ramps = rise >= 0 ? 2 * r * r - as * as - ae * ae : as * as - ae * ae;
    hold = (dvs - ramps * half_ij) / r;
  }
  out.t[1] = hold > 0 ? hold : 0;
  out.t[2] = (reached - ae) * ij;
  out.jerk[1] = 0;
  out.jerk[2] = -s * j;
  out.duration = out.t[0] + out.t[1] + out.t[2];
  out.displacement = 0;
}

void velocity_pulse(double a_s, double v_s, double a_e, double v_e, double a_max, double a_min, double j,
                    Pulse& out, double v_tolerance) noexcept {
  velocity_pulse_shape(a_s, v_s, a_e, v_e, a_max, a_min, j, out, v_tolerance);
  // The three phases integrated with their known jerks ±j, 0, ∓j: the
  // arithmetic of a loop over out.jerk, without its divisions by 6.
  const double j0 = out.jerk[0], j6 = j0 * (1.0 / 6.0), j26 = out.jerk[2] * (1.0 / 6.0);
  const double t0 = out.t[0], t1 = out.t[1], t2 = out.t[2];
  double p = t0 * (v_s + t0 * (0.5 * a_s + t0 * j6));
  double v = v_s + t0 * (a_s + t0 * (0.5 * j0));
  const double a = a_s + t0 * j0;
  p += t1 * (v + t1 * (0.5 * a));
  v += t1 * a;
  p += t2 * (v + t2 * (0.5 * a + t2 * j26));
  out.displacement = p;
}

}  // namespace softmotion::detail
