// softmotion — value types of the pose layer: pose, twist, limits, the input of a
// pose motion and the state sampled from one (paper §IV-A, ALGORITHM.md §11).
//
// Frames follow Sophus: a Pose is world_T_tool (the tool's position and
// orientation in the world frame); twists are expressed in the world frame, with
// the linear part the velocity of the tool's origin — what a Cartesian velocity
// controller of an arm takes.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <optional>

#include "softmotion/sync/input.hpp"

namespace softmotion {

/// Position and orientation of the tool in the world frame (world_T_tool).
/// Invariant checked by `validate`: `orientation` has unit norm within
/// tolerance::kQuaternionNorm (q and -q are the same orientation).
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();                  ///< [m] world_p_tool
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();   ///< world_q_tool (w, x, y, z)
};

/// Linear and angular velocity of the tool, both in the world frame. The same type
/// carries the twist rate (linear and angular acceleration) and its derivative.
struct Twist {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   ///< [m/s] (rate: [m/s²], jerk: [m/s³])
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  ///< [rad/s] ω (rate: α [rad/s²], jerk: [rad/s³])
};

/// Limits of a pose motion.
///
/// Linear: per world axis (what a gantry or each Cartesian direction allows), and/or
/// on the norms |v|, |a|, |j| of the tool's linear velocity, acceleration and jerk
/// (human-robot speed limits). A per-axis value may be +infinity when norm limits are
/// given. Angular: on the norms |ω|, |α| and |dα/dt| (the angular jerk) — a rotation
/// has no meaningful "per axis" limit, since its axes turn with the tool.
/// Invariant checked by `validate`: finite positive angular limits; per-axis linear
/// limits positive (finite unless norm limits are set); norm limits finite positive.
struct PoseLimits {
  Eigen::Vector3d max_linear_velocity = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());  ///< [m/s]
  Eigen::Vector3d max_linear_acceleration = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());  ///< [m/s²]
  Eigen::Vector3d max_linear_jerk = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());  ///< [m/s³]
  std::optional<NormLimits> linear_norm_limits;  ///< [m/s, m/s², m/s³] bounds on |v|, |a|, |j|
  double max_angular_velocity = 0.0;      ///< [rad/s]  > 0, bound on |ω|
  double max_angular_acceleration = 0.0;  ///< [rad/s²] > 0, bound on |α|
  double max_angular_jerk = 0.0;          ///< [rad/s³] > 0, bound on |dα/dt|

  /// The table of paper §IV-A (the Jido arm): 0.15 m/s, 0.3 m/s², 0.9 m/s³ per
  /// linear axis and 0.1 rad/s, 0.2 rad/s², 0.6 rad/s³ on the rotation.
  [[nodiscard]] static PoseLimits paper() noexcept {
    PoseLimits l;
    l.max_linear_velocity.setConstant(0.15);
    l.max_linear_acceleration.setConstant(0.3);
    l.max_linear_jerk.setConstant(0.9);
    l.max_angular_velocity = 0.1;
    l.max_angular_acceleration = 0.2;
    l.max_angular_jerk = 0.6;
    return l;
  }
};

/// How translation and rotation are coordinated in a point-to-point move.
enum class PoseSynchronization : int {
  Time = 0,   ///< Both finish together at the smaller common duration: time-optimal.
  Phase = 1,  ///< Rotation progress equals translation progress at every instant (one 1-D motion).
};

/// Which formulation a pose trajectory uses (docs/math/pose.md §3, §5).
enum class PoseMethod : int {
  FixedAxis = 0,       ///< Rest to rest: straight line + rotation about a fixed axis (exact limits).
  RotationVector = 1,  ///< Any start/target twist: rotation vector re-anchored at the start.
};

/// Input of `plan_pose` and of `PoseOnlineGenerator::update`.
///
/// Position control: reach `target_pose` with `target_twist` and `target_twist_rate`.
/// Velocity control (the 6-axis joystick of paper §IV-B): reach `target_twist` and
/// `target_twist_rate`; `target_pose` is ignored. The current state may be any
/// pose, twist and twist rate.
struct PoseInput {
  /// Start pose (world frame). Its quaternion must be unit within
  /// tolerance::kQuaternionNorm (else ErrorNonUnitQuaternion); it is normalised
  /// before planning, and q and -q plan the same motion.
  Pose current_pose;
  Twist current_twist;        ///< [m/s, rad/s] world frame
  Twist current_twist_rate;   ///< [m/s², rad/s²] world frame
  /// Target pose (world frame; position control only — ignored, not even validated,
  /// under velocity control). Unit quaternion as for `current_pose`; the rotation
  /// goes the short way round (angle in [0, π]).
  Pose target_pose;
  Twist target_twist;         ///< [m/s, rad/s] world frame
  Twist target_twist_rate;    ///< [m/s², rad/s²] world frame
  PoseLimits limits;  ///< linear and angular limits (see PoseLimits for what `validate` requires)
  /// Position: reach `target_pose` with the target twist and rate; Velocity: reach the
  /// target twist and rate, the pose free. Other values: ErrorInvalidOption.
  ControlInterface control_interface = ControlInterface::Position;
  PoseSynchronization synchronization = PoseSynchronization::Time;  ///< used by rest-to-rest moves
  double minimum_duration = 0.0;  ///< [s] the motion lasts at least this
};

/// Pose, twist, twist rate and twist jerk at one instant, all in the world frame.
struct PoseState {
  Pose pose;         ///< [m] position and unit orientation quaternion (world_T_tool)
  Twist twist;       ///< [m/s, rad/s]
  Twist twist_rate;  ///< [m/s², rad/s²]
  Twist twist_jerk;  ///< [m/s³, rad/s³]

  /// Copy into the current state of an input (the next cycle of an online loop).
  void pass_to_input(PoseInput& input) const noexcept {
    input.current_pose = pose;
    input.current_twist = twist;
    input.current_twist_rate = twist_rate;
  }
};

/// Bounds on |ω|, |α| and |dα/dt| that hold over a whole pose trajectory.
struct AngularBounds {
  double max_velocity = 0.0;      ///< [rad/s]
  double max_acceleration = 0.0;  ///< [rad/s²]
  double max_jerk = 0.0;          ///< [rad/s³]
};

}  // namespace softmotion
