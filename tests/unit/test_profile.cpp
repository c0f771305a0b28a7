// softmotion — profile/profile.hpp: the value type of one axis's motion.
#include <gtest/gtest.h>

#include <cmath>

#include "softmotion/profile/profile.hpp"

namespace softmotion {
namespace {

// +1 jerk for 1 s, -1 for 2 s, +1 for 1 s from rest at p = 2: the acceleration
// goes 0 -> 1 -> -1 -> 0, the velocity 0 -> 0.5 -> 0.5 -> 0 (peak 1 at t = 2), and
// the position covers 1/6 + 5/3 + 1/6 = 2 (hand-integrated).
Profile three_phase() {
  Profile p(State{2.0, 0.0, 0.0});
  EXPECT_TRUE(p.append(1.0, 1.0));
  EXPECT_TRUE(p.append(2.0, -1.0));
  EXPECT_TRUE(p.append(1.0, 1.0));
  return p;
}

TEST(ProfileTest, AtTimeMatchesIntegrateAtSegmentBoundaries) {
  const Profile p = three_phase();
  ASSERT_EQ(p.phase_count(), 3);
  EXPECT_DOUBLE_EQ(p.duration(), 4.0);
  for (int i = 0; i <= p.phase_count(); ++i) {
    const Sample s = p.at_time(p.phase_start_time(i));
    const State& ref = p.phase_start_state(i);
    EXPECT_DOUBLE_EQ(s.position, ref.position) << i;
    EXPECT_DOUBLE_EQ(s.velocity, ref.velocity) << i;
    EXPECT_DOUBLE_EQ(s.acceleration, ref.acceleration) << i;
  }
  // Hand values: after 1 s a = 1, v = 0.5, p = 2 + 1/6.
  EXPECT_DOUBLE_EQ(p.phase_start_state(1).acceleration, 1.0);
  EXPECT_DOUBLE_EQ(p.phase_start_state(1).velocity, 0.5);
  EXPECT_DOUBLE_EQ(p.phase_start_state(1).position, 2.0 + 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(p.phase_start_state(2).velocity, 0.5);
  EXPECT_NEAR(p.phase_start_state(2).position, 2.0 + 1.0 / 6.0 + 5.0 / 3.0, 1e-14);
  EXPECT_DOUBLE_EQ(p.at_time(2.0).velocity, 1.0);
  EXPECT_NEAR(p.end_state().acceleration, 0.0, 1e-15);
  EXPECT_NEAR(p.end_state().velocity, 0.0, 1e-15);
  EXPECT_NEAR(p.end_state().position, 4.0, 1e-14);
}

TEST(ProfileTest, JerkOfTheCurrentPhaseIsReported) {
  const Profile p = three_phase();
  EXPECT_EQ(p.at_time(0.5).jerk, 1.0);
  EXPECT_EQ(p.at_time(1.5).jerk, -1.0);
  EXPECT_EQ(p.at_time(3.5).jerk, 1.0);
  EXPECT_EQ(p.at_time(0.0).jerk, 1.0);
}

TEST(ProfileTest, OutsideTheDurationStartHoldsAndEndContinuesAtConstantAcceleration) {
  Profile p(State{0, 1, 0});
  p.append(1.0, 2.0);  // ends with a = 2, v = 2, p = 1 + 1/3
  const Sample before = p.at_time(-3.0);
  EXPECT_EQ(before.position, 0.0);
  EXPECT_EQ(before.velocity, 1.0);
  const Sample after = p.at_time(2.0);  // 1 s of constant acceleration 2 after the end
  EXPECT_DOUBLE_EQ(after.acceleration, 2.0);
  EXPECT_DOUBLE_EQ(after.velocity, 4.0);
  EXPECT_DOUBLE_EQ(after.position, 1.0 + 1.0 / 3.0 + 2.0 + 1.0);
  EXPECT_EQ(after.jerk, 0.0);
}

TEST(ProfileTest, ZeroAndNegativeDurationsAreNotStored) {
  Profile p;
  EXPECT_TRUE(p.append(0.0, 5.0));
  EXPECT_TRUE(p.append(-1.0, 5.0));
  EXPECT_EQ(p.phase_count(), 0);
  EXPECT_EQ(p.duration(), 0.0);
}

TEST(ProfileTest, AppendFailsWhenFullWithoutChangingTheProfile) {
  Profile p;
  for (int i = 0; i < Profile::kMaxPhases; ++i) ASSERT_TRUE(p.append(0.1, i % 2 ? 1.0 : -1.0));
  const double d = p.duration();
  EXPECT_FALSE(p.append(0.1, 1.0));
  EXPECT_EQ(p.phase_count(), Profile::kMaxPhases);
  EXPECT_EQ(p.duration(), d);
}

TEST(ProfileTest, AppendingManyPhasesAtOnceEqualsAppendingThemOneByOne) {
  const double durations[6] = {0.25, 0.0, 1.5, -1.0, 0.125, 2.0};
  const double jerks[6] = {3.0, 9.0, -2.0, 9.0, 0.0, 1.0};
  const State start{0.5, -1.0, 0.75};
  Profile one(start), many(start);
  for (int i = 0; i < 6; ++i) ASSERT_TRUE(one.append(durations[i], jerks[i]));
  ASSERT_TRUE(many.append(durations, jerks, 6));
  ASSERT_EQ(many.phase_count(), 4);
  ASSERT_EQ(many.phase_count(), one.phase_count());
  for (int k = 0; k <= one.phase_count(); ++k) {
    EXPECT_EQ(many.phase_start_time(k), one.phase_start_time(k));
    EXPECT_EQ(many.phase_start_state(k).position, one.phase_start_state(k).position);
    EXPECT_EQ(many.phase_start_state(k).velocity, one.phase_start_state(k).velocity);
    EXPECT_EQ(many.phase_start_state(k).acceleration, one.phase_start_state(k).acceleration);
  }
  for (int k = 0; k < one.phase_count(); ++k) {
    EXPECT_EQ(many.phase(k).duration, one.phase(k).duration);
    EXPECT_EQ(many.phase(k).jerk, one.phase(k).jerk);
  }
}

TEST(ProfileTest, AppendingManyPhasesStopsWhenFull) {
  double durations[Profile::kMaxPhases + 3], jerks[Profile::kMaxPhases + 3];
  for (int i = 0; i < Profile::kMaxPhases + 3; ++i) {
    durations[i] = 0.1;
    jerks[i] = i % 2 ? 1.0 : -1.0;
  }
  Profile p;
  EXPECT_FALSE(p.append(durations, jerks, Profile::kMaxPhases + 3));
  EXPECT_EQ(p.phase_count(), Profile::kMaxPhases);
  // Zero-duration phases beyond a full profile are dropped, as one by one.
  const double zero[2] = {0.0, -1.0};
  EXPECT_TRUE(p.append(zero, jerks, 2));
}

TEST(ProfileTest, BrakePhaseCountIsBoundedByThePhases) {
  Profile p = three_phase();
  p.set_brake_phase_count(1);
  EXPECT_EQ(p.brake_phase_count(), 1);
  EXPECT_DOUBLE_EQ(p.brake_duration(), 1.0);
  p.set_brake_phase_count(10);
  EXPECT_EQ(p.brake_phase_count(), 3);
}

TEST(ProfileTest, PositionExtremaIncludeInteriorVelocityZeros) {
  // Start moving backwards at v = -1 and accelerate forward: the position dips
  // to its minimum where v crosses zero, inside the first phase.
  Profile p(State{0, -1, 0});
  p.append(2.0, 1.0);  // v(t) = -1 + t²/2 = 0 at t = sqrt(2)
  const PositionExtrema e = p.position_extrema();
  const double tz = std::sqrt(2.0);
  EXPECT_NEAR(e.min_time, tz, 1e-12);
  EXPECT_NEAR(e.min_position, -tz + tz * tz * tz / 6, 1e-12);
  EXPECT_DOUBLE_EQ(e.max_position, 0.0);  // the start: the end is at -2 + 8/6 < 0
  EXPECT_EQ(e.max_time, 0.0);
}

TEST(ProfileTest, FirstTimeAtPosition) {
  const Profile p = three_phase();  // monotone from 2 to 4
  const auto t = p.first_time_at_position(3.0);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(p.at_time(*t).position, 3.0, 1e-12);
  EXPECT_GT(*t, 1.0);
  EXPECT_LT(*t, 3.0);
  EXPECT_EQ(p.first_time_at_position(2.0).value_or(-1), 0.0);
  EXPECT_NEAR(p.first_time_at_position(4.0).value_or(-1), 4.0, 1e-6);
  EXPECT_FALSE(p.first_time_at_position(4.5).has_value());
  EXPECT_FALSE(p.first_time_at_position(1.0).has_value());
}

}  // namespace
}  // namespace softmotion
