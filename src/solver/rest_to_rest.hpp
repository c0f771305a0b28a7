// softmotion — the closed-form rest-to-rest motion as a solver candidate (internal).
#pragma once

#include "problem.hpp"
#include "softmotion/solver/solver.hpp"

namespace softmotion::detail {

/// The time-optimal rest-to-rest motion of `q` (v0 = a0 = vf = af = 0 assumed) in
/// closed form (paper §III-A.2): 7 phases, `end_p`/`duration` filled, `times` too
/// when given. False when the target is behind a forward-only axis.
bool rest_to_rest_candidate(const Problem1& q, Candidate& c, RestToRestTimes* times = nullptr) noexcept;

}  // namespace softmotion::detail
