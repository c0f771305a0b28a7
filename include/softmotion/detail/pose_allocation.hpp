// softmotion — turning a bound on a norm into per-axis limits for the 1-D solver
// (internal; docs/math/pose.md §5).
//
// The solver limits each chart coordinate on its own: |ẋ_i| <= V_i. Any V with
// |V| = sqrt(Σ V_i²) <= R keeps |ẋ| <= R, whatever the axes do, and so is a sound
// way to impose a norm limit R. The choice of the V_i only decides which
// motions are fast: it must contain the data (start and target rates, and the
// slack that keeps the start state from being doomed to leave its box), and
// spends the rest of the budget along the direction of the motion.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace softmotion::detail {

/// Floor of every axis's share, relative to the budget: an axis the motion does not
/// need still gets a valid (positive) limit; the main axis loses 2·kShareFloor².
inline constexpr double kShareFloor = 0.02;

/// Vectors shorter than this (relative to `scale`) count as zero when choosing a basis.
inline constexpr double kBasisZero = 1e-14;

/// Unit vectors closer than this (|x̂ × ŷ|) span one line for motion_basis.
inline constexpr double kParallel = 1e-8;

/// A right-handed orthonormal basis (columns) in which the two vectors x and y both
/// fit in a box of radius max(|x|, |y|): e1 and e2 along the bisectors x̂ + ŷ and
/// x̂ - ŷ. Then x = |x|(cos φ, sin φ, 0), y = |y|(cos φ, -sin φ, 0), and
/// Σ_i max(|x_i|, |y_i|)² = max(|x|, |y|)². One or both zero, or x ∥ y: e1 along
/// whichever is nonzero (y first).
inline Eigen::Matrix3d motion_basis(const Eigen::Vector3d& x, const Eigen::Vector3d& y, double scale) noexcept {
  const double nx = x.norm(), ny = y.norm();
  const double zero = kBasisZero * (scale > 0 ? scale : 1.0);
  Eigen::Matrix3d b = Eigen::Matrix3d::Identity();
  auto from_e1 = [&b](const Eigen::Vector3d& e1) {
    b.col(0) = e1;
    b.col(1) = e1.unitOrthogonal();
    b.col(2) = e1.cross(b.col(1));
  };
  if (nx <= zero && ny <= zero) return b;
  if (nx <= zero) {
    from_e1(y / ny);
    return b;
  }
  if (ny <= zero) {
    from_e1(x / nx);
    return b;
  }
  const Eigen::Vector3d xu = x / nx, yu = y / ny;
  const Eigen::Vector3d s = xu + yu, d = xu - yu;
  // Parallel or opposite (to within the solver's velocity resolution, 1e-8 relative):
  // one line holds both. Nearer than that, the bisector x̂ - ŷ would be a difference of
  // rounding errors.
  if (xu.cross(yu).norm() <= kParallel) {
    from_e1(yu);
    return b;
  }
  b.col(0) = s.normalized();
  // s·d = |x̂|² - |ŷ|² is zero only in exact arithmetic: the rounding of x̂ and ŷ
  // (~1e-16) divided by |s||d| leaves the columns 1e-16/|x̂ - ŷ| from orthogonal, and
  // B Bᵀ ≠ I then moves the start twist the chart reproduces (fuzz_pose: ω and a target
  // ω 1e-5 rad apart gave a start ω off by 1.4e-9 of 150 rad/s). Remove the e1 part.
  b.col(1) = (d - d.dot(b.col(0)) * b.col(0)).normalized();
  b.col(2) = b.col(0).cross(b.col(1));
  return b;
}

/// Per-axis limits whose norm is a budget.
struct BallAllocation {
  Eigen::Vector3d limit = Eigen::Vector3d::Zero();  ///< per-axis limits (> 0)
  bool fits = true;                                 ///< |limit| <= target: the budget holds whatever the axes do
};

/// Per-axis limits V_i >= need_i for a norm budget `target`, spending it along `want`
/// (every want_i > 0; |want| need not be 1):
///  * spread > 0: V_i = max(need_i, spread target ŵ_i). Each axis gets its share of
///    the whole budget, and more where the start state needs it. |V| may exceed the
///    target: the start's excess decays (the jerk takes it back) while the motion needs
///    room elsewhere, which a box of radius `target` could not give. Such a plan is
///    certified, or not, from its actual extrema (pose_planner.hpp, certify).
///  * spread = 0: V_i = sqrt(need_i² + k want_i²) with |V| = target when the needs fit
///    (Σ need² < target²), so that |x(t)| <= target whatever the axes do; otherwise as
///    with spread 1.
inline BallAllocation allocate_ball(const Eigen::Vector3d& need, const Eigen::Vector3d& want, double target,
                                    double spread) noexcept {
  BallAllocation out;
  const double n2 = need.squaredNorm(), t2 = target * target;
  if (spread == 0 && n2 < t2) {
    const double k = (t2 - n2) / want.squaredNorm();
    for (int i = 0; i < 3; ++i) out.limit[i] = std::sqrt(need[i] * need[i] + k * want[i] * want[i]);
    return out;
  }
  const double k = (spread == 0 ? 1.0 : spread) * target / want.norm();
  for (int i = 0; i < 3; ++i) out.limit[i] = std::fmax(need[i], k * want[i]);
  out.fits = out.limit.squaredNorm() <= t2 * (1 + 1e-12);
  return out;
}

/// Share of the budget for each axis: the floor plus the weights (>= 0).
inline Eigen::Vector3d shares(const Eigen::Vector3d& weights) noexcept {
  const double n = weights.norm();
  Eigen::Vector3d w = Eigen::Vector3d::Constant(kShareFloor);
  if (n > 0) w += weights / n;
  return w;
}

/// The velocity one axis needs in its box: the target's, plus the velocity still to
/// come before the target acceleration is reached (a²/(2j)); the start's, and where
/// its acceleration takes it before the jerk can bring that to zero,
/// v0 + sign(a0) a0²/(2j) (the solver's "doomed" test, ALGORITHM.md §5).
inline double velocity_need(double v0, double a0, double vf, double af, double jerk) noexcept {
  const double coast = v0 + (a0 < 0 ? -1.0 : 1.0) * a0 * a0 / (2 * jerk);
  const double start = std::fmax(std::fabs(v0), std::fabs(coast));
  const double target = std::fabs(vf) + af * af / (2 * jerk);
  return std::fmax(start, target);
}

}  // namespace softmotion::detail
