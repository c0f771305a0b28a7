// One axis: from a moving state to a target state, time-optimally.
#include <softmotion/softmotion.hpp>

#include <cstdio>

int main() {
  softmotion::AxisProblem problem;
  problem.current = {0.0, 0.1, 0.2};  // position [m], velocity [m/s], acceleration [m/s²]
  problem.target = {0.4, 0.05, 0.0};  // arrive at 0.4 m, still moving at 0.05 m/s
  problem.limits = softmotion::AxisLimits::symmetric(0.15, 0.3, 0.9);  // v [m/s], a [m/s²], jerk [m/s³]

  softmotion::Profile profile;
  const softmotion::Result r = softmotion::solve_min_time(problem, profile);
  if (r != softmotion::Result::Finished) {
    std::printf("%s\n", softmotion::describe(softmotion::validate(problem)).c_str());
    return 1;
  }
  std::printf("duration %.4f s in %d phases\n", profile.duration(), profile.phase_count());
  for (double t = 0; t <= profile.duration(); t += 0.5) {
    const softmotion::Sample s = profile.at_time(t);
    std::printf("t %.1f  p %.4f  v %.4f  a %.4f  j %+.2f\n", t, s.position, s.velocity, s.acceleration, s.jerk);
  }
  const softmotion::Sample end = profile.at_time(profile.duration());
  return std::abs(end.position - 0.4) < 1e-8 && std::abs(end.velocity - 0.05) < 1e-8 ? 0 : 2;
}
