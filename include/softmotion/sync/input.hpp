// softmotion — input of an N-axis calculation (ALGORITHM.md §9).
//
// Field names are those of the `softmotion` CLI (and of other jerk-limited
// generators), so problems move between tools unchanged.
#pragma once

#include <optional>
#include <type_traits>

#include "softmotion/sync/types.hpp"

namespace softmotion {

/// How the axes are coordinated (paper §III-B).
enum class Synchronization : int {
  Time = 0,             ///< All axes finish together at the smallest common feasible duration (the paper's T_imp).
  TimeIfNecessary = 1,  ///< Only axes with a nonzero target velocity or acceleration are synchronised.
  Phase = 2,            ///< Straight line when the data are collinear (else Time, reported).
  None = 3,             ///< Every axis time-optimal; the trajectory lasts as long as the slowest.
};

/// What an axis is commanded to reach.
enum class ControlInterface : int {
  Position = 0,  ///< Target position, velocity and acceleration.
  Velocity = 1,  ///< Target velocity and acceleration; the position is free (paper §IV-B).
};

/// Whether the synchronised duration may be any real or must be a multiple of the control period.
enum class DurationDiscretization : int {
  Continuous = 0,
  Discrete = 1,  ///< The smallest feasible multiple of `control_period`.
};

/// Which per-axis duration sets `calculate` computes (Trajectory::duration_set).
enum class DurationSets : int {
  AsNeeded = 0,  ///< Only those the synchronisation needs: an axis that accepts the common duration at once is
                 ///< never asked for its set (the fast default; Trajectory::has_duration_set tells which exist).
  All = 1,       ///< Every axis (the data of the paper's Fig. 9; costs one full step-1 enumeration per axis).
};

/// Limits on the norms of the velocity, acceleration and jerk vectors (a tool's
/// speed next to people: human-robot safety limits are on |v|, not on each axis).
struct NormLimits {
  double max_velocity = 0.0;      ///< [unit/s]   > 0, bound on |v|
  double max_acceleration = 0.0;  ///< [unit/s²]  > 0, bound on |a|
  double max_jerk = 0.0;          ///< [unit/s³]  > 0, bound on |j|
};

/// Input of `calculate`. Every vector has one entry per axis; a Dynamic input is
/// sized by its constructor. Vectors start at zero (limits too: they must be set).
template <int N>
struct Input {
  Vector<N> current_position;      ///< [unit] start position
  Vector<N> current_velocity;      ///< [unit/s] start velocity (may lie outside the limits: the axis brakes first)
  Vector<N> current_acceleration;  ///< [unit/s²] start acceleration (likewise)
  Vector<N> target_position;       ///< [unit] target position (ignored by velocity-controlled axes)
  Vector<N> target_velocity;       ///< [unit/s] target velocity, within [min_velocity, max_velocity]
  Vector<N> target_acceleration;   ///< [unit/s²] target acceleration, within the limits (docs/math/reachability.md)
  Vector<N> max_velocity;          ///< [unit/s] > 0
  Vector<N> max_acceleration;      ///< [unit/s²] > 0
  Vector<N> max_jerk;              ///< [unit/s³] > 0
  std::optional<Vector<N>> min_velocity;      ///< [unit/s] <= 0; default -max_velocity
  std::optional<Vector<N>> min_acceleration;  ///< [unit/s²] < 0; default -max_acceleration

  Synchronization synchronization = Synchronization::Time;  ///< how the axes are coordinated
  ControlInterface control_interface = ControlInterface::Position;      ///< for every axis ...
  std::optional<AxisArray<ControlInterface, N>> per_axis_control_interface;  ///< ... unless given per axis
  std::optional<NormLimits> norm_limits;  ///< with Phase: limits on |v|, |a|, |j| of the straight line

  /// Refuse (ErrorTargetUnholdable) a target whose acceleration cannot return to zero
  /// within the velocity limits after arriving. By default such a target is planned
  /// (every limit holds up to its end) and Trajectory::end_state_holdable says so.
  bool require_holdable_target = false;

  double minimum_duration = 0.0;  ///< [s] the synchronised duration is at least this
  DurationDiscretization duration_discretization = DurationDiscretization::Continuous;  ///< any duration, or a multiple of control_period
  double control_period = 0.0;    ///< [s] > 0 when the duration is discrete
  DurationSets duration_sets = DurationSets::AsNeeded;  ///< which Trajectory::duration_set are filled

  /// Fixed N: every vector zero.
  template <int M = N, std::enable_if_t<M != Dynamic, int> = 0>
  Input() noexcept {
    set_zero();
  }
  /// Dynamic N: `axes` entries per vector (allocates).
  template <int M = N, std::enable_if_t<M == Dynamic, int> = 0>
  explicit Input(int axes) {
    resize(axes);
  }

  /// Number of axes (the size of current_position).
  [[nodiscard]] int axes() const noexcept { return static_cast<int>(current_position.size()); }

  /// Control interface of `axis`.
  [[nodiscard]] ControlInterface interface_of(int axis) const noexcept {
    return per_axis_control_interface ? (*per_axis_control_interface)[static_cast<std::size_t>(axis)]
                                      : control_interface;
  }

  /// Resize every vector (Dynamic only; allocates) and zero it.
  void resize(int axes) {
    for (Vector<N>* v : {&current_position, &current_velocity, &current_acceleration, &target_position,
                         &target_velocity, &target_acceleration, &max_velocity, &max_acceleration, &max_jerk}) {
      detail::resize_axes<N>(*v, axes);
    }
    set_zero();
  }

 private:
  void set_zero() noexcept {
    for (Vector<N>* v : {&current_position, &current_velocity, &current_acceleration, &target_position,
                         &target_velocity, &target_acceleration, &max_velocity, &max_acceleration, &max_jerk}) {
      v->setZero();
    }
  }
};

/// An input of `axes` axes, for code generic in N (a fixed N ignores `axes`).
template <int N>
[[nodiscard]] Input<N> make_input(int axes) {
  if constexpr (N == Dynamic) {
    return Input<N>(axes);
  } else {
    (void)axes;
    return Input<N>();
  }
}

}  // namespace softmotion
