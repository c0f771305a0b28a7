// Six axes from rest to rest, finishing together (time synchronisation).
#include <softmotion/softmotion.hpp>

#include <cstdio>

int main() {
  softmotion::Input<6> in;  // fixed size: Eigen vectors, no heap allocation
  in.current_position << 0.0, -0.5, 0.3, 0.0, 0.2, 0.0;  // [rad]
  in.target_position << 1.2, -0.2, 0.4, 0.5, 0.8, -0.6;
  in.max_velocity.setConstant(0.5);      // [rad/s]
  in.max_acceleration.setConstant(1.0);  // [rad/s²]
  in.max_jerk.setConstant(3.0);          // [rad/s³]
  in.synchronization = softmotion::Synchronization::Time;

  softmotion::Trajectory<6> trajectory;
  softmotion::Validation why;
  if (softmotion::calculate(in, trajectory, &why) != softmotion::Result::Finished) {
    std::printf("%s\n", softmotion::describe(why).c_str());
    return 1;
  }
  std::printf("all axes finish after %.4f s; alone the slowest needs %.4f s\n", trajectory.duration(),
              trajectory.independent_min_durations().maxCoeff());
  Eigen::Matrix<double, 6, 1> p, v, a;
  trajectory.at_time(trajectory.duration(), p, v, a);
  return (p - in.target_position).norm() < 1e-8 && v.norm() < 1e-8 ? 0 : 2;
}
