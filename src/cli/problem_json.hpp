// softmotion CLI — one JSON line → one problem (the parsing layer).
//
// The parsing layer knows JSON and nothing about solving; the calculation
// (commands.hpp) knows CliProblem and nothing about JSON. Multi-axis support
// only has to extend the calculation: CliProblem already holds every axis.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "softmotion/sync/input.hpp"

namespace softmotion::cli {

/// The JSON type of the tool: ordered, so that an echoed `id` object keeps its
/// key order and the answers print `id` and `result` first.
using Json = nlohmann::ordered_json;

using softmotion::ControlInterface;
using softmotion::DurationDiscretization;
using softmotion::Synchronization;

/// One problem, one entry per axis in every vector (all of the same length,
/// at least 1). Defaults are already applied by the parser, so the
/// calculation never has to know which fields were omitted.
struct CliProblem {
  std::vector<double> current_position;
  std::vector<double> current_velocity;
  std::vector<double> current_acceleration;
  std::vector<double> target_position;  ///< velocity interface: a copy of current_position when omitted
  std::vector<double> target_velocity;
  std::vector<double> target_acceleration;
  std::vector<double> max_velocity;
  std::vector<double> min_velocity;  ///< default -max_velocity
  std::vector<double> max_acceleration;
  std::vector<double> min_acceleration;  ///< default -max_acceleration
  std::vector<double> max_jerk;
  ControlInterface control_interface = ControlInterface::Position;  ///< for every axis, unless per axis:
  std::vector<ControlInterface> per_axis_control_interface;         ///< empty, or one entry per axis
  Synchronization synchronization = Synchronization::Time;
  double minimum_duration = 0.0;  ///< [s]; 0 when absent (no lower bound)
  DurationDiscretization duration_discretization = DurationDiscretization::Continuous;
  double control_period = 0.0;  ///< [s]; needed when the discretization is "discrete"
  bool require_holdable_target = false;  ///< "require_holdable_target": refuse targets that cannot be held
  bool has_norm_limits = false;  ///< "norm_limits": true or an object
  NormLimits norm_limits;        ///< explicit values, or (true) the smallest per-axis limit of each kind
  /// Via points between current_position and target_position: a path (paper §III-B.2).
  std::vector<std::vector<double>> intermediate_positions;
  double corner_tolerance = std::numeric_limits<double>::infinity();  ///< [unit] per via point
  std::vector<int> stop_at_via;  ///< indices into intermediate_positions where the path stops

  [[nodiscard]] ControlInterface interface_of(std::size_t axis) const noexcept {
    return per_axis_control_interface.empty() ? control_interface : per_axis_control_interface[axis];
  }

  [[nodiscard]] std::size_t axis_count() const noexcept { return max_jerk.size(); }
};

/// A failed line: the `result` name (a softmotion::to_string() name or one of
/// the CLI's own below) and a message naming the field and the axis.
struct CliError {
  std::string result;
  std::string message;
};

/// The CLI's own result names, for failures the library has no code for.
/// Names the library has (error_not_finite, ...) are taken from to_string().
inline constexpr const char* kResultOk = "ok";
inline constexpr const char* kErrorParse = "error_parse";
inline constexpr const char* kErrorMissingField = "error_missing_field";
inline constexpr const char* kErrorInvalidType = "error_invalid_type";

}  // namespace softmotion::cli

#include "pose_json.hpp"

namespace softmotion::cli {

/// One input line after parsing.
struct ParsedLine {
  Json id;  ///< echoed back verbatim; null when absent or when the line is not JSON
  CliProblem problem;
  bool is_pose = false;    ///< a pose problem ("current_pose"): `pose` holds it, not `problem`
  CliPoseProblem pose;
  bool ok = false;
  CliError error;  ///< set when !ok
};

/// True for lines holding only whitespace (skipped, produce no answer).
[[nodiscard]] bool is_blank(const std::string& line) noexcept;

/// Parse one line. Never throws on bad input: every problem with the line
/// (syntax, types, sizes, non-finite or huge numbers, unknown option strings)
/// becomes `error`. Only std::bad_alloc can escape.
[[nodiscard]] ParsedLine parse_problem_line(const std::string& line);

}  // namespace softmotion::cli
