// softmotion — a motion through via points: a sequence of N-axis sections
// (straight-line parts and synchronised transitions; ALGORITHM.md §10).
#pragma once

#include <algorithm>
#include <optional>
#include <vector>

#include "softmotion/sync/trajectory.hpp"

namespace softmotion {

/// What the planner did at one via point (paper §IV-C's transition table, per axis).
///
/// A stopped via point (asked for in PathInput::stop_at, or made a stop because no
/// transition kept corner_tolerance or the norm limits) has no transition: t_imp,
/// corner_deviation, v_in, v_out, distance and t_opt are 0 and feasible is empty,
/// whichever the reason; t_stop is the time the stop takes (the end of the incoming
/// segment's deceleration plus the outgoing one's acceleration), start_time when the
/// motion reaches the via point.
template <int N>
struct TransitionReport {
  int via = 0;             ///< index of the via point in the input (1 .. n-1)
  bool stopped = false;    ///< the motion stops exactly at this via point (no transition)
  Vector<N> v_in;          ///< [unit/s] per axis: velocity at the end of the incoming cruise, V(IC_T)
  Vector<N> v_out;         ///< [unit/s] per axis: velocity at the start of the outgoing cruise, V(FC_T)
  Vector<N> distance;      ///< [unit] per axis: displacement of the transition, D
  Vector<N> t_opt;         ///< [s] per axis: time-optimal transition duration, T_opt
  double t_stop = 0.0;     ///< [s] duration of stopping at the via point instead (T_stop)
  double t_imp = 0.0;      ///< [s] the synchronised transition duration (T_imp); 0 when stopped
  double start_time = 0.0; ///< [s] when the transition (or the stop) begins in the path
  std::vector<DurationSet> feasible;  ///< per axis: the durations the transition can take (paper Fig. 9)
  double corner_deviation = 0.0;      ///< [unit] closest approach of the path to the via point
  double speed_factor = 1.0;          ///< cruise speeds around this via point scaled by this (tolerances)
};

namespace detail {
template <int N>
struct PathTrajectoryAccess;
}  // namespace detail

/// A motion through via points as consecutive N-axis sections. It allocates
/// (its size grows with the number of via points), so it is planned offline;
/// queries are allocation-free.
///
/// Invariant: section k starts where section k-1 ends (same position, velocity
/// and acceleration); the first starts at the first point at rest, the last ends
/// at the last point at rest.
template <int N>
class PathTrajectory {
 public:
  PathTrajectory() = default;

  /// [s] duration of the whole motion.
  [[nodiscard]] double duration() const noexcept { return starts_.empty() ? 0.0 : starts_.back() + last_duration(); }
  /// Number of axes (0 before planning).
  [[nodiscard]] int axes() const noexcept { return sections_.empty() ? 0 : sections_.front().axes(); }
  /// Number of sections: the bodies (accelerate, cruise, decelerate or parts of them) and transitions.
  [[nodiscard]] int section_count() const noexcept { return static_cast<int>(sections_.size()); }
  /// Section k (0 <= k < section_count()), an N-axis trajectory of its own time.
  [[nodiscard]] const Trajectory<N>& section(int k) const noexcept { return sections_[static_cast<std::size_t>(k)]; }
  /// [s] start time of section k.
  [[nodiscard]] double section_start(int k) const noexcept { return starts_[static_cast<std::size_t>(k)]; }

  /// State of every axis at `t` [s] (clamped to the path: at rest before and after).
  void at_time(double t, Vector<N>& position, Vector<N>& velocity, Vector<N>& acceleration,
               Vector<N>& jerk) const noexcept {
    const int k = section_at(t);
    const Trajectory<N>& s = sections_[static_cast<std::size_t>(k)];
    s.at_time(local_time(k, t), position, velocity, acceleration, jerk);
  }
  /// Position of every axis at `t` [s].
  void at_time(double t, Vector<N>& position) const noexcept {
    const int k = section_at(t);
    const Trajectory<N>& s = sections_[static_cast<std::size_t>(k)];
    s.at_time(local_time(k, t), position);
  }

  /// Position extrema of `axis` over the whole path, with their times.
  [[nodiscard]] PositionExtrema position_extrema(int axis) const noexcept {
    PositionExtrema e{};
    for (std::size_t k = 0; k < sections_.size(); ++k) {
      const PositionExtrema s = sections_[k].position_extrema(axis);
      if (k == 0 || s.min_position < e.min_position) {
        e.min_position = s.min_position;
        e.min_time = s.min_time + starts_[k];
      }
      if (k == 0 || s.max_position > e.max_position) {
        e.max_position = s.max_position;
        e.max_time = s.max_time + starts_[k];
      }
    }
    return e;
  }
  /// First time `axis` is at `position`, or nullopt.
  [[nodiscard]] std::optional<double> first_time_at_position(int axis, double position) const noexcept {
    for (std::size_t k = 0; k < sections_.size(); ++k) {
      if (const auto t = sections_[k].first_time_at_position(axis, position)) return *t + starts_[k];
    }
    return std::nullopt;
  }

  /// One report per via point (in order).
  [[nodiscard]] const std::vector<TransitionReport<N>>& transitions() const noexcept { return transitions_; }
  /// [s] duration if the motion stopped at every via point.
  [[nodiscard]] double duration_stop_at_via() const noexcept { return stop_duration_; }

 private:
  friend struct detail::PathTrajectoryAccess<N>;
  double last_duration() const noexcept { return sections_.back().duration(); }
  // Time within section k, clamped to it; from duration() on exactly the last
  // section's end: t - start carries the rounding of t (0.03 s at 2e14 s, a path
  // of slow limits in fuzzing), which at_time(duration()) must not turn into a
  // velocity at the end.
  double local_time(int k, double t) const noexcept {
    const Trajectory<N>& s = sections_[static_cast<std::size_t>(k)];
    if (static_cast<std::size_t>(k) + 1 == sections_.size() && t >= duration()) return s.duration();
    return std::clamp(t - starts_[static_cast<std::size_t>(k)], 0.0, s.duration());
  }

  int section_at(double t) const noexcept {
    // Last section starting at or before t (binary search; at least one section).
    const auto it = std::upper_bound(starts_.begin(), starts_.end(), t);
    const auto k = it == starts_.begin() ? 0 : (it - starts_.begin()) - 1;
    return static_cast<int>(k);
  }

  std::vector<Trajectory<N>> sections_;
  std::vector<double> starts_;
  std::vector<TransitionReport<N>> transitions_;
  double stop_duration_ = 0.0;
};

namespace detail {
/// The planner's write access to a PathTrajectory (not API).
template <int N>
struct PathTrajectoryAccess {
  static void clear(PathTrajectory<N>& p) {
    p.sections_.clear();
    p.starts_.clear();
    p.transitions_.clear();
    p.stop_duration_ = 0.0;
  }
  static void append(PathTrajectory<N>& p, const Trajectory<N>& s) {
    p.starts_.push_back(p.duration());
    p.sections_.push_back(s);
  }
  static std::vector<TransitionReport<N>>& transitions(PathTrajectory<N>& p) { return p.transitions_; }
  static void set_stop_duration(PathTrajectory<N>& p, double d) noexcept { p.stop_duration_ = d; }
};
}  // namespace detail

}  // namespace softmotion
