// softmotion example 06 — a point-to-point pose move with a large rotation, under
// the limits of the paper's table (§IV-A): 0.9 m/s³, 0.3 m/s², 0.15 m/s per linear
// axis and 0.6 rad/s³, 0.2 rad/s², 0.1 rad/s on the rotation.
//
// Scenario: the tool moves 0.37 m and turns 2.9 rad (166°) about a skew axis. The
// planner takes the geodesic — a straight line and a rotation about the fixed axis
// of the short arc — and times both parts as 1-D motions synchronised to the
// smaller common duration (time-optimal). The example prints the duration, the axis
// and angle, the peaks of |v|, |ω|, |α| and the angular jerk (the rotation, the
// longer part, reaches its three limits exactly), a table of samples, and the same
// move planned with the target quaternion negated (q and -q are one orientation:
// the same motion). Then it replays the move through the online generator, which
// re-anchors at every re-plan, and changes the target halfway. It writes the
// motion every 10 ms to out/06_pose_move/pose.csv (t, position, quaternion w x y z,
// linear and angular velocity).
//
// Expected: duration 29.83 s, set by the rotation (2.9 rad at 0.1 rad/s is 29 s,
// plus 0.83 s for the jerk-limited ramps in and out); peak |ω| 0.1 rad/s, |α| 0.2
// rad/s², |dα/dt| 0.6 rad/s³, while the translation only needs 0.019 m/s; the
// negated target gives the same duration and poses; the online run finishes at
// about 30 s with two plans, certified.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "softmotion/softmotion.hpp"

int main(int argc, char** argv) {
  using namespace softmotion;
  PoseInput in;
  in.limits = PoseLimits::paper();
  in.current_pose.position << 0.45, -0.20, 0.35;
  in.current_pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()));
  in.target_pose.position << 0.60, 0.10, 0.15;
  in.target_pose.orientation =
      in.current_pose.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(2.9, Eigen::Vector3d(1, -2, 2).normalized()));

  PoseTrajectory move;
  Validation details;
  if (const Result r = plan_pose(in, move, &details); r != Result::Finished) {
    std::fprintf(stderr, "plan_pose: %s (%s)\n", to_string(r), describe(details).c_str());
    return 1;
  }
  const Eigen::Vector3d& k = move.rotation_axis();
  std::printf("Pose move (paper limits): %s, duration %.4f s\n",
              move.method() == PoseMethod::FixedAxis ? "straight line + fixed-axis rotation" : "rotation vector",
              move.duration());
  std::printf("  translation %.4f m, rotation %.4f rad about (%.4f, %.4f, %.4f) in the world frame\n",
              move.translation_length(), move.rotation_angle(), k.x(), k.y(), k.z());
  double v = 0, w = 0, a = 0, j = 0;
  for (int s = 0; s <= 20000; ++s) {
    const PoseState st = move.at_time(move.duration() * s / 20000);
    v = std::fmax(v, st.twist.linear.norm());
    w = std::fmax(w, st.twist.angular.norm());
    a = std::fmax(a, st.twist_rate.angular.norm());
    j = std::fmax(j, st.twist_jerk.angular.norm());
  }
  std::printf("  peaks: |v| %.4f m/s, |w| %.4f rad/s, |alpha| %.4f rad/s^2, |dalpha/dt| %.4f rad/s^3\n", v, w, a, j);
  std::printf("%8s %28s %36s %8s\n", "t [s]", "position [m]", "orientation (w, x, y, z)", "|w|");
  for (double t = 0; t < move.duration() + 2.5; t += 2.5) {
    const PoseState st = move.at_time(std::fmin(t, move.duration()));
    const Eigen::Vector3d& p = st.pose.position;
    const Eigen::Quaterniond& q = st.pose.orientation;
    std::printf("%8.2f   (%7.4f, %7.4f, %7.4f)   (%7.4f, %7.4f, %7.4f, %7.4f) %8.5f\n", std::fmin(t, move.duration()),
                p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z(), st.twist.angular.norm());
  }
  const PoseState end = move.at_time(move.duration());
  std::printf("  end: position error %.1e m, orientation error %.1e rad\n",
              (end.pose.position - in.target_pose.position).norm(),
              so3::angle_between(end.pose.orientation, in.target_pose.orientation));

  PoseInput minus = in;
  minus.target_pose.orientation.coeffs() *= -1;  // the same orientation
  PoseTrajectory other;
  if (plan_pose(minus, other) != Result::Finished) return 1;
  std::printf("Target quaternion negated: duration %.4f s, poses %s\n", other.duration(),
              other.at_time(10.0).pose.orientation.coeffs() == move.at_time(10.0).pose.orientation.coeffs() ? "identical"
                                                                                                           : "differ");

  // Online: the same move, and a new target orientation at t = 10 s.
  PoseOnlineGenerator generator(0.01);
  PoseOutput out;
  PoseInput online = in;
  int cycles = 0, plans = 0;
  Result r = Result::Working;
  while (r == Result::Working && cycles < 100000) {
    if (cycles == 1000) online.target_pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(-1.0, Eigen::Vector3d::UnitZ()));
    r = generator.update(online, out);
    if (!succeeded(r)) return 1;
    plans += out.new_calculation;
    out.pass_to_input(online);
    ++cycles;
  }
  std::printf("Online, new target at 10 s: finished after %.2f s, %d plans, limits certified: %s\n", cycles * 0.01,
              plans, out.limits_certified ? "yes" : "no");

  const std::filesystem::path dir = argc > 1 ? argv[1] : "out/06_pose_move";
  std::filesystem::create_directories(dir);
  std::FILE* f = std::fopen((dir / "pose.csv").string().c_str(), "w");
  if (!f) return 1;
  std::fprintf(f, "t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz\n");
  for (int s = 0; s * 0.01 <= move.duration() + 1e-9; ++s) {
    const PoseState st = move.at_time(s * 0.01);
    const Eigen::Vector3d& p = st.pose.position;
    const Eigen::Quaterniond& q = st.pose.orientation;
    std::fprintf(f, "%.2f,%.6f,%.6f,%.6f,%.8f,%.8f,%.8f,%.8f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", s * 0.01, p.x(), p.y(),
                 p.z(), q.w(), q.x(), q.y(), q.z(), st.twist.linear.x(), st.twist.linear.y(), st.twist.linear.z(),
                 st.twist.angular.x(), st.twist.angular.y(), st.twist.angular.z());
  }
  std::fclose(f);
  std::printf("written to %s\n", (dir / "pose.csv").string().c_str());
  return 0;
}
