// softmotion — slowing velocity motion for step 2 (internal).
#pragma once

#include "problem.hpp"

namespace softmotion::detail {

/// A profile of duration T reaching the target with a cruise at a level between
/// the cruise levels of the nearest (`lo`) and farthest (`hi`) extremal profiles of
/// duration T. False when that shape cannot reach the target at T.
bool slow_cruise(const Problem1& q, double T, const Candidate& lo, const Candidate& hi, const Tolerances& tol,
                 Candidate& out) noexcept;

/// The same shape with no extremal profiles computed first: the level found by
/// Newton's method from D / T inside [v_min, v_max] (unique where the cruise time
/// is >= 0), or, when that is undecided and `bracket_fallback` is set, by the
/// search bracketed by v_min and v_max themselves (true only when both levels fit
/// in T and their displacements bracket the target). The cheap first try of step
/// 2 and of the duration-set gap test; when it says false, nothing is decided and
/// the caller takes the full route.
bool slow_cruise_within_limits(const Problem1& q, double T, const Tolerances& tol, Candidate& out,
                               bool bracket_fallback = true) noexcept;

}  // namespace softmotion::detail
