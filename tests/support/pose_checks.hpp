// softmotion tests — random poses and independent checks of pose trajectories.
//
// The checks sample a PoseTrajectory densely and measure, independently of the
// chart maths where possible: the unit norm, the limits on |ω|, |α|, |dα/dt| and
// on the linear rates, the start and target states, and the twist against finite
// differences of the sampled poses.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "softmotion/pose/pose_planner.hpp"
#include "softmotion/pose/so3.hpp"
#include "support/random_poses.hpp"

namespace softmotion::testing {

inline std::string format(const Eigen::Vector3d& v) {
  char b[120];
  std::snprintf(b, sizeof b, "[%.17g, %.17g, %.17g]", v.x(), v.y(), v.z());
  return b;
}

inline std::string format(const Eigen::Quaterniond& q) {
  char b[160];
  std::snprintf(b, sizeof b, "[%.17g, %.17g, %.17g, %.17g]", q.w(), q.x(), q.y(), q.z());
  return b;
}

/// The input at full precision (%.17g), as C++ to paste into a regression test.
inline std::string describe_pose_input(const PoseInput& in) {
  std::string s;
  s += "current_pose " + format(in.current_pose.position) + " " + format(in.current_pose.orientation) + "\n";
  s += "current_twist " + format(in.current_twist.linear) + " " + format(in.current_twist.angular) + "\n";
  s += "current_twist_rate " + format(in.current_twist_rate.linear) + " " + format(in.current_twist_rate.angular) + "\n";
  s += "target_pose " + format(in.target_pose.position) + " " + format(in.target_pose.orientation) + "\n";
  s += "target_twist " + format(in.target_twist.linear) + " " + format(in.target_twist.angular) + "\n";
  s += "target_twist_rate " + format(in.target_twist_rate.linear) + " " + format(in.target_twist_rate.angular) + "\n";
  const PoseLimits& l = in.limits;
  s += "linear per axis " + format(l.max_linear_velocity) + " " + format(l.max_linear_acceleration) + " " +
       format(l.max_linear_jerk) + "\n";
  if (l.linear_norm_limits) {
    char b[120];
    std::snprintf(b, sizeof b, "linear norm %.17g %.17g %.17g\n", l.linear_norm_limits->max_velocity,
                  l.linear_norm_limits->max_acceleration, l.linear_norm_limits->max_jerk);
    s += b;
  }
  char b[160];
  std::snprintf(b, sizeof b, "angular %.17g %.17g %.17g, interface %d, sync %d, minimum_duration %.17g\n",
                l.max_angular_velocity, l.max_angular_acceleration, l.max_angular_jerk,
                static_cast<int>(in.control_interface), static_cast<int>(in.synchronization), in.minimum_duration);
  s += b;
  return s;
}

/// Largest rates seen while sampling.
struct PoseSampleMaxima {
  double angular_velocity = 0, angular_acceleration = 0, angular_jerk = 0;
  double linear_velocity = 0, linear_acceleration = 0, linear_jerk = 0;  // norms
  Eigen::Vector3d linear_velocity_axis = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear_acceleration_axis = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear_jerk_axis = Eigen::Vector3d::Zero();
  double norm_error = 0;  // max | |q| - 1 |
  void add(const PoseState& s) {
    angular_velocity = std::fmax(angular_velocity, s.twist.angular.norm());
    angular_acceleration = std::fmax(angular_acceleration, s.twist_rate.angular.norm());
    angular_jerk = std::fmax(angular_jerk, s.twist_jerk.angular.norm());
    linear_velocity = std::fmax(linear_velocity, s.twist.linear.norm());
    linear_acceleration = std::fmax(linear_acceleration, s.twist_rate.linear.norm());
    linear_jerk = std::fmax(linear_jerk, s.twist_jerk.linear.norm());
    linear_velocity_axis = linear_velocity_axis.cwiseMax(s.twist.linear.cwiseAbs());
    linear_acceleration_axis = linear_acceleration_axis.cwiseMax(s.twist_rate.linear.cwiseAbs());
    linear_jerk_axis = linear_jerk_axis.cwiseMax(s.twist_jerk.linear.cwiseAbs());
    norm_error = std::fmax(norm_error, std::fabs(s.pose.orientation.norm() - 1));
  }
};

/// Sample `t` at `samples` instants plus every phase border of every chart axis
/// (and just inside each border, where the jerk of the phase applies).
inline PoseSampleMaxima sample_maxima(const PoseTrajectory& t, int samples = 2000) {
  PoseSampleMaxima m;
  const double T = t.duration();
  for (int k = 0; k <= samples; ++k) m.add(t.at_time(T * k / samples));
  for (int i = 0; i < 6; ++i) {
    const Profile& p = t.coordinates().profile(i);
    for (int k = 0; k <= p.phase_count(); ++k) {
      const double s = p.phase_start_time(k);
      m.add(t.at_time(s));
      m.add(t.at_time(std::fmax(0.0, s - 1e-9)));
      m.add(t.at_time(std::fmin(T, s + 1e-9)));
    }
  }
  return m;
}

/// |ω|, |α|, |dα/dt| and the linear rates within `limits` (relative slack `rel`).
inline ::testing::AssertionResult WithinLimits(const PoseSampleMaxima& m, const PoseLimits& l, double rel = 1e-9) {
  auto fail = [](const char* what, double got, double bound) {
    char b[200];
    std::snprintf(b, sizeof b, "%s = %.17g exceeds %.17g", what, got, bound);
    return ::testing::AssertionFailure() << b;
  };
  const double s = 1 + rel;
  if (m.angular_velocity > l.max_angular_velocity * s) return fail("|w|", m.angular_velocity, l.max_angular_velocity);
  if (m.angular_acceleration > l.max_angular_acceleration * s) {
    return fail("|alpha|", m.angular_acceleration, l.max_angular_acceleration);
  }
  if (m.angular_jerk > l.max_angular_jerk * s) return fail("|dalpha/dt|", m.angular_jerk, l.max_angular_jerk);
  for (int i = 0; i < 3; ++i) {
    if (m.linear_velocity_axis[i] > l.max_linear_velocity[i] * s) {
      return fail("|v_i|", m.linear_velocity_axis[i], l.max_linear_velocity[i]);
    }
    if (m.linear_acceleration_axis[i] > l.max_linear_acceleration[i] * s) {
      return fail("|a_i|", m.linear_acceleration_axis[i], l.max_linear_acceleration[i]);
    }
    if (m.linear_jerk_axis[i] > l.max_linear_jerk[i] * s) return fail("|j_i|", m.linear_jerk_axis[i], l.max_linear_jerk[i]);
  }
  if (l.linear_norm_limits) {
    const NormLimits& n = *l.linear_norm_limits;
    if (m.linear_velocity > n.max_velocity * s) return fail("|v|", m.linear_velocity, n.max_velocity);
    if (m.linear_acceleration > n.max_acceleration * s) return fail("|a|", m.linear_acceleration, n.max_acceleration);
    if (m.linear_jerk > n.max_jerk * s) return fail("|j|", m.linear_jerk, n.max_jerk);
  }
  return ::testing::AssertionSuccess();
}

/// The angular rates within the trajectory's own bounds (which hold even when uncertified).
inline ::testing::AssertionResult WithinBounds(const PoseSampleMaxima& m, const AngularBounds& b, double rel = 1e-9) {
  if (m.angular_velocity > b.max_velocity * (1 + rel) + 1e-15 ||
      m.angular_acceleration > b.max_acceleration * (1 + rel) + 1e-15 ||
      m.angular_jerk > b.max_jerk * (1 + rel) + 1e-15) {
    char s[240];
    std::snprintf(s, sizeof s, "sampled |w| %.17g |alpha| %.17g |jerk| %.17g, bounds %.17g %.17g %.17g",
                  m.angular_velocity, m.angular_acceleration, m.angular_jerk, b.max_velocity, b.max_acceleration,
                  b.max_jerk);
    return ::testing::AssertionFailure() << s;
  }
  return ::testing::AssertionSuccess();
}

/// Pose `got` equals `want`: position within `position_tol` [m], orientation within
/// `angle_tol` [rad] (either quaternion sign).
inline ::testing::AssertionResult PoseNear(const Pose& got, const Pose& want, double position_tol, double angle_tol) {
  const double dp = (got.position - want.position).norm();
  const double da = so3::angle_between(got.orientation, want.orientation);
  if (dp <= position_tol && da <= angle_tol) return ::testing::AssertionSuccess();
  char s[160];
  std::snprintf(s, sizeof s, "position off by %.3e m, orientation by %.3e rad", dp, da);
  return ::testing::AssertionFailure() << s << "\n got " << format(got.position) << " " << format(got.orientation)
                                       << "\n want " << format(want.position) << " " << format(want.orientation);
}

}  // namespace softmotion::testing
