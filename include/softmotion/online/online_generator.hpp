// softmotion — the online loop: re-planning every control cycle when the input
// changes (docs/online.md, paper §IV-B "on-line trajectory planning").
#pragma once

#include <chrono>
#include <cmath>
#include <cstring>

#include "softmotion/online/output.hpp"
#include "softmotion/sync/synchronizer.hpp"

// GCC 12 reports the payloads of the (engaged-checked) std::optional members of
// Input as maybe-uninitialised when they are copied or compared; a false positive.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace softmotion {

/// Online trajectory generation for a controller that calls `update` every
/// control period.
///
/// Each cycle: when the input (targets, limits, modes, or a current state other
/// than the one this generator produced last cycle) changed, the trajectory is
/// re-planned from the input's current state — so position, velocity and
/// acceleration are continuous — and the output is its state one period later;
/// otherwise the stored trajectory is evaluated one period further. Velocity
/// control (per axis or global) plans to the commanded velocity and acceleration
/// with the position free: the paper's joystick mode, re-planned whenever the
/// command changes. Limits lowered below the current state brake into the new
/// limits (the solver's brake pre-profile; docs/online.md).
///
/// After the end (docs/online.md "After the end") `update` keeps answering
/// `Finished`, and each axis, from its end on (its profile's end, or the
/// trajectory's if that comes first by rounding), continues from its exact target
/// state (a velocity-controlled axis: its target velocity and acceleration at the
/// profile's end position) with the jerk-limited motion of
/// `settle_acceleration`, computed once: an axis ending at a = 0 keeps its velocity
/// (standing still at a target at rest); a holdable end state ramps its acceleration
/// to zero at the jerk limit and then keeps the velocity reached, within the limits;
/// an end state that is not holdable (Trajectory::end_state_holdable) brakes onto the
/// velocity limit it would cross and keeps that, after peaking beyond it by
/// v + a²/(2 max_jerk) - max_velocity, the least a jerk-limited motion can. The
/// continuation is evaluated in closed form from the target state: no drift from
/// re-integration. It keeps each axis's own limits, not norm limits or a
/// phase-synchronised straight line.
///
/// Real time: `update` is `noexcept`; for a fixed N it allocates nothing
/// (Dynamic allocates only in the constructors). On an input error it returns the
/// code and leaves both the generator and `output` unchanged.
template <int N>
class OnlineGenerator {
 public:
  /// Fixed N. `control_period` [s] in [1e-9, 1e6] (tolerance::valid_control_period,
  /// checked by `update`).
  template <int M = N, std::enable_if_t<M != Dynamic, int> = 0>
  explicit OnlineGenerator(double control_period) noexcept : dt_(control_period) {
    zero_produced();
  }
  /// Dynamic N (allocates).
  template <int M = N, std::enable_if_t<M == Dynamic, int> = 0>
  OnlineGenerator(int axes, double control_period)
      : dt_(control_period), last_(axes), buffers_{Trajectory<N>(axes), Trajectory<N>(axes)} {
    for (Vector<N>* v : {&produced_position_, &produced_velocity_, &produced_acceleration_}) v->resize(axes);
    hints_.assign(static_cast<std::size_t>(axes), 0);
    after_.resize(static_cast<std::size_t>(axes));
    after_ready_.assign(static_cast<std::size_t>(axes), 0);
    zero_produced();
  }

  /// The control period [s].
  [[nodiscard]] double control_period() const noexcept { return dt_; }

  /// The trajectory being followed.
  [[nodiscard]] const Trajectory<N>& trajectory() const noexcept { return buffers_[current_]; }

  /// Forget the trajectory: the next update re-plans.
  void reset() noexcept { has_trajectory_ = false; }

  /// One control cycle. Returns Working, Finished, or an error code (input
  /// errors: see `validate`; ErrorInvalidControlPeriod for a bad period;
  /// ErrorSizeMismatch for a Dynamic input or output of another axis count than the
  /// generator's).
  [[nodiscard]] Result update(const Input<N>& input, Output<N>& output) noexcept {
    if (!tolerance::valid_control_period(dt_)) return Result::ErrorInvalidControlPeriod;
    if (!sized_for(input, output)) return Result::ErrorSizeMismatch;
    const bool replan = !has_trajectory_ || changed(input);
    // `output` is written only once the cycle cannot fail any more: a refused input
    // leaves it as it was (docs/online.md).
    if (replan) {
      // Plan into the spare buffer: a failed calculation leaves the trajectory
      // being followed untouched.
      const int spare = 1 - current_;
      const auto t0 = std::chrono::steady_clock::now();
      const Result r = calculate(input, buffers_[spare]);
      const auto t1 = std::chrono::steady_clock::now();
      if (r != Result::Finished) return r;
      current_ = spare;
      last_ = input;
      cycles_ = 0;
      for (int& h : hints_) h = 0;
      for (unsigned char& ready : after_ready_) ready = 0;
      has_trajectory_ = true;
      output.calculation_duration_us = std::chrono::duration<double, std::micro>(t1 - t0).count();
      output.trajectory = buffers_[current_];
    } else {
      output.calculation_duration_us = 0.0;
    }
    output.new_calculation = replan;
    // The time as a count of periods, not a running sum: k dt is exactly the duration
    // of a discrete-duration trajectory (a multiple k dt of the period), which a sum of
    // k periods misses by a few ulps either way (ten periods of 0.01 s sum to
    // 0.09999999999999999 s) and then ends a cycle late.
    ++cycles_;
    time_ = static_cast<double>(cycles_) * dt_;
    output.time = time_;
    sample(output);
    produced_position_ = output.new_position;
    produced_velocity_ = output.new_velocity;
    produced_acceleration_ = output.new_acceleration;
    return time_ >= buffers_[current_].duration() ? Result::Finished : Result::Working;
  }

 private:
  // Anything but the current state differs from the input of the last
  // calculation, or the current state is not the one produced last cycle (the
  // caller fed back a measured state, or moved the axis).
  bool changed(const Input<N>& in) const noexcept {
    const Input<N>& a = last_;
    if (in.axes() != a.axes()) return true;
    if (in.synchronization != a.synchronization || in.control_interface != a.control_interface ||
        in.minimum_duration != a.minimum_duration || in.duration_discretization != a.duration_discretization ||
        in.control_period != a.control_period || in.duration_sets != a.duration_sets ||
        in.require_holdable_target != a.require_holdable_target) {
      return true;
    }
    // Bitwise comparisons of whole vectors (this runs every cycle): a value that is
    // equal but not identical (0.0 and -0.0) merely causes one more re-plan.
    if (!same(in.current_position, produced_position_) || !same(in.current_velocity, produced_velocity_) ||
        !same(in.current_acceleration, produced_acceleration_) || !same(in.target_velocity, a.target_velocity) ||
        !same(in.target_acceleration, a.target_acceleration) || !same(in.max_velocity, a.max_velocity) ||
        !same(in.max_acceleration, a.max_acceleration) || !same(in.max_jerk, a.max_jerk)) {
      return true;
    }
    auto differ = [](const auto& x, const auto& y) { return x.has_value() != y.has_value() || (x && !same(*x, *y)); };
    if (differ(in.min_velocity, a.min_velocity) || differ(in.min_acceleration, a.min_acceleration)) return true;
    if (in.per_axis_control_interface.has_value() != a.per_axis_control_interface.has_value() ||
        (in.per_axis_control_interface && *in.per_axis_control_interface != *a.per_axis_control_interface)) {
      return true;
    }
    if (in.norm_limits.has_value() != a.norm_limits.has_value() ||
        (in.norm_limits && (in.norm_limits->max_velocity != a.norm_limits->max_velocity ||
                            in.norm_limits->max_acceleration != a.norm_limits->max_acceleration ||
                            in.norm_limits->max_jerk != a.norm_limits->max_jerk))) {
      return true;
    }
    // Target positions matter for position-controlled axes only (a velocity axis's is free).
    if (!in.per_axis_control_interface) {
      return in.control_interface == ControlInterface::Position && !same(in.target_position, a.target_position);
    }
    for (int i = 0; i < in.axes(); ++i) {
      if (in.interface_of(i) == ControlInterface::Position && in.target_position[i] != a.target_position[i]) {
        return true;
      }
    }
    return false;
  }

  // Inside an axis's profile: the profile. From its end on: the motion after the end
  // (after_end), from the exact target state.
  void sample(Output<N>& out) noexcept {
    const Trajectory<N>& t = buffers_[current_];
    for (int i = 0; i < last_.axes(); ++i) {
      const Profile& p = t.profile(i);
      // An axis is at its end once its profile is, or once the trajectory is (update
      // then answers Finished): a synchronised profile's phases may sum to an ulp or
      // two more than the trajectory's duration (1.0050000000000003 s against
      // 1.0050000000000001 s), and the last sample would stop short of the target.
      const double end = p.duration() < t.duration() ? p.duration() : t.duration();
      const Sample s = time_ < end ? p.at_time(time_, hints_[static_cast<std::size_t>(i)])
                                   : after_end(i).at_time(time_ - end);
      out.new_position[i] = s.position;
      out.new_velocity[i] = s.velocity;
      out.new_acceleration[i] = s.acceleration;
      out.new_jerk[i] = s.jerk;
    }
  }

  // The motion of axis i after its end: settle_acceleration from the exact target
  // state under the axis's limits, computed the first time it is needed after a
  // calculation (once, not every cycle; not at all for a target changed before it
  // is reached). The input was validated, so the answer is Finished; on the
  // unobserved ErrorNoSolution the profile holds the plain ramp to a = 0.
  const Profile& after_end(int i) noexcept {
    const std::size_t k = static_cast<std::size_t>(i);
    if (!after_ready_[k]) {
      const AxisProblem ap = detail::axis_problem(last_, i);
      State end = ap.target;
      if (last_.interface_of(i) == ControlInterface::Velocity) {
        end.position = buffers_[current_].profile(i).end_state().position;  // the position is free
      }
      (void)settle_acceleration(end, ap.limits, after_[k]);
      after_ready_[k] = 1;
    }
    return after_[k];
  }

  // Dynamic: the per-axis state was sized by the constructor, and every axis of the
  // input is written into `output` (an input of more axes overran both).
  bool sized_for(const Input<N>& in, const Output<N>& out) const noexcept {
    if constexpr (N == Dynamic) {
      const Eigen::Index n = static_cast<Eigen::Index>(hints_.size());
      return in.axes() == n && out.new_position.size() == n && out.new_velocity.size() == n &&
             out.new_acceleration.size() == n && out.new_jerk.size() == n;
    } else {
      (void)in;
      (void)out;
      return true;
    }
  }

  static bool same(const Vector<N>& x, const Vector<N>& y) noexcept {
    return x.size() == y.size() &&
           std::memcmp(x.data(), y.data(), static_cast<std::size_t>(x.size()) * sizeof(double)) == 0;
  }

  void zero_produced() noexcept {
    produced_position_.setZero();
    produced_velocity_.setZero();
    produced_acceleration_.setZero();
  }

  double dt_;
  Input<N> last_{};                 // input of the last calculation
  Trajectory<N> buffers_[2]{};      // the trajectory being followed and a spare for re-planning
  int current_ = 0;
  bool has_trajectory_ = false;
  double time_ = 0.0;               // cycles_ periods into the trajectory
  long long cycles_ = 0;            // periods since the last calculation
  Vector<N> produced_position_, produced_velocity_, produced_acceleration_;
  AxisArray<int, N> hints_{};       // phase of each axis at the last sample (times only grow)
  AxisArray<Profile, N> after_{};   // each axis's motion after its end (after_end) ...
  AxisArray<unsigned char, N> after_ready_{};  // ... once computed for the trajectory followed
};

}  // namespace softmotion

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
