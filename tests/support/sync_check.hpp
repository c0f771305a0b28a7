// softmotion tests — random N-axis cases and the independent checker of their answers,
// shared by the property tests and the long sweep tool (docs/reliability.md).
//
// A case passes when every axis profile is valid (limits between samples, end state),
// the synchronised axes all last T*, and T* equals an independent scan of the
// duration sets (or, with a discrete duration, no smaller multiple of the period is
// common) or lies before it only where step 2 answers what the sets conservatively
// leave out (an isolated point, a target within the tolerances; below); without
// synchronisation every axis keeps its own optimum.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "softmotion/sync/synchronizer.hpp"
#include "support/random_inputs.hpp"
#include "support/reference.hpp"
#include "support/tolerated_target.hpp"

namespace softmotion::testing {

template <int N>
AxisProblem axis_of(const Input<N>& in, int i) {
  return detail::axis_problem<N>(in, i);
}

/// Every axis of the input at %.17g, one CSV row each (tests/regression/solver_cases.csv columns).
template <int N>
std::string dump(const Input<N>& in) {
  std::string s = "\n  synchronization " + std::to_string(static_cast<int>(in.synchronization)) +
                  ", minimum_duration " + std::to_string(in.minimum_duration) + ", discrete " +
                  std::to_string(static_cast<int>(in.duration_discretization)) + " period " +
                  std::to_string(in.control_period);
  for (int i = 0; i < in.axes(); ++i) {
    s += "\n  axis " + std::to_string(i) + (in.interface_of(i) == ControlInterface::Velocity ? " (velocity)" : "") +
         ": " + csv_row(axis_of(in, i));
  }
  return s;
}

/// The duration set of axis i computed directly by the one-axis solver (the
/// reference the synchronisation is checked against; independent of which sets
/// `calculate` chose to compute).
/// `norm_per_axis`: the calculation applied norm limits per axis (a Phase request
/// that fell back to Time: detail::apply_norm_per_axis), so the reference does too
/// (solved_problem: axis i's problem as the calculation solves it).
template <int N>
AxisProblem solved_problem(const Input<N>& in, int i, bool norm_per_axis) {
  AxisProblem ap = axis_of(in, i);
  if (norm_per_axis && in.norm_limits) detail::apply_norm_per_axis(ap.limits, *in.norm_limits, in.axes());
  return ap;
}

template <int N>
DurationSet reference_set(const Input<N>& in, int i, bool norm_per_axis = false) {
  const AxisProblem ap = solved_problem(in, i, norm_per_axis);
  Profile prof;
  DurationSet set;
  const Result r = in.interface_of(i) == ControlInterface::Velocity
                       ? solve_velocity(ap.current, ap.target.velocity, ap.target.acceleration, ap.limits, prof, &set)
                       : solve_min_time(ap, prof, &set);
  if (r != Result::Finished) set = DurationSet{std::numeric_limits<double>::infinity(), 0, {}};
  return set;
}

/// How far past a multiple k dt of the control period a duration T may lie and
/// still count as k dt: min(1e-9 max(1, T), 1e-7 dt) but at least 2 eps T, the
/// band within which calculate() keeps an axis's optimum for a multiple
/// (lasting_band), written out again here. An optimum one ulp past 100002 s is
/// 1.5e-8 periods of 1 ms past it; the grid must take it as 100002 s, which every
/// axis accepts (fuzz_sync ca3408a1: 1e-9 periods rounded it up to 100002.001 s);
/// with a period of 1 us the ulp (1.5e-11 s) exceeds 1e-7 periods, hence the floor
/// of 2 eps T (1bdb213d).
inline double grid_band(double T, double dt) {
  return std::max(std::min(1e-9 * std::max(1.0, T), 1e-7 * dt), 2 * std::numeric_limits<double>::epsilon() * T);
}

// Independent reference for T*: the smallest common feasible duration is the
// first of {max(T_i, minimum_duration)} ∪ {ends of blocked intervals} that every
// synchronised axis accepts (the feasible sets only begin at such points).
template <int N>
double reference_common_duration(const Input<N>& in, const std::vector<DurationSet>& sets, const std::vector<int>& synced) {
  double T0 = in.minimum_duration;
  for (int i : synced) T0 = std::max(T0, sets[static_cast<std::size_t>(i)].t_min);
  std::vector<double> candidates{T0};
  for (int i : synced) {
    const DurationSet& s = sets[static_cast<std::size_t>(i)];
    for (int b = 0; b < s.n_blocked; ++b) {
      if (s.blocked[b].hi > T0 && std::isfinite(s.blocked[b].hi)) candidates.push_back(s.blocked[b].hi);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  for (double c : candidates) {
    bool all = true;
    for (int i : synced) all = all && detail::accepts(sets[static_cast<std::size_t>(i)], sets[static_cast<std::size_t>(i)].t_min, c);
    if (all) return c;
  }
  return std::numeric_limits<double>::infinity();
}

/// Judges one axis profile against its problem; empty when it is valid. The fuzz
/// harnesses pass fuzz_check.hpp's profile_problem: the reference checker inside the
/// supported range, beyond it the range's contract on the stored states (as
/// fuzz_step1 judges a one-axis answer; docs/reliability.md "Beyond it").
using AxisValidity = std::string (*)(const Profile& profile, const AxisProblem& problem, bool check_position);

/// Every axis valid: by the reference checker (long-double re-integration), or by
/// `validity` when one is given.
template <int N>
::testing::AssertionResult all_axes_valid(const Input<N>& in, const Trajectory<N>& t, int samples_per_phase = 8,
                                          AxisValidity validity = nullptr) {
  for (int i = 0; i < in.axes(); ++i) {
    const bool position = in.interface_of(i) == ControlInterface::Position;
    if (validity != nullptr) {
      const std::string e = validity(t.profile(i), axis_of(in, i), position);
      if (!e.empty()) return ::testing::AssertionFailure() << "axis " << i << ": " << e;
      continue;
    }
    const ::testing::AssertionResult ok =
        ProfileIsValid(t.profile(i), axis_of(in, i), CheckOptions{samples_per_phase, true, position});
    if (!ok) return ::testing::AssertionFailure() << "axis " << i << ": " << ok.message();
  }
  return ::testing::AssertionSuccess();
}

/// A random case of `mode`: independent axes of mixed families (random_mixed_input,
/// unholdable targets and targets only some starts reach included), sometimes a
/// minimum duration, sometimes velocity-interface axes, optionally a discrete duration.
template <int N>
Input<N> random_sync_case(Rng& rng, int axes, Synchronization mode, bool discrete) {
  Input<N> in = random_mixed_input<N>(rng, axes, mode == Synchronization::TimeIfNecessary ? 0.5 : 0.1);
  in.synchronization = mode;
  if (rng.chance(0.2)) in.minimum_duration = rng.uniform(0, 15);
  if (rng.chance(0.2)) {
    in.per_axis_control_interface = AxisArray<ControlInterface, N>{};
    detail::resize_axes<ControlInterface, N>(*in.per_axis_control_interface, axes);
    for (int i = 0; i < axes; ++i) {
      (*in.per_axis_control_interface)[static_cast<std::size_t>(i)] =
          rng.chance(0.3) ? ControlInterface::Velocity : ControlInterface::Position;
    }
  }
  if (discrete) {
    in.duration_discretization = DurationDiscretization::Discrete;
    in.control_period = rng.chance(0.5) ? 0.001 : 0.01;
  }
  if (rng.chance(0.2)) in.duration_sets = DurationSets::All;
  return in;
}

/// What a checked case turned out to be.
struct SyncVerdict {
  enum Kind { Solved, Unreachable, NoCommonDuration, Failure } kind = Failure;
  bool pushed_past_blocked = false;  ///< T* lies beyond max(T_i, minimum_duration): a blocked interval mattered
  std::string why;                   ///< for a Failure
};

/// Whether a one-axis problem, with an answer lasting `duration`, lies beyond the
/// supported range of docs/reliability.md (the fuzz harnesses pass theirs,
/// tests/fuzz/fuzz_check.hpp in_supported_range; `check_position` false for a
/// velocity-interface axis).
using BeyondRange = bool (*)(const AxisProblem& problem, double duration, bool check_position);

/// The optimum of axis i without the duration set (the call calculate() makes when
/// it needs no set), NaN when it fails.
template <int N>
double optimum_without_set(const Input<N>& in, int i, bool norm_per_axis) {
  const AxisProblem ap = solved_problem(in, i, norm_per_axis);
  Profile prof;
  const Result r = in.interface_of(i) == ControlInterface::Velocity
                       ? solve_velocity(ap.current, ap.target.velocity, ap.target.acceleration, ap.limits, prof)
                       : solve_min_time(ap, prof);
  return r == Result::Finished ? prof.duration() : std::numeric_limits<double>::quiet_NaN();
}

/// Check the answer `r`, `t` of `calculate(in, t)` against the independent references.
/// `beyond_range` (optional): axes beyond the supported range are held to its
/// contract there (docs/reliability.md "Beyond it"), not to in-range precision —
/// without it every axis is held to in-range precision. `validity` (optional): how each
/// axis profile is judged (all_axes_valid; the reference checker without it).
template <int N>
SyncVerdict check_sync_case(const Input<N>& in, const Trajectory<N>& t, Result r, const Validation& details,
                            int samples_per_phase = 8, BeyondRange beyond_range = nullptr,
                            AxisValidity validity = nullptr) {
  SyncVerdict v;
  const int axes = in.axes();
  const bool discrete = in.duration_discretization == DurationDiscretization::Discrete;
  auto fail = [&](std::string why) {
    v.kind = SyncVerdict::Failure;
    v.why = std::move(why);
    return v;
  };
  if (r == Result::ErrorPositionUnreachable) {
    v.kind = SyncVerdict::Unreachable;  // a forward-only axis (v_min = 0) behind its target
    return v;
  }
  std::vector<int> synced;
  for (int i = 0; i < axes; ++i) {
    if (detail::synchronised(in, i)) synced.push_back(i);
  }
  // (For an error the trajectory is not filled: a Phase request with norm limits
  // that is not a straight line is the per-axis case.)
  const bool norm_per_axis = r == Result::Finished ? t.norm_limits_per_axis()
                                                   : in.synchronization == Synchronization::Phase && in.norm_limits;
  if (r == Result::ErrorTargetUnreachable || r == Result::ErrorTargetOutsideLimits ||
      r == Result::ErrorTargetUnholdable) {
    // The axis it names cannot reach its target from its start on its own (under the
    // norm limits per axis, when the calculation applied them): the one-axis solver
    // refuses it alike (and tests/oracle checks its refusals against the LP).
    if (details.axis < 0 || details.axis >= axes) return fail(std::string(to_string(r)) + " without an axis");
    const AxisProblem ap = solved_problem(in, details.axis, norm_per_axis);
    Profile own;
    const Result r1 = in.interface_of(details.axis) == ControlInterface::Velocity
                          ? solve_velocity(ap.current, ap.target.velocity, ap.target.acceleration, ap.limits, own)
                          : solve_min_time(ap, own);
    if (r1 != r) {
      return fail(std::string(to_string(r)) + " on axis " + std::to_string(details.axis) + ", which alone answers " +
                  to_string(r1));
    }
    v.kind = SyncVerdict::Unreachable;
    return v;
  }
  std::vector<DurationSet> sets;
  for (int i = 0; i < axes; ++i) sets.push_back(reference_set(in, i, norm_per_axis));
  if (r == Result::ErrorDurationInfeasible && in.synchronization == Synchronization::None) {
    v.kind = SyncVerdict::NoCommonDuration;  // a forward-only axis that cannot last minimum_duration
    return v;
  }
  if (r == Result::ErrorNoCommonDuration) {
    // Only forward-only axes have bounded sets; the scan must agree that nothing is common.
    // (Or the common duration exceeds tolerance::kMaxDuration, to which no axis is
    // stretched: calculate() reports that as ErrorNoCommonDuration too.)
    const double Tc = discrete ? 0.0 : reference_common_duration(in, sets, synced);
    if (!discrete && std::isfinite(Tc) && !(Tc > tolerance::kMaxDuration * (1 - 1e-9))) {
      return fail("no common duration reported, the scan finds " + std::to_string(reference_common_duration(in, sets, synced)));
    }
    v.kind = SyncVerdict::NoCommonDuration;
    return v;
  }
  if (r != Result::Finished) return fail(std::string(to_string(r)) + " " + describe(details));
  // Beyond the supported range (docs/reliability.md "Beyond it"): `beyond_at(i, T)`,
  // axis i's problem, or a motion of T for it, lies beyond it; `step2_finishes(i, T)`,
  // its step 2 (the problem as the calculation solves it) answers a profile of T.
  auto beyond_at = [&](int i, double T) {
    return beyond_range != nullptr &&
           beyond_range(solved_problem(in, i, norm_per_axis), T, in.interface_of(i) == ControlInterface::Position);
  };
  auto step2_finishes = [&](int i, double T) {
    const AxisProblem ap = solved_problem(in, i, norm_per_axis);
    Profile prof;
    const Result r2 = in.interface_of(i) == ControlInterface::Velocity
                          ? solve_velocity_for_duration(ap.current, ap.target.velocity, ap.target.acceleration,
                                                        ap.limits, T, prof)
                          : solve_for_duration(ap, T, prof);
    return r2 == Result::Finished;
  };
  for (int i = 0; i < axes; ++i) {
    const DurationSet& got = t.duration_set(i);
    const DurationSet& ref = sets[static_cast<std::size_t>(i)];
    bool adopt_optimum = false;
    auto same_optimum = [](double a, double b) { return std::fabs(a - b) <= 1e-12 * (1 + b); };
    if (t.synchronization() != Synchronization::Phase && !same_optimum(got.t_min, ref.t_min)) {
      // Beyond the supported range time-optimality is not promised, and the one-axis
      // solver's optima with and without the duration set may differ (fuzz_step1
      // compares them only inside the range: a start at -2.6e5 against an
      // acceleration limit of 0.96, 6.8e5 s, with 1.4e-11 between them). There the
      // optimum calculate() reports must be one of the two.
      if (!beyond_at(i, std::fmax(got.t_min, ref.t_min)) ||
          !same_optimum(got.t_min, optimum_without_set(in, i, norm_per_axis))) {
        char text[200];
        std::snprintf(text, sizeof text, ": independent_min_duration %.17g differs from the one-axis solver's %.17g (%.17g without the set)",
                      got.t_min, ref.t_min, optimum_without_set(in, i, norm_per_axis));
        return fail("axis " + std::to_string(i) + text);
      }
      adopt_optimum = true;
    }
    // A set the calculation reports must be the one-axis solver's (blocked intervals included).
    // When the calculation reports the later of the two optima (adopt_optimum, beyond
    // the range), the reference's durations before it are not in play: calculate()
    // asks nothing shorter than its optimum, and the reference's blocked interval
    // ending there (within same_optimum's 1e-12 (1 + T)) is the gap between the two
    // optima (fuzz_sync f15d945d: rest to rest over -4.87 with v_min = -5.5e-5 and
    // v_max = 4.9e11, whose limit tolerance, 1e-12 of the larger limit, is 0.49: the
    // set's 594.7-s optimum passes v_min by 0.016 within it, the solver without the
    // set cruises at v_min for 88170.1 s, and the set blocks (594.7, 88170.1)).
    int skip = 0;
    while (adopt_optimum && skip < ref.n_blocked && ref.blocked[skip].hi <= got.t_min + 1e-12 * (1 + got.t_min)) ++skip;
    if (t.synchronization() != Synchronization::Phase && t.has_duration_set(i)) {
      bool same = got.n_blocked == ref.n_blocked - skip;
      for (int b = 0; same && b < got.n_blocked; ++b) {
        same = got.blocked[b].lo == ref.blocked[b + skip].lo && got.blocked[b].hi == ref.blocked[b + skip].hi;
      }
      if (!same) {
        std::string text = "axis " + std::to_string(i) + ": reported duration set differs from the one-axis solver's:";
        auto list = [&](const DurationSet& s) {
          char item[100];
          std::string out;
          for (int b = 0; b < s.n_blocked; ++b) {
            std::snprintf(item, sizeof item, " (%.17g, %.17g)", s.blocked[b].lo, s.blocked[b].hi);
            out += item;
          }
          return out;
        };
        return fail(text + " reported" + list(got) + ", one-axis" + list(ref));
      }
    }
    // The scans below then start this axis at the optimum the calculation reported:
    // the set's own t_min can be an isolated point step 2 refuses (a start at
    // a = -2.5e5 against a_max = 0.92, displacement -8.6e9: t_min 136602.142 s, then
    // blocked up to 136602.642 s, the optimum without the set).
    if (adopt_optimum) sets[static_cast<std::size_t>(i)].t_min = got.t_min;
  }
  const ::testing::AssertionResult valid = all_axes_valid(in, t, samples_per_phase, validity);
  if (!valid) return fail(valid.message());
  double longest = 0;
  for (int i = 0; i < axes; ++i) longest = std::max(longest, t.profile(i).duration());
  if (std::fabs(t.duration() - longest) > 1e-9 * (1 + longest)) return fail("duration() is not the longest axis");
  auto close = [](double a, double b) { return std::fabs(a - b) <= 1e-9 * (1 + std::fabs(b)); };
  char buf[160];
  if (in.synchronization == Synchronization::None) {
    for (int i = 0; i < axes; ++i) {
      const double own = t.independent_min_durations()[i];
      // An optimum within the band of the minimum duration lasts it: calculate()
      // keeps an optimum for a duration within lasting_band, 1e-9 max(1, T), the
      // `close` above. A start moving at -7e8 at its target (beyond the range) has
      // the optimum 0 and a set blocked from 1.4e-17 s (its drift's end within the
      // tolerance) to 4.3e15 s; a minimum duration of 1e-15 s is the optimum, not
      // 4.3e15 s (fuzz_sync 2bc1cccc). With a discrete duration the band is the
      // discrete one, min(1e-9 max(1, T), 1e-7 dt), even here where no grid applies
      // (calculate() takes lasting_band with the period): with dt = 1 ms, an axis at
      // rest at its target, optimum 0, is stretched to a minimum duration of 1e-9 s,
      // beyond that band's 1e-10 s (fuzz_sync 1afeffde).
      const double period = discrete ? in.control_period : 0.0;
      const bool stretched = in.minimum_duration > own &&
                             !(in.minimum_duration - own <= detail::lasting_band(in.minimum_duration, period));
      const double expected = stretched ? sets[static_cast<std::size_t>(i)].next_feasible(in.minimum_duration) : own;
      const double d = t.profile(i).duration();
      // Beyond the supported range the set and step 2 may disagree near an edge
      // (fuzz_step2 compares them only inside it). Where step 2 refuses the set's next
      // feasible duration, calculate() steps past it, at most 4 times by 1e-9 T +
      // 1e-12 (its None branch), so within 5e-9 (1 + T): 1.3e-5 s past 6560.05 s for
      // a start at v = v_max = 5.2e5 (fuzzing).
      const bool stepped = d > expected && d - expected <= 5e-9 * (1 + expected) && beyond_at(i, d) &&
                           !step2_finishes(i, expected);
      // And beyond it the set may block durations step 2 answers (fuzz_step2 holds the
      // two to agree only inside it): calculate() takes the minimum duration itself
      // when step 2 finishes there without asking the set, and no axis can last less,
      // so that answer (valid: all_axes_valid above) is the earliest there is. The set
      // is conservative, not the answer: fuzz_sync 9431a566, axis 5 starts at
      // a0 = a_min = -1.1946992082066698e-3, which is the acceleration tolerance
      // 1e-10 x a_max = 1e-10 x 1.19e7 to the last digit. Holding a_min (step 2's
      // lower extremal) stays within the end tolerances until its drift
      // |a0| T^2 / 2 reaches tol_p = 5e-8, T = 9.149e-3 s, and step 2 answers every
      // duration up to there; the set's hold test keeps 1e-6 of each bound as margin
      // (hold_for, src/solver/prepared.cpp), never holds that start, and blocks
      // (0, 0.28) s, 0.28 s being the first motion that brakes and comes back.
      // minimum_duration was 2.12e-3 s. (Inside the range |a_min| >= 1e-3 exceeds the
      // acceleration tolerance, at most 1e-10 x 1e6 = 1e-4.)
      const bool at_minimum = d < expected && close(d, in.minimum_duration) && beyond_at(i, d) &&
                              step2_finishes(i, in.minimum_duration);
      if (!close(d, expected) && !stepped && !at_minimum) {
        std::snprintf(buf, sizeof buf, "axis %d lasts %.17g, expected %.17g", i, d, expected);
        return fail(buf);
      }
    }
    v.kind = SyncVerdict::Solved;
    return v;
  }
  double T = 0;
  for (int i : synced) T = std::max(T, t.profile(i).duration());
  for (int i : synced) {
    if (!close(t.profile(i).duration(), T)) {
      std::snprintf(buf, sizeof buf, "axis %d lasts %.17g, not T* = %.17g", i, t.profile(i).duration(), T);
      return fail(buf);
    }
  }
  for (int i = 0; i < axes; ++i) {
    if (std::find(synced.begin(), synced.end(), i) == synced.end() &&
        std::fabs(t.profile(i).duration() - t.independent_min_durations()[i]) > 1e-9) {
      return fail("unsynchronised axis " + std::to_string(i) + " is not time-optimal");
    }
  }
  v.kind = SyncVerdict::Solved;
  if (synced.empty()) return v;
  if (discrete) {
    // T* is a multiple of the period, every axis accepts it, and no smaller multiple works.
    const double dt = in.control_period;
    // (T / dt rounds by an ulp of itself: 2e-6 periods at T / dt = 1e10.) And T* is a
    // profile's duration, the running double sum of its n phases (Profile::append):
    // each addition rounds by at most eps T / 2, and the phases themselves sum to the
    // requested k dt only to the rounding of the hold taken as the rest of it and of
    // the brake's shift (two more), so T* lies within (n + 1) eps T / 2 of k dt,
    // eps = DBL_EPSILON. Fuzzing (a6b3c8c7): 13 phases at T = 1.67e5 s lasting 8e-11 s
    // (2.75 ulps, 8.0e-5 periods of 1e-6 s) past k dt, against the 6.7e-5 periods of
    // the division alone; the bound is now 3.3e-4 periods there (3.3e-11 s), and at
    // most 2.5e-9 s at T = 1e6 s with 18 phases: far below any period's scale.
    int phases = 0;
    for (int i : synced) phases = std::max(phases, t.profile(i).phase_count());
    const double sum_rounding = (phases + 1) * 0.5 * std::numeric_limits<double>::epsilon();
    if (std::fabs(T / dt - std::round(T / dt)) > 1e-6 + (4e-16 + sum_rounding) * (T / dt)) {
      char text[160];
      std::snprintf(text, sizeof text, "T* = %.17g is not a multiple of the control period %.17g", T, dt);
      return fail(text);
    }
    const double Tc = reference_common_duration(in, sets, synced);
    // The scan is bounded (fuzz_sync timeouts: T* = 287710 s, a period of 1e-6 s
    // and a reference of 490 s are 2.9e11 multiples, each with step-2 solves beyond
    // the range). A multiple some set refuses jumps to that set's next feasible
    // duration (its blocked interval's end: the multiples between are refused too),
    // so inside the supported range, where every multiple the sets accept is a
    // failure, the scan takes at most one step per blocked interval (at most
    // 7 axes x 10) plus one, exactly as before. Only beyond the range does a
    // multiple the sets accept need step 2 (below), and there at most
    // kMaxStep2Probes of them are probed, the first ones after the reference:
    // time-optimality is not promised beyond the range, and a calculation that
    // skips a common multiple is still caught when that multiple is among the
    // first 256 (each probe is up to 7 step-2 solves, ~1e-5 s beyond the range).
    constexpr int kMaxStep2Probes = 256;
    constexpr int kMaxSteps = 4096;  // jumps + probes: 70 + 256 and their interleaving, with margin
    int probes = 0;
    bool stepped_past_refusal = false;  // beyond the range, step 2 refused a multiple the sets accept
    double k = std::ceil((Tc - grid_band(Tc, dt)) / dt);
    for (int step = 0; step < kMaxSteps && probes < kMaxStep2Probes && k * dt < T - 0.5 * dt; ++step) {
      const double c = k * dt;
      bool all = true;
      double next = c;
      for (int i : synced) {
        const DurationSet& s = sets[static_cast<std::size_t>(i)];
        // A multiple is common when every set contains it or it lies within
        // lasting_band(c, dt) = min(1e-9 max(1, c), 1e-7 dt) of the axis's optimum,
        // which calculate() then keeps for it. A multiple farther from the optimum
        // needs step 2, i.e. the set: the kept optimum would sit that far off the
        // grid, and past 1e-6 periods the grid test above refuses it anyway (1e-9 c
        // is 1e-6 periods of 1 ms at c = 1 s and grows with c). The continuous band
        // (1e-9 c) counted as common 0.5 s, 1.0000003e-6 periods of 1 ms past an
        // optimum of 0.499999999 s whose set is blocked up to 4.500000003 s, which
        // no profile on the grid serves (fuzz_sync 80d0f0e1).
        if (!detail::accepts(s, s.t_min, c, dt)) {
          all = false;
          next = std::max(next, s.next_feasible(c));
        }
      }
      if (!all) {
        if (!std::isfinite(next)) break;
        k = std::max(k + 1, std::ceil((next - grid_band(next, dt)) / dt));
        continue;
      }
      // Beyond the supported range a multiple the sets accept but some axis's step 2
      // refuses (as above) is not common: at 519689.840 s, the first multiple of 4 ms
      // after an optimum of 519689.837 s for starts at 1.3e5 against 2e5.
      bool beyond = false;
      for (int i : synced) beyond = beyond || beyond_at(i, c);
      if (beyond) {
        ++probes;
        for (int i : synced) all = all && !(beyond_at(i, c) && !step2_finishes(i, c));
        stepped_past_refusal = stepped_past_refusal || !all;
      }
      // Where step 2 refuses a duration the sets accept, calculate() steps past it by
      // 1e-9 T + 1e-12, at most 4 times, and then rounds up to the next multiple: so
      // beyond the range, after such a refusal, T* may lie up to 5e-9 (1 + T) + dt
      // past a common multiple, as the None check allows (1e-9 T is 400 periods of
      // 1e-6 s at T = 4e5 s: 408597.728895 s common, T* = 408597.729298 s after
      // refusals from 408597.728889 s on, fuzz_sync 05a81141). Time-optimality is
      // not promised there; inside the range no multiple is skipped.
      if (all && stepped_past_refusal && T - c <= 5e-9 * (1 + T) + dt) return v;
      if (all) {
        std::snprintf(buf, sizeof buf, "the smaller multiple %.17g is common (T* = %.17g)", c, T);
        return fail(buf);
      }
      k += 1;
    }
    return v;
  }
  const double ref = reference_common_duration(in, sets, synced);
  // Beyond the range, where some axis's step 2 refuses the scan's duration, which its
  // set accepts, calculate() steps past it by 1e-9 T + 1e-12 at most 4 times, so T*
  // may lie up to 5e-9 (1 + T) past it, as the None check allows (829770.9262 s
  // against the scan's 829770.9237 s, 3.0e-9 of it, for axes at 1e10 stretched to
  // a minimum duration: fuzz_sync 078532c4).
  bool stepped = false;
  if (T > ref && T - ref <= 5e-9 * (1 + ref)) {
    for (int i : synced) stepped = stepped || (beyond_at(i, T) && !step2_finishes(i, ref));
  }
  // Beyond the range a T* before the scan's duration is a valid answer when every
  // synchronised axis whose set refuses T* lies beyond the range there and its step 2
  // finishes at T* (its profile is judged above, all_axes_valid): the sets are exact
  // for the target itself, step 2 answers within the end tolerances, and beyond the
  // range those can dwarf the motion. An axis at p = 9.91e10 has tol_p = 1e-8 |p| =
  // 991 against a displacement of 1.5e-5 at velocities below 2.7e-4; its set blocks
  // (463.16, 29419.2412) s while step 2 ends 1.8e-4 (12 ulps of p) from the target at
  // 29419.1857 s and at 29418 s alike (fuzz_sync f08c4057: T* = 29419.1857 s, the
  // edge of another axis's set, the scan 29419.2412 s). Inside the range the sets
  // and step 2 agree (fuzz_step2), and this stays a finding.
  //
  // Inside the range too, a set leaves out the isolated feasible durations other than
  // t_min (fill_duration_set: two blocked gaps meeting at one extremal duration), and
  // calculate() asks step 2 at T without the set when an axis has none yet: axes that
  // share one exact extremal meet there. Six forward-only axes from v = 1.9e-13 to
  // 1.9e-4 at a = -0.0683 at their start position (fuzz_sync 3ba18b48): axis 3's
  // optimum, T0 = 9.0820167581864443e-6 s, is the other axes' exact extremal too (the
  // same jerk, no limit reached), which their sets drop from a blocked interval
  // (1.2247e-6, 9.0925e-6) s — the tolerances hold their start within 1.2e-6 s — and
  // step 2 answers T0 exactly and refuses T0 ± 1e-16 s. Such a T* is accepted when step
  // 2 finishes at it and refuses 1e-8 of it either side (beyond the sets' 1e-9 band,
  // where fuzz_step2 holds set and step 2 to agree): an isolated point, not a set
  // that blocks a stretch step 2 answers. (No set-common duration lies below the scan's,
  // so none below T* either; an isolated point earlier still is not judged.) Step 2
  // answers such a point to the ulp, and the profiles' phase sums differ from the
  // duration calculate() asked by a few ulps: in fuzz_sync 7171dd01 it asked axis 0
  // for axis 2's optimum 8.9649993753325999e-6 s, axis 0's phases sum to
  // ...5982e-6 s and T*, the longest sum, is ...6016e-6 s; step 2 refuses both. So
  // step 2 is asked at each synchronised profile's duration that lasts T*.
  auto isolated_point = [&](int i) {
    for (int k : synced) {
      const double at = t.profile(k).duration();
      if (close(at, T) && step2_finishes(i, at) && !step2_finishes(i, at * (1 - 1e-8)) &&
          !step2_finishes(i, at * (1 + 1e-8))) {
        return true;
      }
    }
    return false;
  };
  //
  // And a set is exact for the target itself, step 2 within the end tolerances: where
  // an edge's extremal barely moves with T, the tolerance moves the edge far. Axis 2
  // of fuzz_sync 96fe7275 brakes from v = 410.9 at a_min = -492 and ends at
  // a_f = -75.1 through a_max = 1.53e-3: its lower extremal P_min(T) stays within
  // 4e-9 of D from T = 0.86272 s to 0.8629 s (tol_p = 1.7e-6), so its set, blocked up
  // to the exact crossing 0.86279264 s, refuses what step 2 answers from about
  // 0.8627178 s on; T* = 0.86272665 s (axis 3's edge) lies 7.6e-5 of T before it. Such a T* is accepted when step 2 finishes
  // at it and the exact set of the target moved by (1 - 1e-6)·tol_p either way (the
  // library's step 1, checked by fuzz_step1) contains it, as fuzz_step2 accepts an
  // answer before t_min (tolerance_admits_earlier, fuzz_check.hpp).
  auto set_of_a_tolerated_target_contains = [&](int i, double at) {
    return in.interface_of(i) == ControlInterface::Position &&
           some_tolerated_target_set(solved_problem(in, i, norm_per_axis),
                                     [at](const DurationSet& ds) { return ds.contains(at); });
  };
  bool earlier_within_tolerances = false;
  if (T < ref) {
    earlier_within_tolerances = true;
    for (int i : synced) {
      if (detail::accepts(sets[static_cast<std::size_t>(i)], sets[static_cast<std::size_t>(i)].t_min, T)) continue;
      const bool finishes = step2_finishes(i, T);
      earlier_within_tolerances =
          earlier_within_tolerances &&
          ((finishes && (beyond_at(i, T) || set_of_a_tolerated_target_contains(i, T))) || isolated_point(i));
    }
  }
  if (!close(T, ref) && !stepped && !earlier_within_tolerances) {
    std::snprintf(buf, sizeof buf, "T* = %.17g, the independent scan finds %.17g", T, ref);
    return fail(buf);
  }
  double lo_bound = 0;
  for (int i : synced) lo_bound = std::max(lo_bound, t.independent_min_durations()[i]);
  v.pushed_past_blocked = T > std::max(lo_bound, in.minimum_duration) * (1 + 1e-9) + 1e-12;
  return v;
}

}  // namespace softmotion::testing
