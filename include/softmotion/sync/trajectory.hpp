// softmotion — an N-axis trajectory: one profile per axis, one duration
// (ALGORITHM.md §1, §9).
#pragma once

#include <optional>
#include <type_traits>

#include "softmotion/detail/prepared_axis.hpp"
#include "softmotion/profile/duration_set.hpp"
#include "softmotion/profile/profile.hpp"
#include "softmotion/sync/input.hpp"
#include "softmotion/sync/types.hpp"

namespace softmotion {

template <int N>
class Trajectory;

namespace detail {
template <int N>
struct TrajectoryAccess;
}  // namespace detail

/// The output of `calculate`: one Profile per axis.
///
/// Class invariant: every axis's profile starts at the input's current state;
/// with Time or Phase synchronisation every profile lasts `duration()` (to
/// rounding); with None (and for the unsynchronised axes of TimeIfNecessary) an
/// axis that finishes early continues at constant acceleration in `at_time`
/// (Profile::at_time), which is standing still when its target velocity and
/// acceleration are zero, and crosses a velocity limit sooner or later when the
/// target acceleration is not (right after its end when `end_state_holdable` is
/// false). OnlineGenerator continues within the limits instead (docs/online.md
/// "After the end").
/// A fixed-N trajectory holds no heap memory; a Dynamic one allocates only in its
/// constructor and when `calculate` is given another axis count.
template <int N>
class Trajectory {
 public:
  /// Fixed N.
  template <int M = N, std::enable_if_t<M != Dynamic, int> = 0>
  Trajectory() noexcept {
    min_durations_.setZero();
  }
  /// Dynamic N (allocates).
  template <int M = N, std::enable_if_t<M == Dynamic, int> = 0>
  explicit Trajectory(int axes) {
    resize(axes);
  }

  /// Number of axes.
  [[nodiscard]] int axes() const noexcept { return static_cast<int>(min_durations_.size()); }
  /// Duration of the whole motion [s].
  [[nodiscard]] double duration() const noexcept { return duration_; }

  /// Position, velocity, acceleration and jerk of every axis at time `t` [s].
  /// Before 0: the start. After an axis's profile ends: its end state continued with
  /// zero jerk, at constant acceleration (Profile::at_time): a constant velocity for
  /// an end acceleration of zero; otherwise a velocity that crosses a limit sooner or
  /// later — immediately for an end state that is not holdable
  /// (`end_state_holdable`). OnlineGenerator brings the acceleration to zero within
  /// the limits instead (docs/online.md "After the end").
  void at_time(double t, Vector<N>& position, Vector<N>& velocity, Vector<N>& acceleration,
               Vector<N>& jerk) const noexcept {
    for (int i = 0; i < axes(); ++i) {
      const Sample s = profiles_[static_cast<std::size_t>(i)].at_time(t);
      position[i] = s.position;
      velocity[i] = s.velocity;
      acceleration[i] = s.acceleration;
      jerk[i] = s.jerk;
    }
  }
  /// Position, velocity and acceleration at `t`.
  void at_time(double t, Vector<N>& position, Vector<N>& velocity, Vector<N>& acceleration) const noexcept {
    for (int i = 0; i < axes(); ++i) {
      const Sample s = profiles_[static_cast<std::size_t>(i)].at_time(t);
      position[i] = s.position;
      velocity[i] = s.velocity;
      acceleration[i] = s.acceleration;
    }
  }
  /// Position at `t`.
  void at_time(double t, Vector<N>& position) const noexcept {
    for (int i = 0; i < axes(); ++i) position[i] = profiles_[static_cast<std::size_t>(i)].at_time(t).position;
  }

  /// Time-optimal duration of each axis on its own [s] (before synchronisation).
  [[nodiscard]] const Vector<N>& independent_min_durations() const noexcept { return min_durations_; }
  /// The profile of `axis`.
  [[nodiscard]] const Profile& profile(int axis) const noexcept { return profiles_[static_cast<std::size_t>(axis)]; }
  /// Feasible durations of `axis` on its own (ALGORITHM.md §6). With Phase
  /// synchronisation, the set of the straight-line motion. Exact when
  /// `has_duration_set(axis)`; otherwise its `t_min` and, at most, the blocked
  /// stretches that refused a common duration the calculation tried (the
  /// calculation did not need the rest: ask for Input::duration_sets = All).
  [[nodiscard]] const DurationSet& duration_set(int axis) const noexcept {
    return sets_[static_cast<std::size_t>(axis)];
  }
  /// True when duration_set(axis) was computed (always with DurationSets::All;
  /// for a motion that starts or ends at rest, whose set has no blocked interval —
  /// not for a moving start already at its resting target within the tolerances,
  /// whose hold of 0 s drifts off it: detail::resting_set_is_known).
  [[nodiscard]] bool has_duration_set(int axis) const noexcept { return set_known_[static_cast<std::size_t>(axis)]; }
  /// Position extrema of `axis` over [0, duration()] with their times.
  [[nodiscard]] PositionExtrema position_extrema(int axis) const noexcept {
    return profiles_[static_cast<std::size_t>(axis)].position_extrema();
  }
  /// First time `axis` is at `position`, or nullopt.
  [[nodiscard]] std::optional<double> first_time_at_position(int axis, double position) const noexcept {
    return profiles_[static_cast<std::size_t>(axis)].first_time_at_position(position);
  }
  /// True when the target state of `axis` can be held within its limits (`holdable`):
  /// false for a target whose acceleration cannot return to zero before its velocity
  /// crosses a limit, which calculate() accepts unless Input::require_holdable_target
  /// is set. After the end such an axis must brake (OnlineGenerator does, docs/online.md
  /// "After the end"); `at_time` does not.
  [[nodiscard]] bool end_state_holdable(int axis) const noexcept { return holdable_[static_cast<std::size_t>(axis)]; }
  /// The synchronisation actually applied: Phase requested on non-collinear data
  /// (or with a velocity-controlled axis) falls back to Time.
  [[nodiscard]] Synchronization synchronization() const noexcept { return applied_; }
  /// True when a norm limit could not be applied to a straight line and was
  /// enforced conservatively per axis (norm / sqrt(axes)) instead.
  [[nodiscard]] bool norm_limits_per_axis() const noexcept { return norm_per_axis_; }

  /// Resize (Dynamic only; allocates).
  void resize(int axes) {
    detail::resize_axes<Profile, N>(profiles_, axes);
    detail::resize_axes<DurationSet, N>(sets_, axes);
    detail::resize_axes<bool, N>(set_known_, axes);
    detail::resize_axes<bool, N>(holdable_, axes);
    detail::resize_axes<int, N>(order_, axes);
    detail::resize_axes<detail::PreparedAxis, N>(prepared_, axes);
    detail::resize_axes<N>(min_durations_, axes);
    min_durations_.setZero();
  }

 private:
  friend struct detail::TrajectoryAccess<N>;
  AxisArray<Profile, N> profiles_{};
  AxisArray<DurationSet, N> sets_{};
  AxisArray<bool, N> set_known_{};
  AxisArray<bool, N> holdable_{};
  AxisArray<int, N> order_{};  // the calculation's scratch: axes by increasing own optimum
  AxisArray<detail::PreparedAxis, N> prepared_{};  // the calculation's scratch: each axis's set-up
  Vector<N> min_durations_;
  double duration_ = 0.0;
  Synchronization applied_ = Synchronization::Time;
  bool norm_per_axis_ = false;
};

namespace detail {
/// The calculation's write access to a Trajectory (not API).
template <int N>
struct TrajectoryAccess {
  static Profile& profile(Trajectory<N>& t, int i) noexcept { return t.profiles_[static_cast<std::size_t>(i)]; }
  static DurationSet& set(Trajectory<N>& t, int i) noexcept { return t.sets_[static_cast<std::size_t>(i)]; }
  static void set_known(Trajectory<N>& t, int i, bool known) noexcept { t.set_known_[static_cast<std::size_t>(i)] = known; }
  static void set_holdable(Trajectory<N>& t, int i, bool holdable) noexcept {
    t.holdable_[static_cast<std::size_t>(i)] = holdable;
  }
  static Vector<N>& min_durations(Trajectory<N>& t) noexcept { return t.min_durations_; }
  static int& order(Trajectory<N>& t, int k) noexcept { return t.order_[static_cast<std::size_t>(k)]; }
  static PreparedAxis& prepared(Trajectory<N>& t, int i) noexcept { return t.prepared_[static_cast<std::size_t>(i)]; }
  static void finish(Trajectory<N>& t, double duration, Synchronization applied, bool norm_per_axis) noexcept {
    t.duration_ = duration;
    t.applied_ = applied;
    t.norm_per_axis_ = norm_per_axis;
  }
};
}  // namespace detail

/// A trajectory of `axes` axes, for code generic in N (a fixed N ignores `axes`).
template <int N>
[[nodiscard]] Trajectory<N> make_trajectory(int axes) {
  if constexpr (N == Dynamic) {
    return Trajectory<N>(axes);
  } else {
    (void)axes;
    return Trajectory<N>();
  }
}

}  // namespace softmotion
