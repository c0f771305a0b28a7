// softmotion tests — random N-axis inputs (fixed seeds), built from the one-axis generators.
#pragma once

#include <cmath>

#include "softmotion/sync/input.hpp"
#include "softmotion/sync/synchronizer.hpp"
#include "support/random_problems.hpp"

namespace softmotion::testing {

/// Copy a one-axis problem into axis i of an input (min limits always given).
template <int N>
void set_axis(Input<N>& in, int i, const AxisProblem& p) {
  in.current_position[i] = p.current.position;
  in.current_velocity[i] = p.current.velocity;
  in.current_acceleration[i] = p.current.acceleration;
  in.target_position[i] = p.target.position;
  in.target_velocity[i] = p.target.velocity;
  in.target_acceleration[i] = p.target.acceleration;
  in.max_velocity[i] = p.limits.max_velocity;
  in.max_acceleration[i] = p.limits.max_acceleration;
  in.max_jerk[i] = p.limits.max_jerk;
  if (!in.min_velocity) in.min_velocity = -in.max_velocity;
  if (!in.min_acceleration) in.min_acceleration = -in.max_acceleration;
  (*in.min_velocity)[i] = p.limits.min_velocity;
  (*in.min_acceleration)[i] = p.limits.min_acceleration;
}

/// Independent axes, axis i a random one-axis problem of the family `family_of()`
/// draws for it; with probability `rest_share` an axis gets a zero target velocity
/// and acceleration.
template <int N, class FamilyOf>
Input<N> random_axes(Rng& rng, int axes, FamilyOf family_of, double rest_share) {
  Input<N> in = make_input<N>(axes);
  for (int i = 0; i < axes; ++i) {
    AxisProblem p = random_problem(rng, family_of());
    if (rng.chance(rest_share)) {
      p.target.velocity = 0;
      p.target.acceleration = 0;
    }
    set_axis(in, i, p);
  }
  return in;
}

/// Independent axes: each a random one-axis problem of `family`.
template <int N>
Input<N> random_input(Rng& rng, int axes, ProblemFamily family, double rest_share = 0.0) {
  return random_axes<N>(rng, axes, [family] { return family; }, rest_share);
}

/// Independent axes each of its own family: mostly General, some Asymmetric and
/// BrakeStart, and targets that cannot be held or (few: their durations are bounded,
/// so they rarely share one with the other axes) that only some starts reach
/// (Unholdable, SomeStarts: docs/math/reachability.md).
template <int N>
Input<N> random_mixed_input(Rng& rng, int axes, double rest_share = 0.0) {
  return random_axes<N>(
      rng, axes,
      [&rng] {
        const double u = rng.uniform(0, 1);
        return u < 0.55   ? ProblemFamily::General
               : u < 0.67 ? ProblemFamily::Asymmetric
               : u < 0.80 ? ProblemFamily::BrakeStart
               : u < 0.96 ? ProblemFamily::Unholdable
                          : ProblemFamily::SomeStarts;
      },
      rest_share);
}

/// Collinear data: a random one-axis problem along a random unit direction u, with
/// random per-axis limits; the axis problems are x_i = x_i(0) + u_i s.
template <int N>
Input<N> random_line_input(Rng& rng, int axes, Vector<N>& u) {
  Input<N> in = make_input<N>(axes);
  if constexpr (N == Dynamic) u.resize(axes);
  for (int i = 0; i < axes; ++i) u[i] = rng.uniform(-1, 1);
  if (rng.chance(0.2)) u[rng.integer(0, axes - 1)] = 0;  // an axis that does not move
  if (u.norm() < 1e-3) u[0] = 1;
  u /= u.norm();
  // The line problem under unit-ish limits; each axis gets limits at least |u_i| times those.
  // Its target is sometimes one that cannot be held or that only some starts reach.
  const double f = rng.uniform(0, 1);
  AxisProblem s = random_problem(rng, f < 0.7   ? ProblemFamily::General
                                      : f < 0.9 ? ProblemFamily::Unholdable
                                                : ProblemFamily::SomeStarts);
  if (s.limits.min_velocity == 0) s.limits.min_velocity = -s.limits.max_velocity;
  for (int i = 0; i < axes; ++i) {
    AxisProblem p;
    const double ui = u[i];
    p.current = State{rng.uniform(-1, 1), ui * s.current.velocity, ui * s.current.acceleration};
    p.target = State{p.current.position + ui * (s.target.position - s.current.position), ui * s.target.velocity,
                     ui * s.target.acceleration};
    // (Moving against u swaps the directional limits: u_i s' <= v_max_i needs
    // v_max_i >= |u_i| |v_min| of the line when u_i < 0.)
    const double k = std::fabs(ui) * rng.uniform(1.0, 3.0) + 0.1;
    const AxisLimits& l = s.limits;
    p.limits = ui >= 0 ? AxisLimits{l.max_velocity * k, l.min_velocity * k, l.max_acceleration * k,
                                    l.min_acceleration * k, l.max_jerk * k}
                       : AxisLimits{-l.min_velocity * k, -l.max_velocity * k, -l.min_acceleration * k,
                                    -l.max_acceleration * k, l.max_jerk * k};
    // Keep every axis's own target valid under its limits (the line's is).
    set_axis(in, i, p);
  }
  return in;
}

}  // namespace softmotion::testing
