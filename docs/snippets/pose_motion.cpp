// A Cartesian pose motion: straight line + rotation about a fixed axis, with the
// paper's linear and angular limits, sampled as pose and twist for a velocity-
// controlled arm.
#include <softmotion/softmotion.hpp>

#include <cstdio>

int main() {
  softmotion::PoseInput in;
  in.limits = softmotion::PoseLimits::paper();  // 0.15 m/s, 0.3 m/s², 0.9 m/s³; 0.1 rad/s, 0.2 rad/s², 0.6 rad/s³
  in.current_pose.position << 0.45, -0.20, 0.35;  // [m]
  in.current_pose.orientation = Eigen::Quaterniond::Identity();
  in.target_pose.position << 0.60, 0.10, 0.15;
  in.target_pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()));  // 2 rad

  softmotion::PoseTrajectory move;
  softmotion::Validation why;
  if (softmotion::plan_pose(in, move, &why) != softmotion::Result::Finished) {
    std::printf("%s\n", softmotion::describe(why).c_str());
    return 1;
  }
  std::printf("%.4f s: %.4f m and %.4f rad\n", move.duration(), move.translation_length(), move.rotation_angle());
  for (double t = 0; t <= move.duration(); t += 0.01) {
    const softmotion::PoseState s = move.at_time(t);
    // s.twist.linear [m/s] and s.twist.angular [rad/s, world frame] go to the arm.
    (void)s;
  }
  const softmotion::PoseState end = move.at_time(move.duration());
  const double angle_error = softmotion::so3::angle_between(end.pose.orientation, in.target_pose.orientation);
  return (end.pose.position - in.target_pose.position).norm() < 1e-8 && angle_error < 1e-8 ? 0 : 2;
}
