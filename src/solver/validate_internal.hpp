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
/// Target velocity and acceleration inside the limits and reachable.
Validation check_target_kinematics(double vf, double af, const AxisLimits& l, int axis) noexcept;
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

}  // namespace softmotion::detail
