// softmotion — docs/errors.md, row by row: each bad input gets its code, and the
// message of its report names the field and the axis.
//
// One test case per row of the table (the row names below are the ones in the
// doc). Entry points without a report (the one-axis step-2 duration, the online
// generator's control period) are checked for their code and for leaving their
// outputs untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "softmotion/softmotion.hpp"

namespace softmotion {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// What a call answered: its code and, when the API reports one, the message.
struct Outcome {
  Result code = Result::Finished;
  bool has_report = false;
  std::string message;
};

struct Row {
  const char* name;
  std::function<Outcome()> run;
  Result code;
  std::vector<std::string> mentions;  ///< substrings of the message: field[axis], bounds, ...
};

/// Three axes at rest going to (1, -1, 0.5) under unit limits.
Input<3> three_axes() {
  Input<3> in;
  in.target_position << 1, -1, 0.5;
  in.max_velocity.setConstant(1);
  in.max_acceleration.setConstant(1);
  in.max_jerk.setConstant(1);
  return in;
}

Input<Dynamic> three_axes_dynamic() {
  Input<Dynamic> in(3);
  in.target_position << 1, -1, 0.5;
  in.max_velocity.setConstant(1);
  in.max_acceleration.setConstant(1);
  in.max_jerk.setConstant(1);
  return in;
}

template <int N>
Outcome calc(const Input<N>& in) {
  Trajectory<N> t = make_trajectory<N>(in.axes() > 0 ? in.axes() : 1);
  Validation d;
  Outcome o;
  o.code = calculate(in, t, &d);
  o.has_report = true;
  o.message = describe(d);
  // A refused input is refused by validate() the same way (except solver-level codes).
  const Validation v = validate(in);
  if (!v.ok()) {
    EXPECT_EQ(v.code, o.code);
    EXPECT_EQ(v.field, d.field);
    EXPECT_EQ(v.axis, d.axis);
  }
  return o;
}

template <class F>
Outcome with(F mutate) {
  Input<3> in = three_axes();
  mutate(in);
  return calc(in);
}

template <class F>
Outcome with_dynamic(F mutate) {
  Input<Dynamic> in = three_axes_dynamic();
  mutate(in);
  return calc(in);
}

/// A path P0 → P1 → P2 over two axes.
PathInput<Dynamic> two_segment_path() {
  PathInput<Dynamic> in(2);
  in.max_velocity.setConstant(1);
  in.max_acceleration.setConstant(1);
  in.max_jerk.setConstant(2);
  Vector<Dynamic> p(2);
  p << 0, 0;
  in.positions.push_back(p);
  p << 1, 0;
  in.positions.push_back(p);
  p << 1, 1;
  in.positions.push_back(p);
  return in;
}

template <class F>
Outcome path_with(F mutate) {
  PathInput<Dynamic> in = two_segment_path();
  mutate(in);
  PathTrajectory<Dynamic> out;
  Validation d;
  Outcome o;
  o.code = plan_path(in, out, &d);
  o.has_report = true;
  o.message = describe(d);
  return o;
}

/// One-axis step 2 at a requested duration (no report: the only input is the duration).
Outcome step2_at(double T) {
  const AxisProblem p{{0, 0, 0}, {1, 0, 0}, AxisLimits::symmetric(1, 1, 1)};
  Profile prof;
  prof.append(1.0, 0.5);
  Outcome o;
  o.code = solve_for_duration(p, T, prof);
  if (o.code != Result::Finished) {
    EXPECT_EQ(prof.phase_count(), 1) << "output touched";
  }
  if (o.code == Result::Finished) {
    EXPECT_NEAR(prof.duration(), T, 1e-9 * T);
  }
  return o;
}

const double kJustAbove1e12 = std::nextafter(tolerance::kMaxMagnitude, kInf);

const Row kRows[] = {
    // ---- non-finite values ----
    {"NaNValue", [] { return with([](Input<3>& in) { in.current_position[1] = kNaN; }); },
     Result::ErrorNotFinite, {"current_position[1]", "not finite"}},
    {"PlusInfinity", [] { return with([](Input<3>& in) { in.max_jerk[2] = kInf; }); },
     Result::ErrorNotFinite, {"max_jerk[2]"}},
    {"MinusInfinity", [] { return with([](Input<3>& in) { in.target_velocity[0] = -kInf; }); },
     Result::ErrorNotFinite, {"target_velocity[0]"}},
    {"NaNNormLimit", [] {
       return with([](Input<3>& in) {
         in.synchronization = Synchronization::Phase;
         in.norm_limits = NormLimits{kNaN, 1, 1};
       });
     },
     Result::ErrorNotFinite, {"norm_limits.max_velocity"}},
    {"NaNTargetPositionOfVelocityAxis", [] {
       return with([](Input<3>& in) {
         in.per_axis_control_interface = AxisArray<ControlInterface, 3>{
             ControlInterface::Position, ControlInterface::Velocity, ControlInterface::Position};
         in.target_position[1] = kNaN;
       });
     },
     Result::ErrorNotFinite, {"target_position[1]"}},
    // ---- limits ----
    {"NegativeLimit", [] { return with([](Input<3>& in) { in.max_acceleration[1] = -2; }); },
     Result::ErrorInvalidLimit, {"max_acceleration[1] = -2", "must be > 0"}},
    {"ZeroJerkLimit", [] { return with([](Input<3>& in) { in.max_jerk[0] = 0; }); },
     Result::ErrorInvalidLimit, {"max_jerk[0] = 0"}},
    {"ZeroVelocityLimit", [] { return with([](Input<3>& in) { in.max_velocity[2] = 0; }); },
     Result::ErrorInvalidLimit, {"max_velocity[2] = 0"}},
    {"MinVelocityAboveMax", [] {
       return with([](Input<3>& in) {
         in.min_velocity = Vector<3>(-1, -1, 2);  // min 2 > max 1
       });
     },
     Result::ErrorInvalidLimit, {"min_velocity[2] = 2", "must be <= 0"}},
    {"MinAccelerationAboveMax", [] {
       return with([](Input<3>& in) { in.min_acceleration = Vector<3>(3, -1, -1); });
     },
     Result::ErrorInvalidLimit, {"min_acceleration[0] = 3", "must be < 0"}},
    {"ZeroNormLimit", [] {
       return with([](Input<3>& in) {
         in.synchronization = Synchronization::Phase;
         in.norm_limits = NormLimits{1, 0, 1};
       });
     },
     Result::ErrorInvalidLimit, {"norm_limits.max_acceleration"}},
    // ---- targets ----
    {"TargetVelocityAboveLimit", [] { return with([](Input<3>& in) { in.target_velocity[1] = 1.5; }); },
     Result::ErrorTargetOutsideLimits, {"target_velocity[1] = 1.5", "above max_velocity[1] = 1"}},
    {"TargetAccelerationBelowLimit", [] { return with([](Input<3>& in) { in.target_acceleration[2] = -2; }); },
     Result::ErrorTargetOutsideLimits, {"target_acceleration[2] = -2", "below min_acceleration[2] = -1"}},
    {"TargetUnreachable", [] {
       return with([](Input<3>& in) {
         in.target_velocity[0] = 0.9;  // arriving with a = -0.5 needs v = 1.025 just before
         in.target_acceleration[0] = -0.5;
       });
     },
     Result::ErrorTargetUnreachable, {"target_acceleration[0] = -0.5", "max_velocity[0]"}},
    {"TargetUnreachableFromThisStart", [] {
       return with([](Input<3>& in) {
         in.current_velocity[2] = 1;  // decelerating already, but its apex level 1.125 < 1.4
         in.current_acceleration[2] = -0.5;
         in.target_velocity[2] = 0.9;  // arriving with a = -1 needs v = 1.4 just before
         in.target_acceleration[2] = -1;
       });
     },
     Result::ErrorTargetUnreachable,
     {"target_acceleration[2] = -1", "max_velocity[2] = 1", "at least 1.3999999999999999", "this start has 1.125"}},
    {"TargetPositionUnreachableWithItsState", [] {
       return with([](Input<3>& in) {
         in.current_velocity[0] = 1;  // (1, -1) reaches (0.9, -1) by holding a = -1 for 0.1 s: 0.095 ahead
         in.current_acceleration[0] = -1;
         in.target_velocity[0] = 0.9;
         in.target_acceleration[0] = -1;
         in.target_position[0] = 0.5;  // far beyond what such a motion covers
       });
     },
     Result::ErrorTargetUnreachable, {"target_position[0] = 0.5", "keeps its sign"}},
    {"TargetUnholdable", [] {
       return with([](Input<3>& in) {
         in.target_velocity[1] = 0.9;  // after arriving with a = +0.5 the velocity rises to 1.025
         in.target_acceleration[1] = 0.5;
         in.require_holdable_target = true;
       });
     },
     Result::ErrorTargetUnholdable, {"target_acceleration[1] = 0.5", "max_velocity[1]", "require_holdable_target"}},
    // ---- sizes (Dynamic) ----
    {"MismatchedVectorSize", [] { return with_dynamic([](Input<Dynamic>& in) { in.target_position.resize(2); }); },
     Result::ErrorSizeMismatch, {"target_position has 2 entries, expected 3"}},
    {"MismatchedOptionalLimitSize", [] {
       return with_dynamic([](Input<Dynamic>& in) { in.min_velocity = Vector<Dynamic>::Constant(4, -1.0); });
     },
     Result::ErrorSizeMismatch, {"min_velocity has 4 entries, expected 3"}},
    {"MismatchedPerAxisInterfaceSize", [] {
       return with_dynamic([](Input<Dynamic>& in) {
         in.per_axis_control_interface = std::vector<ControlInterface>{ControlInterface::Position};
       });
     },
     Result::ErrorSizeMismatch, {"per_axis_control_interface has 1 entries, expected 3"}},
    {"NoAxes", [] { return calc(Input<Dynamic>(0)); }, Result::ErrorSizeMismatch, {"current_position"}},
    // ---- magnitudes ----
    {"ValueAtMaxMagnitudeIsAccepted", [] {
       return with([](Input<3>& in) {
         in.current_position[0] = tolerance::kMaxMagnitude;
         in.target_position[0] = tolerance::kMaxMagnitude - 1;
       });
     },
     Result::Finished, {}},
    {"ValueBeyondMaxMagnitude", [] { return with([](Input<3>& in) { in.target_position[1] = kJustAbove1e12; }); },
     Result::ErrorOutOfRange, {"target_position[1]", "exceeds the supported magnitude 1000000000000"}},
    {"LimitBeyondMaxMagnitude", [] { return with([](Input<3>& in) { in.max_jerk[0] = 1e13; }); },
     Result::ErrorOutOfRange, {"max_jerk[0] = 10000000000000"}},
    {"LimitBelowSmallestSupported", [] { return with([](Input<3>& in) { in.max_jerk[1] = 1e-323; }); },
     Result::ErrorOutOfRange, {"max_jerk[1]", "below the smallest supported limit 9.9999999999999998e-13"}},
    {"BrakeBeyondMaxMagnitude", [] {
       // a0 = 1.9e6 against a jerk limit of 0.63: the brake alone would travel 3e23.
       return with([](Input<3>& in) {
         in.current_acceleration[2] = 1856206.829323021;
         in.max_velocity[2] = 2.0697006226862764;
         in.min_velocity = Vector<3>(-1, -1, -0.018740688171416407);
         in.max_acceleration[2] = 493871.6528617533;
         in.min_acceleration = Vector<3>(-1, -1, -10.91657791101219);
         in.max_jerk[2] = 0.63175592659062185;
         in.target_position[2] = -5.8930002759646264e-05;
       });
     },
     Result::ErrorOutOfRange, {"current_acceleration[2]", "braking into them travels beyond"}},
    // ---- durations ----
    {"MinimumDurationOver1e4sIsAccepted", [] { return with([](Input<3>& in) { in.minimum_duration = 2e4; }); },
     Result::Finished, {}},
    {"MinimumDurationBeyondMaxDuration", [] {
       return with([](Input<3>& in) { in.minimum_duration = std::nextafter(tolerance::kMaxDuration, kInf); });
     },
     Result::ErrorInvalidDuration, {"minimum_duration = 1000000.0000000001", "not a valid duration"}},
    {"NegativeMinimumDuration", [] { return with([](Input<3>& in) { in.minimum_duration = -1; }); },
     Result::ErrorInvalidDuration, {"minimum_duration = -1"}},
    {"NaNMinimumDuration", [] { return with([](Input<3>& in) { in.minimum_duration = kNaN; }); },
     Result::ErrorInvalidDuration, {"minimum_duration"}},
    {"FixedDurationOver1e4sIsAccepted", [] { return step2_at(2e4); }, Result::Finished, {}},
    {"FixedDurationBeyondMaxDuration", [] { return step2_at(1.5e6); }, Result::ErrorInvalidDuration, {}},
    {"NegativeFixedDuration", [] { return step2_at(-1); }, Result::ErrorInvalidDuration, {}},
    {"CommonDurationBeyondMaxDuration", [] {
       // Axis 1 alone lasts 2e6 s (v_max = 1e-3); axis 0 would have to be stretched to it.
       Input<2> in;
       in.target_position << 1, 2000;
       in.max_velocity << 1, 1e-3;
       in.max_acceleration << 1, 1;
       in.max_jerk << 1, 1;
       return calc(in);
     },
     Result::ErrorNoCommonDuration, {"duration[0]", "longest supported duration 1000000"}},
    {"DurationShorterThanOptimum", [] { return step2_at(1.0); }, Result::ErrorDurationInfeasible, {}},
    // ---- control period ----
    {"ZeroControlPeriodDiscreteDuration", [] {
       return with([](Input<3>& in) {
         in.duration_discretization = DurationDiscretization::Discrete;
         in.control_period = 0;
       });
     },
     Result::ErrorInvalidControlPeriod, {"control_period = 0", "finite positive period"}},
    {"SubNanosecondControlPeriodDiscreteDuration", [] {
       return with([](Input<3>& in) {
         in.duration_discretization = DurationDiscretization::Discrete;
         in.control_period = 1e-300;
       });
     },
     Result::ErrorInvalidControlPeriod, {"control_period = ", "1e-9 s to 1e6 s"}},
    {"NaNControlPeriodDiscreteDuration", [] {
       return with([](Input<3>& in) {
         in.duration_discretization = DurationDiscretization::Discrete;
         in.control_period = kNaN;
       });
     },
     Result::ErrorInvalidControlPeriod, {"control_period"}},
    {"ZeroControlPeriodOnline", [] {
       OnlineGenerator<3> gen(0.0);
       Output<3> out;
       out.new_position.setConstant(7.0);
       Outcome o;
       o.code = gen.update(three_axes(), out);
       EXPECT_EQ(out.new_position[0], 7.0) << "output touched";
       EXPECT_FALSE(out.new_calculation);
       return o;
     },
     Result::ErrorInvalidControlPeriod, {}},
    // ---- enumerations ----
    {"InvalidSynchronization", [] {
       return with([](Input<3>& in) { in.synchronization = static_cast<Synchronization>(7); });
     },
     Result::ErrorInvalidOption, {"synchronization has an invalid value"}},
    {"InvalidControlInterface", [] {
       return with([](Input<3>& in) { in.control_interface = static_cast<ControlInterface>(-1); });
     },
     Result::ErrorInvalidOption, {"control_interface"}},
    {"InvalidDurationDiscretization", [] {
       return with([](Input<3>& in) { in.duration_discretization = static_cast<DurationDiscretization>(5); });
     },
     Result::ErrorInvalidOption, {"duration_discretization"}},
    {"InvalidPerAxisControlInterface", [] {
       return with([](Input<3>& in) {
         in.per_axis_control_interface = AxisArray<ControlInterface, 3>{
             ControlInterface::Position, static_cast<ControlInterface>(9), ControlInterface::Position};
       });
     },
     Result::ErrorInvalidOption, {"per_axis_control_interface[1]"}},
    // ---- paths ----
    {"PathWithOnePoint", [] { return path_with([](PathInput<Dynamic>& in) { in.positions.resize(1); }); },
     Result::ErrorInvalidWaypoint, {"intermediate_positions"}},
    {"EmptyViaPoint", [] {
       return path_with([](PathInput<Dynamic>& in) { in.positions[1].resize(0); });
     },
     Result::ErrorSizeMismatch, {"intermediate_positions has 0 entries, expected 2"}},
    {"NaNViaPoint", [] { return path_with([](PathInput<Dynamic>& in) { in.positions[1][1] = kNaN; }); },
     Result::ErrorNotFinite, {"intermediate_positions[1] of via point 1 is not finite"}},
    {"DuplicateViaPointIsMerged", [] {
       // P1 twice, and a stop asked at the second copy: the stop applies to P1.
       PathInput<Dynamic> in = two_segment_path();
       in.positions.insert(in.positions.begin() + 2, in.positions[1]);
       in.stop_at = {2};
       PathTrajectory<Dynamic> out;
       Validation d;
       Outcome o;
       o.code = plan_path(in, out, &d);
       EXPECT_EQ(out.transitions().size(), 1u);
       if (!out.transitions().empty()) {
         EXPECT_TRUE(out.transitions()[0].stopped) << "the stop was dropped";
       }
       return o;
     },
     Result::Finished, {}},
    {"StopAtAnEndPoint", [] { return path_with([](PathInput<Dynamic>& in) { in.stop_at = {0}; }); },
     Result::ErrorInvalidWaypoint, {"intermediate_positions", "via point 0"}},
    {"NegativeCornerTolerance", [] { return path_with([](PathInput<Dynamic>& in) { in.corner_tolerance = -1; }); },
     Result::ErrorPathTolerance, {"corner_tolerance"}},
    {"NaNCornerTolerance", [] { return path_with([](PathInput<Dynamic>& in) { in.corner_tolerance = kNaN; }); },
     Result::ErrorPathTolerance, {"corner_tolerance"}},
    {"SegmentLimitsCount", [] {
       return path_with([](PathInput<Dynamic>& in) { in.segment_limits.resize(3); });
     },
     Result::ErrorSizeMismatch, {"has 3 entries, expected 2"}},
    {"PathMovesForwardOnlyAxisBackwards", [] {
       return path_with([](PathInput<Dynamic>& in) {
         in.min_velocity = Vector<Dynamic>::Constant(2, -1.0);
         (*in.min_velocity)[1] = 0;  // axis 1 forward-only
         in.positions[2][1] = -1;    // P1 -> P2 goes back on axis 1
       });
     },
     Result::ErrorPositionUnreachable, {"intermediate_positions[1]", "point 2", "min_velocity = 0"}},
    // ---- solver-level ----
    {"ForwardOnlyAxisBehindTarget", [] {
       return with([](Input<3>& in) { in.min_velocity = Vector<3>(-1, 0, -1); });  // axis 1 must go to -1
     },
     Result::ErrorPositionUnreachable, {"target_position[1] = -1", "may not move backwards"}},
    {"ForwardOnlyAxisCannotWait", [] {
       // Moving on at v = 1 to a target 0.1 ahead: a forward-only axis cannot last 10 s.
       Input<1> in;
       in.current_velocity << 1;
       in.target_position << 0.1;
       in.target_velocity << 1;
       in.max_velocity << 1;
       in.min_velocity = Vector<1>(0.0);
       in.max_acceleration << 1;
       in.max_jerk << 1;
       in.synchronization = Synchronization::None;
       in.minimum_duration = 10;
       return calc(in);
     },
     Result::ErrorDurationInfeasible, {"minimum_duration[0] = 10"}},
    {"ForwardOnlyAxesWithoutCommonDuration", [] {
       Input<2> in;
       in.current_velocity << 1, 1;
       in.target_position << 0.1, 5;
       in.target_velocity << 1, 1;
       in.max_velocity << 1, 1;
       in.min_velocity = Vector<2>(0.0, 0.0);
       in.max_acceleration << 1, 1;
       in.max_jerk << 1, 1;
       return calc(in);
     },
     Result::ErrorNoCommonDuration, {"forward-only"}},
};

class ErrorTableTest : public ::testing::TestWithParam<Row> {};

TEST_P(ErrorTableTest, GivesItsCodeAndNamesTheFieldAndAxis) {
  const Row& row = GetParam();
  const Outcome o = row.run();
  EXPECT_EQ(std::string(to_string(o.code)), std::string(to_string(row.code))) << o.message;
  for (const std::string& m : row.mentions) {
    EXPECT_TRUE(o.has_report) << "no report to mention " << m;
    EXPECT_NE(o.message.find(m), std::string::npos) << "message \"" << o.message << "\" lacks \"" << m << "\"";
  }
  if (o.has_report && o.code != Result::Finished) {
    EXPECT_FALSE(o.message.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(Rows, ErrorTableTest, ::testing::ValuesIn(kRows),
                         [](const ::testing::TestParamInfo<Row>& row) { return std::string(row.param.name); });

}  // namespace
}  // namespace softmotion
