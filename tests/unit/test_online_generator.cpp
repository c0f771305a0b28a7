// softmotion — online/online_generator.hpp: the control-cycle loop (ALGORITHM.md §12).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "softmotion/softmotion.hpp"
#include "support/online_checks.hpp"
#include "support/random_inputs.hpp"
#include "support/reference.hpp"

namespace softmotion {
namespace {

Input<3> paper_input() {
  Input<3> in;
  in.max_velocity.setConstant(0.15);
  in.max_acceleration.setConstant(0.3);
  in.max_jerk.setConstant(0.9);
  return in;
}

TEST(OnlineGeneratorTest, SteppingReproducesTheOfflineTrajectorySampleForSample) {
  Input<3> in = paper_input();
  in.current_velocity << 0.05, -0.02, 0.0;
  in.target_position << 0.3, -0.1, 0.05;
  in.target_velocity << 0.02, 0.0, 0.0;
  Trajectory<3> offline;
  ASSERT_EQ(calculate(in, offline), Result::Finished);
  OnlineGenerator<3> gen(0.01);
  Output<3> out;
  Vector<3> p, v, a, j;
  int cycles = 0, calculations = 0;
  Result r;
  while ((r = gen.update(in, out)) == Result::Working) {
    ++cycles;
    calculations += out.new_calculation;
    offline.at_time(out.time, p, v, a, j);
    EXPECT_NEAR((out.new_position - p).norm(), 0, 1e-14) << out.time;
    EXPECT_NEAR((out.new_velocity - v).norm(), 0, 1e-14) << out.time;
    EXPECT_NEAR((out.new_acceleration - a).norm(), 0, 1e-14) << out.time;
    EXPECT_NEAR(out.time, 0.01 * cycles, 1e-12);
    out.pass_to_input(in);
  }
  EXPECT_EQ(r, Result::Finished);
  EXPECT_EQ(calculations, 1);
  EXPECT_NEAR(cycles * 0.01, offline.duration(), 0.0101);
}

TEST(OnlineGeneratorTest, AfterFinishedTheOutputStaysExactlyAtTheTarget) {
  Input<3> in = paper_input();
  in.target_position << 0.1, 0.2, -0.3;
  OnlineGenerator<3> gen(0.001);
  Output<3> out;
  while (gen.update(in, out) == Result::Working) out.pass_to_input(in);
  for (int k = 0; k < 1000; ++k) {
    out.pass_to_input(in);
    ASSERT_EQ(gen.update(in, out), Result::Finished);
    EXPECT_EQ(out.new_position, in.target_position);
    EXPECT_TRUE(out.new_velocity.isZero(0));
    EXPECT_TRUE(out.new_acceleration.isZero(0));
  }
}

// Runs one axis of the paper's limits to the target (v, a) at position 0.3, then
// `after` seconds past Finished; returns the velocities of every cycle past it and
// checks that it stays Finished, continuous and within the jerk and acceleration limits.
std::vector<double> velocities_after_the_end(double v, double a, double after, bool& holdable_end) {
  Input<1> in;
  in.max_velocity << 0.15;
  in.max_acceleration << 0.3;
  in.max_jerk << 0.9;
  in.target_position << 0.3;
  in.target_velocity << v;
  in.target_acceleration << a;
  OnlineGenerator<1> gen(0.001);
  Output<1> out;
  while (gen.update(in, out) == Result::Working) out.pass_to_input(in);
  holdable_end = out.trajectory.end_state_holdable(0);
  std::vector<double> velocities;
  double a_before = out.new_acceleration[0];
  for (int k = 0; k < static_cast<int>(after / 0.001); ++k) {
    out.pass_to_input(in);
    EXPECT_EQ(gen.update(in, out), Result::Finished) << k;
    EXPECT_LE(std::fabs(out.new_jerk[0]), 0.9) << k;
    EXPECT_LE(std::fabs(out.new_acceleration[0] - a_before), 0.9 * 0.001 * (1 + 1e-12)) << k;
    EXPECT_LE(std::fabs(out.new_acceleration[0]), 0.3 + 1e-12) << k;
    a_before = out.new_acceleration[0];
    velocities.push_back(out.new_velocity[0]);
  }
  EXPECT_EQ(out.new_acceleration[0], 0.0);
  return velocities;
}

TEST(OnlineGeneratorTest, AfterTheEndAHoldableTargetRampsItsAccelerationToZero) {
  // v + a²/(2j) = 0.05 + 0.04/1.8 ≈ 0.0722 < 0.15: a ramp of 0.2/0.9 s at -j, then
  // that velocity for good.
  bool holdable_end = false;
  const std::vector<double> v = velocities_after_the_end(0.05, 0.2, 2.0, holdable_end);
  EXPECT_TRUE(holdable_end);
  for (double x : v) EXPECT_LE(x, 0.05 + 0.04 / 1.8 + 1e-15);
  EXPECT_NEAR(v.back(), 0.05 + 0.04 / 1.8, 1e-15);
  EXPECT_EQ(v.back(), v[v.size() - 1000]);  // constant after the ramp
}

TEST(OnlineGeneratorTest, AfterTheEndAnUnholdableTargetBrakesOntoTheVelocityLimit) {
  // v + a²/(2j) = 0.14 + 0.04/1.8 ≈ 0.1622 > 0.15: the velocity peaks there (the least
  // excess any jerk-limited motion can have), then comes back to 0.15 at a = 0 after
  // 0.2/0.9 + 2 sqrt(0.9 (0.1622 - 0.15))/0.9 ≈ 0.455 s, and keeps it.
  bool holdable_end = true;
  const std::vector<double> v = velocities_after_the_end(0.14, 0.2, 2.0, holdable_end);
  EXPECT_FALSE(holdable_end);
  const double peak = 0.14 + 0.04 / 1.8;
  double highest = 0;
  for (double x : v) highest = std::fmax(highest, x);
  EXPECT_LE(highest, peak + 1e-15);
  EXPECT_GT(highest, peak - 1e-6);
  for (std::size_t k = 460; k < v.size(); ++k) ASSERT_NEAR(v[k], 0.15, 1e-15) << k;
  EXPECT_EQ(v.back(), v[500]);
}

TEST(OnlineGeneratorTest, DiscreteDurationsWithAHighJerkFinishExactlyAtTheTarget) {
  // The trajectory lasts 1.0050000000000001 s (a multiple of the period) while the
  // axis's phases sum to 1.0050000000000003 s: the cycle at the trajectory's end must
  // give the target, not the profile two ulps before its end (a 1.45e-7 off the target).
  Input<1> in;
  in.current_position << 0.0;
  in.current_velocity << 1.1870671280109453;
  in.current_acceleration << 0.0;
  in.target_position << 1.548373057304214;
  in.target_velocity << 0.0;
  in.target_acceleration << 0.0;
  in.max_velocity << 3.870377291454453;
  in.max_acceleration << 4.109240869997163;
  in.max_jerk << 1e9;
  in.duration_discretization = DurationDiscretization::Discrete;
  in.control_period = 0.001;
  OnlineGenerator<1> gen(0.001);
  Output<1> out;
  int finished = -1;
  for (int k = 1; k <= 1100 && finished < 0; ++k) {
    const Result r = gen.update(in, out);
    ASSERT_TRUE(r == Result::Working || r == Result::Finished) << to_string(r);
    const bool reached = testing::at_target(in, out);
    ASSERT_EQ(r == Result::Finished, reached)
        << "cycle " << k << ": " << to_string(r) << " at t = " << testing::g17(out.time) << " of "
        << testing::g17(out.trajectory.duration()) << " s, p " << testing::g17(out.new_position[0]) << " v "
        << testing::g17(out.new_velocity[0]) << " a " << testing::g17(out.new_acceleration[0]);
    if (r == Result::Finished) finished = k;
    out.pass_to_input(in);
  }
  ASSERT_EQ(finished, 1005);
  EXPECT_EQ(out.new_position[0], in.target_position[0]);
  EXPECT_EQ(out.new_velocity[0], 0.0);
  EXPECT_EQ(out.new_acceleration[0], 0.0);
}

TEST(OnlineGeneratorTest, UnsynchronisedAxesEachEndAtTheirOwnTarget) {
  // With None the axes end at different times; each continues from its own target
  // (at rest here) while the others still move, and Finished comes with the slowest.
  for (const DurationDiscretization d : {DurationDiscretization::Continuous, DurationDiscretization::Discrete}) {
    Input<3> in = paper_input();
    in.synchronization = Synchronization::None;
    in.duration_discretization = d;
    in.control_period = 0.001;
    in.target_position << 0.3, -0.05, 0.01;
    in.max_jerk << 0.9, 1e9, 50.0;
    Trajectory<3> offline;
    ASSERT_EQ(calculate(in, offline), Result::Finished);
    OnlineGenerator<3> gen(0.001);
    Output<3> out;
    Result r = Result::Working;
    int cycles = 0;
    while (r == Result::Working && cycles < 100000) {
      r = gen.update(in, out);
      ++cycles;
      for (int i = 0; i < 3; ++i) {
        if (out.time < offline.profile(i).duration()) continue;
        ASSERT_EQ(out.new_position[i], in.target_position[i]) << "axis " << i << " at t = " << out.time;
        ASSERT_EQ(out.new_velocity[i], 0.0) << "axis " << i << " at t = " << out.time;
        ASSERT_EQ(out.new_acceleration[i], 0.0) << "axis " << i << " at t = " << out.time;
      }
      EXPECT_EQ(r == Result::Finished, out.time >= offline.duration()) << "t = " << out.time;
      out.pass_to_input(in);
    }
    ASSERT_EQ(r, Result::Finished);
    EXPECT_TRUE(testing::at_target(in, out));
    EXPECT_LT(offline.profile(2).duration() + 0.1, offline.profile(1).duration());  // three different ends
    EXPECT_LT(offline.profile(1).duration() + 0.1, offline.profile(0).duration());
  }
}

TEST(OnlineGeneratorTest, AChangedTargetIsReplannedWithoutAJump) {
  Input<3> in = paper_input();
  in.target_position << 0.3, 0.0, 0.0;
  OnlineGenerator<3> gen(0.01);
  Output<3> out;
  for (int k = 0; k < 60; ++k) {
    ASSERT_EQ(gen.update(in, out), Result::Working);
    out.pass_to_input(in);
  }
  const Vector<3> p0 = out.new_position, v0 = out.new_velocity, a0 = out.new_acceleration;
  in.target_position << -0.1, 0.05, 0.0;  // reverse
  ASSERT_EQ(gen.update(in, out), Result::Working);
  EXPECT_TRUE(out.new_calculation);
  EXPECT_GT(out.calculation_duration_us, 0.0);
  // One period later: p, v, a move by at most what the limits allow in 10 ms.
  EXPECT_LE((out.new_acceleration - a0).cwiseAbs().maxCoeff(), 0.9 * 0.01 + 1e-12);
  EXPECT_LE((out.new_velocity - v0).cwiseAbs().maxCoeff(), 0.3 * 0.01 + 1e-12);
  EXPECT_LE((out.new_position - p0).cwiseAbs().maxCoeff(), 0.15 * 0.01 + 1e-12);
}

TEST(OnlineGeneratorTest, VelocityModeReachesTheCommandInTheVelocityInterfaceTime) {
  Input<3> in = paper_input();
  in.control_interface = ControlInterface::Velocity;
  in.synchronization = Synchronization::None;
  in.target_velocity << 0.1, -0.15, 0.05;
  Profile single;
  ASSERT_EQ(solve_velocity(State{0, 0, 0}, -0.15, 0.0, AxisLimits::symmetric(0.15, 0.3, 0.9), single),
            Result::Finished);
  OnlineGenerator<3> gen(0.01);
  Output<3> out;
  double reached = -1;
  for (int k = 0; k < 300; ++k) {
    const Result r = gen.update(in, out);
    ASSERT_TRUE(r == Result::Working || r == Result::Finished);
    EXPECT_LE(out.new_velocity.cwiseAbs().maxCoeff(), 0.15 + 1e-12);
    EXPECT_LE(out.new_acceleration.cwiseAbs().maxCoeff(), 0.3 + 1e-12);
    if (reached < 0 && (out.new_velocity - in.target_velocity).norm() < 1e-12) reached = out.time;
    out.pass_to_input(in);
  }
  // The slowest axis (0 -> -0.15 m/s) needs the velocity-interface time, within a period.
  EXPECT_GE(reached, single.duration() - 1e-9);
  EXPECT_LE(reached, single.duration() + 0.01 + 1e-9);
  // The position keeps moving at the commanded velocity.
  const Vector<3> before = out.new_position;
  ASSERT_EQ(gen.update(in, out), Result::Finished);
  EXPECT_NEAR((out.new_position - before - 0.01 * in.target_velocity).norm(), 0, 1e-12);
}

TEST(OnlineGeneratorTest, LoweringTheVelocityLimitMidMotionBrakesIntoIt) {
  Input<3> in = paper_input();
  in.target_position << 2.0, 0.0, 0.0;
  OnlineGenerator<3> gen(0.01);
  Output<3> out;
  for (int k = 0; k < 200; ++k) {  // cruising at 0.15 m/s
    ASSERT_EQ(gen.update(in, out), Result::Working);
    out.pass_to_input(in);
  }
  ASSERT_NEAR(out.new_velocity[0], 0.15, 1e-12);
  in.max_velocity.setConstant(0.05);
  double previous = out.new_velocity[0];
  bool inside = false;
  for (int k = 0; k < 200; ++k) {
    ASSERT_EQ(gen.update(in, out), Result::Working);
    out.pass_to_input(in);
    const double v = out.new_velocity[0];
    EXPECT_LE(v, previous + 1e-12) << "the brake never speeds up";
    EXPECT_GE(v, 0.05 - 1e-12) << "nor undershoots the new limit (no reversal)";
    EXPECT_LE(std::fabs(out.new_acceleration[0]), 0.3 + 1e-12);
    previous = v;
    inside = inside || v <= 0.05 + 1e-12;
    if (inside) {
      EXPECT_LE(v, 0.05 + 1e-12);
    }
  }
  EXPECT_TRUE(inside);
  in.max_velocity.setConstant(0.15);  // raising it again speeds up smoothly
  for (int k = 0; k < 100; ++k) {
    ASSERT_EQ(gen.update(in, out), Result::Working);
    out.pass_to_input(in);
  }
  EXPECT_NEAR(out.new_velocity[0], 0.15, 1e-12);
}

TEST(OnlineGeneratorTest, InvalidInputMidMotionIsRefusedWithoutCorruptingTheState) {
  Input<3> in = paper_input();
  in.target_position << 0.2, 0.0, 0.0;
  OnlineGenerator<3> gen(0.01);
  Output<3> out;
  for (int k = 0; k < 30; ++k) {
    ASSERT_EQ(gen.update(in, out), Result::Working);
    out.pass_to_input(in);
  }
  const Output<3> before = out;
  Input<3> bad = in;
  bad.target_position[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(gen.update(bad, out), Result::ErrorNotFinite);
  EXPECT_EQ(out.new_position, before.new_position);
  EXPECT_EQ(out.time, before.time);
  bad = in;
  bad.max_jerk[2] = -1;
  EXPECT_EQ(gen.update(bad, out), Result::ErrorInvalidLimit);
  // The valid input continues the same trajectory, without a new calculation.
  ASSERT_EQ(gen.update(in, out), Result::Working);
  EXPECT_FALSE(out.new_calculation);
  EXPECT_NEAR(out.time, before.time + 0.01, 1e-12);
}

// The bytes of an object, to tell that a refused update wrote nothing into it (not a
// single field, padding included: the generator must not write at all).
template <class T>
std::vector<unsigned char> bytes_of(const T& x) {
  const auto* b = reinterpret_cast<const unsigned char*>(&x);
  return std::vector<unsigned char>(b, b + sizeof(T));
}

TEST(OnlineGeneratorTest, ARefusedUpdateLeavesEveryFieldOfTheOutputBitwiseUnchanged) {
  Input<3> in = paper_input();
  in.target_position << 0.2, 0.1, 0.0;
  OnlineGenerator<3> gen(0.01);
  Output<3> out;
  for (int k = 0; k < 30; ++k) {
    ASSERT_EQ(gen.update(in, out), Result::Working);
    out.pass_to_input(in);
  }
  in.target_position[0] = -0.1;  // a re-planning cycle: calculation_duration_us > 0, new_calculation true
  ASSERT_EQ(gen.update(in, out), Result::Working);
  ASSERT_TRUE(out.new_calculation);
  ASSERT_GT(out.calculation_duration_us, 0.0);
  out.pass_to_input(in);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Refusal {
    const char* what;
    void (*spoil)(Input<3>&, double);
    Result code;
  };
  const Refusal refusals[] = {
      {"NaN target position", [](Input<3>& i, double x) { i.target_position[1] = x; }, Result::ErrorNotFinite},
      {"NaN current velocity", [](Input<3>& i, double x) { i.current_velocity[2] = x; }, Result::ErrorNotFinite},
      {"negative jerk limit", [](Input<3>& i, double) { i.max_jerk[0] = -1; }, Result::ErrorInvalidLimit},
      {"target velocity beyond its limit", [](Input<3>& i, double) { i.target_velocity[0] = 1.0; },
       Result::ErrorTargetOutsideLimits},
  };
  for (const Refusal& r : refusals) {
    Input<3> bad = in;
    r.spoil(bad, nan);
    const Output<3> before = out;
    const std::vector<unsigned char> raw = bytes_of(out);
    ASSERT_EQ(gen.update(bad, out), r.code) << r.what;
    EXPECT_TRUE(bytes_of(out) == raw) << r.what << ": the output was written";
    // Field by field, for a readable failure.
    EXPECT_TRUE(bytes_of(out.new_position) == bytes_of(before.new_position)) << r.what;
    EXPECT_TRUE(bytes_of(out.new_velocity) == bytes_of(before.new_velocity)) << r.what;
    EXPECT_TRUE(bytes_of(out.new_acceleration) == bytes_of(before.new_acceleration)) << r.what;
    EXPECT_TRUE(bytes_of(out.new_jerk) == bytes_of(before.new_jerk)) << r.what;
    EXPECT_TRUE(bytes_of(out.time) == bytes_of(before.time)) << r.what;
    EXPECT_EQ(out.new_calculation, before.new_calculation) << r.what;
    EXPECT_TRUE(bytes_of(out.calculation_duration_us) == bytes_of(before.calculation_duration_us))
        << r.what << ": " << out.calculation_duration_us << " instead of " << before.calculation_duration_us;
    EXPECT_EQ(out.trajectory.duration(), before.trajectory.duration()) << r.what;
  }
  // The generator was not changed either: the valid input continues without a re-plan.
  const double time = out.time;
  ASSERT_EQ(gen.update(in, out), Result::Working);
  EXPECT_FALSE(out.new_calculation);
  EXPECT_EQ(out.calculation_duration_us, 0.0);
  EXPECT_NEAR(out.time, time + 0.01, 1e-12);
}

TEST(OnlineGeneratorTest, ADynamicGeneratorRefusesAnotherAxisCount) {
  OnlineGenerator<Dynamic> gen(2, 0.01);
  Input<Dynamic> in(5);
  in.max_velocity.setConstant(1.0);
  in.max_acceleration.setConstant(1.0);
  in.max_jerk.setConstant(1.0);
  in.target_position.setConstant(1.0);
  Output<Dynamic> out(5);
  out.new_position.setConstant(7.0);
  EXPECT_EQ(gen.update(in, out), Result::ErrorSizeMismatch);
  EXPECT_EQ(out.new_position[4], 7.0);
  Input<Dynamic> two(2);
  two.max_velocity.setConstant(1.0);
  two.max_acceleration.setConstant(1.0);
  two.max_jerk.setConstant(1.0);
  EXPECT_EQ(gen.update(two, out), Result::ErrorSizeMismatch);  // an output of 5 axes
  Output<Dynamic> fits(2);
  EXPECT_EQ(gen.update(two, fits), Result::Finished);
}

TEST(OnlineGeneratorTest, ControlPeriodsOutsideTheDocumentedRangeAreRefused) {
  // docs/errors.md, ErrorInvalidControlPeriod: [tolerance::kMinControlPeriod, tolerance::kMaxDuration].
  const double inf = std::numeric_limits<double>::infinity();
  Input<3> in = paper_input();
  in.target_position << 0.1, 0.2, -0.3;
  for (const double dt : {0.0, -0.0, -0.001, -inf, inf, std::numeric_limits<double>::quiet_NaN(),
                          std::nextafter(tolerance::kMinControlPeriod, 0.0), 1e-300,
                          std::nextafter(tolerance::kMaxDuration, inf), 2e6}) {
    OnlineGenerator<3> gen(dt);
    Output<3> out;
    out.new_position.setConstant(7.0);
    out.time = 3.0;
    EXPECT_EQ(gen.update(in, out), Result::ErrorInvalidControlPeriod) << "period " << dt;
    EXPECT_EQ(out.new_position[0], 7.0) << "period " << dt;
    EXPECT_EQ(out.time, 3.0) << "period " << dt;
  }
  // Both ends of the range are accepted: a 1 GHz loop runs, a period of 1e6 s ends the motion at once.
  OnlineGenerator<3> fastest(tolerance::kMinControlPeriod), slowest(tolerance::kMaxDuration);
  Output<3> out;
  EXPECT_EQ(fastest.update(in, out), Result::Working);
  EXPECT_EQ(out.time, tolerance::kMinControlPeriod);
  EXPECT_EQ(slowest.update(in, out), Result::Finished);
  EXPECT_EQ(out.time, tolerance::kMaxDuration);
}

TEST(OnlineGeneratorTest, AFedBackMeasuredStateTriggersAReplan) {
  Input<3> in = paper_input();
  in.target_position << 0.2, 0.0, 0.0;
  OnlineGenerator<3> gen(0.01);
  Output<3> out;
  ASSERT_EQ(gen.update(in, out), Result::Working);
  out.pass_to_input(in);
  in.current_position[0] += 1e-4;  // the measured state differs from the commanded one
  ASSERT_EQ(gen.update(in, out), Result::Working);
  EXPECT_TRUE(out.new_calculation);
}

}  // namespace
}  // namespace softmotion
