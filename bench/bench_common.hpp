// softmotion benchmarks — shared pools of random inputs (STYLE.md §3.7).
//
// Each pool is generated once with the property-test generator and a fixed seed,
// so the random number generation stays out of the timing, and is cycled through.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>

#include "softmotion/core/result.hpp"
#include "support/random_problems.hpp"

namespace softmotion::bench {

inline constexpr std::size_t kPoolSize = 4096;
inline constexpr std::uint64_t kSeed = 20261212;

inline std::vector<AxisProblem> problem_pool(testing::ProblemFamily family, std::size_t n = kPoolSize) {
  testing::Rng rng(kSeed + static_cast<std::uint64_t>(family));
  std::vector<AxisProblem> pool;
  pool.reserve(n);
  while (pool.size() < n) {
    AxisProblem p = testing::random_problem(rng, family);
    Profile scratch;
    if (solve_min_time(p, scratch) == Result::Finished) pool.push_back(p);  // skip unreachable forward-only cases
  }
  return pool;
}

/// Per-call latency: time every call of `fn(i)` over `rounds` passes of the pool,
/// keep each input's median, and publish mean / p99 / max of those (in µs).
template <class F>
void latency_counters(benchmark::State& state, std::size_t n, int rounds, F&& fn) {
  std::vector<double> samples(n * static_cast<std::size_t>(rounds));
  for (auto _ : state) {
    for (int r = 0; r < rounds; ++r) {
      for (std::size_t i = 0; i < n; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        fn(i);
        const auto t1 = std::chrono::steady_clock::now();
        samples[i * static_cast<std::size_t>(rounds) + static_cast<std::size_t>(r)] =
            std::chrono::duration<double, std::micro>(t1 - t0).count();
      }
    }
  }
  std::vector<double> medians(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto first = samples.begin() + static_cast<std::ptrdiff_t>(i * static_cast<std::size_t>(rounds));
    std::nth_element(first, first + rounds / 2, first + rounds);
    medians[i] = first[rounds / 2];
  }
  std::sort(medians.begin(), medians.end());
  double sum = 0;
  for (double m : medians) sum += m;
  state.counters["mean_us"] = sum / static_cast<double>(n);
  state.counters["p99_us"] = medians[static_cast<std::size_t>(0.99 * static_cast<double>(n - 1))];
  state.counters["max_us"] = medians.back();
}

/// Steady-state online updates: the output fed back, the input otherwise unchanged,
/// so each update only samples the stored trajectory one period further. `in` must
/// describe a motion longer than the benchmark (a far target, a short period).
template <class Generator, class In, class Out>
void steady_updates(benchmark::State& state, Generator& gen, In& in, Out& out) {
  if (gen.update(in, out) != Result::Working) state.SkipWithError("no motion");
  out.pass_to_input(in);
  for (auto _ : state) {
    const Result r = gen.update(in, out);
    benchmark::DoNotOptimize(r);
    out.pass_to_input(in);
    benchmark::DoNotOptimize(in);
  }
}

}  // namespace softmotion::bench
