// softmotion — one axis validated and solved in one pass: the N-axis
// calculation's lane for a single axis (include/softmotion/sync/synchronizer.hpp).
//
// A single-axis call is the commonest a controller makes, and for it the general
// path's work (validating the whole input, then each axis again through its
// AxisProblem, the duration-set bookkeeping of several axes) cost as much as the
// closed form it wraps. Here every check that the general path would make runs
// once, as one pass of comparisons for the common case; whatever that pass does
// not plainly accept goes back to the general path, which names the field.
#include "brake.hpp"
#include "rest_to_rest.hpp"
#include "softmotion/solver/solver.hpp"
#include "validate_internal.hpp"
#include "velocity_step2.hpp"

namespace softmotion::detail {

Result solve_lone_axis(const AxisProblem& p, bool velocity, Profile& profile, PreparedAxis& keep) noexcept {
  const State& s = p.current;
  const State& f = p.target;
  // A target at rest and a start at rest lie inside any valid limits (validate()'s
  // last two checks pass without computing anything).
  const bool target_at_rest = f.velocity == 0 && f.acceleration == 0;
  const bool start_at_rest = s.velocity == 0 && s.acceleration == 0;
  if (!velocity && start_at_rest && target_at_rest) {
    // rest_to_rest_lane answers only inside the supported range, whose bounds on
    // the limits and positions imply everything validate() asks of such a problem.
    keep.ready = false;  // as solve_min_time_keep leaves it on this lane
    Result r = Result::Finished;
    if (rest_to_rest_lane(p, profile, r)) return r;
  }
  if (!states_plainly_valid(s, f) || !limits_plainly_valid(p.limits)) return Result::Working;
  if (!target_at_rest && !check_target_kinematics(f.velocity, f.acceleration, p.limits, 0).ok()) return Result::Working;
  const AxisLimits& L = p.limits;
  const bool inside = start_at_rest || in_admissible_set(s.velocity, s.acceleration, lim_of(L), Tolerances{});
  // (check_brake_range accepts every start inside the limits without computing.)
  if (!inside && !check_brake_range(s, L, 0).ok()) return Result::Working;
  if (velocity) {
    return inside ? velocity_from_inside(s, f.velocity, f.acceleration, L, profile)
                  : solve_velocity_prevalidated(s, f.velocity, f.acceleration, L, profile, nullptr);
  }
  return solve_min_time_keep(p, profile, nullptr, keep);
}

}  // namespace softmotion::detail
