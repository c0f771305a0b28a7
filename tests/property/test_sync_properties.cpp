// softmotion — property tests of the N-axis calculation (ALGORITHM.md §9) for 3
// and 7 axes in every mode: common duration, limits between samples, end states,
// T* against an independent scan of the duration sets, straight lines, norm limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "softmotion/sync/synchronizer.hpp"
#include "support/sync_check.hpp"

namespace softmotion::testing {
namespace {

template <int N>
void time_sync_sweep(int axes, Synchronization mode, long cases, std::uint64_t seed, bool discrete) {
  Rng rng(seed);
  std::printf("[ %d axes, mode %d%s ] seed %llu, %ld cases\n", axes, static_cast<int>(mode),
              discrete ? ", discrete" : "", static_cast<unsigned long long>(seed), cases);
  long ok_cases = 0, unreachable = 0, no_common = 0, blocked_hits = 0, failures = 0;
  Trajectory<N> t = make_trajectory<N>(axes);
  for (long c = 0; c < cases && failures < 5; ++c) {
    const Input<N> in = random_sync_case<N>(rng, axes, mode, discrete);
    Validation details;
    const Result r = calculate(in, t, &details);
    const SyncVerdict v = check_sync_case(in, t, r, details);
    switch (v.kind) {
      case SyncVerdict::Solved: ++ok_cases, blocked_hits += v.pushed_past_blocked; break;
      case SyncVerdict::Unreachable: ++unreachable; break;
      case SyncVerdict::NoCommonDuration: ++no_common; break;
      case SyncVerdict::Failure:
        ADD_FAILURE() << "case " << c << ": " << v.why << dump(in);
        ++failures;
        break;
    }
  }
  std::printf("[ %d axes ] %ld solved, %ld unreachable (forward-only), %ld without a common duration, "
              "%ld pushed past a blocked interval\n",
              axes, ok_cases, unreachable, no_common, blocked_hits);
}

template <int N>
void phase_sweep(int axes, long cases, std::uint64_t seed, bool norm) {
  Rng rng(seed);
  std::printf("[ %d axes, phase%s ] seed %llu, %ld cases\n", axes, norm ? " + norm limits" : "",
              static_cast<unsigned long long>(seed), cases);
  Trajectory<N> t = make_trajectory<N>(axes);
  long lines = 0, fallbacks = 0, failures = 0;
  for (long c = 0; c < cases && failures < 5; ++c) {
    Vector<N> u;
    Input<N> in = random_line_input<N>(rng, axes, u);
    in.synchronization = Synchronization::Phase;
    if (norm) {
      // Norm limits that the start and target speeds respect (mostly): tighter than
      // the per-axis ones on a diagonal.
      const double v = std::max(in.current_velocity.norm(), in.target_velocity.norm());
      const double a = std::max(in.current_acceleration.norm(), in.target_acceleration.norm());
      in.norm_limits = NormLimits{v * rng.uniform(1.0, 1.5) + rng.uniform(0.05, 1.0),
                                  a * rng.uniform(1.0, 1.5) + rng.uniform(0.05, 1.0), rng.uniform(0.3, 2.0)};
    }
    if (!validate(in).ok()) continue;
    Validation details;
    const Result r = calculate(in, t, &details);
    if (r == Result::ErrorPositionUnreachable) continue;
    if (r != Result::Finished || t.synchronization() != Synchronization::Phase) {
      // No straight line within every axis's limits: time synchronisation instead,
      // reported (or its refusal). The line's own problem must then be one the 1-D
      // solver refuses, or one that starts outside its admissible set (a brake in
      // its answer, which takes some axis past its limits), and the time
      // synchronisation's answer must pass the independent checks of sync_check.hpp.
      ++fallbacks;
      detail::LineProblem<N> lp;
      Profile line;
      const bool line_refused = !detail::make_line<N>(in, lp) || !validate(lp.line).ok() ||
                                solve_min_time(lp.line, line) != Result::Finished || line.brake_phase_count() > 0;
      const SyncVerdict v = check_sync_case(in, t, r, details);
      if (!line_refused || v.kind == SyncVerdict::Failure) {
        ADD_FAILURE() << (line_refused ? v.why : "collinear data not phase-synchronised") << dump(in);
        ++failures;
      }
      continue;
    }
    ++lines;
    const ::testing::AssertionResult valid = all_axes_valid(in, t);
    if (!valid) {
      ADD_FAILURE() << valid.message() << dump(in);
      ++failures;
      continue;
    }
    // Straight line, and norms within the norm limits, at dense samples.
    const double T = t.duration();
    Vector<N> p, v, a, j, p0;
    if constexpr (N == Dynamic) {
      p.resize(axes), v.resize(axes), a.resize(axes), j.resize(axes), p0.resize(axes);
    }
    p0 = in.current_position;
    const double scale = 1 + (in.target_position - in.current_position).norm() + in.current_velocity.norm() * T;
    for (int k = 0; k <= 200; ++k) {
      const double tk = T * k / 200.0;
      t.at_time(tk, p, v, a, j);
      const Vector<N> d = p - p0;
      EXPECT_LE((d - d.dot(u) * u).norm(), 1e-9 * scale) << "off the line at t = " << tk << dump(in);
      if (norm && tk >= t.profile(0).brake_duration()) {
        const NormLimits& nl = *in.norm_limits;
        EXPECT_LE(v.norm(), nl.max_velocity * (1 + 1e-9)) << dump(in);
        EXPECT_LE(a.norm(), nl.max_acceleration * (1 + 1e-9)) << dump(in);
        EXPECT_LE(j.norm(), nl.max_jerk * (1 + 1e-9)) << dump(in);
      }
    }
  }
  std::printf("[ %d axes ] %ld straight lines checked, %ld fell back to time synchronisation\n", axes, lines,
              fallbacks);
  EXPECT_GT(lines, cases / 2);
}

TEST(SyncProperty, ThreeAxesTime) { time_sync_sweep<3>(3, Synchronization::Time, scaled_cases(3000), test_seed() + 500, false); }
TEST(SyncProperty, SevenAxesTime) { time_sync_sweep<7>(7, Synchronization::Time, scaled_cases(2000), test_seed() + 501, false); }
TEST(SyncProperty, SevenAxesDynamicTime) {
  time_sync_sweep<Dynamic>(7, Synchronization::Time, scaled_cases(500), test_seed() + 502, false);
}
TEST(SyncProperty, ThreeAxesTimeIfNecessary) {
  time_sync_sweep<3>(3, Synchronization::TimeIfNecessary, scaled_cases(2000), test_seed() + 503, false);
}
TEST(SyncProperty, SevenAxesTimeIfNecessary) {
  time_sync_sweep<7>(7, Synchronization::TimeIfNecessary, scaled_cases(1000), test_seed() + 504, false);
}
TEST(SyncProperty, ThreeAxesNone) { time_sync_sweep<3>(3, Synchronization::None, scaled_cases(2000), test_seed() + 505, false); }
TEST(SyncProperty, SevenAxesNone) { time_sync_sweep<7>(7, Synchronization::None, scaled_cases(1000), test_seed() + 506, false); }
TEST(SyncProperty, ThreeAxesDiscrete) { time_sync_sweep<3>(3, Synchronization::Time, scaled_cases(1000), test_seed() + 507, true); }
TEST(SyncProperty, SevenAxesDiscrete) { time_sync_sweep<7>(7, Synchronization::Time, scaled_cases(500), test_seed() + 508, true); }
TEST(SyncProperty, ThreeAxesPhaseOnNonCollinearDataFallsBackToTime) {
  time_sync_sweep<3>(3, Synchronization::Phase, scaled_cases(1000), test_seed() + 509, false);
}
TEST(SyncProperty, ThreeAxesPhaseStraightLines) { phase_sweep<3>(3, scaled_cases(3000), test_seed() + 510, false); }
TEST(SyncProperty, SevenAxesPhaseStraightLines) { phase_sweep<7>(7, scaled_cases(1000), test_seed() + 511, false); }
TEST(SyncProperty, ThreeAxesNormLimitedLines) { phase_sweep<3>(3, scaled_cases(3000), test_seed() + 512, true); }
TEST(SyncProperty, SevenAxesNormLimitedLines) { phase_sweep<7>(7, scaled_cases(1000), test_seed() + 513, true); }

}  // namespace
}  // namespace softmotion::testing
