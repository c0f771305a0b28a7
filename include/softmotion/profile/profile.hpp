// softmotion — the profile of one axis: a start state and constant-jerk phases
// (ALGORITHM.md §1; paper §III-A.1 "elementary motions").
#pragma once

#include <cmath>
#include <optional>

#include "softmotion/core/integrate.hpp"
#include "softmotion/core/state.hpp"
#include "softmotion/detail/roots.hpp"

namespace softmotion {

/// One constant-jerk phase.
struct Phase {
  double duration = 0.0;  ///< [s] >= 0
  double jerk = 0.0;      ///< [unit/s³]
};

/// Smallest and largest position of a profile over [0, duration()], with the
/// first time each is attained.
struct PositionExtrema {
  double min_position = 0.0;  ///< [unit]
  double min_time = 0.0;      ///< [s]
  double max_position = 0.0;  ///< [unit]
  double max_time = 0.0;      ///< [s]
};

namespace detail {
struct ProfileWriter;  // the solver's closed forms, which integrate their phases themselves (not API)
}  // namespace detail

/// Motion of one axis: a start state followed by up to `kMaxPhases`
/// constant-jerk phases.
///
/// A time-optimal profile has at most 7 phases (paper §III-A.2), plus up to 2
/// brake phases in front when the start state is outside the limits
/// (ALGORITHM.md §5; a start beyond both a velocity and an acceleration limit, or
/// limit sets with a velocity range narrower than a²/(2 j_max), need up to 4).
/// Fixed-duration profiles that blend two extremal profiles (docs/math/step2.md)
/// may need up to 13 phases.
///
/// Class invariant: the state at the start of every phase is the exact
/// integration of the previous phases (stored once, so `at_time` evaluates a
/// single cubic — ALGORITHM.md §1). Phases of zero duration are not stored.
/// (One exception: an axis of a phase-synchronised motion stores its line's states
/// scaled onto it, which differ from its own integration by the rounding of the
/// data's collinearity: detail::write_line_axis.)
/// The profile holds no heap memory; copying it is a memcpy.
class Profile {
 public:
  /// Capacity: a brake of up to 4 phases (a start beyond both a velocity and an
  /// acceleration limit) followed by the blend of two 7-phase extremal profiles,
  /// which has up to 13 (step 2): 17. With 16, a blend after a 4-phase brake did
  /// not fit and step 2 refused a feasible duration (the long sweeps, brake_start).
  /// 18 rather than 17: with 17 (and 20) the one-axis solve took 50 % longer on
  /// this machine (measured with `softmotion bench`; the layout of the state array
  /// matters to the store-to-load forwarding of the phase loop).
  static constexpr int kMaxPhases = 18;

  /// Empty profile at rest at position 0.
  constexpr Profile() noexcept = default;
  /// Empty profile (zero duration) starting at `start`.
  explicit constexpr Profile(const State& start) noexcept { reset(start); }

  /// Remove every phase and set the start state.
  constexpr void reset(const State& start) noexcept {
    n_ = 0;
    n_brake_ = 0;
    t_[0] = 0.0;
    s_[0] = start;
  }

  /// Append a phase. Durations <= 0 are dropped (they do not move the state).
  /// Returns false (and leaves the profile unchanged) when the profile is full.
  constexpr bool append(double duration, double jerk) noexcept {
    if (!(duration > 0.0)) return true;
    if (n_ >= kMaxPhases) return false;
    j_[n_] = jerk;
    t_[n_ + 1] = t_[n_] + duration;
    d_[n_] = duration;
    s_[n_ + 1] = integrate(s_[n_], duration, jerk);
    ++n_;
    return true;
  }

  /// Append `count` phases (durations[i], jerks[i]) as `append` would one by one.
  /// Faster for a whole profile: the running state stays in registers instead of
  /// being read back from the slot just written (a store-forwarding stall per
  /// phase). Returns false, with the phases that fitted appended, when full.
  constexpr bool append(const double* durations, const double* jerks, int count) noexcept {
    State s = s_[n_];
    double t = t_[n_];
    int n = n_;
    bool fitted = true;
    for (int i = 0; i < count; ++i) {
      const double d = durations[i];
      if (!(d > 0.0)) continue;
      if (n >= kMaxPhases) {
        fitted = false;
        break;
      }
      const double jk = jerks[i];
      s = integrate(s, d, jk);
      t += d;
      j_[n] = jk;
      d_[n] = d;
      t_[n + 1] = t;
      s_[n + 1] = s;
      ++n;
    }
    n_ = n;
    return fitted;
  }

  /// Declare the first `count` phases as the brake pre-profile (ALGORITHM.md §5).
  constexpr void set_brake_phase_count(int count) noexcept { n_brake_ = count < n_ ? count : n_; }

  /// Total duration [s].
  [[nodiscard]] constexpr double duration() const noexcept { return t_[n_]; }
  /// Number of stored phases.
  [[nodiscard]] constexpr int phase_count() const noexcept { return n_; }
  /// Number of leading brake phases (0 when the start state was within the limits).
  [[nodiscard]] constexpr int brake_phase_count() const noexcept { return n_brake_; }
  /// Duration of the brake pre-profile [s].
  [[nodiscard]] constexpr double brake_duration() const noexcept { return t_[n_brake_]; }
  /// Phase `i` (0 <= i < phase_count()).
  [[nodiscard]] constexpr Phase phase(int i) const noexcept { return Phase{d_[i], j_[i]}; }
  /// Time at which phase `i` starts [s] (i == phase_count() gives duration()).
  [[nodiscard]] constexpr double phase_start_time(int i) const noexcept { return t_[i]; }
  /// State at the start of phase `i` (i == phase_count() gives the end state).
  [[nodiscard]] constexpr const State& phase_start_state(int i) const noexcept { return s_[i]; }
  /// Start state.
  [[nodiscard]] constexpr const State& start_state() const noexcept { return s_[0]; }
  /// End state (the exact integration of all phases).
  [[nodiscard]] constexpr const State& end_state() const noexcept { return s_[n_]; }

  /// Sample at time `t` [s]. Before 0 the start state is returned (with the jerk
  /// of the first phase). After `duration()` the end state (p, v, a) continues with
  /// zero jerk: position p + v τ + a τ²/2, velocity v + a τ, acceleration a, jerk 0,
  /// τ = t - duration(). With a = 0 that is a constant velocity, within the limits;
  /// with a != 0 the velocity grows without bound and crosses a velocity limit after
  /// some time, and right after the end when the end state is not holdable
  /// (`holdable`, solver/solver.hpp). For a continuation that keeps the limits, see
  /// settle_acceleration and OnlineGenerator (docs/online.md "After the end").
  [[nodiscard]] constexpr Sample at_time(double t) const noexcept {
    if (!(t > 0.0)) {
      const State& s = s_[0];
      return Sample{s.position, s.velocity, s.acceleration, n_ > 0 ? j_[0] : 0.0};
    }
    if (t >= t_[n_]) return integrate_sample(s_[n_], t - t_[n_], 0.0);
    int k = 0;
    while (k + 1 < n_ && t >= t_[k + 1]) ++k;
    return integrate_sample(s_[k], t - t_[k], j_[k]);
  }

  /// Like at_time, for times that only move forward (a control loop): the search
  /// starts at phase `hint` and leaves there the phase containing `t` (start at 0).
  [[nodiscard]] constexpr Sample at_time(double t, int& hint) const noexcept {
    if (!(t > 0.0) || t >= t_[n_]) return at_time(t);
    int k = hint > 0 && hint < n_ && t >= t_[hint] ? hint : 0;
    while (k + 1 < n_ && t >= t_[k + 1]) ++k;
    hint = k;
    return integrate_sample(s_[k], t - t_[k], j_[k]);
  }

  /// Position extrema over [0, duration()]: phase borders and the interior
  /// instants where the velocity crosses zero.
  [[nodiscard]] PositionExtrema position_extrema() const noexcept {
    PositionExtrema e{s_[0].position, 0.0, s_[0].position, 0.0};
    auto consider = [&e](double p, double t) {
      if (p < e.min_position) {
        e.min_position = p;
        e.min_time = t;
      }
      if (p > e.max_position) {
        e.max_position = p;
        e.max_time = t;
      }
    };
    for (int k = 0; k < n_; ++k) {
      const State& s = s_[k];
      // v(τ) = v + a τ + j τ²/2 = 0 inside the phase.
      double r[2];
      const int m = detail::solve_quadratic(0.5 * j_[k], s.acceleration, s.velocity, r);
      for (int i = 0; i < m; ++i) {
        if (r[i] > 0.0 && r[i] < d_[k]) consider(integrate(s, r[i], j_[k]).position, t_[k] + r[i]);
      }
      consider(s_[k + 1].position, t_[k + 1]);
    }
    return e;
  }

  /// First time in [0, duration()] at which the position equals `position`,
  /// or nullopt if it never does.
  [[nodiscard]] std::optional<double> first_time_at_position(double position) const noexcept {
    if (s_[0].position == position) return 0.0;
    for (int k = 0; k < n_; ++k) {
      const State& s = s_[k];
      const double c[4] = {j_[k] / 6.0, 0.5 * s.acceleration, s.velocity, s.position - position};
      double r[3];
      const int m = detail::roots_in_interval(c, 3, 0.0, d_[k], r);
      if (m > 0) return t_[k] + r[0];
    }
    return std::nullopt;
  }

 private:
  friend struct detail::ProfileWriter;
  int n_ = 0;
  int n_brake_ = 0;
  double t_[kMaxPhases + 1] = {};  // phase start times, t_[n_] = duration
  double d_[kMaxPhases] = {};      // phase durations (stored, not differenced, to keep them exact)
  double j_[kMaxPhases] = {};      // phase jerks
  State s_[kMaxPhases + 1] = {};   // state at each phase start, s_[n_] = end state
};

}  // namespace softmotion
