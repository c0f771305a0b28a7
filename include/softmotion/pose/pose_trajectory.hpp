// softmotion — a planned pose motion: six 1-D profiles in a chart, sampled as
// pose, twist, twist rate and twist jerk at any time (docs/math/pose.md §3).
#pragma once

#include <Eigen/Core>

#include "softmotion/pose/pose_chart.hpp"
#include "softmotion/pose/pose_types.hpp"
#include "softmotion/sync/trajectory.hpp"

namespace softmotion {

class PoseTrajectory;

namespace detail {
struct PoseTrajectoryAccess;
}  // namespace detail

/// The output of `plan_pose` (and the trajectory an online pose generator follows).
///
/// Class invariant: the chart coordinates start at 0 (the start pose) with the
/// start twist and twist rate mapped into the chart; every coordinate lasts
/// `duration()`. When `limits_certified()`, every instant satisfies the user's
/// linear limits and |ω| <= max_angular_velocity, |α| <= max_angular_acceleration,
/// |dα/dt| <= max_angular_jerk; `angular_bounds()` always holds (and is within the
/// limits when certified). Holds no heap memory; `at_time` is noexcept.
class PoseTrajectory {
 public:
  PoseTrajectory() noexcept = default;

  /// Duration of the motion [s].
  [[nodiscard]] double duration() const noexcept { return coordinates_.duration(); }

  /// State at `t` [s] (before 0: the start; after the end: the coordinates
  /// continue at constant acceleration, i.e. at rest for a target at rest).
  /// From duration() on, every coordinate is sampled at or after its own end, so
  /// at_time(duration()) is exactly the end state the solver produced.
  [[nodiscard]] PoseState at_time(double t) const noexcept {
    Vector<6> c, cd, cdd, cddd;
    if (t >= duration()) {
      for (int i = 0; i < 6; ++i) {
        const Sample s = end_sample(i, t);
        c[i] = s.position;
        cd[i] = s.velocity;
        cdd[i] = s.acceleration;
        cddd[i] = s.jerk;
      }
    } else {
      coordinates_.at_time(t, c, cd, cdd, cddd);
    }
    return chart_.state(c, cd, cdd, cddd);
  }
  /// Pose only at `t` [s].
  [[nodiscard]] Pose pose_at_time(double t) const noexcept {
    Vector<6> c;
    if (t >= duration()) {
      for (int i = 0; i < 6; ++i) c[i] = end_sample(i, t).position;
    } else {
      coordinates_.at_time(t, c);
    }
    return chart_.pose(c);
  }

  /// FixedAxis (rest to rest, exact) or RotationVector (any start/target twist).
  [[nodiscard]] PoseMethod method() const noexcept { return method_; }
  /// The coordination applied: Time or Phase for FixedAxis; Time for RotationVector.
  [[nodiscard]] PoseSynchronization synchronization() const noexcept { return synchronization_; }
  /// FixedAxis: the world-frame unit axis of the rotation (zero vector when the
  /// orientation does not change). RotationVector: the direction of the target
  /// rotation vector (world frame), zero when there is none (velocity control).
  [[nodiscard]] const Eigen::Vector3d& rotation_axis() const noexcept { return axis_; }
  /// [rad] angle from the start to the target orientation on the short arc, in [0, π].
  [[nodiscard]] double rotation_angle() const noexcept { return angle_; }
  /// [m] straight-line distance from the start to the target position.
  [[nodiscard]] double translation_length() const noexcept { return length_; }
  /// True when the per-coordinate limits given to the solver provably keep the
  /// user's limits (docs/math/pose.md §5). Always true for FixedAxis; false only
  /// when the start state (or a target twist far from the start orientation) does
  /// not fit the conservative budget of the rotation-vector formulation.
  [[nodiscard]] bool limits_certified() const noexcept { return certified_; }
  /// Bounds on |ω|, |α|, |dα/dt| that hold over the whole motion.
  [[nodiscard]] const AngularBounds& angular_bounds() const noexcept { return bounds_; }
  /// The chart: anchor pose and the two bases.
  [[nodiscard]] const PoseChart& chart() const noexcept { return chart_; }
  /// The six chart coordinates (π, ρ) as an ordinary 6-axis trajectory.
  [[nodiscard]] const Trajectory<6>& coordinates() const noexcept { return coordinates_; }

 private:
  friend struct detail::PoseTrajectoryAccess;
  /// Coordinate `i` at `t` >= duration(), at its own end at the earliest. The
  /// synchronised profiles last duration() only to rounding: one may end an ulp of
  /// duration() later (30.599445715194904 s against 30.5994457151949, fuzz_pose),
  /// and at_time(duration()) then fell inside its last jerk phase, an ulp before its
  /// end, with an error of |jerk| × ulp: a twist rate 3.8e-7 off the target for a
  /// jerk of 1.6e8 rad/s³, 400 times the 1-D solver's end tolerance.
  [[nodiscard]] Sample end_sample(int i, double t) const noexcept {
    const Profile& p = coordinates_.profile(i);
    return p.at_time(t > p.duration() ? t : p.duration());
  }
  PoseChart chart_;
  Trajectory<6> coordinates_;
  PoseMethod method_ = PoseMethod::FixedAxis;
  PoseSynchronization synchronization_ = PoseSynchronization::Time;
  Eigen::Vector3d axis_ = Eigen::Vector3d::Zero();
  double angle_ = 0.0;
  double length_ = 0.0;
  bool certified_ = true;
  AngularBounds bounds_;
};

namespace detail {

/// What the planner knows about a pose motion besides its coordinates (not API).
struct PosePlanInfo {
  PoseChart chart;
  PoseMethod method = PoseMethod::FixedAxis;
  PoseSynchronization synchronization = PoseSynchronization::Time;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  double angle = 0.0;
  double length = 0.0;
  bool certified = true;
  AngularBounds bounds;
};

/// The planners' write access to a PoseTrajectory (not API).
struct PoseTrajectoryAccess {
  static Trajectory<6>& coordinates(PoseTrajectory& t) noexcept { return t.coordinates_; }
  static void set(PoseTrajectory& t, const PosePlanInfo& info) noexcept {
    t.chart_ = info.chart;
    t.method_ = info.method;
    t.synchronization_ = info.synchronization;
    t.axis_ = info.axis;
    t.angle_ = info.angle;
    t.length_ = info.length;
    t.certified_ = info.certified;
    t.bounds_ = info.bounds;
  }
};

}  // namespace detail

}  // namespace softmotion
