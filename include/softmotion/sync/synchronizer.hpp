// softmotion — the offline N-axis calculation (ALGORITHM.md §9, paper §III-B).
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include "softmotion/core/result.hpp"
#include "softmotion/core/tolerance.hpp"
#include "softmotion/detail/phase_sync.hpp"
#include "softmotion/solver/solver.hpp"
#include "softmotion/sync/input.hpp"
#include "softmotion/sync/trajectory.hpp"

namespace softmotion {

namespace detail {

/// The one-axis problem of `axis` (a velocity-controlled axis keeps its position free).
template <int N>
inline AxisProblem axis_problem(const Input<N>& in, int i) noexcept {
  AxisProblem p;
  p.current = State{in.current_position[i], in.current_velocity[i], in.current_acceleration[i]};
  p.target = State{in.target_position[i], in.target_velocity[i], in.target_acceleration[i]};
  p.limits.max_velocity = in.max_velocity[i];
  p.limits.max_acceleration = in.max_acceleration[i];
  p.limits.max_jerk = in.max_jerk[i];
  p.limits.min_velocity = in.min_velocity ? (*in.min_velocity)[i] : -in.max_velocity[i];
  p.limits.min_acceleration = in.min_acceleration ? (*in.min_acceleration)[i] : -in.max_acceleration[i];
  if (in.interface_of(i) == ControlInterface::Velocity) p.target.position = p.current.position;
  p.require_holdable_target = in.require_holdable_target;
  return p;
}

inline bool enum_ok(int v, int n) noexcept { return v >= 0 && v < n; }

/// Whether an axis takes part in the common duration.
template <int N>
bool synchronised(const Input<N>& in, int i) noexcept {
  switch (in.synchronization) {
    case Synchronization::None: return false;
    case Synchronization::TimeIfNecessary: return in.target_velocity[i] != 0 || in.target_acceleration[i] != 0;
    default: return true;
  }
}

/// How far a profile's duration d may lie from T for the profile to be taken as
/// lasting T: 1e-9 relative, but with durations discrete (`period` > 0) never more
/// than 1e-7 of a control period: at T = 1567 s and a period of 1e-6 s, 1e-9 T is
/// 1.5 periods, and an optimum kept for T left the trajectory off the grid
/// (fuzzing). `period` 0: continuous durations. Never less than 2 eps T (one or
/// two ulps of T, what the running sum of a profile's phases rounds by): at
/// T = 1e5 s a period of 1e-6 s gives 1e-13 s, below an ulp of T (1.5e-11 s), and
/// an optimum one ulp past 100002 s counted as not lasting it, so the grid took
/// 100002.000001 s where 100002 s was common (fuzz_sync 1bdb213d).
inline double lasting_band(double T, double period) noexcept {
  const double rel = 1e-9 * (T > 1 ? T : 1);
  const double band = period > 0 && 1e-7 * period < rel ? 1e-7 * period : rel;
  const double ulps = 2 * std::numeric_limits<double>::epsilon() * T;
  return band > ulps ? band : ulps;
}

/// Axis accepts duration T: inside its set, or within rounding of its own optimum
/// (which then serves for T: lasting_band, the same band calculate() keeps an
/// optimum within). With a period the band is the discrete one: a multiple 1e-9 s
/// past an optimum of 0.499999999 s is 1e-6 periods of 1 ms past it, beyond the
/// 1e-7 periods within which the optimum is kept, so only step 2 could serve it,
/// and the set, blocked from the optimum on, said it cannot; accepted on the wider
/// band, calculate() answered ErrorNoSolution (fuzz_sync 80d0f0e1).
inline bool accepts(const DurationSet& s, double t_opt, double T, double period = 0) noexcept {
  return s.contains(T) || std::fabs(T - t_opt) <= lasting_band(T, period);
}

/// A velocity limit that is nonzero but lies within the solver's own excess over
/// the limits of zero (tolerance::kLimitSolver scaled by the larger velocity
/// limit): the axis's motion is not resolved by the tolerances. With v_max = 5e11
/// the excess is 0.25, and v_min = -8.8e-7 is not a limit at that scale: the
/// closed-form rest-to-rest optimum that keeps it takes 5.66e6 s back over 5 units,
/// the general search (which a duration set runs) a 614-s motion whose velocity
/// goes far below v_min, within the excess, and calculate(), with the first for four such axes, refused to
/// stretch resting axes to 5.66e6 s where the sets had 614 s in common (fuzz_sync
/// 6a91ad29). Field::MinVelocity or MaxVelocity when so, else Field::None. Asked
/// only where calculate() already fails.
inline Field unresolved_velocity_limit(const AxisLimits& l) noexcept {
  const double tol = tolerance::scaled(tolerance::kLimitSolver, std::fmax(l.max_velocity, -l.min_velocity));
  if (l.min_velocity < 0 && -l.min_velocity < tol) return Field::MinVelocity;
  if (l.max_velocity > 0 && l.max_velocity < tol) return Field::MaxVelocity;
  return Field::None;
}

/// Conservative per-axis form of norm limits (used when the motion is not a line):
/// |x| <= sqrt(n) max_i |x_i|, so per-axis limits norm/sqrt(n) keep every norm
/// within its limit.
inline void apply_norm_per_axis(AxisLimits& l, const NormLimits& nl, int axes) noexcept {
  const double k = 1 / std::sqrt(static_cast<double>(axes));
  l.max_velocity = std::fmin(l.max_velocity, nl.max_velocity * k);
  l.min_velocity = std::fmax(l.min_velocity, -nl.max_velocity * k);
  l.max_acceleration = std::fmin(l.max_acceleration, nl.max_acceleration * k);
  l.min_acceleration = std::fmax(l.min_acceleration, -nl.max_acceleration * k);
  l.max_jerk = std::fmin(l.max_jerk, nl.max_jerk * k);
}

/// Smallest k dt >= T, allowing T to exceed k dt by lasting_band(T, dt) (at most
/// 1e-7 periods, or 2 eps T where that is more): the band within which an optimum lasting T is kept for k dt, so
/// that the two agree. With 1e-9 periods instead, an optimum one ulp past
/// 100002 s (1.5e-8 periods of 1 ms) went to the next multiple, 100002.001 s,
/// while 100002 s was common to every axis (fuzz_sync ca3408a1).
/// k = 0 for T = 0: a motion already at its target lasts no period (the fuzzers'
/// "smaller multiple 0 is common").
inline double next_multiple(double T, double dt) noexcept {
  // (T = inf, no feasible duration left, stays inf: its band is inf too, and
  // inf - inf made k NaN, T = 0, a line whose set ends at 3.5e-13 s answered T = 0
  // for a minimum duration of 0.078 s: fuzz_sync c532d160.)
  if (!(T < std::numeric_limits<double>::infinity())) return T;
  const double k = std::ceil((T - lasting_band(T, dt)) / dt);
  return (k > 0 ? k : 0.0) * dt;
}

/// Whether a profile of duration `d`, solved for the multiple `T` of the control
/// period `dt`, ends on the grid: within 1e-6 periods plus the rounding of its
/// running sum of `phases` phases ((phases + 1) eps T / 2, Profile::append), the
/// grid's promise (docs/reliability.md, the fuzz checker's test of T*). Inside the
/// supported range step 2 lasts T to a few ulps; beyond it, T* = 6.1e5 s on a 1-us
/// grid, step 2's velocity pulse lasted T - 1.1e-7 s (1.7e-13 of T, within its own
/// 1e-9 band but 0.11 periods off the grid: fuzz_sync 94f51ba9). Asked only with
/// discrete durations, once per synchronised axis at the end.
inline bool on_grid(double d, double T, double dt, int phases) noexcept {
  return std::fabs(d - T) <= 1e-6 * dt + (phases + 1) * 0.5 * std::numeric_limits<double>::epsilon() * T;
}

/// The straight line's profile of duration T (`line` holds its optimum, which does
/// not last T), stepping T just past a set edge where step 2 refuses by rounding,
/// as the time synchronisation does for an axis: next_feasible() returns the upper
/// edge of a blocked interval, the duration of an extremal, where step 2 may refuse
/// (fuzz_sync 8e7a8d69: the edge 3999.0138390542634 s refused, 4e-6 s past it
/// finished; e3e02f40 at 17.778509202 s). At most four steps of 1e-9 T + 1e-12,
/// each still accepted by the set; T is updated to the duration answered. Off the
/// common path: only a refusal steps.
template <int N>
Result stretch_line(const LineProblem<N>& lp, const DurationSet& set, Profile& line, double& T, double period) noexcept {
  const double t_opt = line.duration();
  Result r = solve_for_duration(lp.line, T, line);
  for (int bump = 0; bump < 4 && r == Result::ErrorDurationInfeasible; ++bump) {
    double next = T * (1 + 1e-9) + 1e-12;
    if (period > 0) next = next_multiple(next, period);
    if (!(next <= tolerance::kMaxDuration) || !accepts(set, t_opt, next, period)) break;
    T = next;
    r = solve_for_duration(lp.line, T, line);
  }
  return r;
}

/// Whether the duration set of a motion is [T, inf) from its optimum `optimum` (of T) on
/// without computing it: true when the motion starts at rest (it can wait there
/// first), or ends at rest after an optimum that moves (it can wait at the target).
/// Not for an optimum of zero length that ends at rest only within the tolerances
/// (a start moving at 4.3e-4 at its target, where the velocity tolerance is 9e-3):
/// that hold drifts off the target (by 1e-4 after 0.24 s at p = 1e4), and until a
/// motion that brakes and comes back fits (0.58 s) no duration is feasible — the
/// one-axis set's blocked interval (fill_duration_set), which calculate() had
/// replaced by [0, inf) and then refused with ErrorNoSolution the common duration
/// it had chosen inside it (fuzz_sync).
/// "Moves" means after the brake pre-profile: `optimum` has a phase past it. A
/// brake that ends within the tolerances of a resting target is that hold too,
/// though it lasts: a forward-only axis at v = -3.9e-16, a = -0.17 brakes for
/// 4.9e-4 s to v = 0, a = +0.17, within tol_a = 100 of a_f = 0 (a_min = -1e12),
/// and that state drifts off the target after 4.1e-5 s, the next motion taking
/// 1.08e-3 s; the set blocks (5.29e-4, 1.08e-3), which the test on the duration
/// alone (t_opt > 0) replaced by [t_opt, inf) (fuzz_sync 0c402719, 5ca2eac4).
inline bool resting_set_is_known(const AxisProblem& ap, const Profile& optimum) noexcept {
  // With & and |, not && and ||: whether a start is at rest varies from problem to
  // problem, and the short-circuit branches were mispredicted.
  return ((ap.current.velocity == 0) & (ap.current.acceleration == 0)) |
         ((ap.target.velocity == 0) & (ap.target.acceleration == 0) &
          (optimum.phase_count() > optimum.brake_phase_count()));
}

/// The nine vectors of an input that always have one entry per axis (validate()
/// names their fields in this order).
template <int N>
std::array<const Vector<N>*, 9> per_axis_vectors(const Input<N>& in) noexcept {
  return {&in.current_position, &in.current_velocity, &in.current_acceleration,
          &in.target_position,  &in.target_velocity,  &in.target_acceleration,
          &in.max_velocity,     &in.max_acceleration, &in.max_jerk};
}

/// A single axis at its own optimum, validated and solved in one pass
/// (solve_lone_axis): the commonest call, for which the general path's
/// bookkeeping cost as much as the closed form. True when it answered (the
/// trajectory filled as the general path fills it); false: take the general path
/// (several axes, options that shape the duration, an input that is not plainly
/// valid, or a refusal, which the general path reports with its field).
template <int N>
bool lone_axis_lane(const Input<N>& in, Trajectory<N>& traj) noexcept {
  using Access = TrajectoryAccess<N>;
  if constexpr (N == Dynamic) {
    for (const Vector<N>* v : per_axis_vectors(in)) {
      if (v->size() != 1) return false;
    }
    if ((in.min_velocity && in.min_velocity->size() != 1) || (in.min_acceleration && in.min_acceleration->size() != 1) ||
        traj.axes() != 1) {
      return false;
    }
  }
  if (in.norm_limits || in.per_axis_control_interface ||
      in.duration_discretization != DurationDiscretization::Continuous || in.duration_sets != DurationSets::AsNeeded ||
      !(in.synchronization == Synchronization::Time || in.synchronization == Synchronization::TimeIfNecessary ||
        in.synchronization == Synchronization::None) ||
      !(in.control_interface == ControlInterface::Position || in.control_interface == ControlInterface::Velocity) ||
      !(in.minimum_duration >= 0 && in.minimum_duration <= tolerance::kMaxDuration)) {
    return false;
  }
  const bool velocity = in.control_interface == ControlInterface::Velocity;
  // A velocity axis ignores its target position, which validate() still checks.
  if (velocity && !(std::fabs(in.target_position[0]) <= tolerance::kMaxMagnitude)) return false;
  const AxisProblem ap = axis_problem(in, 0);
  Profile& prof = Access::profile(traj, 0);
  if (solve_lone_axis(ap, velocity, prof, Access::prepared(traj, 0)) != Result::Finished) return false;
  const double T = prof.duration();
  if (!(T >= in.minimum_duration)) return false;
  // A motion that starts or ends at rest can wait there: its set is [T, inf).
  // (Not a moving start already at its resting target within the tolerances: its
  // optimum, lasting 0, holds the start state, which drifts off the target, so its
  // set is blocked from the hold's end on: resting_set_is_known.)
  const bool at_rest = resting_set_is_known(ap, prof);
  Access::set(traj, 0) = DurationSet{T, 0, {}};
  Access::set_known(traj, 0, at_rest);
  Access::min_durations(traj)[0] = T;
  Access::finish(traj, T, in.synchronization, false);
  return true;
}

}  // namespace detail

/// Check an input: sizes, finite values, limits, targets, options. Never allocates.
/// The report names the field and the axis (`describe()` turns it into text).
template <int N>
[[nodiscard]] Validation validate(const Input<N>& in) noexcept {
  const int n = in.axes();
  if (n < 1) return Validation{Result::ErrorSizeMismatch, Field::CurrentPosition, -1, 0.0, 1.0};
  const std::array<const Vector<N>*, 9> vectors = detail::per_axis_vectors(in);
  const Field fields[9] = {Field::CurrentPosition, Field::CurrentVelocity, Field::CurrentAcceleration,
                           Field::TargetPosition,  Field::TargetVelocity,  Field::TargetAcceleration,
                           Field::MaxVelocity,     Field::MaxAcceleration, Field::MaxJerk};
  for (int k = 0; k < 9; ++k) {
    if (vectors[k]->size() != n) {
      return Validation{Result::ErrorSizeMismatch, fields[k], -1, static_cast<double>(vectors[k]->size()),
                        static_cast<double>(n)};
    }
  }
  if (in.min_velocity && in.min_velocity->size() != n) {
    return Validation{Result::ErrorSizeMismatch, Field::MinVelocity, -1, static_cast<double>(in.min_velocity->size()),
                      static_cast<double>(n)};
  }
  if (in.min_acceleration && in.min_acceleration->size() != n) {
    return Validation{Result::ErrorSizeMismatch, Field::MinAcceleration, -1,
                      static_cast<double>(in.min_acceleration->size()), static_cast<double>(n)};
  }
  if (in.per_axis_control_interface) {
    const int m = detail::axis_count(*in.per_axis_control_interface);
    if (m != n) {
      return Validation{Result::ErrorSizeMismatch, Field::PerAxisControlInterface, -1, static_cast<double>(m),
                        static_cast<double>(n)};
    }
    for (int i = 0; i < n; ++i) {
      if (!detail::enum_ok(static_cast<int>((*in.per_axis_control_interface)[static_cast<std::size_t>(i)]), 2)) {
        return Validation{Result::ErrorInvalidOption, Field::PerAxisControlInterface, i, 0.0, 0.0};
      }
    }
  }
  if (!detail::enum_ok(static_cast<int>(in.synchronization), 4)) {
    return Validation{Result::ErrorInvalidOption, Field::Synchronization, -1, static_cast<double>(in.synchronization), 0.0};
  }
  if (!detail::enum_ok(static_cast<int>(in.control_interface), 2)) {
    return Validation{Result::ErrorInvalidOption, Field::ControlInterface, -1,
                      static_cast<double>(in.control_interface), 0.0};
  }
  if (!detail::enum_ok(static_cast<int>(in.duration_discretization), 2)) {
    return Validation{Result::ErrorInvalidOption, Field::DurationDiscretization, -1,
                      static_cast<double>(in.duration_discretization), 0.0};
  }
  if (!detail::enum_ok(static_cast<int>(in.duration_sets), 2)) {
    return Validation{Result::ErrorInvalidOption, Field::DurationSets, -1, static_cast<double>(in.duration_sets), 0.0};
  }
  if (!std::isfinite(in.minimum_duration) || in.minimum_duration < 0 || in.minimum_duration > tolerance::kMaxDuration) {
    return Validation{Result::ErrorInvalidDuration, Field::MinimumDuration, -1, in.minimum_duration,
                      tolerance::kMaxDuration};
  }
  if (in.duration_discretization == DurationDiscretization::Discrete &&
      !tolerance::valid_control_period(in.control_period)) {
    return Validation{Result::ErrorInvalidControlPeriod, Field::ControlPeriod, -1, in.control_period, 0.0};
  }
  if (in.norm_limits) {
    const double v[3] = {in.norm_limits->max_velocity, in.norm_limits->max_acceleration, in.norm_limits->max_jerk};
    const Field f[3] = {Field::NormMaxVelocity, Field::NormMaxAcceleration, Field::NormMaxJerk};
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(v[k])) return Validation{Result::ErrorNotFinite, f[k], -1, v[k], 0.0};
      if (!(v[k] > 0) || v[k] > tolerance::kMaxMagnitude) return Validation{Result::ErrorInvalidLimit, f[k], -1, v[k], 0.0};
      if (v[k] < tolerance::kMinLimit) return Validation{Result::ErrorOutOfRange, f[k], -1, v[k], tolerance::kMinLimit};
    }
  }
  for (int i = 0; i < n; ++i) {
    if (in.interface_of(i) == ControlInterface::Velocity) {
      // A velocity-controlled axis ignores its target position, but a NaN or a huge
      // value there is a mistake in the caller's data, not something to accept
      // silently (the CLI refuses it too).
      const double x = in.target_position[i];
      if (!std::isfinite(x)) return Validation{Result::ErrorNotFinite, Field::TargetPosition, i, x, 0.0};
      if (std::fabs(x) > tolerance::kMaxMagnitude) {
        return Validation{Result::ErrorOutOfRange, Field::TargetPosition, i, x, tolerance::kMaxMagnitude};
      }
    }
    const Validation v = validate(detail::axis_problem(in, i), i);
    if (!v.ok()) return v;
  }
  return Validation{};
}

namespace detail {
/// Phase synchronisation (paper §III-B): when the data are collinear, one 1-D motion
/// along the line, written onto every axis. True when it answered (the trajectory
/// filled, Synchronization::Phase); false when there is no straight line within
/// every axis's own limits, and calculate() synchronises in time instead: data that
/// are not collinear, a velocity-controlled axis, a line problem the 1-D solver
/// refuses, a duration it cannot take, or an axis taken past its own limits
/// (line_axis_within_limits). The line's limits mix the axes' limits, so a start
/// inside every axis's own limits can lie outside the line's admissible set, and the
/// line's brake would take an axis past its velocity limit: that answer is refused.
template <int N>
bool straight_line(const Input<N>& in, Trajectory<N>& traj) noexcept {
  using Access = detail::TrajectoryAccess<N>;
  const int n = in.axes();
  for (int i = 0; i < n; ++i) {
    if (in.interface_of(i) != ControlInterface::Position) return false;
  }
  LineProblem<N> lp;
  if (!make_line<N>(in, lp) || !validate(lp.line).ok()) return false;
  Profile line;
  DurationSet set;
  if (solve_min_time(lp.line, line, &set) != Result::Finished) return false;
  const bool discrete = in.duration_discretization == DurationDiscretization::Discrete;
  const double period = discrete ? in.control_period : 0.0;
  double T = std::fmax(line.duration(), in.minimum_duration);
  for (int it = 0; it < 16; ++it) {
    if (discrete) T = next_multiple(T, in.control_period);
    if (accepts(set, line.duration(), T, period)) break;
    T = set.next_feasible(T);
  }
  // (Not stretched beyond the longest supported duration, as no axis is below.)
  const bool stretch = std::fabs(T - line.duration()) > lasting_band(T, period);
  if (!std::isfinite(T) || (T > tolerance::kMaxDuration && stretch) || !accepts(set, line.duration(), T, period)) {
    return false;
  }
  if (stretch && (stretch_line(lp, set, line, T, period) != Result::Finished ||
                  (discrete && !on_grid(line.duration(), T, period, line.phase_count())))) {
    return false;
  }
  for (int i = 0; i < n; ++i) {
    Profile& prof = Access::profile(traj, i);
    write_line_axis(line, State{in.current_position[i], in.current_velocity[i], in.current_acceleration[i]}, lp.u[i],
                    prof);
    // The line's brake (a line start outside its admissible set) is an axis's own
    // only where that axis starts outside its own: every other axis keeps its limits
    // from the start on.
    const AxisProblem ap = axis_problem(in, i);
    const bool outside = !holdable(ap.current, ap.limits);
    if (!line_axis_within_limits(prof, ap.limits, outside ? prof.brake_phase_count() : 0)) return false;
    Access::set(traj, i) = set;
    Access::set_known(traj, i, true);
  }
  // Each axis's own optimum is reported for information (independent_min_durations).
  for (int i = 0; i < n; ++i) {
    Profile own;
    Access::min_durations(traj)[i] = solve_min_time(axis_problem(in, i), own) == Result::Finished
                                         ? own.duration()
                                         : std::numeric_limits<double>::quiet_NaN();
  }
  Access::finish(traj, T, Synchronization::Phase, false);
  return true;
}

/// calculate() past the lone-axis lane: every input. Kept out of line so that
/// the lane's callers do not pay this function's register saves.
template <int N>
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
Result calculate_general(const Input<N>& in, Trajectory<N>& traj, Validation* details) noexcept {
  using Access = detail::TrajectoryAccess<N>;
  auto fail = [&](Result r, Field f, int axis, double value) {
    if (details) *details = Validation{r, f, axis, value, 0.0};
    return r;
  };
  const Validation v = validate(in);
  if (!v.ok()) {
    if (details) *details = v;
    return v.code;
  }
  const int n = in.axes();
  // A refusal no step explains: beyond the supported range double precision's
  // limit, ErrorOutOfRange named after what lies beyond it (the duration T itself,
  // or the first axis whose motion does, with its target position); inside it a bug.
  auto no_solution = [&](Field f, int axis, double T) noexcept {
    if (T > 1e4) return fail(Result::ErrorOutOfRange, Field::Duration, -1, T);  // the supported durations
    for (int i = 0; i < n; ++i) {
      if (detail::beyond_supported_range(detail::axis_problem(in, i), 0)) {
        return fail(Result::ErrorOutOfRange, Field::TargetPosition, i, in.target_position[i]);
      }
    }
    return fail(Result::ErrorNoSolution, f, axis, T);
  };
  if constexpr (N == Dynamic) {
    if (traj.axes() != n) traj.resize(n);
  }
  const bool discrete = in.duration_discretization == DurationDiscretization::Discrete;
  const double period = discrete ? in.control_period : 0.0;  // for lasting_band: 0 when continuous
  // A profile of duration d is taken as lasting T within lasting_band.
  auto lasts = [&](double d, double T) noexcept { return std::fabs(T - d) <= detail::lasting_band(T, period); };

  // Phase synchronisation: one motion along the line when there is one within
  // every axis's limits (straight_line), else Time, reported by synchronization().
  bool norm_per_axis = false;
  if (in.synchronization == Synchronization::Phase) {
    if (detail::straight_line<N>(in, traj)) return Result::Finished;
    norm_per_axis = in.norm_limits.has_value();
  }

  // Every other mode: each axis on its own first.
  const Synchronization applied =
      in.synchronization == Synchronization::Phase ? Synchronization::Time : in.synchronization;
  const bool all_sets = in.duration_sets == DurationSets::All;
  auto problem_of = [&](int i) noexcept {
    AxisProblem ap = detail::axis_problem(in, i);
    if (norm_per_axis) detail::apply_norm_per_axis(ap.limits, *in.norm_limits, n);
    return ap;
  };
  auto velocity_axis = [&](int i) noexcept { return in.interface_of(i) == ControlInterface::Velocity; };
  // validate(in) checked every axis problem; the norm limits change the limits after that.
  const bool validated = !norm_per_axis;
  auto solve_optimal = [&](int i, const AxisProblem& ap, Profile& prof, DurationSet* want) noexcept {
    if (velocity_axis(i)) {
      return validated ? detail::solve_velocity_prevalidated(ap.current, ap.target.velocity, ap.target.acceleration,
                                                             ap.limits, prof, want)
                       : solve_velocity(ap.current, ap.target.velocity, ap.target.acceleration, ap.limits, prof, want);
    }
    return validated ? detail::solve_min_time_keep(ap, prof, want, Access::prepared(traj, i))
                     : solve_min_time(ap, prof, want);
  };
  // An axis's set-up kept by step 1 (position axes of a validated input, not on
  // the rest-to-rest lane), so that step 2 and the duration set do not redo it.
  auto kept = [&](int i) noexcept { return validated && !velocity_axis(i) && Access::prepared(traj, i).ready; };
  // A profile of exactly Ti for axis i (its optimum when Ti is its own minimum).
  auto solve_at = [&](int i, double Ti) noexcept {
    Profile& prof = Access::profile(traj, i);
    const AxisProblem ap = problem_of(i);
    if (lasts(Access::min_durations(traj)[i], Ti)) return solve_optimal(i, ap, prof, nullptr);
    if (velocity_axis(i)) {
      return validated ? detail::solve_velocity_for_duration_prevalidated(ap.current, ap.target.velocity,
                                                                          ap.target.acceleration, ap.limits, Ti, prof)
                       : solve_velocity_for_duration(ap.current, ap.target.velocity, ap.target.acceleration,
                                                     ap.limits, Ti, prof);
    }
    if (kept(i)) return detail::solve_for_duration_kept(Access::prepared(traj, i), Ti, prof, false);
    return validated ? detail::solve_for_duration_prevalidated(ap, Ti, prof) : solve_for_duration(ap, Ti, prof);
  };
  // The duration set of axis i, computed on demand: only when step 2 refused a
  // duration (a blocked interval, or a forward-only axis that cannot wait), since
  // contains(T) is true exactly when step 2 succeeds (tests/property).
  auto ensure_set = [&](int i) noexcept {
    Profile scratch;
    const Result r = kept(i) ? detail::solve_min_time_kept(Access::prepared(traj, i), scratch, &Access::set(traj, i))
                             : solve_optimal(i, problem_of(i), scratch, &Access::set(traj, i));
    Access::set_known(traj, i, r == Result::Finished);
    return r;
  };
  double T = in.minimum_duration;
  double longest = 0;
  int n_synchronised = 0;
  for (int i = 0; i < n; ++i) n_synchronised += detail::synchronised(in, i);
  for (int i = 0; i < n; ++i) {
    const AxisProblem ap = problem_of(i);
    // A motion that starts or ends at rest can wait there, so it takes every
    // duration from its optimum on: its set has no blocked interval
    // (resting_set_is_known: unless the optimum is the zero-length hold of a
    // moving start already at its target, known only once it is solved).
    const bool may_rest = (ap.current.velocity == 0 && ap.current.acceleration == 0) ||
                          (ap.target.velocity == 0 && ap.target.acceleration == 0);
    Profile& prof = Access::profile(traj, i);
    DurationSet& set = Access::set(traj, i);
    DurationSet* want = all_sets && !may_rest ? &set : nullptr;
    if (!validated) {
      // The norm limits, applied per axis, may refuse what the axis's own limits
      // accept: named by that check (its field, axis and bound), not as a position.
      const Validation va = validate(ap, i);
      if (!va.ok()) {
        if (details) *details = va;
        return va.code;
      }
    }
    const Result r = solve_optimal(i, ap, prof, want);
    if (r != Result::Finished) return fail(r, Field::TargetPosition, i, ap.target.position);
    if (!want) set = DurationSet{prof.duration(), 0, {}};
    const bool at_rest = may_rest && resting_set_is_known(ap, prof);
    Access::set_known(traj, i, want != nullptr || at_rest);
    if (all_sets && may_rest && !at_rest) {  // DurationSets::All: the hold's set, blocked interval included
      const Result rs = ensure_set(i);
      if (rs != Result::Finished) return fail(rs, Field::TargetPosition, i, ap.target.position);
    }
    Access::min_durations(traj)[i] = prof.duration();
    if (detail::synchronised(in, i)) T = std::fmax(T, prof.duration());
    longest = std::fmax(longest, prof.duration());
  }

  // One axis at its own optimum (the common single-axis call): nothing to share,
  // and every mode below would keep that profile.
  if (n == 1 && !discrete && longest >= in.minimum_duration) {
    Access::finish(traj, longest, applied, norm_per_axis);
    return Result::Finished;
  }

  if (applied == Synchronization::None) {
    // Independent axes; a minimum duration stretches each axis that is shorter.
    double duration = 0;
    for (int i = 0; i < n; ++i) {
      Profile& prof = Access::profile(traj, i);
      if (prof.duration() < in.minimum_duration) {
        const DurationSet& set = Access::set(traj, i);
        const bool known = traj.has_duration_set(i);
        double Ti = known ? set.next_feasible(in.minimum_duration) : in.minimum_duration;
        Result r = std::isfinite(Ti) ? solve_at(i, Ti) : Result::ErrorDurationInfeasible;
        if (r != Result::Finished && !known) {
          const Result rs = ensure_set(i);
          if (rs != Result::Finished) return fail(rs, Field::TargetPosition, i, in.target_position[i]);
          Ti = set.next_feasible(in.minimum_duration);
          r = std::isfinite(Ti) ? solve_at(i, Ti) : Result::ErrorDurationInfeasible;
        }
        // next_feasible() returns the upper edge of a blocked interval, where step 2
        // may refuse by rounding (the long sweeps: a velocity axis braking from
        // outside its limits, edge 8.7752 s); step just past it, as the time
        // synchronisation below does.
        for (int bump = 0; bump < 4 && r == Result::ErrorDurationInfeasible && std::isfinite(Ti); ++bump) {
          Ti = Ti * (1 + 1e-9) + 1e-12;
          r = solve_at(i, Ti);
        }
        if (!std::isfinite(Ti) || Ti > tolerance::kMaxDuration) {  // (beyond it step 2 refuses: docs/errors.md)
          return fail(Result::ErrorDurationInfeasible, Field::MinimumDuration, i, in.minimum_duration);
        }
        if (r == Result::ErrorOutOfRange) return fail(r, Field::TargetPosition, i, in.target_position[i]);
        if (r != Result::Finished) return no_solution(Field::Duration, i, Ti);
      }
      duration = std::fmax(duration, prof.duration());
    }
    Access::finish(traj, duration, applied, false);
    return Result::Finished;
  }

  if (n_synchronised == 0) {  // TimeIfNecessary with only resting targets: nothing to share
    Access::finish(traj, longest, applied, norm_per_axis);
    return Result::Finished;
  }
  // The smallest duration >= T that every synchronised axis accepts. An axis
  // without a set accepts T when step 2 succeeds at T; when it refuses, the
  // blocked stretch of its set around T (or the whole set) is computed and T
  // moves past it. Each axis can only push T later, so this terminates.
  // Step 2 is tried on the most stretched axes first (shortest own optimum): they
  // are the ones whose blocked intervals refuse T, and each refusal moves T and
  // makes every profile computed before it wasted work (the 7-axis worst cases:
  // 18 step-2 solves in natural order, 10 in this one).
  for (int k = 0; k < n; ++k) {
    int j = k;
    for (; j > 0 && Access::min_durations(traj)[Access::order(traj, j - 1)] > Access::min_durations(traj)[k]; --j) {
      Access::order(traj, j) = Access::order(traj, j - 1);
    }
    Access::order(traj, j) = k;
  }
  int bumps = 0;
  // No common duration left after step 2 refused a duration the sets accepted
  // (a bump past it): beyond the supported range that refusal is double
  // precision's, not the motion's, and the duration stepped over may have been the
  // common one: axis 4's set is the isolated optimum 72446.384437 s, then blocked to
  // 5e13 s, and a refusal there (an axis at 1e12) pushed T past it (fuzz_sync
  // 96f395c2). ErrorOutOfRange on the first synchronised axis beyond the range, as
  // for a refusal no step explains; else ErrorNoCommonDuration.
  auto no_common_duration = [&](Field f, int axis, double at) noexcept {
    for (int i = 0; i < n && bumps > 0; ++i) {
      if (detail::synchronised(in, i) && detail::beyond_supported_range(problem_of(i), 0)) {
        return fail(Result::ErrorOutOfRange, Field::TargetPosition, i, in.target_position[i]);
      }
    }
    return fail(Result::ErrorNoCommonDuration, f, axis, at);
  };
  for (int round = 0; round < n + 8; ++round) {
    for (int it = 0; it < 8 * n + 8; ++it) {
      if (discrete) T = detail::next_multiple(T, in.control_period);
      bool all = true;
      for (int i = 0; i < n && std::isfinite(T); ++i) {
        if (!detail::synchronised(in, i)) continue;
        const DurationSet& set = Access::set(traj, i);
        if (!detail::accepts(set, Access::min_durations(traj)[i], T, period)) {
          T = set.next_feasible(T);
          all = false;
        }
      }
      if (all || !std::isfinite(T)) break;
    }
    if (!std::isfinite(T)) return no_common_duration(Field::None, -1, T);
    // A profile of exactly T for every synchronised axis not already optimal at T.
    int refused = -1;
    bool refused_by_set = false;
    // Two passes: the axes without a duration set first, the only ones that can
    // refuse T (a known set accepted it above); an axis solved in the first pass
    // lasts T and is skipped in the second.
    for (int k = 0; k < 2 * n && refused < 0; ++k) {
      const int i = Access::order(traj, k < n ? k : k - n);
      if (traj.has_duration_set(i) != (k >= n)) continue;
      if (!detail::synchronised(in, i)) continue;
      if (lasts(Access::profile(traj, i).duration(), T)) continue;  // optimal at T, or solved at T
      // No axis is stretched beyond the longest supported duration (an axis whose own
      // optimum is longer still gets it, unsynchronised or alone).
      if (T > tolerance::kMaxDuration) {
        // (Beyond the range: an axis whose velocity limit the tolerances do not
        // resolve may have set T there, unresolved_velocity_limit; that is the answer.)
        for (int a = 0; a < n; ++a) {
          if (!detail::synchronised(in, a)) continue;
          const AxisLimits l = problem_of(a).limits;
          const Field f = detail::unresolved_velocity_limit(l);
          if (f != Field::None) {
            return fail(Result::ErrorOutOfRange, f, a, f == Field::MinVelocity ? l.min_velocity : l.max_velocity);
          }
        }
        return no_common_duration(Field::Duration, i, T);
      }
      Result ri;
      if (kept(i) && !traj.has_duration_set(i) && !lasts(Access::min_durations(traj)[i], T)) {
        // The cheap shapes first; when they do not fit, the duration set decides
        // (a refusal needs it anyway, and it costs about what the extremal
        // profiles of step 2 would: the refusals are a 7-axis calculation's worst
        // case). (An axis without a kept set-up took the rest-to-rest lane, so
        // its set is known, or the input was not validated: solve_at below.)
        ri = detail::solve_for_duration_kept(Access::prepared(traj, i), T, Access::profile(traj, i), true);
        if (ri == Result::Working) {
          // The blocked stretch around T alone when it can be had (the rest of the
          // set's gaps are not tested: a twentieth of a 7-axis worst case); it
          // joins the axis's set, which stays not known (has_duration_set false).
          DurationSet& set = Access::set(traj, i);
          Interval stretch;
          const int b = set.n_blocked < DurationSet::kMaxBlocked
                            ? detail::blocked_stretch_kept(Access::prepared(traj, i), T, stretch)
                            : -1;
          if (b == 0) {
            ri = solve_at(i, T);
          } else if (b == 1) {
            const double floor = set.n_blocked > 0 ? set.blocked[set.n_blocked - 1].hi : set.t_min;
            if (stretch.lo < floor) stretch.lo = floor;
            if (stretch.hi > stretch.lo) set.blocked[set.n_blocked++] = stretch;
            ri = Result::ErrorDurationInfeasible;
            refused_by_set = true;
          } else {
            const Result rs = ensure_set(i);
            if (rs != Result::Finished) return fail(rs, Field::TargetPosition, i, in.target_position[i]);
            if (set.contains(T)) {
              ri = solve_at(i, T);
            } else {
              ri = Result::ErrorDurationInfeasible;
              refused_by_set = true;
            }
          }
        }
      } else {
        ri = solve_at(i, T);
      }
      // Beyond the supported range step 2 may find that it cannot compute the
      // stretched motion within the tolerances: that is the answer, not a refusal.
      if (ri == Result::ErrorOutOfRange) return fail(ri, Field::TargetPosition, i, in.target_position[i]);
      if (ri != Result::Finished) refused = i;
    }
    if (refused < 0) {
      // A discrete T* is only as good as the profiles that last it (on_grid): a
      // profile step 2 could not fit to the grid is beyond what double precision
      // computes there, ErrorOutOfRange (no_solution: inside the range a bug).
      for (int i = 0; i < n && discrete; ++i) {
        const Profile& prof = Access::profile(traj, i);
        if (detail::synchronised(in, i) && !detail::on_grid(prof.duration(), T, in.control_period, prof.phase_count())) {
          return no_solution(Field::Duration, i, T);
        }
      }
      Access::finish(traj, std::fmax(T, longest), applied, norm_per_axis);
      return Result::Finished;
    }
    if (refused_by_set) {
      // Its set blocks T: the next round moves T past the interval.
    } else if (!traj.has_duration_set(refused)) {
      const Result rs = ensure_set(refused);
      if (rs != Result::Finished) return fail(rs, Field::TargetPosition, refused, in.target_position[refused]);
      if (Access::set(traj, refused).contains(T)) {
        // Its set accepts T although step 2 refused it: only possible within
        // rounding of an interval edge. Step just past it.
        T = T * (1 + 1e-9) + 1e-12;
        ++bumps;
      }
    } else {
      // Step 2 refused a duration the set accepted (rounding at an edge, as above).
      T = T * (1 + 1e-9) + 1e-12;
      ++bumps;
    }
    if (bumps > 4) break;
  }
  return no_solution(Field::Duration, -1, T);
}
}  // namespace detail

/// Plan every axis from its current to its target state and synchronise them
/// (ALGORITHM.md §9): Time — the smallest duration every axis can take (the
/// paper's T_imp, blocked intervals respected), then a profile of exactly that
/// duration per axis; Phase — one straight-line motion when the data are
/// collinear; TimeIfNecessary — only axes with a nonzero target velocity or
/// acceleration share a duration; None — every axis time-optimal.
///
/// Returns `Finished`, an input error, `ErrorPositionUnreachable` (forward-only
/// axis), `ErrorNoCommonDuration` (forward-only axes whose bounded duration sets
/// do not meet, or a common duration beyond tolerance::kMaxDuration that some axis
/// would have to be stretched to) or, with None, `ErrorDurationInfeasible` (an axis
/// that cannot last minimum_duration). `details`, when given, receives the code with the offending
/// field and axis. `noexcept`; no allocation for a fixed N (a Dynamic trajectory is
/// resized, allocating, when its axis count differs from the input's).
template <int N>
[[nodiscard]] Result calculate(const Input<N>& in, Trajectory<N>& traj, Validation* details = nullptr) noexcept {
  const Result r = in.axes() == 1 && detail::lone_axis_lane(in, traj) ? Result::Finished
                                                                       : detail::calculate_general(in, traj, details);
  if (r == Result::Finished) {
    // Whether each axis's target state can be held (the end state is the target within
    // the end-state tolerances, which are coarser than the limits'; the target's
    // velocity and acceleration lie inside the limits, so only the velocity once its
    // acceleration is back at zero is asked, and a target at a = 0 is held at once).
    for (int i = 0; i < in.axes(); ++i) {
      const double af = in.target_acceleration[i];
      bool held = af == 0;
      if (!held) {
        const double v_max = in.max_velocity[i];
        const double v_min = in.min_velocity ? (*in.min_velocity)[i] : -v_max;
        held = detail::settles_within(State{0.0, in.target_velocity[i], af}, v_max, v_min, in.max_jerk[i]);
      }
      detail::TrajectoryAccess<N>::set_holdable(traj, i, held);
    }
  }
  return r;
}

}  // namespace softmotion
