// softmotion — the closed-form families of extremal profiles (docs/math/seven_segment.md).
//
// Every time-optimal profile, and every profile that reaches the farthest or
// nearest position for a given duration, belongs to one of these families
// (Pontryagin's principle, docs/math/seven_segment.md §2):
//   * pulse — cruise at v_max or v_min — pulse (the velocity limit is touched);
//   * UDU (+j, -j, +j) or DUD (-j, +j, -j) with optional holds at the
//     acceleration limits (the velocity limit is not touched).
// Each family is solved twice: with the position equation (step 1, the
// durations at which the target position is exactly reached) and with the
// duration equation (fixed T, the reachable positions P_min(T), P_max(T)).
#pragma once

#include "problem.hpp"

namespace softmotion::detail {

/// Time-optimal change of (a, v) from (a_s, v_s) to (a_e, v_e) with the position
/// free (ALGORITHM.md §4.3): jerk s·j, hold at the acceleration limit, -s·j.
struct Pulse {
  double t[3] = {};
  double jerk[3] = {};
  double duration = 0;
  double displacement = 0;  // position change over the pulse
};
/// Always succeeds for accelerations within [a_min, a_max].
///
/// `v_tolerance`: the direct ramp from a_s to a_e is taken when it ends within that
/// of v_e. Where both end accelerations lie on the side opposite to the pulse's
/// direction, the time-optimal change is discontinuous at the ramp: a velocity
/// change the ramp misses by δ > 0 needs a detour through the other sign of
/// acceleration, 4 |a|/j longer however small δ is (docs/math/seven_segment.md §3.1),
/// and a velocity-interface answer within the end tolerance is the ramp (0 keeps the
/// exact pulse, what the closed forms that solve for other unknowns need).
void velocity_pulse(double a_s, double v_s, double a_e, double v_e, double a_max, double a_min, double j,
                    Pulse& out, double v_tolerance = 0) noexcept;
/// velocity_pulse without the displacement (left 0), for callers that integrate the phases anyway.
void velocity_pulse_shape(double a_s, double v_s, double a_e, double v_e, double a_max, double a_min, double j,
                          Pulse& out, double v_tolerance = 0) noexcept;

/// A fixed-duration pulse - cruise - pulse (phases 0-2, 3, 4-6) whose cruise time
/// T - T1 - T2 came out negative, within kNegativeDurationTolerance of the phases:
/// the pulses overlap by that much. Clamped to zero, the cruise made the profile last
/// T + |t_c| (fuzz_sync: 7.7e-8 s at T = 4.1e5 s, off the 1e-6-s grid of a discrete
/// synchronisation). Where the two ramps about the cruise are of opposite jerk, the
/// overlap comes off both, |t_c|/2 each: their meeting point moves from a = 0 to
/// a = -j|t_c|/2 beside it, the profile lasts T, the position reached is the
/// v_c t_c the cruise's formula counted, and the velocity changes by j t_c²/4
/// (second order; is_valid judges the end state). Otherwise the cruise stays
/// clamped. Out of line: only such overlaps pay for it.
void absorb_cruise_overlap(Candidate& c) noexcept;

/// Up to this many valid candidates are kept (10 families, a few roots each).
struct CandidateList {
  static constexpr int kMax = 32;
  Candidate c[kMax];
  int n = 0;
  void add(const Candidate& x) noexcept {
    if (n < kMax) c[n++] = x;
  }
};

/// Which extremal families to search (docs/math/seven_segment.md §4). Every
/// duration boundary needs both; the time-optimal profile alone needs only the
/// type the critical length selects.
enum class Types { Both, Type1, Type2 };

/// How much of one type's step-1 candidates a search needs: all of them (every
/// duration boundary), those shorter than the best found so far (the optimum),
/// or the first valid one (the optimum when only one duration has candidates).
enum class Search { All, Shorter, First };

/// Step 1: every valid extremal profile of the requested types reaching (D, vf, af).
/// Appends to `out`.
void position_candidates(const Problem1& q, const Tolerances& tol, CandidateList& out,
                         Types types = Types::Both) noexcept;

/// The type of the time-optimal motion: Type1 when D exceeds the critical length
/// (the displacement of the velocity-interface motion to (vf, af)), Type2 when it
/// is shorter, Both within rounding of it.
Types optimal_type(const Problem1& q, const Tolerances& tol) noexcept;

/// Fixed duration: every valid extremal profile of duration T reaching (vf, af)
/// with the position free. Appends to `out` (end_p holds each one's displacement).
void duration_candidates(const Problem1& q, double T, const Tolerances& tol, CandidateList& out) noexcept;

}  // namespace softmotion::detail
