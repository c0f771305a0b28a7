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

// The state after the phases so far, integrated exactly as Profile::append will
// integrate them (softmotion::integrate, which snaps an acceleration that is zero
// within rounding to 0, a merged phase in one step). Every later phase is planned
// from this state, and the solver plans the rest of the motion from the last one,
// so it must be bit-identical to the profile's. Fuzzing found a brake that ended at
// a = 0 up to an unsnapped residual, followed by a cruise of 1.2e6 s (the end
// position 5e-6 off), and a hold of 15 s planned from a ramp's unsnapped end that
// then left the profile's velocity 4.5e-10 beyond v_min.
void settle(Brake& b) noexcept {
  State s{0.0, b.v0, b.a0};
  for (int i = 0; i < b.n; ++i) s = integrate(s, b.t[i], b.jerk[i]);
  b.p = s.position;
  b.v = s.velocity;
  b.a = s.acceleration;
}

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
  b.duration += t;
  settle(b);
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
    // The hold from the state the ramp really reached: from a = -2.3e5 at a jerk
    // of 1e9 it ends 1.5e-11 off a_min, and a hold of 15 s planned for a_min exactly
    // then ends 2.2e-10 beyond v_max, outside the admissible set (fuzzing).
    const double v1 = s * b.v, a1 = s * b.a;
    push(b, (v1 - l.v_max) / (-a1), 0.0);
    return;
  }
  // The corner (v_max, 0): asked for, or the only entry when the velocity range is
  // narrower than a_min²/(2j). Each later phase starts from the state the ramp
  // before it really reached, as above.
  const double peak = -std::sqrt(j * (c - l.v_max));
  if (peak >= l.a_min) {
    push(b, (a - peak) / j, -s * j);
    push(b, -(s * b.a) / j, s * j);
  } else {
    push(b, (a - l.a_min) / j, -s * j);
    const double v1 = s * b.v, a1 = s * b.a;
    // v1 + a1 t_hold - a1²/(2j) = v_max: the hold, then the ramp back to a = 0.
    push(b, (v1 - a1 * a1 / (2 * j) - l.v_max) / (-a1), 0.0);
    push(b, -(s * b.a) / j, s * j);
  }
}

}  // namespace

bool compute_brake(double v0, double a0, const Lim& l, const Tolerances& tol, Brake& out, BrakeKind kind) noexcept {
  out = Brake{};
  out.v0 = out.v = v0;
  out.a0 = out.a = a0;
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
  return in_admissible_set(out.v, out.a, l, tol);
}

}  // namespace softmotion::detail
