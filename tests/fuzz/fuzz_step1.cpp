// softmotion fuzzing — step 1: the time-optimal profile of one axis from any state
// and limits (solve_min_time), and the velocity interface (solve_velocity,
// critical_length).
//
// Checked on every input:
//  * an invalid input gets exactly validate()'s code, with a message naming the field;
//  * a valid one gets Finished, ErrorPositionUnreachable on a forward-only axis,
//    ErrorTargetUnreachable only for a motion that must keep the sign of its
//    acceleration (keeps_acceleration_sign), or ErrorOutOfRange only beyond the
//    supported range (docs/reliability.md; the velocity interface likewise);
//  * a profile is finite and valid (limits at dense samples and at the velocity
//    extrema, end state within core/tolerance.hpp; beyond the supported range as
//    at_time evaluates it, fuzz_check.hpp), the same with and without the
//    duration set, and the duration set is well-formed with t_min = the optimum;
//  * the velocity interface has at most 3 phases after the brake, and the critical
//    length is the displacement of its profile.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "fuzz_input.hpp"

namespace softmotion::fuzz {
namespace {

void position_interface(const AxisProblem& p) {
  const std::string in = "solve_min_time\n" + row(p);
  decoded(in);
  const Validation v = validate(p);
  Profile with_set, alone;
  DurationSet ds;
  const Result r = solve_min_time(p, with_set, &ds);
  const Result r0 = solve_min_time(p, alone);
  if (!v.ok()) {
    if (r != v.code || r0 != v.code) {
      finding(std::string("validate() says ") + to_string(v.code) + ", solve_min_time " + to_string(r) + " / " +
                  to_string(r0),
              in);
    }
    const std::string m = message_problem(v);
    if (!m.empty()) finding(m, in);
    return;
  }
  // Beyond the supported range the contract is a valid profile or a clear code:
  // the enumeration (with the set) and the closed form (without) may each give
  // either, and time-optimality is not promised out there. A forward-only axis's
  // target a hair behind it is such a case: with v_max = 1e12 the velocity
  // tolerance is 1 m/s, within which a profile may step back 1e-6 (fuzzing).
  const bool in_range = in_supported_range(p, std::fmax(with_set.duration(), alone.duration()));
  auto clear_code = [&p](Result x) {
    return x == Result::ErrorOutOfRange || (x == Result::ErrorPositionUnreachable && p.limits.min_velocity == 0) ||
           (x == Result::ErrorTargetUnreachable && keeps_acceleration_sign(p));
  };
  if (!in_range && r != r0 && (clear_code(r) || clear_code(r0))) {
    if (r == Result::Finished) {
      const std::string e = profile_problem(with_set, p);
      if (!e.empty()) finding("profile (with duration set): " + e, in);
    }
    if (r0 == Result::Finished) {
      const std::string e = profile_problem(alone, p);
      if (!e.empty()) finding("profile: " + e, in);
    }
    return;
  }
  if (r != r0) finding(std::string("with the duration set ") + to_string(r) + ", without " + to_string(r0), in);
  if (r == Result::ErrorPositionUnreachable) {
    if (p.limits.min_velocity != 0) finding("error_position_unreachable on an axis that may move backwards", in);
    return;
  }
  if (r == Result::ErrorOutOfRange && out_of_range_allowed(p)) return;
  if (r == Result::ErrorTargetUnreachable && keeps_acceleration_sign(p)) return;
  if (r != Result::Finished) finding(std::string("valid input answered with ") + to_string(r), in);
  std::string e = profile_problem(with_set, p);
  if (!e.empty()) finding("profile (with duration set): " + e, in);
  e = profile_problem(alone, p);
  if (!e.empty()) finding("profile: " + e, in);
  if (in_range && !close(alone.duration(), with_set.duration())) {
    finding("optimum " + number(alone.duration()) + " without the duration set, " + number(with_set.duration()) +
                " with it",
            in);
  }
  e = duration_set_problem(ds, with_set.duration());
  if (!e.empty()) finding("duration set: " + e, in);
}

void velocity_interface(const AxisProblem& p0) {
  AxisProblem p = p0;
  p.target.position = p.current.position;  // free: validation sees a trivially valid one
  const std::string in = "solve_velocity\n" + row(p);
  decoded(in);
  const Validation v = validate(p);
  Profile prof;
  DurationSet ds;
  const Result r = solve_velocity(p.current, p.target.velocity, p.target.acceleration, p.limits, prof, &ds);
  double L = 0;
  const Result rl = critical_length(p.current, p.target.velocity, p.target.acceleration, p.limits, L);
  if (!v.ok()) {
    if (r != v.code || rl != v.code) {
      finding(std::string("validate() says ") + to_string(v.code) + ", solve_velocity " + to_string(r) +
                  ", critical_length " + to_string(rl),
              in);
    }
    const std::string m = message_problem(v);
    if (!m.empty()) finding(m, in);
    return;
  }
  if (r == Result::ErrorOutOfRange && rl == r && velocity_out_of_range_allowed(p)) return;
  if (r != Result::Finished || rl != Result::Finished) {
    finding(std::string("valid input: solve_velocity ") + to_string(r) + ", critical_length " + to_string(rl), in);
  }
  std::string e = profile_problem(prof, p, false);
  if (!e.empty()) finding("profile: " + e, in);
  if (prof.phase_count() - prof.brake_phase_count() > 3) {
    finding(std::to_string(prof.phase_count() - prof.brake_phase_count()) + " phases after the brake (at most 3)", in);
  }
  e = duration_set_problem(ds, prof.duration());
  if (!e.empty()) finding("duration set: " + e, in);
  // The critical length is the displacement of the velocity-interface motion
  // (beyond the supported range as the stored states give it, as own_arithmetic_problem).
  const double moved = (in_supported_range(p, prof.duration(), false) ? testing::integrate_independently(prof).position
                                                                       : prof.end_state().position) -
                       p.current.position;
  // The displacement is a difference of everything travelled (rounding kTravelRelative
  // of the path, of the velocity change times the duration, and of every jerk ramp's
  // acceleration change times half the duration's square: reference.cpp and
  // docs/reliability.md). The last term is the one the long-double reading needs: a
  // ramp from a = 158 to a_min = -1.05e-3 leaves 2.5e-14 of acceleration rounding in
  // the stored states, which a hold of 1508 s turns into 2.8e-8 of position.
  const Travel tr = travel(prof);
  double accel_change = 0;
  for (int k = 0; k < prof.phase_count(); ++k) accel_change += std::fabs(prof.phase(k).jerk) * prof.phase(k).duration;
  const double T = prof.duration();
  const double tol = tolerance::scaled(tolerance::kPosition, std::fabs(p.current.position) + std::fabs(L)) +
                     tolerance::kTravelRelative * (tr.path + tr.velocity * T + 0.5 * accel_change * T * T);
  if (!std::isfinite(L) || std::fabs(moved - L) > tol) {
    finding("critical_length = " + number(L) + " but the profile moves " + number(moved), in);
  }
}

}  // namespace
}  // namespace softmotion::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softmotion::fuzz;
  Bytes b(data, size);
  const Header h = read_header(b);
  const std::uint8_t mode = h.mode;
  const Options& o = h.options;
  const softmotion::AxisProblem p = axis_problem(b, o);
  if ((mode & 2) != 0) {
    velocity_interface(p);
  } else {
    position_interface(p);
  }
  return 0;
}
