// softmotion — result codes and input-validation reports.
//
// Codes are grouped by layer: -1xx input, -2xx one-axis solver, -3xx
// synchronisation and paths, -4xx pose layer. docs/errors.md lists what
// triggers each code and what the caller should do.
#pragma once

#include <string>

#include "softmotion/export.hpp"

namespace softmotion {

/// Outcome of every softmotion call that can fail.
enum class Result : int {
  Working = 0,   ///< Online generator: the trajectory is under way.
  Finished = 1,  ///< Success; for the online generator: the target state is reached.

  // -1xx: invalid input (nothing was computed; outputs are untouched).
  ErrorInvalidInput = -100,         ///< Generic invalid input (see the Validation field).
  ErrorNotFinite = -101,            ///< A value is NaN or infinite.
  ErrorInvalidLimit = -102,         ///< A limit has the wrong sign, is zero, or min >= max.
  ErrorTargetOutsideLimits = -103,  ///< Target velocity or acceleration outside the limits.
  ErrorTargetUnreachable = -104,    ///< Target (v, a) cannot be arrived at without crossing a velocity limit.
  ErrorOutOfRange = -105,           ///< A value's magnitude exceeds tolerance::kMaxMagnitude.
  ErrorSizeMismatch = -106,         ///< Vectors of different lengths (axes) in one input.
  ErrorInvalidDuration = -107,      ///< A requested or minimum duration is negative or too long.
  ErrorInvalidControlPeriod = -108, ///< The control period is zero, negative or not finite.
  ErrorInvalidOption = -109,        ///< An enumerated option has a value outside its range.
  ErrorInvalidWaypoint = -110,      ///< A via point is missing, repeated where it must not be, or malformed.
  ErrorTargetUnholdable = -111,     ///< Target (v, a) would cross a velocity limit after arriving (a cannot return to 0 in time).

  // -2xx: one-axis solver.
  ErrorPositionUnreachable = -201,  ///< A forward-only axis (min_velocity = 0) cannot reach the target position.
  ErrorDurationInfeasible = -202,   ///< No valid profile has the requested duration (shorter than the minimum, or blocked).
  ErrorNoSolution = -203,           ///< Internal numerical failure: please report the input (it is a bug).

  // -3xx: synchronisation and paths.
  ErrorNoCommonDuration = -301,     ///< No duration is feasible for every axis within the supported range.
  ErrorPathTolerance = -302,        ///< A corner tolerance cannot be met.

  // -4xx: pose layer.
  ErrorNonUnitQuaternion = -401,    ///< An orientation quaternion is not of unit norm.
};

/// True for `Working` and `Finished`.
[[nodiscard]] constexpr bool succeeded(Result r) noexcept { return static_cast<int>(r) >= 0; }

/// Stable snake_case name of a result code, e.g. `"error_target_outside_limits"`.
/// Never allocates; returns `"unknown"` for values outside the enumeration.
[[nodiscard]] SOFTMOTION_API const char* to_string(Result r) noexcept;

/// Which input field a validation report refers to.
enum class Field : int {
  None = 0,
  CurrentPosition,
  CurrentVelocity,
  CurrentAcceleration,
  TargetPosition,
  TargetVelocity,
  TargetAcceleration,
  MaxVelocity,
  MinVelocity,
  MaxAcceleration,
  MinAcceleration,
  MaxJerk,
  MinimumDuration,
  Duration,
  ControlPeriod,
  Synchronization,
  ControlInterface,
  DurationDiscretization,
  IntermediatePositions,
  CornerTolerance,
  CurrentOrientation,
  TargetOrientation,
  NormMaxVelocity,
  NormMaxAcceleration,
  NormMaxJerk,
  PerAxisControlInterface,
  DurationSets,
  // Pose layer (pose/pose_types.hpp); names as the CLI's pose problems spell them.
  CurrentPosePosition,        ///< current_pose.position
  TargetPosePosition,         ///< target_pose.position
  CurrentTwistLinear,         ///< current_twist.linear
  CurrentTwistAngular,        ///< current_twist.angular
  CurrentTwistRateLinear,     ///< current_twist_rate.linear
  CurrentTwistRateAngular,    ///< current_twist_rate.angular
  TargetTwistLinear,          ///< target_twist.linear
  TargetTwistAngular,         ///< target_twist.angular
  TargetTwistRateLinear,      ///< target_twist_rate.linear
  TargetTwistRateAngular,     ///< target_twist_rate.angular
  LinearMaxVelocity,          ///< linear_limits.max_velocity (per axis)
  LinearMaxAcceleration,      ///< linear_limits.max_acceleration
  LinearMaxJerk,              ///< linear_limits.max_jerk
  LinearNormMaxVelocity,      ///< linear_norm_limits.max_velocity (|v|)
  LinearNormMaxAcceleration,  ///< linear_norm_limits.max_acceleration
  LinearNormMaxJerk,          ///< linear_norm_limits.max_jerk
  AngularMaxVelocity,         ///< angular_limits.max_velocity (|ω|)
  AngularMaxAcceleration,     ///< angular_limits.max_acceleration (|α|)
  AngularMaxJerk,             ///< angular_limits.max_jerk (|dα/dt|)
  PoseSynchronization,        ///< synchronization of a pose move ("time" or "phase")
  IntermediatePoses,          ///< intermediate_poses (the via poses of a pose path)
};

/// Input-field name as the CLI and the docs spell it, e.g. `"target_velocity"`.
[[nodiscard]] SOFTMOTION_API const char* field_name(Field f) noexcept;

/// Result of validating an input: which check failed, on which field and axis.
/// Produced without allocation on the hot path; `describe()` turns it into text.
struct Validation {
  Result code = Result::Finished;  ///< `Finished` when the input is valid.
  Field field = Field::None;       ///< The offending field.
  int axis = -1;                   ///< The offending axis (0-based), -1 when not per axis.
  double value = 0.0;              ///< The offending value.
  double bound = 0.0;              ///< The bound it violates (when there is one).
  /// ErrorTargetUnreachable: the arrival level (v ± a²/(2 max_jerk), docs/math/reachability.md)
  /// that a start must have to arrive at the target, and the one this start has.
  double needed = 0.0;
  double available = 0.0;  ///< see `needed`

  /// True when the input passed every check.
  [[nodiscard]] constexpr bool ok() const noexcept { return code == Result::Finished; }
};

/// Human-readable message naming the field and the axis, e.g.
/// `"target_velocity[1] = 2.5 is above max_velocity[1] = 2"`. Allocates; not for the hot path.
[[nodiscard]] SOFTMOTION_API std::string describe(const Validation& v);

}  // namespace softmotion
