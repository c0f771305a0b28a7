// softmotion — validation and Newton polishing of candidate profiles (ALGORITHM.md §1, §4.2).
#include <cmath>

#include "problem.hpp"
#include "softmotion/core/integrate.hpp"

namespace softmotion::detail {

bool check_limits_and_integrate(Candidate& c, const Problem1& q, const Tolerances& tol) noexcept {
  // Reject genuinely negative durations before integrating anything.
  if (has_negative_duration(c)) return false;
  double p = 0, v = q.v0, a = q.a0;
  const double vhi = q.v_max + tol.v_limit, vlo = q.v_min - tol.v_limit;
  const double ahi = q.a_max + tol.a_limit, alo = q.a_min - tol.a_limit;
  double total = 0;
  for (int i = 0; i < c.n; ++i) {
    double t = c.t[i];
    if (t < 0) {  // within the tolerance above: a zero duration's rounding
      t = 0;
      c.t[i] = 0;
    }
    if (t == 0) {
      // Nothing moves, so the test below would repeat that of the previous
      // phase; only the start state has not been tested yet. (Pulses without a
      // hold put two such phases in every cruise candidate.)
      if (i == 0 && (a > ahi || a < alo || v > vhi || v < vlo)) return false;
      continue;
    }
    const double jk = c.jerk[i];
    // Velocity extremum inside the phase, where a(τ) = a + j τ crosses zero (a and
    // the end acceleration of opposite signs): a maximum v + a²/(2|j|) for a > 0, a
    // minimum v - a²/(2|j|) for a < 0, tested multiplied by |j| against the room
    // left to the limit it approaches. Without branches and divisions: whether a
    // phase crosses a = 0 varies from candidate to candidate, and as a branch this
    // was the enumeration's most mispredicted one. So the crossing is a single
    // product's sign and both rooms are tested, joined by & and | (as && and ?:
    // gcc still branched on the signs of a and a_end: 3.7 mispredictions a solve
    // under callgrind's branch simulation, 2.9 fewer after). An underflowing
    // product only misses excursions a²/(2|j|) that underflow as well.
    const double a_end = accumulate_acceleration(a, t, jk);
    const double apex_times_j = 0.5 * a * a, aj = std::fabs(jk);
    const bool past_limit = ((a > 0) & ((vhi - v) * aj < apex_times_j)) | ((a < 0) & ((v - vlo) * aj < apex_times_j));
    if ((a * a_end < 0) & past_limit) return false;
    p += t * (v + t * (0.5 * a + t * (jk / 6.0)));
    v += t * (a + t * (0.5 * jk));
    a = a_end;
    total += t;
    if (a > ahi || a < alo || v > vhi || v < vlo) return false;
  }
  c.end_p = p;
  c.end_v = v;
  c.end_a = a;
  c.duration = total;
  return std::isfinite(p) && std::isfinite(total);
}

namespace {
// The rounding a candidate's double-precision end state may carry (tolerance.hpp,
// kTravelRelative, and the tests' reference checker): a part of the distance and
// of the velocity change travelled, and of each acceleration change Δ_k times the
// time it persists, (T - τ_k) on the velocity and (T - τ_k)²/2 on the position.
// (The velocity extremum of a phase is bounded by its ends and the interior
// extremum, so the distance slightly overestimates.)
struct Carried {
  double position = 0, velocity = 0;
};
Carried carried_rounding(const Candidate& c, const Problem1& q) noexcept {
  double d = 0, vtravel = 0, drift = 0, v = q.v0, a = q.a0, T = 0;
  PersistingAccelerationChanges changes;
  for (int i = 0; i < c.n; ++i) {
    const double t = c.t[i], jk = c.jerk[i];
    const double v1 = v + t * (a + t * (0.5 * jk));
    double peak = std::fmax(std::fabs(v), std::fabs(v1));
    if (jk != 0 && -a / jk > 0 && -a / jk < t) peak = std::fmax(peak, std::fabs(v - 0.5 * a * a / jk));
    d += peak * t;
    drift += vtravel * t;
    const double a1 = a + t * jk;
    vtravel += 0.5 * (std::fabs(a) + std::fabs(a1)) * t;
    T += t;
    changes.add(jk, t, T);
    v = v1;
    a = a1;
  }
  Carried r;
  r.velocity = tolerance::kTravelRelative * (vtravel + changes.on_velocity(T));
  r.position = tolerance::kTravelRelative * (d + drift + changes.on_position(T));
  return r;
}
}  // namespace

bool is_valid(Candidate& c, const Problem1& q, const Tolerances& tol) noexcept {
  if (!check_limits_and_integrate(c, q, tol)) return false;
  if (!(std::fabs(c.end_a - q.af) <= tol.a)) return false;
  const double ev = std::fabs(c.end_v - q.vf), ep = std::fabs(c.end_p - q.D);
  if (ev <= tol.v && ep <= tol.p) return true;
  if (ev > tol.v) {
    // Most candidates of the enumeration that fail, fail here by far: reject them
    // with a bound of the carried velocity rounding below (|a| <= a_s, |j| <= j)
    // before the loop that computes it.
    const double a_s = std::fmax(std::fmax(q.a_max, -q.a_min), std::fmax(std::fabs(q.a0), std::fabs(q.af)));
    const double T = c.duration;
    if (ev > tol.v + tolerance::kTravelRelative * T * (a_s + q.j * T)) return false;
  }
  // Rounding grows with what the motion travels: a motion that goes 5e5 out and
  // comes back to D = 0 cannot end within 1e-8 absolute (86 ulps of its largest
  // position; fuzzing found no candidate at all for one, a start at v_min = -1e6,
  // a_max = 1e6, a_min = -1), and an acceleration ramped from -9.4e4 leaves a
  // residual of 1e-11 that a cruise of 8e3 s turns into 5e-8 of end velocity
  // (fuzzing). The same allowance as the tests' checker; only computed when the
  // plain test fails.
  const Carried r = carried_rounding(c, q);
  return ev <= tol.v + r.velocity && ep <= tol.p + r.position;
}

bool ends_within_rounding(const Candidate& c, const Problem1& q, const Tolerances& tol) noexcept {
  constexpr double kFraction = kAccurate;  // emit_step1's "accurate"
  const double ev = std::fabs(c.end_v - q.vf), ep = std::fabs(c.end_p - q.D);
  if (!(std::fabs(c.end_a - q.af) <= kFraction * tol.a)) return false;
  if (ev <= kFraction * tol.v && ep <= kFraction * tol.p) return true;
  const Carried r = carried_rounding(c, q);
  return ev <= kFraction * tol.v + r.velocity && ep <= kFraction * tol.p + r.position;
}

namespace {
// End state and its sensitivities to each phase duration. Lengthening phase k by
// dt adds (v_k, a_k, j_k) dt to the state at its end (the state derivative), and a
// perturbation (δp, δv, δa) with R seconds left reaches the end as
// (δp + δv R + δa R²/2, δv + δa R, δa).
void end_and_sensitivities(const Candidate& c, const Problem1& q, double* t, double& ep, double& ev,
                           double dv[Candidate::kMax], double dp[Candidate::kMax]) noexcept {
  double p = 0, v = q.v0, a = q.a0;
  double ve[Candidate::kMax], ae[Candidate::kMax], te[Candidate::kMax];
  double time = 0;
  for (int i = 0; i < c.n; ++i) {
    const double ti = t[i] > 0 ? t[i] : 0;
    const double jk = c.jerk[i];
    p += ti * (v + ti * (0.5 * a + ti * (jk / 6.0)));
    v += ti * (a + ti * (0.5 * jk));
    // As check_limits_and_integrate and Profile integrate (a ramp to a = 0 snaps to
    // it): otherwise the residue of a ramp split at zero (family_udu.cpp), 6e-14
    // after a ramp from -251, held for 2481 s, is an end error of 1.7e-7 that the
    // stored states do not have, and the polish "corrects" it into them (fuzzing).
    a = accumulate_acceleration(a, ti, jk);
    time += ti;
    ve[i] = v;
    ae[i] = a;
    te[i] = time;
  }
  for (int i = 0; i < c.n; ++i) {
    const double R = time - te[i];
    const double jk = c.jerk[i];
    dv[i] = ae[i] + jk * R;
    dp[i] = ve[i] + ae[i] * R + 0.5 * jk * R * R;
  }
  ep = p - q.D;
  ev = v - q.vf;
}
}  // namespace

void polish(Candidate& c, const Problem1& q, const double* alpha, const double (*B)[2], double x0,
            double x1) noexcept {
  double t[Candidate::kMax];
  double dv[Candidate::kMax], dp[Candidate::kMax];
  double ep, ev;
  auto set_t = [&](double y0, double y1) {
    for (int i = 0; i < c.n; ++i) t[i] = alpha[i] + B[i][0] * y0 + B[i][1] * y1;
  };
  set_t(x0, x1);
  end_and_sensitivities(c, q, t, ep, ev, dv, dp);
  const double sv = 1.0 / (std::fabs(q.vf) + std::fabs(q.v0) + 1e-300);
  const double sp = 1.0 / (std::fabs(q.D) + 1e-300);
  auto err = [&](double e_v, double e_p) { return std::fabs(e_v) * sv + std::fabs(e_p) * sp; };
  double best = err(ev, ep);
  double bx0 = x0, bx1 = x1;
  for (int it = 0; it < 3 && best > 0; ++it) {
    double m00 = 0, m01 = 0, m10 = 0, m11 = 0;
    for (int i = 0; i < c.n; ++i) {
      m00 += dv[i] * B[i][0];
      m01 += dv[i] * B[i][1];
      m10 += dp[i] * B[i][0];
      m11 += dp[i] * B[i][1];
    }
    const double det = m00 * m11 - m01 * m10;
    if (!(std::fabs(det) > 0) || !std::isfinite(det)) break;
    const double d0 = (ev * m11 - ep * m01) / det;
    const double d1 = (ep * m00 - ev * m10) / det;
    const double y0 = bx0 - d0, y1 = bx1 - d1;
    set_t(y0, y1);
    end_and_sensitivities(c, q, t, ep, ev, dv, dp);
    const double e = err(ev, ep);
    if (!(e < best)) break;
    best = e;
    bx0 = y0;
    bx1 = y1;
  }
  set_t(bx0, bx1);
  for (int i = 0; i < c.n; ++i) c.t[i] = t[i];
}

}  // namespace softmotion::detail
