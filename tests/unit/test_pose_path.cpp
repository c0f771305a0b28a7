// softmotion — pose/pose_path.hpp: paths through via poses on the path layer, with
// the orientation as a rotation vector relative to the first pose.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "softmotion/softmotion.hpp"
#include "support/pose_checks.hpp"

namespace softmotion::testing {
namespace {

Eigen::Quaterniond axis_angle(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

PoseSampleMaxima sample(const PosePathTrajectory& t, int samples = 4000) {
  PoseSampleMaxima m;
  for (int k = 0; k <= samples; ++k) m.add(t.at_time(t.duration() * k / samples));
  return m;
}

PosePathInput paper_path() {
  // The paper's three-point path (§IV-C), with the tool turning on the way.
  PosePathInput in;
  in.limits = PoseLimits::paper();
  const Eigen::Quaterniond q0 = axis_angle(0.4, Eigen::Vector3d(1, 0, 0));
  in.poses.push_back(Pose{Eigen::Vector3d(0.4, 0, 0.3), q0});
  in.poses.push_back(Pose{Eigen::Vector3d(0.55, 0.15, 0.3), q0 * axis_angle(0.5, Eigen::Vector3d(0, 0, 1))});
  in.poses.push_back(Pose{Eigen::Vector3d(0.7, 0.3, 0.45), q0 * axis_angle(0.9, Eigen::Vector3d(0, 1, 1))});
  return in;
}

TEST(PosePathTest, ThroughViaPosesWithinTheLimits) {
  const PosePathInput in = paper_path();
  PosePathTrajectory t;
  ASSERT_EQ(plan_pose_path(in, t), Result::Finished);
  EXPECT_TRUE(PoseNear(t.at_time(0).pose, in.poses.front(), 1e-15, 1e-15));
  EXPECT_TRUE(PoseNear(t.at_time(t.duration()).pose, in.poses.back(), 1e-8, 1e-8));
  const PoseState end = t.at_time(t.duration());
  EXPECT_LT(end.twist.linear.norm() + end.twist.angular.norm(), 1e-9);
  const PoseSampleMaxima m = sample(t);
  EXPECT_TRUE(WithinLimits(m, in.limits));
  EXPECT_TRUE(WithinBounds(m, t.angular_bounds()));
  EXPECT_LT(m.norm_error, 1e-15);
  ASSERT_EQ(t.coordinates().transitions().size(), 1u);
  EXPECT_FALSE(t.coordinates().transitions()[0].stopped);  // the corner is cut
  // Stopping at the via pose passes through it exactly, and takes longer.
  PosePathInput stop = in;
  stop.stop_at = {1};
  PosePathTrajectory s;
  ASSERT_EQ(plan_pose_path(stop, s), Result::Finished);
  EXPECT_GT(s.duration(), t.duration());
  const double at = s.coordinates().transitions()[0].start_time;
  EXPECT_TRUE(PoseNear(s.at_time(at).pose, in.poses[1], 1e-8, 1e-8));
  EXPECT_TRUE(WithinLimits(sample(s), in.limits));
}

TEST(PosePathTest, ViaOrientationsAreUnwrappedAlongThePath) {
  // Four quarter turns about z: the rotation vector grows to 2π instead of jumping back.
  PosePathInput in;
  in.limits = PoseLimits::paper();
  for (int k = 0; k <= 4; ++k) {
    in.poses.push_back(Pose{Eigen::Vector3d(0.1 * k, 0, 0), axis_angle(k * 3.14159265358979323846 / 2, Eigen::Vector3d::UnitZ())});
  }
  in.stop_at = {1, 2, 3};
  PosePathTrajectory t;
  ASSERT_EQ(plan_pose_path(in, t), Result::Finished);
  ASSERT_EQ(t.waypoints().size(), 5u);
  for (int k = 0; k <= 4; ++k) EXPECT_NEAR(t.waypoints()[static_cast<std::size_t>(k)][5], k * 3.14159265358979323846 / 2, 1e-12);
  for (int k = 1; k < 4; ++k) {
    const double at = t.coordinates().transitions()[static_cast<std::size_t>(k - 1)].start_time;
    EXPECT_TRUE(PoseNear(t.at_time(at).pose, in.poses[static_cast<std::size_t>(k)], 1e-8, 1e-8)) << k;
  }
  EXPECT_TRUE(PoseNear(t.at_time(t.duration()).pose, in.poses.back(), 1e-8, 1e-8));
  EXPECT_TRUE(WithinLimits(sample(t), in.limits));
  // The whole turn at 0.1 rad/s at most (per-coordinate budget / sqrt(3)): at least 2π/0.1 s.
  EXPECT_GT(t.duration(), 2 * 3.14159265358979323846 / 0.1);
}

// Slow limits and poses 1e11 away make a path of 2e14 s, where the double
// t - start of the last section is off by up to 0.03 s: at_time(duration()) gave
// the state that long before the end, moving at 1.2e-7 m/s (fuzz_pose). It must
// be the last pose at rest.
TEST(PosePathTest, TheEndOfAVeryLongPathIsAtRest) {
  PosePathInput in;
  in.limits.max_linear_velocity << 0.00026755015279206668, 0.0010000000000000007, 0.0010000000000000007;
  in.limits.max_linear_acceleration << 0.005523496511779513, 0.0010000000000000007, 0.0010000000000000007;
  in.limits.max_linear_jerk.setConstant(0.0010000000000000007);
  in.limits.max_angular_velocity = 0.10000000000000005;
  in.limits.max_angular_acceleration = 0.20000000000000009;
  in.limits.max_angular_jerk = 0.60000000000000042;
  auto pose = [](double x, double y, double z, double w, double a, double b, double c) {
    Pose p;
    p.position << x, y, z;
    p.orientation = Eigen::Quaterniond(w, a, b, c);
    return p;
  };
  in.poses = {pose(99101090025.666931, 99101090025.666931, 99101090025.666931, 0, 0.51441560974561762,
                   0.51441560974561762, 0.68611453919887821),
              pose(99101090025.667618, 4.9406564584124654e-324, 99101090025.66745, -2.5720780487280884e-16,
                   0.51441560974561729, 0.51441560974561762, 0.68611453919887844),
              pose(99101090025.668274, 99101090025.667816, 99101090025.668106, -0.34047585865469376,
                   0.19072520569255513, -0.30867091903143806, 0.86742282038874741)};
  PosePathTrajectory t;
  ASSERT_EQ(plan_pose_path(in, t), Result::Finished);
  ASSERT_GT(t.duration(), 1e14);
  const PoseState e = t.at_time(t.duration());
  EXPECT_LE(e.twist.linear.norm(), 1e-11) << e.twist.linear.transpose();
  EXPECT_LE(e.twist.angular.norm(), 1e-11) << e.twist.angular.transpose();
  EXPECT_TRUE(PoseNear(e.pose, in.poses.back(), 1e-8 * 2e11, 1e-8));
}

TEST(PosePathTest, BadPathsAreReported) {
  PosePathInput in = paper_path();
  PosePathTrajectory t;
  Validation v;
  PosePathInput one = in;
  one.poses.resize(1);
  EXPECT_EQ(plan_pose_path(one, t, &v), Result::ErrorInvalidWaypoint);
  EXPECT_EQ(v.field, Field::IntermediatePoses);
  PosePathInput bad = in;
  bad.poses[1].orientation.coeffs() *= 2;
  EXPECT_EQ(plan_pose_path(bad, t, &v), Result::ErrorNonUnitQuaternion);
  EXPECT_NE(describe(v).find("intermediate_poses"), std::string::npos) << describe(v);
  PosePathInput stop = in;
  stop.stop_at = {2};
  EXPECT_EQ(plan_pose_path(stop, t, &v), Result::ErrorInvalidWaypoint);
  PosePathInput limits = in;
  limits.limits.max_angular_velocity = -1;
  EXPECT_EQ(plan_pose_path(limits, t, &v), Result::ErrorInvalidLimit);
  EXPECT_EQ(v.field, Field::AngularMaxVelocity);
}


// fuzz_pose 4310db07…: after a stop the next body started at the stopped point but with
// the rounding velocity the body before it ended with (-4.3e-19 rad/s on a rotation
// coordinate), carried over the 1.5e12-s rest of the path: 3.3e-7 rad off at the end.
TEST(PosePathTest, AStopLeavesNoRoundingVelocityToTheNextBody) {
  const double inf = std::numeric_limits<double>::infinity();
  PosePathInput in;
  in.limits.max_linear_velocity << inf, 6.3226666090359975, 0.48241529947824591;
  in.limits.max_linear_acceleration << inf, 0.56512914747072585, 8.6007989545795542;
  in.limits.max_linear_jerk << inf, 2.6901119377174196, 28.565907143603251;
  in.limits.linear_norm_limits = NormLimits{2.2573417520406456, 0.002415553766353933, 252649090.17008877};
  in.limits.max_angular_velocity = 0.0074059562104770646;
  in.limits.max_angular_acceleration = 0.10944613739794096;
  in.limits.max_angular_jerk = 1.6741369616630291;
  in.corner_tolerance = 0;
  const Eigen::Quaterniond qa(-0.087302006862683482, 0.92169593500290325, 0.28473849884682489, -0.24855371707405347);
  const Eigen::Quaterniond qb(-0.81273383756988482, 0.44340584826099899, -0.046662820994141707, -0.3750700523018875);
  in.poses = {Pose{Eigen::Vector3d(1e-15, 1e12, 6193.6011760384272), qa},
              Pose{Eigen::Vector3d(1e-15, 1e12, 6193.6011760384272), qb},
              Pose{Eigen::Vector3d(0.0011295833647249861, 0, 6193.6011760384272), qb},
              Pose{Eigen::Vector3d(0.0011295833647249861, 1e12, 6193.6011760384272), qb}};
  in.stop_at = {1};
  PosePathTrajectory t;
  ASSERT_EQ(plan_pose_path(in, t), Result::Finished);
  const PoseState e = t.at_time(t.duration());
  EXPECT_LT(so3::angle_between(e.pose.orientation, qb), 3e-8);
  for (int k = 1; k < t.coordinates().section_count(); ++k) {
    for (int i = 3; i < 6; ++i) EXPECT_EQ(t.coordinates().section(k).profile(i).start_state().velocity, 0.0) << k << " " << i;
  }
}

}  // namespace
}  // namespace softmotion::testing
