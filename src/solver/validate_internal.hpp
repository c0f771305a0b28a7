// softmotion — validation helpers shared by the layers (internal).
#pragma once

#include <cmath>

#include "softmotion/core/limits.hpp"
#include "softmotion/core/result.hpp"
#include "softmotion/core/state.hpp"
#include "softmotion/core/tolerance.hpp"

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

/// Target velocity and acceleration inside the limits and reachable. Inline: the
/// one-axis lanes ask only whether it is ok(), and inlined that is a few compares.
inline Validation check_target_kinematics(double vf, double af, const AxisLimits& l, int axis) noexcept {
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
  // Arriving with a < 0 means the velocity was higher just before: at least
  // vf + af²/(2j) (the fastest approach, a jerk ramp from a = 0). Mirror for a > 0.
  const double ramp = af * af / (2 * l.max_jerk);
  if (af < 0 && vf + ramp > l.max_velocity + tv) {
    return Validation{Result::ErrorTargetUnreachable, Field::TargetAcceleration, axis, af, l.max_velocity};
  }
  if (af > 0 && vf - ramp < l.min_velocity - tv) {
    return Validation{Result::ErrorTargetUnreachable, Field::TargetAcceleration, axis, af, l.min_velocity};
  }
  // And after arriving, the acceleration must be able to return to zero inside the
  // limits (the target must not be doomed): with a > 0 the velocity still rises by
  // a²/(2j) at least. Otherwise every continuation crosses a limit.
  if (af > 0 && vf + ramp > l.max_velocity + tv) {
    return Validation{Result::ErrorTargetUnholdable, Field::TargetAcceleration, axis, af, l.max_velocity};
  }
  if (af < 0 && vf - ramp < l.min_velocity - tv) {
    return Validation{Result::ErrorTargetUnholdable, Field::TargetAcceleration, axis, af, l.min_velocity};
  }
  return Validation{};
}

/// check_target_kinematics(vf, af, l, axis).ok() for finite vf and af, in one pass
/// of comparisons joined by `&` (the branches on the sign of af were mispredicted
/// from one problem to the next). Its four reachability tests reduce to two: for
/// af != 0 both vf + ramp <= v_max + tv and vf - ramp >= v_min - tv are asked (one
/// as the approach, the other as the return to a = 0), and for af = 0 these are the
/// velocity bounds themselves, which they imply for every af (ramp >= 0).
inline bool target_kinematics_ok(double vf, double af, const AxisLimits& l) noexcept {
  const TargetExcess excess = target_excess(l);
  const double tv = excess.v, ta = excess.a;
  const double ramp = af * af / (2 * l.max_jerk);
  return (af <= l.max_acceleration + ta) & (af >= l.min_acceleration - ta) & (vf + ramp <= l.max_velocity + tv) &
         (vf - ramp >= l.min_velocity - tv);
}

}  // namespace softmotion::detail
