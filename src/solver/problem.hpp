// softmotion — internal one-axis problem and candidate representation.
//
// Solver internals use the paper's symbols (ALGORITHM.md §1, docs/math/seven_segment.md):
// v0 a0 start, D = pf - p0 displacement, vf af target, v_max v_min a_max a_min j limits.
#pragma once

#include <cmath>
#include <limits>

#include "softmotion/core/limits.hpp"
#include "softmotion/core/state.hpp"
#include "softmotion/core/tolerance.hpp"

namespace softmotion::detail {

/// A one-axis problem relative to the start position (p0 = 0), start within the limits.
struct Problem1 {
  double v0 = 0, a0 = 0;          // start velocity, acceleration
  double D = 0, vf = 0, af = 0;   // displacement, target velocity, acceleration
  double v_max = 1, v_min = -1, a_max = 1, a_min = -1, j = 1;

  /// The mirrored problem (ALGORITHM.md §2): p, v, a negated and
  /// (v_max, a_max) <-> (-v_min, -a_min). Type 2 motions are type 1 motions of it.
  [[nodiscard]] Problem1 negated() const noexcept {
    return Problem1{-v0, -a0, -D, -vf, -af, -v_min, -v_max, -a_min, -a_max, j};
  }
};

/// A problem with the limits of `l`, its start and target at rest at 0 (the caller
/// fills in what it needs): the one conversion from AxisLimits to solver notation.
[[nodiscard]] inline Problem1 with_limits(const AxisLimits& l) noexcept {
  Problem1 q;
  q.v_max = l.max_velocity;
  q.v_min = l.min_velocity;
  q.a_max = l.max_acceleration;
  q.a_min = l.min_acceleration;
  q.j = l.max_jerk;
  return q;
}

/// The limits of `q` inside the supported range (ALGORITHM.md §8 and
/// docs/reliability.md "The supported range"): velocity and acceleration limits in
/// [1e-3, 1e6] (or `v_min = 0`, a forward-only axis), the jerk limit in [1e-3, 1e9].
/// False for NaN and for limits of the wrong sign, so that it can stand in for
/// validation where a lane answers only inside the range.
[[nodiscard]] inline bool limits_in_supported_range(double v_max, double v_min, double a_max, double a_min,
                                                    double j) noexcept {
  auto inside = [](double x, double lo, double hi) { return x >= lo && x <= hi; };
  return inside(v_max, 1e-3, 1e6) && (v_min == 0 || inside(-v_min, 1e-3, 1e6)) && inside(a_max, 1e-3, 1e6) &&
         inside(-a_min, 1e-3, 1e6) && inside(j, 1e-3, 1e9);
}
[[nodiscard]] inline bool limits_in_supported_range(const Problem1& q) noexcept {
  return limits_in_supported_range(q.v_max, q.v_min, q.a_max, q.a_min, q.j);
}

/// True when a target (vf, af) can be arrived at from a state at a = 0 inside the
/// velocity limits (docs/math/reachability.md §2), allowing the limits' excess `tv`:
/// a target with a < 0 was faster just before, at least vf + af²/(2j); one with
/// a > 0 slower, at most vf - af²/(2j).
[[nodiscard]] inline bool approachable_from_rest(double vf, double af, double v_max, double v_min, double j,
                                                 double tv) noexcept {
  const double r = af * af / (2 * j);
  return !(af < 0 && vf + r > v_max + tv) && !(af > 0 && vf - r < v_min - tv);
}

/// The least any motion from a start velocity `v0` to a target velocity `vf` travels:
/// stopping from v0, and reaching vf from rest, each take v²/(2 a) at the
/// acceleration limit that does it (a term of the supported range, ≤ 1e4).
[[nodiscard]] inline double braking_travel(double v0, double vf, double a_max, double a_min) noexcept {
  auto braking = [](double v, double a_up, double a_down) { return v * v / (2 * (v > 0 ? -a_down : a_up)); };
  return braking(v0, a_max, a_min) + braking(vf, -a_min, -a_max);
}

/// Tolerances of one problem (core/tolerance.hpp scaled to its magnitudes).
struct Tolerances {
  double p, v, a;             // end state
  double v_limit, a_limit;    // allowed excess over velocity / acceleration limits
};

/// The fraction of a tolerance within which a closed form's end state counts as
/// exact (ends_within_rounding).
inline constexpr double kAccurate = 1e-3;

/// The velocity tolerance within which the velocity interface takes the direct ramp
/// for the exact pulse (velocity_pulse's `v_tolerance`): the limits' own excess
/// (kLimitSolver of the larger velocity limit, far inside the end tolerance), so that
/// the ramp, which ends that far from v_f, keeps the velocity limits where v_f lies
/// on one (its other velocities lie between the start's and the end's, or at the
/// start's own arrival level, inside the admissible set). From the limits alone, so
/// that every path that plans the velocity interface takes the same ramps.
[[nodiscard]] inline double ramp_tolerance(double v_max, double v_min) noexcept {
  return tolerance::scaled(tolerance::kLimitSolver, v_max > -v_min ? v_max : -v_min);
}

[[nodiscard]] inline Tolerances make_tolerances(const Problem1& q, double position_scale) noexcept {
  // Not std::fmax, a library call (the limits are validated finite).
  const double vs = q.v_max > -q.v_min ? q.v_max : -q.v_min;
  const double as = q.a_max > -q.a_min ? q.a_max : -q.a_min;
  Tolerances t;
  t.p = tolerance::scaled(tolerance::kPosition, position_scale);
  t.v = tolerance::scaled(tolerance::kVelocity, vs);
  t.a = tolerance::scaled(tolerance::kAcceleration, as);
  t.v_limit = tolerance::scaled(tolerance::kLimitSolver, vs);
  t.a_limit = tolerance::scaled(tolerance::kLimitSolver, as);
  return t;
}

/// A start far outside the limits is braked by jerk ramps whose end state carries
/// the rounding of the start values: an acceleration ramped down from 5.8e6 lands
/// on a grid of 9e-10, far coarser than the 1e-11 allowed over a limit of 9, and the
/// brake never found the admissible set (fuzzing). The limit tolerances therefore
/// grow by kTravelRelative of the start values (the tests' checker allows the same).
inline void widen_for_start(Tolerances& t, double v0, double a0, double j) noexcept {
  t.a_limit += tolerance::kTravelRelative * std::fabs(a0);
  t.v_limit += tolerance::kTravelRelative * (std::fabs(v0) + a0 * a0 / (2 * j));
}

/// A target that arrives with a != 0 forces every profile through v_f - a_f²/(2j)
/// (for a_f > 0; v_f + a_f²/(2j) for a_f < 0), and validate() accepts it up to the
/// solver's own excess over the limit (target_excess). At that border every
/// profile's dip lies on the limit tolerance itself, and rounding of the solver's
/// test decided: v_f = v_min, a_f = a_max = 1e-3, j = 1e6 needs a dip of
/// a_f²/(2j) = 5e-13 below v_min, which is kLimitSolver's 5e-13; the optimum passed
/// by 2e-19, every extremal cruising at v_min failed by an ulp, and step 2 refused
/// the durations T >= 3.68 s the set contains (fuzzing). The limit tolerance
/// therefore grows by kTravelRelative of the target values as of the start's
/// (1e-17 there, 45 ulps of v_f; at most 3e-14 of the velocity scale, well inside
/// the tests' kLimit, twice kLimitSolver).
inline void widen_for_target(Tolerances& t, double vf, double af, double j) noexcept {
  t.v_limit += tolerance::kTravelRelative * (std::fabs(vf) + af * af / (2 * j));
}

/// Which closed form produced a candidate (docs/math/seven_segment.md §"families").
enum class Family : unsigned char {
  CruiseMax,   // pulse - cruise at v_max - pulse
  CruiseMin,   // pulse - cruise at v_min - pulse
  UduNone,     // +j, -j, +j             (no limit reached)
  UduAcc0,     // +j, a_max, -j, +j      (first peak at a_max)
  UduAcc1,     // +j, -j, a_min, +j      (second peak at a_min)
  UduAcc0Acc1, // +j, a_max, -j, a_min, +j
  DudNone,     // the mirrored shapes (type 2)
  DudAcc0,
  DudAcc1,
  DudAcc0Acc1,
  Blend,       // step 2: convex blend of two extremal profiles
  Scaled,      // step 2: time-scaled rest-to-rest profile
  SlowCruise,  // step 2: slowing velocity motion (cruise below the limit)
  Velocity,    // velocity interface pulse
};

/// A candidate profile after the brake: up to 7 phases in the problem's own orientation.
///
/// Deliberately without default member initialisers: a CandidateList holds 32 of
/// them on the stack of every solve, and zeroing them cost ~10% of a solve. Every
/// producer sets n and family (make_* functions), check_limits_and_integrate sets
/// the end state and duration; `Candidate{}` value-initialises to an empty profile.
struct Candidate {
  static constexpr int kMax = 7;
  double t[kMax];
  double jerk[kMax];
  int n;
  double duration;
  double end_p, end_v, end_a;  // integrated end state (relative position)
  Family family;

  void push(double dt, double jk) noexcept {
    t[n] = dt;
    jerk[n] = jk;
    ++n;
  }
  [[nodiscard]] double total() const noexcept {
    double s = 0;
    for (int i = 0; i < n; ++i) s += t[i];
    return s;
  }
};

/// A closed-form duration that should be zero comes out at about -1e-16 of the
/// motion's time scale; anything below this fraction of it is genuinely negative.
inline constexpr double kNegativeDurationTolerance = 1e-12;

/// True when a duration of c is genuinely negative (or NaN): the shape is invalid.
/// The first test of check_limits_and_integrate; families whose roots mostly fail
/// it run it before building anything else.
[[nodiscard]] inline bool has_negative_duration(const Candidate& c) noexcept {
  double scale_t = 0, min_t = 0;
  for (int i = 0; i < c.n; ++i) {
    scale_t += std::fabs(c.t[i]);
    min_t = c.t[i] < min_t ? c.t[i] : min_t;
  }
  return !(min_t >= -kNegativeDurationTolerance * (scale_t > 1 ? scale_t : 1));  // also NaN
}

/// The rounding that each phase's acceleration change Δ_k = |j_k| t_k carries for
/// the time R_k = T - τ_k left after it (τ_k the phase's end): kTravelRelative times
/// Σ Δ_k R_k on the velocity and Σ Δ_k R_k²/2 on the position, summed as
/// s0 = Σ Δ_k, s1 = Σ Δ_k τ_k, s2 = Σ Δ_k τ_k² (Σ Δ_k R_k = T s0 - s1,
/// Σ Δ_k R_k² = T² s0 - 2 T s1 + s2). is_valid allows it a candidate
/// (carried_rounding), step 2 a profile (reaches_target), the tests' checker both.
struct PersistingAccelerationChanges {
  double s0 = 0, s1 = 0, s2 = 0;
  /// A phase of duration t at jerk j ending at τ.
  void add(double j, double t, double tau) noexcept {
    const double da = std::fabs(j) * t;
    s0 += da;
    s1 += da * tau;
    s2 += da * tau * tau;
  }
  [[nodiscard]] double on_velocity(double T) const noexcept { return std::fmax(0.0, T * s0 - s1); }
  [[nodiscard]] double on_position(double T) const noexcept {
    return std::fmax(0.0, 0.5 * (T * T * s0 - 2 * T * s1 + s2));
  }
};

/// Integrate the candidate from (0, v0, a0); clamp durations in [-eps, 0) to 0.
/// Returns false when a duration is genuinely negative or a limit is violated
/// (velocity extrema inside phases included, ALGORITHM.md §1). Fills end state and duration.
bool check_limits_and_integrate(Candidate& c, const Problem1& q, const Tolerances& tol) noexcept;

/// check_limits_and_integrate plus the end state against the target.
bool is_valid(Candidate& c, const Problem1& q, const Tolerances& tol) noexcept;

/// After is_valid (end state integrated): the end state within a thousandth of the
/// tolerances plus the rounding the candidate carries (is_valid's allowance for
/// it), the accuracy a closed-form root reaches. For step-1 candidates that needed
/// a genuinely negative duration clamped to 0 (family_udu.cpp, emit_step1).
bool ends_within_rounding(const Candidate& c, const Problem1& q, const Tolerances& tol) noexcept;

/// Newton polishing on the unreduced end-state equations (ALGORITHM.md §4.2):
/// the candidate's durations are affine in two parameters x, t_k = alpha_k + B_k · x,
/// chosen by the family so that the end acceleration is exact for every x.
/// Adjusts x to zero the end velocity and position errors; keeps the better iterate.
void polish(Candidate& c, const Problem1& q, const double* alpha, const double (*B)[2], double x0,
            double x1) noexcept;

}  // namespace softmotion::detail
