// softmotion — the one set of numerical tolerances (ALGORITHM.md §8).
//
// The solver and the tests share these values: a profile is "valid" when it
// meets them, and the property tests check exactly these bounds.
#pragma once

#include "softmotion/core/magnitude.hpp"

namespace softmotion::tolerance {

/// Allowed end-state error for inputs of order 1 in SI units. Each bound is
/// scaled by `max(1, |reference|)` (see `scaled`) so that millimetre units with
/// jerks of 1e9 are held to the same *relative* accuracy.
inline constexpr double kPosition = 1e-8;      ///< |p(T) - p_target|
inline constexpr double kVelocity = 1e-8;      ///< |v(T) - v_target|
inline constexpr double kAcceleration = 1e-10; ///< |a(T) - a_target|

/// Rounding grows with the distance a motion travels, not with where it ends: the
/// end position of a motion that travels L (and the end velocity of one whose
/// velocity changes by a total of L) may also differ by kTravelRelative * L.
/// Such errors are carried on for the rest of the motion: a velocity error (this
/// factor times the velocity change so far) for the remaining time, an acceleration
/// error (this factor times the acceleration change, |jerk| × ramp time) for the
/// remaining time in the velocity and half its square in the position. A brake from
/// 1e5 followed by a cruise of 1e6 s, or a ramp of 3e3 followed by a hold of 2.5e3 s,
/// ends 1e-5 / 2e-7 from its target in exact arithmetic (the stored double states,
/// which at_time evaluates, reach it).
/// It matters only beyond the supported range (travel far above 1e4).
inline constexpr double kTravelRelative = 1e-14;

/// By how much a velocity or acceleration limit may be exceeded (absolute for
/// limits of order 1, relative above): the rounding of the closed forms.
inline constexpr double kLimit = 1e-12;

/// The excess the solver itself accepts when it tests a candidate: half of kLimit.
/// Its double-precision test and a caller's (or the tests' long-double) evaluation
/// of the same profile differ by rounding, so a candidate accepted right at kLimit
/// could be reported just above it — the long sweeps found cruises at v_min reached
/// through a 4e-12 dip (1.0009e-12 over the limit, as at_time evaluates it) instead
/// of a 1.5 µs hold at v_min. With half, the margin covers that rounding.
inline constexpr double kLimitSolver = kLimit / 2;

/// Relative rounding of the arrival levels v ± a²/(2 j_max) within which a start
/// still counts as able to arrive at a target that only some starts reach
/// (docs/math/reachability.md §3): a start on the very jerk ramp that leads into the
/// target has the target's levels up to a few ulps of the terms that form them.
inline constexpr double kArrivalRounding = 8 * 2.220446049250313e-16;

/// Largest magnitude of any input value. Beyond it the input is rejected with
/// `Result::ErrorOutOfRange` rather than risking overflow in the closed forms.
inline constexpr double kMaxMagnitude = 1e12;

/// Smallest magnitude of a nonzero limit (`min_velocity = 0` stays allowed). Below
/// it the ratios of the inputs to the limits (durations like a/j_max, distances like
/// v²/a_max) leave the range double precision resolves — fuzzing found a jerk limit
/// of 1e-323 answered with a profile 1e-3 off its target — so the input is
/// rejected with `Result::ErrorOutOfRange`. The supported range starts at 1e-3.
inline constexpr double kMinLimit = 1e-12;

/// Longest duration a caller may request or impose [s] (minimum_duration, fixed
/// durations). Motions the solver plans themselves may be longer (slow limits).
inline constexpr double kMaxDuration = 1e6;

/// Shortest control period for discrete durations [s] (a 1 GHz loop). Below it a
/// multiple of the period near kMaxDuration is no longer an integer in double
/// precision (1e6 s / 1e-300 s), and "the smallest feasible multiple" loses its
/// meaning (fuzzing).
inline constexpr double kMinControlPeriod = 1e-9;

/// True when `period` [s] lies in [kMinControlPeriod, kMaxDuration]: the control
/// periods of discrete durations and of the online generators (docs/errors.md,
/// ErrorInvalidControlPeriod). False for NaN, +inf, 0 and negative periods.
[[nodiscard]] constexpr bool valid_control_period(double period) noexcept {
  return period >= kMinControlPeriod && period <= kMaxDuration;
}

/// Largest allowed | |q| - 1 | of an input orientation quaternion. Inside it the
/// quaternion is normalised (q/|q| is the same rotation as q, so this changes no
/// orientation; it removes rounding, e.g. of float32 data); beyond it the input is
/// rejected with Result::ErrorNonUnitQuaternion: a quaternion that far from unit
/// norm is a mistake (wrong component order, unnormalised data), not rounding.
inline constexpr double kQuaternionNorm = 1e-6;

/// `tol * max(1, |reference|)`. (tol · 1 is tol exactly; the maximum without a
/// branch, which was mispredicted on every other problem whose scales straddle 1.)
[[nodiscard]] inline double scaled(double tol, double reference) noexcept {
  return tol * detail::larger(detail::magnitude(reference), 1.0);
}

}  // namespace softmotion::tolerance
