// softmotion — exact largest norms of the rates of three chart coordinates
// (internal; docs/math/pose.md §5).
//
// Between the merged phase borders of three profiles every coordinate has
// constant jerk, so on each piece x⃛ is constant, ẍ(τ) = a + j τ and
// ẋ(τ) = v + a τ + j τ²/2. Hence |x⃛| is piecewise constant, |ẍ|² is a convex
// quadratic (largest at a piece end), and |ẋ|² is a quartic whose interior
// maxima are roots of d|ẋ|²/dτ = 2 ẋ·ẍ, a cubic. Components of B ẋ (B a fixed
// matrix) are quadratics, largest at a piece end or at their vertex.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "softmotion/detail/roots.hpp"
#include "softmotion/pose/so3_bounds.hpp"
#include "softmotion/sync/trajectory.hpp"

namespace softmotion::detail {

/// Largest norms and world components of (ẋ, ẍ, x⃛) of three chart axes over [0, T].
struct GroupExtrema {
  double velocity = 0.0, acceleration = 0.0, jerk = 0.0;  ///< sup |ẋ|, sup |ẍ|, sup |x⃛|
  Eigen::Vector3d velocity_component = Eigen::Vector3d::Zero();      ///< sup |(B ẋ)_i|
  Eigen::Vector3d acceleration_component = Eigen::Vector3d::Zero();  ///< sup |(B ẍ)_i|
  Eigen::Vector3d jerk_component = Eigen::Vector3d::Zero();          ///< sup |(B x⃛)_i|
};

/// Call f(x, v, a, j, h) for every piece of constant jerk of axes first .. first+2 of
/// `t` over [0, t.duration()]: x, v, a the state at the piece's start, j its jerk, h
/// its length; then the end state as a piece of length 0 (PoseTrajectory::at_time at
/// and after T).
template <class F>
void for_each_piece(const Trajectory<6>& t, int first, F&& f) noexcept {
  constexpr int kMax = 3 * (Profile::kMaxPhases + 1) + 2;
  double cuts[kMax];
  int n = 0;
  const double T = t.duration();
  cuts[n++] = 0.0;
  cuts[n++] = T;
  for (int i = 0; i < 3; ++i) {
    const Profile& p = t.profile(first + i);
    for (int k = 1; k < p.phase_count(); ++k) {
      const double s = p.phase_start_time(k);
      if (s > 0 && s < T) cuts[n++] = s;
    }
  }
  std::sort(cuts, cuts + n);
  for (int k = 0; k + 1 < n; ++k) {
    const double t0 = cuts[k], h = cuts[k + 1] - t0;
    if (!(h > 0)) continue;
    Eigen::Vector3d x, v, a, j;
    for (int i = 0; i < 3; ++i) {
      const Profile& p = t.profile(first + i);
      const Sample s = p.at_time(t0);
      x[i] = s.position;
      v[i] = s.velocity;
      a[i] = s.acceleration;
      // The jerk at_time reports on the whole piece [t0, t0 + h): the phase containing
      // t0 (Profile::at_time's phases are half-open, and no border of this axis lies
      // inside the piece). Not the midpoint t0 + h/2: for a piece shorter than two ulps
      // of t0 (phases of 1e-13 s at t = 3214 s, fuzz_pose) the midpoint rounds to
      // t0 + h and takes the jerk of the next phase, so a combination of jerks that
      // at_time(t0) returns was never bounded (sampled |dα/dt| 159110 above the
      // certified 153886).
      j[i] = s.jerk;
    }
    f(x, v, a, j, h);
  }
  // The end: PoseTrajectory::at_time(T) samples every coordinate at its own end state
  // (a profile may last an ulp longer than T, past the last piece), with zero jerk.
  // For a motion of zero duration this is the start.
  Eigen::Vector3d x, v, a;
  for (int i = 0; i < 3; ++i) {
    const Profile& p = t.profile(first + i);
    const Sample s = p.at_time(std::fmax(T, p.duration()));
    x[i] = s.position;
    v[i] = s.velocity;
    a[i] = s.acceleration;
  }
  f(x, v, a, Eigen::Vector3d::Zero(), 0.0);
}

inline Eigen::Vector3d velocity_in_piece(const Eigen::Vector3d& v, const Eigen::Vector3d& a, const Eigen::Vector3d& j,
                                         double tau) noexcept {
  return v + tau * (a + 0.5 * tau * j);
}

/// sup |ẋ| over one piece: the ends, and the roots of d|ẋ|²/dτ / 2 = Σ (v + aτ + jτ²/2)(a + jτ).
inline double piece_speed(const Eigen::Vector3d& v, const Eigen::Vector3d& a, const Eigen::Vector3d& j, double h) noexcept {
  double best = std::fmax(v.norm(), velocity_in_piece(v, a, j, h).norm());
  const double c[4] = {0.5 * j.squaredNorm(), 1.5 * a.dot(j), a.squaredNorm() + v.dot(j), v.dot(a)};
  double r[3];
  const int m = roots_in_interval(c, 3, 0.0, h, r);
  for (int q = 0; q < m; ++q) best = std::fmax(best, velocity_in_piece(v, a, j, r[q]).norm());
  return best;
}

/// The extrema of axes first .. first+2 of `t` over [0, t.duration()]; components in
/// the frame `B` (world = B chart).
inline GroupExtrema group_extrema(const Trajectory<6>& t, int first, const Eigen::Matrix3d& B) noexcept {
  GroupExtrema e;
  for_each_piece(t, first, [&](const Eigen::Vector3d&, const Eigen::Vector3d& v, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& j, double h) {
    const Eigen::Vector3d a1 = a + h * j, v1 = velocity_in_piece(v, a, j, h);
    e.jerk = std::fmax(e.jerk, j.norm());
    e.acceleration = std::fmax(e.acceleration, std::fmax(a.norm(), a1.norm()));
    e.velocity = std::fmax(e.velocity, piece_speed(v, a, j, h));
    const Eigen::Vector3d wv = B * v, wa = B * a, wj = B * j;
    e.jerk_component = e.jerk_component.cwiseMax(wj.cwiseAbs());
    e.acceleration_component = e.acceleration_component.cwiseMax(wa.cwiseAbs()).cwiseMax((B * a1).cwiseAbs());
    e.velocity_component = e.velocity_component.cwiseMax(wv.cwiseAbs()).cwiseMax((B * v1).cwiseAbs());
    for (int i = 0; i < 3; ++i) {
      if (wj[i] == 0) continue;
      const double tau = -wa[i] / wj[i];
      if (tau > 0 && tau < h) {
        e.velocity_component[i] = std::fmax(e.velocity_component[i], std::fabs(wv[i] + 0.5 * wa[i] * tau));
      }
    }
  });
  return e;
}

/// Bounds on |ω|, |α|, |dα/dt| of the rotation coordinates first .. first+2 (the
/// rotation vector in an orthonormal basis), piece by piece with the bound
/// |r| <= |r(t_k)| + h sup|ṙ| of each piece, so that the Jacobian terms count only as
/// much as the angle reached (they vanish at the anchor).
inline AngularBounds rotation_bounds(const Trajectory<6>& t, int first) noexcept {
  AngularBounds b;
  for_each_piece(t, first, [&](const Eigen::Vector3d& x, const Eigen::Vector3d& v, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& j, double h) {
    const double speed = piece_speed(v, a, j, h);
    const double acceleration = std::fmax(a.norm(), (a + h * j).norm());
    const AngularBounds p = so3::angular_bounds(speed, acceleration, j.norm(), x.norm() + h * speed);
    b.max_velocity = std::fmax(b.max_velocity, p.max_velocity);
    b.max_acceleration = std::fmax(b.max_acceleration, p.max_acceleration);
    b.max_jerk = std::fmax(b.max_jerk, p.max_jerk);
  });
  return b;
}

}  // namespace softmotion::detail
