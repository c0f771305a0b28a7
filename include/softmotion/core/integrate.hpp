// softmotion — exact integration of one constant-jerk phase (ALGORITHM.md §1).
#pragma once

#include "softmotion/core/magnitude.hpp"
#include "softmotion/core/state.hpp"

namespace softmotion {

/// `a + t j`, returned as exactly 0 when it is zero within the rounding error of
/// its summands (32 ulps: closed-form durations carry a few ulps each).
///
/// A jerk ramp that should end at a = 0 (the start of a cruise) ends at about
/// 1e-16 in floating point; over a cruise of hours that residue would drift the
/// velocity past its limit. Zero is the only value snapped.
[[nodiscard]] constexpr double accumulate_acceleration(double a, double t, double j) noexcept {
  const double tj = t * j;
  const double r = a + tj;
  return detail::magnitude(r) <= 7.2e-15 * (detail::magnitude(a) + detail::magnitude(tj)) ? 0.0 : r;  // 32 ulps
}

/// State after `t` seconds of constant jerk `j` from `s`
/// (the acceleration through accumulate_acceleration):
/// `a + j t`, `v + a t + j t²/2`, `p + v t + a t²/2 + j t³/6` (paper §III-A.1).
[[nodiscard]] constexpr State integrate(const State& s, double t, double j) noexcept {
  return State{s.position + t * (s.velocity + t * (0.5 * s.acceleration + t * (j / 6.0))),
               s.velocity + t * (s.acceleration + t * (0.5 * j)),
               accumulate_acceleration(s.acceleration, t, j)};
}

/// Sample (state and jerk) after `t` seconds of constant jerk `j` from `s`.
[[nodiscard]] constexpr Sample integrate_sample(const State& s, double t, double j) noexcept {
  return Sample{s.position + t * (s.velocity + t * (0.5 * s.acceleration + t * (j / 6.0))),
                s.velocity + t * (s.acceleration + t * (0.5 * j)),
                s.acceleration + t * j, j};
}

}  // namespace softmotion
