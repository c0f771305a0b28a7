// softmotion — brake pre-profile for start states outside the limits (ALGORITHM.md §5).
#pragma once

#include "problem.hpp"

namespace softmotion::detail {

/// Limits of one axis in solver notation.
struct Lim {
  double v_max, v_min, a_max, a_min, j;
  [[nodiscard]] Lim negated() const noexcept { return Lim{-v_min, -v_max, -a_min, -a_max, j}; }
};

/// The limits of an AxisLimits in solver notation.
[[nodiscard]] inline Lim lim_of(const AxisLimits& L) noexcept {
  return Lim{L.max_velocity, L.min_velocity, L.max_acceleration, L.min_acceleration, L.max_jerk};
}

/// The phases that bring a start state into the admissible set
///   S = { v_min <= v <= v_max, a_min <= a <= a_max,
///         a > 0 => v + a²/(2j) <= v_max,  a < 0 => v - a²/(2j) >= v_min }
/// as fast as possible (maximal jerk, then the acceleration limit), and the state after them.
struct Brake {
  static constexpr int kMax = 4;
  double t[kMax] = {};
  double jerk[kMax] = {};
  int n = 0;
  double duration = 0;
  double p = 0, v = 0, a = 0;  // state after the brake (p relative to the start)
  double v0 = 0, a0 = 0;       // the start it brakes from
};

/// True when (v, a) lies in S (within the tolerances); false for a NaN. Inline:
/// every one-axis answer asks it once. One pass of comparisons joined by `&`, not
/// `&&`: the sign of a decides which velocity bound the braking ramp a²/(2j) is
/// added to, and as branches that sign, random from one problem to the next, was
/// mispredicted (about 8 ns of a 80-ns velocity-interface answer). With a <= 0 the
/// upper test is v <= v_max itself (v + 0 is v), with a >= 0 the lower one.
[[nodiscard]] inline bool in_admissible_set(double v, double a, const Lim& l, const Tolerances& tol) noexcept {
  const double ramp = a * a / (2 * l.j);
  const bool accel_ok = (a <= l.a_max + tol.a_limit) & (a >= l.a_min - tol.a_limit);
  const bool upper_ok = v + if_greater(a, 0.0, ramp, 0.0) <= l.v_max + tol.v_limit;
  const bool lower_ok = v - if_greater(0.0, a, ramp, 0.0) >= l.v_min - tol.v_limit;
  return accel_ok & upper_ok & lower_ok;
}

/// FastestEntry: into S as early as possible. Corner: into S at the corner
/// (v_max, 0) (or (v_min, 0)), so that the motion can go on at the limit.
enum class BrakeKind { FastestEntry, Corner };

/// Compute the brake from (v0, a0). Returns false only if no brake of at most
/// Brake::kMax phases reaches S (not observed; reported as ErrorNoSolution).
bool compute_brake(double v0, double a0, const Lim& l, const Tolerances& tol, Brake& out,
                   BrakeKind kind = BrakeKind::FastestEntry) noexcept;

}  // namespace softmotion::detail
