// softmotion — the set of durations one axis can take (ALGORITHM.md §6,
// paper §III-B.2 "time intervals where Slowing Velocity Motion works").
#pragma once

namespace softmotion {

/// An open interval of durations (lo, hi) [s].
struct Interval {
  double lo = 0.0;  ///< [s]
  double hi = 0.0;  ///< [s]
};

/// Durations `T` for which one axis has a valid profile reaching its target
/// exactly at `T`: `[t_min, ∞)` minus up to two open blocked intervals.
///
/// Why the set has this shape (docs/math/duration_sets.md): for a fixed `T` the
/// valid jerk functions form a convex set, so the reachable end positions form
/// an interval `[P_min(T), P_max(T)]`; `T` is feasible exactly when the target
/// lies in it. The boundaries of the feasible set are the durations where the
/// target equals `P_min(T)` or `P_max(T)`, and those are exactly the valid
/// extremal profiles that step 1 enumerates. Sorted, they read
/// `t_min = T0 <= T1 < T2 <= T3 < T4`, giving blocked intervals (T1, T2), (T3, T4).
///
/// A forward-only axis (`min_velocity = 0`) whose target lies nearer than its
/// stop-and-go motion cannot wait: its last blocked interval is `(T, +inf)`.
///
/// An isolated feasible duration other than `t_min` (two blocked gaps meeting at one
/// extremal's duration) is left out: `contains()` is conservative there, and step 2
/// still answers at exactly that duration (docs/math/duration_sets.md).
///
/// Invariant: `t_min >= 0`; `t_min <= blocked[0].lo < blocked[0].hi <= blocked[1].lo < blocked[1].hi`
/// (`hi` may be +infinity).
struct DurationSet {
  /// Most blocked intervals a set holds (no case with more has been found;
  /// docs/math/duration_sets.md).
  static constexpr int kMaxBlocked = 2;

  double t_min = 0.0;             ///< [s] the time-optimal duration
  int n_blocked = 0;              ///< number of blocked intervals in use
  Interval blocked[kMaxBlocked];  ///< [s] the blocked open intervals, increasing; the first `n_blocked` are used

  /// True when `t` is a feasible duration: `t >= t_min` and not inside a blocked interval.
  [[nodiscard]] constexpr bool contains(double t) const noexcept {
    if (!(t >= t_min)) return false;
    for (int i = 0; i < n_blocked; ++i) {
      if (t > blocked[i].lo && t < blocked[i].hi) return false;
    }
    return true;
  }

  /// Smallest feasible duration >= t (+infinity when there is none).
  [[nodiscard]] constexpr double next_feasible(double t) const noexcept {
    if (!(t >= t_min)) return t_min;
    for (int i = 0; i < n_blocked; ++i) {
      if (t > blocked[i].lo && t < blocked[i].hi) return blocked[i].hi;
    }
    return t;
  }

  /// The set shifted later by `dt` (a brake pre-profile in front).
  [[nodiscard]] constexpr DurationSet shifted(double dt) const noexcept {
    DurationSet s = *this;
    s.t_min += dt;
    for (int i = 0; i < n_blocked; ++i) {
      s.blocked[i].lo += dt;
      s.blocked[i].hi += dt;
    }
    return s;
  }
};

}  // namespace softmotion
