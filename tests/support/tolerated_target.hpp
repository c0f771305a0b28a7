// softmotion tests — the exact duration sets of targets the position tolerance
// accepts, shared by the fuzz harnesses' step-2 check (fuzz_check.hpp) and the
// synchronisation checker (sync_check.hpp).
//
// A duration set is exact for the target itself; step 2 answers within the end
// tolerances. Where the two disagree, the library's step 1 (checked by fuzz_step1)
// saying that an exact motion to a target the tolerances accept exists makes the set
// conservative there, not wrong.
#pragma once

#include <cmath>

#include "softmotion/core/tolerance.hpp"
#include "softmotion/profile/duration_set.hpp"
#include "softmotion/profile/profile.hpp"
#include "softmotion/solver/solver.hpp"

namespace softmotion::testing {

/// True when `accept(set)` holds for the exact duration set of p's target position
/// moved by (1 - 1e-6)·tol_p down or up, tol_p = kPosition·max(1, |p0|, |pf|) (the
/// solver's end tolerance), tried in that order; a moved problem that is invalid or
/// that step 1 does not solve is skipped.
template <class Accept>
bool some_tolerated_target_set(const AxisProblem& p, Accept accept) {
  const double pscale = std::fmax(std::fabs(p.current.position), std::fabs(p.target.position));
  const double shift = (1 - 1e-6) * tolerance::scaled(tolerance::kPosition, pscale);
  for (const double sign : {-1.0, 1.0}) {
    AxisProblem q = p;
    q.target.position += sign * shift;
    if (!validate(q).ok()) continue;
    Profile opt;
    DurationSet ds;
    if (solve_min_time(q, opt, &ds) == Result::Finished && accept(ds)) return true;
  }
  return false;
}

}  // namespace softmotion::testing
