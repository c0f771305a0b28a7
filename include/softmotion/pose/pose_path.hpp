// softmotion — pose paths through via poses: the path layer (paper §III-B.2,
// ALGORITHM.md §10) on six chart coordinates (x, y, z, r), r the rotation vector
// relative to the first orientation (docs/math/pose.md §7).
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "softmotion/path/path_planner.hpp"
#include "softmotion/pose/pose_chart.hpp"
#include "softmotion/pose/pose_types.hpp"
#include "softmotion/pose/pose_validate.hpp"
#include "softmotion/pose/so3.hpp"
#include "softmotion/pose/so3_bounds.hpp"

namespace softmotion {

/// Input of `plan_pose_path`.
struct PosePathInput {
  /// P0 (the start, at rest) ... Pn (the end, at rest); at least two poses.
  std::vector<Pose> poses;
  /// Linear and angular limits, checked as validate(PoseInput) checks them; they hold
  /// at every instant of the path.
  PoseLimits limits;
  /// Largest allowed closest approach of the path to each via pose, measured in the
  /// 6-D chart (x, y, z [m], r [rad]): the transitions cut the corners there.
  double corner_tolerance = std::numeric_limits<double>::infinity();
  std::vector<int> stop_at;  ///< via poses (1 .. n-1) where the motion stops exactly
};

/// A motion through via poses (allocates: planned offline; queries do not).
///
/// Invariant: starts at poses.front() and ends at poses.back() at rest, passes
/// exactly through the via poses it stops at, and keeps the user's limits at
/// every instant (the per-coordinate limits are the budget divided by √3, so the
/// norms hold whatever the six coordinates do; docs/math/pose.md §7).
class PosePathTrajectory {
 public:
  /// Duration of the whole motion [s] (0 before a successful plan_pose_path).
  [[nodiscard]] double duration() const noexcept { return path_.duration(); }
  /// State at `t` [s] (at rest before 0 and after the end).
  [[nodiscard]] PoseState at_time(double t) const noexcept {
    Vector<6> c, cd, cdd, cddd;
    path_.at_time(t, c, cd, cdd, cddd);
    return chart_.state(c, cd, cdd, cddd);
  }
  /// The chart: positions in the world frame, rotation vectors relative to poses.front().
  [[nodiscard]] const PoseChart& chart() const noexcept { return chart_; }
  /// The six chart coordinates as a path of the path layer (sections, transition reports).
  [[nodiscard]] const PathTrajectory<6>& coordinates() const noexcept { return path_; }
  /// Chart coordinates of each input pose (rotation vectors unwrapped along the path).
  [[nodiscard]] const std::vector<Vector<6>>& waypoints() const noexcept { return waypoints_; }
  /// Bounds on |ω|, |α|, |dα/dt| over the whole path (within the limits).
  [[nodiscard]] const AngularBounds& angular_bounds() const noexcept { return bounds_; }

  /// Building (the planner's; not needed by users): the path layer's trajectory to fill.
  PathTrajectory<6>& mutable_path() noexcept { return path_; }
  /// Building (the planner's; not needed by users): store the chart, the chart
  /// coordinates of the input poses and the angular bounds. Allocates (moves `waypoints`).
  void set(const PoseChart& chart, std::vector<Vector<6>> waypoints, const AngularBounds& bounds) {
    chart_ = chart;
    waypoints_ = std::move(waypoints);
    bounds_ = bounds;
  }

 private:
  PoseChart chart_;
  PathTrajectory<6> path_;
  std::vector<Vector<6>> waypoints_;
  AngularBounds bounds_;
};

namespace detail {

/// The rotation vector of `q` relative to `q0` nearest to `previous`: among the
/// representatives (θ + 2πn) u of the same rotation, so that consecutive via
/// orientations are joined by the short way round in the chart.
inline Eigen::Vector3d unwrapped_rotation_vector(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q,
                                                 const Eigen::Vector3d& previous) noexcept {
  constexpr double kTwoPi = 6.283185307179586476925;
  const Eigen::Vector3d r = so3::log(q0.conjugate() * q);
  const double theta = r.norm();
  Eigen::Vector3d u;
  if (theta > 0) {
    u = r / theta;
  } else if (previous.norm() > 0) {
    u = previous.normalized();
  } else {
    return r;
  }
  Eigen::Vector3d best = r;
  for (int n = -3; n <= 3; ++n) {
    const Eigen::Vector3d c = (theta + kTwoPi * n) * u;
    if ((c - previous).norm() < (best - previous).norm()) best = c;
  }
  return best;
}

}  // namespace detail

/// Check a pose path input: at least two poses, each finite with a unit quaternion
/// (`value` carries the pose index), the limits (as validate(PoseInput) checks them),
/// a non-negative tolerance, stop indices that are via poses.
[[nodiscard]] inline Validation validate(const PosePathInput& in) noexcept {
  if (in.poses.size() < 2) {
    return Validation{Result::ErrorInvalidWaypoint, Field::IntermediatePoses, -1, static_cast<double>(in.poses.size()),
                      2.0};
  }
  PoseInput limits_only;
  limits_only.limits = in.limits;
  if (const Validation v = validate(limits_only); !v.ok()) return v;
  for (std::size_t k = 0; k < in.poses.size(); ++k) {
    Validation v = detail::check_vector(in.poses[k].position, Field::IntermediatePoses);
    if (v.ok()) v = detail::check_quaternion(in.poses[k].orientation, Field::IntermediatePoses);
    if (!v.ok()) {
      if (v.code != Result::ErrorNonUnitQuaternion) v.value = static_cast<double>(k);  // describe(): "via point k"
      return v;
    }
  }
  if (!(in.corner_tolerance >= 0)) {
    return Validation{Result::ErrorPathTolerance, Field::CornerTolerance, -1, in.corner_tolerance, 0.0};
  }
  for (int s : in.stop_at) {
    if (s < 1 || s >= static_cast<int>(in.poses.size()) - 1) {
      return Validation{Result::ErrorInvalidWaypoint, Field::IntermediatePoses, -1, static_cast<double>(s), 0.0};
    }
  }
  return Validation{};
}

/// Plan the motion through `input.poses`, at rest at both ends, with transitions
/// that cut the corners at the via poses (the path layer on the chart (x, y, z, r)).
/// Allocates. Returns Finished or an error code; `details` names the field.
[[nodiscard]] inline Result plan_pose_path(const PosePathInput& in, PosePathTrajectory& out,
                                           Validation* details = nullptr) {
  const Validation v = validate(in);
  if (!v.ok()) {
    if (details) *details = v;
    return v.code;
  }
  const PoseLimits& l = in.limits;
  PoseChart chart;
  chart.anchor_position.setZero();  // chart positions are world positions
  chart.reference_orientation = detail::unit(in.poses.front().orientation);
  chart.reference_rotation = chart.reference_orientation.toRotationMatrix();

  PathInput<6> p;
  std::vector<Vector<6>> waypoints;
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < in.poses.size(); ++k) {
    if (k > 0) r = detail::unwrapped_rotation_vector(chart.reference_orientation, detail::unit(in.poses[k].orientation), r);
    Vector<6> c;
    c << in.poses[k].position, r;
    p.positions.push_back(c);
    waypoints.push_back(c);
  }
  // Per-coordinate limits: each norm budget divided by √3, so that |x| <= √3 max|x_i|
  // keeps it whatever the segments and transitions do. Linear per-axis limits also
  // hold directly. No re-anchoring happens, so the acceleration budget is the cap.
  const double k3 = 1 / std::sqrt(3.0);
  const RotationVectorBudget b = rotation_vector_budget(l.max_angular_velocity, l.max_angular_acceleration,
                                                        l.max_angular_jerk);
  for (int i = 0; i < 3; ++i) {
    double lv = l.max_linear_velocity[i], la = l.max_linear_acceleration[i], lj = l.max_linear_jerk[i];
    if (l.linear_norm_limits) {
      lv = std::fmin(lv, l.linear_norm_limits->max_velocity * k3);
      la = std::fmin(la, l.linear_norm_limits->max_acceleration * k3);
      lj = std::fmin(lj, l.linear_norm_limits->max_jerk * k3);
    }
    p.max_velocity[i] = lv;
    p.max_acceleration[i] = la;
    p.max_jerk[i] = lj;
    p.max_velocity[3 + i] = b.velocity * k3;
    p.max_acceleration[3 + i] = b.acceleration_cap * k3;
    p.max_jerk[3 + i] = b.jerk * k3;
  }
  p.corner_tolerance = in.corner_tolerance;
  p.stop_at = in.stop_at;
  Validation inner;
  const Result res = plan_path(p, out.mutable_path(), &inner);
  if (res != Result::Finished) {
    if (details) *details = inner.field == Field::IntermediatePositions
                                ? Validation{inner.code, Field::IntermediatePoses, inner.axis, inner.value, inner.bound}
                                : inner;
    return res;
  }
  out.set(chart, std::move(waypoints), so3::angular_bounds(b.velocity, b.acceleration_cap, b.jerk));
  if (details) *details = Validation{};
  return Result::Finished;
}

}  // namespace softmotion
