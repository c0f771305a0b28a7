// softmotion CLI — the calculation and the two commands (solve, bench).
#include "commands.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "softmotion/solver/solver.hpp"
#include "softmotion/path/path_planner.hpp"
#include "softmotion/sync/synchronizer.hpp"
#include "pose_json.hpp"

namespace softmotion::cli {

namespace {

std::string number(double x) { return Json(x).dump(); }
}  // namespace

void fail(CliAnswer& answer, const std::string& result, std::string message) {
  answer.ok = false;
  answer.error.result = result;
  answer.error.message = std::move(message);
}

namespace {
/// The library input of a CLI problem (the answer's scratch Input keeps its
/// capacity). For a fixed N the problem has N axes.
template <int N>
void fill_input(const CliProblem& p, Input<N>& in) {
  const int n = static_cast<int>(p.axis_count());
  if constexpr (N == Dynamic) {
    if (in.axes() != n) in.resize(n);
  }
  auto copy = [n](const std::vector<double>& from, Vector<N>& to) {
    for (int i = 0; i < n; ++i) to[i] = from[static_cast<std::size_t>(i)];
  };
  copy(p.current_position, in.current_position);
  copy(p.current_velocity, in.current_velocity);
  copy(p.current_acceleration, in.current_acceleration);
  copy(p.target_position, in.target_position);
  copy(p.target_velocity, in.target_velocity);
  copy(p.target_acceleration, in.target_acceleration);
  copy(p.max_velocity, in.max_velocity);
  copy(p.max_acceleration, in.max_acceleration);
  copy(p.max_jerk, in.max_jerk);
  for (std::optional<Vector<N>>* m : {&in.min_velocity, &in.min_acceleration}) {
    if (!*m) m->emplace(Vector<N>::Zero(n));
    if constexpr (N == Dynamic) {
      if ((*m)->size() != n) (*m)->resize(n);
    }
  }
  copy(p.min_velocity, *in.min_velocity);
  copy(p.min_acceleration, *in.min_acceleration);
  in.control_interface = p.control_interface;
  if (p.per_axis_control_interface.empty()) {
    in.per_axis_control_interface.reset();
  } else if constexpr (N == Dynamic) {
    in.per_axis_control_interface = p.per_axis_control_interface;
  } else {
    in.per_axis_control_interface.emplace();
    for (int i = 0; i < n; ++i) {
      (*in.per_axis_control_interface)[static_cast<std::size_t>(i)] =
          p.per_axis_control_interface[static_cast<std::size_t>(i)];
    }
  }
  in.synchronization = p.synchronization;
  in.minimum_duration = p.minimum_duration;
  in.duration_discretization = p.duration_discretization;
  in.control_period = p.control_period;
  in.require_holdable_target = p.require_holdable_target;
  if (p.has_norm_limits) {
    in.norm_limits = p.norm_limits;
  } else {
    in.norm_limits.reset();
  }
}

}  // namespace

namespace {

/// A motion through via points: current_position, the intermediate positions,
/// target_position, from rest to rest (ALGORITHM.md §10).
void calculate_path(const CliProblem& p, CliAnswer& answer) {
  const int n = static_cast<int>(p.axis_count());
  for (std::size_t i = 0; i < p.axis_count(); ++i) {
    if (p.current_velocity[i] != 0 || p.current_acceleration[i] != 0 || p.target_velocity[i] != 0 ||
        p.target_acceleration[i] != 0 || p.interface_of(i) != ControlInterface::Position) {
      fail(answer, to_string(Result::ErrorInvalidOption),
           "a path through intermediate_positions starts and ends at rest under position control: current and "
           "target velocities and accelerations must be 0 (axis " + std::to_string(i) + " is not)");
      return;
    }
  }
  PathInput<Dynamic> in(n);
  auto vec = [n](const std::vector<double>& x) {
    Vector<Dynamic> v(n);
    for (int i = 0; i < n; ++i) v[i] = x[static_cast<std::size_t>(i)];
    return v;
  };
  in.positions.push_back(vec(p.current_position));
  for (const auto& q : p.intermediate_positions) in.positions.push_back(vec(q));
  in.positions.push_back(vec(p.target_position));
  in.max_velocity = vec(p.max_velocity);
  in.max_acceleration = vec(p.max_acceleration);
  in.max_jerk = vec(p.max_jerk);
  in.min_velocity = vec(p.min_velocity);
  in.min_acceleration = vec(p.min_acceleration);
  if (p.has_norm_limits) in.norm_limits = p.norm_limits;
  in.corner_tolerance = p.corner_tolerance;
  for (int k : p.stop_at_via) in.stop_at.push_back(k + 1);
  Validation details;
  const Result r = plan_path(in, answer.path, &details);
  if (r != Result::Finished) {
    fail(answer, to_string(r), describe(details));
    return;
  }
  answer.is_path = true;
  answer.duration = answer.path.duration();
  answer.ok = true;
}

}  // namespace

void calculate(const CliProblem& p, CliAnswer& answer) {
  answer.reset();
  if (!p.intermediate_positions.empty()) {
    calculate_path(p, answer);
    return;
  }
  fill_input(p, answer.input);
  Validation details;
  const Result r = softmotion::calculate(answer.input, answer.trajectory, &details);
  if (r != Result::Finished) {
    std::string message = describe(details);
    if (r == Result::ErrorNoSolution) message += ": this is a bug, please report the input line";
    fail(answer, to_string(r), std::move(message));
    return;
  }
  const std::size_t n = p.axis_count();
  const Trajectory<Dynamic>& t = answer.trajectory;
  answer.profiles.resize(n);
  answer.independent_min_durations.resize(n);
  answer.end_state_holdable.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    answer.profiles[i] = t.profile(static_cast<int>(i));
    answer.independent_min_durations[i] = t.independent_min_durations()[static_cast<int>(i)];
    answer.end_state_holdable[i] = t.end_state_holdable(static_cast<int>(i));
  }
  answer.duration = t.duration();
  answer.synchronization = t.synchronization();
  answer.norm_limits_per_axis = t.norm_limits_per_axis();
  answer.ok = true;
}

int run_solve(std::istream& in, std::ostream& out, const OutputOptions& options) {
  bool any_failed = false;
  CliAnswer answer;
  CliPoseAnswer pose_answer;
  std::string line;
  while (std::getline(in, line)) {
    if (is_blank(line)) continue;
    Json id;
    try {
      ParsedLine parsed = parse_problem_line(line);
      id = std::move(parsed.id);
      if (!parsed.ok) {
        write_error(out, id, parsed.error);
        any_failed = true;
        continue;
      }
      if (parsed.is_pose) {
        calculate_pose(parsed.pose, pose_answer);
        std::size_t count = 0;
        if (!pose_answer.ok) {
          write_error(out, id, CliError{pose_answer.result, pose_answer.message});
          any_failed = true;
        } else if (options.sample_period > 0.0 && !sample_count(pose_answer.duration(), options.sample_period, count)) {
          write_error(out, id,
                      CliError{to_string(Result::ErrorInvalidControlPeriod),
                               "--sample " + number(options.sample_period) + " would give more than " +
                                   std::to_string(kMaxSamples) + " samples over the duration " +
                                   number(pose_answer.duration()) + " s: use a larger sampling period"});
          any_failed = true;
        } else {
          write_pose_answer(out, id, pose_answer, options);
        }
        continue;
      }
      calculate(parsed.problem, answer);
      std::size_t count = 0;
      if (!answer.ok) {
        write_error(out, id, answer.error);
        any_failed = true;
      } else if (options.sample_period > 0.0 && !sample_count(answer.duration, options.sample_period, count)) {
        write_error(out, id,
                    CliError{to_string(Result::ErrorInvalidControlPeriod),
                             "--sample " + number(options.sample_period) + " would give more than " +
                                 std::to_string(kMaxSamples) + " samples over the duration " +
                                 number(answer.duration) + " s: use a larger sampling period"});
        any_failed = true;
      } else {
        write_answer(out, id, answer, options);
      }
    } catch (const std::exception& e) {
      // Only resource exhaustion gets here; report it on this line and go on.
      write_error(out, id, CliError{"error_internal", std::string("internal error: ") + e.what()});
      any_failed = true;
    }
  }
  return any_failed ? 1 : 0;
}

// ---------------------------------------------------------------------------
// bench
// ---------------------------------------------------------------------------

namespace {

/// Keep `value` (and, through the memory clobber, everything it was computed
/// from) alive, like benchmark::DoNotOptimize.
template <typename T>
inline void do_not_optimize(const T& value) {
#if defined(__GNUC__) || defined(__clang__)
  __asm__ __volatile__("" : : "r,m"(value) : "memory");
#else
  static volatile T sink;
  sink = value;
#endif
}

double median_of(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The timing table holds cases × repeat doubles; refuse beyond 400 MB.
constexpr std::uint64_t kMaxTimings = 50000000;

/// The rounds over the N-axis cases (the first cases.size() entries of ns, each
/// `rounds` wide): inputs built before, only softmotion::calculate timed. For a
/// fixed N every case has N axes.
template <int N>
void time_cases(const std::vector<CliProblem>& cases, std::size_t rounds, std::vector<double>& ns,
                std::vector<bool>& case_failed) {
  const std::size_t n = cases.size();
  std::vector<Input<N>> inputs;
  inputs.reserve(n);
  std::size_t most_axes = 1;
  for (const CliProblem& p : cases) {
    if constexpr (N == Dynamic) {
      inputs.emplace_back(static_cast<int>(p.axis_count()));
    } else {
      inputs.emplace_back();
    }
    fill_input(p, inputs.back());
    most_axes = std::max(most_axes, p.axis_count());
  }
  Trajectory<N> trajectory = make_trajectory<N>(static_cast<int>(most_axes));
  using Clock = std::chrono::steady_clock;
  for (std::size_t r = 0; r < rounds; ++r) {
    for (std::size_t c = 0; c < n; ++c) {
      if constexpr (N == Dynamic) {
        if (trajectory.axes() != inputs[c].axes()) trajectory.resize(inputs[c].axes());  // outside the timing
      }
      const Clock::time_point t0 = Clock::now();
      const Result result = softmotion::calculate(inputs[c], trajectory);
      do_not_optimize(result);
      do_not_optimize(trajectory.duration());
      const Clock::time_point t1 = Clock::now();
      ns[c * rounds + r] = std::chrono::duration<double, std::nano>(t1 - t0).count();
      if (result != Result::Finished) case_failed[c] = true;
    }
  }
}

}  // namespace

int run_bench(std::istream& in, std::ostream& out, int repeat) {
  // Parse everything first: the rounds time the calculation only.
  std::vector<CliProblem> cases;
  std::vector<CliPoseProblem> pose_cases;  // timed after the N-axis cases (plan_pose / plan_pose_path)
  std::size_t lines = 0;
  std::size_t failed = 0;
  std::string line;
  while (std::getline(in, line)) {
    if (is_blank(line)) continue;
    ++lines;
    ParsedLine parsed = parse_problem_line(line);
    if (parsed.ok && parsed.is_pose) {
      pose_cases.push_back(std::move(parsed.pose));
    } else if (parsed.ok) {
      cases.push_back(std::move(parsed.problem));
    } else {
      ++failed;
    }
  }
  const std::size_t n_axes = cases.size();
  const std::size_t n = n_axes + pose_cases.size();
  const auto rounds = static_cast<std::size_t>(repeat);
  if (static_cast<std::uint64_t>(n) * rounds > kMaxTimings) {
    // A command-line problem (too many rounds for this input), reported like the others.
    std::cerr << "softmotion: bench: " << n << " cases x " << rounds << " rounds exceeds " << kMaxTimings
              << " timings; use a smaller --repeat\n";
    return 2;
  }

  std::vector<double> ns(n * rounds);  // ns[c * rounds + r]
  std::vector<bool> case_failed(n, false);
  // Files of one axis count up to 7 (the usual case) are timed with the
  // fixed-size Input<N> a C++ controller would use; mixed files with Dynamic.
  std::size_t common_axes = n_axes > 0 ? cases[0].axis_count() : 0;
  for (const CliProblem& p : cases) {
    if (p.axis_count() != common_axes) common_axes = 0;
  }
  switch (common_axes) {
    case 1: time_cases<1>(cases, rounds, ns, case_failed); break;
    case 2: time_cases<2>(cases, rounds, ns, case_failed); break;
    case 3: time_cases<3>(cases, rounds, ns, case_failed); break;
    case 4: time_cases<4>(cases, rounds, ns, case_failed); break;
    case 5: time_cases<5>(cases, rounds, ns, case_failed); break;
    case 6: time_cases<6>(cases, rounds, ns, case_failed); break;
    case 7: time_cases<7>(cases, rounds, ns, case_failed); break;
    default: time_cases<Dynamic>(cases, rounds, ns, case_failed); break;
  }
  CliPoseAnswer pose_answer;
  using Clock = std::chrono::steady_clock;
  for (std::size_t r = 0; r < rounds; ++r) {
    for (std::size_t c = n_axes; c < n; ++c) {
      const Clock::time_point t0 = Clock::now();
      calculate_pose(pose_cases[c - n_axes], pose_answer);
      do_not_optimize(pose_answer.ok);
      const Clock::time_point t1 = Clock::now();
      ns[c * rounds + r] = std::chrono::duration<double, std::nano>(t1 - t0).count();
      if (!pose_answer.ok) case_failed[c] = true;
    }
  }
  failed += static_cast<std::size_t>(std::count(case_failed.begin(), case_failed.end(), true));

  std::vector<double> medians(n);
  std::vector<double> scratch(rounds);
  for (std::size_t c = 0; c < n; ++c) {
    std::copy(ns.begin() + static_cast<std::ptrdiff_t>(c * rounds),
              ns.begin() + static_cast<std::ptrdiff_t>((c + 1) * rounds), scratch.begin());
    medians[c] = median_of(scratch) * 1e-3;  // [µs]
  }
  double mean = 0.0, median = 0.0, p99 = 0.0, max = 0.0;
  if (n > 0) {
    for (const double m : medians) mean += m;
    mean /= static_cast<double>(n);
    std::vector<double> sorted = medians;
    median = median_of(sorted);  // sorts
    // p99: the value at rank ceil(0.99 n) (1-based) of the sorted medians.
    // Integer arithmetic: 0.99 * n in floating point can land just above an integer.
    const std::size_t rank = (99 * n + 99) / 100;
    p99 = sorted[rank - 1];
    max = sorted.back();
  }
  Json j = Json::object();
  j["cases"] = lines;
  j["repeat"] = repeat;
  j["mean_us"] = mean;
  j["median_us"] = median;
  j["p99_us"] = p99;
  j["max_us"] = max;
  j["failed"] = failed;
  out << j.dump() << '\n' << std::flush;
  return 0;
}

}  // namespace softmotion::cli
