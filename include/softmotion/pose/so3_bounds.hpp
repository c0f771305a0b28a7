// softmotion — what limits on the rotation-vector rates mean for |ω|, |α| and the
// angular jerk (docs/math/pose.md §4; constants from docs/derivations/so3_bounds.py).
//
// In the rotation-vector formulation the solver bounds ṙ, r̈, r⃛, not ω, α, ζ.
// With ω = J ṙ, α = J r̈ + H[ṙ,ṙ], ζ = J r⃛ + H[r̈,ṙ] + 2H[ṙ,r̈] + C[ṙ] (so3.hpp)
// and ‖J‖ = 1, for every r (not only |r| <= π):
//   |ω| <= |ṙ|
//   |α| <= |r̈| + c1 |ṙ|²
//   |ζ| <= |r⃛| + c2 |ṙ| |r̈| + c3 |ṙ|³
// so bounds on the norms of ṙ, r̈, r⃛ chosen with these constants keep the user's
// angular limits. The constants are suprema over every angle and direction,
// evaluated on a grid with a closed-form tail bound and a margin (the script).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "softmotion/pose/pose_types.hpp"

namespace softmotion::so3 {

/// c1 >= sup |H[x,x]| / |x|² = 1/π (reached at θ = π).
inline constexpr double kJacobianRateBound = 0.3184;
/// c2 >= sup |H[y,x] + 2H[x,y]| / (|x||y|) = 0.9783 (θ ≈ 2.99); 1/2 at θ = 0.
inline constexpr double kJerkBilinearBound = 0.99;
/// c3 >= sup |C[x]| / |x|³ = 0.1642 (θ ≈ 3.23).
inline constexpr double kJerkCubicBound = 0.166;

/// Near the anchor the Jacobian terms vanish like θ = |r|: c1(θ) <= kS1 θ,
/// c2(θ) <= 1/2 + kS2 θ (at r = 0, ζ = r⃛ + ½ ṙ×r̈), c3(θ) <= kS3 θ.
inline constexpr double kJacobianRateSlope = 0.16668;   ///< kS1 >= sup c1(θ)/θ = 1/6 (θ -> 0)
inline constexpr double kJerkBilinearSlope = 0.1985;    ///< kS2 >= sup (c2(θ) - 1/2)/θ = 0.1965
inline constexpr double kJerkCubicSlope = 0.0862;       ///< kS3 >= sup c3(θ)/θ = 0.0853

/// The sound bounds on |ω|, |α|, |dα/dt| of a motion whose rotation-vector rates
/// satisfy |ṙ| <= velocity, |r̈| <= acceleration, |r⃛| <= jerk, while |r| <= theta
/// (any r when theta is omitted).
[[nodiscard]] inline AngularBounds angular_bounds(double velocity, double acceleration, double jerk,
                                                  double theta = std::numeric_limits<double>::infinity()) noexcept {
  const double c1 = std::fmin(kJacobianRateBound, kJacobianRateSlope * theta);
  const double c2 = std::fmin(kJerkBilinearBound, 0.5 + kJerkBilinearSlope * theta);
  const double c3 = std::fmin(kJerkCubicBound, kJerkCubicSlope * theta);
  return AngularBounds{velocity, acceleration + c1 * velocity * velocity,
                       jerk + c2 * velocity * acceleration + c3 * velocity * velocity * velocity};
}

}  // namespace softmotion::so3

namespace softmotion {

/// Radii of the balls |ṙ| <= velocity, |r̈| <= acceleration_*, |r⃛| <= jerk in which a
/// rotation-vector plan keeps the user's angular limits (so3::angular_bounds of
/// (velocity, acceleration_cap, jerk) is within them).
///
/// `acceleration_target` < `acceleration_cap` leaves room for the Jacobian term: a
/// state produced by one plan has |α| <= acceleration_target + c1 velocity², which
/// the next plan (re-anchored there, r̈ = α) can still contain within the cap.
struct RotationVectorBudget {
  double velocity = 0.0;             ///< [rad/s]   bound on |ṙ| (<= max |ω|)
  double acceleration_target = 0.0;  ///< [rad/s²]  what a plan aims for on |r̈|
  double acceleration_cap = 0.0;     ///< [rad/s²]  the most |r̈| may reach and keep the limits
  double jerk = 0.0;                 ///< [rad/s³]  bound on |r⃛|
};

/// The budget for angular limits (all > 0): velocity = max |ω| unless the Jacobian
/// terms would then take more than a quarter of the acceleration or half of the
/// jerk (fast rotations with low acceleration or jerk limits): then lower.
[[nodiscard]] inline RotationVectorBudget rotation_vector_budget(double max_velocity, double max_acceleration,
                                                                 double max_jerk) noexcept {
  using namespace so3;
  RotationVectorBudget b;
  b.velocity = std::min({max_velocity, std::sqrt(max_acceleration / (8.0 * kJacobianRateBound)),
                         max_jerk / (4.0 * kJerkBilinearBound * max_acceleration),
                         std::cbrt(max_jerk / (4.0 * kJerkCubicBound))});
  const double v2 = b.velocity * b.velocity;
  b.acceleration_target = max_acceleration - 3.0 * kJacobianRateBound * v2;  // >= 5/8 of the limit
  b.acceleration_cap = max_acceleration - kJacobianRateBound * v2;
  b.jerk = max_jerk - kJerkBilinearBound * b.velocity * b.acceleration_cap - kJerkCubicBound * v2 * b.velocity;  // >= 1/2
  return b;
}

}  // namespace softmotion
