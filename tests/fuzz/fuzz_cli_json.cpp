// softmotion fuzzing — the CLI's JSON problem lines (src/cli/problem_json.cpp), then
// the calculation and the answer writer behind `softmotion solve` (commands.cpp,
// answer_json.cpp). Run with -dict=tests/fuzz/json.dict (scripts/fuzz does).
//
// Checked on every line:
//  * parsing throws nothing (only std::bad_alloc may escape, and none does here);
//  * a refused line carries a documented result name (the CLI's own or a library
//    code's) and a message;
//  * an accepted problem is well-formed: every per-axis vector has one entry per
//    axis (at least one), every number finite and within kMaxMagnitude, per-axis
//    interfaces and via points sized to the axes, stop indices valid;
//  * the calculation answers ok or a documented library code other than
//    error_no_solution, with finite profiles;
//  * the answer (with --profiles and about 40 samples) and error lines are valid JSON
//    objects whose `result` and `duration` read back exactly.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>

#include "answer_json.hpp"
#include "commands.hpp"
#include "fuzz_check.hpp"
#include "problem_json.hpp"

namespace softmotion::fuzz {
namespace {

using cli::CliAnswer;
using cli::CliProblem;
using cli::Json;

const std::set<std::string>& library_names() {
  static const std::set<std::string> names = [] {
    std::set<std::string> s;
    for (int code = -500; code <= 1; ++code) {
      const char* n = to_string(static_cast<Result>(code));
      if (std::string(n) != "unknown") s.insert(n);
    }
    return s;
  }();
  return names;
}

bool documented_parse_error(const std::string& r) {
  return r == cli::kErrorParse || r == cli::kErrorMissingField || r == cli::kErrorInvalidType ||
         library_names().count(r) == 1;
}

std::string problem_issue(const CliProblem& p) {
  const std::size_t n = p.axis_count();
  if (n == 0) return "no axis";
  const std::vector<double>* v[11] = {&p.current_position, &p.current_velocity, &p.current_acceleration,
                                      &p.target_position,  &p.target_velocity,  &p.target_acceleration,
                                      &p.max_velocity,     &p.min_velocity,     &p.max_acceleration,
                                      &p.min_acceleration, &p.max_jerk};
  for (int k = 0; k < 11; ++k) {
    if (v[k]->size() != n) return "vector " + std::to_string(k) + " has " + std::to_string(v[k]->size()) + " entries";
    for (double x : *v[k]) {
      if (!std::isfinite(x) || std::fabs(x) > tolerance::kMaxMagnitude) return "vector " + std::to_string(k) + " holds " + number(x);
    }
  }
  if (!p.per_axis_control_interface.empty() && p.per_axis_control_interface.size() != n) return "per-axis interfaces";
  for (const auto& q : p.intermediate_positions) {
    if (q.size() != n) return "via point size";
    for (double x : q) {
      if (!std::isfinite(x) || std::fabs(x) > tolerance::kMaxMagnitude) return "via point holds " + number(x);
    }
  }
  for (int k : p.stop_at_via) {
    if (k < 0 || static_cast<std::size_t>(k) >= p.intermediate_positions.size()) return "stop index " + std::to_string(k);
  }
  if (!std::isfinite(p.minimum_duration) || !std::isfinite(p.control_period)) return "non-finite scalar";
  return {};
}

/// Every output line parses as a JSON object with the expected result.
Json read_back(const std::string& text, const std::string& line) {
  if (text.empty() || text.back() != '\n' || text.find('\n') != text.size() - 1) finding("answer is not one line: " + text, line);
  try {
    Json j = Json::parse(text);
    if (!j.is_object() || !j.contains("result") || !j["result"].is_string()) finding("answer has no result: " + text, line);
    return j;
  } catch (const Json::exception& e) {
    finding(std::string("answer is not valid JSON (") + e.what() + "): " + text, line);
  }
}

void check(const std::string& line) {
  const cli::ParsedLine parsed = cli::parse_problem_line(line);
  if (!parsed.ok) {
    if (!documented_parse_error(parsed.error.result) || parsed.error.message.empty()) {
      finding("refused with \"" + parsed.error.result + "\": \"" + parsed.error.message + "\"", line);
    }
    std::ostringstream out;
    cli::write_error(out, parsed.id, parsed.error);
    const Json j = read_back(out.str(), line);
    if (j["result"] != parsed.error.result) finding("error result does not read back", line);
    return;
  }
  const std::string issue = problem_issue(parsed.problem);
  if (!issue.empty()) finding("accepted a malformed problem: " + issue, line);
  CliAnswer answer;
  cli::calculate(parsed.problem, answer);
  std::ostringstream out;
  if (!answer.ok) {
    const std::string& r = answer.error.result;
    if (library_names().count(r) == 0 || r == to_string(Result::ErrorNoSolution) || answer.error.message.empty()) {
      finding("calculation failed with \"" + r + "\": \"" + answer.error.message + "\"", line);
    }
    cli::write_error(out, parsed.id, answer.error);
    read_back(out.str(), line);
    return;
  }
  if (!std::isfinite(answer.duration) || answer.duration < 0) finding("duration " + number(answer.duration), line);
  if (answer.is_path) {
    if (answer.path.axes() != static_cast<int>(parsed.problem.axis_count())) finding("path axes", line);
  } else {
    if (answer.profiles.size() != parsed.problem.axis_count()) finding("profile count", line);
    for (const Profile& prof : answer.profiles) {
      const std::string e = profile_finite(prof);
      if (!e.empty()) finding("profile: " + e, line);
    }
  }
  cli::OutputOptions options;
  options.profiles = true;
  options.sample_period = answer.duration > 0 ? answer.duration / 37 : 0.01;
  std::size_t count = 0;
  if (!cli::sample_count(answer.duration, options.sample_period, count)) options.sample_period = 0;
  cli::write_answer(out, parsed.id, answer, options);
  const Json j = read_back(out.str(), line);
  if (j["result"] != cli::kResultOk || !j["duration"].is_number() || j["duration"].get<double>() != answer.duration) {
    finding("answer does not read back: " + out.str(), line);
  }
}

}  // namespace
}  // namespace softmotion::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  softmotion::fuzz::check(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
