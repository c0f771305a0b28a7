// softmotion — one axis validated and solved in one pass: the N-axis
// calculation's lane for a single axis (include/softmotion/sync/synchronizer.hpp).
//
// A single-axis call is the commonest a controller makes, and for it the general
// path's work (validating the whole input, then each axis again through its
// AxisProblem, the duration-set bookkeeping of several axes) cost as much as the
// closed form it wraps. Here every check that the general path would make runs
// once, as one pass of comparisons for the common case; whatever that pass does
// not plainly accept goes back to the general path, which names the field.
#include <cmath>

#include "brake.hpp"
#include "families.hpp"
#include "lone_axis.hpp"
#include "profile_writer.hpp"
#include "rest_to_rest.hpp"
#include "softmotion/solver/solver.hpp"
#include "validate_internal.hpp"
#include "velocity_step2.hpp"

namespace softmotion::detail {

namespace {

/// Profile::append of the pulse's phases, whose jerks are ±j, 0 and ∓j: the same
/// integrate() arithmetic, with j/6 divided once instead of once per phase (negation
/// is exact, so -(j/6) = (-j)/6), and the hold's without its terms that are exact
/// zeros (t·0 added to a finite value leaves it as it is, up to the sign of a zero),
/// which were on the chain of dependent additions that the calculation's time is.
/// The same states as append's (tests/unit/test_solver.cpp compares them).
inline void write_pulse(const State& start, const Pulse& pulse, double j, Profile& profile) noexcept {
  profile.reset(start);
  const double j6 = j / 6.0, j2 = 0.5 * j;
  State s = start;
  double t = 0;
  int n = 0;
  const auto ramp = [&](double d, double jk) {
    if (!(d > 0.0)) return;
    const double jk6 = jk > 0 ? j6 : -j6, jk2 = jk > 0 ? j2 : -j2;  // jk is ±j
    s = State{s.position + d * (s.velocity + d * (0.5 * s.acceleration + d * jk6)),
              s.velocity + d * (s.acceleration + d * jk2), accumulate_acceleration(s.acceleration, d, jk)};
    t += d;
    n = ProfileWriter::put(profile, n, d, jk, s, t);
  };
  ramp(pulse.t[0], pulse.jerk[0]);
  if (const double d = pulse.t[1]; d > 0.0) {
    s = State{s.position + d * (s.velocity + d * (0.5 * s.acceleration)), s.velocity + d * s.acceleration,
              s.acceleration};
    t += d;
    n = ProfileWriter::put(profile, n, d, 0.0, s, t);
  }
  ramp(pulse.t[2], pulse.jerk[2]);
  ProfileWriter::set_count(profile, n);
}

/// The time-optimal velocity-interface profile of a validated problem whose limits
/// lie inside the supported range (limits_in_supported_range) and whose start lies
/// in the admissible set without tolerances (no brake): the answer of
/// solve_velocity_prevalidated without its general set-up. Here rather than in
/// velocity_interface.cpp so that it inlines into the lane.
inline Result velocity_from_inside(const State& current, double vf, double af, const AxisLimits& L,
                                   Profile& profile) noexcept {
  // velocity_min_time for a start in the admissible set without tolerances: no
  // brake (compute_brake would return none), so the set-up reduces to the limits,
  // and only the travel is range-tested (check_velocity_beyond_range).
  Pulse pulse;
  velocity_pulse_shape(current.acceleration, current.velocity, af, vf, L.max_acceleration, L.min_acceleration,
                       L.max_jerk, pulse, ramp_tolerance(L.max_velocity, L.min_velocity));
  write_pulse(current, pulse, L.max_jerk, profile);
  // Of beyond_supported_range's terms only these can be true here: the limits are
  // inside the supported range, the start inside the limits, there is no brake,
  // and the target position is the start's.
  // braking_travel <= 1e4 is v0²/(2 A0) + vf²/(2 Af) <= 1e4, here multiplied out to
  // spare its two divisions; the margin of 1e-12 keeps this side of the bound
  // whatever the rounding, so the lane never skips a check the general path makes.
  const double v0 = current.velocity;
  const double stop0 = if_greater(v0, 0.0, -L.min_acceleration, L.max_acceleration);
  const double startf = if_greater(vf, 0.0, L.max_acceleration, -L.min_acceleration);
  if (profile.duration() <= 1e4 && v0 * v0 * startf + vf * vf * stop0 <= (2e4 * (1 - 1e-12)) * stop0 * startf &&
      std::fabs(current.position) <= 1e6) {
    return Result::Finished;
  }
  VelocityPrepared vp;  // beyond the range: the full check, on the full set-up
  const Result r = prepare_velocity(current, vf, af, L, vp, true);
  return r == Result::Finished ? check_velocity_beyond_range(current, vp, r, profile) : r;
}

}  // namespace

Result solve_lone_axis_moving(const AxisProblem& p, bool velocity, Profile& profile, PreparedAxis& keep) noexcept {
  const State& s = p.current;
  const State& f = p.target;
  // A target at rest and a start at rest lie inside any valid limits (validate()'s
  // last two checks pass without computing anything).
  const bool target_at_rest = f.velocity == 0 && f.acceleration == 0;
  const bool start_at_rest = s.velocity == 0 && s.acceleration == 0;
  const AxisLimits& L = p.limits;
  // A velocity axis takes the lane only with its limits inside the supported range,
  // which implies limits_plainly_valid and is what velocity_from_inside's range test
  // would ask of them again.
  const bool limits_ok = velocity ? limits_in_supported_range(L.max_velocity, L.min_velocity, L.max_acceleration,
                                                              L.min_acceleration, L.max_jerk)
                                  : limits_plainly_valid(L);
  if (!limits_ok || !states_plainly_valid(s, f)) return Result::Working;
  if (!target_at_rest && !target_kinematics_ok(f.velocity, f.acceleration, L, p.require_holdable_target)) {
    return Result::Working;
  }
  const bool inside = start_at_rest || in_admissible_set(s.velocity, s.acceleration, lim_of(L), Tolerances{});
  // (check_brake_range accepts every start inside the limits without computing.)
  if (!inside && !check_brake_range(s, L, 0).ok()) return Result::Working;
  if (velocity) {
    return inside ? velocity_from_inside(s, f.velocity, f.acceleration, L, profile)
                  : solve_velocity_prevalidated(s, f.velocity, f.acceleration, L, profile, nullptr);
  }
  return solve_min_time_keep(p, profile, nullptr, keep);
}

Result solve_lone_axis(const AxisProblem& p, bool velocity, Profile& profile, PreparedAxis& keep) noexcept {
  // Both ways out are tail calls, so that neither pays for the other's register saves.
  const State& s = p.current;
  const State& f = p.target;
  if (!velocity && s.velocity == 0 && s.acceleration == 0 && f.velocity == 0 && f.acceleration == 0) {
    return solve_lone_rest_to_rest(p, profile, keep);
  }
  return solve_lone_axis_moving(p, velocity, profile, keep);
}

}  // namespace softmotion::detail
