// softmotion — straight-line (phase) synchronisation helpers (internal, not API).
//
// ALGORITHM.md §9: when the displacement and the start and target velocities and
// accelerations of all axes are parallel to one unit direction u, one 1-D motion
// s(t) along u with limits min_i(limit_i / |u_i|) gives x_i(t) = x_i(0) + u_i s(t):
// a straight line, time-optimal for the line. Norm limits on |v|, |a|, |j| apply
// to s directly because |u| = 1.
#pragma once

#include <cmath>

#include "softmotion/core/limits.hpp"
#include "softmotion/core/tolerance.hpp"
#include "softmotion/solver/solver.hpp"
#include "softmotion/sync/input.hpp"

namespace softmotion::detail {

/// Relative tolerance of the collinearity test: data built as scalar multiples of
/// one direction carry rounding of about 1e-16; anything above this is not a line.
inline constexpr double kCollinearTolerance = 1e-12;

template <int N>
struct LineProblem {
  Vector<N> u;       // unit direction
  AxisProblem line;  // the 1-D problem along u (position from 0)
};

/// Component of x orthogonal to u is negligible: |x - (x.u) u| <= tol (|x| + offset).
/// `offset` is the magnitude x was computed from: a displacement pf - p0 carries the
/// rounding of the positions, not of its own (possibly tiny) length.
template <int N>
bool parallel(const Vector<N>& x, const Vector<N>& u, double offset = 0.0) noexcept {
  const double n = x.norm();
  if (n == 0) return true;
  return (x - x.dot(u) * u).norm() <= kCollinearTolerance * (n + offset);
}

/// The displacement's off-line part, axis by axis, within the rounding that can
/// reach that axis: |d_i - (d.u) u_i| <= tol (|d| + |p0_i| + |pf_i| + |u_i| W),
/// W = sum_j (|p0_j| + |pf_j|) |u_j|. With d = D u + e, e the rounding of the
/// positions, the off-line part is e_i - (e.u) u_i: axis i's own positions' share
/// and, through d.u, u_i times everyone's (a displacement of 3.7e-9 from p = 0
/// off by 2.5e-17 because the other axes' start near 1 to 3); u's own rounding adds
/// ulps of |d|. Axis i ends at p0_i + u_i (d.u), its off-line part away from its
/// target, so the norm test alone, whose offset is P for every axis, let an axis
/// with a tiny share be off by 1e-12 of another axis's positions: a line along a
/// velocity of -4e5 at p = 1e10 took axis 1's displacement of -2.6e-3 (u_1 = 4e-7,
/// tolerance 1e-8) as rounding within 0.02 and ended it at +1.0e-3 (fuzz_sync).
///
/// The share that reaches axis i through d.u is u_i (e.u), and |e.u| is at most W
/// in units of the rounding: each axis's positions weighted by its own share of the
/// direction. P = |p0| + |pf| in its place (what the test took before) weighted
/// every axis by 1, so that an axis of u_j = 1.8e-10 at p = 1e12 lent 2e12 to an
/// axis of u_i = 2.5e-6 whose displacement of 2.5e-7 was all off the line (bound
/// 5e-6 against a real rounding of 1e-15), and the axis ended at 3.2e-14
/// (fuzz_sync 3bdd5a5b; 7f63c25e: 3.4e-8 off line, taken within 1e-6).
///
/// And whatever rounding may reach axis i, its off-line part is where the line
/// ends it away from its target, so it stays within half the axis's own end
/// tolerance (tolerance::kPosition of max(1, |p0_i|, |pf_i|)); the other half is
/// left to the line's own end error times u_i. Through W an axis at 1e7 lends
/// 1e-12 of 2e7 to an axis of u_i = -9.5e-3 at 0: its off-line part of 4.2e-8
/// (all of axis 0's displacement of -4.4e-6, taken as rounding) passed a bound of
/// 1.9e-7 and the axis ended 4.2e-8 from its target, tolerance 1e-8 (fuzz_sync
/// b0b3de0e; d9e3f145: 3.0e-5 off, an axis at -1.2e10 lending to one at 0). Real
/// rounding stays inside the half: inside the range ε of the positions reaching an
/// axis through W is at most 2.2e-16 * 2e6 sqrt(7) = 1.2e-9, against a half
/// tolerance of at least 5e-9.
template <int N>
bool displacement_parallel(const Vector<N>& d, const Vector<N>& u, const Vector<N>& p0, const Vector<N>& pf) noexcept {
  const double n = d.norm(), s = d.dot(u);
  double w = 0;
  for (int j = 0; j < d.size(); ++j) w += (std::fabs(p0[j]) + std::fabs(pf[j])) * std::fabs(u[j]);
  for (int i = 0; i < d.size(); ++i) {
    const double rounding = kCollinearTolerance * (n + std::fabs(p0[i]) + std::fabs(pf[i]) + std::fabs(u[i]) * w);
    const double end = 0.5 * tolerance::scaled(tolerance::kPosition, std::fmax(std::fabs(p0[i]), std::fabs(pf[i])));
    if (!(std::fabs(d[i] - s * u[i]) <= std::fmin(rounding, end))) return false;
  }
  return true;
}

/// A target velocity or acceleration `x` whose off-line part on each axis, exactly
/// where the line ends that axis away from its target, stays within half the
/// axis's end tolerance `tol` (kVelocity or kAcceleration) of max(limit_i, -min_i),
/// as displacement_parallel holds the positions. The norm test (parallel) alone
/// took an axis at rest with u_1 = -2.8e-14 (the direction of a displacement of
/// -663002) along a target velocity of 4.4e8: off by 1.2e-5 on that axis, within
/// 1e-12 of the vector's norm, against a tolerance of 1e-8 (fuzz_sync 6b6def0e).
template <int N>
bool end_parallel(const Vector<N>& x, const Vector<N>& u, const Vector<N>& hi, const Vector<N>* lo,
                  double tol) noexcept {
  const double s = x.dot(u);
  if (s == 0 && x.isZero(0)) return true;
  for (int i = 0; i < x.size(); ++i) {
    const double scale = lo ? std::fmax(hi[i], -(*lo)[i]) : hi[i];
    if (!(std::fabs(x[i] - s * u[i]) <= 0.5 * tolerance::scaled(tol, scale))) return false;
  }
  return true;
}

/// Build the 1-D problem along the line, or return false when the data are not
/// collinear (or every vector is zero: nothing to move).
template <int N>
bool make_line(const Input<N>& in, LineProblem<N>& out) noexcept {
  const Vector<N> d = in.target_position - in.current_position;
  const Vector<N>* candidates[5] = {&d, &in.current_velocity, &in.target_velocity, &in.current_acceleration,
                                    &in.target_acceleration};
  const double position_scale = in.current_position.norm() + in.target_position.norm();
  // The direction comes from the displacement when it is accurate (not a tiny
  // difference of large positions), else from the largest of the other vectors.
  double best = 0;
  double dn = d.norm();
  // A displacement below 1e-150 has subnormal squares (DBL_MIN = 2.2e-308), and
  // norm() loses its digits there: via points 2.1e-160 apart in z alone gave a u_z
  // off 1 by far more than epsilon, whose off-line rounding no bound of
  // displacement_parallel covers, and a valid path was refused (fuzz_path
  // 972fb363). stableNorm() scales first; only such displacements pay for it.
  if (dn < 1e-150) dn = d.stableNorm();
  if (dn > 0 && dn >= 1e-3 * position_scale) {
    out.u = d / dn;
    best = dn;
  } else {
    for (const Vector<N>* c : candidates) {
      const double n = c == &d ? 0.0 : c->norm();
      if (n > best) {
        best = n;
        out.u = *c / n;
      }
    }
    if (!(best > 0) && dn > 0) {
      out.u = d / dn;
      best = dn;
    }
  }
  if (!(best > 0)) return false;
  for (const Vector<N>* c : candidates) {
    if (!parallel<N>(*c, out.u, c == &d ? position_scale : 0.0)) return false;
  }
  if (!displacement_parallel<N>(d, out.u, in.current_position, in.target_position)) return false;
  const Vector<N>* v_lo = in.min_velocity ? &*in.min_velocity : nullptr;
  const Vector<N>* a_lo = in.min_acceleration ? &*in.min_acceleration : nullptr;
  if (!end_parallel<N>(in.target_velocity, out.u, in.max_velocity, v_lo, tolerance::kVelocity) ||
      !end_parallel<N>(in.target_acceleration, out.u, in.max_acceleration, a_lo, tolerance::kAcceleration)) {
    return false;
  }
  AxisProblem& p = out.line;
  p.current = State{0.0, in.current_velocity.dot(out.u), in.current_acceleration.dot(out.u)};
  p.target = State{d.dot(out.u), in.target_velocity.dot(out.u), in.target_acceleration.dot(out.u)};
  // Limits of s: for u_i > 0, v_i = u_i s' within [v_min_i, v_max_i] gives
  // s' <= v_max_i / u_i and s' >= v_min_i / u_i; u_i < 0 swaps the two.
  AxisLimits& l = p.limits;
  const double inf = std::numeric_limits<double>::infinity();
  l.max_velocity = l.max_acceleration = l.max_jerk = inf;
  l.min_velocity = l.min_acceleration = -inf;
  for (int i = 0; i < in.axes(); ++i) {
    // Every axis that moves at all bounds the line, however small its share: the
    // axis moves with u_i times the line's jerk, and u_i = 5.8e-13 against a line
    // jerk of 1e12 is 0.58 for an axis limited to 0.35 (fuzz_pose: rotation
    // coordinates of a 1 km segment). A tiny u_i only gives a loose bound.
    const double ui = out.u[i];
    if (ui == 0) continue;
    const double vmax = in.max_velocity[i], amax = in.max_acceleration[i];
    const double vmin = in.min_velocity ? (*in.min_velocity)[i] : -vmax;
    const double amin = in.min_acceleration ? (*in.min_acceleration)[i] : -amax;
    const double hi_v = ui > 0 ? vmax / ui : vmin / ui, lo_v = ui > 0 ? vmin / ui : vmax / ui;
    const double hi_a = ui > 0 ? amax / ui : amin / ui, lo_a = ui > 0 ? amin / ui : amax / ui;
    l.max_velocity = std::fmin(l.max_velocity, hi_v);
    l.min_velocity = std::fmax(l.min_velocity, lo_v);
    l.max_acceleration = std::fmin(l.max_acceleration, hi_a);
    l.min_acceleration = std::fmax(l.min_acceleration, lo_a);
    l.max_jerk = std::fmin(l.max_jerk, in.max_jerk[i] / std::fabs(ui));
  }
  if (in.norm_limits) {
    const NormLimits& nl = *in.norm_limits;
    l.max_velocity = std::fmin(l.max_velocity, nl.max_velocity);
    l.min_velocity = std::fmax(l.min_velocity, -nl.max_velocity);
    l.max_acceleration = std::fmin(l.max_acceleration, nl.max_acceleration);
    l.min_acceleration = std::fmax(l.min_acceleration, -nl.max_acceleration);
    l.max_jerk = std::fmin(l.max_jerk, nl.max_jerk);
  }
  // A forward-only axis moving backwards along u makes min_velocity 0 on the line:
  // allowed. Both signs being forbidden is not a line anyone can move along.
  return l.max_velocity > 0;
}

/// True when an axis profile written from a line (write_line_axis) keeps the axis's
/// own velocity and acceleration limits from phase `first` on (past a brake the axis
/// needs itself), at every phase border and at the velocity extremum inside a
/// phase, within the limit tolerance (kLimit of the larger limit). Past the line's
/// brake this holds by construction, the line's limits being the tightest of the
/// axes' scaled ones; it is the guarantee that a phase-synchronised answer never
/// takes an axis past its limits, whatever rounding the scaling by u_i adds.
inline bool line_axis_within_limits(const Profile& p, const AxisLimits& l, int first) noexcept {
  const double tv = tolerance::scaled(tolerance::kLimit, std::fmax(l.max_velocity, -l.min_velocity));
  const double ta = tolerance::scaled(tolerance::kLimit, std::fmax(l.max_acceleration, -l.min_acceleration));
  auto velocity_ok = [&](double v) { return v <= l.max_velocity + tv && v >= l.min_velocity - tv; };
  for (int k = first; k < p.phase_count(); ++k) {
    const State& e = p.phase_start_state(k + 1);
    if (!velocity_ok(e.velocity) || e.acceleration > l.max_acceleration + ta || e.acceleration < l.min_acceleration - ta) {
      return false;
    }
    const State& s = p.phase_start_state(k);
    const double j = p.phase(k).jerk;
    // v(τ) = v + a τ + j τ²/2 has its extremum where a + j τ = 0, inside the phase.
    if (j != 0 && s.acceleration * j < 0 && -s.acceleration / j < p.phase(k).duration &&
        !velocity_ok(s.velocity - 0.5 * s.acceleration * s.acceleration / j)) {
      return false;
    }
  }
  return true;
}

/// Axis `out` of a phase-synchronised motion, x(t) = start.position + u s(t) for the
/// line's profile `line` (which starts at s = 0): the line's phases with their jerks
/// times u, and as the state at the end of each phase the line's stored state times
/// u. The axis follows the line's states rather than integrating its own start: its
/// start values are u times the line's only within the collinearity test
/// (kCollinearTolerance), and where the line's ramp ends at a = 0 exactly
/// (accumulate_acceleration) the axis's own integration would end at that residue,
/// which a cruise of T carries into ½ δa T² (2.8e-13 over 7315 s: 7.4e-6 off the
/// target inside the supported range; fuzzing). The states therefore depart from
/// the exact integration of the axis's phases (Profile's invariant) by the start's
/// off-line part and the rounding of one product each.
SOFTMOTION_API void write_line_axis(const Profile& line, const State& start, double u, Profile& out) noexcept;

}  // namespace softmotion::detail
