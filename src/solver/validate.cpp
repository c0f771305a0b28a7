// softmotion — input validation (STYLE.md §3.4): never clamp, report the field and the axis.
#include <cmath>

#include "brake.hpp"
#include "softmotion/core/tolerance.hpp"
#include "softmotion/solver/solver.hpp"
#include "validate_internal.hpp"

namespace softmotion {

namespace detail {

Validation check_value(double x, Field f, int axis) noexcept {
  if (!std::isfinite(x)) return Validation{Result::ErrorNotFinite, f, axis, x, 0.0};
  if (std::fabs(x) > tolerance::kMaxMagnitude) {
    return Validation{Result::ErrorOutOfRange, f, axis, x, tolerance::kMaxMagnitude};
  }
  return Validation{};
}

Validation check_state(const State& s, Field position, int axis) noexcept {
  const Field fv = static_cast<Field>(static_cast<int>(position) + 1);
  const Field fa = static_cast<Field>(static_cast<int>(position) + 2);
  Validation v = check_value(s.position, position, axis);
  if (!v.ok()) return v;
  v = check_value(s.velocity, fv, axis);
  if (!v.ok()) return v;
  return check_value(s.acceleration, fa, axis);
}

Validation check_target_kinematics(double vf, double af, const AxisLimits& l, int axis) noexcept {
  // The excess the solver itself accepts (kLimitSolver), not the tests' kLimit: a
  // target it would have to exceed a limit by more to reach is refused here rather
  // than answered with a failure (the long sweeps: a forward-only axis arriving at
  // v = 0 with a = 1.6e-6, which needs a 1.1e-12 dip below v_min = 0).
  // (Not std::fmax, a library call: every caller has validated the limits finite.)
  const double vs = l.max_velocity > -l.min_velocity ? l.max_velocity : -l.min_velocity;
  const double as = l.max_acceleration > -l.min_acceleration ? l.max_acceleration : -l.min_acceleration;
  const double tv = tolerance::scaled(tolerance::kLimitSolver, vs);
  const double ta = tolerance::scaled(tolerance::kLimitSolver, as);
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

Validation check_brake_range(const State& current, const AxisLimits& L, int axis) noexcept {
  // A start state outside the limits is valid input: the profile brakes first
  // (ALGORITHM.md §5). But with a tiny jerk limit and a large excess acceleration
  // (fuzzing found a0 = 1.9e6 with j_max = 0.63) the brake alone lasts 1e11 s and
  // travels 1e23 units: no double-precision profile meets the end-state tolerances
  // out there, and the solver used to return such a profile as Finished, ending
  // 1e31 away from the target. Refuse it as out of range instead (the report
  // names the start value that needs the brake; describe() explains).
  const Lim l = lim_of(L);
  // Every tolerance is >= 0, so a state admissible without them is admissible with
  // them: the common case (a start within the limits) skips the tolerances.
  if (in_admissible_set(current.velocity, current.acceleration, l, Tolerances{})) return Validation{};
  Problem1 q;
  q.v_max = l.v_max;
  q.v_min = l.v_min;
  q.a_max = l.a_max;
  q.a_min = l.a_min;
  q.j = l.j;
  Tolerances tol = make_tolerances(q, std::fabs(current.position));
  widen_for_start(tol, current.velocity, current.acceleration, q.j);
  if (in_admissible_set(current.velocity, current.acceleration, l, tol)) return Validation{};  // no brake
  // While the acceleration returns toward zero the velocity moves on by a0²/(2 j):
  // beyond kMaxMagnitude nothing after it is representable either.
  const bool excursion = current.acceleration * current.acceleration / (2 * l.j) > tolerance::kMaxMagnitude;
  Brake b;
  // (Otherwise a brake that cannot be computed is the solver's ErrorNoSolution, not a range error.)
  if (!excursion &&
      (!compute_brake(current.velocity, current.acceleration, l, tol, b) ||
       (std::fabs(b.p) <= tolerance::kMaxMagnitude && std::fabs(current.position + b.p) <= tolerance::kMaxMagnitude))) {
    return Validation{};
  }
  const bool acceleration_outside = current.acceleration > l.a_max + tol.a_limit || current.acceleration < l.a_min - tol.a_limit;
  return acceleration_outside
             ? Validation{Result::ErrorOutOfRange, Field::CurrentAcceleration, axis, current.acceleration, tolerance::kMaxMagnitude}
             : Validation{Result::ErrorOutOfRange, Field::CurrentVelocity, axis, current.velocity, tolerance::kMaxMagnitude};
}

}  // namespace detail

Validation validate(const AxisLimits& l, int axis) noexcept {
  if (detail::limits_plainly_valid(l)) return Validation{};
  const double values[5] = {l.max_velocity, l.min_velocity, l.max_acceleration, l.min_acceleration, l.max_jerk};
  const Field fields[5] = {Field::MaxVelocity, Field::MinVelocity, Field::MaxAcceleration, Field::MinAcceleration,
                           Field::MaxJerk};
  for (int i = 0; i < 5; ++i) {
    const Validation v = detail::check_value(values[i], fields[i], axis);
    if (!v.ok()) return v;
  }
  if (!(l.max_velocity > 0)) return Validation{Result::ErrorInvalidLimit, Field::MaxVelocity, axis, l.max_velocity, 0.0};
  if (!(l.min_velocity <= 0)) return Validation{Result::ErrorInvalidLimit, Field::MinVelocity, axis, l.min_velocity, 0.0};
  if (!(l.max_acceleration > 0)) {
    return Validation{Result::ErrorInvalidLimit, Field::MaxAcceleration, axis, l.max_acceleration, 0.0};
  }
  if (!(l.min_acceleration < 0)) {
    return Validation{Result::ErrorInvalidLimit, Field::MinAcceleration, axis, l.min_acceleration, 0.0};
  }
  if (!(l.max_jerk > 0)) return Validation{Result::ErrorInvalidLimit, Field::MaxJerk, axis, l.max_jerk, 0.0};
  for (int i = 0; i < 5; ++i) {
    // Nonzero limits below kMinLimit (tolerance.hpp): out of range, not a sign error.
    if (values[i] != 0 && std::fabs(values[i]) < tolerance::kMinLimit) {
      return Validation{Result::ErrorOutOfRange, fields[i], axis, values[i], tolerance::kMinLimit};
    }
  }
  return Validation{};
}

Validation validate(const AxisProblem& p, int axis) noexcept {
  Validation v;
  if (!detail::states_plainly_valid(p.current, p.target)) {
    v = detail::check_state(p.current, Field::CurrentPosition, axis);
    if (!v.ok()) return v;
    v = detail::check_state(p.target, Field::TargetPosition, axis);
    if (!v.ok()) return v;
  }
  v = validate(p.limits, axis);
  if (!v.ok()) return v;
  v = detail::check_target_kinematics(p.target.velocity, p.target.acceleration, p.limits, axis);
  if (!v.ok()) return v;
  return detail::check_brake_range(p.current, p.limits, axis);
}

}  // namespace softmotion
