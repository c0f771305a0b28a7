// softmotion — pose/pose_planner.hpp, pose_trajectory.hpp, pose_validate.hpp:
// point-to-point geodesic moves (exact limits, time-optimal), the rotation-vector
// formulation from any twist, the double cover, half turns, tiny and zero
// rotations, and input errors naming their field.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "softmotion/softmotion.hpp"
#include "support/pose_checks.hpp"

namespace softmotion::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Quaterniond axis_angle(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

PoseInput paper_move(double angle) {
  PoseInput in;
  in.limits = PoseLimits::paper();
  in.current_pose.position << 0.4, -0.1, 0.3;
  in.current_pose.orientation = axis_angle(0.7, Eigen::Vector3d(0, 1, 1));
  in.target_pose.position = in.current_pose.position + Eigen::Vector3d(0.3, 0.1, -0.2);
  in.target_pose.orientation = in.current_pose.orientation * axis_angle(angle, Eigen::Vector3d(1, 2, 3));
  return in;
}

double one_axis_duration(double distance, const AxisLimits& limits) {
  Profile p;
  EXPECT_EQ(solve_min_time(AxisProblem{{0, 0, 0}, {distance, 0, 0}, limits}, p), Result::Finished);
  return p.duration();
}

TEST(PosePlannerTest, PointToPointIsTheGeodesicUnderExactLimits) {
  const PoseInput in = paper_move(2.5);
  PoseTrajectory t;
  ASSERT_EQ(plan_pose(in, t), Result::Finished);
  EXPECT_EQ(t.method(), PoseMethod::FixedAxis);
  EXPECT_TRUE(t.limits_certified());
  EXPECT_NEAR(t.rotation_angle(), 2.5, 1e-14);
  const Eigen::Vector3d k_body = Eigen::Vector3d(1, 2, 3).normalized();
  EXPECT_LT((t.rotation_axis() - in.current_pose.orientation * k_body).norm(), 1e-14);
  // Time-optimal: the longer of the two 1-D optima (line limits min_i 0.15/|u_i|, ...).
  const Eigen::Vector3d u = (in.target_pose.position - in.current_pose.position).normalized();
  const double s = u.cwiseAbs().maxCoeff();
  const double T_line = one_axis_duration(t.translation_length(), AxisLimits::symmetric(0.15 / s, 0.3 / s, 0.9 / s));
  const double T_rot = one_axis_duration(2.5, AxisLimits::symmetric(0.1, 0.2, 0.6));
  EXPECT_NEAR(t.duration(), std::fmax(T_line, T_rot), 1e-12);
  // Along the way: on the line, about the fixed axis, unit norm, within the limits.
  for (int k = 0; k <= 500; ++k) {
    const PoseState st = t.at_time(t.duration() * k / 500);
    const Eigen::Vector3d d = st.pose.position - in.current_pose.position;
    EXPECT_LT((d - d.dot(u) * u).norm(), 1e-15);
    const Eigen::Vector3d r = so3::log(in.current_pose.orientation.conjugate() * st.pose.orientation);
    EXPECT_LT((r - r.dot(k_body) * k_body).norm(), 1e-14);
    EXPECT_LT(st.twist.angular.cross(t.rotation_axis()).norm(), 1e-15);  // ω along the fixed world axis
  }
  const PoseSampleMaxima m = sample_maxima(t);
  EXPECT_TRUE(WithinLimits(m, in.limits, 1e-12));
  EXPECT_LT(m.norm_error, 1e-15);
  // The rotation is the longer part: it saturates all three angular limits exactly.
  EXPECT_NEAR(m.angular_velocity, 0.1, 1e-12);
  EXPECT_NEAR(m.angular_acceleration, 0.2, 1e-12);
  EXPECT_NEAR(m.angular_jerk, 0.6, 1e-12);
  const PoseState end = t.at_time(t.duration());
  EXPECT_TRUE(PoseNear(end.pose, in.target_pose, 1e-8, 1e-8));
  EXPECT_LT(end.twist.angular.norm() + end.twist.linear.norm(), 1e-12);
  EXPECT_TRUE(PoseNear(t.at_time(t.duration() + 5).pose, in.target_pose, 1e-8, 1e-8));  // at rest afterwards
}

TEST(PosePlannerTest, TwistMatchesFiniteDifferencesOfThePoses) {
  const PoseInput in = paper_move(2.0);
  PoseTrajectory t;
  ASSERT_EQ(plan_pose(in, t), Result::Finished);
  const double h = 1e-5;
  for (int k = 1; k < 100; ++k) {
    const double s = t.duration() * k / 100;
    const PoseState st = t.at_time(s);
    const Pose a = t.pose_at_time(s - h), b = t.pose_at_time(s + h);
    EXPECT_LT((st.twist.linear - (b.position - a.position) / (2 * h)).norm(), 1e-9);
    Eigen::Quaterniond qd;
    qd.coeffs() = (b.orientation.coeffs() - a.orientation.coeffs()) / (2 * h);
    EXPECT_LT((st.twist.angular - so3::angular_velocity_from_derivative(st.pose.orientation, qd)).norm(), 1e-9);
    const PoseState sa = t.at_time(s - h), sb = t.at_time(s + h);
    // α has kinks at phase borders: a difference across one is off by up to |jerk| h/2.
    EXPECT_LT((st.twist_rate.angular - (sb.twist.angular - sa.twist.angular) / (2 * h)).norm(), 0.6 * h);
  }
}

TEST(PosePlannerTest, PhaseSynchronisationMovesBothPartsTogether) {
  PoseInput in = paper_move(1.2);
  in.synchronization = PoseSynchronization::Phase;
  PoseTrajectory phase, time;
  ASSERT_EQ(plan_pose(in, phase), Result::Finished);
  in.synchronization = PoseSynchronization::Time;
  ASSERT_EQ(plan_pose(in, time), Result::Finished);
  EXPECT_EQ(phase.synchronization(), PoseSynchronization::Phase);
  EXPECT_GE(phase.duration(), time.duration() * (1 - 1e-12));
  for (int k = 0; k <= 200; ++k) {
    const PoseState st = phase.at_time(phase.duration() * k / 200);
    const double s = (st.pose.position - in.current_pose.position).norm() / phase.translation_length();
    const double a = so3::angle_between(in.current_pose.orientation, st.pose.orientation) / phase.rotation_angle();
    EXPECT_NEAR(s, a, 1e-12);
  }
  EXPECT_TRUE(WithinLimits(sample_maxima(phase), in.limits, 1e-12));
  EXPECT_TRUE(PoseNear(phase.at_time(phase.duration()).pose, in.target_pose, 1e-8, 1e-8));
}

TEST(PosePlannerTest, NormLimitsBoundTheToolSpeedNotEachAxis) {
  PoseInput in;
  in.limits = PoseLimits::paper();
  in.limits.max_linear_velocity.setConstant(std::numeric_limits<double>::infinity());
  in.limits.max_linear_acceleration.setConstant(std::numeric_limits<double>::infinity());
  in.limits.max_linear_jerk.setConstant(std::numeric_limits<double>::infinity());
  in.limits.linear_norm_limits = NormLimits{0.15, 0.3, 0.9};
  in.target_pose.position = Eigen::Vector3d(1, 1, 1).normalized() * 0.9;  // a diagonal
  in.target_pose.orientation = axis_angle(0.2, Eigen::Vector3d::UnitZ());
  PoseTrajectory t;
  ASSERT_EQ(plan_pose(in, t), Result::Finished);
  const PoseSampleMaxima m = sample_maxima(t);
  EXPECT_TRUE(WithinLimits(m, in.limits, 1e-12));
  EXPECT_NEAR(m.linear_velocity, 0.15, 1e-12);  // the speed itself, not sqrt(3) x 0.15
  EXPECT_NEAR(m.linear_acceleration, 0.3, 1e-12);
  EXPECT_NEAR(t.duration(), one_axis_duration(0.9, AxisLimits::symmetric(0.15, 0.3, 0.9)), 1e-12);
  // Per-axis limits on the same diagonal let the tool go sqrt(3) times faster.
  in.limits = PoseLimits::paper();
  PoseTrajectory per_axis;
  ASSERT_EQ(plan_pose(in, per_axis), Result::Finished);
  EXPECT_NEAR(sample_maxima(per_axis).linear_velocity, 0.15 * std::sqrt(3.0), 1e-12);
}

TEST(PosePlannerTest, QAndMinusQGiveTheSameMotion) {
  PoseInput in = paper_move(2.9);
  PoseTrajectory a, b, c;
  ASSERT_EQ(plan_pose(in, a), Result::Finished);
  in.target_pose.orientation.coeffs() *= -1;
  ASSERT_EQ(plan_pose(in, b), Result::Finished);
  in.current_pose.orientation.coeffs() *= -1;
  ASSERT_EQ(plan_pose(in, c), Result::Finished);
  EXPECT_EQ(a.duration(), b.duration());
  EXPECT_EQ(a.duration(), c.duration());
  for (int k = 0; k <= 100; ++k) {
    const double s = a.duration() * k / 100;
    const PoseState x = a.at_time(s), y = b.at_time(s), z = c.at_time(s);
    EXPECT_EQ(x.pose.orientation.coeffs(), y.pose.orientation.coeffs());
    EXPECT_EQ(x.twist.angular, y.twist.angular);
    // A negated start flips the sign of every sampled quaternion, not the rotation.
    EXPECT_LT(so3::angle_between(x.pose.orientation, z.pose.orientation), 1e-15);
    EXPECT_EQ(x.twist.angular, z.twist.angular);
  }
}

TEST(PosePlannerTest, HalfTurnsAndRotationsNearPi) {
  const Eigen::Vector3d k = Eigen::Vector3d(-1, 2, 0.5).normalized();
  for (const double angle : {kPi, kPi - 1e-12, kPi - 1e-6, kPi + 1e-12, kPi + 1e-6}) {
    PoseInput in = paper_move(0.0);
    in.target_pose.orientation = in.current_pose.orientation * axis_angle(angle, k);
    if (angle == kPi) in.target_pose.orientation = in.current_pose.orientation * Eigen::Quaterniond(0, k.x(), k.y(), k.z());
    PoseTrajectory t;
    ASSERT_EQ(plan_pose(in, t), Result::Finished) << angle;
    EXPECT_NEAR(t.rotation_angle(), angle > kPi ? 2 * kPi - angle : angle, 1e-14) << angle;
    EXPECT_TRUE(PoseNear(t.at_time(t.duration()).pose, in.target_pose, 1e-8, 1e-8)) << angle;
    EXPECT_TRUE(WithinLimits(sample_maxima(t, 400), in.limits, 1e-12)) << angle;
    PoseInput minus = in;
    minus.target_pose.orientation.coeffs() *= -1;
    PoseTrajectory m;
    ASSERT_EQ(plan_pose(minus, m), Result::Finished);
    EXPECT_EQ(m.at_time(0.4 * m.duration()).pose.orientation.coeffs(), t.at_time(0.4 * t.duration()).pose.orientation.coeffs());
  }
}

TEST(PosePlannerTest, TinyAndZeroMotions) {
  for (const double angle : {1e-9, 1e-12, 0.0}) {
    PoseInput in = paper_move(0.0);
    in.target_pose.orientation = in.current_pose.orientation * axis_angle(angle, Eigen::Vector3d(0, 0, 1));
    PoseTrajectory t;
    ASSERT_EQ(plan_pose(in, t), Result::Finished) << angle;
    EXPECT_NEAR(t.rotation_angle(), angle, 1e-15);
    const PoseState end = t.at_time(t.duration());
    EXPECT_TRUE(PoseNear(end.pose, in.target_pose, 1e-8, 1e-8));
    EXPECT_NEAR(so3::angle_between(end.pose.orientation, in.target_pose.orientation), 0.0, 1e-15) << angle;
    EXPECT_TRUE(WithinLimits(sample_maxima(t, 200), in.limits, 1e-12));
  }
  // Rotation only, translation only, nothing.
  PoseInput rot;
  rot.limits = PoseLimits::paper();
  rot.target_pose.orientation = axis_angle(1.0, Eigen::Vector3d::UnitX());
  PoseTrajectory t;
  ASSERT_EQ(plan_pose(rot, t), Result::Finished);
  EXPECT_NEAR(t.duration(), one_axis_duration(1.0, AxisLimits::symmetric(0.1, 0.2, 0.6)), 1e-12);
  EXPECT_EQ(t.at_time(0.5 * t.duration()).pose.position, Eigen::Vector3d::Zero());
  PoseInput lin;
  lin.limits = PoseLimits::paper();
  lin.target_pose.position << 0, 0.2, 0;
  ASSERT_EQ(plan_pose(lin, t), Result::Finished);
  EXPECT_EQ(t.at_time(0.5 * t.duration()).pose.orientation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_EQ(t.rotation_axis(), Eigen::Vector3d::Zero());
  PoseInput none;
  none.limits = PoseLimits::paper();
  ASSERT_EQ(plan_pose(none, t), Result::Finished);
  EXPECT_EQ(t.duration(), 0.0);
}

TEST(PosePlannerTest, AnyStartTwistUsesTheRotationVectorAndKeepsTheLimits) {
  PoseInput in = paper_move(2.5);
  in.current_twist.linear << 0.05, 0, 0.01;
  in.current_twist.angular << 0.03, -0.05, 0.02;
  in.current_twist_rate.angular << 0.05, 0.05, 0;
  in.target_twist.angular << 0.0, 0.02, 0.01;
  PoseTrajectory t;
  ASSERT_EQ(plan_pose(in, t), Result::Finished);
  EXPECT_EQ(t.method(), PoseMethod::RotationVector);
  const PoseState s0 = t.at_time(0);
  EXPECT_TRUE(PoseNear(s0.pose, in.current_pose, 1e-15, 1e-15));
  EXPECT_LT((s0.twist.angular - in.current_twist.angular).norm(), 1e-15);
  EXPECT_LT((s0.twist_rate.angular - in.current_twist_rate.angular).norm(), 1e-15);
  EXPECT_LT((s0.twist.linear - in.current_twist.linear).norm(), 1e-15);
  const PoseState end = t.at_time(t.duration());
  EXPECT_TRUE(PoseNear(end.pose, in.target_pose, 1e-8, 1e-8));
  EXPECT_LT((end.twist.angular - in.target_twist.angular).norm(), 1e-8);
  EXPECT_TRUE(t.limits_certified());
  const PoseSampleMaxima m = sample_maxima(t);
  EXPECT_TRUE(WithinLimits(m, in.limits));
  EXPECT_TRUE(WithinBounds(m, t.angular_bounds()));
}

TEST(PosePlannerTest, VelocityControlReachesTheTwist) {
  PoseInput in;
  in.limits = PoseLimits::paper();
  in.control_interface = ControlInterface::Velocity;
  in.current_pose.orientation = axis_angle(1.0, Eigen::Vector3d(1, 1, 0));
  in.current_twist.angular << 0.06, 0.0, -0.05;
  in.target_twist.angular << 0.0, 0.08, 0.0;
  in.target_twist.linear << 0.1, 0.0, -0.05;
  in.target_pose.position << 1e300, 0, 0;  // ignored under velocity control (not even validated)
  PoseTrajectory t;
  ASSERT_EQ(plan_pose(in, t), Result::Finished);
  const PoseState end = t.at_time(t.duration());
  EXPECT_LT((end.twist.angular - in.target_twist.angular).norm(), 1e-8);
  EXPECT_LT((end.twist.linear - in.target_twist.linear).norm(), 1e-12);
  EXPECT_LT(end.twist_rate.angular.norm(), 1e-9);
  const PoseSampleMaxima m = sample_maxima(t);
  EXPECT_TRUE(WithinBounds(m, t.angular_bounds()));
  if (t.limits_certified()) {
    EXPECT_TRUE(WithinLimits(m, in.limits));
  }
}

TEST(PosePlannerTest, BadInputsNameTheirField) {
  struct Case {
    const char* what;
    std::function<void(PoseInput&)> edit;
    Result code;
    Field field;
    int axis;
    const char* message;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Case cases[] = {
      {"non-unit current", [](PoseInput& p) { p.current_pose.orientation.coeffs() *= 1.1; },
       Result::ErrorNonUnitQuaternion, Field::CurrentOrientation, -1, "current_pose.orientation is not a unit quaternion"},
      {"non-unit target", [](PoseInput& p) { p.target_pose.orientation = Eigen::Quaterniond(1, 0, 0, 3e-3); },
       Result::ErrorNonUnitQuaternion, Field::TargetOrientation, -1, "1e-06"},
      {"zero quaternion", [](PoseInput& p) { p.target_pose.orientation = Eigen::Quaterniond(0, 0, 0, 0); },
       Result::ErrorNonUnitQuaternion, Field::TargetOrientation, -1, "norm 0"},
      {"NaN quaternion", [nan](PoseInput& p) { p.current_pose.orientation.x() = nan; }, Result::ErrorNotFinite,
       Field::CurrentOrientation, 1, "current_pose.orientation[1] is not finite"},
      {"NaN position", [nan](PoseInput& p) { p.target_pose.position.z() = nan; }, Result::ErrorNotFinite,
       Field::TargetPosePosition, 2, "target_pose.position[2]"},
      {"huge twist", [](PoseInput& p) { p.current_twist.linear.y() = 1e13; }, Result::ErrorOutOfRange,
       Field::CurrentTwistLinear, 1, "current_twist.linear[1]"},
      {"zero angular jerk", [](PoseInput& p) { p.limits.max_angular_jerk = 0; }, Result::ErrorInvalidLimit,
       Field::AngularMaxJerk, -1, "angular_limits.max_jerk = 0 must be > 0"},
      {"negative linear limit", [](PoseInput& p) { p.limits.max_linear_acceleration[2] = -1; },
       Result::ErrorInvalidLimit, Field::LinearMaxAcceleration, 2, "linear_limits.max_acceleration[2]"},
      {"infinite per-axis without norm", [inf](PoseInput& p) { p.limits.max_linear_velocity[0] = inf; },
       Result::ErrorInvalidLimit, Field::LinearMaxVelocity, 0, "only when linear_norm_limits"},
      {"NaN norm limit", [nan](PoseInput& p) { p.limits.linear_norm_limits = NormLimits{nan, 1, 1}; },
       Result::ErrorNotFinite, Field::LinearNormMaxVelocity, -1, "linear_norm_limits.max_velocity"},
      {"target omega too fast", [](PoseInput& p) { p.target_twist.angular << 0.08, 0.08, 0; },
       Result::ErrorTargetOutsideLimits, Field::TargetTwistAngular, -1,
       "target_twist.angular has norm 0.11313708498984761, above angular_limits.max_velocity = 0.10000000000000001"},
      {"target linear too fast", [](PoseInput& p) { p.target_twist.linear << 0, 0.2, 0; },
       Result::ErrorTargetOutsideLimits, Field::TargetTwistLinear, 1, "above linear_limits.max_velocity[1]"},
      {"bad interface", [](PoseInput& p) { p.control_interface = static_cast<ControlInterface>(7); },
       Result::ErrorInvalidOption, Field::ControlInterface, -1, "control_interface"},
      {"negative minimum duration", [](PoseInput& p) { p.minimum_duration = -1; }, Result::ErrorInvalidDuration,
       Field::MinimumDuration, -1, "minimum_duration"},
  };
  for (const Case& c : cases) {
    PoseInput in = paper_move(1.0);
    c.edit(in);
    PoseTrajectory t;
    Validation v;
    EXPECT_EQ(plan_pose(in, t, &v), c.code) << c.what;
    EXPECT_EQ(v.field, c.field) << c.what;
    EXPECT_EQ(v.axis, c.axis) << c.what;
    EXPECT_NE(describe(v).find(c.message), std::string::npos) << c.what << ": " << describe(v);
  }
  // Within the tolerance a quaternion is accepted (and normalised: the same rotation).
  PoseInput in = paper_move(1.0);
  in.target_pose.orientation.coeffs() *= 1 + 0.9e-6;
  PoseTrajectory t;
  ASSERT_EQ(plan_pose(in, t), Result::Finished);
  EXPECT_NEAR(t.at_time(t.duration()).pose.orientation.norm(), 1.0, 1e-15);
  EXPECT_TRUE(PoseNear(t.at_time(t.duration()).pose, in.target_pose, 1e-8, 1e-8));
}


// Fuzzing findings (tests/fuzz/fuzz_pose.cpp); inputs as the harness printed them (%.17g).

TEST(PosePlannerRegression, NoMotionUnderPhaseWithAMinimumDurationStaysAtRest) {
  // No line for Phase to follow: six position-controlled axes lasting 1 ms without moving
  // got tiny motions at full jerk, |dα/dt| = 0.6 √3 above the 0.6 limit.
  PoseInput in;
  in.current_pose.orientation = Eigen::Quaterniond(-1.0000001000000001, -0.0, -0.0, -0.0);
  in.target_pose.orientation = in.current_pose.orientation;
  in.limits.max_linear_velocity.setConstant(0.10000000000000001);
  in.limits.max_linear_acceleration.setConstant(0.10000000000000001);
  in.limits.max_linear_jerk.setConstant(0.10000000000000001);
  in.limits.max_angular_velocity = 0.10000000000000001;
  in.limits.max_angular_acceleration = 0.20000000000000001;
  in.limits.max_angular_jerk = 0.60000000000000009;
  in.synchronization = PoseSynchronization::Phase;
  in.minimum_duration = 0.001;
  PoseTrajectory t;
  ASSERT_EQ(plan_pose(in, t), Result::Finished) << describe_pose_input(in);
  EXPECT_GE(t.duration(), 0.001);
  EXPECT_TRUE(WithinLimits(sample_maxima(t, 200), in.limits, 1e-12)) << describe_pose_input(in);
  for (int k = 0; k <= 10; ++k) {
    const PoseState s = t.at_time(t.duration() * k / 10);
    EXPECT_EQ(s.pose.position, Eigen::Vector3d::Zero());
    EXPECT_EQ(s.twist.angular, Eigen::Vector3d::Zero());
    EXPECT_EQ(s.twist_jerk.angular, Eigen::Vector3d::Zero());
  }
}

TEST(PosePlannerRegression, LimitsBelowTheSmallestSupportedAreRejectedWithTheirField) {
  // An angular jerk limit of 4.9e-324 passed validation; its rotation-vector budget is 0
  // and plan_pose_path answered ErrorInvalidLimit for chart axis "max_velocity[3]".
  PoseInput in = paper_move(1.0);
  in.limits.max_angular_jerk = 4.9406564584124654e-324;
  PoseTrajectory t;
  Validation v;
  EXPECT_EQ(plan_pose(in, t, &v), Result::ErrorOutOfRange) << describe_pose_input(in);
  EXPECT_EQ(v.field, Field::AngularMaxJerk);
  EXPECT_NE(describe(v).find("angular_limits.max_jerk"), std::string::npos) << describe(v);
  PosePathInput path;
  path.limits = in.limits;
  path.poses = {in.current_pose, in.target_pose};
  PosePathTrajectory pt;
  EXPECT_EQ(plan_pose_path(path, pt, &v), Result::ErrorOutOfRange);
  EXPECT_EQ(v.field, Field::AngularMaxJerk);
  in = paper_move(1.0);
  in.limits.max_linear_jerk[1] = 1e-300;
  EXPECT_EQ(plan_pose(in, t, &v), Result::ErrorOutOfRange);
  EXPECT_EQ(v.field, Field::LinearMaxJerk);  // not the 1-D solver's max_jerk
  EXPECT_EQ(v.axis, 1);
}

TEST(PosePlannerRegression, NearlyParallelStartAndTargetRatesKeepTheStartTwist) {
  // ω and the target ω 1e-5 rad apart: the chart basis along their bisectors was 1e-11
  // from orthonormal, and the trajectory started at ω off by 1.4e-9 (of 150 rad/s).
  const double inf = std::numeric_limits<double>::infinity();
  PoseInput in;
  in.current_pose.position << 1.0000000000000001e-15, 1.0000000000000001e-15, 1.0000000000000001e-15;
  in.current_pose.orientation =
      Eigen::Quaterniond(-0.37175519938283541, -0.51167713527169112, -0.45529080019364482, -0.62665402594338637);
  in.current_twist.angular << 0, 150.71318589057464, 0;
  in.current_twist_rate.angular << 0, 150.71318589057464, 0;
  in.target_pose.position << 1.0000000000000001e-15, 1584.893192461114, 1.0000000000000001e-15;
  in.target_pose.orientation =
      Eigen::Quaterniond(-0.37174810880979131, -0.51166737593514755, -0.45529658971431425, -0.62666199453496407);
  in.target_twist.angular << 0, 150.71318589057464, 0;
  in.target_twist_rate.angular << 0, 0.58643262992441492, 0;
  in.limits.max_linear_velocity.setConstant(inf);
  in.limits.max_linear_acceleration.setConstant(inf);
  in.limits.max_linear_jerk.setConstant(inf);
  in.limits.linear_norm_limits = NormLimits{251.18864315095772, 251.18864315095772, 15848.931924611108};
  in.limits.max_angular_velocity = 251.18864315095772;
  in.limits.max_angular_acceleration = 251.18864315095772;
  in.limits.max_angular_jerk = 15848.931924611108;
  PoseTrajectory t;
  ASSERT_EQ(plan_pose(in, t), Result::Finished) << describe_pose_input(in);
  const PoseState s0 = t.at_time(0);
  EXPECT_LT((s0.twist.angular - in.current_twist.angular).norm(), 1e-13 * 150) << describe_pose_input(in);
  EXPECT_LT((s0.twist_rate.angular - in.current_twist_rate.angular).norm(), 1e-13 * 150) << describe_pose_input(in);
  const Eigen::Matrix3d B = t.chart().rotation_basis;
  EXPECT_LT((B.transpose() * B - Eigen::Matrix3d::Identity()).norm(), 1e-15);
}

TEST(PosePlannerRegression, TheEndStateIsSampledAtEveryCoordinatesOwnEnd) {
  // One chart profile lasted an ulp longer than the trajectory (30.599445715194904 s
  // against 30.5994457151949): at_time(duration()) fell inside its last jerk phase
  // (1.6e8 rad/s³) and the twist rate ended 3.8e-7 off the target.
  const double inf = std::numeric_limits<double>::infinity();
  PoseInput in;
  in.current_pose.position << 0, -501731.89898527501, 0;
  in.current_pose.orientation =
      Eigen::Quaterniond(-0.59567081211264439, -0.22023522928275049, -0.77243619725869073, -0.0041287462222940816);
  in.current_twist.linear << 0, 57735.026918962569, -57735.026918962583;
  in.current_twist.angular.setConstant(5.7735026918962593e-16);
  in.current_twist_rate.linear << 0, 89353.276380891592, 44676.638190445803;
  in.current_twist_rate.angular.setConstant(5.7735026918962593e-16);
  in.target_pose.position << 0, -501731.89898527501, 0;
  in.target_pose.orientation =
      Eigen::Quaterniond(0.59567021706477008, 0.22023500938517662, 0.77243542553913946, 0.0041287425797113175);
  in.target_twist_rate.angular << 0, 0, 0.70687777621265679;
  in.limits.max_linear_velocity.setConstant(inf);
  in.limits.max_linear_acceleration.setConstant(inf);
  in.limits.max_linear_jerk.setConstant(inf);
  in.limits.linear_norm_limits = NormLimits{100000, 100000, 100000};
  in.limits.max_angular_velocity = 0.10083972373915344;
  in.limits.max_angular_acceleration = 10.466614338928258;
  in.limits.max_angular_jerk = 1000000000;
  PoseTrajectory t;
  ASSERT_EQ(plan_pose(in, t), Result::Finished) << describe_pose_input(in);
  const PoseState e = t.at_time(t.duration());
  EXPECT_LT((e.twist_rate.angular - in.target_twist_rate.angular).norm(), 3e-9) << describe_pose_input(in);
  EXPECT_LT((e.twist.angular - in.target_twist.angular).norm(), 1e-12);
  EXPECT_TRUE(WithinBounds(sample_maxima(t, 400), t.angular_bounds())) << describe_pose_input(in);
}

TEST(PosePlannerRegression, BoundsCoverPiecesShorterThanTheTimeResolution) {
  // Velocity control lasting 3214 s: its last jerk phases, 2.9e-13 .. 1.9e-11 s, left
  // merged pieces of one ulp of t, whose midpoint (where the bound read the jerk)
  // rounded into the next phase; at_time at the piece's start combined other jerks:
  // sampled |dα/dt| 159110 above angular_bounds() 153886.
  const double inf = std::numeric_limits<double>::infinity();
  PoseInput in;
  in.current_pose.position << 205448.57613797454, -415061507.40188044, -44.271000228885327;
  in.current_pose.orientation = Eigen::Quaterniond(-1, -0.0, -0.0, -0.0);
  in.current_twist.linear << 0, 1.0000000000000001e-15, 0;
  in.current_twist.angular.setConstant(1.2006723377993591);
  in.current_twist_rate.linear << 0, -2.8226891884471073, 0;
  in.current_twist_rate.angular << -1.1453628193506935, 0.66312304551414758, -1.4437710802646526;
  in.target_pose.position << 415305.13935850031, -415602061.17108184, -814760.07757050171;
  in.limits.max_linear_velocity << 18.193748165329623, 97050.843278908098, inf;
  in.limits.max_linear_acceleration << 137.64178182969457, 43.758459852886411, inf;
  in.limits.max_linear_jerk << 0.14195901142834799, 667.88910099433542, inf;
  in.limits.linear_norm_limits = NormLimits{100, 37.877208621119465, 54.431596426743447};
  in.limits.max_angular_velocity = 5.8638781790982204;
  in.limits.max_angular_acceleration = 1.9999999999999991;
  in.limits.max_angular_jerk = 466349.34981025459;
  in.control_interface = ControlInterface::Velocity;
  in.minimum_duration = 3213.9716278929718;
  PoseTrajectory t;
  ASSERT_EQ(plan_pose(in, t), Result::Finished) << describe_pose_input(in);
  const PoseSampleMaxima m = sample_maxima(t, 400);
  EXPECT_TRUE(WithinBounds(m, t.angular_bounds())) << describe_pose_input(in);
  EXPECT_GT(m.angular_jerk, 1.5e5);  // the combination is sampled (the bound must cover it)
}

TEST(PosePlannerRegression, AngularTargetsThatCannotBeReachedOrHeldAreRefused) {
  // fuzz_pose: a target twist rate of 20 rad/s² at an angular jerk limit of 0.19 rad/s³
  // was planned (uncertified, 2466 s, chart coordinates travelling 1e7 rad) although
  // arriving at it needs |ω| >= 20²/(2 × 0.19) = 1052 rad/s on the way, against a limit
  // of 0.32; its end twist rate then missed the target by 3.2e-8 of rounding. As for a
  // linear axis (ALGORITHM.md §5), such a target is refused, naming the field.
  PoseInput in;
  in.current_twist.angular << 1e-9, 0, 0;  // not rest to rest: the rotation-vector formulation
  in.target_pose.position << 0, 0, 1;
  in.target_pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()));
  in.target_twist_rate.angular << 20, 0, 0;
  in.limits = PoseLimits::paper();
  in.limits.max_angular_velocity = 0.31765872199586581;
  in.limits.max_angular_acceleration = 20;
  in.limits.max_angular_jerk = 0.18998681567761516;
  PoseTrajectory t;
  Validation d;
  EXPECT_EQ(plan_pose(in, t, &d), Result::ErrorTargetUnreachable);
  EXPECT_EQ(d.field, Field::TargetTwistRateAngular);
  // Arriving along ω_f is possible when ω_f · α̂_f makes up the ramp; holding it is not
  // (after the end ω·α̂_f rises by the same 1052 rad/s).
  in.target_twist.angular << 0.3, 0, 0;
  in.limits.max_angular_jerk = 1000;  // ramp 0.2 rad/s: reachable (0.2 - 0.3 < 0.32), held 0.5 > 0.32
  EXPECT_EQ(plan_pose(in, t, &d), Result::ErrorTargetUnholdable);
  EXPECT_EQ(d.field, Field::TargetTwistRateAngular);
  // Within both: planned, and it ends at the target twist rate.
  in.target_twist.angular << 0.01, 0, 0;
  in.limits.max_angular_jerk = 1e4;  // ramp 0.02 rad/s
  ASSERT_EQ(plan_pose(in, t), Result::Finished) << describe_pose_input(in);
  const PoseState e = t.at_time(t.duration());
  EXPECT_LT((e.twist_rate.angular - in.target_twist_rate.angular).norm(), 1e-8) << describe_pose_input(in);
}


// fuzz_pose b7b332ba…: the first allocation's plan finishes (uncertified); a later one,
// with smaller shares, makes the translation last 14069 s, beyond the supported 1e4 s,
// and the solver refuses to stretch a rotation coordinate to it. That failure used to
// be the answer (ErrorOutOfRange, for an input whose first chart problem lies inside
// the range, with the message "the motion for  = 0").
TEST(PosePlannerTest, ALaterAllocationThatFailsKeepsTheFinishedPlan) {
  PoseInput in;
  in.current_pose.position << -0.001, 0, 0;
  in.current_twist.linear << 1e-15, 0, 0;
  in.current_twist.angular << 0, 641.39878508143886, 0;
  in.current_twist_rate.linear << -1e-15, 0, 0;
  in.current_twist_rate.angular << 0, 196628.64531129634, 0;
  in.target_pose.position << -0.001, 846.7964903453136, 0;
  in.target_pose.orientation = Eigen::Quaterniond(1, 0, -3.6369924366803806e-13, 3.4310765097166963e-13);
  in.limits.max_linear_velocity << 3.3902814382207627, 3.3902814382207627, 0.17205224117581322;
  in.limits.max_linear_acceleration << 6.1305983088230516, 6.1305983088230516, 0.324791373759164;
  in.limits.max_linear_jerk << 1.0000000000000004, 1.0000000000000004, 0.96077119523492915;
  in.limits.linear_norm_limits = NormLimits{25.808615404180713, 25.808615404180713, 762.69858590234355};
  in.limits.max_angular_velocity = 1068.9979751357314;
  in.limits.max_angular_acceleration = 327714.40885216056;
  in.limits.max_angular_jerk = 4230265.1533233533;
  PoseTrajectory t;
  Validation v;
  ASSERT_EQ(plan_pose(in, t, &v), Result::Finished) << describe(v);
  EXPECT_LE(t.duration(), 1e4);
  const PoseState e = t.at_time(t.duration());
  EXPECT_LT((e.pose.position - in.target_pose.position).norm(), 1e-6);
  EXPECT_LT(so3::angle_between(e.pose.orientation, in.target_pose.orientation), 1e-7);
}

// A refusal of the chart problem names the pose field its coordinate belongs to, and
// the message names it (it named no field: "the motion for  = 0 lies beyond ...").
TEST(PosePlannerTest, AChartFailureNamesItsPoseField) {
  const Validation rot = detail::chart_failure(Result::ErrorOutOfRange,
                                               Validation{Result::ErrorOutOfRange, Field::TargetPosition, 3, 0.0, 0.0});
  EXPECT_EQ(rot.field, Field::TargetOrientation);
  EXPECT_EQ(rot.axis, -1);
  const std::string m = describe(rot);
  EXPECT_NE(m.find("target_pose.orientation"), std::string::npos) << m;
  EXPECT_EQ(m.find(" = "), std::string::npos) << m;
  EXPECT_EQ(detail::chart_failure(Result::ErrorOutOfRange,
                                  Validation{Result::ErrorOutOfRange, Field::CurrentAcceleration, 1, 0.0, 0.0})
                .field,
            Field::CurrentTwistRateLinear);
  const std::string none = describe(Validation{Result::ErrorOutOfRange, Field::None, -1, 0.0, 0.0});
  EXPECT_EQ(none.find("for "), std::string::npos) << none;
}

// fuzz_pose 57d4c520…: the chart zeroed a start angular acceleration component of
// 5e-11 rad/s² as "rounding", measured against the chart's target acceleration
// r̈_f = 2129 (from |ṙ_f| = 86 through the Jacobian term; |α_f| = 0.019): the motion
// started 7e-12 rad/s² off its current twist rate. Each vector is now its own scale.
TEST(PosePlannerTest, ASmallStartTwistRateIsNotRoundedAwayBesideLargeChartTargets) {
  const double inf = std::numeric_limits<double>::infinity();
  PoseInput in;
  in.current_pose.position.setConstant(1e-15);
  in.current_pose.orientation =
      Eigen::Quaterniond(-0.37174803446018445, -0.51166727360169284, -0.45529649865501459, -0.62666186920259026);
  in.current_twist.angular << -1.4444784635972274e-07, -1.4616899059682617e-07, -1.4444784635972274e-07;
  in.current_twist_rate.angular << 3.8182801952034762e-11, -4.6957326404147962e-11, -4.6980266337356107e-11;
  in.target_pose.position << 1e-15, 1584.893192461114, 1e-15;
  in.target_pose.orientation =
      Eigen::Quaterniond(-0.37174803446018445, -0.51166727360169284, 0.030366461826996642, 0.77400121317483062);
  in.target_twist.linear << -145.02383074058224, -137.06173807247188, 0;
  in.target_twist.angular << 0, 62.93610315920845, 0;
  in.target_twist_rate.linear << 178.66997881624152, -176.20058099978385, 0;
  in.target_twist_rate.angular << 0.019229196991899053, 0, 0;
  in.limits.max_linear_velocity.setConstant(inf);
  in.limits.max_linear_acceleration.setConstant(inf);
  in.limits.max_linear_jerk.setConstant(inf);
  in.limits.linear_norm_limits = NormLimits{251.18864315095772, 251.18864315095772, 15855.615597526939};
  in.limits.max_angular_velocity = 251.18864315095772;
  in.limits.max_angular_acceleration = 0.076616331764597784;
  in.limits.max_angular_jerk = 0.32540818558215784;
  PoseTrajectory t;
  ASSERT_EQ(plan_pose(in, t), Result::Finished);
  const PoseState s0 = t.at_time(0);
  EXPECT_LT((s0.twist_rate.angular - in.current_twist_rate.angular).norm(), 1e-20);
  EXPECT_LT((s0.twist.angular - in.current_twist.angular).norm(), 1e-20);
}

}  // namespace
}  // namespace softmotion::testing
