// softmotion — pose/pose_online.hpp: the re-anchored online pose generator with
// changing target poses and a 6-axis joystick twist command (paper §IV-B).
#include <gtest/gtest.h>

#include <cmath>

#include "softmotion/softmotion.hpp"
#include "support/pose_checks.hpp"

namespace softmotion::testing {
namespace {

Eigen::Quaterniond axis_angle(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

/// Per-cycle checks of an online run: continuity (over one period a jerk bounded by
/// J changes the twist rate by at most J dt, the twist by (α + J dt/2) dt), the unit
/// norm, and the limits whenever the plan followed is certified.
struct CycleChecker {
  PoseLimits limits;
  double dt;
  bool first = true;
  PoseState last{};
  long uncertified = 0;

  void check(const PoseOutput& out) {
    const PoseState& s = out.state;
    ASSERT_NEAR(s.pose.orientation.norm(), 1.0, 1e-14);
    if (!first) {
      const double j = limits.max_angular_jerk * (1 + 1e-9);
      const double a = limits.max_angular_acceleration * (1 + 1e-9);
      EXPECT_LE((s.twist_rate.angular - last.twist_rate.angular).norm(), j * dt + 1e-12) << "t " << out.time;
      EXPECT_LE((s.twist.angular - last.twist.angular).norm(), (a + j * dt / 2) * dt + 1e-12) << "t " << out.time;
      const double w = limits.max_angular_velocity * (1 + 1e-9);
      EXPECT_LE(so3::angle_between(s.pose.orientation, last.pose.orientation), w * dt + 1e-12) << "t " << out.time;
      const double lj = limits.max_linear_jerk.maxCoeff() * std::sqrt(3.0) * (1 + 1e-9);
      EXPECT_LE((s.twist_rate.linear - last.twist_rate.linear).norm(), lj * dt + 1e-12) << "t " << out.time;
    }
    if (out.limits_certified) {
      PoseSampleMaxima m;
      m.add(s);
      EXPECT_TRUE(WithinLimits(m, limits)) << "t " << out.time;
    } else {
      ++uncertified;
    }
    PoseSampleMaxima m;
    m.add(s);
    EXPECT_TRUE(WithinBounds(m, out.trajectory.angular_bounds())) << "t " << out.time;
    last = s;
    first = false;
  }
};

TEST(PoseOnlineTest, ReachesAPoseTargetAndStaysThereExactly) {
  PoseInput in;
  in.limits = PoseLimits::paper();
  in.target_pose.position << 0.2, -0.1, 0.05;
  in.target_pose.orientation = axis_angle(2.8, Eigen::Vector3d(1, -1, 2));
  PoseTrajectory offline;
  ASSERT_EQ(plan_pose(in, offline), Result::Finished);
  PoseOnlineGenerator gen(0.01);
  PoseOutput out;
  CycleChecker check{in.limits, 0.01, true, PoseState{}, 0};
  int cycles = 0, plans = 0;
  Result r;
  do {
    r = gen.update(in, out);
    ++cycles;
    plans += out.new_calculation;
    check.check(out);
    out.pass_to_input(in);
  } while (r == Result::Working && cycles < 100000);
  ASSERT_EQ(r, Result::Finished);
  EXPECT_EQ(plans, 1);
  EXPECT_EQ(check.uncertified, 0);
  EXPECT_TRUE(PoseNear(out.state.pose, in.target_pose, 1e-8, 1e-8));
  // The same geodesic as plan_pose's, a little slower (the conservative angular budget).
  EXPECT_GE(out.trajectory.duration(), offline.duration() * (1 - 1e-12));
  EXPECT_LE(out.trajectory.duration(), offline.duration() * 1.1);
  for (int k = 0; k < 200; ++k) {
    out.pass_to_input(in);
    ASSERT_EQ(gen.update(in, out), Result::Finished);
    EXPECT_FALSE(out.new_calculation);
    EXPECT_TRUE(out.state.twist.angular.isZero(0));
    EXPECT_TRUE(PoseNear(out.state.pose, in.target_pose, 1e-8, 1e-8));
  }
}

TEST(PoseOnlineTest, ChangingTargetPosesAreFollowedContinuously) {
  PoseInput in;
  in.limits = PoseLimits::paper();
  PoseOnlineGenerator gen(0.01);
  PoseOutput out;
  CycleChecker check{in.limits, 0.01, true, PoseState{}, 0};
  const Pose targets[] = {
      {Eigen::Vector3d(0.3, 0.1, -0.2), axis_angle(2.5, Eigen::Vector3d(1, 2, 3))},
      {Eigen::Vector3d(-0.1, 0.2, 0.3), axis_angle(-2.0, Eigen::Vector3d(0, 1, 0))},
      {Eigen::Vector3d(0.0, 0.0, 0.1), axis_angle(3.1, Eigen::Vector3d(1, 0, -1))},
      {Eigen::Vector3d(0.05, 0.0, 0.1), Eigen::Quaterniond(0, 0, 0, 1)},  // a half turn about z
  };
  const int change_at[] = {0, 400, 950, 1010};
  Result r = Result::Working;
  int cycle = 0;
  for (int k = 0; k < 4; ++k) {
    in.target_pose = targets[k];
    const int until = k + 1 < 4 ? change_at[k + 1] : 1000000;
    for (; cycle < until; ++cycle) {
      r = gen.update(in, out);
      ASSERT_TRUE(succeeded(r)) << to_string(r);
      check.check(out);
      out.pass_to_input(in);
      if (r == Result::Finished) break;
    }
  }
  ASSERT_EQ(r, Result::Finished);
  EXPECT_TRUE(PoseNear(out.state.pose, targets[3], 1e-8, 1e-8));
  std::printf("changing targets: %d cycles, %ld uncertified\n", cycle, check.uncertified);
  EXPECT_EQ(check.uncertified, 0);
}

TEST(PoseOnlineTest, JoystickTwistCommandsAreReachedAndHeld) {
  PoseInput in;
  in.limits = PoseLimits::paper();
  in.control_interface = ControlInterface::Velocity;
  in.current_pose.orientation = axis_angle(0.3, Eigen::Vector3d(0, 0, 1));
  PoseOnlineGenerator gen(0.01);
  PoseOutput out;
  CycleChecker check{in.limits, 0.01, true, PoseState{}, 0};
  // A scripted 6-axis stick: (vx, vy, vz, wx, wy, wz), changed at these cycles.
  struct Command {
    int at;
    Eigen::Vector3d v, w;
  };
  const Command script[] = {{0, {0.1, 0, 0}, {0, 0.1, 0}},
                            {150, {0, 0.05, -0.05}, {0.06, 0, -0.08}},
                            {190, {0, 0, 0}, {-0.1, 0, 0}},
                            {600, {0, 0, 0}, {0, 0, 0}}};
  int cycle = 0;
  for (int c = 0; c < 4; ++c) {
    in.target_twist.linear = script[c].v;
    in.target_twist.angular = script[c].w;
    const int until = c + 1 < 4 ? script[c + 1].at : 2000;
    bool finished = false;
    for (; cycle < until; ++cycle) {
      const Result r = gen.update(in, out);
      ASSERT_TRUE(succeeded(r)) << to_string(r);
      check.check(out);
      out.pass_to_input(in);
      finished = r == Result::Finished;
      if (finished) {
        EXPECT_LT((out.state.twist.angular - script[c].w).norm(), 1e-8);
        EXPECT_LT((out.state.twist.linear - script[c].v).norm(), 1e-8);
      }
    }
    if (c == 2) {
      EXPECT_TRUE(finished);  // 4 s to reach -0.1 rad/s about x and hold it
    }
  }
  EXPECT_LT(out.state.twist.angular.norm(), 1e-12);
  EXPECT_EQ(check.uncertified, 0);
}

TEST(PoseOnlineTest, AHeldAngularVelocityIsARotationAboutAFixedAxis) {
  // 80 s at 0.1 rad/s turns 8 rad: the chart is re-anchored when |r| passes π, and the
  // orientation stays exp(ω t) Q(t0) without drift.
  PoseInput in;
  in.limits = PoseLimits::paper();
  in.control_interface = ControlInterface::Velocity;
  const Eigen::Vector3d w = Eigen::Vector3d(0.06, -0.08, 0.0);
  in.target_twist.angular = w;
  PoseOnlineGenerator gen(0.01);
  PoseOutput out;
  while (gen.update(in, out) == Result::Working) out.pass_to_input(in);
  const Eigen::Quaterniond q0 = out.state.pose.orientation;
  int plans = 0;
  for (int k = 1; k <= 8000; ++k) {
    out.pass_to_input(in);
    ASSERT_EQ(gen.update(in, out), Result::Finished);
    plans += out.new_calculation;
    EXPECT_LT((out.state.twist.angular - w).norm(), 1e-8);
    const Eigen::Quaterniond expected = so3::exp(w * (0.01 * k)) * q0;
    EXPECT_LT(so3::angle_between(out.state.pose.orientation, expected), 1e-8) << k;
  }
  EXPECT_GE(plans, 2);  // 8 rad = two and a half re-anchorings at π
  EXPECT_LE(plans, 4);
}

TEST(PoseOnlineTest, ATargetTwistIsPassedThroughAndThenHeld) {
  PoseInput in;
  in.limits = PoseLimits::paper();
  in.target_pose.position << 0.2, 0, 0;
  in.target_pose.orientation = axis_angle(1.5, Eigen::Vector3d(0, 1, 0));
  in.target_twist.angular << 0, 0.05, 0.02;
  in.target_twist.linear << 0.05, 0, 0;
  PoseOnlineGenerator gen(0.01);
  PoseOutput out;
  CycleChecker check{in.limits, 0.01, true, PoseState{}, 0};
  Result r;
  int cycles = 0;
  do {
    r = gen.update(in, out);
    check.check(out);
    out.pass_to_input(in);
  } while (r == Result::Working && cycles++ < 100000);
  ASSERT_EQ(r, Result::Finished);
  EXPECT_TRUE(PoseNear(out.state.pose, in.target_pose, 0.02 * 0.06, 0.02 * 0.06));  // at most one period past it
  for (int k = 0; k < 500; ++k) {
    out.pass_to_input(in);
    ASSERT_TRUE(succeeded(gen.update(in, out)));
    check.check(out);
    EXPECT_LT((out.state.twist.angular - in.target_twist.angular).norm(), 1e-6);
    EXPECT_LT((out.state.twist.linear - in.target_twist.linear).norm(), 1e-12);
  }
  EXPECT_EQ(check.uncertified, 0);
}

TEST(PoseOnlineTest, AnInvalidInputLeavesEverythingUnchanged) {
  PoseInput in;
  in.limits = PoseLimits::paper();
  in.target_pose.position << 0.2, 0, 0;
  PoseOnlineGenerator gen(0.01);
  PoseOutput out;
  for (int k = 0; k < 50; ++k) {
    ASSERT_EQ(gen.update(in, out), Result::Working);
    out.pass_to_input(in);
  }
  const PoseOutput before = out;
  PoseInput bad = in;
  bad.target_pose.orientation = Eigen::Quaterniond(2, 0, 0, 0);
  Validation v;
  EXPECT_EQ(gen.update(bad, out, &v), Result::ErrorNonUnitQuaternion);
  EXPECT_EQ(v.field, Field::TargetOrientation);
  EXPECT_EQ(out.state.pose.position, before.state.pose.position);
  EXPECT_EQ(out.time, before.time);
  // The next valid input continues the same trajectory, without a re-plan.
  ASSERT_EQ(gen.update(in, out), Result::Working);
  EXPECT_FALSE(out.new_calculation);
  EXPECT_NEAR(out.time, before.time + 0.01, 1e-12);
  for (const double dt : {0.0, 1e-300, 2e6}) {  // outside [1e-9 s, 1e6 s] (docs/errors.md)
    PoseOnlineGenerator broken(dt);
    EXPECT_EQ(broken.update(in, out), Result::ErrorInvalidControlPeriod) << dt;
  }
}

}  // namespace
}  // namespace softmotion::testing
