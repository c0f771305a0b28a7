// softmotion — shared set-up of a one-axis problem: validation, brake, relative problem.
#pragma once

#include <new>
#include <type_traits>

#include "brake.hpp"
#include "families.hpp"
#include "softmotion/core/result.hpp"
#include "softmotion/solver/solver.hpp"

namespace softmotion::detail {

/// Counters the tests read to check how often the fall-backs fire. Thread-local,
/// so the hot path pays no synchronisation.
struct SolverStats {
  long long safety_net = 0;      // step 1 found no closed-form candidate
  long long blend = 0;           // step 2 used the blend of two extremals
  long long slow_cruise = 0;     // step 2 used the slowing velocity motion
  long long merged_blocked = 0;  // more than DurationSet::kMaxBlocked blocked intervals
  long long isolated_points = 0; // an isolated feasible duration was dropped
};
SolverStats& stats() noexcept;

/// Fixed-duration feasibility is decided at rounding level (this fraction of the
/// end-position tolerance), not at the tolerance itself: otherwise durations a
/// little shorter than the minimum of a tiny motion would pass, because the
/// reachable-position interval closes slowly there.
inline constexpr double kStrictPosition = 1e-5;

/// The band within which fixed-duration feasibility at T accepts a target beyond the
/// reachable positions: kStrictPosition of the position tolerance, but never more
/// than 1e-13 (450 ulps) of the distance scale a motion of T can cover,
/// v_s T + a_s T² (v_s, a_s the larger velocity and acceleration limits; the
/// rounding of an extremal's end position is a few ulps of that). A motion smaller
/// than the band itself otherwise passed durations far shorter than its exact
/// optimum (fuzzing: the pulse alone from a0 = -3.9e-6 at rest ends 4e-15 from
/// D = 0 in 9.3e-5 s, where the exact optimum takes 1.7e-4 s; the duration set
/// rightly starts there).
[[nodiscard]] inline double strict_position(const Problem1& q, const Tolerances& tol, double T) noexcept {
  const double vs = q.v_max > -q.v_min ? q.v_max : -q.v_min;
  const double as = q.a_max > -q.a_min ? q.a_max : -q.a_min;
  const double band = kStrictPosition * tol.p, travel = 1e-13 * T * (vs + T * as);
  return travel < band ? travel : band;
}

/// A validated problem after the brake pre-profile.
struct Prepared {
  State start;     // original start state
  Brake brake;     // brake pre-profile (possibly empty)
  Problem1 q;      // relative problem from the post-brake state
  Lim lim;
  Tolerances tol;
  // True once prepare() found the problem itself inside the supported range, so
  // that beyond_supported_range(*this, T) tests the duration alone: every Finished
  // answer asks it (step 2 once per duration tried), and the full test costs two
  // divisions and twenty comparisons. False (the default) means "not known".
  bool inside_range = false;
};

static_assert(sizeof(Prepared) <= PreparedAxis::kBytes && alignof(Prepared) <= alignof(double) &&
                  std::is_trivially_destructible_v<Prepared> && std::is_trivially_copyable_v<Prepared>,
              "PreparedAxis must hold a Prepared");

/// The set-up kept in a PreparedAxis (include/softmotion/detail/prepared_axis.hpp).
inline Prepared& kept(PreparedAxis& storage) noexcept {
  return *std::launder(reinterpret_cast<Prepared*>(storage.bytes));
}
inline const Prepared& kept(const PreparedAxis& storage) noexcept {
  return *std::launder(reinterpret_cast<const Prepared*>(storage.bytes));
}

/// Validate (unless the caller already did: `validated`) and set up. Returns
/// Finished or an input error / ErrorNoSolution.
Result prepare(const AxisProblem& problem, Prepared& out, bool validated = false) noexcept;

/// True when `profile` ends at the problem's target within the tolerances, allowing
/// tolerance::kTravelRelative of the distance and velocity change it travels. The
/// fall-backs (safety net, blend) are not built from validated candidates: they
/// call this before returning a profile.
/// `extra_travel` adds to the distance (a blend inherits the rounding of the two
/// extremal profiles it combines, which may travel far more than the blend itself).
/// `check_position` false: the velocity interface, whose end position is free.
bool reaches_target(const Prepared& pr, const Profile& profile, double extra_travel = 0,
                    bool check_position = true) noexcept;

/// The code for a fall-back that cannot reach the target within the tolerances:
/// ErrorOutOfRange when the problem or the motion (`duration` [s], 0 if unknown)
/// lies beyond the supported range of ALGORITHM.md §8 (a limitation of double
/// precision), ErrorNoSolution inside it (a bug).
Result fallback_failure(const Prepared& pr, double duration) noexcept;

/// True when the problem or a motion of `duration` [s] lies beyond the supported
/// range of ALGORITHM.md §8.
bool beyond_supported_range(const Prepared& pr, double duration) noexcept;
/// The same from the parts of a Prepared (q after the brake of displacement
/// `brake_p` and duration `brake_duration` [s]), for the velocity interface.
bool beyond_supported_range(const Problem1& q, const State& start, double target_position, double brake_p,
                            double brake_duration, double duration) noexcept;
/// The same for a position target: also true when the start itself must travel
/// more than 1e4 (start_travels_beyond).
bool beyond_supported_range_for_position(const Problem1& q, const State& start, double target_position,
                                         double brake_p, double brake_duration, double duration) noexcept;

/// True when a start of velocity `v` and acceleration `a` [with jerk limit `j` and
/// acceleration limits `a_max`, `a_min`] must travel more than `limit` whatever
/// its target: to turn, with the jerk at its limit against it and no acceleration
/// limit, or to stop at the acceleration limit from the velocity it heads for,
/// v + a|a|/(2j). Lower bounds on what any motion from it covers (the supported
/// range asks ≤ 1e4).
bool start_travels_beyond(double v, double a, double j, double a_max, double a_min, double limit) noexcept;

/// The code for a start that compute_brake could not bring into the admissible set
/// (the limits of q, the failed brake b): ErrorOutOfRange beyond the supported
/// range, ErrorNoSolution (a bug) inside it. For the velocity interface pass the
/// start position as the target. The target velocity is passed apart: callers
/// compute the brake before they fill q's target.
Result brake_failure(const Problem1& q, const State& start, double target_position, double target_velocity,
                     const Brake& b) noexcept;

/// The last word on a Finished answer beyond the supported range: there the closed
/// forms' candidates, checked in their own relative arithmetic, may differ from the
/// profile's stored states (fuzzing: a start at 2.4e8 against v_min = -1 ended 1e6
/// off its target), so the stored states are checked and ErrorOutOfRange replaces
/// a profile that misses it or breaks a limit. Inside the range `r` passes
/// unchanged (no cost).
Result check_beyond_range(const Prepared& pr, Result r, const Profile& profile, bool check_position = true) noexcept;

/// After a set has been shifted by the brake and its t_min set to the returned
/// profile's duration (which may differ from brake + extremal by an ulp): keep
/// the invariant t_min <= blocked[0].lo < blocked[0].hi <= blocked[1].lo ...,
/// dropping intervals that the shift left empty or before t_min (fuzzing: an
/// interval (t, t) and one ending 1e-9 before t_min).
void settle_duration_set(DurationSet& ds) noexcept;

/// Write `nb` blocked intervals (in order) into `ds`. Past DurationSet::kMaxBlocked
/// (never seen, docs/math/duration_sets.md) the last ones merge into one, feasible
/// gaps between them included, which keeps contains() conservative.
void store_blocked(DurationSet& ds, Interval* blocked, int nb) noexcept;

/// Profile = brake phases followed by the candidate's phases.
void build_profile(const Prepared& pr, const Candidate& c, Profile& profile) noexcept;

/// Reachable end positions at duration T (after the brake): the extremal
/// candidates of smallest and largest displacement. False when no valid profile
/// of that duration reaches the target velocity and acceleration.
bool reachable_range(const Prepared& pr, double T, Candidate& lo, Candidate& hi) noexcept;

/// The state held for T with zero jerk, when that alone ends at the target within
/// the tolerances (a start already at its target, or within rounding of it: a
/// short T must not need the pulses of a real motion, which a start holding
/// a = 5e-5 cannot fit into 2e-5 s; fuzzing).
bool hold_for(const Problem1& q, double T, const Tolerances& tol, Candidate& c) noexcept;

/// A motion waited at its end at rest: a start at rest (no brake) holds first, then
/// step 1's optimum; otherwise a target at rest (v_f = a_f = 0) is reached by the
/// optimum and held for the rest of T (after the brake), when that still ends at
/// the target within the tolerances. Writes the profile (brake included); false
/// when neither end is at rest.
bool wait_at_rest(const Prepared& pr, double T, Profile& profile) noexcept;

/// True when a valid profile of duration T (after the brake) reaches the target.
bool feasible_after_brake(const Prepared& pr, double T) noexcept;

/// True when the duration set step 1 builds (fill_duration_set: each gap between
/// breakpoints decided by its midpoint) contains T (after the brake): T is a
/// breakpoint or lies in a feasible gap. Enumerates every extremal; for step 2's
/// rare refusals only.
bool duration_set_contains_after_brake(const Prepared& pr, double T) noexcept;

/// Step 1 after the brake: every valid extremal candidate, sorted by duration,
/// near-duplicates removed. Returns the count (0: no closed-form candidate).
/// `best_only`: only the shortest candidate is wanted; it is left alone in the list.
int sorted_candidates(const Prepared& pr, CandidateList& list, Types types = Types::Both,
                      bool best_only = false) noexcept;

/// Step 1's optimum after the brake: the shortest candidate (list.c[0]) of the type
/// the critical length selects, of both when that finds none (rounding at the type
/// boundary). Returns the count (0: no closed-form candidate).
inline int optimum_candidates(const Prepared& pr, CandidateList& list) noexcept {
  const Types types = optimal_type(pr.q, pr.tol);
  if (sorted_candidates(pr, list, types, true) == 0 && types != Types::Both) {
    return sorted_candidates(pr, list, Types::Both, true);
  }
  return list.n;
}

/// Step 1 on a prepared problem: the time-optimal profile (brake included) and, when
/// `durations` is given, its duration set; the answer of solve_min_time.
Result min_time_prepared(const Prepared& pr, Profile& profile, DurationSet* durations) noexcept;

/// Step 2 after the brake, T >= 0. Writes the profile (brake included).
/// `cheap_only`: answer Working, without computing the extremal profiles of
/// duration T, when neither a closed form nor the slowing velocity motion within
/// the limits fits (the N-axis layer then decides by the duration set).
Result profile_for_duration(const Prepared& pr, double T, Profile& profile, bool cheap_only = false) noexcept;

}  // namespace softmotion::detail
