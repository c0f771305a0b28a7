// softmotion — the cruise families (docs/math/seven_segment.md §3.1).
//
// pulse (a0, v0) -> (0, V) — cruise at V for t4 — pulse (0, V) -> (af, vf),
// with V = v_max or v_min and each pulse the time-optimal velocity change
// (velocity_pulse). Step 1 takes t4 from the position equation; the
// fixed-duration form takes it from T and reports the position reached.
#include <cmath>

#include "monotone.hpp"
#include "families.hpp"

namespace softmotion::detail {

namespace {

// The level a cruise at the limit V holds. The start's ramp to a = 0 ends at
// v0 + a0|a0|/(2j), and the target's ramp from a = 0 begins at vf - af|af|/(2j);
// where either lies beyond V within the limit tolerance, no motion avoids it, and
// the cruise holds that velocity (the limit test accepts it). The pulse into a
// cruise at V itself was a detour instead: from v0 = -1e-15, a0 = -0.0566 at a
// jerk of 1.568 the ramp ends 2.0e-15 beyond v_min = -1.02e-3 (v_limit 5e-13), and
// the pulse rose to a = 5.6e-8 to meet v_min, 7e-8 s longer than the ramp the
// optimum takes; the lower extremal of step 2 began that long after t_min =
// 0.1082 s, and step 2 refused the durations between (fuzzing). Compared
// multiplied by j (no division on the common path, where neither lies beyond V).
double cruise_level(const Problem1& q, double V, double v_limit) noexcept {
  const double s = V == q.v_max ? 1.0 : -1.0;
  const double start = s * (q.j * (q.v0 - V) + 0.5 * q.a0 * std::fabs(q.a0));
  const double target = s * (q.j * (q.vf - V) - 0.5 * q.af * std::fabs(q.af));
  const double beyond = start > target ? start : target;  // j times the excess over V
  if (!(beyond > 0) || beyond > q.j * v_limit) return V;
  // Not below a forward-only axis's v_min = 0: the start's (or target's) dip
  // beyond it is a moment's, a cruise there moves the axis backwards for the
  // whole cruise. Held at -a0²/(2j) = -1.9e-8 (within the limit tolerance 5e-7
  // of v_max = 1e6), the lower extremal of T = 2501 s ended 4.9e-5 behind the
  // start, and step 2 crept 2.9e-7 backwards to a target step 1 rightly called
  // unreachable (fuzz_step2 e08650f5). At V = 0 the pulses turn back to rest.
  if (V == 0) return V;
  return V + s * (beyond / q.j);
}

// The pulses' displacements are needed only for the cruise time of step 1.
// Returns the level held.
double make_cruise(Candidate& c, const Problem1& q, double V, double v_limit, Pulse& p1, Pulse& p2,
                   bool displacements) noexcept {
  c.family = V == q.v_max ? Family::CruiseMax : Family::CruiseMin;
  V = cruise_level(q, V, v_limit);
  auto pulse = displacements ? velocity_pulse : velocity_pulse_shape;
  pulse(q.a0, q.v0, 0.0, V, q.a_max, q.a_min, q.j, p1, 0.0);
  pulse(0.0, V, q.af, q.vf, q.a_max, q.a_min, q.j, p2, 0.0);
  c.n = 0;
  for (int i = 0; i < 3; ++i) c.push(p1.t[i], p1.jerk[i]);
  c.push(0.0, 0.0);
  for (int i = 0; i < 3; ++i) c.push(p2.t[i], p2.jerk[i]);
  return V;
}

}  // namespace

#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
void absorb_cruise_overlap(Candidate& c) noexcept {
  const double h = -0.5 * c.t[3];
  if (!(h > 0) || c.n != 7 || !(c.t[2] >= h) || !(c.t[4] >= h) || c.jerk[2] != -c.jerk[4]) return;
  c.t[2] -= h;
  c.t[4] -= h;
  c.t[3] = 0;
}

void cruise_position_candidate(const Problem1& q, double V, const Tolerances& tol, CandidateList& out) noexcept {
  if (V == 0.0) return;  // a cruise at rest covers no distance; the no-cruise families hold t4 = 0
  Candidate c;
  Pulse p1, p2;
  const double level = make_cruise(c, q, V, tol.v_limit, p1, p2, true);
  c.t[3] = (q.D - p1.displacement - p2.displacement) / level;
  if (is_valid(c, q, tol)) out.add(c);
}

void cruise_duration_candidates(const Problem1& q, double T, const Tolerances& tol, CandidateList& out) noexcept {
  const double levels[2] = {q.v_max, q.v_min};
  for (double V : levels) {
    Candidate c;
    Pulse p1, p2;
    make_cruise(c, q, V, tol.v_limit, p1, p2, false);
    c.t[3] = T - p1.duration - p2.duration;
    if (c.t[3] < 0) absorb_cruise_overlap(c);
    if (!check_limits_and_integrate(c, q, tol)) continue;
    if (std::fabs(c.end_v - q.vf) > tol.v || std::fabs(c.end_a - q.af) > tol.a) continue;
    out.add(c);
  }
}

void udu_position_candidates(const Problem1& q, const Tolerances& tol, bool mirrored, Search search,
                             CandidateList& out) noexcept;
void udu_duration_candidates(const Problem1& q, double T, const Tolerances& tol, bool mirrored,
                             CandidateList& out) noexcept;

void position_candidates(const Problem1& q, const Tolerances& tol, CandidateList& out, Types types) noexcept {
  // For the optimum alone each family looks only for candidates shorter than the
  // best one found so far. Rest-to-rest motions need only the first valid one:
  // their P_max(T) strictly increases with T (a profile slowed down in time
  // leaves every limit slack, which can carry it further), and every valid
  // type 1 candidate is an extremal, which for this convex problem attains
  // P_max at its duration, so all of them share one duration: the optimum
  // (mirrored for type 2). The property tests compare it with the search over
  // every family.
  const bool rest_to_rest = q.v0 == 0 && q.a0 == 0 && q.vf == 0 && q.af == 0;
  const Search search = types == Types::Both ? Search::All : rest_to_rest ? Search::First : Search::Shorter;
  if (types != Types::Type2) {
    const int before = out.n;
    cruise_position_candidate(q, q.v_max, tol, out);
    if (!(search == Search::First && out.n > before)) udu_position_candidates(q, tol, false, search, out);
  }
  if (types != Types::Type1) {
    const int before = out.n;
    cruise_position_candidate(q, q.v_min, tol, out);
    if (!(search == Search::First && out.n > before)) udu_position_candidates(q.negated(), tol, true, search, out);
  }
}

// Paper §III-A.4: for D above the critical length d_c the first duration at which
// the farthest reachable position P_max(T) meets the target is the optimum, and
// P_max is attained only by the type 1 families (UDU and the cruise at v_max);
// below d_c it is P_min and type 2 (docs/math/seven_segment.md §4 has the argument).
Types optimal_type(const Problem1& q, const Tolerances& tol) noexcept {
  // A motion that must keep the sign of its acceleration (rare,
  // forced_acceleration_sign): both types, rather than rest the choice on a critical
  // length whose motion is the velocity interface's with the velocity limits ignored.
  if (forced_acceleration_sign(q, tol.v_limit) != 0) return Types::Both;
  Pulse p;
  velocity_pulse(q.a0, q.v0, q.af, q.vf, q.a_max, q.a_min, q.j, p);
  // Within rounding of d_c both types are searched. So they are too where a ramp
  // of the pulse is so short that its velocity change j t² lies within the
  // velocity tolerance: without it (the last ramp shortened by t to keep a_f) a
  // profile ends within tol.v of v_f, up to 2t shorter, and up to 2 vs t nearer or
  // farther, so a valid candidate of the other type can reach D from beyond d_c
  // and be the shorter (fuzz_sync: from v0 = v_max 2.4e-15 above the speed of the
  // one-ramp stop to (v_f, a_f), a first ramp of 8.2e-8 s; D 1.4e-7 short of d_c is
  // reached in 0.3221 s by a UDU candidate ending 1e-15 off v_f, where the type 2
  // optimum takes 21.08 s and the duration set's search over both types found the
  // former).
  // The same holds for the pulse's hold at the acceleration limit when its velocity
  // change |a| t lies within the velocity tolerance (fuzz_sync 0cc6f127, 5c3cf14a,
  // 80d4849f, 4c97c642, beyond the supported range: from v0 = v_max = 4.1e5 to a
  // v_f an ulp above it and a_f = a_min at a jerk of 8.4e11, the pulse holds a_max for
  // 6.9e-11 s to gain that ulp, and D lies 4.6e-6 short of its 2.97e-5; the type 2
  // optimum takes 1.97e6 s, a type 1 candidate 6.07e-11 s, which the duration set's
  // search over both types found, and calculate() refused the common duration).
  // And within the position tolerance of d_c: a type 1 candidate, whose end lies
  // at or beyond d_c (P_max(T) >= d_c from the pulse's duration on), is valid for
  // any D up to tol.p short of it, and may be far shorter than the exact type 2
  // optimum when that needs a long detour (fuzz_sync cda088d0: a start at a0 =
  // sqrt(2 j v_max) reaches v_max at a = 0, 3.8e-15 beyond it; D 2.3e-11 =
  // 1.007e-3 tol.p short of d_c; the type 1 profile, the pulse, ends 1e-11 from D
  // after 0.1230 s, the type 2 optimum dips to v = 1.9 and takes 0.3716 s, and
  // the duration set's search over both types found the former).
  const double vs = q.v_max > -q.v_min ? q.v_max : -q.v_min;
  double band = (1 + 1e-3) * tol.p;
  if (q.j * p.t[0] * p.t[0] <= tol.v) band += 2 * vs * p.t[0];
  if (std::fabs(q.a0 + p.jerk[0] * p.t[0]) * p.t[1] <= tol.v) band += 2 * vs * p.t[1];
  if (q.j * p.t[2] * p.t[2] <= tol.v) band += 2 * vs * p.t[2];
  if (q.D > p.displacement + band) return Types::Type1;
  if (q.D < p.displacement - band) return Types::Type2;
  return Types::Both;
}

void duration_candidates(const Problem1& q, double T, const Tolerances& tol, CandidateList& out) noexcept {
  cruise_duration_candidates(q, T, tol, out);
  udu_duration_candidates(q, T, tol, false, out);
  udu_duration_candidates(q.negated(), T, tol, true, out);
}

}  // namespace softmotion::detail
