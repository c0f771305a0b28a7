// softmotion — brake pre-profile (ALGORITHM.md §5, docs/math/brake.md).
//
// Along a phase of jerk -j the quantity c = v + a²/(2j) is constant: it is the
// velocity the axis will peak at. A state with c > v_max ("doomed high") can
// only enter the admissible set S on the falling branch, at the first
// acceleration α <= 0 where v = c - α²/(2j) <= v_max, i.e. α = -sqrt(2j(c - v_max)),
// provided that α >= a_min and the state there is not doomed low
// (α² <= j(c - v_min), i.e. c <= 2 v_max - v_min). Otherwise the brake reaches a_min
// and holds it until v = v_max. When the velocity range is narrower than
// a_min²/(2j) even that state is doomed low, and the brake instead ends at the
// corner (v_max, 0) with -j, [hold a_min], +j. Doomed-low states are the mirror image.
//
// The corner variant (BrakeKind::Corner) always ends at (v_max, 0) when it can:
// the axis then continues at the new limit instead of dipping below it, which is
// what a controller wants when its velocity limit was lowered under a moving axis.
// The solver computes both and keeps the one with the shorter total motion.
#include "brake.hpp"

#include <cmath>

#include "softmotion/core/integrate.hpp"

namespace softmotion::detail {

namespace {

void push(Brake& b, double t, double jk) noexcept {
  // Once overflowed (n = kMax + 1) stay so: brake_high pushes up to three phases
  // in one step, and reading jerk[n - 1] then overran the array (UBSan, fuzzing:
  // a0 = 5.8e6 with a_max = 9.4 and j_max = 1e9).
  if (!(t > 0) || b.n > Brake::kMax) return;
  if (b.n > 0 && b.jerk[b.n - 1] == jk) {
    b.t[b.n - 1] += t;
  } else if (b.n < Brake::kMax) {
    b.t[b.n] = t;
    b.jerk[b.n] = jk;
    ++b.n;
  } else {
    b.n = Brake::kMax + 1;  // overflow marker, rejected by the caller
    return;
  }
  b.p += t * (b.v + t * (0.5 * b.a + t * (jk / 6.0)));
  b.v += t * (b.a + t * (0.5 * jk));
  b.a += t * jk;
  b.duration += t;
}

bool doomed_high(double v, double a, const Lim& l, const Tolerances& tol) noexcept {
  return v > l.v_max + tol.v_limit || (a > 0 && v + a * a / (2 * l.j) > l.v_max + tol.v_limit);
}

// Brake a doomed-high state (a >= a_min); `s` = +1, or -1 when working on the mirrored problem.
void brake_high(Brake& b, const Lim& l, double s, BrakeKind kind) noexcept {
  // In the mirrored problem the state is (-v, -a).
  const double v = s * b.v, a = s * b.a;
  const double j = l.j;
  const double c = v + a * a / (2 * j);
  const double entry = -std::sqrt(2 * j * (c - l.v_max));
  // The corner variant ends exactly at (v_max, 0) when the ramp back to a = 0 can
  // still start late enough: its peak deceleration is at least the current one.
  const bool corner = kind == BrakeKind::Corner && -std::sqrt(j * (c - l.v_max)) <= a;
  if (corner) {
    // fall through to the corner construction below
  } else if (entry >= l.a_min) {
    if (c <= 2 * l.v_max - l.v_min) {
      push(b, (a - entry) / j, -s * j);
      return;
    }
  } else if (l.v_max - l.v_min >= l.a_min * l.a_min / (2 * j)) {
    push(b, (a - l.a_min) / j, -s * j);
    const double v1 = c - l.a_min * l.a_min / (2 * j);
    push(b, (v1 - l.v_max) / (-l.a_min), 0.0);
    return;
  }
  // The corner (v_max, 0): asked for, or the only entry when the velocity range is
  // narrower than a_min²/(2j).
  const double peak = -std::sqrt(j * (c - l.v_max));
  if (peak >= l.a_min) {
    push(b, (a - peak) / j, -s * j);
    push(b, -peak / j, s * j);
  } else {
    push(b, (a - l.a_min) / j, -s * j);
    push(b, (c - l.a_min * l.a_min / j - l.v_max) / (-l.a_min), 0.0);
    push(b, -l.a_min / j, s * j);
  }
}

// The state after the brake, integrated exactly as Profile::append will integrate
// the same phases (softmotion::integrate, which snaps an acceleration that is zero
// within rounding to 0). The solver plans the rest of the motion from this state,
// so it must be bit-identical to the profile's: push() keeps the unsnapped
// residual (up to ~1e-10 after a ramp from 1e4) and integrates merged phases in
// two steps. Fuzzing found a brake that ended at a = 0 up to that residual,
// followed by a cruise of 1.2e6 s: the velocity difference it left, carried over
// the cruise, put the end position 5e-6 off the target.
void settle(Brake& b, double v0, double a0) noexcept {
  State s{0.0, v0, a0};
  for (int i = 0; i < b.n; ++i) s = integrate(s, b.t[i], b.jerk[i]);
  b.p = s.position;
  b.v = s.velocity;
  b.a = s.acceleration;
}

}  // namespace

bool compute_brake(double v0, double a0, const Lim& l, const Tolerances& tol, Brake& out, BrakeKind kind) noexcept {
  out = Brake{};
  out.v = v0;
  out.a = a0;
  if (in_admissible_set(v0, a0, l, tol)) return true;  // the common case: no brake
  const Lim mirrored = l.negated();
  for (int step = 0; step < 4; ++step) {
    if (in_admissible_set(out.v, out.a, l, tol)) break;
    if (out.n > Brake::kMax) return false;
    const bool high = doomed_high(out.v, out.a, l, tol);
    const bool low = doomed_high(-out.v, -out.a, mirrored, tol);
    if (out.a > l.a_max + tol.a_limit && !low) {
      if (high) {
        brake_high(out, l, 1.0, kind);
      } else {
        push(out, (out.a - l.a_max) / l.j, -l.j);
      }
    } else if (out.a < l.a_min - tol.a_limit && !high) {
      if (low) {
        brake_high(out, mirrored, -1.0, kind);
      } else {
        push(out, (l.a_min - out.a) / l.j, l.j);
      }
    } else if (out.a > l.a_max + tol.a_limit) {  // too much acceleration while too slow: ramp down first
      push(out, (out.a - l.a_max) / l.j, -l.j);
    } else if (out.a < l.a_min - tol.a_limit) {
      push(out, (l.a_min - out.a) / l.j, l.j);
    } else if (high) {
      brake_high(out, l, 1.0, kind);
    } else {
      brake_high(out, mirrored, -1.0, kind);
    }
  }
  if (out.n > Brake::kMax) return false;
  settle(out, v0, a0);
  return in_admissible_set(out.v, out.a, l, tol);
}

}  // namespace softmotion::detail
