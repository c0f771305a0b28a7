// softmotion — checking a pose input (STYLE.md §3.4): every value finite and in
// range, unit quaternions, positive limits, targets inside the limits. Never
// allocates; the report names the field and the axis (describe() makes the text).
#pragma once

#include <cmath>

#include "softmotion/core/result.hpp"
#include "softmotion/core/tolerance.hpp"
#include "softmotion/pose/pose_types.hpp"
#include "softmotion/solver/solver.hpp"

namespace softmotion {

namespace detail {

/// Finite and within tolerance::kMaxMagnitude, per component.
inline Validation check_vector(const Eigen::Vector3d& v, Field field) noexcept {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v[i])) return Validation{Result::ErrorNotFinite, field, i, v[i], 0.0};
    if (std::fabs(v[i]) > tolerance::kMaxMagnitude) {
      return Validation{Result::ErrorOutOfRange, field, i, v[i], tolerance::kMaxMagnitude};
    }
  }
  return Validation{};
}

/// Finite components (axis = index in w, x, y, z order) and | |q| - 1 | <= kQuaternionNorm.
inline Validation check_quaternion(const Eigen::Quaterniond& q, Field field) noexcept {
  const double c[4] = {q.w(), q.x(), q.y(), q.z()};
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(c[i])) return Validation{Result::ErrorNotFinite, field, i, c[i], 0.0};
  }
  const double n = q.norm();
  if (!(std::fabs(n - 1.0) <= tolerance::kQuaternionNorm)) {
    return Validation{Result::ErrorNonUnitQuaternion, field, -1, n, tolerance::kQuaternionNorm};
  }
  return Validation{};
}

/// A limit that must be finite and > 0, within [kMinLimit, kMaxMagnitude].
inline Validation check_limit(double x, Field field, int axis = -1) noexcept {
  if (std::isnan(x) || (std::isinf(x) && x < 0)) return Validation{Result::ErrorNotFinite, field, axis, x, 0.0};
  if (!(x > 0)) return Validation{Result::ErrorInvalidLimit, field, axis, x, 0.0};
  if (std::isinf(x)) return Validation{Result::ErrorNotFinite, field, axis, x, 0.0};
  if (x > tolerance::kMaxMagnitude) return Validation{Result::ErrorOutOfRange, field, axis, x, tolerance::kMaxMagnitude};
  // Below kMinLimit, as the 1-D layer rejects it (validate(AxisLimits)): fuzz_pose found
  // an angular jerk limit of 4.9e-324 accepted here, whose rotation-vector budget is 0,
  // so the chart problem was invalid and plan_pose_path answered ErrorInvalidLimit naming
  // a chart axis ("max_velocity[3]") instead of the pose field.
  if (x < tolerance::kMinLimit) return Validation{Result::ErrorOutOfRange, field, axis, x, tolerance::kMinLimit};
  return Validation{};
}

/// The quaternion made exactly unit (it is within kQuaternionNorm of unit after validation).
inline Eigen::Quaterniond unit(const Eigen::Quaterniond& q) noexcept { return q.normalized(); }

}  // namespace detail

/// Check a pose input. Position control checks the target pose; velocity control
/// ignores it. The current twist and twist rate may exceed the limits (the motion
/// then brakes into them); the target twist and twist rate must be within them:
/// |ω| <= max_angular_velocity, |α| <= max_angular_acceleration, each linear
/// component within its per-axis limit (and reachable and holdable like a one-axis
/// target, see AxisProblem), the linear norms within the norm limits.
[[nodiscard]] inline Validation validate(const PoseInput& in) noexcept {
  using detail::check_limit;
  using detail::check_vector;
  if (static_cast<int>(in.control_interface) < 0 || static_cast<int>(in.control_interface) > 1) {
    return Validation{Result::ErrorInvalidOption, Field::ControlInterface, -1, static_cast<double>(in.control_interface), 0.0};
  }
  if (static_cast<int>(in.synchronization) < 0 || static_cast<int>(in.synchronization) > 1) {
    return Validation{Result::ErrorInvalidOption, Field::PoseSynchronization, -1, static_cast<double>(in.synchronization),
                      0.0};
  }
  if (!std::isfinite(in.minimum_duration) || in.minimum_duration < 0 || in.minimum_duration > tolerance::kMaxDuration) {
    return Validation{Result::ErrorInvalidDuration, Field::MinimumDuration, -1, in.minimum_duration,
                      tolerance::kMaxDuration};
  }
  const PoseLimits& l = in.limits;
  {
    const double a[3] = {l.max_angular_velocity, l.max_angular_acceleration, l.max_angular_jerk};
    const Field f[3] = {Field::AngularMaxVelocity, Field::AngularMaxAcceleration, Field::AngularMaxJerk};
    for (int k = 0; k < 3; ++k) {
      if (const Validation v = check_limit(a[k], f[k]); !v.ok()) return v;
    }
  }
  const bool norm = l.linear_norm_limits.has_value();
  if (norm) {
    const NormLimits& nl = *l.linear_norm_limits;
    const double a[3] = {nl.max_velocity, nl.max_acceleration, nl.max_jerk};
    const Field f[3] = {Field::LinearNormMaxVelocity, Field::LinearNormMaxAcceleration, Field::LinearNormMaxJerk};
    for (int k = 0; k < 3; ++k) {
      if (const Validation v = check_limit(a[k], f[k]); !v.ok()) return v;
    }
  }
  {
    const Eigen::Vector3d* a[3] = {&l.max_linear_velocity, &l.max_linear_acceleration, &l.max_linear_jerk};
    const Field f[3] = {Field::LinearMaxVelocity, Field::LinearMaxAcceleration, Field::LinearMaxJerk};
    for (int k = 0; k < 3; ++k) {
      for (int i = 0; i < 3; ++i) {
        const double x = (*a[k])[i];
        if (norm && std::isinf(x) && x > 0) continue;  // only the norm limits this axis
        if (std::isinf(x) && x > 0) return Validation{Result::ErrorInvalidLimit, f[k], i, x, 0.0};
        if (const Validation v = check_limit(x, f[k], i); !v.ok()) return v;
      }
    }
  }
  const bool position = in.control_interface == ControlInterface::Position;
  const Validation checks[] = {
      check_vector(in.current_pose.position, Field::CurrentPosePosition),
      detail::check_quaternion(in.current_pose.orientation, Field::CurrentOrientation),
      check_vector(in.current_twist.linear, Field::CurrentTwistLinear),
      check_vector(in.current_twist.angular, Field::CurrentTwistAngular),
      check_vector(in.current_twist_rate.linear, Field::CurrentTwistRateLinear),
      check_vector(in.current_twist_rate.angular, Field::CurrentTwistRateAngular),
      position ? check_vector(in.target_pose.position, Field::TargetPosePosition) : Validation{},
      position ? detail::check_quaternion(in.target_pose.orientation, Field::TargetOrientation) : Validation{},
      check_vector(in.target_twist.linear, Field::TargetTwistLinear),
      check_vector(in.target_twist.angular, Field::TargetTwistAngular),
      check_vector(in.target_twist_rate.linear, Field::TargetTwistRateLinear),
      check_vector(in.target_twist_rate.angular, Field::TargetTwistRateAngular),
  };
  for (const Validation& v : checks) {
    if (!v.ok()) return v;
  }
  // Targets inside the limits (norms, then each linear axis as the solver sees it).
  const double w = in.target_twist.angular.norm(), a = in.target_twist_rate.angular.norm();
  if (w > l.max_angular_velocity) {
    return Validation{Result::ErrorTargetOutsideLimits, Field::TargetTwistAngular, -1, w, l.max_angular_velocity};
  }
  if (a > l.max_angular_acceleration) {
    return Validation{Result::ErrorTargetOutsideLimits, Field::TargetTwistRateAngular, -1, a,
                      l.max_angular_acceleration};
  }
  // Reachable and holdable, as validate(AxisProblem) requires of a 1-D target
  // (ALGORITHM.md §5; src/solver/validate.cpp, check_target_kinematics), along the
  // direction û of α_f: |d(α·û)/dt| <= |dα/dt| <= J, so α·û was still >= |α_f| - Jτ a
  // time τ before the end, and ω·û then lay |α_f|²/(2J) below ω_f·û (the integral over
  // τ in [0, |α_f|/J]); after the end it rises by as much before α can return to zero.
  // |ω| >= |ω·û| would cross max_angular_velocity either way. Such targets were planned
  // (fuzz_pose: α_f = 20 rad/s² at a jerk of 0.19 rad/s³ needs 1052 rad/s against
  // 0.32): only with per-coordinate velocity limits thousands of times the budget,
  // uncertified, over motions of 4000 s whose chart coordinates travel 1e7 rad, and
  // whose end twist rate then missed the target by the rounding of that travel.
  if (a > 0) {
    const double ramp = a * a / (2 * l.max_angular_jerk);
    const double along = in.target_twist.angular.dot(in.target_twist_rate.angular) / a;
    const double tw = tolerance::scaled(tolerance::kLimitSolver, l.max_angular_velocity);
    if (ramp - along > l.max_angular_velocity + tw) {
      return Validation{Result::ErrorTargetUnreachable, Field::TargetTwistRateAngular, -1, a, l.max_angular_velocity};
    }
    if (ramp + along > l.max_angular_velocity + tw) {
      return Validation{Result::ErrorTargetUnholdable, Field::TargetTwistRateAngular, -1, a, l.max_angular_velocity};
    }
  }
  if (norm) {
    const double v = in.target_twist.linear.norm(), la = in.target_twist_rate.linear.norm();
    if (v > l.linear_norm_limits->max_velocity) {
      return Validation{Result::ErrorTargetOutsideLimits, Field::TargetTwistLinear, -1, v,
                        l.linear_norm_limits->max_velocity};
    }
    if (la > l.linear_norm_limits->max_acceleration) {
      return Validation{Result::ErrorTargetOutsideLimits, Field::TargetTwistRateLinear, -1, la,
                        l.linear_norm_limits->max_acceleration};
    }
  }
  for (int i = 0; i < 3; ++i) {
    AxisProblem p;
    p.current = State{0.0, in.current_twist.linear[i], in.current_twist_rate.linear[i]};
    p.target = State{0.0, in.target_twist.linear[i], in.target_twist_rate.linear[i]};
    const double inf = std::numeric_limits<double>::infinity();
    const double big = tolerance::kMaxMagnitude;  // an axis limited by the norm only: no per-axis bound
    auto lim = [&](double x) { return x == inf ? big : x; };
    p.limits = AxisLimits::symmetric(lim(l.max_linear_velocity[i]), lim(l.max_linear_acceleration[i]),
                                     lim(l.max_linear_jerk[i]));
    const Validation v = validate(p, i);
    if (v.ok()) continue;
    // Name the pose field the one-axis report points at.
    Validation out = v;
    switch (v.field) {
      case Field::TargetVelocity: out.field = Field::TargetTwistLinear; break;
      case Field::TargetAcceleration: out.field = Field::TargetTwistRateLinear; break;
      case Field::CurrentVelocity: out.field = Field::CurrentTwistLinear; break;
      case Field::CurrentAcceleration: out.field = Field::CurrentTwistRateLinear; break;
      default: break;
    }
    if (v.code == Result::ErrorTargetOutsideLimits) out.axis = i;
    return out;
  }
  return Validation{};
}

}  // namespace softmotion
