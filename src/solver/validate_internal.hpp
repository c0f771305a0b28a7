// softmotion — validation helpers shared by the layers (internal).
#pragma once

#include "softmotion/core/limits.hpp"
#include "softmotion/core/result.hpp"
#include "softmotion/core/state.hpp"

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

}  // namespace softmotion::detail
