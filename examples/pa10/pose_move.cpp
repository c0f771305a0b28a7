// softmotion examples — a pose move with a large rotation on the PA10 (see pose_move.hpp).
#include "pa10/pose_move.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "softmotion/core/result.hpp"

namespace softmotion::examples::pa10 {

namespace {

softmotion::Pose to_pose(const ToolPose& p) {
  softmotion::Pose out;
  out.position = p.position;
  out.orientation = p.orientation.normalized();
  return out;
}

// Plans a rest-to-rest move; throws with the planner's diagnosis on failure.
PoseTrajectory plan(const softmotion::Pose& from, const softmotion::Pose& to, const PoseLimits& limits) {
  PoseInput in;
  in.current_pose = from;
  in.target_pose = to;
  in.limits = limits;
  PoseTrajectory t;
  Validation details;
  if (const Result r = plan_pose(in, t, &details); r != Result::Finished) {
    throw std::runtime_error(std::string("plan_pose: ") + to_string(r) + " (" + describe(details) + ")");
  }
  return t;
}

}  // namespace

ToolPose pose_move_target(const ToolPose& start, const PoseMoveOptions& options) {
  if (!(options.rotation_axis.norm() > 0.0)) throw std::invalid_argument("pose move: zero rotation axis");
  ToolPose target;
  target.position = start.position + options.translation;
  target.orientation =
      (Eigen::Quaterniond(Eigen::AngleAxisd(options.rotation_angle, options.rotation_axis.normalized())) *
       start.orientation.normalized())
          .normalized();
  return target;
}

PoseMoveReference::PoseMoveReference(const ToolPose& start, const PoseMoveOptions& options)
    : target_(pose_move_target(start, options)) {
  if (!(options.rotation_angle > 0.0 && options.rotation_angle < kPi)) {
    // At π the short arc is not unique; beyond it the geodesic turns the other way.
    throw std::invalid_argument("pose move: the rotation angle must lie in (0, pi)");
  }
  const softmotion::Pose from = to_pose(start), to = to_pose(target_);
  trajectory_ = plan(from, to, options.limits);
  // Rest to rest: the fixed-axis geodesic, about the requested axis by the requested angle.
  const Eigen::Vector3d axis = options.rotation_axis.normalized();
  if (trajectory_.method() != PoseMethod::FixedAxis ||
      std::fabs(trajectory_.rotation_angle() - options.rotation_angle) > 1e-9 ||
      (trajectory_.rotation_axis() - axis).norm() > 1e-9) {
    throw std::runtime_error("plan_pose did not give the fixed-axis rotation asked for");
  }
  // The two parts alone, for the summary: which one sets the duration.
  softmotion::Pose turned = from, moved = from;
  turned.orientation = to.orientation;
  moved.position = to.position;
  rotation_only_s_ = plan(from, turned, options.limits).duration();
  translation_only_s_ = plan(from, moved, options.limits).duration();

  char title[160];
  std::snprintf(title, sizeof title, "Pose move on the PA10: %.3f m line + %.0f deg about a fixed axis, plan_pose",
                trajectory_.translation_length(), options.rotation_angle / kDegToRad);
  description_.title = title;
  const PoseLimits& l = options.limits;
  const char* linear[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    description_.axes.push_back(
        {linear[i], "m", l.max_linear_velocity[i], l.max_linear_acceleration[i], l.max_linear_jerk[i]});
  }
  for (const char* name : {"rx", "ry", "rz"}) {
    description_.axes.push_back({name, "rad", l.max_angular_velocity, l.max_angular_acceleration, l.max_angular_jerk});
  }
  description_.markers = {{"start", start.position}, {"target", target_.position}};
  // How far the flange normal (tool z) ends from where it started.
  const Eigen::Vector3d n0 = start.orientation.normalized() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d n1 = target_.orientation * Eigen::Vector3d::UnitZ();
  flange_normal_turn_ = std::acos(std::clamp(n0.dot(n1), -1.0, 1.0));
}

void PoseMoveReference::sample(int /*cycle*/, double t, ReferenceSample& out) {
  const double duration = trajectory_.duration();
  out.moving = t < duration;
  const double ts = std::min(t, duration);
  const PoseState s = trajectory_.at_time(ts);
  // The rotation vector turned so far, world frame: the chart's rotation
  // coordinates mapped out of the chart (R_ref · B_r · ρ).
  Vector<6> c, cd, cdd, cddd;
  trajectory_.coordinates().at_time(ts, c, cd, cdd, cddd);
  const PoseChart& chart = trajectory_.chart();
  const Eigen::Matrix3d to_world = chart.reference_rotation * chart.rotation_basis;
  out.position.resize(6);
  out.velocity.resize(6);
  out.acceleration.resize(6);
  out.jerk.resize(6);
  out.position << s.pose.position, to_world * c.tail<3>();
  out.velocity << s.twist.linear, s.twist.angular;
  out.acceleration << s.twist_rate.linear, s.twist_rate.angular;
  out.jerk << s.twist_jerk.linear, s.twist_jerk.angular;
  out.extra.resize(0);
  out.pose.position = s.pose.position;
  out.pose.orientation = s.pose.orientation;
  out.twist.linear = s.twist.linear;
  out.twist.angular = s.twist.angular;
  if (!out.moving) {
    // At rest at the target (the last phase's jerk is not the state after the end).
    out.velocity.setZero();
    out.acceleration.setZero();
    out.jerk.setZero();
    out.twist = Twist{};
  }
  peak_linear_velocity_ = std::max(peak_linear_velocity_, out.twist.linear.norm());
  peak_angular_velocity_ = std::max(peak_angular_velocity_, out.twist.angular.norm());
  peak_angular_acceleration_ = std::max(peak_angular_acceleration_, out.acceleration.tail<3>().norm());
  peak_angular_jerk_ = std::max(peak_angular_jerk_, out.jerk.tail<3>().norm());
}

std::vector<std::pair<std::string, double>> PoseMoveReference::metrics() const {
  const Eigen::Vector3d& k = trajectory_.rotation_axis();
  return {
      {"rotation_angle_rad", trajectory_.rotation_angle()},
      {"rotation_angle_deg", trajectory_.rotation_angle() / kDegToRad},
      {"rotation_axis_x", k.x()},
      {"rotation_axis_y", k.y()},
      {"rotation_axis_z", k.z()},
      {"flange_normal_turn_deg", flange_normal_turn_ / kDegToRad},
      {"translation_length_m", trajectory_.translation_length()},
      {"rotation_alone_s", rotation_only_s_},
      {"translation_alone_s", translation_only_s_},
      {"limits_certified", trajectory_.limits_certified() ? 1.0 : 0.0},
      {"peak_linear_speed_m_s", peak_linear_velocity_},
      {"peak_angular_velocity_rad_s", peak_angular_velocity_},
      {"peak_angular_acceleration_rad_s2", peak_angular_acceleration_},
      {"peak_angular_jerk_rad_s3", peak_angular_jerk_},
  };
}

DemoScenario make_pose_move_scenario(const MujocoPa10& robot, const PoseMoveOptions& options) {
  DemoScenario s;
  s.start = robot.ready_configuration();
  s.source = std::make_unique<PoseMoveReference>(tool_pose(s.start), options);
  return s;
}

}  // namespace softmotion::examples::pa10
