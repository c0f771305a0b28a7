// softmotion CLI — pose problems: one JSON object with "current_pose" → a pose
// motion (plan_pose, or plan_pose_path through "intermediate_poses"), and its answer.
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "softmotion/pose/pose_path.hpp"
#include "softmotion/pose/pose_trajectory.hpp"
#include "softmotion/pose/pose_types.hpp"

namespace softmotion::cli {

using Json = nlohmann::ordered_json;
struct CliError;
struct OutputOptions;

/// JSON path ("current_pose.position[1]") of each number that overflowed a double → its text.
using OverflowPaths = std::map<std::string, std::string>;

/// A pose problem as parsed (defaults applied: zero twists, infinite per-axis linear
/// limits when only norm limits are given).
struct CliPoseProblem {
  PoseInput input;
  std::vector<Pose> intermediate_poses;  ///< via poses between current_pose and target_pose: a pose path
  double corner_tolerance = std::numeric_limits<double>::infinity();
  std::vector<int> stop_at_via;          ///< indices into intermediate_poses
};

/// A line is a pose problem when its object has "current_pose".
[[nodiscard]] bool is_pose_problem(const Json& object);

/// Read a pose problem; false with `error` set (field named, e.g. "angular_limits.max_jerk").
[[nodiscard]] bool read_pose_problem(const Json& object, const OverflowPaths& overflows, CliPoseProblem& problem,
                                     CliError& error);

/// The result of a pose problem.
struct CliPoseAnswer {
  bool ok = false;
  std::string result;   ///< set when !ok
  std::string message;  ///< set when !ok
  bool is_path = false;
  PoseTrajectory move;
  PosePathTrajectory path;
  [[nodiscard]] double duration() const noexcept { return is_path ? path.duration() : move.duration(); }
};

/// Plan the motion (never throws except std::bad_alloc).
void calculate_pose(const CliPoseProblem& problem, CliPoseAnswer& answer);

/// Write `{"id":…,"result":"ok","duration":…,"method":…,…}` (and the samples) and a newline.
void write_pose_answer(std::ostream& out, const Json& id, const CliPoseAnswer& answer, const OutputOptions& options);

}  // namespace softmotion::cli
