// softmotion — compiled with -fno-exceptions -fno-rtti together with one translation
// unit per public header. Running it checks that the umbrella header is usable in
// such a build: a motion is planned and sampled without exceptions.
#include <cstdio>

#include "softmotion/softmotion.hpp"

int main() {
  softmotion::AxisProblem p{{0, 0, 0}, {1, 0, 0}, softmotion::AxisLimits::symmetric(1, 2, 5)};
  softmotion::Profile profile;
  if (softmotion::solve_min_time(p, profile) != softmotion::Result::Finished) return 1;
  const softmotion::Sample end = profile.at_time(profile.duration());
  if (end.position < 1 - 1e-9 || end.position > 1 + 1e-9) return 2;
  // The pose layer, also without exceptions: a point-to-point move and one online cycle.
  softmotion::PoseInput pose;
  pose.limits = softmotion::PoseLimits::paper();
  pose.target_pose.orientation = softmotion::so3::exp(Eigen::Vector3d(0, 0, 2.0));
  softmotion::PoseTrajectory move;
  if (softmotion::plan_pose(pose, move) != softmotion::Result::Finished) return 3;
  softmotion::PoseOnlineGenerator generator(0.01);
  softmotion::PoseOutput output;
  if (generator.update(pose, output) != softmotion::Result::Working) return 4;
  std::printf("headers compile alone and without exceptions; durations %.6f s, %.6f s\n", profile.duration(),
              move.duration());
  return 0;
}
