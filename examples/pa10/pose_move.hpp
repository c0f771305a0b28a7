// softmotion examples — a point-to-point pose move with a large rotation on the
// simulated PA10: planned once with softmotion::plan_pose (the pose layer),
// rest to rest, so the planner takes the geodesic — the tool's origin on a
// straight line and the orientation turning about one fixed axis, each part a
// time-optimal 1-D profile, both finishing together.
//
// Limits: the paper's table (§IV-A), also the other PA10 demos' values —
// 0.9 m/s³, 0.3 m/s², 0.15 m/s per linear world axis, and 0.6 rad/s³,
// 0.2 rad/s², 0.1 rad/s on the norms of the angular jerk, acceleration and
// velocity (PoseLimits::paper()).
//
// The planned axes (the curves of the motion plot): the three tool positions
// x, y, z and the three components rx, ry, rz of the planned rotation vector,
// world frame, r(t) = θ(t)·k with Q(t) = exp(r(t))·Q0 (k the fixed world axis,
// θ the angle turned so far). Since k is fixed, ṙ = ω, r̈ = α and r⃛ = dα/dt
// exactly, so the angular limits bound each component too.
//
// Default move: from the arm at rest in its ready configuration (tool at
// S = (0.641, 0, 0.397) m, flange pointing down) to S + (−0.10, 0.20, 0.10) m,
// turned by 170° about the world axis (−0.8, 0.4, 0.4)/|·| (66° from vertical):
// the flange normal ends 131° away from pointing down (41° above the
// horizontal) and the tool has spun about it on the way. The rotation sets the
// duration: 170° = 2.967 rad at 0.1 rad/s is 29.67 s, plus 0.83 s for the
// jerk-limited ramps in and out (30.50 s); the 0.245 m line alone would take
// 2.17 s and is stretched to the same duration (Time synchronisation, the
// time-optimal common duration).
//
// Choice of the move. About the flange's own axis (world z at the start) a
// 170° turn is J6 alone. About other axes a large turn can take the wrist
// through its singularity (q5 = 0, flange normal along the forearm) or J5 past
// ±165°. A sweep — six start positions (the ready pose's and the three-point
// path's P0 among them), rotation axes every 15° of tilt and 30° of azimuth,
// 150°–170°, five translations, each checked with inverse kinematics every
// 50 ms along the plan for joint ranges, σ_min, |q5| and joint speeds — kept
// two thirds of its candidates, many at 170°; this one, from the ready pose,
// moves every joint and keeps wide margins. Measured on the simulated run: the
// smallest singular value of the Jacobian ≥ 0.26 (the controller damps only
// below 0.04), q5 ≥ 1.047 rad (the ready pose's 60°: the wrist never gets
// nearer its singularity), every joint ≥ 0.93 rad inside its range, J4 turning
// 137°, J6 63°, J5 50°, J1 26°, and at most 0.093 rad/s on any joint (19 % of
// the demos' 0.5 rad/s). Up to 175° about the same axis works as well
// (checked); at 180° the short arc is not unique.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "pa10/demo_runner.hpp"
#include "softmotion/pose/pose_planner.hpp"

namespace softmotion::examples::pa10 {

/// Parameters of the pose move; the defaults are the demo's (see above).
struct PoseMoveOptions {
  Eigen::Vector3d translation{-0.10, 0.20, 0.10};  ///< [m] target − start tool position, world
  Eigen::Vector3d rotation_axis{-0.8, 0.4, 0.4};   ///< world frame, any length > 0 (normalised)
  double rotation_angle = 170.0 * kDegToRad;       ///< [rad] in (0, π): the short arc is then this turn
  PoseLimits limits = PoseLimits::paper();         ///< the paper's table (§IV-A)
};

/// The planned pose move as a ReferenceSource: pose and twist from the
/// PoseTrajectory; planned axes x, y, z (m, linear limits) and rx, ry, rz
/// (rad, angular limits), the world-frame rotation vector turned so far.
class PoseMoveReference final : public ReferenceSource {
 public:
  /// Plans from `start` (at rest) to the target of `options` (at rest). Throws
  /// std::invalid_argument on a zero axis or an angle outside (0, π), and
  /// std::runtime_error when plan_pose fails or does not give the fixed-axis
  /// geodesic of the requested angle.
  PoseMoveReference(const ToolPose& start, const PoseMoveOptions& options);

  [[nodiscard]] const DemoDescription& description() const override { return description_; }
  void sample(int cycle, double t, ReferenceSample& out) override;
  [[nodiscard]] std::optional<double> planned_duration() const override { return trajectory_.duration(); }
  /// Angle and axis of the rotation, the angle between the start and target
  /// flange normals (tool z), translation length, the durations of the
  /// rotation and of the translation planned alone, and the peaks of |v|, |ω|,
  /// |α|, |dα/dt| met in the sampled reference.
  [[nodiscard]] std::vector<std::pair<std::string, double>> metrics() const override;

  [[nodiscard]] const PoseTrajectory& trajectory() const { return trajectory_; }
  [[nodiscard]] const ToolPose& target() const { return target_; }

 private:
  DemoDescription description_;
  PoseTrajectory trajectory_;
  ToolPose target_;
  double rotation_only_s_ = 0.0;     // the rotation planned alone
  double translation_only_s_ = 0.0;  // the translation planned alone
  double flange_normal_turn_ = 0.0;  // [rad] angle between the start and target tool z axes
  double peak_linear_velocity_ = 0.0, peak_angular_velocity_ = 0.0, peak_angular_acceleration_ = 0.0,
         peak_angular_jerk_ = 0.0;
};

/// The target pose of `options` from `start`: position start + translation,
/// orientation exp(angle · axis) · start orientation (world-frame axis).
[[nodiscard]] ToolPose pose_move_target(const ToolPose& start, const PoseMoveOptions& options);

/// The demo: the arm at rest in `robot`'s ready configuration following the
/// move. Throws what PoseMoveReference throws.
[[nodiscard]] DemoScenario make_pose_move_scenario(const MujocoPa10& robot, const PoseMoveOptions& options = {});

}  // namespace softmotion::examples::pa10
