// softmotion — names and messages for result codes (not on the hot path except to_string).
#include "softmotion/core/result.hpp"

#include <cmath>
#include <cstdio>

#include "softmotion/core/tolerance.hpp"

namespace softmotion {

const char* to_string(Result r) noexcept {
  switch (r) {
    case Result::Working: return "working";
    case Result::Finished: return "finished";
    case Result::ErrorInvalidInput: return "error_invalid_input";
    case Result::ErrorNotFinite: return "error_not_finite";
    case Result::ErrorInvalidLimit: return "error_invalid_limit";
    case Result::ErrorTargetOutsideLimits: return "error_target_outside_limits";
    case Result::ErrorTargetUnreachable: return "error_target_unreachable";
    case Result::ErrorOutOfRange: return "error_out_of_range";
    case Result::ErrorSizeMismatch: return "error_size_mismatch";
    case Result::ErrorInvalidDuration: return "error_invalid_duration";
    case Result::ErrorInvalidControlPeriod: return "error_invalid_control_period";
    case Result::ErrorInvalidOption: return "error_invalid_option";
    case Result::ErrorInvalidWaypoint: return "error_invalid_waypoint";
    case Result::ErrorTargetUnholdable: return "error_target_unholdable";
    case Result::ErrorPositionUnreachable: return "error_position_unreachable";
    case Result::ErrorDurationInfeasible: return "error_duration_infeasible";
    case Result::ErrorNoSolution: return "error_no_solution";
    case Result::ErrorNoCommonDuration: return "error_no_common_duration";
    case Result::ErrorPathTolerance: return "error_path_tolerance";
    case Result::ErrorNonUnitQuaternion: return "error_non_unit_quaternion";
  }
  return "unknown";
}

const char* field_name(Field f) noexcept {
  switch (f) {
    case Field::None: return "";
    case Field::CurrentPosition: return "current_position";
    case Field::CurrentVelocity: return "current_velocity";
    case Field::CurrentAcceleration: return "current_acceleration";
    case Field::TargetPosition: return "target_position";
    case Field::TargetVelocity: return "target_velocity";
    case Field::TargetAcceleration: return "target_acceleration";
    case Field::MaxVelocity: return "max_velocity";
    case Field::MinVelocity: return "min_velocity";
    case Field::MaxAcceleration: return "max_acceleration";
    case Field::MinAcceleration: return "min_acceleration";
    case Field::MaxJerk: return "max_jerk";
    case Field::MinimumDuration: return "minimum_duration";
    case Field::Duration: return "duration";
    case Field::ControlPeriod: return "control_period";
    case Field::Synchronization: return "synchronization";
    case Field::ControlInterface: return "control_interface";
    case Field::DurationDiscretization: return "duration_discretization";
    case Field::DurationSets: return "duration_sets";
    case Field::IntermediatePositions: return "intermediate_positions";
    case Field::CornerTolerance: return "corner_tolerance";
    case Field::CurrentOrientation: return "current_pose.orientation";
    case Field::TargetOrientation: return "target_pose.orientation";
    case Field::NormMaxVelocity: return "norm_limits.max_velocity";
    case Field::NormMaxAcceleration: return "norm_limits.max_acceleration";
    case Field::NormMaxJerk: return "norm_limits.max_jerk";
    case Field::PerAxisControlInterface: return "per_axis_control_interface";
    case Field::CurrentPosePosition: return "current_pose.position";
    case Field::TargetPosePosition: return "target_pose.position";
    case Field::CurrentTwistLinear: return "current_twist.linear";
    case Field::CurrentTwistAngular: return "current_twist.angular";
    case Field::CurrentTwistRateLinear: return "current_twist_rate.linear";
    case Field::CurrentTwistRateAngular: return "current_twist_rate.angular";
    case Field::TargetTwistLinear: return "target_twist.linear";
    case Field::TargetTwistAngular: return "target_twist.angular";
    case Field::TargetTwistRateLinear: return "target_twist_rate.linear";
    case Field::TargetTwistRateAngular: return "target_twist_rate.angular";
    case Field::LinearMaxVelocity: return "linear_limits.max_velocity";
    case Field::LinearMaxAcceleration: return "linear_limits.max_acceleration";
    case Field::LinearMaxJerk: return "linear_limits.max_jerk";
    case Field::LinearNormMaxVelocity: return "linear_norm_limits.max_velocity";
    case Field::LinearNormMaxAcceleration: return "linear_norm_limits.max_acceleration";
    case Field::LinearNormMaxJerk: return "linear_norm_limits.max_jerk";
    case Field::AngularMaxVelocity: return "angular_limits.max_velocity";
    case Field::AngularMaxAcceleration: return "angular_limits.max_acceleration";
    case Field::AngularMaxJerk: return "angular_limits.max_jerk";
    case Field::PoseSynchronization: return "synchronization";
    case Field::IntermediatePoses: return "intermediate_poses";
  }
  return "unknown";
}

namespace {

std::string number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

/// A tolerance as written in the docs (1e-06, not 9.9999999999999995e-07).
std::string tolerance_text(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

/// The limit a pose target field is compared with: per axis (axis >= 0) or on the norm.
Field pose_limit_of(Field f, int axis) noexcept {
  switch (f) {
    case Field::TargetTwistLinear: return axis >= 0 ? Field::LinearMaxVelocity : Field::LinearNormMaxVelocity;
    case Field::TargetTwistRateLinear: return axis >= 0 ? Field::LinearMaxAcceleration : Field::LinearNormMaxAcceleration;
    case Field::TargetTwistAngular: return Field::AngularMaxVelocity;
    case Field::TargetTwistRateAngular: return Field::AngularMaxAcceleration;
    default: return Field::None;
  }
}

std::string field_ref(Field f, int axis) {
  std::string s = field_name(f);
  if (axis >= 0) s += "[" + std::to_string(axis) + "]";
  return s;
}

}  // namespace

std::string describe(const Validation& v) {
  if (v.ok()) return "ok";
  const std::string f = field_ref(v.field, v.axis);
  const std::string x = number(v.value);
  // Via points report the index of the point as the value (the axis is the coordinate).
  // (An ErrorOutOfRange with bound 0 comes from a solver, not from the magnitude test.)
  if ((v.field == Field::IntermediatePositions || v.field == Field::IntermediatePoses) &&
      v.code == Result::ErrorOutOfRange && v.bound == 0) {
    return "the motion through via point " + x + " (" + f +
           ") lies beyond the supported range (docs/reliability.md) and cannot be computed within the tolerances";
  }
  if (v.field == Field::IntermediatePositions &&
      (v.code == Result::ErrorNotFinite || (v.code == Result::ErrorOutOfRange && v.bound != 0))) {
    return f + " of via point " + x +
           (v.code == Result::ErrorNotFinite ? " is not finite" : " exceeds the supported magnitude " + number(v.bound));
  }
  switch (v.code) {
    case Result::ErrorNotFinite: return f + " is not finite (" + x + ")";
    case Result::ErrorOutOfRange:
      if (v.bound == 0) {
        // From a solver (no magnitude to compare with): the motion itself is too large.
        // A pose field (the pose layer's chart coordinates are not the field's values)
        // is named without a value; no field at all names none.
        const char* tail = " lies beyond the supported range (docs/reliability.md) and cannot be computed within the tolerances";
        if (v.field == Field::None) return std::string("the motion") + tail;
        if (v.field >= Field::CurrentPosePosition || v.field == Field::CurrentOrientation ||
            v.field == Field::TargetOrientation) {
          return "the motion for " + f + tail;
        }
        return "the motion for " + f + " = " + x + tail;
      }
      if (v.bound == tolerance::kMinLimit && std::fabs(v.value) < v.bound) {
        return f + " = " + x + " is below the smallest supported limit " + number(v.bound);
      }
      if (std::fabs(v.value) <= v.bound) {
        // The value itself is in range: the brake it needs is not (detail::check_brake_range).
        return f + " = " + x + " is so far outside the limits that braking into them travels beyond the supported magnitude " +
               number(v.bound);
      }
      return f + " = " + x + " exceeds the supported magnitude " + number(v.bound);
    case Result::ErrorInvalidLimit:
      if (std::isinf(v.value) && v.value > 0) {
        return f + " is infinite: a per-axis linear limit may be infinite only when linear_norm_limits are given";
      }
      switch (v.field) {
        case Field::MinVelocity: return f + " = " + x + " must be <= 0";
        case Field::MinAcceleration: return f + " = " + x + " must be < 0";
        default: return f + " = " + x + " must be > 0";
      }
    case Result::ErrorTargetOutsideLimits: {
      if (const Field pose_limit = pose_limit_of(v.field, v.axis); pose_limit != Field::None) {
        // A pose target: a per-axis component (axis >= 0) or a norm (axis -1).
        return f + (v.axis >= 0 ? " = " : " has norm ") + x + ", above " + field_ref(pose_limit, v.axis) + " = " +
               number(v.bound);
      }
      const bool above = v.value > v.bound;
      const Field limit = v.field == Field::TargetVelocity ? (above ? Field::MaxVelocity : Field::MinVelocity)
                                                           : (above ? Field::MaxAcceleration : Field::MinAcceleration);
      return f + " = " + x + " is " + (above ? "above " : "below ") + field_ref(limit, v.axis) + " = " +
             number(v.bound);
    }
    case Result::ErrorTargetUnreachable: {
      if (v.field == Field::TargetPosition) {
        // From the solver: the target's velocity and acceleration can be arrived at
        // from this start, but only by motions that keep the sign of the acceleration,
        // and none of them ends at this position (docs/math/reachability.md §4).
        return f + " = " + x + " cannot be reached with " + field_ref(Field::TargetVelocity, v.axis) + " and " +
               field_ref(Field::TargetAcceleration, v.axis) +
               " from this start: just before such a target the velocity lies beyond a velocity limit unless the "
               "acceleration keeps its sign all the way, and no motion that keeps it covers this displacement";
      }
      // value: the target acceleration (< 0: arrived at decelerating, from above
      // max_velocity = bound; > 0: the mirror below min_velocity); needed/available:
      // the arrival level the start must have and the one it has.
      const bool from_above = v.value < 0;
      const Field limit = from_above ? Field::MaxVelocity : Field::MinVelocity;
      const std::string head = f + " = " + x + " cannot be arrived at with " + field_ref(Field::TargetVelocity, v.axis) +
                               " from this start without crossing " + field_ref(limit, v.axis) + " = " +
                               number(v.bound) + ": ";
      const char* sense = from_above ? "decelerating" : "accelerating";
      const char* level = from_above ? "v + a²/(2 max_jerk)" : "v - a²/(2 max_jerk)";
      const bool apex = from_above ? v.needed > v.bound : v.needed < v.bound;
      if (apex) {
        return head + "just before it the velocity is at least " + number(v.needed) + " (" + level +
               " of the target), so only a start already " + sense + " with " + level + " " +
               (from_above ? ">= " : "<= ") + number(v.needed) + " arrives there; this start has " +
               number(v.available);
      }
      const char* other = from_above ? "v - a²/(2 max_jerk)" : "v + a²/(2 max_jerk)";
      return head + "the motion must keep " + sense + " all the way, and from this start it cannot end there: its " +
             other + " must be " + (from_above ? "at least " : "at most ") + number(v.needed) +
             " (that of the target), this start has " + number(v.available);
    }
    case Result::ErrorTargetUnholdable:
      return f + " = " + x + " cannot be held with " + field_ref(Field::TargetVelocity, v.axis) +
             ": after arriving, the velocity would cross " +
             field_ref(v.value > 0 ? Field::MaxVelocity : Field::MinVelocity, v.axis) + " = " + number(v.bound) +
             " before the acceleration returns to zero (refused because require_holdable_target is set)";
    case Result::ErrorSizeMismatch: return f + " has " + x + " entries, expected " + number(v.bound);
    case Result::ErrorInvalidDuration: return f + " = " + x + " is not a valid duration";
    case Result::ErrorInvalidControlPeriod: return f + " = " + x + " must be a finite positive period of 1e-9 s to 1e6 s";
    case Result::ErrorInvalidOption: return f + " has an invalid value";
    case Result::ErrorInvalidWaypoint: return f + " is invalid (via point " + x + ")";
    case Result::ErrorPositionUnreachable:
      if (v.field == Field::IntermediatePositions) {
        return f + ": point " + x + " of the path cannot be reached: the segment to it moves this axis backwards, " +
               "and it may not (min_velocity = 0)";
      }
      return f + " = " + x + " cannot be reached: the axis may not move backwards (min_velocity = 0)";
    case Result::ErrorDurationInfeasible: return "no valid profile has " + f + " = " + x;
    case Result::ErrorNoCommonDuration:
      if (v.field == Field::Duration) {
        return "no common duration within the supported range: " + f + " = " + x +
               " s would exceed the longest supported duration " + number(tolerance::kMaxDuration) + " s";
      }
      return "no duration is feasible for every synchronised axis (forward-only axes whose durations do not meet)";
    case Result::ErrorNonUnitQuaternion:
      return f + " is not a unit quaternion: its norm " + x + " differs from 1 by more than " + tolerance_text(v.bound) +
             " (give [w, x, y, z] normalised; within that tolerance it is normalised for you)";
    default: return std::string(to_string(v.code)) + (v.field != Field::None ? " (" + f + ")" : std::string());
  }
}

}  // namespace softmotion
