// softmotion — closed-form rest-to-rest motion (paper §III-A.2, ALGORITHM.md §4.1).
//
// Each half is a symmetric velocity pulse from rest to the peak velocity V_p and
// back: with acceleration limit A it lasts τ(V_p) = 2 sqrt(V_p/j) when
// V_p <= A²/j (T_j = sqrt(V_p/j), T_a = 0), else V_p/A + A/j (T_j = A/j,
// T_a = V_p/A - A/j), and covers V_p τ/2. The motion cruises at V when the two
// halves at V_p = V cover less than D (T_v = (D - d)/V); otherwise V_p solves
// D = V_p (τ_acc(V_p) + τ_dec(V_p)) / 2, which is, by the regime of each half,
//   both without hold : D = 2 V_p^{3/2} / sqrt(j)            (T_j = cbrt(D/(2j)))
//   both with hold    : a quadratic in V_p
//   one of each       : a cubic in s = sqrt(V_p).
// For symmetric limits this is the paper's T_j = min(A/j, sqrt(V/j), cbrt(D/(2j))).
#include <cmath>
#include <cstdint>
#include <cstring>

#include "lone_axis.hpp"
#include "profile_writer.hpp"
#include "rest_to_rest.hpp"
#include "softmotion/core/tolerance.hpp"
#include "softmotion/solver/solver.hpp"

namespace softmotion {

namespace {

// x^(1/3) for the no-hold regime without the library call: 37 % of random
// rest-to-rest motions need one, and glibc's cbrt spent 130 instructions on it,
// as much as the rest of the closed form. A first guess from the bits (exponent
// divided by 3: within 3.2 %), then three Halley steps, each tripling the correct
// digits: within 4 ulps of std::cbrt over [1e-100, 1e100] (measured over 1e7
// log-uniform values; unit test RestToRestWithoutHoldsLastsFourCubeRoots), the
// library call outside that.
double cube_root(double x) noexcept {
  if (!(x >= 1e-100 && x <= 1e100)) return std::cbrt(x);
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = bits / 3 + 0x2A9F7893782DA1CEull;
  double y;
  std::memcpy(&y, &bits, sizeof y);
  for (int i = 0; i < 3; ++i) {
    const double y3 = y * y * y;
    y = y * (y3 + 2 * x) / (2 * y3 + x);
  }
  return y;
}

struct Half {
  double t_j, t_a, duration, distance;
};

// One half at peak velocity vp; iA = 1/A and ij = 1/j are passed in so that the
// whole closed form costs three divisions (their latency, not the arithmetic,
// is what a rest-to-rest plan spends its time on).
Half half_at(double vp, double A, double iA, double j, double ij) noexcept {
  // Both forms, then a select: which one applies varies from problem to problem.
  const bool hold = vp * j > A * A;
  const double t_free = std::sqrt(vp * ij), t_hold = A * ij;
  Half h;
  h.t_j = hold ? t_hold : t_free;
  h.t_a = hold ? vp * iA - t_hold : 0.0;
  h.duration = 2 * h.t_j + h.t_a;
  h.distance = 0.5 * vp * h.duration;
  return h;
}

// The two halves of the no-cruise motion covering D > 0 with accel A1, decel A2.
// D(V_p) increases with V_p; the half with the smaller limit A_l starts to hold
// its acceleration at V_p = A_l²/j, the other at A_h²/j, and each regime has a
// closed form:
//   neither holds (D <= 2 A_l³/j²): D = 2 V_p sqrt(V_p/j), so T_j = cbrt(D/(2j));
//   only the A_l half holds: with x = sqrt(V_p/j) (the other half's T_j)
//     D = j x³ + j² x⁴/(2 A_l) + A_l x²/2 = x² (j x + A_l)² / (2 A_l),
//     so x (j x + A_l) = sqrt(2 A_l D), a quadratic in x;
//   both hold: D = V_p/2 (V_p/A1 + A1/j + V_p/A2 + A2/j), a quadratic in V_p.
// (The square-root forms are the cancellation-free roots of those quadratics.)
// Each regime's T_j are known without V_p (the cube root, x, or A/j), so the halves
// are written from them rather than re-derived from V_p through half_at's square
// root, which sat on the latency chain of 45 % of random rest-to-rest motions.
void no_cruise_halves(double D, double A1, double iA1, double A2, double iA2, double j, double ij, Half& h1,
                      Half& h2) noexcept {
  const bool low_first = A1 < A2;
  const double Al = low_first ? A1 : A2, Ah = low_first ? A2 : A1;
  const double iAl = low_first ? iA1 : iA2, iAh = low_first ? iA2 : iA1;
  const double tl = Al * ij;
  const double th = Ah * ij, vh = Ah * th;  // the A_h half starts to hold at V_p = vh
  const double d_mixed = 0.5 * vh * (vh * iAl + tl) + vh * th;
  // All three forms, then a select: the regime varies from problem to problem,
  // and a mispredicted branch costs more than the arithmetic done in parallel.
  const double t_j = cube_root(0.5 * D * ij);
  const double v_none = j * t_j * t_j;
  const double r = std::sqrt(2 * Al * D);
  const double x = 2 * r / (Al + std::sqrt(Al * Al + 4 * j * r));
  const double v_mixed = j * x * x;
  const double a = 0.5 * (iA1 + iA2), b = 0.5 * (A1 + A2) * ij;
  const double v_both = 2 * D / (b + std::sqrt(b * b + 4 * a * D));
  const bool none = D <= 2 * Al * tl * tl;
  const bool both = !none && !(D <= d_mixed);
  const double vp = none ? v_none : both ? v_both : v_mixed;
  // The A_l half holds unless neither does, the A_h half only when both do; a hold
  // that rounding makes negative at a regime's border is none.
  const double tal = vp * iAl - tl, tah = vp * iAh - th;
  Half low, high;
  low.t_j = none ? t_j : tl;
  low.t_a = !none && tal > 0 ? tal : 0.0;
  high.t_j = both ? th : none ? t_j : x;
  high.t_a = both && tah > 0 ? tah : 0.0;
  for (Half* h : {&low, &high}) {
    h->duration = 2 * h->t_j + h->t_a;
    h->distance = 0.5 * vp * h->duration;
  }
  h1 = low_first ? low : high;
  h2 = low_first ? high : low;
}

}  // namespace

namespace detail {

namespace {

// The closed form's halves and cruise in the direction of travel (s = ±1).
struct Shape {
  Half h1, h2;
  double tv;
  double s;
  [[nodiscard]] double duration() const noexcept { return h1.duration + tv + h2.duration; }
};

// False when the target is behind a forward-only axis.
bool shape_of(const Problem1& q, Shape& out) noexcept {
  const double s = q.D >= 0 ? 1.0 : -1.0;
  const double D = std::fabs(q.D);
  if (q.D < 0 && q.v_min == 0) return false;  // a forward-only axis cannot go back
  // In the direction of travel: accelerate with A1, decelerate with A2, cruise at V.
  const double V = s > 0 ? q.v_max : -q.v_min;
  const double A1 = s > 0 ? q.a_max : -q.a_min;
  const double A2 = s > 0 ? -q.a_min : q.a_max;
  const double j = q.j;
  // Four independent divisions, issued together: the cruise's T_v then waits for a
  // multiplication instead of a fifth division after the distances.
  const double ij = 1 / j, iA1 = 1 / A1, iA2 = 1 / A2, iV = 1 / V;
  Half h1 = half_at(V, A1, iA1, j, ij), h2 = half_at(V, A2, iA2, j, ij);
  double tv = 0;
  if (h1.distance + h2.distance <= D) {
    tv = (D - h1.distance - h2.distance) * iV;
  } else if (D > 0) {
    no_cruise_halves(D, A1, iA1, A2, iA2, j, ij, h1, h2);
  } else {
    h1 = h2 = Half{0, 0, 0, 0};
  }
  out.h1 = h1;
  out.h2 = h2;
  out.tv = tv;
  out.s = s;
  return true;
}

// The shape's seven phases written into `profile` (from rest at `start`), with
// the states Profile::append would integrate (bit for bit when the compiler does
// not contract a·b + c into one rounding), without its phase-by-phase chain: from
// rest the accelerations at the phase ends are known exactly — a1 = t1·j after
// the first ramp (0 + x is x), unchanged by the hold (a + t·0 is a), exactly 0
// after the ramp back (a1 - t1·j, which accumulate_acceleration's snap keeps), the
// same for the deceleration — so only the velocity and position chains remain,
// each with the terms integrate() computes less those that are exact zeros (a
// zero jerk, a zero acceleration). A phase of zero duration (no hold, no cruise)
// leaves the state as it is, and its slot is overwritten by the next phase.
// (tests/unit/test_solver.cpp: RestToRestLaneStoresTheStatesAppendIntegrates)
void write_profile(const State& start, const Shape& sh, double j, Profile& profile) noexcept {
  const double js = sh.s * j;                   // the first ramp's jerk
  const double j6 = js / 6.0, jh = 0.5 * js;     // integrate's j/6 and j/2 (negated exactly for -js)
  const double t1 = sh.h1.t_j, ta = sh.h1.t_a, tv = sh.tv, t2 = sh.h2.t_j, tb = sh.h2.t_a;
  profile.reset(start);
  double p = start.position, t = t1;
  int n = 0;
  // Ramp up from rest, hold, ramp back to a = 0.
  const double a1 = t1 * js;
  double v = t1 * (t1 * jh);
  p = p + t1 * (t1 * (t1 * j6));
  n = ProfileWriter::put(profile, n, t1, js, State{p, v, a1}, t);
  p = p + ta * (v + ta * (0.5 * a1));
  v = v + ta * a1;
  t = t + ta;
  n = ProfileWriter::put(profile, n, ta, 0.0, State{p, v, a1}, t);
  p = p + t1 * (v + t1 * (0.5 * a1 + t1 * -j6));
  v = v + t1 * (a1 + t1 * -jh);
  t = t + t1;
  n = ProfileWriter::put(profile, n, t1, -js, State{p, v, 0.0}, t);
  // Cruise.
  p = p + tv * v;
  t = t + tv;
  n = ProfileWriter::put(profile, n, tv, 0.0, State{p, v, 0.0}, t);
  // Ramp down from a = 0, hold, ramp back to rest.
  const double a5 = t2 * -js;
  p = p + t2 * (v + t2 * (t2 * -j6));
  v = v + t2 * (t2 * -jh);
  t = t + t2;
  n = ProfileWriter::put(profile, n, t2, -js, State{p, v, a5}, t);
  p = p + tb * (v + tb * (0.5 * a5));
  v = v + tb * a5;
  t = t + tb;
  n = ProfileWriter::put(profile, n, tb, 0.0, State{p, v, a5}, t);
  p = p + t2 * (v + t2 * (0.5 * a5 + t2 * j6));
  v = v + t2 * (a5 + t2 * jh);
  t = t + t2;
  n = ProfileWriter::put(profile, n, t2, js, State{p, v, 0.0}, t);
  ProfileWriter::set_count(profile, n);
}

}  // namespace

bool rest_to_rest_candidate(const Problem1& q, Candidate& c, RestToRestTimes* times) noexcept {
  Shape sh;
  if (!shape_of(q, sh)) return false;
  const Half& h1 = sh.h1;
  const Half& h2 = sh.h2;
  const double tv = sh.tv;
  if (times) {
    times->t_j_accel = h1.t_j;
    times->t_a_accel = h1.t_a;
    times->t_v = tv;
    times->t_j_decel = h2.t_j;
    times->t_a_decel = h2.t_a;
    times->duration = h1.duration + tv + h2.duration;
  }
  const double js = sh.s * q.j;
  c.n = 0;
  c.family = Family::CruiseMax;
  c.push(h1.t_j, js);
  c.push(h1.t_a, 0);
  c.push(h1.t_j, -js);
  c.push(tv, 0);
  c.push(h2.t_j, -js);
  c.push(h2.t_a, 0);
  c.push(h2.t_j, js);
  c.duration = h1.duration + tv + h2.duration;
  c.end_p = q.D;
  c.end_v = 0;
  c.end_a = 0;
  return true;
}

// rest_to_rest_lane's body, inlined into both of its callers here.
// (kAtRest: the caller has seen both ends at rest.)
template <bool kAtRest>
#if defined(__GNUC__) || defined(__clang__)
__attribute__((always_inline))
#endif
inline bool answer_at_rest(const AxisProblem& problem, Profile& profile, Result& result) noexcept {
  const State& s = problem.current;
  const State& f = problem.target;
  if (!kAtRest && (s.velocity != 0 || s.acceleration != 0 || f.velocity != 0 || f.acceleration != 0)) return false;
  const AxisLimits& L = problem.limits;
  detail::Problem1 q = detail::with_limits(L);
  q.D = f.position - s.position;
  // As prepare(): within the position tolerance the motion is empty (general path).
  const double ps = std::fabs(s.position) > std::fabs(f.position) ? std::fabs(s.position) : std::fabs(f.position);
  if (!(std::fabs(q.D) > tolerance::scaled(tolerance::kPosition, ps))) return false;
  // The supported range (beyond_supported_range) of a motion from rest to rest,
  // whose start and target velocities travel nothing: the limits, the positions
  // and the displacement (the duration is tested below).
  if (!(limits_in_supported_range(q) && ps <= 1e6 && std::fabs(q.D) <= 1e4)) return false;
  Shape sh;
  if (!shape_of(q, sh)) {
    result = Result::ErrorPositionUnreachable;
    return true;
  }
  if (!(sh.duration() <= 1e4)) return false;
  write_profile(s, sh, q.j, profile);
  result = Result::Finished;
  return true;
}

bool rest_to_rest_lane(const AxisProblem& problem, Profile& profile, Result& result) noexcept {
  return answer_at_rest<false>(problem, profile, result);
}

Result solve_lone_rest_to_rest(const AxisProblem& p, Profile& profile, PreparedAxis& keep) noexcept {
  // rest_to_rest_lane answers only inside the supported range, whose bounds on
  // the limits and positions imply everything validate() asks of such a problem.
  keep.ready = false;  // as solve_min_time_keep leaves it on this lane
  Result r = Result::Finished;
  if (answer_at_rest<true>(p, profile, r)) return r;
  return solve_lone_axis_moving(p, false, profile, keep);
}

}  // namespace detail

Result solve_rest_to_rest(double start_position, double target_position, const AxisLimits& limits,
                          RestToRestTimes& times, Profile& profile) noexcept {
  AxisProblem p;
  p.current.position = start_position;
  p.target.position = target_position;
  p.limits = limits;
  const Validation v = validate(p);
  if (!v.ok()) return v.code;
  detail::Problem1 q = detail::with_limits(limits);
  q.D = target_position - start_position;
  detail::Candidate c;
  if (!detail::rest_to_rest_candidate(q, c, &times)) return Result::ErrorPositionUnreachable;
  profile.reset(p.current);
  profile.append(c.t, c.jerk, c.n);
  return Result::Finished;
}

}  // namespace softmotion
