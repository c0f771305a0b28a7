// The PA10 demos' scenarios, simulated: the three-point path and the pose move
// meet their tracking targets, the joystick and re-targeting runs are
// continuous and within their limits, and the outputs (CSV, summary.json) hold
// what the summary says.
// No plots: the tests never need Python.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pa10/demo_output.hpp"
#include "pa10/demo_runner.hpp"
#include "pa10/joystick_teleop.hpp"
#include "pa10/pa10_parameters.hpp"
#include "pa10/pose_move.hpp"
#include "pa10/retarget.hpp"
#include "pa10/three_point_path.hpp"
#include "softmotion/pose/so3.hpp"

namespace {

namespace ex = softmotion::examples;
namespace pa10 = softmotion::examples::pa10;

// Rounding allowance on ratios that a time-optimal reference reaches exactly.
constexpr double kRatioSlack = 1e-9;

// Largest |Δv| of the measured tool velocity per control cycle that is no jump:
// the reference's own tool acceleration is at most √3 · 0.3 m/s² (three axes at
// 0.3 m/s²); the servos' lag adds a little on top (measured ≤ 0.55 m/s²). A
// velocity jump of just 1 cm/s within one 10 ms cycle would read 1 m/s².
constexpr double kMaxToolAcceleration = 0.7;  // [m/s²]
// Same for the joints: a jump of 0.02 rad/s in one cycle reads 2 rad/s².
constexpr double kMaxJointAcceleration = 2.0;  // [rad/s²]

void report(const char* name, const pa10::DemoRun& run) {
  const pa10::RunSummary& s = run.summary;
  std::printf(
      "%s: %.3f s, max |e_p| %.4f mm, max |e_o| %.5f rad, joint velocity ratio %.3f, reference step ratio %.6f, "
      "tool acceleration %.3f m/s^2, joint acceleration %.3f rad/s^2\n",
      name, s.duration_s, s.max_position_error_m * 1e3, s.max_orientation_error_rad, s.max_joint_velocity_ratio,
      s.max_reference_step_ratio, s.max_tool_acceleration_m_s2, s.max_joint_acceleration_rad_s2);
}

double metric(const pa10::DemoRun& run, const std::string& key) {
  for (const auto& [k, v] : run.metrics) {
    if (k == key) return v;
  }
  ADD_FAILURE() << "no metric " << key;
  return std::nan("");
}

void expect_within_limits(const pa10::RunSummary& s) {
  EXPECT_LE(s.max_joint_velocity_ratio, 1.0);
  EXPECT_LE(s.max_command_ratio, 1.0);
  EXPECT_DOUBLE_EQ(s.min_command_scale, 1.0);  // the controller never had to slow a command down
  EXPECT_LE(s.max_reference_velocity_ratio, 1.0 + kRatioSlack);
  EXPECT_LE(s.max_reference_acceleration_ratio, 1.0 + kRatioSlack);
  EXPECT_LE(s.max_reference_jerk_ratio, 1.0 + kRatioSlack);
  EXPECT_LE(s.max_reference_step_ratio, 1.0 + kRatioSlack);  // p, v, a continuous between cycles
  EXPECT_LE(s.max_tool_acceleration_m_s2, kMaxToolAcceleration);
  EXPECT_LE(s.max_joint_acceleration_rad_s2, kMaxJointAcceleration);
}

TEST(Pa10Demos, ThreePointPathMeetsTrackingTargets) {
  pa10::MujocoPa10 robot;
  pa10::DemoScenario scenario = pa10::make_three_point_path_scenario(robot);
  const pa10::ThreePointPathOptions defaults;
  const Eigen::Vector3d pf = defaults.p0 + defaults.first_leg + defaults.second_leg;
  const pa10::DemoRun run = pa10::run_demo(robot, scenario);
  report("three-point path", run);
  const pa10::RunSummary& s = run.summary;

  // The paper's plan (§IV-C): T_imp = T_opt = 5/6 s on every axis, 17/6 s in all.
  EXPECT_NEAR(s.duration_s, 17.0 / 6.0, 1e-9);
  EXPECT_NEAR(metric(run, "transition_t_imp_s"), 5.0 / 6.0, 1e-9);
  EXPECT_NEAR(metric(run, "duration_stopping_at_p1_s"), 11.0 / 3.0, 1e-9);
  EXPECT_GT(metric(run, "corner_deviation_m"), 0.0);  // the transition cuts the corner at P1
  EXPECT_LT(metric(run, "corner_deviation_m"), 0.05);

  // The arm starts at rest at P0 with the ready orientation, and ends at Pf.
  EXPECT_LT((run.cycles.front().measured.position - defaults.p0).norm(), 1e-9);
  EXPECT_LT((run.cycles.back().measured.position - pf).norm(), 1e-4);

  // The targets of the issue: 2 mm, 0.01 rad, joint speeds within the limits.
  EXPECT_LE(s.max_position_error_m, 2e-3);
  EXPECT_LE(s.max_orientation_error_rad, 0.01);
  EXPECT_TRUE(pa10::meets_targets(s));
  expect_within_limits(s);
  // Comfortably away from singularities (the controller damps below 0.04).
  EXPECT_GT(s.min_singular_value, 0.2);
}

TEST(Pa10Demos, JoystickSessionIsContinuousAndWithinLimits) {
  pa10::MujocoPa10 robot;
  pa10::JoystickOptions options;
  options.seconds = 8.0;  // the sticks' steps and the button presses of the first 8 s
  pa10::DemoScenario scenario = pa10::make_joystick_scenario(robot, options);
  const pa10::DemoRun run = pa10::run_demo(robot, scenario);
  report("joystick", run);
  const pa10::RunSummary& s = run.summary;
  EXPECT_GE(s.duration_s, options.seconds);
  EXPECT_LT(s.duration_s, options.seconds + 2.0);  // after the release, every axis stops within ~1 s
  EXPECT_GT(metric(run, "replans"), 100.0);        // the sticks move: the generator re-plans

  // Each axis reaches the commanded velocity it was held at long enough:
  // the y stick at 60 % (0.09 m/s) during [1, 3.5) s.
  const auto& axes = run.description.axes;
  ASSERT_EQ(axes.size(), 6u);
  const pa10::CycleRecord& mid = run.cycles[300];  // t = 3 s
  EXPECT_NEAR(mid.time, 3.0, 1e-12);
  EXPECT_NEAR(mid.reference.velocity(1), 0.6 * options.max_linear_velocity, 1e-12);
  EXPECT_NEAR(mid.reference.velocity(3), options.max_angular_velocity, 1e-12);  // roll button pressed

  EXPECT_LE(s.max_position_error_m, 2e-3);
  EXPECT_LE(s.max_orientation_error_rad, 0.01);
  expect_within_limits(s);
  // At rest at the end: the reference and the arm.
  EXPECT_TRUE(run.cycles.back().reference.velocity.isZero(0.0));
  EXPECT_LT(run.cycles.back().qdot.cwiseAbs().maxCoeff(), 1e-3);
}

TEST(Pa10Demos, JoystickReferenceFileIsHeldRowByRow) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "softmotion_pa10_joystick_test.csv";
  {
    std::ofstream f(file);
    f << "t,vx,vy,vz,wx,wy,wz\n# a comment\n0.0,0.05,0,0,0,0,0\n0.5,0,-0.1,0,0,0.05,0\n1.0,0,0,0,0,0,0\n";
  }
  pa10::JoystickOptions options;
  const std::vector<pa10::TimedTwist> rows = pa10::load_twist_references(file.string(), options);
  ASSERT_EQ(rows.size(), 3u);
  options.seconds = rows.back().t;
  pa10::MujocoPa10 robot;
  pa10::DemoScenario scenario = pa10::make_joystick_scenario(robot, options, file.string());
  const auto& source = dynamic_cast<const pa10::JoystickReference&>(*scenario.source);
  EXPECT_DOUBLE_EQ(source.command(0.2)(0), 0.05);
  EXPECT_DOUBLE_EQ(source.command(0.5)(1), -0.1);
  EXPECT_DOUBLE_EQ(source.command(0.7)(4), 0.05);
  EXPECT_TRUE(source.command(1.2).isZero(0.0));
  const pa10::DemoRun run = pa10::run_demo(robot, scenario);
  report("joystick from a file", run);
  EXPECT_LE(run.summary.max_position_error_m, 2e-3);
  EXPECT_LE(run.summary.max_orientation_error_rad, 0.01);
  expect_within_limits(run.summary);

  // Refused: times that do not increase, values beyond the limits.
  {
    std::ofstream f(file);
    f << "0.0,0,0,0,0,0,0\n0.0,0.01,0,0,0,0,0\n";
  }
  EXPECT_THROW((void)pa10::load_twist_references(file.string(), options), std::runtime_error);
  {
    std::ofstream f(file);
    f << "0.0,0.2,0,0,0,0,0\n";
  }
  EXPECT_THROW((void)pa10::load_twist_references(file.string(), options), std::runtime_error);
  std::filesystem::remove(file);
}

TEST(Pa10Demos, RetargetedMotionHasNoJumps) {
  pa10::MujocoPa10 robot;
  const pa10::RetargetOptions options;
  pa10::DemoScenario scenario = pa10::make_retarget_scenario(robot, options);
  const Eigen::Vector3d start = ex::pa10::tool_pose(scenario.start).position;
  const pa10::DemoRun run = pa10::run_demo(robot, scenario);
  report("retarget", run);
  const pa10::RunSummary& s = run.summary;
  EXPECT_DOUBLE_EQ(metric(run, "replans"), 3.0);  // the first plan and one per change
  EXPECT_GT(s.duration_s, options.targets.back().t);

  // Around each change: the jerk switches, but velocity and acceleration move by
  // no more than the limits allow in one period (a re-plan from the current state).
  for (std::size_t i = 1; i < options.targets.size(); ++i) {
    const auto k = static_cast<std::size_t>(std::lround(options.targets[i].t / pa10::kControlPeriod));
    const pa10::ReferenceSample& before = run.cycles[k].reference;
    const pa10::ReferenceSample& after = run.cycles[k + 1].reference;
    EXPECT_GT(before.velocity.norm(), 0.05) << "target " << i + 1 << " changes while the tool moves";
    EXPECT_LE((after.acceleration - before.acceleration).cwiseAbs().maxCoeff(),
              options.max_jerk * pa10::kControlPeriod * (1.0 + kRatioSlack));
    EXPECT_LE((after.velocity - before.velocity).cwiseAbs().maxCoeff(),
              options.max_acceleration * pa10::kControlPeriod * (1.0 + kRatioSlack));
  }
  EXPECT_LE(s.max_position_error_m, 2e-3);
  EXPECT_LE(s.max_orientation_error_rad, 0.01);
  expect_within_limits(s);
  // Ends at the last target.
  const Eigen::Vector3d last = start + options.targets.back().offset;
  EXPECT_LT((run.cycles.back().reference.pose.position - last).norm(), 1e-12);
  EXPECT_LT((run.cycles.back().measured.position - last).norm(), 1e-4);
}

TEST(Pa10Demos, PoseMoveTurnsTheToolByTheLargeAngle) {
  pa10::MujocoPa10 robot;
  const pa10::PoseMoveOptions options;  // 170° about (−0.8, 0.4, 0.4), (−0.10, 0.20, 0.10) m
  pa10::DemoScenario scenario = pa10::make_pose_move_scenario(robot, options);
  const ex::ToolPose start = ex::pa10::tool_pose(scenario.start);
  const ex::ToolPose target = pa10::pose_move_target(start, options);
  const pa10::DemoRun run = pa10::run_demo(robot, scenario);
  report("pose move", run);
  const pa10::RunSummary& s = run.summary;

  // The plan: the fixed-axis geodesic, set by the rotation: θ/ω_max plus the
  // jerk-limited ramps, ω_max/α_max + α_max/j_max = 0.5 + 1/3 s.
  ASSERT_EQ(run.description.axes.size(), 6u);
  EXPECT_NEAR(metric(run, "rotation_angle_rad"), options.rotation_angle, 1e-12);
  EXPECT_NEAR(s.duration_s, options.rotation_angle / 0.1 + 0.5 + 1.0 / 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(metric(run, "rotation_alone_s"), s.duration_s);
  EXPECT_LT(metric(run, "translation_alone_s"), 0.2 * s.duration_s);
  // The angular limits on the norms are reached (time-optimal) and kept.
  EXPECT_NEAR(metric(run, "peak_angular_velocity_rad_s"), 0.1, 1e-9);
  EXPECT_LE(metric(run, "peak_angular_acceleration_rad_s2"), 0.2 * (1.0 + kRatioSlack));
  EXPECT_LE(metric(run, "peak_angular_jerk_rad_s3"), 0.6 * (1.0 + kRatioSlack));

  // The measured tool orientation really turned by the angle, about the axis,
  // and the tool ends at the target pose.
  const pa10::CycleRecord& first = run.cycles.front();
  const pa10::CycleRecord& last = run.cycles.back();
  EXPECT_LT((first.measured.position - start.position).norm(), 1e-9);
  const Eigen::AngleAxisd turned(last.measured.orientation * first.measured.orientation.conjugate());
  EXPECT_NEAR(turned.angle(), options.rotation_angle, 1e-3);
  EXPECT_GT(turned.axis().dot(options.rotation_axis.normalized()), 1.0 - 1e-4);
  EXPECT_LT(softmotion::so3::angle_between(last.reference.pose.orientation, target.orientation), 1e-12);
  EXPECT_LT(softmotion::so3::angle_between(last.measured.orientation, target.orientation), 1e-4);
  EXPECT_LT((last.measured.position - target.position).norm(), 1e-4);
  // The planned rotation vector ends at angle · axis.
  EXPECT_LT((last.reference.position.tail<3>() - options.rotation_angle * options.rotation_axis.normalized()).norm(),
            1e-12);
  // Halfway in time, the orientation has turned about half way (the profile is symmetric).
  const pa10::CycleRecord& mid =
      run.cycles[static_cast<std::size_t>(std::lround(0.5 * s.duration_s / pa10::kControlPeriod))];
  EXPECT_NEAR(Eigen::AngleAxisd(mid.measured.orientation * first.measured.orientation.conjugate()).angle(),
              0.5 * options.rotation_angle, 0.01);

  // The targets of the issue: 2 mm, 0.01 rad, joint speeds within the limits.
  EXPECT_LE(s.max_position_error_m, 2e-3);
  EXPECT_LE(s.max_orientation_error_rad, 0.01);
  EXPECT_TRUE(pa10::meets_targets(s));
  expect_within_limits(s);
  EXPECT_GT(s.min_singular_value, 0.2);  // clear of the wrist singularity throughout
}

// A reference with a velocity jump: the continuity figure must show it (so the
// checks above can fail).
class JumpingReference final : public pa10::ReferenceSource {
 public:
  explicit JumpingReference(const ex::ToolPose& start) : start_(start) {
    description_.title = "jump";
    description_.axes.push_back({"x", "m", 0.15, 0.3, 0.9});
  }
  [[nodiscard]] const pa10::DemoDescription& description() const override { return description_; }
  void sample(int cycle, double t, pa10::ReferenceSample& out) override {
    const double v = cycle >= 10 && cycle < 20 ? 0.05 : 0.0;  // steps to 5 cm/s and back
    x_ += cycle > 0 ? v_prev_ * pa10::kControlPeriod : 0.0;
    v_prev_ = v;
    out.position = Eigen::VectorXd::Constant(1, x_);
    out.velocity = Eigen::VectorXd::Constant(1, v);
    out.acceleration = Eigen::VectorXd::Zero(1);
    out.jerk = Eigen::VectorXd::Zero(1);
    out.extra.resize(0);
    out.pose = start_;
    out.pose.position.x() += x_;
    out.twist = ex::Twist{};
    out.twist.linear.x() = v;
    out.moving = t < 0.3;
  }

 private:
  pa10::DemoDescription description_;
  ex::ToolPose start_;
  double x_ = 0.0, v_prev_ = 0.0;
};

TEST(Pa10Demos, SummaryShowsAReferenceJump) {
  pa10::MujocoPa10 robot;
  pa10::DemoScenario scenario;
  scenario.start = robot.ready_configuration();
  scenario.source = std::make_unique<JumpingReference>(ex::pa10::tool_pose(scenario.start));
  const pa10::DemoRun run = pa10::run_demo(robot, scenario);
  // |Δv| = 0.05 m/s in one 10 ms cycle against a_max · T = 0.003 m/s.
  EXPECT_NEAR(run.summary.max_reference_step_ratio, 0.05 / (0.3 * 0.01), 1e-9);
  EXPECT_GT(run.summary.max_tool_acceleration_m_s2, kMaxToolAcceleration);  // and the arm jolts
}

TEST(Pa10Demos, OutputsHoldTheSummary) {
  pa10::MujocoPa10 robot;
  pa10::DemoScenario scenario = pa10::make_three_point_path_scenario(robot);
  const pa10::JointVector start = scenario.start;
  const pa10::DemoRun run = pa10::run_demo(robot, scenario);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "softmotion_pa10_demo_outputs";
  std::filesystem::create_directories(dir);
  pa10::write_csv(run, dir / "trajectory.csv");
  pa10::write_summary_json(run, "pa10_three_point_path", start, dir / "summary.json");

  std::ifstream js(dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j.at("example"), "pa10_three_point_path");
  EXPECT_DOUBLE_EQ(j.at("duration_s").get<double>(), run.summary.duration_s);
  EXPECT_DOUBLE_EQ(j.at("max_position_error_m").get<double>(), run.summary.max_position_error_m);
  EXPECT_DOUBLE_EQ(j.at("max_orientation_error_rad").get<double>(), run.summary.max_orientation_error_rad);
  EXPECT_DOUBLE_EQ(j.at("max_joint_velocity_ratio").get<double>(), run.summary.max_joint_velocity_ratio);
  EXPECT_EQ(j.at("meets_targets").get<bool>(), pa10::meets_targets(run.summary));
  EXPECT_EQ(j.at("axes").size(), 3u);
  EXPECT_EQ(j.at("markers").size(), 3u);
  EXPECT_DOUBLE_EQ(j.at("scenario").at("transition_t_imp_s").get<double>(), metric(run, "transition_t_imp_s"));

  // CSV: a header and one row per cycle, all of the same width.
  std::ifstream csv(dir / "trajectory.csv");
  std::string line;
  std::vector<std::size_t> widths;
  while (std::getline(csv, line)) widths.push_back(static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')));
  ASSERT_EQ(widths.size(), run.cycles.size() + 1);
  // t, 4 per axis, 13 + 13 pose/twist, 8 errors, 18 joint values, scale, sigma_min.
  EXPECT_EQ(widths.front() + 1, 1u + 4u * 3u + 26u + 8u + 18u + 2u);
  for (std::size_t w : widths) EXPECT_EQ(w, widths.front());
  std::filesystem::remove_all(dir);
}

}  // namespace
