// softmotion tests — checks of the online generator's output shared by the unit
// and property tests of online/online_generator.hpp.
#pragma once

#include <cmath>

#include "softmotion/core/tolerance.hpp"
#include "softmotion/online/output.hpp"
#include "softmotion/sync/synchronizer.hpp"

namespace softmotion::testing {

/// Whether `out` is at the target of `in` within the end-state tolerances of
/// core/tolerance.hpp (the position of a velocity-controlled axis is free).
template <int N>
bool at_target(const Input<N>& in, const Output<N>& out) {
  for (int i = 0; i < in.axes(); ++i) {
    const double p = in.target_position[i], v = in.target_velocity[i], a = in.target_acceleration[i];
    const AxisLimits l = detail::axis_problem(in, i).limits;
    const double v_scale = std::fmax(l.max_velocity, -l.min_velocity);
    const double a_scale = std::fmax(l.max_acceleration, -l.min_acceleration);
    const bool position = in.interface_of(i) == ControlInterface::Velocity ||
                          std::fabs(out.new_position[i] - p) <= tolerance::scaled(tolerance::kPosition, p);
    if (!position || std::fabs(out.new_velocity[i] - v) > tolerance::scaled(tolerance::kVelocity, v_scale) ||
        std::fabs(out.new_acceleration[i] - a) > tolerance::scaled(tolerance::kAcceleration, a_scale)) {
      return false;
    }
  }
  return true;
}

/// When axis `i` of `traj` is at its end: its profile's end, or the trajectory's if
/// that comes first (by an ulp or two, docs/online.md "After the end").
template <int N>
double end_time(const Trajectory<N>& traj, int i) {
  return std::fmin(traj.profile(i).duration(), traj.duration());
}

/// The motion after the end that docs/online.md "After the end" promises, for axis
/// `i` of `traj` planned from `in`: settle_acceleration from the exact target state
/// (a velocity-controlled axis: its target velocity and acceleration at the
/// profile's end position) under the axis's limits. Returns its answer.
template <int N>
Result after_the_end(const Input<N>& in, const Trajectory<N>& traj, int i, Profile& settle) {
  const AxisProblem ap = detail::axis_problem(in, i);
  const bool free = in.interface_of(i) == ControlInterface::Velocity;
  const State end{free ? traj.profile(i).end_state().position : ap.target.position, ap.target.velocity,
                  ap.target.acceleration};
  return settle_acceleration(end, ap.limits, settle);
}

}  // namespace softmotion::testing
