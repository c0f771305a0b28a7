// softmotion — validation helpers shared by the layers (internal).
#pragma once

#include <cmath>

#include "softmotion/core/limits.hpp"
#include "softmotion/core/magnitude.hpp"
#include "softmotion/core/result.hpp"
#include "softmotion/core/state.hpp"
#include "softmotion/core/tolerance.hpp"
#include "monotone.hpp"

namespace softmotion::detail {

/// Finite and within tolerance::kMaxMagnitude.
Validation check_value(double x, Field f, int axis) noexcept;
/// The three fields of a state; `position` is the field of its position, and
/// the velocity and acceleration fields follow it in the enumeration.
Validation check_state(const State& s, Field position, int axis) noexcept;
/// A start state outside the limits whose brake pre-profile stays within
/// tolerance::kMaxMagnitude (else ErrorOutOfRange on the start value needing it).
Validation check_brake_range(const State& current, const AxisLimits& l, int axis) noexcept;

/// Finite and within tolerance::kMaxMagnitude (false for NaN and ±inf too).
inline bool in_magnitude(double x) noexcept { return std::fabs(x) <= tolerance::kMaxMagnitude; }

/// The common case of the state checks in one pass of comparisons; a false goes
/// to the field-by-field checks that name the field.
inline bool states_plainly_valid(const State& current, const State& target) noexcept {
  return in_magnitude(current.position) && in_magnitude(current.velocity) && in_magnitude(current.acceleration) &&
         in_magnitude(target.position) && in_magnitude(target.velocity) && in_magnitude(target.acceleration);
}

/// The common case of validate(AxisLimits) in one pass of comparisons; a false
/// goes to the field-by-field checks that name the field.
inline bool limits_plainly_valid(const AxisLimits& l) noexcept {
  using tolerance::kMinLimit;
  return in_magnitude(l.max_velocity) && in_magnitude(l.min_velocity) && in_magnitude(l.max_acceleration) &&
         in_magnitude(l.min_acceleration) && in_magnitude(l.max_jerk) && l.max_velocity >= kMinLimit &&
         (l.min_velocity == 0 || l.min_velocity <= -kMinLimit) && l.max_acceleration >= kMinLimit &&
         l.min_acceleration <= -kMinLimit && l.max_jerk >= kMinLimit;
}

/// The excess over the velocity and acceleration limits a target may need: the
/// excess the solver itself accepts (kLimitSolver), not the tests' kLimit, so that
/// a target it would have to exceed a limit by more to reach is refused rather than
/// answered with a failure (the long sweeps: a forward-only axis arriving at v = 0
/// with a = 1.6e-6, which needs a 1.1e-12 dip below v_min = 0).
struct TargetExcess {
  double v, a;
};
inline TargetExcess target_excess(const AxisLimits& l) noexcept {
  // (Not std::fmax, a library call: every caller has validated the limits finite.)
  const double vs = l.max_velocity > -l.min_velocity ? l.max_velocity : -l.min_velocity;
  const double as = l.max_acceleration > -l.min_acceleration ? l.max_acceleration : -l.min_acceleration;
  return TargetExcess{tolerance::scaled(tolerance::kLimitSolver, vs), tolerance::scaled(tolerance::kLimitSolver, as)};
}

/// Target velocity and acceleration inside the limits (within the solver's own
/// excess over them, target_excess), and, when `require_holdable`, holdable: after
/// arriving, the acceleration can return to zero before the velocity crosses a
/// limit (a > 0 needs v + a²/(2j) <= v_max, a < 0 needs v - a²/(2j) >= v_min).
/// Whether the target can be arrived at depends on the start: check_arrival.
/// Inline: the one-axis lanes ask only whether it is ok(), and inlined that is a
/// few compares.
inline Validation check_target_kinematics(double vf, double af, const AxisLimits& l, int axis,
                                          bool require_holdable = false) noexcept {
  const TargetExcess excess = target_excess(l);
  const double tv = excess.v, ta = excess.a;
  if (vf > l.max_velocity + tv) return Validation{Result::ErrorTargetOutsideLimits, Field::TargetVelocity, axis, vf, l.max_velocity};
  if (vf < l.min_velocity - tv) return Validation{Result::ErrorTargetOutsideLimits, Field::TargetVelocity, axis, vf, l.min_velocity};
  if (af > l.max_acceleration + ta) {
    return Validation{Result::ErrorTargetOutsideLimits, Field::TargetAcceleration, axis, af, l.max_acceleration};
  }
  if (af < l.min_acceleration - ta) {
    return Validation{Result::ErrorTargetOutsideLimits, Field::TargetAcceleration, axis, af, l.min_acceleration};
  }
  if (require_holdable) {
    const ArrivalLevels t = arrival_levels(vf, af, l.max_jerk);
    if (af > 0 && t.falling > l.max_velocity + tv) {
      return Validation{Result::ErrorTargetUnholdable, Field::TargetAcceleration, axis, af, l.max_velocity};
    }
    if (af < 0 && t.rising < l.min_velocity - tv) {
      return Validation{Result::ErrorTargetUnholdable, Field::TargetAcceleration, axis, af, l.min_velocity};
    }
  }
  return Validation{};
}

/// True when the target (vf, af) can be arrived at from a state at a = 0 inside
/// the limits (problem.hpp, approachable_from_rest, with the excess validate()
/// allows). Every start inside the admissible set reaches such a target; any other
/// one only from some starts (check_arrival).
inline bool approachable_from_rest(double vf, double af, const AxisLimits& l) noexcept {
  return approachable_from_rest(vf, af, l.max_velocity, l.min_velocity, l.max_jerk, target_excess(l).v);
}

/// Whether the target (vf, af) can be arrived at from the state (v0, a0) without
/// crossing a velocity limit (docs/math/reachability.md §3), for a start inside the
/// admissible set (after the brake). A target approachable from rest always can. One
/// with a < 0 and v + a²/(2j) above v_max can only be arrived at by a motion whose
/// acceleration stays negative all the way; along it both arrival levels only
/// decrease, so the start needs a0 < 0 and levels at least the target's (the mirror
/// for a > 0 below v_min), which is also enough. ErrorTargetUnreachable names the
/// target acceleration and the velocity limit; `needed` and `available` are the
/// level the start must have and the one it has.
inline Validation check_arrival(double v0, double a0, double vf, double af, const AxisLimits& l, int axis) noexcept {
  if (approachable_from_rest(vf, af, l)) return Validation{};
  const int sign = af < 0 ? -1 : 1;
  const ArrivalLevels s = arrival_levels(v0, a0, l.max_jerk), t = arrival_levels(vf, af, l.max_jerk);
  const double eps =
      tolerance::kArrivalRounding * (std::fabs(v0) + std::fabs(vf) + (s.falling - s.rising) + (t.falling - t.rising));
  const int failure = monotone_arrival_failure(v0, a0, vf, af, l.max_jerk, sign, eps);
  if (failure == 0) return Validation{};
  Validation v{Result::ErrorTargetUnreachable, Field::TargetAcceleration, axis, af,
               sign < 0 ? l.max_velocity : l.min_velocity};
  // The approach-side level (falling for a target decelerating from above) or the other one.
  const bool falling = (failure == 1) == (sign < 0);
  v.needed = falling ? t.falling : t.rising;
  v.available = falling ? s.falling : s.rising;
  return v;
}

/// True when `current` lies inside the limits but outside the admissible set (every
/// continuation crosses a velocity limit) and a motion keeping its acceleration's
/// sign reaches (vf, af) inside the limits first (docs/math/reachability.md §3):
/// prepare() then plans without the brake.
bool doomed_start_arrives(const State& current, double vf, double af, const AxisLimits& l) noexcept;

/// check_arrival from `current`, or from where its brake leaves it when it lies
/// outside the admissible set and needs the brake (the one prepare() starts with).
Validation check_arrival_from(const State& current, double vf, double af, const AxisLimits& l, int axis) noexcept;

/// The target part of validate() for a target that needs no start-aware test,
/// for finite vf and af, in one pass of comparisons joined by `&` (the branches on
/// the sign of af were mispredicted from one problem to the next): inside the
/// limits and approachable from rest (approachable_from_rest), and holdable when
/// `require_holdable`. With a >= 0 the upper approach bound is v <= v_max itself,
/// with a <= 0 the lower one; the holdability bounds are the same ones with the
/// roles of the signs swapped, so with it both bounds take the full ramp.
inline bool target_kinematics_ok(double vf, double af, const AxisLimits& l, bool require_holdable = false) noexcept {
  const TargetExcess excess = target_excess(l);
  const double tv = excess.v, ta = excess.a;
  const double ramp = af * af / (2 * l.max_jerk);
  const double up = require_holdable ? ramp : if_greater(0.0, af, ramp, 0.0);    // a < 0: the approach from above
  const double down = require_holdable ? ramp : if_greater(af, 0.0, ramp, 0.0);  // a > 0: the approach from below
  return (af <= l.max_acceleration + ta) & (af >= l.min_acceleration - ta) & (vf + up <= l.max_velocity + tv) &
         (vf - down >= l.min_velocity - tv);
}

}  // namespace softmotion::detail
