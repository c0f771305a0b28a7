// softmotion — path following through via points with transition motions
// (paper §III-B.2 "path following motion" and §IV-C; ALGORITHM.md §10).
//
// 1. Each segment P_k -> P_k+1 is the straight-line rest-to-rest motion (phase
//    synchronisation: one 1-D motion along the unit direction u_k with limits
//    min_i(limit_i/|u_i|), or norm limits): accelerate, cruise, decelerate.
// 2. At every via point a transition replaces the deceleration of the incoming
//    segment and the acceleration of the outgoing one: per axis, from the end of the
//    incoming cruise (a = 0, v = V_in u_in) to the start of the outgoing cruise
//    (a = 0, v = V_out u_out), solved by the general one-axis solver and time
//    synchronised with the blocked intervals (calculate(), the paper's T_imp).
// 3. The chain accelerate - cruise - transition - cruise - ... - decelerate.
// The transition cuts the corner; a tolerance on the closest approach to the via
// point lowers the cruise speeds around it, and stopping at the point is the last
// resort (and an option per via point).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "softmotion/detail/roots.hpp"
#include "softmotion/path/path_trajectory.hpp"
#include "softmotion/sync/synchronizer.hpp"

namespace softmotion {

/// Per-segment limits that replace the path's per-axis limits on one segment.
template <int N>
struct SegmentLimits {
  Vector<N> max_velocity;      ///< [unit/s] > 0, symmetric, per axis
  Vector<N> max_acceleration;  ///< [unit/s²] > 0
  Vector<N> max_jerk;          ///< [unit/s³] > 0
};

/// Input of `plan_path`.
template <int N>
struct PathInput {
  /// P0 (the start, at rest) ... Pn (the end, at rest); at least two points.
  std::vector<Vector<N>> positions;
  Vector<N> max_velocity;                     ///< [unit/s] > 0, per axis
  Vector<N> max_acceleration;                 ///< [unit/s²] > 0
  Vector<N> max_jerk;                         ///< [unit/s³] > 0
  std::optional<Vector<N>> min_velocity;      ///< [unit/s] <= 0; default -max_velocity
  std::optional<Vector<N>> min_acceleration;  ///< [unit/s²] < 0; default -max_acceleration
  std::optional<NormLimits> norm_limits;               ///< limits on |v|, |a|, |j| of the tool
  /// [unit] largest allowed closest-approach distance of the path to each via point.
  double corner_tolerance = std::numeric_limits<double>::infinity();
  std::vector<int> stop_at;                               ///< via points (1 .. n-1) where the motion stops
  std::vector<std::optional<SegmentLimits<N>>> segment_limits;  ///< empty, or one per segment

  /// Fixed N: limits zero (they must be set), no points.
  template <int M = N, std::enable_if_t<M != Dynamic, int> = 0>
  PathInput() noexcept {
    max_velocity.setZero();
    max_acceleration.setZero();
    max_jerk.setZero();
  }
  /// Dynamic N: `axes` entries per limit vector (allocates).
  template <int M = N, std::enable_if_t<M == Dynamic, int> = 0>
  explicit PathInput(int axes) : max_velocity(Vector<N>::Zero(axes)), max_acceleration(Vector<N>::Zero(axes)),
                                 max_jerk(Vector<N>::Zero(axes)) {}

  /// Number of axes (the size of max_velocity).
  [[nodiscard]] int axes() const noexcept { return static_cast<int>(max_velocity.size()); }
};

namespace detail {

// The straight-line rest-to-rest motion of one segment, split in its parts.
template <int N>
struct LineSegment {
  Vector<N> from, to, u;
  double length = 0;
  Profile line;         // the 1-D motion s(t) along u
  RestToRestTimes times;
  double v_peak = 0;    // cruise (or peak) velocity along u
  double d_acc = 0, d_dec = 0, t_acc = 0, t_dec = 0;
};

template <int N>
Input<N> segment_input(const PathInput<N>& in, int k, const Vector<N>& from, const Vector<N>& to) {
  Input<N> s = make_input<N>(in.axes());
  s.current_position = from;
  s.target_position = to;
  const auto* seg = k < static_cast<int>(in.segment_limits.size()) && in.segment_limits[static_cast<std::size_t>(k)]
                        ? &*in.segment_limits[static_cast<std::size_t>(k)]
                        : nullptr;
  s.max_velocity = seg ? seg->max_velocity : in.max_velocity;
  s.max_acceleration = seg ? seg->max_acceleration : in.max_acceleration;
  s.max_jerk = seg ? seg->max_jerk : in.max_jerk;
  if (!seg) {
    s.min_velocity = in.min_velocity;
    s.min_acceleration = in.min_acceleration;
  }
  s.norm_limits = in.norm_limits;
  s.synchronization = Synchronization::Phase;
  return s;
}

/// The first forward-only axis (min_velocity = 0) that segment k moves backwards, or -1.
template <int N>
int backward_axis(const PathInput<N>& in, int k, const Vector<N>& from, const Vector<N>& to) noexcept {
  const bool own_limits = k < static_cast<int>(in.segment_limits.size()) && in.segment_limits[static_cast<std::size_t>(k)];
  if (own_limits || !in.min_velocity) return -1;  // per-segment limits are symmetric
  for (int i = 0; i < in.axes(); ++i) {
    if ((*in.min_velocity)[i] == 0 && to[i] < from[i]) return i;
  }
  return -1;
}

/// The report of a segment that cannot be planned: the point it leads to, and the
/// forward-only axis that would have to move backwards.
template <int N>
Validation segment_failure(const PathInput<N>& in, Result r, int k, int to_index, const Vector<N>& from,
                           const Vector<N>& to) noexcept {
  return Validation{r, Field::IntermediatePositions, backward_axis(in, k, from, to), static_cast<double>(to_index), 0.0};
}

template <int N>
Result plan_segment(const PathInput<N>& in, int k, const Vector<N>& from, const Vector<N>& to, double speed,
                    LineSegment<N>& out) noexcept {
  // A forward-only axis moving backwards: the straight line is impossible. (This
  // used to surface as ErrorInvalidWaypoint without naming the axis.)
  if (backward_axis(in, k, from, to) >= 0) return Result::ErrorPositionUnreachable;
  const Input<N> s = segment_input(in, k, from, to);
  LineProblem<N> lp;
  if (!make_line<N>(s, lp)) return Result::ErrorInvalidWaypoint;
  lp.line.limits.max_velocity *= speed;
  lp.line.limits.min_velocity *= speed;
  out.from = from;
  out.to = to;
  out.u = lp.u;
  out.length = lp.line.target.position;
  const Result r = solve_rest_to_rest(0.0, out.length, lp.line.limits, out.times, out.line);
  if (r != Result::Finished) return r;
  const RestToRestTimes& t = out.times;
  const double j = lp.line.limits.max_jerk;
  out.v_peak = j * t.t_j_accel * (t.t_j_accel + t.t_a_accel);
  out.t_acc = 2 * t.t_j_accel + t.t_a_accel;
  out.t_dec = 2 * t.t_j_decel + t.t_a_decel;
  out.d_acc = 0.5 * out.v_peak * out.t_acc;  // a symmetric pulse: mean velocity v_peak/2
  out.d_dec = 0.5 * out.v_peak * out.t_dec;
  return Result::Finished;
}

// Phases [first, last) of the 1-D line motion, mapped onto the axes from `start`.
template <int N>
void line_part(const LineSegment<N>& seg, int first, int last, const Vector<N>& p, const Vector<N>& v,
               const Vector<N>& a, Trajectory<N>& out) {
  using Access = TrajectoryAccess<N>;
  double duration = 0;
  for (int k = first; k < last && k < seg.line.phase_count(); ++k) duration += seg.line.phase(k).duration;
  for (int i = 0; i < out.axes(); ++i) {
    Profile& prof = Access::profile(out, i);
    prof.reset(State{p[i], v[i], a[i]});
    for (int k = first; k < last && k < seg.line.phase_count(); ++k) {
      prof.append(seg.line.phase(k).duration, seg.u[i] * seg.line.phase(k).jerk);
    }
    Access::set(out, i) = DurationSet{prof.duration(), 0, {}};
    Access::min_durations(out)[i] = prof.duration();
  }
  Access::finish(out, duration, Synchronization::Phase, false);
}

// The 1-D line profile's phases: accel [0, a_end), cruise [a_end, c_end), decel [c_end, n).
template <int N>
void phase_ranges(const LineSegment<N>& seg, int& a_end, int& c_end) noexcept {
  // solve_rest_to_rest appends the seven phases t_j, t_a, t_j | t_v | t_j, t_a, t_j
  // of `times` in that order and Profile::append drops those of zero duration, so
  // the parts are counted from the same durations. (They used to be located by
  // start time within 1e-12 (1 + t) s, which put a jerk ramp shorter than that —
  // 1.5e-12 s to an acceleration limit of 1.5e-3 at a jerk of 1e9, fuzzing — into
  // the wrong part: the body after a transition began with the acceleration's last
  // ramp and went on to exceed the limit by its height.)
  const RestToRestTimes& t = seg.times;
  const int ramps = t.t_j_accel > 0 ? 2 : 0;
  a_end = std::min(ramps + (t.t_a_accel > 0 ? 1 : 0), seg.line.phase_count());
  c_end = std::min(a_end + (t.t_v > 0 ? 1 : 0), seg.line.phase_count());
}

// Closest approach of a trajectory to the point P: sampled, then refined by a
// golden-section search around the best sample.
template <int N>
double closest_approach(const Trajectory<N>& t, const Vector<N>& P) {
  Vector<N> x = P;
  auto dist = [&](double s) {
    t.at_time(s, x);
    return (x - P).norm();
  };
  constexpr int kSamples = 512;
  const double T = t.duration();
  double samples[kSamples + 1];
  for (int k = 0; k <= kSamples; ++k) samples[k] = dist(T * k / kSamples);
  // Refine every local minimum of the samples (two basins can be close in value).
  double best = samples[0];
  for (int k = 0; k <= kSamples; ++k) {
    best = std::min(best, samples[k]);
    const bool local = (k == 0 || samples[k] <= samples[k - 1]) && (k == kSamples || samples[k] <= samples[k + 1]);
    if (!local || samples[k] > 2 * best + 1e-12) continue;
    double lo = T * std::max(0, k - 1) / kSamples, hi = T * std::min(kSamples, k + 1) / kSamples;
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
    double f1 = dist(m1), f2 = dist(m2);
    for (int it = 0; it < 60 && hi - lo > 1e-12 * (1 + T); ++it) {
      if (f1 < f2) {
        hi = m2;
        m2 = m1;
        f2 = f1;
        m1 = hi - g * (hi - lo);
        f1 = dist(m1);
      } else {
        lo = m1;
        m1 = m2;
        f1 = f2;
        m2 = lo + g * (hi - lo);
        f2 = dist(m2);
      }
    }
    best = std::min(best, std::min(f1, f2));
  }
  return best;
}

// Whether |v|, |a|, |j| of a trajectory stay within the norm limits, exactly: between
// the merged phase borders of all axes every axis has constant jerk, so |j| is
// constant, |a|² a convex quadratic (largest at a piece end) and |v|² a quartic whose
// interior maxima are roots of d|v|²/dτ / 2 = v(τ)·a(τ), a cubic (as in
// detail/pose_extrema.hpp). This used to take 400 samples, which missed a bulge of
// |v| 2.8e-6 above the norm limit lasting a few ms at the start of a 1.37-s U-turn
// transition (fuzz_path da644cf8…: per-axis limits let one axis speed up before it
// turns; the samples 3.4 ms apart saw the limit at τ = 0 and less after).
template <int N>
bool within_norms(const Trajectory<N>& t, const NormLimits& nl) {
  const int n = t.axes();
  const double T = t.duration();
  std::vector<double> cuts{0.0, T};
  for (int i = 0; i < n; ++i) {
    const Profile& p = t.profile(i);
    for (int k = 1; k < p.phase_count(); ++k) {
      const double s = p.phase_start_time(k);
      if (s > 0 && s < T) cuts.push_back(s);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  const double kv = nl.max_velocity * (1 + 1e-9), ka = nl.max_acceleration * (1 + 1e-9), kj = nl.max_jerk * (1 + 1e-9);
  Vector<N> v = Vector<N>::Zero(n), a = v, j = v;
  auto speed_at = [&](double tau) { return (v + tau * (a + 0.5 * tau * j)).norm(); };
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double t0 = cuts[k], h = cuts[k + 1] - t0;
    if (!(h > 0)) continue;
    for (int i = 0; i < n; ++i) {
      // The jerk of the phase containing t0: no border of this axis lies inside the piece.
      const Sample x = t.profile(i).at_time(t0);
      v[i] = x.velocity;
      a[i] = x.acceleration;
      j[i] = x.jerk;
    }
    if (j.norm() > kj || a.norm() > ka || (a + h * j).norm() > ka) return false;
    if (speed_at(0) > kv || speed_at(h) > kv) return false;
    const double c[4] = {0.5 * j.squaredNorm(), 1.5 * a.dot(j), a.squaredNorm() + v.dot(j), v.dot(a)};
    double r[3];
    const int m = roots_in_interval(c, 3, 0.0, h, r);
    for (int q = 0; q < m; ++q) {
      if (speed_at(r[q]) > kv) return false;
    }
  }
  return true;
}

// Limits of a transition: the tighter per-axis limits of the two segments it joins.
// With norm limits the transition is a curve, so |a| and |j| are bounded per axis by
// norm/sqrt(n) (then the norms hold whatever the axes do); its velocities start and
// end on the norm-limited lines, and |v| is checked afterwards (the planner slows
// the corner down when it is exceeded).
template <int N>
void transition_limits(const PathInput<N>& in, const Input<N>& la, const Input<N>& lb, Input<N>& ti) noexcept {
  ti.max_velocity = la.max_velocity.cwiseMin(lb.max_velocity);
  ti.max_acceleration = la.max_acceleration.cwiseMin(lb.max_acceleration);
  ti.max_jerk = la.max_jerk.cwiseMin(lb.max_jerk);
  ti.min_velocity = in.min_velocity;
  ti.min_acceleration.reset();
  if (in.norm_limits) {
    const double k = 1 / std::sqrt(static_cast<double>(in.axes()));
    ti.max_acceleration = ti.max_acceleration.cwiseMin(in.norm_limits->max_acceleration * k);
    ti.max_jerk = ti.max_jerk.cwiseMin(in.norm_limits->max_jerk * k);
  }
  if (in.min_acceleration) ti.min_acceleration = (*in.min_acceleration).cwiseMax(-ti.max_acceleration);
}

}  // namespace detail

/// Check a path input: at least two points, finite and within range, sizes, valid
/// limits (per-axis, norm, per segment), a non-negative tolerance, stop indices
/// that are via points.
template <int N>
[[nodiscard]] Validation validate(const PathInput<N>& in) noexcept {
  const int n = in.axes();
  if (n < 1) return Validation{Result::ErrorSizeMismatch, Field::MaxVelocity, -1, 0.0, 1.0};
  if (in.positions.size() < 2) {
    return Validation{Result::ErrorInvalidWaypoint, Field::IntermediatePositions, -1,
                      static_cast<double>(in.positions.size()), 2.0};
  }
  for (std::size_t k = 0; k < in.positions.size(); ++k) {
    const Vector<N>& p = in.positions[k];
    if (p.size() != n) {
      return Validation{Result::ErrorSizeMismatch, Field::IntermediatePositions, -1, static_cast<double>(p.size()),
                        static_cast<double>(n)};
    }
    for (int i = 0; i < n; ++i) {
      // value: the index of the point (describe() prints "via point k").
      if (!std::isfinite(p[i])) {
        return Validation{Result::ErrorNotFinite, Field::IntermediatePositions, i, static_cast<double>(k), 0.0};
      }
      if (std::fabs(p[i]) > tolerance::kMaxMagnitude) {
        return Validation{Result::ErrorOutOfRange, Field::IntermediatePositions, i, static_cast<double>(k),
                          tolerance::kMaxMagnitude};
      }
    }
  }
  if (!(in.corner_tolerance >= 0)) {
    return Validation{Result::ErrorPathTolerance, Field::CornerTolerance, -1, in.corner_tolerance, 0.0};
  }
  for (int s : in.stop_at) {
    if (s < 1 || s >= static_cast<int>(in.positions.size()) - 1) {
      return Validation{Result::ErrorInvalidWaypoint, Field::IntermediatePositions, -1, static_cast<double>(s), 0.0};
    }
  }
  if (!in.segment_limits.empty() && in.segment_limits.size() != in.positions.size() - 1) {
    return Validation{Result::ErrorSizeMismatch, Field::MaxVelocity, -1, static_cast<double>(in.segment_limits.size()),
                      static_cast<double>(in.positions.size() - 1)};
  }
  // Limits: through the N-axis validation of a rest-to-rest input.
  for (std::size_t k = 0; k + 1 < in.positions.size(); ++k) {
    const Input<N> s = detail::segment_input(in, static_cast<int>(k), in.positions[k], in.positions[k + 1]);
    const Validation v = validate(s);
    if (!v.ok()) return v;
    if (k > 0 && in.segment_limits.empty()) break;  // the same limits on every segment
  }
  return Validation{};
}

/// Plan the motion through `input.positions` (ALGORITHM.md §10). Allocates (the
/// output grows with the number of points). Returns Finished or an error code;
/// `details` receives the offending field and axis.
template <int N>
[[nodiscard]] Result plan_path(const PathInput<N>& in, PathTrajectory<N>& out, Validation* details = nullptr) {
  using detail::LineSegment;
  const Validation v = validate(in);
  if (!v.ok()) {
    if (details) *details = v;
    return v.code;
  }
  const int n = in.axes();
  // Repeated consecutive points are one point.
  std::vector<Vector<N>> pts;
  std::vector<int> index;  // input index of each kept point
  for (std::size_t k = 0; k < in.positions.size(); ++k) {
    if (!pts.empty() && (in.positions[k] - pts.back()).norm() == 0) continue;
    pts.push_back(in.positions[k]);
    index.push_back(static_cast<int>(k));
  }
  detail::PathTrajectoryAccess<N>::clear(out);
  const int m = static_cast<int>(pts.size()) - 1;  // segments
  if (m == 0) {  // nowhere to go: one empty section at rest
    Trajectory<N> t = make_trajectory<N>(n);
    for (int i = 0; i < n; ++i) detail::TrajectoryAccess<N>::profile(t, i).reset(State{pts[0][i], 0, 0});
    detail::PathTrajectoryAccess<N>::append(out, t);
    return Result::Finished;
  }
  std::vector<char> stop(static_cast<std::size_t>(m + 1), 0);  // per kept point
  for (int s : in.stop_at) {
    // A stop at a repeated point applies to the kept point it was merged into (the
    // last kept index <= s): the same position. It used to be dropped silently.
    for (int k = m - 1; k >= 1; --k) {
      if (index[static_cast<std::size_t>(k)] <= s) {
        if (index[static_cast<std::size_t>(k + 1)] > s) stop[static_cast<std::size_t>(k)] = 1;
        break;
      }
    }
  }
  auto seg_limits_index = [&](int kept_segment) {
    // A kept segment between kept points k and k+1 uses the limits of the input segment it starts.
    return index[static_cast<std::size_t>(kept_segment)];
  };

  // A speed factor per via point (1 at the ends); a segment cruises at the line's
  // velocity limit times the smaller factor of its two ends. A tolerance or norm
  // violation at a via point lowers its factor; a stop resets it (a stop needs none).
  std::vector<double> via_speed(static_cast<std::size_t>(m + 1), 1.0);
  // Stopping at every via point at full speed: the reference the path must not exceed.
  double stop_total = 0;
  {
    LineSegment<N> full;
    for (int k = 0; k < m; ++k) {
      const Result r = detail::plan_segment(in, seg_limits_index(k), pts[static_cast<std::size_t>(k)],
                                            pts[static_cast<std::size_t>(k + 1)], 1.0, full);
      if (r != Result::Finished) {
        if (details) {
          *details = detail::segment_failure(in, r, seg_limits_index(k), index[static_cast<std::size_t>(k + 1)],
                                             pts[static_cast<std::size_t>(k)], pts[static_cast<std::size_t>(k + 1)]);
        }
        return r;
      }
      stop_total += full.line.duration();
    }
  }
  auto speed_of = [&](int k) {
    return std::fmin(via_speed[static_cast<std::size_t>(k)], via_speed[static_cast<std::size_t>(k + 1)]);
  };
  std::vector<LineSegment<N>> seg(static_cast<std::size_t>(m));
  std::vector<Trajectory<N>> trans(static_cast<std::size_t>(m + 1), make_trajectory<N>(n));
  std::vector<TransitionReport<N>> reports(static_cast<std::size_t>(m + 1));
  Input<N> ti = make_input<N>(n);
  auto attempt = [&]() -> Result {
  detail::PathTrajectoryAccess<N>::clear(out);
  detail::PathTrajectoryAccess<N>::set_stop_duration(out, stop_total);
  // Each failing via point is slowed by 0.7 until its factor is below 1e-3 (20
  // rounds), then stopped at. A via point can start failing only once a neighbour
  // has been slowed or stopped (its segments speed up again when the neighbour
  // becomes a stop), so on a run of via points the rounds add up: four collinear
  // via points with corner_tolerance 0, each missing its point by a rounding of
  // 1e-17, took 17 rounds each, and a cap of 60 rounds answered
  // ErrorPathTolerance (fuzzing) although stopping always meets a tolerance
  // (docs/errors.md). After kSlowRounds every via point that still fails is
  // stopped at at once; a stop never fails, so each further round stops at least
  // one more via point and the loop ends within m more rounds.
  constexpr int kSlowRounds = 60;
  for (int iteration = 0;; ++iteration) {
    const bool last_resort = iteration >= kSlowRounds;
    for (int k = 0; k < m; ++k) {
      const Result r = detail::plan_segment(in, seg_limits_index(k), pts[static_cast<std::size_t>(k)],
                                            pts[static_cast<std::size_t>(k + 1)], speed_of(k),
                                            seg[static_cast<std::size_t>(k)]);
      if (r != Result::Finished) {
        if (details) {
          *details = detail::segment_failure(in, r, seg_limits_index(k), index[static_cast<std::size_t>(k + 1)],
                                             pts[static_cast<std::size_t>(k)], pts[static_cast<std::size_t>(k + 1)]);
        }
        return r;
      }
    }
    bool redo = false;
    for (int k = 1; k < m; ++k) {  // via point k between segments k-1 and k
      TransitionReport<N>& rep = reports[static_cast<std::size_t>(k)];
      rep.via = index[static_cast<std::size_t>(k)];
      rep.stopped = stop[static_cast<std::size_t>(k)] != 0;
      rep.speed_factor = via_speed[static_cast<std::size_t>(k)];
      const LineSegment<N>& a = seg[static_cast<std::size_t>(k - 1)];
      const LineSegment<N>& b = seg[static_cast<std::size_t>(k)];
      rep.t_stop = a.t_dec + b.t_acc;
      // A stop has no transition: its report says so the same way whether stop_at
      // asked for it or a corner that could not be kept made it (TransitionReport).
      // A via turned into a stop after a failed attempt kept that attempt's t_imp
      // (0.57 s), v_in, v_out, distance, t_opt and feasible sets, where a requested
      // stop reported t_imp = 0 (and left the vectors unset).
      auto as_stop = [n](TransitionReport<N>& r) {
        r.stopped = true;
        r.v_in = Vector<N>::Zero(n);
        r.v_out = Vector<N>::Zero(n);
        r.distance = Vector<N>::Zero(n);
        r.t_opt = Vector<N>::Zero(n);
        r.t_imp = 0;
        r.feasible.clear();
        r.corner_deviation = 0;
      };
      if (rep.stopped) {
        as_stop(rep);
        continue;
      }
      const Vector<N>& P = pts[static_cast<std::size_t>(k)];
      ti.current_position = P - a.u * a.d_dec;
      ti.current_velocity = a.u * a.v_peak;
      ti.current_acceleration.setZero();
      ti.target_position = P + b.u * b.d_acc;
      ti.target_velocity = b.u * b.v_peak;
      ti.target_acceleration.setZero();
      // The transition spans both segments: it gets the tighter of their per-axis limits.
      const Input<N> la = detail::segment_input(in, seg_limits_index(k - 1), a.from, a.to);
      const Input<N> lb = detail::segment_input(in, seg_limits_index(k), b.from, b.to);
      detail::transition_limits(in, la, lb, ti);
      ti.synchronization = Synchronization::Time;
      ti.duration_sets = DurationSets::All;  // reported per axis (the paper's Fig. 9)
      Trajectory<N>& t = trans[static_cast<std::size_t>(k)];
      Validation tv;
      const Result r = calculate(ti, t, &tv);
      bool ok = r == Result::Finished;
      if (ok) {
        rep.v_in = ti.current_velocity;
        rep.v_out = ti.target_velocity;
        rep.distance = ti.target_position - ti.current_position;
        rep.t_opt = t.independent_min_durations();
        rep.t_imp = t.duration();
        rep.feasible.clear();
        for (int i = 0; i < n; ++i) rep.feasible.push_back(t.duration_set(i));
        rep.corner_deviation = detail::closest_approach(t, P);
        ok = rep.corner_deviation <= in.corner_tolerance * (1 + 1e-9) &&
             (!in.norm_limits || detail::within_norms(t, *in.norm_limits));
      }
      if (!ok) {
        // Too wide a corner (or too fast for the norm limits): slow down around it,
        // or, when that no longer helps, stop at the via point.
        if (last_resort || rep.speed_factor < 1e-3) {
          stop[static_cast<std::size_t>(k)] = 1;
          via_speed[static_cast<std::size_t>(k)] = 1.0;
          as_stop(rep);
        } else {
          via_speed[static_cast<std::size_t>(k)] *= 0.7;
        }
        redo = true;
      }
    }
    if (!redo) break;
  }

  // Assemble: for each segment its body (accel if its start is a stop, cruise,
  // decel if its end is a stop), with the transitions in between.
  Vector<N> p = pts[0], vel = Vector<N>::Zero(n), acc = Vector<N>::Zero(n);
  auto end_state = [&](const Trajectory<N>& t) {
    for (int i = 0; i < n; ++i) {
      const State& s = t.profile(i).end_state();
      p[i] = s.position;
      vel[i] = s.velocity;
      acc[i] = s.acceleration;
    }
  };
  for (int k = 0; k < m; ++k) {
    const LineSegment<N>& s = seg[static_cast<std::size_t>(k)];
    const bool start_stop = k == 0 || stop[static_cast<std::size_t>(k)];
    const bool end_stop = k == m - 1 || stop[static_cast<std::size_t>(k + 1)];
    int a_end, c_end;
    detail::phase_ranges(s, a_end, c_end);
    const int first = start_stop ? 0 : a_end;
    const int last = end_stop ? s.line.phase_count() : c_end;
    if (start_stop) {
      // A stop is exactly at the point, and at rest: the body before it ends with the
      // rounding of its velocity and acceleration (-4.3e-19 on a rotation coordinate of
      // a pose path, fuzz_pose 4310db07…), which the next body would otherwise carry on
      // for its whole duration (7.7e11 s there: 3.3e-7 rad off at the end).
      p = s.from;
      vel.setZero();
      acc.setZero();
    }
    if (last > first || k == 0) {
      Trajectory<N> body = make_trajectory<N>(n);
      detail::line_part(s, first, last, p, vel, acc, body);
      detail::PathTrajectoryAccess<N>::append(out, body);
      end_state(body);
    }
    if (k + 1 < m && !stop[static_cast<std::size_t>(k + 1)]) {
      // Re-plan the transition from the exact end state of the body, so that the
      // sections meet without even a rounding jump.
      Trajectory<N>& t = trans[static_cast<std::size_t>(k + 1)];
      ti.current_position = p;
      ti.current_velocity = vel;
      ti.current_acceleration = acc;
      const LineSegment<N>& b = seg[static_cast<std::size_t>(k + 1)];
      const Vector<N>& P = pts[static_cast<std::size_t>(k + 1)];
      ti.target_position = P + b.u * b.d_acc;
      ti.target_velocity = b.u * b.v_peak;
      ti.target_acceleration.setZero();
      const Input<N> la = detail::segment_input(in, seg_limits_index(k), s.from, s.to);
      const Input<N> lb = detail::segment_input(in, seg_limits_index(k + 1), b.from, b.to);
      detail::transition_limits(in, la, lb, ti);
      ti.minimum_duration = reports[static_cast<std::size_t>(k + 1)].t_imp;
      // The transition of the planning pass, from the planned body end state: kept
      // in case the re-plan from the exact state fails (fuzzing: a t_imp on the edge
      // of a blocked interval that the rounding-level change of the start state
      // moves). Using it costs a jump of rounding size, not the whole path.
      const Trajectory<N> planned = t;
      Validation tv;
      const Result r = calculate(ti, t, &tv);
      ti.minimum_duration = 0;
      if (r == Result::ErrorOutOfRange) {
        // Named by the via point whose transition it is (the transition's own
        // target_position is no field of the input: "the motion for target_position =
        // 3.37" named none the caller gave).
        if (details) {
          *details = Validation{r, Field::IntermediatePositions, tv.axis, static_cast<double>(index[static_cast<std::size_t>(k + 1)]), 0.0};
        }
        return r;
      }
      if (r != Result::Finished) {
        // Only when the planned transition does start where the body ended (within
        // rounding); otherwise the path cannot be joined and the failure stands.
        Vector<N> p0 = p, v0 = vel, a0 = acc;
        planned.at_time(0.0, p0, v0, a0);
        const double scale = 1 + p.cwiseAbs().maxCoeff() + vel.cwiseAbs().maxCoeff() + acc.cwiseAbs().maxCoeff();
        const double gap = (p0 - p).cwiseAbs().maxCoeff() + (v0 - vel).cwiseAbs().maxCoeff() +
                           (a0 - acc).cwiseAbs().maxCoeff();
        if (!(planned.duration() > 0) || !(gap <= 1e-9 * scale)) {
          if (details) *details = tv;
          return Result::ErrorNoSolution;
        }
        t = planned;
      }
      reports[static_cast<std::size_t>(k + 1)].start_time = out.duration();
      detail::PathTrajectoryAccess<N>::append(out, t);
      // The next body starts from the transition's exact target (the transition
      // reaches it within the end-state tolerances): a residual acceleration of
      // 1e-13 would otherwise drift the cruise past the velocity limit.
      p = ti.target_position;
      vel = ti.target_velocity;
      acc.setZero();
    } else if (k + 1 < m) {
      reports[static_cast<std::size_t>(k + 1)].start_time = out.duration();  // the stop, at the end of the body
    }
  }
  for (int k = 1; k < m; ++k) detail::PathTrajectoryAccess<N>::transitions(out).push_back(reports[static_cast<std::size_t>(k)]);
  return Result::Finished;
  };
  Result r = attempt();
  if (r != Result::Finished || out.duration() <= stop_total * (1 + 1e-12)) return r;
  // Slowing down for a tolerance or a norm limit cost more than stopping: stop at
  // the slowed via points instead (and, should that still be slower, everywhere).
  for (int round = 0; round < 2; ++round) {
    for (int k = 1; k < m; ++k) {
      if (round == 1 || via_speed[static_cast<std::size_t>(k)] < 1) {
        stop[static_cast<std::size_t>(k)] = 1;
        via_speed[static_cast<std::size_t>(k)] = 1;
      }
    }
    r = attempt();
    if (r != Result::Finished || out.duration() <= stop_total * (1 + 1e-12)) return r;
  }
  return r;
}

}  // namespace softmotion
