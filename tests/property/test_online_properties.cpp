// softmotion — property tests of the online generator (ALGORITHM.md §12): random
// target (and limit) changes every k cycles, k random including every cycle.
// Checks every cycle: p, v, a continuous (the change over one period is within
// what a jerk bounded by max_jerk allows), limits held, and the target finally
// reached exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "softmotion/softmotion.hpp"
#include "support/online_checks.hpp"
#include "support/random_inputs.hpp"

namespace softmotion::testing {
namespace {

template <int N>
void random_changes(int axes, long runs, std::uint64_t seed, bool change_limits, ControlInterface interface) {
  Rng rng(seed);
  std::printf("[ %d axes%s%s ] seed %llu, %ld runs\n", axes, change_limits ? ", changing limits" : "",
              interface == ControlInterface::Velocity ? ", velocity" : "", static_cast<unsigned long long>(seed), runs);
  long cycles = 0, replans = 0, failures = 0, finished = 0;
  for (long run = 0; run < runs && failures < 5; ++run) {
    const double dt = rng.chance(0.5) ? 0.001 : 0.01;
    Input<N> in = random_input<N>(rng, axes, ProblemFamily::General);
    in.control_interface = interface;
    in.synchronization = rng.chance(0.7) ? Synchronization::Time : Synchronization::None;
    OnlineGenerator<N> gen = [&] {
      if constexpr (N == Dynamic) return OnlineGenerator<N>(axes, dt); else return OnlineGenerator<N>(dt);
    }();
    Output<N> out = [&] {
      if constexpr (N == Dynamic) return Output<N>(axes); else return Output<N>();
    }();
    Vector<N> p = in.current_position, v = in.current_velocity, a = in.current_acceleration;
    bool check_limits = false;  // only once the state is inside the (current) limits
    const int changes = rng.integer(1, 6);
    for (int c = 0; c <= changes && failures < 5; ++c) {
      const bool last = c == changes;
      const int k = last ? 200000 : (rng.chance(0.2) ? 1 : rng.integer(1, 80));
      for (int step = 0; step < k; ++step) {
        const Result r = gen.update(in, out);
        ++cycles;
        replans += out.new_calculation;
        if (r != Result::Working && r != Result::Finished) {
          ADD_FAILURE() << "run " << run << ": " << to_string(r) << " (" << describe(validate(in)) << ")";
          ++failures;
          break;
        }
        // Continuity: over one period a jerk bounded by J moves a by at most J dt, v by
        // a dt ± J dt²/2 and p by v dt + a dt²/2 ± J dt³/6.
        for (int i = 0; i < axes; ++i) {
          const double J = in.max_jerk[i] * (1 + 1e-9);
          const double da = out.new_acceleration[i] - a[i];
          const double dv = out.new_velocity[i] - v[i] - a[i] * dt;
          const double dp = out.new_position[i] - p[i] - v[i] * dt - a[i] * dt * dt / 2;
          const double eps = 1e-9 * (1 + std::fabs(p[i]));
          if (std::fabs(da) > J * dt + 1e-12 || std::fabs(dv) > J * dt * dt / 2 + 1e-12 ||
              std::fabs(dp) > J * dt * dt * dt / 6 + eps) {
            ADD_FAILURE() << "run " << run << " axis " << i << " jumps at t = " << out.time << ": da " << da << " dv "
                          << dv << " dp " << dp << (out.new_calculation ? " (re-plan)" : "");
            ++failures;
            break;
          }
          const double vmax = in.max_velocity[i], vmin = in.min_velocity ? (*in.min_velocity)[i] : -vmax;
          const double amax = in.max_acceleration[i], amin = in.min_acceleration ? (*in.min_acceleration)[i] : -amax;
          const double tv = 1e-12 * std::fmax(1.0, vmax), ta = 1e-12 * std::fmax(1.0, amax);
          const bool inside = out.new_velocity[i] <= vmax + tv && out.new_velocity[i] >= vmin - tv &&
                              out.new_acceleration[i] <= amax + ta && out.new_acceleration[i] >= amin - ta;
          // Past its own end an axis continues at its target acceleration, which no
          // limit can hold when it is nonzero (documented): not checked there.
          const bool continuing = out.time > out.trajectory.profile(i).duration() && in.target_acceleration[i] != 0;
          if (check_limits && !inside && !continuing) {
            ADD_FAILURE() << "run " << run << " axis " << i << " leaves the limits at t = " << out.time << ": v "
                          << out.new_velocity[i] << " a " << out.new_acceleration[i] << " (axis problem "
                          << csv_row(detail::axis_problem<N>(in, i)) << ", profile " << out.trajectory.profile(i).duration()
                          << " s of " << out.trajectory.duration() << " s, sync " << static_cast<int>(in.synchronization)
                          << ")";
            ++failures;
            break;
          }
        }
        // Limits are enforced from the first cycle at which every axis is in its
        // admissible set (inside the limits and not doomed to leave them: after
        // lowered limits the brake pre-profile legitimately crosses them).
        bool all_inside = true;
        for (int i = 0; i < axes; ++i) {
          const double vmax = in.max_velocity[i], vmin = in.min_velocity ? (*in.min_velocity)[i] : -vmax;
          const double amax = in.max_acceleration[i], vv = out.new_velocity[i], aa = out.new_acceleration[i];
          const double ramp = aa * aa / (2 * in.max_jerk[i]);
          all_inside = all_inside && vv <= vmax && vv >= vmin && std::fabs(aa) <= amax && (aa <= 0 || vv + ramp <= vmax) &&
                       (aa >= 0 || vv - ramp >= vmin);
        }
        // An axis continuing past its end at a nonzero acceleration may drift into a
        // doomed state; the next plan then brakes first. Re-arm the check after that.
        bool drifting = false;
        for (int i = 0; i < axes; ++i) {
          drifting = drifting || (out.time > out.trajectory.profile(i).duration() && in.target_acceleration[i] != 0);
        }
        check_limits = !drifting && all_inside;
        p = out.new_position;
        v = out.new_velocity;
        a = out.new_acceleration;
        out.pass_to_input(in);
        if (last && r == Result::Finished) {
          ++finished;
          // The exact target state, continued at the target velocity and acceleration
          // since the axis's own end (no drift from re-integration).
          for (int i = 0; i < axes; ++i) {
            const double d =
                out.time - std::fmin(out.trajectory.profile(i).duration(), out.trajectory.duration());
            const double vf = in.target_velocity[i], af = in.target_acceleration[i];
            if (interface == ControlInterface::Position) {
              EXPECT_NEAR(out.new_position[i], in.target_position[i] + d * (vf + 0.5 * af * d), 1e-15)
                  << "run " << run;
            }
            EXPECT_NEAR(out.new_velocity[i], vf + af * d, 1e-15) << "run " << run;
            EXPECT_EQ(out.new_acceleration[i], af) << "run " << run;
          }
          break;
        }
      }
      if (last) break;
      // New targets for every axis (valid for its limits), sometimes new limits.
      for (int i = 0; i < axes; ++i) {
        AxisProblem ap = detail::axis_problem<N>(in, i);
        if (change_limits && rng.chance(0.3)) {
          const double s = rng.uniform(0.3, 1.5);
          in.max_velocity[i] *= s;
          (*in.min_velocity)[i] *= s;
          in.max_acceleration[i] *= rng.uniform(0.5, 1.5);
          (*in.min_acceleration)[i] = -in.max_acceleration[i];
          check_limits = false;
          ap = detail::axis_problem<N>(in, i);
        }
        const State t = random_target_state(rng, ap.limits);
        in.target_position[i] = ap.current.position + rng.uniform(-2, 2);
        in.target_velocity[i] = rng.chance(0.5) ? 0.0 : t.velocity;
        in.target_acceleration[i] = rng.chance(0.5) ? 0.0 : t.acceleration;
        if (!validate(detail::axis_problem<N>(in, i)).ok()) in.target_acceleration[i] = 0;
      }
    }
  }
  std::printf("[ %d axes ] %ld cycles, %ld re-plans, %ld runs reached their final target\n", axes, cycles, replans,
              finished);
  EXPECT_EQ(finished, runs);
}

TEST(OnlineProperty, ThreeAxesPositionTargets) {
  random_changes<3>(3, scaled_cases(300), test_seed() + 800, false, ControlInterface::Position);
}
TEST(OnlineProperty, SevenAxesPositionTargets) {
  random_changes<7>(7, scaled_cases(150), test_seed() + 801, false, ControlInterface::Position);
}
TEST(OnlineProperty, SixAxesDynamicPositionTargetsWithChangingLimits) {
  random_changes<Dynamic>(6, scaled_cases(150), test_seed() + 802, true, ControlInterface::Position);
}
TEST(OnlineProperty, SixAxesVelocityCommands) {
  random_changes<6>(6, scaled_cases(200), test_seed() + 803, false, ControlInterface::Velocity);
}
TEST(OnlineProperty, SixAxesVelocityCommandsWithChangingLimits) {
  random_changes<6>(6, scaled_cases(200), test_seed() + 804, true, ControlInterface::Velocity);
}

// Discrete durations (a multiple of the generator's period), jerk limits up to the
// supported 1e9, targets at rest: update() answers Finished at exactly the cycle at
// which the output reaches the target within the end tolerances, not a cycle early
// (an axis's phases summing to an ulp more than the trajectory's duration) nor late
// (the generator's time a few ulps short of the duration).
void discrete_durations_finish_at_the_target(long runs, std::uint64_t seed) {
  Rng rng(seed);
  std::printf("[ discrete durations ] seed %llu, %ld runs\n", static_cast<unsigned long long>(seed), runs);
  long failures = 0, cycles = 0;
  for (long run = 0; run < runs && failures < 5; ++run) {
    Input<3> in = random_input<3>(rng, 3, ProblemFamily::General, 1.0);
    for (int i = 0; i < 3; ++i) {
      in.max_jerk[i] = rng.log_uniform(1.0, 1e9);
      if (rng.chance(0.3)) in.current_acceleration[i] = 0;
      in.current_acceleration[i] = std::fmin(in.current_acceleration[i], in.max_acceleration[i]);
    }
    const double periods[] = {0.01, 0.001, 0.004, 1.0 / 3000};
    in.control_period = periods[rng.integer(0, 3)];
    in.duration_discretization = DurationDiscretization::Discrete;
    in.synchronization = rng.chance(0.5) ? Synchronization::Time : Synchronization::Phase;
    OnlineGenerator<3> gen(in.control_period);
    Output<3> out;
    const Input<3> start = in;
    for (int k = 1; k <= 1000000; ++k) {
      const Result r = gen.update(in, out);
      ++cycles;
      if (r != Result::Working && r != Result::Finished) {
        ADD_FAILURE() << "run " << run << ": " << to_string(r) << " (" << describe(validate(in)) << ")";
        ++failures;
        break;
      }
      if ((r == Result::Finished) != at_target(in, out)) {
        std::string axes;
        for (int i = 0; i < 3; ++i) axes += "\n  axis " + std::to_string(i) + " " + csv_row(detail::axis_problem(start, i));
        ADD_FAILURE() << "run " << run << " cycle " << k << ": " << to_string(r) << " at t = " << g17(out.time)
                      << " of " << g17(out.trajectory.duration()) << " s, the output "
                      << (r == Result::Finished ? "off" : "at") << " the target; period " << g17(in.control_period)
                      << ", sync " << static_cast<int>(in.synchronization) << axes;
        ++failures;
        break;
      }
      out.pass_to_input(in);
      if (r == Result::Finished) break;
    }
  }
  std::printf("[ discrete durations ] %ld cycles\n", cycles);
  EXPECT_EQ(failures, 0);
}

TEST(OnlineProperty, DiscreteDurationsFinishExactlyWhenTheTargetIsReached) {
  discrete_durations_finish_at_the_target(scaled_cases(300), test_seed() + 805);
}

}  // namespace
}  // namespace softmotion::testing
