// softmotion — property tests of the pose layer (ALGORITHM.md §11, docs/math/pose.md):
// random point-to-point moves (half turns, tiny and zero rotations included), random
// starts and targets with twists, and random online runs with changing target poses
// and twist commands. Seeds and case counts are printed; failures print the input
// at full precision.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "softmotion/softmotion.hpp"
#include "support/pose_checks.hpp"

namespace softmotion::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A target orientation at a chosen kind of angle from `q0`.
Eigen::Quaterniond target_orientation(Rng& rng, const Eigen::Quaterniond& q0) {
  const Eigen::Vector3d k = random_unit(rng);
  switch (rng.integer(0, 6)) {
    case 0: return q0 * Eigen::Quaterniond(0, k.x(), k.y(), k.z());  // exactly a half turn (w = 0)
    case 1: return q0 * so3::exp((kPi - rng.log_uniform(1e-14, 1e-3)) * k);
    case 2: return q0 * so3::exp(rng.log_uniform(1e-12, 1e-6) * k);  // tiny
    case 3: return q0;                                                // none
    default: return random_quaternion(rng);
  }
}

double line_duration(double length, const Eigen::Vector3d& u, const PoseLimits& l) {
  double v = std::numeric_limits<double>::infinity(), a = v, j = v;
  for (int i = 0; i < 3; ++i) {
    if (std::fabs(u[i]) < 1e-12) continue;
    v = std::fmin(v, l.max_linear_velocity[i] / std::fabs(u[i]));
    a = std::fmin(a, l.max_linear_acceleration[i] / std::fabs(u[i]));
    j = std::fmin(j, l.max_linear_jerk[i] / std::fabs(u[i]));
  }
  if (l.linear_norm_limits) {
    v = std::fmin(v, l.linear_norm_limits->max_velocity);
    a = std::fmin(a, l.linear_norm_limits->max_acceleration);
    j = std::fmin(j, l.linear_norm_limits->max_jerk);
  }
  Profile p;
  EXPECT_EQ(solve_min_time(AxisProblem{{0, 0, 0}, {length, 0, 0}, AxisLimits::symmetric(v, a, j)}, p), Result::Finished);
  return p.duration();
}

double one_axis_rotation(double angle, const PoseLimits& l) {
  if (!(angle > 0)) return 0.0;
  Profile p;
  const AxisLimits lim = AxisLimits::symmetric(l.max_angular_velocity, l.max_angular_acceleration, l.max_angular_jerk);
  EXPECT_EQ(solve_min_time(AxisProblem{{0, 0, 0}, {angle, 0, 0}, lim}, p), Result::Finished);
  return p.duration();
}

/// Largest linear speed every limit allows in any direction.
double linear_speed_cap(const PoseLimits& l) {
  double v = l.max_linear_velocity.minCoeff();
  if (l.linear_norm_limits) v = std::fmin(v, l.linear_norm_limits->max_velocity);
  return v;
}

TEST(PoseProperty, PointToPointMovesAreExactTimeOptimalGeodesics) {
  const std::uint64_t seed = test_seed() + 1100;
  const long cases = scaled_cases(1500);
  std::printf("[ point to point ] seed %llu, %ld cases\n", static_cast<unsigned long long>(seed), cases);
  Rng rng(seed);
  long failures = 0, half_turns = 0;
  for (long c = 0; c < cases && failures < 5; ++c) {
    PoseInput in;
    in.limits = random_pose_limits(rng, rng.chance(0.4));
    in.current_pose = Pose{random_vector(rng, -1, 1), random_quaternion(rng)};
    in.target_pose.position = rng.chance(0.1) ? in.current_pose.position : Eigen::Vector3d(random_vector(rng, -1, 1));
    in.target_pose.orientation = target_orientation(rng, in.current_pose.orientation);
    in.synchronization = rng.chance(0.3) ? PoseSynchronization::Phase : PoseSynchronization::Time;
    PoseTrajectory t;
    const Result r = plan_pose(in, t);
    const PoseState end = t.at_time(t.duration());
    const PoseSampleMaxima m = sample_maxima(t, 400);
    const double length = (in.target_pose.position - in.current_pose.position).norm();
    const Eigen::Vector3d u = length > 0 ? Eigen::Vector3d((in.target_pose.position - in.current_pose.position) / length)
                                         : Eigen::Vector3d::UnitX();
    const double optimum = std::fmax(length > 0 ? line_duration(length, u, in.limits) : 0.0,
                                     one_axis_rotation(t.rotation_angle(), in.limits));
    half_turns += t.rotation_angle() > kPi - 1e-3;
    PoseInput minus = in;
    minus.target_pose.orientation.coeffs() *= -1;
    PoseTrajectory tm;
    const bool same = plan_pose(minus, tm) == Result::Finished && tm.duration() == t.duration() &&
                      tm.at_time(0.37 * t.duration()).pose.orientation.coeffs() ==
                          t.at_time(0.37 * t.duration()).pose.orientation.coeffs();
    const ::testing::AssertionResult limits = WithinLimits(m, in.limits);
    const ::testing::AssertionResult reached = PoseNear(end.pose, in.target_pose, 1e-8, 1e-8);
    const bool optimal = in.synchronization == PoseSynchronization::Phase || std::fabs(t.duration() - optimum) <= 1e-9 * (1 + optimum);
    if (r != Result::Finished || t.method() != PoseMethod::FixedAxis || !limits || !reached || !optimal || !same ||
        m.norm_error > 1e-15 || end.twist.angular.norm() > 1e-12) {
      ++failures;
      ADD_FAILURE() << "case " << c << ": " << to_string(r) << (limits ? "" : ", limits: ") << limits.message()
                    << (reached ? "" : ", target: ") << reached.message() << (optimal ? "" : ", not time-optimal")
                    << (same ? "" : ", q and -q differ") << ", duration " << t.duration() << " optimum " << optimum
                    << "\n" << describe_pose_input(in);
    }
  }
  std::printf("[ point to point ] %ld half turns or near\n", half_turns);
}

TEST(PoseProperty, AnyStartAndTargetTwistKeepTheBoundsAndReachTheTarget) {
  const std::uint64_t seed = test_seed() + 1101;
  const long cases = scaled_cases(1500);
  std::printf("[ rotation vector ] seed %llu, %ld cases\n", static_cast<unsigned long long>(seed), cases);
  Rng rng(seed);
  long failures = 0, certified = 0, velocity = 0, long_turns = 0;
  for (long c = 0; c < cases && failures < 5; ++c) {
    PoseInput in;
    in.limits = random_pose_limits(rng, rng.chance(0.4));
    const PoseLimits& l = in.limits;
    in.current_pose = Pose{random_vector(rng, -1, 1), random_quaternion(rng)};
    in.target_pose = Pose{random_vector(rng, -1, 1), target_orientation(rng, in.current_pose.orientation)};
    // An admissible start (the start of most online re-plans): within the limits and
    // not doomed to leave them, |ω| + |α|²/(2 max jerk) <= max |ω| (likewise linear).
    in.current_twist.angular = random_in_ball(rng, l.max_angular_velocity);
    const double room = l.max_angular_velocity - in.current_twist.angular.norm();
    in.current_twist_rate.angular =
        random_in_ball(rng, 0.9 * std::fmin(l.max_angular_acceleration, std::sqrt(2 * l.max_angular_jerk * room)));
    double la = l.max_linear_acceleration.minCoeff(), lj = l.max_linear_jerk.minCoeff();
    if (l.linear_norm_limits) {
      la = std::fmin(la, l.linear_norm_limits->max_acceleration);
      lj = std::fmin(lj, l.linear_norm_limits->max_jerk);
    }
    in.current_twist.linear = random_in_ball(rng, 0.5 * linear_speed_cap(l));
    in.current_twist_rate.linear = random_in_ball(rng, 0.9 * std::fmin(la, std::sqrt(lj * linear_speed_cap(l))));
    if (rng.chance(0.5)) in.target_twist.angular = random_in_ball(rng, l.max_angular_velocity);
    if (rng.chance(0.3)) in.target_twist.linear = random_in_ball(rng, 0.5 * linear_speed_cap(l));
    if (rng.chance(0.3)) {
      in.control_interface = ControlInterface::Velocity;
      ++velocity;
    }
    PoseTrajectory t;
    const Result r = plan_pose(in, t);
    const PoseState start = t.at_time(0), end = t.at_time(t.duration());
    const PoseSampleMaxima m = sample_maxima(t, 1000);
    certified += t.limits_certified();
    const bool position = in.control_interface == ControlInterface::Position;
    const bool start_ok = PoseNear(start.pose, in.current_pose, 1e-15, 1e-15) &&
                          (start.twist.angular - in.current_twist.angular).norm() < 1e-15 &&
                          (start.twist_rate.angular - in.current_twist_rate.angular).norm() < 1e-14;
    // Under velocity control the end twist is exact when the transition turns less
    // than π (plan_pose pins its end, docs/math/pose.md §6); beyond, the chart's
    // Jacobian bends it and only the online generator (re-anchoring) reaches it.
    Vector<6> c6;
    t.coordinates().at_time(t.duration(), c6);
    const bool turns_less_than_pi = c6.tail<3>().norm() < kPi;
    long_turns += !position && !turns_less_than_pi;
    const bool twist_exact = position || turns_less_than_pi;
    const bool end_ok = (!position || PoseNear(end.pose, in.target_pose, 1e-8, 1e-8)) &&
                        (!twist_exact || (end.twist.angular - in.target_twist.angular).norm() < 1e-8) &&
                        (end.twist.linear - in.target_twist.linear).norm() < 1e-8;
    const ::testing::AssertionResult bounds = WithinBounds(m, t.angular_bounds());
    const ::testing::AssertionResult limits = t.limits_certified() ? WithinLimits(m, l) : ::testing::AssertionSuccess();
    if (r != Result::Finished || !start_ok || !end_ok || !bounds || !limits || m.norm_error > 1e-14) {
      ++failures;
      ADD_FAILURE() << "case " << c << ": " << to_string(r) << (start_ok ? "" : ", start")
                    << (end_ok ? "" : ", end twist off by ") << (end.twist.angular - in.target_twist.angular).norm()
                    << " rate " << (end.twist_rate.angular - in.target_twist_rate.angular).norm() << ", duration "
                    << t.duration()
                    << " " << bounds.message() << " " << limits.message() << "\n" << describe_pose_input(in);
    }
  }
  std::printf("[ rotation vector ] %ld of %ld certified; %ld under velocity control, %ld of them turning more than pi\n",
              certified, cases, velocity, long_turns);
  // The conservative budget cannot certify every random start (e.g. near-doomed ones,
  // whose acceleration needs the whole jerk budget along its own direction); a floor
  // guards against regressions of the allocation.
  EXPECT_GE(certified, cases * 8 / 10);  // measured: 89 %
}

/// Random online runs: a new target pose, twist command or control interface every
/// 1..150 cycles; every cycle checked for continuity, unit norm and the limits.
TEST(PoseProperty, OnlineRunsWithChangingTargetsAreContinuousAndKeepTheLimits) {
  const std::uint64_t seed = test_seed() + 1102;
  const long runs = scaled_cases(60);
  std::printf("[ online ] seed %llu, %ld runs\n", static_cast<unsigned long long>(seed), runs);
  Rng rng(seed);
  long failures = 0, cycles = 0, uncertified = 0, replans = 0, reached = 0;
  for (long run = 0; run < runs && failures < 5; ++run) {
    const double dt = rng.chance(0.5) ? 0.01 : 0.001;
    PoseInput in;
    in.limits = random_pose_limits(rng, rng.chance(0.3));
    const PoseLimits& l = in.limits;
    in.current_pose = Pose{random_vector(rng, -1, 1), random_quaternion(rng)};
    PoseOnlineGenerator gen(dt);
    PoseOutput out;
    PoseState last{};
    bool first = true;
    const int changes = rng.integer(1, 6);
    for (int change = 0; change <= changes && failures < 5; ++change) {
      const bool final_change = change == changes;
      // The new command.
      if (final_change || rng.chance(0.6)) {
        in.control_interface = ControlInterface::Position;
        in.target_pose = Pose{in.current_pose.position + random_vector(rng, -0.3, 0.3),
                              target_orientation(rng, in.current_pose.orientation)};
        in.target_twist = Twist{};
        if (!final_change && rng.chance(0.3)) in.target_twist.angular = random_in_ball(rng, l.max_angular_velocity);
      } else {
        in.control_interface = ControlInterface::Velocity;
        in.target_twist.angular = random_in_ball(rng, l.max_angular_velocity);
        in.target_twist.linear = random_in_ball(rng, 0.5 * linear_speed_cap(l));
      }
      const long k_max = final_change ? static_cast<long>(200 / dt) : rng.integer(1, 150);
      for (long k = 0; k < k_max; ++k) {
        const Result r = gen.update(in, out);
        ++cycles;
        replans += out.new_calculation;
        if (!succeeded(r)) {
          ++failures;
          ADD_FAILURE() << "run " << run << ": " << to_string(r) << " " << describe(validate(in)) << "\n"
                        << describe_pose_input(in);
          break;
        }
        const PoseState& s = out.state;
        std::string problem;
        if (std::fabs(s.pose.orientation.norm() - 1) > 1e-14) problem += " norm";
        if (!first) {
          const double J = l.max_angular_jerk * (1 + 1e-9), A = l.max_angular_acceleration * (1 + 1e-9);
          if ((s.twist_rate.angular - last.twist_rate.angular).norm() > J * dt + 1e-12) problem += " alpha jumps";
          if ((s.twist.angular - last.twist.angular).norm() > (A + J * dt / 2) * dt + 1e-12) problem += " omega jumps";
          if ((s.pose.position - last.pose.position).norm() > 2 * l.max_linear_velocity.norm() * dt) problem += " position jumps";
        }
        PoseSampleMaxima m;
        m.add(s);
        if (!WithinBounds(m, out.trajectory.angular_bounds())) problem += " bounds";
        if (out.limits_certified && !WithinLimits(m, l)) problem += " limits";
        uncertified += !out.limits_certified;
        if (!problem.empty()) {
          ++failures;
          ADD_FAILURE() << "run " << run << " change " << change << " cycle " << k << " (t = " << out.time
                        << "):" << problem << "\n" << describe_pose_input(in);
          break;
        }
        last = s;
        first = false;
        out.pass_to_input(in);
        if (final_change && r == Result::Finished) {
          ++reached;
          EXPECT_TRUE(PoseNear(s.pose, in.target_pose, 1e-8, 1e-8)) << "run " << run;
          break;
        }
      }
    }
  }
  std::printf("[ online ] %ld cycles, %ld re-plans, %ld cycles on uncertified plans, %ld of %ld runs reached the final target\n",
              cycles, replans, uncertified, reached, runs);
  EXPECT_EQ(reached, runs);
  EXPECT_LE(uncertified, cycles / 50);  // measured: about 1 %
}

}  // namespace
}  // namespace softmotion::testing
