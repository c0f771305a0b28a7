// softmotion — the regression file tests/regression/solver_cases.csv, one TEST_P row each.
//
// `test_regression --regenerate` prints the file with the expected result and
// duration columns recomputed by the current solver (review the diff before committing).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "softmotion/solver/solver.hpp"
#include "support/reference.hpp"

#ifndef SOFTMOTION_REGRESSION_FILE
#error "SOFTMOTION_REGRESSION_FILE must name tests/regression/solver_cases.csv"
#endif

namespace softmotion::testing {
namespace {

struct Case {
  std::string id, source, mode;
  double request = 0;
  AxisProblem problem;
  std::string expected_result;
  double expected_duration = 0, tol = 0;
  std::string line;  // the raw line, for --regenerate
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  return out;
}

std::vector<Case> load(std::vector<std::string>* header = nullptr) {
  std::ifstream in(SOFTMOTION_REGRESSION_FILE);
  std::vector<Case> cases;
  std::string line;
  bool column_line_seen = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || !column_line_seen) {
      if (header) header->push_back(line);
      if (!line.empty() && line[0] != '#') column_line_seen = true;
      continue;
    }
    const auto f = split(line);
    if (f.size() != 18) {
      ADD_FAILURE() << "malformed regression row (" << f.size() << " fields): " << line;
      continue;
    }
    Case c;
    c.id = f[0];
    c.source = f[1];
    c.mode = f[2];
    c.request = std::strtod(f[3].c_str(), nullptr);
    double v[11];
    for (int i = 0; i < 11; ++i) v[i] = std::strtod(f[4 + i].c_str(), nullptr);
    c.problem = AxisProblem{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8], v[9], v[10]}};
    c.expected_result = f[15];
    c.expected_duration = std::strtod(f[16].c_str(), nullptr);
    c.tol = std::strtod(f[17].c_str(), nullptr);
    c.line = line;
    cases.push_back(c);
  }
  return cases;
}

// mode min_time_set: solve_min_time with the duration set requested, which runs the
// general enumeration where min_time may take the rest-to-rest closed form.
Result run(const Case& c, Profile& prof) {
  if (c.mode == "duration") return solve_for_duration(c.problem, c.request, prof);
  if (c.mode == "min_time_set") {
    DurationSet set;
    return solve_min_time(c.problem, prof, &set);
  }
  return solve_min_time(c.problem, prof);
}

class RegressionTest : public ::testing::TestWithParam<Case> {};

TEST_P(RegressionTest, MatchesTheRecordedResult) {
  const Case& c = GetParam();
  Profile prof;
  const Result r = run(c, prof);
  ASSERT_EQ(std::string(to_string(r)), c.expected_result) << c.id << " (" << c.source << ")";
  if (r != Result::Finished) return;
  EXPECT_TRUE(ProfileIsValid(prof, c.problem)) << c.id;
  if (c.tol > 0 && c.expected_duration > 0) {
    EXPECT_NEAR(prof.duration(), c.expected_duration, c.tol * (1 + c.expected_duration)) << c.id;
  }
}

std::string name(const ::testing::TestParamInfo<Case>& param_info) { return param_info.param.id; }

INSTANTIATE_TEST_SUITE_P(SolverCases, RegressionTest, ::testing::ValuesIn(load()), name);

}  // namespace

int regenerate() {
  std::vector<std::string> header;
  const auto cases = load(&header);
  for (const auto& h : header) std::printf("%s\n", h.c_str());
  for (const auto& c : cases) {
    Profile prof;
    const Result r = run(c, prof);
    auto f = split(c.line);
    f[15] = to_string(r);
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", r == Result::Finished ? prof.duration() : 0.0);
    f[16] = buf;
    std::string out;
    for (std::size_t i = 0; i < f.size(); ++i) out += (i ? "," : "") + f[i];
    std::printf("%s\n", out.c_str());
  }
  return 0;
}

}  // namespace softmotion::testing

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--regenerate") == 0) return softmotion::testing::regenerate();
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
