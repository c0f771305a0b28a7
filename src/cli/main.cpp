// softmotion — command-line tool: argument parsing and dispatch.
//
// Exit codes: 0 success; 1 at least one input line failed (solve); 2 bad
// command line; 3 internal error.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "softmotion/version.hpp"

namespace softmotion::cli {
namespace {

constexpr int kExitUsage = 2;
constexpr int kExitInternal = 3;
constexpr long kMaxRepeat = 1000000;

const char* const kUsage = R"(softmotion — jerk-limited trajectory generation

Usage:
  softmotion solve [--profiles] [--sample DT]  < problems.jsonl > answers.jsonl
  softmotion bench [--repeat R]                < problems.jsonl
  softmotion --help | --version

solve
  Reads one JSON problem per line on stdin (blank lines are skipped) and writes
  one JSON answer per line on stdout, in the same order, flushed per line.
  Processing goes on after a bad line; the exit code is 1 if any line failed.

  Problem keys (arrays hold one number per axis; a bare number is refused):
    current_position, target_position         required (target_position not
                                              needed with control_interface "velocity")
    current_velocity, current_acceleration,
    target_velocity, target_acceleration      default [0, ...]
    max_velocity, max_acceleration, max_jerk  required
    min_velocity, min_acceleration            default -max_velocity, -max_acceleration
    control_interface   "position" (default) | "velocity" (reach the target
                        velocity and acceleration, position free), or an array
                        with one of them per axis
    synchronization     "time" (default: all axes finish together at the
                        smallest common feasible duration) | "time_if_necessary"
                        (only axes with a nonzero target velocity/acceleration)
                        | "phase" (straight line when the data are collinear,
                        else time) | "none" (each axis time-optimal)
    norm_limits         true (the smallest per-axis limits bound |v|, |a|, |j|)
                        or {"max_velocity":…,"max_acceleration":…,"max_jerk":…}
    minimum_duration    seconds; a longer motion is made if asked for (the first
                        feasible duration at or after it)
    duration_discretization  "continuous" (default) | "discrete": the duration is
                        the smallest feasible multiple of control_period (seconds)
    require_holdable_target  true: refuse a target whose acceleration cannot
                        return to zero within the velocity limits after arriving
                        (default false: planned, and the answer says
                        "end_state_holdable":[…] with false for such an axis)
    id                  any JSON value, echoed back
  Unknown keys are ignored.

  Pose problems (a line with "current_pose"; paper §IV-A):
    current_pose        {"position":[x,y,z],"orientation":[w,x,y,z]}  required
    target_pose         the same; required unless control_interface "velocity"
    current_twist, current_twist_rate, target_twist, target_twist_rate
                        {"linear":[…3],"angular":[…3]}, world frame, default 0
    linear_limits       {"max_velocity":[…3],"max_acceleration":[…3],"max_jerk":[…3]}
                        per world axis, and/or
    linear_norm_limits  {"max_velocity":…,"max_acceleration":…,"max_jerk":…} on |v|,|a|,|j|
    angular_limits      {"max_velocity":…,"max_acceleration":…,"max_jerk":…} on |ω|,|α|,|dα/dt|
    control_interface   "position" (default) | "velocity" (reach the target twist)
    synchronization     "time" (default, time-optimal) | "phase" (rest-to-rest moves:
                        rotation and translation progress together)
    minimum_duration, intermediate_poses (an array of poses: a path), stop_at_via,
    corner_tolerance (in the 6-D chart: m and rad)
  Quaternions must be unit within 1e-6. Answer: {"id":…,"result":"ok","duration":T,
  "method":"fixed_axis"|"rotation_vector","rotation_angle":…,"rotation_axis":[…],
  "limits_certified":…,"angular_bounds":{…}}; --sample adds "samples":{"t","position",
  "orientation","linear_velocity","angular_velocity","linear_acceleration",
  "angular_acceleration","linear_jerk","angular_jerk"}; --profiles adds the chart and
  its six coordinate profiles.

  Answer: {"id":…,"result":"ok","duration":T,"independent_min_durations":[…]}
      (several axes: also "synchronization": the mode applied; an axis ending in
      a state it cannot hold: also "end_state_holdable":[…])
      or  {"id":…,"result":"error_…","message":"… names the field, e.g. max_jerk[0] …"}
  Numbers print with the shortest text that parses back to the same double.

  --profiles    add "profiles":[{"p":…,"v":…,"a":…,"brake_phases":k,
                "phases":[[duration,jerk],…]},…] (one per axis, brake phases included)
  --sample DT   add "samples":{"t":[…],"p":[[…per axis…],…],"v":…,"a":…,"j":…}
                at t = 0, DT, 2DT, … and the final duration (at most 1000000 samples)

bench
  Parses every line, then runs R rounds (default 10) of the calculation over
  the cases in file order, timing each call of the library's calculate()
  alone (JSON parsing and the conversion to its input excluded). Prints
  {"cases":n,"repeat":R,"mean_us":…,"median_us":…,"p99_us":…,"max_us":…,"failed":k}
  where n counts the non-blank lines, the statistics are over the per-case
  medians of the parsed cases, p99 is the value at rank ceil(0.99 n), and k
  counts the lines that failed to parse or to solve.
)";

int usage_error(const std::string& message) {
  std::cerr << "softmotion: " << message << "\nTry 'softmotion --help'.\n";
  return kExitUsage;
}

/// The value of `--name VALUE` or `--name=VALUE` at argv[i]; advances i.
bool option_value(int argc, char** argv, int& i, const std::string& name, std::string& value) {
  const std::string arg = argv[i];
  if (arg == name) {
    if (i + 1 >= argc) return false;
    value = argv[++i];
    return true;
  }
  value = arg.substr(name.size() + 1);
  return true;
}

bool starts_option(const std::string& arg, const std::string& name) {
  return arg == name || arg.rfind(name + "=", 0) == 0;
}

bool parse_period(const std::string& text, double& dt) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  dt = std::strtod(text.c_str(), &end);
  return errno == 0 && *end == '\0' && std::isfinite(dt) && dt > 0.0;
}

bool parse_repeat(const std::string& text, int& repeat) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long r = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || r < 1 || r > kMaxRepeat) return false;
  repeat = static_cast<int>(r);
  return true;
}

int solve_command(int argc, char** argv) {
  OutputOptions options;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    std::string value;
    if (arg == "--profiles") {
      options.profiles = true;
    } else if (starts_option(arg, "--sample")) {
      if (!option_value(argc, argv, i, "--sample", value) || !parse_period(value, options.sample_period)) {
        return usage_error("--sample needs a finite sampling period DT > 0 [s], got '" + value + "'");
      }
    } else if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    } else {
      return usage_error("unknown option '" + arg + "' for solve");
    }
  }
  return run_solve(std::cin, std::cout, options);
}

int bench_command(int argc, char** argv) {
  int repeat = 10;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    std::string value;
    if (starts_option(arg, "--repeat")) {
      if (!option_value(argc, argv, i, "--repeat", value) || !parse_repeat(value, repeat)) {
        return usage_error("--repeat needs an integer R in [1, " + std::to_string(kMaxRepeat) + "], got '" +
                           value + "'");
      }
    } else if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    } else {
      return usage_error("unknown option '" + arg + "' for bench");
    }
  }
  return run_bench(std::cin, std::cout, repeat);
}

int run(int argc, char** argv) {
  if (argc < 2) return usage_error("missing command (solve or bench)");
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (command == "--version") {
    std::cout << "softmotion " << kVersion << '\n';
    return 0;
  }
  if (command == "solve") return solve_command(argc, argv);
  if (command == "bench") return bench_command(argc, argv);
  return usage_error("unknown command '" + command + "'");
}

}  // namespace
}  // namespace softmotion::cli

int main(int argc, char** argv) {
  // Per-line flushing is explicit; untie stdio for throughput.
  std::ios::sync_with_stdio(false);
  try {
    return softmotion::cli::run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "softmotion: internal error: " << e.what() << '\n';
  } catch (...) {
    std::cerr << "softmotion: internal error\n";
  }
  return softmotion::cli::kExitInternal;
}
