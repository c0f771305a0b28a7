// softmotion — velocity interface and critical length (ALGORITHM.md §3, §4.3;
// paper §III-A.4 and §IV-B, the joystick mode).
#include <cmath>

#include "families.hpp"
#include "prepared.hpp"
#include "softmotion/solver/solver.hpp"
#include "validate_internal.hpp"
#include "velocity_step2.hpp"

namespace softmotion {

namespace detail {

Result prepare_velocity(const State& current, double vf, double af, const AxisLimits& L, VelocityPrepared& out,
                        bool validated) noexcept {
  if (!validated) {
    Validation v = check_state(current, Field::CurrentPosition, -1);
    if (v.ok()) v = check_value(vf, Field::TargetVelocity, -1);
    if (v.ok()) v = check_value(af, Field::TargetAcceleration, -1);
    if (v.ok()) v = validate(L, -1);
    if (v.ok()) v = check_target_kinematics(vf, af, L, -1);
    if (v.ok()) v = check_brake_range(current, L, -1);
    if (v.ok()) v = check_arrival_from(current, vf, af, L, -1);
    if (!v.ok()) return v.code;
  }
  const Lim lim = lim_of(L);
  Problem1& q = out.q;
  q = with_limits(L);
  out.tol = make_tolerances(q, std::fabs(current.position));
  widen_for_start(out.tol, current.velocity, current.acceleration, q.j);
  if (!compute_brake(current.velocity, current.acceleration, lim, out.tol, out.brake)) {
    return brake_failure(q, current, current.position, vf, out.brake);
  }
  // A start inside the limits but doomed to leave them, whose target a motion that
  // keeps the sign of its acceleration reaches first: no brake, so that the motion
  // stays within the limits (docs/math/reachability.md §3).
  if (out.brake.n > 0 && doomed_start_arrives(current, vf, af, L)) {
    out.brake = Brake{};
    out.brake.v0 = out.brake.v = current.velocity;
    out.brake.a0 = out.brake.a = current.acceleration;
  }
  q.D = 0;
  q.vf = vf;
  q.af = af;
  widen_for_target(out.tol, vf, af, q.j);  // (after the brake, which concerns the start alone)
  q.v0 = out.brake.v;
  q.a0 = out.brake.a;
  if (out.brake.n == 0) return Result::Finished;
  // Outside the limits: the brake to the corner (the limit with zero acceleration)
  // may give the shorter whole motion (it continues at the limit without a dip).
  Brake corner;
  if (!compute_brake(current.velocity, current.acceleration, lim, out.tol, corner, BrakeKind::Corner) ||
      corner.duration == out.brake.duration || std::fabs(corner.p) > tolerance::kMaxMagnitude) {
    return Result::Finished;
  }
  Pulse p1, p2;
  velocity_pulse(out.brake.a, out.brake.v, af, vf, q.a_max, q.a_min, q.j, p1, ramp_tolerance(q.v_max, q.v_min));
  velocity_pulse(corner.a, corner.v, af, vf, q.a_max, q.a_min, q.j, p2, ramp_tolerance(q.v_max, q.v_min));
  if (corner.duration + p2.duration < out.brake.duration + p1.duration) {
    out.brake = corner;
    q.v0 = corner.v;
    q.a0 = corner.a;
  }
  return Result::Finished;
}

Result check_velocity_beyond_range(const State& start, const VelocityPrepared& vp, Result r,
                                   const Profile& profile) noexcept {
  if (r != Result::Finished) return r;
  // The range test first, on the problem as check_beyond_range sees it (the target
  // position is the start's: only the travel counts), without building the
  // Prepared it needs only beyond the range.
  Problem1 q = vp.q;
  q.D = -vp.brake.p;
  if (!beyond_supported_range(q, start, start.position + vp.brake.p + q.D, vp.brake.p, vp.brake.duration,
                              profile.duration())) {
    return r;
  }
  Prepared pr;
  pr.start = start;
  pr.brake = vp.brake;
  pr.q = vp.q;
  pr.q.D = -vp.brake.p;  // the target position is the start's: only the travel counts
  pr.lim = Lim{vp.q.v_max, vp.q.v_min, vp.q.a_max, vp.q.a_min, vp.q.j};
  pr.tol = vp.tol;
  return check_beyond_range(pr, r, profile, false);
}

void build_velocity_profile(const State& start, const Brake& brake, const Candidate& c, Profile& profile) noexcept {
  profile.reset(start);
  profile.append(brake.t, brake.jerk, brake.n);
  profile.set_brake_phase_count(profile.phase_count());
  profile.append(c.t, c.jerk, c.n);
}

}  // namespace detail

namespace detail {
namespace {
Result velocity_min_time(const State& current, double target_velocity, double target_acceleration,
                         const AxisLimits& limits, Profile& profile, DurationSet* durations, bool validated) noexcept {
  detail::VelocityPrepared vp;
  const Result r = detail::prepare_velocity(current, target_velocity, target_acceleration, limits, vp, validated);
  if (r != Result::Finished) return r;
  const detail::Problem1& q = vp.q;
  detail::Pulse pulse;
  detail::velocity_pulse(q.a0, q.v0, q.af, q.vf, q.a_max, q.a_min, q.j, pulse, detail::ramp_tolerance(q.v_max, q.v_min));
  detail::Candidate c;
  c.n = 0;
  c.family = detail::Family::Velocity;
  for (int i = 0; i < 3; ++i) c.push(pulse.t[i], pulse.jerk[i]);
  detail::build_velocity_profile(current, vp.brake, c, profile);
  if (durations) {
    detail::velocity_durations(q, vp.tol, pulse.duration, *durations);
    *durations = durations->shifted(vp.brake.duration);
    durations->t_min = profile.duration();  // exactly the returned profile's duration
    detail::settle_duration_set(*durations);
  }
  return check_velocity_beyond_range(current, vp, Result::Finished, profile);
}
}  // namespace

Result solve_velocity_prevalidated(const State& current, double target_velocity, double target_acceleration,
                                   const AxisLimits& limits, Profile& profile, DurationSet* durations) noexcept {
  return velocity_min_time(current, target_velocity, target_acceleration, limits, profile, durations, true);
}
}  // namespace detail

Result solve_velocity(const State& current, double target_velocity, double target_acceleration,
                      const AxisLimits& limits, Profile& profile, DurationSet* durations) noexcept {
  return detail::velocity_min_time(current, target_velocity, target_acceleration, limits, profile, durations, false);
}

Result critical_length(const State& current, double target_velocity, double target_acceleration,
                       const AxisLimits& limits, double& length) noexcept {
  // The displacement of the velocity-interface profile as it is stored (the same
  // answer as brake + pulse displacement, but also where a start far outside the
  // limits makes the two sums round differently: fuzzing).
  Profile profile;
  const Result r = detail::velocity_min_time(current, target_velocity, target_acceleration, limits, profile, nullptr,
                                             false);
  if (r != Result::Finished) return r;
  length = profile.end_state().position - current.position;
  return Result::Finished;
}

}  // namespace softmotion
