// softmotion — the motion after a trajectory's end: its acceleration brought to
// zero within the limits (docs/online.md "After the end").
//
// An end state inside the admissible set S of docs/math/brake.md (a holdable one)
// needs one jerk ramp; one doomed to cross a velocity limit (v + a²/(2j) > v_max with
// a > 0, or the mirror) needs the brake into S, in its corner variant, which ends on
// that limit at a = 0 rather than dipping below it. The peak v + a²/(2j) on the way
// is the state's own: no jerk-limited motion from it stays lower.
#include <cmath>

#include "brake.hpp"
#include "softmotion/solver/solver.hpp"

namespace softmotion {

Result settle_acceleration(const State& end, const AxisLimits& limits, Profile& profile) noexcept {
  for (const double x : {end.position, end.velocity, end.acceleration}) {
    if (!std::isfinite(x)) return Result::ErrorNotFinite;
    if (std::fabs(x) > tolerance::kMaxMagnitude) return Result::ErrorOutOfRange;
  }
  const Validation valid = validate(limits);
  if (!valid.ok()) return valid.code;
  const detail::Lim l = detail::lim_of(limits);
  profile.reset(end);
  bool braked = true;
  // A state `holdable` accepts (within tolerance::kLimit, as Trajectory::end_state_holdable
  // says) only ramps, even where the solver's stricter test would brake: the ramp ends
  // within that tolerance of the limit.
  if (!holdable(end, limits)) {
    const detail::Tolerances tol = detail::make_tolerances(detail::with_limits(limits), end.position);
    detail::Brake brake;
    braked = detail::compute_brake(end.velocity, end.acceleration, l, tol, brake, detail::BrakeKind::Corner);
    if (braked) {
      profile.append(brake.t, brake.jerk, brake.n);
      profile.set_brake_phase_count(profile.phase_count());
    }
  }
  // Inside S (at once, or after a brake that ends off the corner): the ramp to a = 0,
  // which integrate() ends at exactly 0, so that the constant velocity after it does
  // not drift.
  const double a = profile.end_state().acceleration;
  if (a != 0) profile.append(std::fabs(a) / l.j, a > 0 ? -l.j : l.j);
  return braked ? Result::Finished : Result::ErrorNoSolution;
}

}  // namespace softmotion
