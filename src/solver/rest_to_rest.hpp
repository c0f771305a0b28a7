// softmotion — the closed-form rest-to-rest motion as a solver candidate (internal).
#pragma once

#include "problem.hpp"
#include "softmotion/solver/solver.hpp"

namespace softmotion::detail {

/// The time-optimal rest-to-rest motion of `q` (v0 = a0 = vf = af = 0 assumed) in
/// closed form (paper §III-A.2): 7 phases, `end_p`/`duration` filled, `times` too
/// when given. False when the target is behind a forward-only axis.
bool rest_to_rest_candidate(const Problem1& q, Candidate& c, RestToRestTimes* times = nullptr) noexcept;

/// Rest to rest inside the supported range: the paper's closed form (§III-A.2)
/// without the general set-up (tolerances, brake, relative problem), which costs
/// as much as the closed form itself. Safe on unvalidated input: it answers only
/// inside the supported range, whose bounds on the limits and positions imply
/// everything `validate` asks of a problem at rest at both ends. True with
/// `result` (Finished with `profile`, or ErrorPositionUnreachable) when it
/// applies; false: take the general path, which gives the same closed form and
/// checks it beyond the range, or handles a displacement within the position
/// tolerance and a start or target that is not at rest.
bool rest_to_rest_lane(const AxisProblem& problem, Profile& profile, Result& result) noexcept;

}  // namespace softmotion::detail
