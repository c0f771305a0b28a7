// softmotion PA10 demo — a point-to-point pose move with a large rotation, on
// the simulated PA10-6C.
//
// Scenario: from the ready pose (flange pointing down) the tool moves
// (−0.10, 0.20, 0.10) m and turns 170° about the world axis (−0.8, 0.4, 0.4)
// (normalised), at rest at both ends. softmotion::plan_pose (the pose layer)
// plans it once: rest to rest it takes the geodesic, a straight line for the
// tool's origin and a rotation about that fixed axis, each a time-optimal 1-D
// profile, time-synchronised to finish together. Limits of the paper's table
// (§IV-A), as in the other demos: 0.9 m/s³, 0.3 m/s², 0.15 m/s per linear axis,
// 0.6 rad/s³, 0.2 rad/s², 0.1 rad/s on the angular jerk, acceleration and
// velocity. Every 10 ms the Cartesian controller sends joint velocities from the
// planned twist (feed-forward) and the pose error (feedback). The planned axes
// are x, y, z and the rotation vector turned so far (rx, ry, rz, world frame).
// Why this move: pose_move.hpp.
//
//   pa10_pose_move [--out DIR] [--no-plots]
//
// Output (default directory out/pa10_pose_move/): trajectory.csv,
// summary.json (with the rotation angle and axis in "scenario") and, with
// matplotlib, pa10_pose_move_{motion, av_frame, path3d, tracking, joints}.png.
// Expected: a 30.50 s motion set by the rotation (0.1 rad/s reached, 0.2 rad/s²
// and 0.6 rad/s³ at the ramps), tool errors far below the targets (2 mm,
// 0.01 rad), joint speeds about a fifth of the 0.5 rad/s limit, the measured
// tool orientation turned by 170°; the terminal shows the measured numbers.
#include <stdexcept>
#include <string>
#include <vector>

#include "pa10/demo_output.hpp"
#include "pa10/pose_move.hpp"

int main(int argc, char** argv) {
  namespace pa10 = softmotion::examples::pa10;
  return pa10::demo_main(argc, argv, "pa10_pose_move", "usage: pa10_pose_move [--out DIR] [--no-plots]",
                         [](const pa10::MujocoPa10& robot, const std::vector<std::string>& args) {
                           if (!args.empty()) throw std::invalid_argument("unknown argument '" + args.front() + "'");
                           return pa10::make_pose_move_scenario(robot);
                         });
}
