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

#include "rest_to_rest.hpp"
#include "softmotion/detail/roots.hpp"
#include "softmotion/solver/solver.hpp"

namespace softmotion {

namespace {

struct Half {
  double t_j, t_a, duration, distance;
};

Half half_at(double vp, double A, double j) noexcept {
  Half h;
  if (vp * j <= A * A) {
    h.t_j = std::sqrt(vp / j);
    h.t_a = 0;
  } else {
    h.t_j = A / j;
    h.t_a = vp / A - A / j;
  }
  h.duration = 2 * h.t_j + h.t_a;
  h.distance = 0.5 * vp * h.duration;
  return h;
}

// Peak velocity of the no-cruise motion covering D with accel A1, decel A2.
double peak_velocity(double D, double A1, double A2, double j) noexcept {
  const double isj = 1 / std::sqrt(j);
  // Regime boundaries at V_p = A1²/j and A2²/j; try each regime, keep the consistent root.
  const double b1 = A1 * A1 / j, b2 = A2 * A2 / j;
  // Both without hold.
  {
    const double vp = std::cbrt(D * D * j / 4);
    if (vp <= b1 && vp <= b2) return vp;
  }
  // Both with hold: D = V_p/2 (V_p/A1 + A1/j + V_p/A2 + A2/j).
  {
    const double a = 0.5 * (1 / A1 + 1 / A2), b = 0.5 * (A1 + A2) / j;
    double r[2];
    const int m = detail::solve_quadratic(a, b, -D, r);
    for (int i = m - 1; i >= 0; --i) {
      if (r[i] >= b1 && r[i] >= b2) return r[i];
    }
  }
  // One with hold (accel side if b1 < b2): with s = sqrt(V_p),
  // D = s² (2 s/sqrt(j) + s²/A_h + A_h/j) / 2  ->  s⁴/(2 A_h) + s³/sqrt(j) + s² A_h/(2j) - D = 0.
  const double Ah = b1 < b2 ? A1 : A2;
  const double c[5] = {0.5 / Ah, isj, 0.5 * Ah / j, 0.0, -D};
  double r[4];
  const int m = detail::roots_in_interval(c, 4, 0.0, std::sqrt(std::fmax(b1, b2)) * 2 + std::sqrt(D) + 1, r);
  for (int i = m - 1; i >= 0; --i) {
    const double vp = r[i] * r[i];
    if (vp > 0) return vp;
  }
  return std::cbrt(D * D * j / 4);
}

}  // namespace

namespace detail {

bool rest_to_rest_candidate(const Problem1& q, Candidate& c, RestToRestTimes* times) noexcept {
  const double s = q.D >= 0 ? 1.0 : -1.0;
  const double D = std::fabs(q.D);
  if (q.D < 0 && q.v_min == 0) return false;  // a forward-only axis cannot go back
  // In the direction of travel: accelerate with A1, decelerate with A2, cruise at V.
  const double V = s > 0 ? q.v_max : -q.v_min;
  const double A1 = s > 0 ? q.a_max : -q.a_min;
  const double A2 = s > 0 ? -q.a_min : q.a_max;
  const double j = q.j;
  Half h1 = half_at(V, A1, j), h2 = half_at(V, A2, j);
  double tv = 0;
  if (h1.distance + h2.distance <= D) {
    tv = (D - h1.distance - h2.distance) / V;
  } else if (D > 0) {
    const double vp = peak_velocity(D, A1, A2, j);
    h1 = half_at(vp, A1, j);
    h2 = half_at(vp, A2, j);
  } else {
    h1 = h2 = Half{0, 0, 0, 0};
  }
  if (times) {
    times->t_j_accel = h1.t_j;
    times->t_a_accel = h1.t_a;
    times->t_v = tv;
    times->t_j_decel = h2.t_j;
    times->t_a_decel = h2.t_a;
    times->duration = h1.duration + tv + h2.duration;
  }
  const double js = s * j;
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

}  // namespace detail

Result solve_rest_to_rest(double start_position, double target_position, const AxisLimits& limits,
                          RestToRestTimes& times, Profile& profile) noexcept {
  AxisProblem p;
  p.current.position = start_position;
  p.target.position = target_position;
  p.limits = limits;
  const Validation v = validate(p);
  if (!v.ok()) return v.code;
  detail::Problem1 q;
  q.D = target_position - start_position;
  q.v_max = limits.max_velocity;
  q.v_min = limits.min_velocity;
  q.a_max = limits.max_acceleration;
  q.a_min = limits.min_acceleration;
  q.j = limits.max_jerk;
  detail::Candidate c;
  if (!detail::rest_to_rest_candidate(q, c, &times)) return Result::ErrorPositionUnreachable;
  profile.reset(p.current);
  for (int i = 0; i < c.n; ++i) profile.append(c.t[i], c.jerk[i]);
  return Result::Finished;
}

}  // namespace softmotion
