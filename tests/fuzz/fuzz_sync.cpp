// softmotion fuzzing — multi-axis synchronisation: calculate(Input<N>, Trajectory<N>,
// Validation*) for 2–7 axes (fixed N = 3, 6, 7 and Dynamic), Time / TimeIfNecessary /
// Phase / None, position and velocity interfaces (global or per axis), minimum
// durations, discrete durations, norm limits, collinear and independent axes, and
// (exotic inputs) invalid enum values and mismatched vector sizes.
//
// Checked on every input:
//  * an invalid input gets validate()'s code and report (field and axis), and the
//    message names them;
//  * a valid one gets Finished or a code its data explain: ErrorPositionUnreachable
//    or ErrorNoCommonDuration only with a forward-only axis, ErrorDurationInfeasible
//    only with None, a minimum duration and a forward-only axis, a -1xx code only when
//    the straight line's own target is invalid (its combined limits, or the norm
//    limits), or norm limits make an axis's own target invalid;
//  * a trajectory passes the property tests' checker (tests/support/sync_check.hpp:
//    every axis valid, synchronised axes lasting T*, T* equal to an independent scan
//    of the duration sets, or the smallest common multiple of the control period);
//    a phase-synchronised one stays on the line and lasts the line's next feasible
//    duration; norm limits hold at dense samples after the brake.
//  * beyond the supported range (in_supported_range, fuzz_check.hpp: some axis's
//    problem, or the line's, or a motion longer than 1e4 s) its contract instead of
//    in-range precision (docs/reliability.md "Beyond it"): the line and the norm
//    limits hold within the rounding the axes' stored states carry
//    (carried_rounding), and an axis's reported optimum may be either of the
//    one-axis solver's (with or without the duration set), as fuzz_step1 allows.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_check.hpp"
#include "fuzz_input.hpp"
#include "softmotion/sync/synchronizer.hpp"
#include "support/random_inputs.hpp"
#include "support/sync_check.hpp"

namespace softmotion::fuzz {
namespace {

template <int N>
std::string dump(const Input<N>& in) {
  std::string s = "axes " + std::to_string(in.axes()) + (N == Dynamic ? " (Dynamic)" : " (fixed N)") +
                  ", synchronization " + std::to_string(static_cast<int>(in.synchronization)) +
                  ", control_interface " + std::to_string(static_cast<int>(in.control_interface)) +
                  ", minimum_duration " + number(in.minimum_duration) + ", duration_discretization " +
                  std::to_string(static_cast<int>(in.duration_discretization)) + ", control_period " +
                  number(in.control_period);
  if (in.norm_limits) {
    s += ", norm_limits {" + number(in.norm_limits->max_velocity) + ", " + number(in.norm_limits->max_acceleration) +
         ", " + number(in.norm_limits->max_jerk) + "}";
  }
  const Vector<N>* v[9] = {&in.current_position, &in.current_velocity, &in.current_acceleration,
                           &in.target_position,  &in.target_velocity,  &in.target_acceleration,
                           &in.max_velocity,     &in.max_acceleration, &in.max_jerk};
  const char* names[9] = {"current_position", "current_velocity", "current_acceleration", "target_position",
                          "target_velocity",  "target_acceleration", "max_velocity", "max_acceleration",
                          "max_jerk"};
  auto vec = [](const Vector<N>& x) {
    std::string r = "[";
    for (int i = 0; i < x.size(); ++i) r += (i ? ", " : "") + number(x[i]);
    return r + "]";
  };
  for (int k = 0; k < 9; ++k) s += std::string("\n  ") + names[k] + " " + vec(*v[k]);
  if (in.min_velocity) s += "\n  min_velocity " + vec(*in.min_velocity);
  if (in.min_acceleration) s += "\n  min_acceleration " + vec(*in.min_acceleration);
  if (in.per_axis_control_interface) {
    s += "\n  per_axis_control_interface [";
    for (std::size_t i = 0; i < in.per_axis_control_interface->size(); ++i) {
      s += (i ? ", " : "") + std::to_string(static_cast<int>((*in.per_axis_control_interface)[i]));
    }
    s += "]";
  }
  // Each valid-sized axis also as a one-axis regression row.
  if (validate(in).code != Result::ErrorSizeMismatch) {
    for (int i = 0; i < in.axes(); ++i) s += "\n  axis " + std::to_string(i) + ": " + testing::csv_row(detail::axis_problem(in, i));
  }
  return s;
}

/// Independent axes, or collinear data: one 1-D problem s along a unit direction u
/// (some components exactly zero), x_i = x_i(0) + u_i s, with per-axis limits either
/// independent or exactly |u_i| times the line's (so that every axis binds at once).
template <int N>
Input<N> decode(Bytes& b, const Options& o, int n) {
  Input<N> in = make_input<N>(n);
  in.min_velocity = Vector<N>::Zero(n);
  in.min_acceleration = Vector<N>::Zero(n);
  const bool collinear = b.below(3) == 0;
  if (!collinear) {
    for (int i = 0; i < n; ++i) testing::set_axis(in, i, axis_problem(b, o));
  } else {
    const AxisProblem s = axis_problem(b, o);
    Vector<N> u = Vector<N>::Zero(n);
    for (int i = 0; i < n; ++i) u[i] = b.below(5) == 0 ? 0.0 : 2 * b.unit() - 1;
    if (!(u.norm() > 1e-3)) u[0] = 1;
    u /= u.norm();
    const bool binding = b.flag();
    const double base = position(b, o, 1.0);
    for (int i = 0; i < n; ++i) {
      AxisProblem p;
      p.limits = binding ? s.limits : limits(b, o, unit_scale(b));
      const double ui = u[i];
      if (binding && ui != 0) {
        const double k = std::fabs(ui);
        const AxisLimits& l = s.limits;
        p.limits = ui > 0 ? AxisLimits{l.max_velocity * k, l.min_velocity * k, l.max_acceleration * k,
                                       l.min_acceleration * k, l.max_jerk * k}
                          : AxisLimits{-l.min_velocity * k, -l.max_velocity * k, -l.min_acceleration * k,
                                       -l.max_acceleration * k, l.max_jerk * k};
      }
      p.current = State{base + i, ui * s.current.velocity, ui * s.current.acceleration};
      p.target = State{base + i + ui * (s.target.position - s.current.position), ui * s.target.velocity,
                       ui * s.target.acceleration};
      testing::set_axis(in, i, p);
    }
  }
  // Options, each sometimes invalid when exotic.
  const int sync = b.below(9);
  in.synchronization = sync < 8 ? static_cast<Synchronization>(sync % 4)
                                : static_cast<Synchronization>(o.exotic ? (b.flag() ? 4 : -1) : 0);
  switch (b.below(8)) {
    case 0: in.control_interface = ControlInterface::Velocity; break;
    case 1:
    case 2: {
      in.per_axis_control_interface = AxisArray<ControlInterface, N>{};
      detail::resize_axes<ControlInterface, N>(*in.per_axis_control_interface, n);
      for (int i = 0; i < n; ++i) {
        (*in.per_axis_control_interface)[static_cast<std::size_t>(i)] =
            b.below(3) == 0 ? ControlInterface::Velocity : ControlInterface::Position;
      }
      if (o.exotic && b.below(4) == 0) (*in.per_axis_control_interface)[0] = static_cast<ControlInterface>(2);
      break;
    }
    case 3:
      if (o.exotic) in.control_interface = static_cast<ControlInterface>(b.flag() ? 2 : -1);
      break;
    default: break;
  }
  switch (b.below(10)) {
    case 0: in.minimum_duration = decade(b, -3, 2); break;
    case 1: in.minimum_duration = decade(b, 2, 4); break;
    case 2: in.minimum_duration = 7200 + 3600 * b.unit(); break;
    case 3: in.minimum_duration = b.flag() ? tolerance::kMaxDuration : ulps(tolerance::kMaxDuration, 1); break;
    case 4:
      if (o.exotic) in.minimum_duration = exotic_value(b, 1.0);
      break;
    default: break;
  }
  switch (b.below(6)) {
    case 0:
    case 1: {
      in.duration_discretization = DurationDiscretization::Discrete;
      const double periods[8] = {0.001, 0.01, 1e-4, 0.004, 0.1, 1.0, 1e-6, 0.0};
      in.control_period = periods[b.below(8)];
      if (o.exotic && b.below(3) == 0) in.control_period = exotic_value(b, 0.001);
      break;
    }
    case 2:
      if (o.exotic) in.duration_discretization = static_cast<DurationDiscretization>(b.flag() ? 2 : -1);
      break;
    default: break;
  }
  if (b.below(5) == 0) {
    NormLimits nl;
    nl.max_velocity = limit_value(b, o, in.max_velocity.minCoeff(), 1e-3, 1e6);
    nl.max_acceleration = limit_value(b, o, in.max_acceleration.minCoeff(), 1e-3, 1e6);
    nl.max_jerk = limit_value(b, o, in.max_jerk.minCoeff(), 1e-3, 1e9);
    in.norm_limits = nl;
  }
  if constexpr (N == Dynamic) {
    if (o.exotic && b.below(8) == 0) {
      // A vector of the wrong length (Dynamic only).
      Vector<N>* v[9] = {&in.current_position, &in.current_velocity, &in.current_acceleration,
                         &in.target_position,  &in.target_velocity,  &in.target_acceleration,
                         &in.max_velocity,     &in.max_acceleration, &in.max_jerk};
      const int which = b.below(11);
      const int size = b.flag() ? n - 1 : n + 1;
      if (which < 9) {
        v[which]->conservativeResize(size);
      } else if (which == 9) {
        in.min_velocity->conservativeResize(size);
      } else {
        in.min_acceleration->conservativeResize(size);
      }
      if (which < 9 && size > n) (*v[which])[n] = 0;
    }
  }
  return in;
}

template <int N>
bool has_forward_only(const Input<N>& in) {
  for (int i = 0; i < in.axes(); ++i) {
    if ((in.min_velocity ? (*in.min_velocity)[i] : -in.max_velocity[i]) == 0) return true;
  }
  return false;
}

/// Some axis has a bounded duration set: a forward-only one (it cannot wait), or one
/// whose motion must keep the sign of its acceleration (keeps_acceleration_sign).
template <int N>
bool has_bounded_axis(const Input<N>& in) {
  if (has_forward_only(in)) return true;
  for (int i = 0; i < in.axes(); ++i) {
    if (keeps_acceleration_sign(detail::axis_problem(in, i))) return true;
  }
  return false;
}

/// Axis `i` (the one a refusal names) has no duration from minimum_duration up to
/// tolerance::kMaxDuration by its one-axis duration set, so that None, which
/// stretches no axis beyond kMaxDuration, must answer ErrorDurationInfeasible: an
/// axis that is not forward-only but whose way back takes longer than that
/// (fuzz_sync 6d209d2f: from v0 = vf = 226.56 with D = 0 at a jerk of 0.3045, the
/// stop covers 6180 and v_min = -0.00882 brings it back no sooner than
/// 2·6180/0.00882 = 1.4e6 s: the set blocks (4.4e-11, 1400811.7)).
template <int N>
bool cannot_last_minimum(const Input<N>& in, int i) {
  if (i < 0 || i >= in.axes()) return false;
  const DurationSet s = testing::reference_set(in, i);
  return !(s.next_feasible(in.minimum_duration) <= tolerance::kMaxDuration);
}

/// The calculation plans one straight line (`lp`): a phase request, every axis
/// position-controlled, collinear data (detail::make_line).
template <int N>
bool phase_line(const Input<N>& in, detail::LineProblem<N>& lp) {
  if (in.synchronization != Synchronization::Phase) return false;
  for (int i = 0; i < in.axes(); ++i) {
    if (in.interface_of(i) != ControlInterface::Position) return false;
  }
  return detail::make_line<N>(in, lp);
}

/// A -1xx code `r` for input that validate() accepted: only a straight line whose own
/// target is invalid with that code (a phase request on collinear data: the line's
/// limits are the axes' combined, min_i limit_i/|u_i|, and the norm limits, so its
/// target can be unreachable when no axis's is: axis 0's velocity limit 1e-3 with
/// axis 4's jerk 0.23 along u_4 = 0.39), or norm limits that make an axis's
/// (norm/sqrt(n)) invalid explain it.
template <int N>
bool line_or_norm_limits_explain(const Input<N>& in, Result r) {
  detail::LineProblem<N> lp;
  if (phase_line(in, lp) &&
      validate(lp.line).code == r) {
    return true;
  }
  if (!in.norm_limits) return false;
  for (int i = 0; i < in.axes(); ++i) {
    AxisProblem ap = detail::axis_problem(in, i);
    detail::apply_norm_per_axis(ap.limits, *in.norm_limits, in.axes());
    if (!validate(ap).ok()) return true;
  }
  return false;
}

/// How far the stored double states of an axis profile may lie from its exact
/// motion at time t: the rounding the reference checker carries on
/// (tests/support/reference.cpp, docs/reliability.md "Tolerances and how they
/// scale"). kTravelRelative times: in the position, the distance travelled by t,
/// the velocity change travelled times the time it is carried, and every
/// acceleration change |j| d times half the square of the time since it ended; in
/// the velocity, the velocity change travelled and every acceleration change times
/// the time since; in the acceleration, the acceleration changes. The start velocity
/// and acceleration count as changes at t = 0: a phase-synchronised axis starts at
/// its own input values, which are u_i times the line's only within their rounding.
struct Carried {
  double position = 0, velocity = 0, acceleration = 0;
};
inline Carried carried_rounding(const Profile& prof, double t) noexcept {
  const State& s0 = prof.start_state();
  const double a0 = std::fabs(s0.acceleration);
  double path = 0, vtravel = std::fabs(s0.velocity), vdrift = 0;
  double accel_v = a0 * t, accel_p = 0.5 * a0 * t * t, accel = a0;
  double t0 = 0;
  for (int k = 0; k < prof.phase_count() && t0 < t; ++k) {
    const Phase ph = prof.phase(k);
    const State& s = prof.phase_start_state(k);
    const double d = std::fmin(ph.duration, t - t0);
    const Sample e = integrate_sample(s, d, ph.jerk);
    path += std::fmax(std::fabs(e.position - s.position), 0.5 * (std::fabs(s.velocity) + std::fabs(e.velocity)) * d);
    vdrift += vtravel * d;
    vtravel += std::fmax(std::fabs(e.velocity - s.velocity), 0.5 * (std::fabs(s.acceleration) + std::fabs(e.acceleration)) * d);
    t0 += d;
    const double da = std::fabs(ph.jerk) * d;
    accel += da;
    accel_v += da * (t - t0);
    accel_p += 0.5 * da * (t - t0) * (t - t0);
  }
  const double k = tolerance::kTravelRelative;
  return Carried{k * (path + vdrift + accel_p), k * (vtravel + accel_v), k * accel};
}

/// The norm over the axes of their carried rounding at t (the error vector's norm
/// is at most that).
template <int N>
Carried carried_rounding(const Trajectory<N>& t, int axes, double at) noexcept {
  Carried sum;
  for (int i = 0; i < axes; ++i) {
    const Carried c = carried_rounding(t.profile(i), at);
    sum.position += c.position * c.position;
    sum.velocity += c.velocity * c.velocity;
    sum.acceleration += c.acceleration * c.acceleration;
  }
  return Carried{std::sqrt(sum.position), std::sqrt(sum.velocity), std::sqrt(sum.acceleration)};
}

/// A phase-synchronised motion lies beyond the supported range when the line's
/// problem or any axis's does (docs/reliability.md; the same bounds as the one-axis
/// harnesses, in_supported_range).
template <int N>
bool phase_beyond_range(const Input<N>& in, const detail::LineProblem<N>& lp, double T) {
  if (!in_supported_range(lp.line, T)) return true;
  for (int i = 0; i < in.axes(); ++i) {
    if (!in_supported_range(detail::axis_problem(in, i), T)) return true;
  }
  return false;
}

/// The first multiple of the period `dt` from `from` on that every set `sets[i]`,
/// i in `synced`, accepts (with the discrete band, as the checker's scan:
/// sync_check.hpp), or the first one past `longest`: a multiple some set refuses
/// jumps to that set's next feasible duration, so each step passes a blocked
/// interval. inf when a set has no feasible duration left.
inline double first_common_multiple(double from, double dt, double longest, const std::vector<DurationSet>& sets,
                                    const std::vector<int>& synced) {
  double c = detail::next_multiple(from, dt);
  for (int step = 0; step < 1024 && std::isfinite(c) && c <= longest; ++step) {
    double next = c;
    for (int i : synced) {
      const DurationSet& s = sets[static_cast<std::size_t>(i)];
      if (!detail::accepts(s, s.t_min, c, dt)) next = std::fmax(next, s.next_feasible(c));
    }
    if (next == c) break;
    c = std::fmax(c + dt, detail::next_multiple(next, dt));
  }
  return c;
}

/// The motion lasts longer than the supported range's 1e4 s (docs/reliability.md),
/// by the independent references: the straight line's next feasible duration (a
/// phase-synchronised line), or an axis's own optimum, the common duration the scan
/// of the one-axis duration sets finds for the synchronised axes, an axis's next
/// feasible duration at minimum_duration (None); or an axis the one-axis solver
/// itself refuses with ErrorOutOfRange where fuzz_step1 allows it (no profile at any
/// duration up to 1e4 s: out_of_range_allowed). Each axis problem as the calculation
/// solves it (norm limits per axis when a phase request is not a line).
template <int N>
bool lasts_beyond_range(const Input<N>& in) {
  const double longest = 1e4;
  detail::LineProblem<N> lp;
  if (phase_line(in, lp)) {
    Profile prof;
    DurationSet set;
    if (solve_min_time(lp.line, prof, &set) != Result::Finished) return out_of_range_allowed(lp.line);
    double T = set.next_feasible(std::fmax(set.t_min, in.minimum_duration));
    // A discrete line lasts the first multiple of the period from there on that its
    // set accepts: a control period of 1e6 s makes a 0.1-s return to rest a motion
    // of 1e6 s (fuzz_sync 7bd3369d), and a line whose set is its optimum of 0.0275 s
    // and then blocked to 845664.46 s, on a 1-s grid, lasts 845665 s (7b25b3e2):
    // both beyond the range, where calculate() may refuse with ErrorOutOfRange on
    // the duration. The same scan as for the axes below (first_common_multiple).
    if (in.duration_discretization == DurationDiscretization::Discrete) {
      T = first_common_multiple(T, in.control_period, longest, std::vector<DurationSet>{set}, std::vector<int>{0});
    }
    return T > longest;
  }
  const bool norm_per_axis = in.synchronization == Synchronization::Phase && in.norm_limits;
  std::vector<DurationSet> sets;
  std::vector<int> synced;
  for (int i = 0; i < in.axes(); ++i) {
    sets.push_back(testing::reference_set(in, i, norm_per_axis));
    if (!std::isfinite(sets.back().t_min)) {  // the one-axis solver refused it
      AxisProblem ap = detail::axis_problem(in, i);
      if (norm_per_axis) detail::apply_norm_per_axis(ap.limits, *in.norm_limits, in.axes());
      const bool refused_beyond = in.interface_of(i) == ControlInterface::Position ? out_of_range_allowed(ap)
                                                                                   : velocity_out_of_range_allowed(ap);
      if (refused_beyond) return true;
      continue;
    }
    if (sets.back().t_min > longest) return true;
    if (in.synchronization == Synchronization::None &&
        sets.back().next_feasible(std::fmax(sets.back().t_min, in.minimum_duration)) > longest) {
      return true;
    }
    if (detail::synchronised(in, i)) synced.push_back(i);
  }
  if (in.synchronization == Synchronization::None || synced.empty()) return false;
  double common = testing::reference_common_duration(in, sets, synced);
  // A discrete duration is the first multiple of the period from there on that
  // every set accepts: the scan's common duration can be an optimum of 5.6e-7 s
  // whose set is blocked from there to 703787.06 s (a cruise at 130.8 over
  // 7.3e-5 with v_min = -2.2e-3: any longer motion overshoots and crawls back),
  // so the first multiple of 1 ms, and every one up to 703787.063 s, is refused
  // (fuzz_sync daec1ae3). A multiple some set refuses jumps to that set's next
  // feasible duration, as the checker's own scan does (sync_check.hpp).
  if (in.duration_discretization == DurationDiscretization::Discrete) {
    common = first_common_multiple(common, in.control_period, longest, sets, synced);
  }
  return common > longest;
}

template <int N>
void check_phase(const Input<N>& in, const Trajectory<N>& t, const std::string& what) {
  const double T = t.duration();
  detail::LineProblem<N> lp;
  if (!detail::make_line<N>(in, lp)) finding("phase synchronised but make_line refuses the data", what);
  // Beyond the supported range (the line's problem or an axis's, or T > 1e4 s) every
  // axis is judged on its stored states within the range's contract, as fuzz_step1
  // judges a one-axis answer there (own_arithmetic_problem): the axes follow the
  // line's stored states (detail::write_line_axis), from which the long-double
  // reading of their phases drifts by ε·|Δa| in the acceleration and ε·|Δa|·T² in
  // the position (a brake from a = -4.4e6 at a jerk of 9.4e7, then 5.5e5 s: the
  // phases read in long double end at a = -5.2e-10 against the 1e-10 allowed).
  const bool beyond = phase_beyond_range(in, lp, T);
  // Each axis follows the line's stored states times u_i (detail::write_line_axis),
  // and so carries two things the checks of a lone axis do not allow for:
  //  * its start values are u_i times the line's only within the collinearity
  //    test, and its states depart from the integration of its own start by that
  //    off-line part, carried: an axis with u_i = 1.2e-14 whose own a0 = 0 is
  //    2.8e-15 off u_i times the line's a0 = -0.24 drifts 0.5 * 2.8e-15 * 5301.7² =
  //    4e-8 from the exact integration of its start. The reference integrates the
  //    motion from the line's start instead (testing::CheckOptions: u_i times the
  //    line's start values, the products the axis's states are made of), and holds
  //    its end to the axis's tolerance as before;
  //  * its end lies within u_i times the line's end tolerance, 1e-8 max(1, |D|) for
  //    a line from 0 to D, which is 1e-8 max(|u_i|, |pf_i - p0_i|): more than the
  //    axis's own 1e-8 max(1, |p0_i|, |pf_i|) when its positions straddle zero (up
  //    to twice it: beyond the range a line of D = 27.74 ends 2.48e-7 off, within
  //    its 2.77e-7, and axis 2 from 2 to -14.437 at u_2 = -0.5925 1.47e-7 off, where
  //    its own scale gives 1.44e-7). So the displacement joins the scale there; the
  //    product u_i s and the sum p0_i + u_i s round by an ulp each, far below it.
  for (int i = 0; i < in.axes(); ++i) {
    const AxisProblem ap = detail::axis_problem(in, i);
    const double displacement = std::fabs(ap.target.position - ap.current.position);
    auto reference_problem = [&]() -> std::string {
      testing::CheckOptions opt{16, true, true};
      opt.end_position_scale = displacement;
      opt.start_velocity_shift = lp.u[i] * lp.line.current.velocity - ap.current.velocity;
      opt.start_acceleration_shift = lp.u[i] * lp.line.current.acceleration - ap.current.acceleration;
      const ::testing::AssertionResult ok = testing::ProfileIsValid(t.profile(i), ap, opt);
      return ok ? std::string() : std::string(ok.message());
    };
    std::string e;
    if (beyond) {
      e = own_arithmetic_problem_at(
          t.profile(i), ap, true,
          std::fmax(std::fmax(std::fabs(ap.current.position), std::fabs(ap.target.position)), displacement));
      // Beyond the range an axis is held to no more than inside it: the reference
      // checker's acceptance stands too. The stored-state contract allows the end
      // 1e-8 plus 4e-14 of the path, not the carried velocity rounding that the
      // tolerances allow inside the range (docs/reliability.md, "Tolerances and how
      // they scale": a velocity error of 1e-14 of the change acts for the time left),
      // and a hold after a large velocity change carries it (fuzz_sync daa2750b: the
      // motion is beyond the range only by axis 2's jerk of 1.63e9, an axis at rest
      // on u_2 = 0; axis 0 and the line are inside it. Axis 0 brakes from -21650.7
      // through ramps of 0.0895 s at |a| up to 2.4e5, where one ulp of a duration,
      // 1.4e-17 s, is 3.4e-12 of velocity, then holds 0.0645 for 8106.9 s: 2.7e-8 of
      // position per ulp. The stored states end 3.9e-8 off, the exact reading of the
      // phases 1.8e-8, against 1.0166e-8 here; the reference allows 1e-14 x 21650 x
      // 8106.9 = 1.8e-6, as fuzz_step2 allows the line's own step 2 at that T.)
      if (!e.empty() && reference_problem().empty()) e.clear();
    } else {
      e = reference_problem();
    }
    if (!e.empty()) finding("phase: axis " + std::to_string(i) + ": " + e, what);
  }
  for (int i = 0; i < in.axes(); ++i) {
    if (!close(t.profile(i).duration(), T)) finding("phase: axis " + std::to_string(i) + " does not last T", what);
  }
  const DurationSet& line = t.duration_set(0);
  if (in.duration_discretization == DurationDiscretization::Continuous) {
    const double expected = line.next_feasible(std::fmax(line.t_min, in.minimum_duration));
    if (!close(T, expected)) finding("phase: T = " + number(T) + ", the line's next feasible is " + number(expected), what);
  } else if (!(T >= in.minimum_duration * (1 - 1e-12) - testing::grid_band(in.minimum_duration, in.control_period))) {
    // A discrete T is the next multiple of the period at or after the minimum
    // duration, where a duration past a multiple by the grid band counts as that
    // multiple (testing::grid_band, sync_check.hpp, as the time checker's scan
    // takes it): a minimum duration of 1e-300 s is 1e-298 periods of 10 ms, the
    // multiple 0, and a line already at its target answered T = 0 (fuzz_sync
    // ad5719c7).
    finding("phase: T below minimum_duration", what);
  }
  const int n = in.axes();
  Vector<N> p = Vector<N>::Zero(n), v = p, a = p, j = p;
  // The distance the motion travels: the axes' stored states are p0_i + u_i s_k,
  // and at_time adds v_k τ + a_k τ²/2 + j τ³/6 to them, each rounded by ε of the
  // positions reached and the distance covered, so the off-line part of the
  // error vector is a few ε of |p0| plus the path (at most the sum of the axes'
  // paths). The start and end velocities times T do not bound that path: a line
  // from rest arriving at a = a_max = 5.2e5 with a_min = -124 must first reach
  // v = -a²/(2j) = -2.6e5 and brake from there, travelling 2.7e8 for a
  // displacement of 7.5e-9 (fuzz_sync af7b493e: 6.7e-9 off the line at t = 687 s,
  // 2.4e-17 of that path, against 1e-9 of a scale of 4.7 without it).
  double path = 0;
  for (int i = 0; i < in.axes(); ++i) path += travel(t.profile(i)).path;
  const double scale = 1 + in.current_position.norm() + (in.target_position - in.current_position).norm() +
                       (in.current_velocity.norm() + in.target_velocity.norm()) * T + path;
  // Inside the supported range the axes stay on the line within 1e-9 of the
  // motion's scale (1e-9 is 4.5e6 ε: a real drift off the line, 7.4e-6 after a
  // cruise of 1.3e3, is still caught, and the end positions are held to 1e-8). Beyond it the contract is a valid profile as the stored states
  // give it (docs/reliability.md "Beyond it"): each axis's states carry their own
  // rounding, which grows with ε·|Δa|·T² (an acceleration of 2.8e3 braked, then
  // 7e5 s: 0.03 off the line at a scale of 10), so the line holds within the sum
  // of the axes' carried rounding as well (the off-line part of the error vector is
  // at most its norm).
  for (int k = 0; k <= 256; ++k) {
    const double tk = T * k / 256.0;
    t.at_time(tk, p, v, a, j);
    const Vector<N> d = p - in.current_position;
    const double carried = beyond ? carried_rounding(t, n, tk).position : 0.0;
    const double off = (d - d.dot(lp.u) * lp.u).norm();
    if (off > 1e-9 * scale + carried) {
      finding("phase: off the line at t = " + number(tk) + " by " + number(off) + " (tolerance " +
                  number(1e-9 * scale + carried) + (beyond ? ", beyond the supported range)" : ")"),
              what);
    }
  }
}

/// Norm limits at dense samples after the brake, within 1e-9 relative; `beyond`
/// (the motion lies beyond the supported range): also within the axes' carried
/// rounding of the velocity and acceleration (carried_rounding), as the one-axis
/// harnesses allow it beyond the range (own_arithmetic_problem).
template <int N>
void check_norms(const Input<N>& in, const Trajectory<N>& t, const std::string& what, bool beyond) {
  const NormLimits& nl = *in.norm_limits;
  double after_brake = 0;
  for (int i = 0; i < in.axes(); ++i) after_brake = std::fmax(after_brake, t.profile(i).brake_duration());
  const int n = in.axes();
  Vector<N> p = Vector<N>::Zero(n), v = p, a = p, j = p;
  const double T = t.duration();
  for (int k = 0; k <= 512; ++k) {
    const double tk = after_brake + (T - after_brake) * k / 512.0;
    t.at_time(tk, p, v, a, j);
    const double tol = 1e-9;
    const Carried c = beyond ? carried_rounding(t, n, tk) : Carried{};
    if (v.norm() > nl.max_velocity * (1 + tol) + tolerance::kLimit + c.velocity ||
        a.norm() > nl.max_acceleration * (1 + tol) + tolerance::kLimit + c.acceleration ||
        j.norm() > nl.max_jerk * (1 + tol)) {
      finding("norm limits exceeded at t = " + number(tk) + ": |v| " + number(v.norm()) + ", |a| " + number(a.norm()) +
                  ", |j| " + number(j.norm()),
              what);
    }
  }
}

template <int N>
void run(Bytes& b, const Options& o, int n) {
  const Input<N> in = decode<N>(b, o, n);
  const std::string what = dump(in);
  decoded(what);
  const Validation v = validate(in);
  Trajectory<N> t = make_trajectory<N>(n);
  Validation details;
  const Result r = calculate(in, t, &details);
  if (!v.ok()) {
    check_rejection(v, r, details, "calculate", what);
    return;
  }
  if (r != Result::Finished) {
    bool explained = false;
    switch (r) {
      case Result::ErrorPositionUnreachable: explained = has_forward_only(in); break;
      case Result::ErrorNoCommonDuration: explained = has_bounded_axis(in); break;
      case Result::ErrorTargetUnreachable:
        // (A target position the axis's motion, which must keep the sign of its
        // acceleration, does not cover: under its own limits, or under the norm limits
        // applied per axis where a straight line was not possible; or a target the
        // line or the norm limits refuse.)
        explained = line_or_norm_limits_explain(in, r);
        if (!explained && details.axis >= 0 && details.axis < in.axes()) {
          AxisProblem ap = detail::axis_problem(in, details.axis);
          explained = keeps_acceleration_sign(ap);
          if (in.norm_limits && in.synchronization == Synchronization::Phase) {
            detail::apply_norm_per_axis(ap.limits, *in.norm_limits, in.axes());
            explained = explained || keeps_acceleration_sign(ap);
          }
        }
        break;
      case Result::ErrorDurationInfeasible:
        explained = in.synchronization == Synchronization::None && in.minimum_duration > 0 &&
                    (has_bounded_axis(in) || cannot_last_minimum(in, details.axis));
        break;
      default: explained = is_input_error(r) && line_or_norm_limits_explain(in, r); break;
    }
    // Beyond the supported range a clear code is the contract (docs/reliability.md):
    // the motion cannot be computed within the tolerances, or the common duration
    // would exceed tolerance::kMaxDuration (the report says so).
    if (!explained && (r == Result::ErrorOutOfRange || r == Result::ErrorNoCommonDuration ||
                       r == Result::ErrorDurationInfeasible)) {
      for (int i = 0; i < in.axes() && !explained; ++i) explained = !in_supported_range(detail::axis_problem(in, i), 0);
      explained = explained || (r == Result::ErrorNoCommonDuration && details.value > tolerance::kMaxDuration);
      // A minimum duration beyond 1e4 s is a motion beyond the supported range too,
      // and so is one that lasts longer by the references (lasts_beyond_range: an
      // axis stretched to the 3.3e5 s of another, a forward-only-like axis with
      // v_min = -2e-3 whose next feasible duration is its way back).
      explained = explained || (r == Result::ErrorOutOfRange && (in.minimum_duration > 1e4 || lasts_beyond_range(in)));
      // A straight line whose own problem lies beyond the range, every axis inside
      // it: the line's coordinate is the arc length, |s| = |x| <= sqrt(n) max_i |x_i|,
      // and its limits are the binding axis's over its share, so the line travels up
      // to sqrt(7) times its largest axis (fuzz_sync 13fafc8a: the line's start
      // covers 11646 before it can turn, the largest axis, u = 0.443, 5160). A
      // Finished answer is judged by the range's contract there already
      // (phase_beyond_range), so the error side takes the same boundary: a line
      // stretched to 7496 s whose slow cruise carries a velocity rounding of 1e-11
      // (ε of its 4.3e4 change) ends 7.5e-8 off on its stored states, against the
      // contract's 1.1e-8 (tolerance plus 4 kTravelRelative of its path of 2.5e4).
      detail::LineProblem<N> line_lp;
      explained = explained || (r == Result::ErrorOutOfRange && phase_line(in, line_lp) &&
                                !in_supported_range(line_lp.line, 0));
    }
    if (!explained) finding(std::string("valid input answered with ") + to_string(r) + " (" + describe(details) + ")", what);
    if (details.code != r) finding("details carry another code than the result", what);
    if (r != Result::ErrorNoCommonDuration) return;
    // The straight line's set is not stored when it has no duration at all.
    detail::LineProblem<N> lp;
    if (phase_line(in, lp)) return;
  }
  if (r == Result::Finished) {
    if (!std::isfinite(t.duration()) || t.duration() < 0) finding("duration " + number(t.duration()), what);
    if (t.synchronization() == Synchronization::Phase) {
      if (in.synchronization != Synchronization::Phase) finding("phase applied but not requested", what);
      check_phase(in, t, what);
      detail::LineProblem<N> lp;
      if (in.norm_limits) check_norms(in, t, what, !detail::make_line<N>(in, lp) || phase_beyond_range(in, lp, t.duration()));
      return;
    }
    if (t.synchronization() != (in.synchronization == Synchronization::Phase ? Synchronization::Time : in.synchronization)) {
      finding("synchronization() reports " + std::to_string(static_cast<int>(t.synchronization())), what);
    }
  }
  // The one-axis harnesses' supported range (fuzz_check.hpp) tells the checker
  // where in-range precision is owed.
  auto beyond = [](const AxisProblem& p, double duration, bool check_position) {
    return !in_supported_range(p, duration, check_position);
  };
  // Each axis is judged as fuzz_step1 judges a one-axis answer (profile_problem): by
  // the reference checker inside the supported range, beyond it (its problem, or a
  // motion stretched past 1e4 s) on the stored states within the range's contract
  // (docs/reliability.md "Beyond it"). Out there the long-double reading of the
  // phases drifts from the states a user evaluates: a ramp's double duration carries
  // ε of its acceleration change |Δa| (a brake from a = 8.1e6: 4.1e-10 against the
  // 1e-10 an end acceleration may miss), and every such error ε·|Δa|·T² in the
  // position over a long motion.
  auto validity = [](const Profile& prof, const AxisProblem& p, bool check_position) {
    return profile_problem(prof, p, check_position);
  };
  const testing::SyncVerdict verdict = testing::check_sync_case(in, t, r, details, 16, beyond, validity);
  if (verdict.kind == testing::SyncVerdict::Failure) finding(verdict.why, what);
  if (r == Result::Finished && in.norm_limits && t.norm_limits_per_axis()) {
    bool beyond_norms = false;
    for (int i = 0; i < in.axes(); ++i) {
      AxisProblem ap = detail::axis_problem(in, i);
      detail::apply_norm_per_axis(ap.limits, *in.norm_limits, in.axes());
      beyond_norms = beyond_norms || beyond(ap, t.profile(i).duration(), in.interface_of(i) == ControlInterface::Position);
    }
    check_norms(in, t, what, beyond_norms);
  }
}

}  // namespace
}  // namespace softmotion::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softmotion::fuzz;
  Bytes b(data, size);
  const Header h = read_header(b);
  const std::uint8_t mode = h.mode;
  const Options& o = h.options;
  const int n = 2 + (mode >> 1) % 6;  // 2 .. 7 axes
  const bool fixed = (mode & 0x80) != 0;
  if (fixed && n == 3) {
    run<3>(b, o, n);
  } else if (fixed && n == 6) {
    run<6>(b, o, n);
  } else if (fixed && n == 7) {
    run<7>(b, o, n);
  } else {
    run<softmotion::Dynamic>(b, o, n);
  }
  return 0;
}
