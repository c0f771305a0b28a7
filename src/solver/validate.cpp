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

namespace {
// The tolerances the brake of `current` is computed with (those of prepare(): the
// limits' excess widened for the start; the position tolerance is not used).
Tolerances start_tolerances(const State& current, const AxisLimits& L) noexcept {
  Tolerances tol = make_tolerances(with_limits(L), std::fabs(current.position));
  widen_for_start(tol, current.velocity, current.acceleration, L.max_jerk);
  return tol;
}
}  // namespace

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
  const Tolerances tol = start_tolerances(current, L);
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

bool doomed_start_arrives(const State& current, double vf, double af, const AxisLimits& L) noexcept {
  // Inside the limits (their solver excess) but outside the admissible set: every
  // continuation crosses a velocity limit, and one that keeps its acceleration's
  // sign reaches the target within them first when the levels allow it.
  const TargetExcess e = target_excess(L);
  const double v0 = current.velocity, a0 = current.acceleration;
  if (v0 > L.max_velocity + e.v || v0 < L.min_velocity - e.v || a0 > L.max_acceleration + e.a ||
      a0 < L.min_acceleration - e.a) {
    return false;
  }
  const ArrivalLevels s = arrival_levels(v0, a0, L.max_jerk);
  const int sign = s.rising < L.min_velocity - e.v && a0 < 0 ? -1 : (s.falling > L.max_velocity + e.v && a0 > 0 ? 1 : 0);
  if (sign == 0) return false;
  const ArrivalLevels t = arrival_levels(vf, af, L.max_jerk);
  const double eps =
      tolerance::kArrivalRounding * (std::fabs(v0) + std::fabs(vf) + (s.falling - s.rising) + (t.falling - t.rising));
  return monotone_arrival_failure(v0, a0, vf, af, L.max_jerk, sign, eps) == 0;
}

Validation check_arrival_from(const State& current, double vf, double af, const AxisLimits& L, int axis) noexcept {
  if (approachable_from_rest(vf, af, L)) return Validation{};  // the common case, at once
  // A start outside the admissible set brakes first, unless it reaches the target
  // without (doomed_start_arrives): the arrival is decided from where the brake
  // leaves it, as prepare() plans it.
  const Lim l = lim_of(L);
  double v0 = current.velocity, a0 = current.acceleration;
  if (!in_admissible_set(v0, a0, l, Tolerances{}) && !doomed_start_arrives(current, vf, af, L)) {
    Brake b;
    if (compute_brake(v0, a0, l, start_tolerances(current, L), b)) {
      v0 = b.v;
      a0 = b.a;
    }
  }
  return check_arrival(v0, a0, vf, af, L, axis);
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
  v = detail::check_target_kinematics(p.target.velocity, p.target.acceleration, p.limits, axis,
                                      p.require_holdable_target);
  if (!v.ok()) return v;
  v = detail::check_brake_range(p.current, p.limits, axis);
  if (!v.ok()) return v;
  return detail::check_arrival_from(p.current, p.target.velocity, p.target.acceleration, p.limits, axis);
}

}  // namespace softmotion
