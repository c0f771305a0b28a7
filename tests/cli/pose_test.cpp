// softmotion CLI tests — pose problems ("current_pose", paper §IV-A): answers equal
// to the library's, samples, paths through "intermediate_poses", and errors naming
// the field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "run_tool.hpp"
#include "softmotion/pose/pose_planner.hpp"

namespace softmotion::cli_test {
namespace {

// cos(1.25), sin(1.25) (1, 2, 3)/sqrt(14): 2.5 rad about (1, 2, 3), unit to 1e-16.
const std::vector<double> kTurn = {0.3153223623952687, 0.2536268079247633, 0.5072536158495266, 0.7608804237742899};

Json pose_problem(const Json& extra = Json::object()) {
  Json j = {{"id", "pose"},
            {"current_pose", {{"position", {0.0, 0.0, 0.0}}, {"orientation", {1.0, 0.0, 0.0, 0.0}}}},
            {"target_pose", {{"position", {0.3, 0.1, -0.2}}, {"orientation", kTurn}}},
            {"linear_limits", {{"max_velocity", {0.15, 0.15, 0.15}},
                               {"max_acceleration", {0.3, 0.3, 0.3}},
                               {"max_jerk", {0.9, 0.9, 0.9}}}},
            {"angular_limits", {{"max_velocity", 0.1}, {"max_acceleration", 0.2}, {"max_jerk", 0.6}}}};
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  return j;
}

PoseInput library_input() {
  PoseInput in;
  in.limits = PoseLimits::paper();
  in.target_pose.position << 0.3, 0.1, -0.2;
  in.target_pose.orientation = Eigen::Quaterniond(kTurn[0], kTurn[1], kTurn[2], kTurn[3]);
  return in;
}

TEST(CliPose, PointToPointAnswerEqualsTheLibrary) {
  const ToolRun run = run_tool("solve --sample 0.5", pose_problem().dump() + "\n");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Json a = run.answer(0);
  ASSERT_EQ(a.at("result"), "ok") << run.lines.at(0);
  PoseTrajectory t;
  ASSERT_EQ(plan_pose(library_input(), t), Result::Finished);
  EXPECT_EQ(a.at("duration").get<double>(), t.duration());  // bit for bit
  EXPECT_EQ(a.at("method"), "fixed_axis");
  EXPECT_EQ(a.at("synchronization"), "time");
  EXPECT_NEAR(a.at("rotation_angle").get<double>(), 2.5, 1e-14);
  EXPECT_TRUE(a.at("limits_certified").get<bool>());
  const Json& s = a.at("samples");
  const std::size_t n = s.at("t").size();
  ASSERT_GT(n, 50u);
  for (const char* key : {"position", "orientation", "linear_velocity", "angular_velocity", "linear_acceleration",
                          "angular_acceleration", "linear_jerk", "angular_jerk"}) {
    EXPECT_EQ(s.at(key).size(), n) << key;
  }
  double max_w = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Json& q = s.at("orientation").at(k);
    const double norm = std::sqrt(q[0].get<double>() * q[0].get<double>() + q[1].get<double>() * q[1].get<double>() +
                                  q[2].get<double>() * q[2].get<double>() + q[3].get<double>() * q[3].get<double>());
    EXPECT_NEAR(norm, 1.0, 1e-15);
    const Json& w = s.at("angular_velocity").at(k);
    max_w = std::fmax(max_w, std::hypot(w[0].get<double>(), w[1].get<double>(), w[2].get<double>()));
    // Each sample is the library's state at that time.
    const PoseState st = t.at_time(s.at("t").at(k).get<double>());
    EXPECT_EQ(s.at("position").at(k).at(0).get<double>(), st.pose.position.x());
    EXPECT_EQ(w.at(1).get<double>(), st.twist.angular.y());
  }
  EXPECT_LE(max_w, 0.1 * (1 + 1e-12));
  const Json& last = s.at("orientation").at(n - 1);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(last.at(i).get<double>(), kTurn[i], 1e-8);
  EXPECT_NEAR(s.at("position").at(n - 1).at(2).get<double>(), -0.2, 1e-8);
}

TEST(CliPose, OptionsNormLimitsTwistsAndProfiles) {
  std::string input;
  input += pose_problem({{"id", "phase"}, {"synchronization", "phase"}}).dump() + "\n";
  Json norm = pose_problem({{"id", "norm"}, {"linear_norm_limits", {{"max_velocity", 0.15}, {"max_acceleration", 0.3}, {"max_jerk", 0.9}}}});
  norm.erase("linear_limits");
  input += norm.dump() + "\n";
  input += pose_problem({{"id", "twist"}, {"current_twist", {{"angular", {0.02, 0.0, -0.03}}, {"linear", {0.01, 0.0, 0.0}}}}})
               .dump() + "\n";
  Json velocity = pose_problem({{"id", "velocity"}, {"control_interface", "velocity"},
                                {"target_twist", {{"linear", {0.05, 0.0, 0.0}}, {"angular", {0.0, 0.0, 0.08}}}}});
  velocity.erase("target_pose");
  input += velocity.dump() + "\n";
  const ToolRun run = run_tool("solve --profiles", input);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Json phase = run.answer(0), n = run.answer(1), tw = run.answer(2), v = run.answer(3);
  EXPECT_EQ(phase.at("synchronization"), "phase");
  EXPECT_EQ(n.at("result"), "ok");
  EXPECT_EQ(tw.at("method"), "rotation_vector");
  EXPECT_EQ(v.at("method"), "rotation_vector");
  ASSERT_EQ(tw.at("profiles").size(), 6u);
  EXPECT_EQ(tw.at("chart").at("rotation_basis").size(), 3u);
  // Each coordinate profile integrates to its duration.
  for (const Json& prof : tw.at("profiles")) {
    double total = 0;
    for (const Json& ph : prof.at("phases")) total += ph.at(0).get<double>();
    EXPECT_NEAR(total, tw.at("duration").get<double>(), 1e-9);
  }
}

TEST(CliPose, PathThroughIntermediatePoses) {
  const Json line = pose_problem(
      {{"id", "path"},
       {"intermediate_poses", {{{"position", {0.15, 0.15, 0.0}}, {"orientation", {0.0, 0.0, 0.0, 1.0}}}}}});
  const ToolRun run = run_tool("solve --sample 1", line.dump() + "\n" +
                                   pose_problem({{"id", "stop"},
                                                 {"intermediate_poses",
                                                  {{{"position", {0.15, 0.15, 0.0}}, {"orientation", {0.0, 0.0, 0.0, 1.0}}}}},
                                                 {"stop_at_via", {0}}})
                                           .dump() + "\n");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Json a = run.answer(0), b = run.answer(1);
  ASSERT_EQ(a.at("result"), "ok") << run.lines.at(0);
  EXPECT_GT(b.at("duration").get<double>(), a.at("duration").get<double>());
  EXPECT_NEAR(a.at("duration_stop_at_via").get<double>(), b.at("duration").get<double>(), 1e-9);
  const Json& last = a.at("samples").at("orientation").back();
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(std::fabs(last.at(i).get<double>()), kTurn[i], 1e-8);
}

TEST(CliPose, BadPoseProblemsNameTheField) {
  struct Case {
    Json line;
    const char* result;
    std::vector<std::string> mentions;
  };
  Json no_angular = pose_problem({{"id", 3}});
  no_angular.erase("angular_limits");
  Json no_linear = pose_problem({{"id", 4}});
  no_linear.erase("linear_limits");
  Json no_target = pose_problem({{"id", 5}});
  no_target.erase("target_pose");
  const std::vector<Case> cases = {
      {pose_problem({{"id", 1}, {"current_pose", {{"position", {0, 0, 0}}, {"orientation", {1.0, 0.1, 0.0, 0.0}}}}}),
       "error_non_unit_quaternion", {"current_pose.orientation", "1e-06"}},
      {pose_problem({{"id", 2}, {"target_pose", {{"position", {0, 0, 0}}, {"orientation", {1.0, 0.0, 0.0}}}}}),
       "error_size_mismatch", {"target_pose.orientation has 3 entries, expected 4"}},
      {no_angular, "error_missing_field", {"angular_limits"}},
      {no_linear, "error_missing_field", {"linear_limits", "linear_norm_limits"}},
      {no_target, "error_missing_field", {"target_pose"}},
      {pose_problem({{"id", 6}, {"angular_limits", {{"max_velocity", 0.1}, {"max_acceleration", 0.2}, {"max_jerk", -1.0}}}}),
       "error_invalid_limit", {"angular_limits.max_jerk = -1 must be > 0"}},
      {pose_problem({{"id", 7}, {"synchronization", "none"}}), "error_invalid_option", {"synchronization", "pose"}},
      {pose_problem({{"id", 8}, {"target_twist", {{"angular", {0.2, 0.0, 0.0}}}}}), "error_target_outside_limits",
       {"target_twist.angular has norm 0.2", "angular_limits.max_velocity"}},
      {pose_problem({{"id", 9}, {"current_twist", {{"linear", "fast"}}}}), "error_invalid_type",
       {"current_twist.linear must be an array of 3 numbers"}},
      {pose_problem({{"id", 10}, {"intermediate_poses", {{{"position", {0, 0, 0}}, {"orientation", {2.0, 0, 0, 0}}}}}}),
       "error_non_unit_quaternion", {"intermediate_poses[0]"}},
      {pose_problem({{"id", 11}, {"current_twist", {{"angular", {0.01, 0.0, 0.0}}}},
                     {"intermediate_poses", {{{"position", {0, 0, 0}}, {"orientation", {1.0, 0, 0, 0}}}}}}),
       "error_invalid_option", {"at rest"}},
  };
  std::string input;
  for (const Case& c : cases) input += c.line.dump() + "\n";
  // An overflowing number keeps its path in the message.
  std::string overflow = pose_problem({{"id", 12}}).dump();
  overflow.replace(overflow.find("0.6"), 3, "1e999");
  input += overflow + "\n";
  const ToolRun run = run_tool("solve", input);
  EXPECT_EQ(run.exit_code, 1);
  ASSERT_EQ(run.lines.size(), cases.size() + 1) << run.err;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Json a = run.answer(i);
    EXPECT_EQ(a.at("id"), cases[i].line.at("id"));
    EXPECT_EQ(a.at("result"), cases[i].result) << run.lines[i];
    for (const std::string& m : cases[i].mentions) {
      EXPECT_NE(a.at("message").get<std::string>().find(m), std::string::npos) << run.lines[i];
    }
  }
  const Json o = run.answer(cases.size());
  EXPECT_EQ(o.at("result"), "error_not_finite") << run.lines.back();
  EXPECT_NE(o.at("message").get<std::string>().find("angular_limits.max_jerk"), std::string::npos) << run.lines.back();
}

TEST(CliPose, BenchTimesPoseProblemsToo) {
  const ToolRun run = run_tool("bench --repeat 3", pose_problem().dump() + "\n" +
                                                       pose_problem({{"synchronization", "phase"}}).dump() + "\n");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Json a = run.answer(0);
  EXPECT_EQ(a.at("cases"), 2);
  EXPECT_EQ(a.at("failed"), 0);
  EXPECT_GT(a.at("max_us").get<double>(), 0.0);
}

}  // namespace
}  // namespace softmotion::cli_test
