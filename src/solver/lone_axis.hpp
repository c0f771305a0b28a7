// softmotion — the one-axis lane's two halves (internal; solve_lone_axis in
// include/softmotion/solver/solver.hpp is their entry).
#pragma once

#include "softmotion/solver/solver.hpp"

namespace softmotion::detail {

/// solve_lone_axis for everything rest_to_rest_lane does not answer (lone_axis.cpp).
/// Out of line, and reached by tail calls, so that the rest-to-rest lane, the
/// commonest call, does not pay for the registers this part saves on entry.
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
Result solve_lone_axis_moving(const AxisProblem& p, bool velocity, Profile& profile, PreparedAxis& keep) noexcept;

/// solve_lone_axis for a position-interface axis at rest at both ends
/// (rest_to_rest.cpp, where the lane inlines): the lane, else solve_lone_axis_moving.
Result solve_lone_rest_to_rest(const AxisProblem& p, Profile& profile, PreparedAxis& keep) noexcept;

}  // namespace softmotion::detail
