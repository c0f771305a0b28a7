// softmotion — output of one online control cycle (ALGORITHM.md §12).
#pragma once

#include <type_traits>

#include "softmotion/sync/input.hpp"
#include "softmotion/sync/trajectory.hpp"

namespace softmotion {

/// What `OnlineGenerator::update` produces each control cycle.
template <int N>
struct Output {
  Vector<N> new_position;      ///< [unit] position to command this cycle
  Vector<N> new_velocity;      ///< [unit/s] velocity to command this cycle
  Vector<N> new_acceleration;  ///< [unit/s²] acceleration to command this cycle
  Vector<N> new_jerk;          ///< [unit/s³] jerk during this cycle
  double time = 0.0;                     ///< [s] time reached in the current trajectory
  bool new_calculation = false;          ///< true when this cycle re-planned
  double calculation_duration_us = 0.0;  ///< [µs] time spent re-planning this cycle (0 otherwise)
  Trajectory<N> trajectory;              ///< the trajectory being followed

  /// Fixed N.
  template <int M = N, std::enable_if_t<M != Dynamic, int> = 0>
  Output() noexcept {
    zero();
  }
  /// Dynamic N (allocates).
  template <int M = N, std::enable_if_t<M == Dynamic, int> = 0>
  explicit Output(int axes) : trajectory(axes) {
    for (Vector<N>* v : {&new_position, &new_velocity, &new_acceleration, &new_jerk}) v->resize(axes);
    zero();
  }

  /// Carry the new state into the next cycle's input (its current state).
  void pass_to_input(Input<N>& input) const noexcept {
    input.current_position = new_position;
    input.current_velocity = new_velocity;
    input.current_acceleration = new_acceleration;
  }

 private:
  void zero() noexcept {
    for (Vector<N>* v : {&new_position, &new_velocity, &new_acceleration, &new_jerk}) v->setZero();
  }
};

}  // namespace softmotion
