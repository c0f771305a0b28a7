// softmotion — the one-axis solver (ALGORITHM.md §3–§7). Declarations only:
// the closed forms are compiled once in src/solver/ (STYLE.md §3.2).
#pragma once

#include "softmotion/core/limits.hpp"
#include "softmotion/core/result.hpp"
#include "softmotion/core/state.hpp"
#include "softmotion/core/tolerance.hpp"
#include "softmotion/detail/prepared_axis.hpp"
#include "softmotion/export.hpp"
#include "softmotion/profile/duration_set.hpp"
#include "softmotion/profile/profile.hpp"

namespace softmotion {

/// A one-axis problem: move from `current` to `target` within `limits`.
///
/// Preconditions (checked by `validate`, reported as result codes): every value
/// finite and below `tolerance::kMaxMagnitude`; valid limits; the target velocity
/// and acceleration inside the limits. A target that only some starts can arrive
/// at without crossing a velocity limit (one with `a < 0` and
/// `v + a²/(2 j_max) > max_velocity`, or the mirror) must be arrivable from
/// `current` (docs/math/reachability.md); otherwise `ErrorTargetUnreachable`. The
/// current state may be outside the limits: the profile then starts with a brake
/// pre-profile (docs/math/brake.md).
///
/// A target whose acceleration cannot return to zero within the velocity limits
/// after arriving (`a > 0` and `v + a²/(2 j_max) > max_velocity`, or the mirror) is
/// accepted: the motion to it keeps every limit up to its end, and what follows is
/// the caller's (docs/online.md "After the end"). Set `require_holdable_target` to
/// refuse such targets with `ErrorTargetUnholdable`.
struct AxisProblem {
  State current;      ///< start state
  State target;       ///< target state
  AxisLimits limits;  ///< kinematic limits
  bool require_holdable_target = false;  ///< refuse targets that cannot be held after arriving
};

namespace detail {
/// The velocity part of `holdable`: v and v + a|a|/(2 j_max), the velocity once the
/// acceleration is back at zero at the jerk limit, within [v_min, v_max] up to the
/// limit tolerance (kLimit of the larger velocity limit). (v lies between the two.)
[[nodiscard]] inline bool settles_within(const State& state, double v_max, double v_min, double j_max) noexcept {
  const double vs = v_max > -v_min ? v_max : -v_min;
  const double tv = tolerance::scaled(tolerance::kLimit, vs);
  const double a = state.acceleration, v = state.velocity;
  // v + a|a|/(2j) within the limits, multiplied by 2j > 0 (no division): with a > 0
  // only the upper limit can be crossed on the way, with a < 0 the lower one.
  const double aa = 0.5 * a * (a < 0 ? -a : a);
  return v <= v_max + tv && v >= v_min - tv && aa <= (v_max + tv - v) * j_max && aa >= (v_min - tv - v) * j_max;
}
}  // namespace detail

/// True when `state` can be held within `limits`: its velocity and acceleration lie
/// inside them and the acceleration can return to zero at the jerk limit before the
/// velocity crosses a limit (`v + a|a|/(2 max_jerk)` within the velocity limits),
/// within the limit tolerance of core/tolerance.hpp. A trajectory may end in a state
/// that is not holdable (a target validate() accepts by default): what follows its
/// end then crosses a velocity limit unless it brakes (docs/online.md).
[[nodiscard]] inline bool holdable(const State& state, const AxisLimits& limits) noexcept {
  const double as = limits.max_acceleration > -limits.min_acceleration ? limits.max_acceleration : -limits.min_acceleration;
  const double ta = tolerance::scaled(tolerance::kLimit, as);
  const double a = state.acceleration;
  return a <= limits.max_acceleration + ta && a >= limits.min_acceleration - ta &&
         detail::settles_within(state, limits.max_velocity, limits.min_velocity, limits.max_jerk);
}

/// The motion that follows a trajectory's end within `limits` (docs/online.md "After
/// the end"): `profile` starts at `end` and brings its acceleration to exactly zero at
/// the jerk limit; past its duration Profile::at_time continues at that velocity.
///   * a = 0 (and inside the limits): no phase, the velocity stays constant.
///   * A holdable `end` (`holdable`): one ramp of |a| / max_jerk, after which the
///     velocity is v + a|a|/(2 max_jerk), within the velocity limits.
///   * Otherwise (a > 0 and v + a²/(2 max_jerk) > max_velocity, or the mirror): the
///     brake into the admissible set that ends on that velocity limit with a = 0
///     (docs/math/brake.md, the corner variant; marked as brake phases). The velocity
///     first peaks at v + a²/(2 max_jerk): beyond the limit by the least any
///     jerk-limited motion from `end` can be, then returns to it.
///   * A state outside the limits is braked into them first, in the same way.
/// At most 5 phases, |jerk| = max_jerk, the acceleration within its limits once inside.
/// Returns Finished; ErrorNotFinite / ErrorOutOfRange for a value of `end` that is not
/// finite or beyond tolerance::kMaxMagnitude and the code of `validate(limits)`, both
/// leaving `profile` unchanged; ErrorNoSolution when no brake reaches the admissible
/// set (not observed), with the ramp of the acceleration to zero alone written.
[[nodiscard]] SOFTMOTION_API Result settle_acceleration(const State& end, const AxisLimits& limits,
                                                        Profile& profile) noexcept;

/// Check `problem`; `axis` is copied into the report (use -1 for a lone axis).
/// Never allocates.
[[nodiscard]] SOFTMOTION_API Validation validate(const AxisProblem& problem, int axis = -1) noexcept;

/// Check a set of limits alone.
[[nodiscard]] SOFTMOTION_API Validation validate(const AxisLimits& limits, int axis = -1) noexcept;

/// Step 1: the time-optimal profile from `problem.current` to `problem.target`
/// (brake pre-profile included). When `durations` is given it receives the set of
/// every duration the axis can take (for synchronisation, ALGORITHM.md §6).
///
/// Returns `Finished` on success, an input error (-1xx) or
/// `ErrorPositionUnreachable` (forward-only axis). `profile` and `durations`
/// are written only on success.
[[nodiscard]] SOFTMOTION_API Result solve_min_time(const AxisProblem& problem, Profile& profile,
                                                   DurationSet* durations = nullptr) noexcept;

/// Step 2: a valid profile reaching the target exactly at `duration` [s]
/// (brake pre-profile included). Returns `ErrorDurationInfeasible` when no
/// valid profile has that duration (shorter than the minimum, or blocked), and
/// `ErrorInvalidDuration` when it is negative, not finite or above
/// tolerance::kMaxDuration.
///
/// Among the valid profiles the solver prefers soft ones (docs/math/step2.md):
/// time-scaling of the optimal profile for rest-to-rest motions, the paper's
/// slowing velocity motion otherwise, and a blend of the two extremal profiles
/// of that duration when neither exists.
[[nodiscard]] SOFTMOTION_API Result solve_for_duration(const AxisProblem& problem, double duration,
                                                       Profile& profile) noexcept;

namespace detail {
/// solve_min_time and solve_for_duration for a problem that `validate(problem)`
/// has accepted: the N-axis layer validates its whole input once and calls these
/// so that each axis is not validated again per step. Any other input is a
/// precondition violation (the answer is unspecified, though still noexcept).
[[nodiscard]] SOFTMOTION_API Result solve_min_time_prevalidated(const AxisProblem& problem, Profile& profile,
                                                                DurationSet* durations = nullptr) noexcept;
[[nodiscard]] SOFTMOTION_API Result solve_for_duration_prevalidated(const AxisProblem& problem, double duration,
                                                                    Profile& profile) noexcept;
/// solve_min_time_prevalidated that also keeps the axis's set-up in `keep`
/// (`keep.ready` false when it took the rest-to-rest lane, which needs none).
[[nodiscard]] SOFTMOTION_API Result solve_min_time_keep(const AxisProblem& problem, Profile& profile,
                                                        DurationSet* durations, PreparedAxis& keep) noexcept;
/// Step 1 (with its duration set when `durations` is given) and step 2 on a kept
/// set-up (`prepared.ready`): the same answers as the *_prevalidated functions for
/// the problem it was prepared from. `cheap_only`: step 2 with the cheap shapes
/// only (closed forms, the slowing velocity motion within the limits by Newton),
/// answering Working when they do not fit, without computing the extremal
/// profiles of that duration; the N-axis layer then decides by the axis's
/// duration set, which a refusal needs anyway.
[[nodiscard]] SOFTMOTION_API Result solve_min_time_kept(const PreparedAxis& prepared, Profile& profile,
                                                        DurationSet* durations) noexcept;
/// The blocked stretch of the kept problem's duration set that contains
/// `duration`, computed without the rest of the set (the feasibility of the
/// other gaps between extremal durations is not tested): 1 with `stretch` (its
/// upper end as the full set has it, its lower end that of the gap containing
/// `duration`), 0 when `duration` is feasible by the set, -1 when undecided (no
/// extremal, or before the first): compute the whole set then.
[[nodiscard]] SOFTMOTION_API int blocked_stretch_kept(const PreparedAxis& prepared, double duration,
                                                      Interval& stretch) noexcept;
[[nodiscard]] SOFTMOTION_API Result solve_for_duration_kept(const PreparedAxis& prepared, double duration,
                                                            Profile& profile, bool cheap_only) noexcept;
/// True when the problem, or a motion of `duration` [s] for it, lies beyond the
/// supported range of docs/reliability.md (the N-axis layer answers a refusal
/// there with ErrorOutOfRange rather than ErrorNoSolution).
[[nodiscard]] SOFTMOTION_API bool beyond_supported_range(const AxisProblem& problem, double duration) noexcept;
/// solve_velocity and solve_velocity_for_duration for a velocity-interface axis
/// whose AxisProblem (target position = current position) `validate` has accepted.
[[nodiscard]] SOFTMOTION_API Result solve_velocity_prevalidated(const State& current, double target_velocity,
                                                                double target_acceleration, const AxisLimits& limits,
                                                                Profile& profile,
                                                                DurationSet* durations = nullptr) noexcept;
[[nodiscard]] SOFTMOTION_API Result solve_velocity_for_duration_prevalidated(const State& current,
                                                                             double target_velocity,
                                                                             double target_acceleration,
                                                                             const AxisLimits& limits, double duration,
                                                                             Profile& profile) noexcept;
/// One axis validated and solved in one pass, as `calculate` answers a single
/// axis at its own optimum: `Finished` with the time-optimal profile (position
/// interface: the target position is the problem's; velocity interface: the
/// problem's target position equals its start), `keep` set up as
/// solve_min_time_keep leaves it. Any other answer (an input the one-pass checks
/// do not plainly accept, or a refusal) means "take the general path", which
/// validates field by field and names the field and the axis.
[[nodiscard]] SOFTMOTION_API Result solve_lone_axis(const AxisProblem& problem, bool velocity, Profile& profile,
                                                    PreparedAxis& keep) noexcept;
}  // namespace detail

/// Velocity interface (paper §IV-B, ALGORITHM.md §4.3): the time-optimal motion
/// from `current` to velocity `target_velocity` and acceleration
/// `target_acceleration`, position free. At most 3 phases after the brake. When
/// `durations` is given it receives every duration the motion can take (all from
/// the optimum on, unless both the start and the target acceleration are nonzero;
/// docs/math/velocity_durations.md).
[[nodiscard]] SOFTMOTION_API Result solve_velocity(const State& current, double target_velocity,
                                                   double target_acceleration, const AxisLimits& limits,
                                                   Profile& profile, DurationSet* durations = nullptr) noexcept;

/// Velocity interface with a prescribed duration [s] (for synchronising
/// velocity-controlled axes): reach (`target_velocity`, `target_acceleration`)
/// exactly at `duration`, position free. The shape is the time-optimal pulse with
/// the jerk lowered as far as the duration allows (softest), or, when that shape
/// cannot last long enough, other closed-form shapes (docs/math/velocity_durations.md).
/// Durations outside the set `solve_velocity` reports give `ErrorDurationInfeasible`;
/// negative, non-finite ones and those above tolerance::kMaxDuration `ErrorInvalidDuration`.
[[nodiscard]] SOFTMOTION_API Result solve_velocity_for_duration(const State& current, double target_velocity,
                                                                double target_acceleration, const AxisLimits& limits,
                                                                double duration, Profile& profile) noexcept;

/// Critical length (paper §III-A.4, ALGORITHM.md §3): the displacement of the
/// velocity-interface motion from `current` to (`target_velocity`,
/// `target_acceleration`). A position target farther than this needs a type 1
/// motion (starting with +j_max), a nearer one a type 2 motion.
[[nodiscard]] SOFTMOTION_API Result critical_length(const State& current, double target_velocity,
                                                    double target_acceleration, const AxisLimits& limits,
                                                    double& length) noexcept;

/// Phase times of the rest-to-rest motion (paper §III-A.2). For limits that are
/// symmetric in the direction of travel, `t_j_accel == t_j_decel == T_j` and
/// `t_a_accel == t_a_decel == T_a` are the paper's times; with asymmetric
/// acceleration limits the two halves differ.
struct RestToRestTimes {
  double t_j_accel = 0.0;  ///< [s] each jerk phase of the acceleration half (phases 1, 3)
  double t_a_accel = 0.0;  ///< [s] constant-acceleration phase 2
  double t_v = 0.0;        ///< [s] cruise phase 4
  double t_j_decel = 0.0;  ///< [s] each jerk phase of the deceleration half (phases 5, 7)
  double t_a_decel = 0.0;  ///< [s] constant-deceleration phase 6
  double duration = 0.0;   ///< [s] total
};

/// Closed-form rest-to-rest motion from `start_position` to `target_position`
/// (both at rest). Writes the phase times and the profile.
[[nodiscard]] SOFTMOTION_API Result solve_rest_to_rest(double start_position, double target_position,
                                                       const AxisLimits& limits, RestToRestTimes& times,
                                                       Profile& profile) noexcept;

}  // namespace softmotion
