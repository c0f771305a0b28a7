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
          // The targets are holdable: past its end an axis keeps the limits too
          // (docs/online.md "After the end").
          if (check_limits && !inside) {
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
        check_limits = all_inside;
        p = out.new_position;
        v = out.new_velocity;
        a = out.new_acceleration;
        out.pass_to_input(in);
        if (last && r == Result::Finished) {
          ++finished;
          // The motion after the end, from the exact target state since the axis's
          // own end (no drift from re-integration).
          for (int i = 0; i < axes; ++i) {
            Profile settle;
            ASSERT_EQ(after_the_end(in, out.trajectory, i, settle), Result::Finished) << "run " << run;
            const Sample e = settle.at_time(out.time - end_time(out.trajectory, i));
            EXPECT_EQ(out.new_position[i], e.position) << "run " << run << " axis " << i;
            EXPECT_EQ(out.new_velocity[i], e.velocity) << "run " << run << " axis " << i;
            EXPECT_EQ(out.new_acceleration[i], e.acceleration) << "run " << run << " axis " << i;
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

// How long the motion after the end of an axis ending in `s` lasts, in closed form
// (docs/math/brake.md for the corner): |a|/j for a holdable state; for one doomed
// high (a > 0, excess e = v + a²/(2j) - v_max > 0) a/j to a = 0 at the peak, then
// down to -sqrt(j e) and back at +j, or, when that is below a_min, a hold at a_min
// of (e - a_min²/j)/|a_min|. The mirror for a state doomed low.
double settle_duration(const State& s, const AxisLimits& l) {
  const double j = l.max_jerk;
  double a = s.acceleration, v = s.velocity, v_lim = l.max_velocity, a_lim = -l.min_acceleration;
  if (a < 0) {
    a = -a;
    v = -v;
    v_lim = -l.min_velocity;
    a_lim = l.max_acceleration;
  }
  const double e = v + a * a / (2 * j) - v_lim;
  if (holdable(s, l) || !(e > 0)) return a / j;
  const double peak = std::sqrt(j * e);
  if (peak <= a_lim) return (a + 2 * peak) / j;
  return (a + 2 * a_lim) / j + (e - a_lim * a_lim / j) / a_lim;
}

// After the end: random holdable and unholdable targets with a != 0, run until
// Finished and `extra` cycles past the longest motion after the end. Every cycle:
// continuity (the change over one period within what |jerk| <= max_jerk allows),
// |jerk| <= max_jerk, the acceleration within its limits, Finished from the end on;
// a holdable axis within its velocity limits throughout; an unholdable one within
// them up to its end, then never beyond v + a|a|/(2j) of its end state, and once the
// brake is over back within the limits, at a = 0 and a constant velocity. Every cycle
// past an axis's end is also the documented continuation from the exact target state,
// bit for bit (no drift).
void after_the_end_keeps_the_limits(long runs, std::uint64_t seed, ControlInterface interface) {
  Rng rng(seed);
  std::printf("[ after the end%s ] seed %llu, %ld runs\n", interface == ControlInterface::Velocity ? ", velocity" : "",
              static_cast<unsigned long long>(seed), runs);
  constexpr int kAxes = 3;
  long failures = 0, cycles_after = 0, unholdable_axes = 0;
  for (long run = 0; run < runs && failures < 5; ++run) {
    Input<kAxes> in = random_input<kAxes>(rng, kAxes, ProblemFamily::General);
    in.control_interface = interface;
    const Synchronization modes[] = {Synchronization::Time, Synchronization::None, Synchronization::TimeIfNecessary,
                                     Synchronization::Phase};
    in.synchronization = modes[rng.integer(0, 3)];
    const double dt = rng.chance(0.5) ? 0.001 : 0.01;
    if (rng.chance(0.3)) {
      in.duration_discretization = DurationDiscretization::Discrete;
      in.control_period = dt;
    }
    bool hold[kAxes];
    double longest = 0;
    for (int i = 0; i < kAxes; ++i) {
      if (rng.chance(0.5)) in.max_jerk[i] *= rng.log_uniform(1.0, 1e3);  // short and long brakes
      hold[i] = rng.chance(0.5);
      const State t = random_moving_target(rng, detail::axis_problem(in, i).limits, hold[i]);
      in.target_velocity[i] = t.velocity;
      in.target_acceleration[i] = t.acceleration;
      unholdable_axes += !hold[i];
      longest = std::fmax(longest, settle_duration(t, detail::axis_problem(in, i).limits));
    }
    const Input<kAxes> start = in;
    auto dump = [&] {
      std::string d = "run " + std::to_string(run) + ", period " + g17(dt) + ", sync " +
                      std::to_string(static_cast<int>(in.synchronization)) + ", discrete " +
                      std::to_string(static_cast<int>(in.duration_discretization));
      for (int i = 0; i < kAxes; ++i) {
        d += "\n  axis " + std::to_string(i) + (hold[i] ? " holdable " : " unholdable ") +
             csv_row(detail::axis_problem(start, i));
      }
      return d;
    };
    Validation why;
    Trajectory<kAxes> offline;
    if (calculate(in, offline, &why) != Result::Finished) {
      ADD_FAILURE() << "refused: " << describe(why) << "\n" << dump();
      ++failures;
      continue;
    }
    OnlineGenerator<kAxes> gen(dt);
    Output<kAxes> out;
    Vector<kAxes> p = in.current_position, v = in.current_velocity, a = in.current_acceleration;
    const long extra = 50;
    long past = -1;  // cycles since Finished
    bool failed = false;
    for (long k = 0; k < 2000000 && past < static_cast<long>(longest / dt) + extra && !failed; ++k) {
      const Result r = gen.update(in, out);
      if (past >= 0) ++cycles_after;
      if (r == Result::Finished && past < 0) past = 0;
      if (past >= 0) ++past;
      auto fail = [&](int i, const std::string& what) {
        ADD_FAILURE() << "axis " << i << " " << what << " at t = " << g17(out.time) << " (its end "
                      << g17(end_time(out.trajectory, i)) << " s, trajectory " << g17(out.trajectory.duration())
                      << " s): p " << g17(out.new_position[i]) << " v " << g17(out.new_velocity[i]) << " a "
                      << g17(out.new_acceleration[i]) << " j " << g17(out.new_jerk[i]) << ", " << to_string(r) << "\n"
                      << dump();
        ++failures;
        failed = true;
      };
      if (past > 0 && r != Result::Finished) {
        fail(0, "not Finished after the end");
        break;
      }
      if (r != Result::Working && r != Result::Finished) {
        fail(0, "refused");
        break;
      }
      for (int i = 0; i < kAxes && !failed; ++i) {
        const AxisLimits l = detail::axis_problem(in, i).limits;
        const double J = l.max_jerk * (1 + 1e-9);
        const double da = out.new_acceleration[i] - a[i];
        const double dv = out.new_velocity[i] - v[i] - a[i] * dt;
        const double dp = out.new_position[i] - p[i] - v[i] * dt - a[i] * dt * dt / 2;
        const double eps = 1e-9 * (1 + std::fabs(p[i]));
        const double tv = tolerance::scaled(tolerance::kLimit, std::fmax(l.max_velocity, -l.min_velocity));
        const double ta = tolerance::scaled(tolerance::kLimit, std::fmax(l.max_acceleration, -l.min_acceleration));
        const double vv = out.new_velocity[i], aa = out.new_acceleration[i];
        if (std::fabs(da) > J * dt + 1e-12 || std::fabs(dv) > J * dt * dt / 2 + 1e-12 ||
            std::fabs(dp) > J * dt * dt * dt / 6 + eps) {
          fail(i, "jumps (da " + g17(da) + ", dv " + g17(dv) + ", dp " + g17(dp) + ")");
          break;
        }
        if (std::fabs(out.new_jerk[i]) > J) fail(i, "exceeds the jerk limit");
        if (aa > l.max_acceleration + ta || aa < l.min_acceleration - ta) fail(i, "leaves the acceleration limits");
        const double end = end_time(out.trajectory, i);
        const bool inside = vv <= l.max_velocity + tv && vv >= l.min_velocity - tv;
        if (out.time < end || hold[i]) {
          if (!inside) fail(i, "leaves the velocity limits");
          if (out.time < end) continue;
        }
        // Past the axis's end: the continuation from the exact target state.
        Profile settle;
        if (after_the_end(in, out.trajectory, i, settle) != Result::Finished) fail(i, "settle_acceleration refused");
        const Sample e = settle.at_time(out.time - end);
        if (out.new_position[i] != e.position || vv != e.velocity || aa != e.acceleration) {
          fail(i, "is not the continuation from the target state (p " + g17(e.position) + ", v " + g17(e.velocity) +
                      ", a " + g17(e.acceleration) + ")");
        }
        const double vf = in.target_velocity[i], af = in.target_acceleration[i];
        const double peak = vf + af * std::fabs(af) / (2 * l.max_jerk);
        if (!hold[i] && (af > 0 ? vv > peak + tv : vv < peak - tv)) {
          fail(i, "goes beyond v + a|a|/(2j) = " + g17(peak) + " of its end state");
        }
        const double settled = settle_duration(State{0, vf, af}, l);
        if (out.time - end > settled * (1 + 1e-9) + 1e-12) {
          if (!inside) fail(i, "is not back within the velocity limits after its brake");
          if (aa != 0) fail(i, "keeps a nonzero acceleration after " + g17(settled) + " s");
          if (out.time - dt - end > settled * (1 + 1e-9) + 1e-12 && vv != v[i]) {
            fail(i, "does not keep a constant velocity (" + g17(v[i]) + " before)");
          }
        }
      }
      p = out.new_position;
      v = out.new_velocity;
      a = out.new_acceleration;
      out.pass_to_input(in);
    }
    if (!failed && past < 0) {
      ADD_FAILURE() << "never finished\n" << dump();
      ++failures;
    }
  }
  std::printf("[ after the end ] %ld unholdable axes of %ld, %ld cycles past Finished\n", unholdable_axes,
              runs * kAxes, cycles_after);
  EXPECT_EQ(failures, 0);
}

TEST(OnlineProperty, AfterTheEndEachAxisSettlesWithinTheLimitsFromItsExactTarget) {
  after_the_end_keeps_the_limits(scaled_cases(300), test_seed() + 806, ControlInterface::Position);
}
TEST(OnlineProperty, AfterTheEndVelocityCommandsSettleWithinTheLimits) {
  after_the_end_keeps_the_limits(scaled_cases(200), test_seed() + 807, ControlInterface::Velocity);
}

TEST(OnlineProperty, DiscreteDurationsFinishExactlyWhenTheTargetIsReached) {
  discrete_durations_finish_at_the_target(scaled_cases(300), test_seed() + 805);
}

}  // namespace
}  // namespace softmotion::testing
