// softmotion tests — random poses, twists and pose limits (fixed seeds, our own
// transforms; shared by the tests and the benchmarks, no GoogleTest).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "softmotion/pose/pose_types.hpp"
#include "support/random_problems.hpp"

namespace softmotion::testing {

/// A uniformly distributed unit quaternion (Shoemake), from our own transforms.
inline Eigen::Quaterniond random_quaternion(Rng& rng) {
  constexpr double kTwoPi = 6.283185307179586476925;
  const double u1 = rng.uniform(0, 1), u2 = rng.uniform(0, kTwoPi), u3 = rng.uniform(0, kTwoPi);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3));
}

inline Eigen::Vector3d random_vector(Rng& rng, double lo, double hi) {
  return Eigen::Vector3d(rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi));
}

inline Eigen::Vector3d random_unit(Rng& rng) {
  Eigen::Vector3d v;
  do {
    v = random_vector(rng, -1, 1);
  } while (v.norm() < 0.1 || v.norm() > 1);
  return v.normalized();
}

/// A vector of norm at most `radius` (uniform direction, norm uniform in [0, radius]).
inline Eigen::Vector3d random_in_ball(Rng& rng, double radius) { return random_unit(rng) * rng.uniform(0, radius); }

/// Random limits: the paper's table scaled by factors in [0.3, 3], per-axis or norm.
inline PoseLimits random_pose_limits(Rng& rng, bool norm) {
  PoseLimits l = PoseLimits::paper();
  for (int i = 0; i < 3; ++i) {
    l.max_linear_velocity[i] *= rng.uniform(0.3, 3);
    l.max_linear_acceleration[i] *= rng.uniform(0.3, 3);
    l.max_linear_jerk[i] *= rng.uniform(0.3, 3);
  }
  l.max_angular_velocity *= rng.uniform(0.3, 3);
  l.max_angular_acceleration *= rng.uniform(0.3, 3);
  l.max_angular_jerk *= rng.uniform(0.3, 3);
  if (norm) {
    l.linear_norm_limits = NormLimits{0.15 * rng.uniform(0.3, 3), 0.3 * rng.uniform(0.3, 3), 0.9 * rng.uniform(0.3, 3)};
    if (rng.chance(0.5)) {
      l.max_linear_velocity.setConstant(std::numeric_limits<double>::infinity());
      l.max_linear_acceleration.setConstant(std::numeric_limits<double>::infinity());
      l.max_linear_jerk.setConstant(std::numeric_limits<double>::infinity());
    }
  }
  return l;
}

}  // namespace softmotion::testing
