// softmotion — long random sweeps (docs/reliability.md).
//
//   softmotion_sweep [--family NAME|all] [--axes K] [--cases N] [--seed S] [--threads T] [--durations]
//
// One axis (default): N random problems of a family through solve_min_time, every
// answer checked by the independent checker (limits between samples, end state,
// at_time); with --durations the duration set is also checked against
// solve_for_duration at a random duration; with --lane each problem also goes
// through calculate<1>, position and velocity interface, whose lone-axis lane must
// answer exactly as solve_min_time and solve_velocity do.
// K axes (--axes 2..7): N random inputs through calculate<K>, the synchronisation
// mode drawn per case (time, time-if-necessary, none, phase on general data,
// discrete time), every answer checked by tests/support/sync_check.hpp.
//
// Prints one JSON line per family (or per mode) with the counts, the mean and worst
// measured calculation time, and the worst *reproducible* time: the slowest cases
// are timed again (best of 200 runs) so that a preempted call is not reported as
// the algorithm's worst case. Every failing input is printed at %.17g (paste it into
// tests/regression/). Exit code 1 when anything failed.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "softmotion/solver/solver.hpp"
#include "support/random_inputs.hpp"
#include "support/random_problems.hpp"
#include "support/reference.hpp"
#include "support/sync_check.hpp"

namespace softmotion::testing {
namespace {

using Clock = std::chrono::steady_clock;

double micros(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::micro>(b - a).count(); }

/// The k slowest cases seen, to be timed again after the sweep.
template <class Case>
struct Slowest {
  static constexpr std::size_t kKeep = 8;
  std::vector<std::pair<double, Case>> items;
  void offer(double us, const Case& c) {
    if (items.size() < kKeep) {
      items.emplace_back(us, c);
    } else {
      auto min = std::min_element(items.begin(), items.end(), [](auto& a, auto& b) { return a.first < b.first; });
      if (us <= min->first) return;
      *min = {us, c};
    }
  }
};

/// Best of `repeats` runs of f(), in µs.
template <class F>
double best_time(F&& f, int repeats = 200) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, micros(t0, Clock::now()));
  }
  return best;
}

struct Counts {
  long long cases = 0, ok = 0, unreachable = 0, no_common = 0, blocked = 0, failures = 0, duration_checks = 0,
            duration_failures = 0, lane_checks = 0, lane_failures = 0;
  double worst_us = 0, total_us = 0, max_duration = 0;
  void add(const Counts& x) {
    cases += x.cases, ok += x.ok, unreachable += x.unreachable, no_common += x.no_common, blocked += x.blocked;
    failures += x.failures, duration_checks += x.duration_checks, duration_failures += x.duration_failures;
    lane_checks += x.lane_checks, lane_failures += x.lane_failures;
    total_us += x.total_us, worst_us = std::fmax(worst_us, x.worst_us), max_duration = std::fmax(max_duration, x.max_duration);
  }
};

std::mutex print_mutex;

// ---------------------------------------------------------------- one axis

/// "" when calculate<1> answers `p` exactly as the one-axis solver does, through
/// both interfaces (the lone-axis lane of synchronizer.hpp, or the general path
/// for what the lane hands back); else what differs.
std::string lane_disagreement(const AxisProblem& p) {
  Input<1> in;
  set_axis(in, 0, p);
  for (ControlInterface ci : {ControlInterface::Position, ControlInterface::Velocity}) {
    in.control_interface = ci;
    Trajectory<1> t;
    Profile ref;
    const Result r = calculate(in, t);
    const Result r_ref = ci == ControlInterface::Position
                             ? solve_min_time(p, ref)
                             : solve_velocity(p.current, p.target.velocity, p.target.acceleration, p.limits, ref);
    const char* name = ci == ControlInterface::Position ? "position" : "velocity";
    if (r != r_ref) return std::string(name) + ": calculate " + to_string(r) + ", solver " + to_string(r_ref);
    if (r != Result::Finished) continue;
    const Profile& a = t.profile(0);
    bool same = a.phase_count() == ref.phase_count() && t.duration() == ref.duration();
    for (int k = 0; same && k < a.phase_count(); ++k) {
      same = a.phase(k).duration == ref.phase(k).duration && a.phase(k).jerk == ref.phase(k).jerk;
    }
    same = same && a.end_state().position == ref.end_state().position &&
           a.end_state().velocity == ref.end_state().velocity && a.end_state().acceleration == ref.end_state().acceleration;
    if (!same) return std::string(name) + ": calculate's profile differs from the solver's";
  }
  return "";
}

void run_axis_chunk(ProblemFamily family, std::uint64_t seed, long long n, bool durations, bool lane, Counts& c,
                    Slowest<AxisProblem>& slow) {
  Rng rng(seed);
  for (long long i = 0; i < n; ++i) {
    const AxisProblem p = random_problem(rng, family);
    Profile prof;
    DurationSet ds;
    const auto t0 = Clock::now();
    const Result r = solve_min_time(p, prof, durations ? &ds : nullptr);
    const double us = micros(t0, Clock::now());
    c.total_us += us;
    c.worst_us = std::fmax(c.worst_us, us);
    slow.offer(us, p);
    ++c.cases;
    if (lane) {
      ++c.lane_checks;
      const std::string bad = lane_disagreement(p);
      if (!bad.empty()) {
        ++c.lane_failures;
        std::lock_guard<std::mutex> lock(print_mutex);
        std::printf("FAIL-LANE %s seed %llu case %lld: %s\n  %s\n", family_name(family),
                    static_cast<unsigned long long>(seed), i, bad.c_str(), csv_row(p).c_str());
      }
    }
    if (r == Result::ErrorPositionUnreachable && p.limits.min_velocity == 0) {
      ++c.unreachable;
      continue;
    }
    std::string why;
    if (r != Result::Finished) {
      why = to_string(r);
    } else {
      const ::testing::AssertionResult ok = ProfileIsValid(prof, p);
      if (!ok) why = ok.message();
    }
    if (!why.empty()) {
      ++c.failures;
      std::lock_guard<std::mutex> lock(print_mutex);
      std::printf("FAIL %s seed %llu case %lld: %s\n  %s\n", family_name(family), static_cast<unsigned long long>(seed),
                  i, why.c_str(), csv_row(p).c_str());
      continue;
    }
    ++c.ok;
    c.max_duration = std::fmax(c.max_duration, prof.duration());
    if (durations) {
      const double T = ds.t_min * rng.uniform(1.0, 2.0) + rng.uniform(0.0, 0.5);
      Profile fixed;
      const bool step2 = solve_for_duration(p, T, fixed) == Result::Finished;
      ++c.duration_checks;
      if (step2 != ds.contains(T) || (step2 && !ProfileIsValid(fixed, p))) {
        ++c.duration_failures;
        std::lock_guard<std::mutex> lock(print_mutex);
        std::printf("FAIL-DURATION %s seed %llu case %lld: T = %.17g contains %d step2 %d\n  %s\n",
                    family_name(family), static_cast<unsigned long long>(seed), i, T, ds.contains(T), step2,
                    csv_row(p).c_str());
      }
    }
  }
}

double retime_axis(const AxisProblem& p, bool durations) {
  Profile prof;
  DurationSet ds;
  return best_time([&] { (void)solve_min_time(p, prof, durations ? &ds : nullptr); });
}

// ---------------------------------------------------------------- K axes

constexpr int kMaxAxes = 7;

struct ModeDraw {
  Synchronization mode;
  bool discrete;
  const char* name;
};
constexpr std::array<ModeDraw, 5> kModes{{{Synchronization::Time, false, "time"},
                                          {Synchronization::TimeIfNecessary, false, "time_if_necessary"},
                                          {Synchronization::None, false, "none"},
                                          {Synchronization::Phase, false, "phase_general_data"},
                                          {Synchronization::Time, true, "time_discrete"}}};

template <int N>
void run_sync_chunk(int axes, std::uint64_t seed, long long n, std::array<Counts, kModes.size()>& c,
                    Slowest<Input<N>>& slow) {
  Rng rng(seed);
  Trajectory<N> t = make_trajectory<N>(axes);
  for (long long i = 0; i < n; ++i) {
    // Time synchronisation is the main case: 40 %, the others 15 % each.
    const double u = rng.uniform(0, 1);
    const std::size_t m = u < 0.40 ? 0 : u < 0.55 ? 1 : u < 0.70 ? 2 : u < 0.85 ? 3 : 4;
    const Input<N> in = random_sync_case<N>(rng, axes, kModes[m].mode, kModes[m].discrete);
    Validation details;
    const auto t0 = Clock::now();
    const Result r = calculate(in, t, &details);
    const double us = micros(t0, Clock::now());
    Counts& k = c[m];
    k.total_us += us;
    k.worst_us = std::fmax(k.worst_us, us);
    slow.offer(us, in);
    ++k.cases;
    // Fewer dense samples than the property tests: the exact extrema are always checked.
    const SyncVerdict v = check_sync_case(in, t, r, details, 4);
    switch (v.kind) {
      case SyncVerdict::Solved:
        ++k.ok, k.blocked += v.pushed_past_blocked, k.max_duration = std::fmax(k.max_duration, t.duration());
        break;
      case SyncVerdict::Unreachable: ++k.unreachable; break;
      case SyncVerdict::NoCommonDuration: ++k.no_common; break;
      case SyncVerdict::Failure: {
        ++k.failures;
        std::lock_guard<std::mutex> lock(print_mutex);
        std::printf("FAIL %d axes %s seed %llu case %lld: %s%s\n", axes, kModes[m].name,
                    static_cast<unsigned long long>(seed), i, v.why.c_str(), dump(in).c_str());
        break;
      }
    }
  }
}

void print_counts(const std::string& label, std::uint64_t seed, int threads, const Counts& c, double worst_repro,
                  double wall) {
  char repro[32] = "null";  // per mode: the re-timing is done once for all modes
  if (!std::isnan(worst_repro)) std::snprintf(repro, sizeof repro, "%.3f", worst_repro);
  std::printf(
      "{%s,\"seed\":%llu,\"threads\":%d,\"cases\":%lld,\"ok\":%lld,\"unreachable_forward_only\":%lld,"
      "\"no_common_duration\":%lld,\"past_blocked_interval\":%lld,\"failures\":%lld,\"duration_checks\":%lld,"
      "\"duration_failures\":%lld,\"lane_checks\":%lld,\"lane_failures\":%lld,\"mean_us\":%.3f,\"worst_measured_us\":%.3f,\"worst_reproducible_us\":%s,"
      "\"longest_motion_s\":%.6g,\"wall_s\":%.1f}\n",
      label.c_str(), static_cast<unsigned long long>(seed), threads, c.cases, c.ok, c.unreachable, c.no_common, c.blocked,
      c.failures, c.duration_checks, c.duration_failures, c.lane_checks, c.lane_failures, c.total_us / static_cast<double>(c.cases ? c.cases : 1),
      c.worst_us, repro, c.max_duration, wall);
  std::fflush(stdout);
}

int sweep_one_axis(const std::string& family, long long cases, std::uint64_t seed, int threads, bool durations,
                   bool lane) {
  const ProblemFamily all[] = {ProblemFamily::RestToRest,   ProblemFamily::General,    ProblemFamily::Asymmetric,
                               ProblemFamily::BrakeStart,   ProblemFamily::Edge,       ProblemFamily::WideLimits,
                               ProblemFamily::LongDuration, ProblemFamily::Unholdable, ProblemFamily::SomeStarts};
  bool failed = false, any = false;
  for (ProblemFamily f : all) {
    if (family != "all" && family != family_name(f)) continue;
    any = true;
    std::vector<Counts> counts(static_cast<std::size_t>(threads));
    std::vector<Slowest<AxisProblem>> slow(static_cast<std::size_t>(threads));
    std::vector<std::thread> pool;
    const auto t0 = Clock::now();
    for (int t = 0; t < threads; ++t) {
      const long long n = cases / threads + (t < cases % threads ? 1 : 0);
      // Distinct, reproducible streams per family and thread.
      const std::uint64_t s = seed * 1000003ULL + static_cast<std::uint64_t>(f) * 7919ULL + static_cast<std::uint64_t>(t);
      pool.emplace_back(run_axis_chunk, f, s, n, durations, lane, std::ref(counts[static_cast<std::size_t>(t)]),
                        std::ref(slow[static_cast<std::size_t>(t)]));
    }
    for (auto& th : pool) th.join();
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    Counts c;
    double worst_repro = 0;
    for (std::size_t t = 0; t < counts.size(); ++t) {
      c.add(counts[t]);
      for (const auto& [us, p] : slow[t].items) worst_repro = std::fmax(worst_repro, retime_axis(p, durations));
    }
    print_counts("\"family\":\"" + std::string(family_name(f)) + "\"", seed, threads, c, worst_repro, wall);
    failed = failed || c.failures > 0 || c.duration_failures > 0 || c.lane_failures > 0;
  }
  if (!any) std::fprintf(stderr, "unknown family '%s'\n", family.c_str());
  return failed || !any ? 1 : 0;
}

/// One input as a line of the CLI's JSON Lines format (17 significant digits), so
/// that a slow case can be replayed with `softmotion solve` or `softmotion bench`.
/// (`duration_sets = All`, which the sweep draws for a fifth of the inputs, has no
/// CLI key: such a line replays without it, computing fewer sets.)
template <int N>
void print_input_json(std::FILE* out, const Input<N>& in) {
  auto vec = [&](const char* key, const Vector<N>& v) {
    std::fprintf(out, ",\"%s\":[", key);
    for (int i = 0; i < in.axes(); ++i) std::fprintf(out, "%s%.17g", i ? "," : "", v[i]);
    std::fprintf(out, "]");
  };
  std::fprintf(out, "{\"id\":\"slowest\"");
  vec("current_position", in.current_position);
  vec("current_velocity", in.current_velocity);
  vec("current_acceleration", in.current_acceleration);
  vec("target_position", in.target_position);
  vec("target_velocity", in.target_velocity);
  vec("target_acceleration", in.target_acceleration);
  vec("max_velocity", in.max_velocity);
  vec("max_acceleration", in.max_acceleration);
  vec("max_jerk", in.max_jerk);
  if (in.min_velocity) vec("min_velocity", *in.min_velocity);
  if (in.min_acceleration) vec("min_acceleration", *in.min_acceleration);
  const char* modes[4] = {"time", "time_if_necessary", "phase", "none"};
  std::fprintf(out, ",\"synchronization\":\"%s\"", modes[static_cast<int>(in.synchronization)]);
  if (in.per_axis_control_interface) {
    std::fprintf(out, ",\"control_interface\":[");
    for (int i = 0; i < in.axes(); ++i) {
      const bool velocity = (*in.per_axis_control_interface)[static_cast<std::size_t>(i)] == ControlInterface::Velocity;
      std::fprintf(out, "%s\"%s\"", i ? "," : "", velocity ? "velocity" : "position");
    }
    std::fprintf(out, "]");
  }
  if (in.norm_limits) {
    std::fprintf(out, ",\"norm_limits\":{\"max_velocity\":%.17g,\"max_acceleration\":%.17g,\"max_jerk\":%.17g}",
                 in.norm_limits->max_velocity, in.norm_limits->max_acceleration, in.norm_limits->max_jerk);
  }
  std::fprintf(out, ",\"minimum_duration\":%.17g", in.minimum_duration);
  if (in.duration_discretization == DurationDiscretization::Discrete) {
    std::fprintf(out, ",\"duration_discretization\":\"discrete\",\"control_period\":%.17g", in.control_period);
  }
  std::fprintf(out, "}\n");
}

template <int N>
int sweep_axes(int axes, long long cases, std::uint64_t seed, int threads) {
  using Counts5 = std::array<Counts, kModes.size()>;
  std::vector<Counts5> counts(static_cast<std::size_t>(threads));
  std::vector<Slowest<Input<N>>> slow(static_cast<std::size_t>(threads));
  std::vector<std::thread> pool;
  const auto t0 = Clock::now();
  for (int t = 0; t < threads; ++t) {
    const long long n = cases / threads + (t < cases % threads ? 1 : 0);
    const std::uint64_t s = seed * 1000003ULL + static_cast<std::uint64_t>(axes) * 104729ULL + static_cast<std::uint64_t>(t);
    pool.emplace_back(run_sync_chunk<N>, axes, s, n, std::ref(counts[static_cast<std::size_t>(t)]),
                      std::ref(slow[static_cast<std::size_t>(t)]));
  }
  for (auto& th : pool) th.join();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  double worst_repro = 0;
  Trajectory<N> traj = make_trajectory<N>(axes);
  const Input<N>* slowest = nullptr;
  for (const auto& s : slow) {
    for (const auto& [us, in] : s.items) {
      const double t = best_time([&] { (void)calculate(in, traj); });
      if (t > worst_repro) {
        worst_repro = t;
        slowest = &in;
      }
    }
  }
  // The slowest reproducible input on stderr, ready for `softmotion solve`.
  if (slowest) {
    std::fprintf(stderr, "slowest input (%.3f us): ", worst_repro);
    print_input_json(stderr, *slowest);
  }
  bool failed = false;
  Counts total;
  for (std::size_t m = 0; m < kModes.size(); ++m) {
    Counts c;
    for (const Counts5& x : counts) c.add(x[m]);
    total.add(c);
    print_counts("\"axes\":" + std::to_string(axes) + ",\"mode\":\"" + kModes[m].name + "\"", seed, threads, c,
                 std::nan(""), wall);
    failed = failed || c.failures > 0;
  }
  print_counts("\"axes\":" + std::to_string(axes) + ",\"mode\":\"all\"", seed, threads, total, worst_repro, wall);
  return failed ? 1 : 0;
}

}  // namespace
}  // namespace softmotion::testing

int main(int argc, char** argv) {
  using namespace softmotion::testing;
  std::string family = "all";
  long long cases = 1000000;
  std::uint64_t seed = test_seed();
  int threads = static_cast<int>(std::thread::hardware_concurrency());
  int axes = 1;
  bool durations = false, lane = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--family") family = next();
    else if (a == "--cases") cases = static_cast<long long>(std::strtod(next(), nullptr));
    else if (a == "--seed") seed = std::strtoull(next(), nullptr, 10);
    else if (a == "--threads") threads = std::atoi(next());
    else if (a == "--axes") axes = std::atoi(next());
    else if (a == "--durations") durations = true;
    else if (a == "--lane") lane = true;
    else {
      std::fprintf(stderr,
                   "usage: %s [--family NAME|all] [--axes K] [--cases N] [--seed S] [--threads T] [--durations] [--lane]\n",
                   argv[0]);
      return 2;
    }
  }
  if (threads < 1) threads = 1;
  switch (axes) {
    case 1: return sweep_one_axis(family, cases, seed, threads, durations, lane);
    case 3: return sweep_axes<3>(3, cases, seed, threads);
    case 7: return sweep_axes<7>(7, cases, seed, threads);
    default:
      if (axes >= 2 && axes <= kMaxAxes) return sweep_axes<softmotion::Dynamic>(axes, cases, seed, threads);
      std::fprintf(stderr, "--axes must be 1 to %d\n", kMaxAxes);
      return 2;
  }
}
