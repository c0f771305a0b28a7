// softmotion — input validation: every field, a result code and the axis (STYLE.md §3.4).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "softmotion/solver/solver.hpp"

namespace softmotion {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

AxisProblem ok_problem() { return AxisProblem{{0, 0, 0}, {1, 0, 0}, AxisLimits::symmetric(1, 1, 1)}; }

struct Row {
  const char* name;
  void (*mutate)(AxisProblem&);
  Result code;
  Field field;
};

const Row kRows[] = {
    {"nan current position", [](AxisProblem& p) { p.current.position = kNaN; }, Result::ErrorNotFinite, Field::CurrentPosition},
    {"inf current velocity", [](AxisProblem& p) { p.current.velocity = kInf; }, Result::ErrorNotFinite, Field::CurrentVelocity},
    {"-inf current acceleration", [](AxisProblem& p) { p.current.acceleration = -kInf; }, Result::ErrorNotFinite, Field::CurrentAcceleration},
    {"nan target position", [](AxisProblem& p) { p.target.position = kNaN; }, Result::ErrorNotFinite, Field::TargetPosition},
    {"huge target position", [](AxisProblem& p) { p.target.position = 1e13; }, Result::ErrorOutOfRange, Field::TargetPosition},
    {"nan max jerk", [](AxisProblem& p) { p.limits.max_jerk = kNaN; }, Result::ErrorNotFinite, Field::MaxJerk},
    {"zero max velocity", [](AxisProblem& p) { p.limits.max_velocity = 0; }, Result::ErrorInvalidLimit, Field::MaxVelocity},
    {"negative max acceleration", [](AxisProblem& p) { p.limits.max_acceleration = -1; }, Result::ErrorInvalidLimit, Field::MaxAcceleration},
    {"zero max jerk", [](AxisProblem& p) { p.limits.max_jerk = 0; }, Result::ErrorInvalidLimit, Field::MaxJerk},
    {"positive min velocity", [](AxisProblem& p) { p.limits.min_velocity = 0.5; }, Result::ErrorInvalidLimit, Field::MinVelocity},
    {"zero min acceleration", [](AxisProblem& p) { p.limits.min_acceleration = 0; }, Result::ErrorInvalidLimit, Field::MinAcceleration},
    {"target velocity above", [](AxisProblem& p) { p.target.velocity = 1.5; }, Result::ErrorTargetOutsideLimits, Field::TargetVelocity},
    {"target velocity below", [](AxisProblem& p) { p.target.velocity = -1.5; }, Result::ErrorTargetOutsideLimits, Field::TargetVelocity},
    {"target acceleration above", [](AxisProblem& p) { p.target.acceleration = 2; }, Result::ErrorTargetOutsideLimits, Field::TargetAcceleration},
    {"target acceleration below", [](AxisProblem& p) { p.target.acceleration = -2; }, Result::ErrorTargetOutsideLimits, Field::TargetAcceleration},
    // At v = 0.9 with a = -0.5 the velocity was at least 0.9 + 0.125 > 1 just before.
    {"target unreachable from above", [](AxisProblem& p) { p.target.velocity = 0.9; p.target.acceleration = -0.5; }, Result::ErrorTargetUnreachable, Field::TargetAcceleration},
    {"target unreachable from below", [](AxisProblem& p) { p.target.velocity = -0.9; p.target.acceleration = 0.5; }, Result::ErrorTargetUnreachable, Field::TargetAcceleration},
    // At v = 0.9 with a = +0.5 the velocity still rises to 0.9 + 0.125 > 1 after
    // arriving: refused only when holdable targets are required.
    {"target unholdable above", [](AxisProblem& p) { p.target.velocity = 0.9; p.target.acceleration = 0.5; p.require_holdable_target = true; }, Result::ErrorTargetUnholdable, Field::TargetAcceleration},
    {"target unholdable below", [](AxisProblem& p) { p.target.velocity = -0.9; p.target.acceleration = -0.5; p.require_holdable_target = true; }, Result::ErrorTargetUnholdable, Field::TargetAcceleration},
};

TEST(ValidateTest, EachBadFieldGivesItsCodeFieldAndAxis) {
  for (const Row& row : kRows) {
    AxisProblem p = ok_problem();
    row.mutate(p);
    const Validation v = validate(p, 3);
    EXPECT_EQ(v.code, row.code) << row.name << ": " << describe(v);
    EXPECT_EQ(v.field, row.field) << row.name;
    EXPECT_EQ(v.axis, 3) << row.name;
    EXPECT_NE(describe(v).find(std::string(field_name(row.field)) + "[3]"), std::string::npos) << describe(v);
    // The solver entry points refuse the same input with the same code and leave the output alone.
    Profile prof;
    prof.append(1.0, 0.5);
    EXPECT_EQ(solve_min_time(p, prof), row.code) << row.name;
    EXPECT_EQ(prof.phase_count(), 1) << row.name;
    EXPECT_EQ(solve_for_duration(p, 10.0, prof), row.code) << row.name;
  }
}

TEST(ValidateTest, UnholdableTargetsArePlannedByDefault) {
  // The motion to (0.9, +0.5) keeps |v| <= 1 up to its end; after it the velocity
  // would rise to 1.025. Accepted and solved unless require_holdable_target is set.
  AxisProblem p = ok_problem();
  p.target = State{1, 0.9, 0.5};
  EXPECT_TRUE(validate(p).ok()) << describe(validate(p));
  Profile prof;
  ASSERT_EQ(solve_min_time(p, prof), Result::Finished);
  EXPECT_FALSE(holdable(prof.end_state(), p.limits));
  EXPECT_TRUE(holdable(State{0, 0.5, 0.5}, p.limits));  // 0.5 + 0.125 <= 1
  p.require_holdable_target = true;
  EXPECT_EQ(validate(p).code, Result::ErrorTargetUnholdable);
}

TEST(ValidateTest, ReachabilityOfATargetDependsOnTheStart) {
  // Arriving at v = 0.9 with a = -1 needs v >= 1.4 just before, unless the motion is
  // already decelerating: from (1, -1) the hold of 0.1 s at a = -1 reaches it.
  AxisProblem p{{0, 1, -1}, {0.095, 0.9, -1}, AxisLimits::symmetric(1, 1, 1)};
  EXPECT_TRUE(validate(p).ok()) << describe(validate(p));
  p.current = State{0, 0.5, 0};  // at rest in acceleration: the velocity before would be 1.4 > 1
  const Validation v = validate(p);
  EXPECT_EQ(v.code, Result::ErrorTargetUnreachable);
  EXPECT_EQ(v.field, Field::TargetAcceleration);
  EXPECT_DOUBLE_EQ(v.needed, 1.4);
  EXPECT_DOUBLE_EQ(v.available, 0.5);
  // Decelerating, with the apex level 1 + 0.125 < 1.4: still too slow for it.
  p.current = State{0, 1, -0.5};
  EXPECT_EQ(validate(p).code, Result::ErrorTargetUnreachable);
}

TEST(ValidateTest, StartStateOutsideTheLimitsIsValidInput) {
  AxisProblem p = ok_problem();
  p.current.velocity = 5.0;
  p.current.acceleration = -3.0;
  EXPECT_TRUE(validate(p).ok());
}

TEST(ValidateTest, TargetExactlyOnItsBordersIsValid) {
  AxisProblem p = ok_problem();
  p.target.velocity = 1.0;
  EXPECT_TRUE(validate(p).ok());
  p.target.acceleration = -1.0;
  p.target.velocity = 0.5;  // 0.5 + 1/2 = 1: arrives exactly from the limit
  EXPECT_TRUE(validate(p).ok());
  Profile prof;
  EXPECT_EQ(solve_min_time(p, prof), Result::Finished);
}

}  // namespace
}  // namespace softmotion
