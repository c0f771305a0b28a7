// softmotion — online pose generation: the rotation-vector formulation
// re-anchored at every re-plan, through OnlineGenerator<6> (paper §IV-B,
// ALGORITHM.md §11-12, docs/math/pose.md §6).
#pragma once

#include <chrono>
#include <cmath>

#include "softmotion/online/online_generator.hpp"
#include "softmotion/pose/pose_planner.hpp"
#include "softmotion/pose/pose_trajectory.hpp"
#include "softmotion/pose/pose_types.hpp"
#include "softmotion/pose/pose_validate.hpp"

namespace softmotion {

/// What `PoseOnlineGenerator::update` produces each control cycle.
struct PoseOutput {
  PoseState state;                       ///< pose, twist, twist rate and twist jerk to command this cycle
  double time = 0.0;                     ///< [s] time reached in the current trajectory
  bool new_calculation = false;          ///< true when this cycle re-planned (re-anchored)
  double calculation_duration_us = 0.0;  ///< [µs] time spent re-planning this cycle (0 otherwise)
  bool limits_certified = true;          ///< the trajectory followed provably keeps the limits
  PoseTrajectory trajectory;             ///< the trajectory being followed (updated on re-plans)

  /// Carry the new state into the next cycle's input (its current state).
  void pass_to_input(PoseInput& input) const noexcept { state.pass_to_input(input); }
};

/// Online pose generation for a controller that calls `update` every control period.
///
/// Position control follows a target pose (with a target twist and twist rate);
/// velocity control follows a commanded twist — the 6-axis joystick of paper §IV-B.
/// Whenever the input changes (targets, limits, modes, or a current state other
/// than the one produced last cycle) the motion is re-planned from the current
/// state: the chart is re-anchored there (Q_ref = current orientation, r = 0,
/// ṙ = ω, r̈ = α in the Q_ref frame), the target mapped into it
/// (r_f = log(Q_ref⁻¹ Q_f) on the short arc, ṙ_f = J(r_f)⁻¹ ω_f, r̈_f likewise),
/// and the six chart coordinates handed to an OnlineGenerator<6>. Pose, twist and
/// twist rate are therefore continuous across re-plans.
///
/// Limits: the per-coordinate limits come from the budget of so3_bounds.hpp, so
/// |ω|, |α| and the angular jerk stay within the user's limits whenever
/// `PoseOutput::limits_certified` (docs/math/pose.md §5 says when it is not). A
/// rest-to-rest move planned here is the same geodesic as plan_pose's, but under
/// that budget (slightly below the angular acceleration and jerk limits), so that
/// a later re-plan can always contain the state it produced.
///
/// A target with a nonzero twist is passed through and the twist then held
/// (re-anchoring as needed, so that a constant angular velocity is a rotation about
/// a fixed axis, exactly). Under velocity control the twist commanded is reached at
/// the end of a transition up to the Jacobian's effect over that transition; the
/// generator then re-anchors until it is reached exactly (each re-plan continuous)
/// and only then returns Finished.
///
/// Real time: `update` is noexcept and allocates nothing. On an input error it
/// returns the code and leaves the generator and `output` unchanged.
class PoseOnlineGenerator {
 public:
  /// `control_period` [s] in [1e-9, 1e6] (tolerance::valid_control_period, checked by `update`).
  explicit PoseOnlineGenerator(double control_period) noexcept : inner_(control_period) {}

  /// The control period [s].
  [[nodiscard]] double control_period() const noexcept { return inner_.control_period(); }
  /// The trajectory being followed.
  [[nodiscard]] const PoseTrajectory& trajectory() const noexcept { return trajectory_; }
  /// Forget the trajectory: the next update re-plans.
  void reset() noexcept {
    has_plan_ = false;
    inner_.reset();
  }

  /// One control cycle. Returns Working, Finished, or an error code (validate(PoseInput);
  /// ErrorInvalidControlPeriod for a bad period). `details` names the offending field.
  [[nodiscard]] Result update(const PoseInput& input, PoseOutput& output, Validation* details = nullptr) noexcept {
    const double dt = inner_.control_period();
    if (!tolerance::valid_control_period(dt)) {
      if (details) *details = Validation{Result::ErrorInvalidControlPeriod, Field::ControlPeriod, -1, dt, 0.0};
      return Result::ErrorInvalidControlPeriod;
    }
    const Validation v = validate(input);
    if (details) *details = v;
    if (!v.ok()) return v.code;
    const bool input_changed = !has_plan_ || changed(input);
    const bool replan = input_changed || reanchor_ || !same_state(input);
    Result r;
    if (replan) {
      const auto t0 = std::chrono::steady_clock::now();
      const bool hold = hold_twist_ && !input_changed;
      PoseInput plan = input;
      if (hold) plan.control_interface = ControlInterface::Velocity;  // the target was reached: keep its twist
      // The allocations in turn (detail::kSpreads) until the plan is certified; each try
      // re-plans the inner generator from the same start. A try that fails leaves the
      // inner generator as it was, with the last successful try (if any).
      detail::PosePlanInfo info, good_info;
      Input<6> six, good_six;
      bool good = false;
      Result failure = Result::ErrorNoSolution;
      r = Result::Working;
      for (const double spread : detail::kSpreads) {
        if (!detail::rotation_vector_problem(plan, info, six, spread) && spread == 0) continue;
        const Result ri = inner_.update(six, inner_output_);
        if (!succeeded(ri)) {
          failure = ri;
          break;
        }
        r = ri;
        detail::certify(plan.limits, inner_output_.trajectory, info);
        good_info = info;
        good_six = six;
        good = true;
        if (info.certified) break;
      }
      const auto t1 = std::chrono::steady_clock::now();
      if (!good) {
        if (details) *details = Validation{failure, Field::None, -1, 0.0, 0.0};
        return failure;
      }
      info_ = good_info;
      six_ = good_six;
      last_ = input;
      has_plan_ = true;
      hold_twist_ = hold;
      reanchor_ = false;
      detail::PoseTrajectoryAccess::set(trajectory_, info_);
      detail::PoseTrajectoryAccess::coordinates(trajectory_) = inner_output_.trajectory;
      output.trajectory = trajectory_;
      output.calculation_duration_us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    } else {
      inner_output_.pass_to_input(six_);  // the chart state produced last cycle, bit for bit
      r = inner_.update(six_, inner_output_);
      if (!succeeded(r)) return r;  // cannot happen: the same valid input as last cycle
      output.calculation_duration_us = 0.0;
    }
    output.state = info_.chart.state(inner_output_.new_position, inner_output_.new_velocity,
                                     inner_output_.new_acceleration, inner_output_.new_jerk);
    output.time = inner_output_.time;
    output.new_calculation = replan;
    output.limits_certified = info_.certified;
    produced_ = output.state;
    if (r != Result::Finished) return Result::Working;
    if (!moving_target(last_)) return Result::Finished;  // at rest (or a pose target reached at rest)
    if (!hold_twist_ && last_.control_interface == ControlInterface::Position) {
      // A target pose passed with its twist (exactly: ṙ_f = J(r_f)⁻¹ ω_f). Continuing the
      // chart at constant ṙ_f would bend ω away from it; hold the twist from a new anchor.
      hold_twist_ = true;
      reanchor_ = true;
      return Result::Finished;
    }
    // A twist being held or commanded: re-anchor until the twist produced is the target
    // (to the solver's tolerances; each re-plan starts where the last ended), and whenever the rotation
    // vector grows past π, to keep the chart's numbers small. From an exact state the
    // chart moves along ṙ itself, where J(r) ṙ = ṙ: the held twist stays exact.
    const bool exact = near(output.state.twist, last_.target_twist, tolerance::kVelocity) &&
                       near(output.state.twist_rate, last_.target_twist_rate, tolerance::kAcceleration);
    reanchor_ = !exact || inner_output_.new_position.tail<3>().norm() > kPi;
    return exact ? Result::Finished : Result::Working;
  }

 private:
  static constexpr double kPi = 3.14159265358979323846;

  static bool moving_target(const PoseInput& in) noexcept {
    return !in.target_twist.linear.isZero(0) || !in.target_twist.angular.isZero(0) ||
           !in.target_twist_rate.linear.isZero(0) || !in.target_twist_rate.angular.isZero(0);
  }

  // Reached, to the 1-D solver's end-state tolerances (tolerance::kVelocity for a
  // twist, kAcceleration for a twist rate): finer differences it does not resolve.
  static bool near(const Twist& a, const Twist& b, double tol) noexcept {
    return (a.linear - b.linear).norm() <= tolerance::scaled(tol, b.linear.norm()) &&
           (a.angular - b.angular).norm() <= tolerance::scaled(tol, b.angular.norm());
  }

  static bool same(const Eigen::Vector3d& a, const Eigen::Vector3d& b) noexcept { return a == b; }
  static bool same(const Twist& a, const Twist& b) noexcept { return a.linear == b.linear && a.angular == b.angular; }
  static bool same(const Pose& a, const Pose& b) noexcept {
    return a.position == b.position && a.orientation.coeffs() == b.orientation.coeffs();
  }

  // The current state is the one produced last cycle (the output fed back).
  bool same_state(const PoseInput& in) const noexcept {
    return same(in.current_pose, produced_.pose) && same(in.current_twist, produced_.twist) &&
           same(in.current_twist_rate, produced_.twist_rate);
  }

  // Anything but the current state differs from the input of the last plan.
  bool changed(const PoseInput& in) const noexcept {
    const PoseInput& a = last_;
    if (in.control_interface != a.control_interface || in.synchronization != a.synchronization ||
        in.minimum_duration != a.minimum_duration || !same(in.target_twist, a.target_twist) ||
        !same(in.target_twist_rate, a.target_twist_rate)) {
      return true;
    }
    if (in.control_interface == ControlInterface::Position && !same(in.target_pose, a.target_pose)) return true;
    const PoseLimits& l = in.limits;
    const PoseLimits& m = a.limits;
    if (!same(l.max_linear_velocity, m.max_linear_velocity) || !same(l.max_linear_acceleration, m.max_linear_acceleration) ||
        !same(l.max_linear_jerk, m.max_linear_jerk) || l.max_angular_velocity != m.max_angular_velocity ||
        l.max_angular_acceleration != m.max_angular_acceleration || l.max_angular_jerk != m.max_angular_jerk ||
        l.linear_norm_limits.has_value() != m.linear_norm_limits.has_value()) {
      return true;
    }
    return l.linear_norm_limits && (l.linear_norm_limits->max_velocity != m.linear_norm_limits->max_velocity ||
                                    l.linear_norm_limits->max_acceleration != m.linear_norm_limits->max_acceleration ||
                                    l.linear_norm_limits->max_jerk != m.linear_norm_limits->max_jerk);
  }

  OnlineGenerator<6> inner_;
  Input<6> six_;                 // the inner generator's input (chart coordinates)
  Output<6> inner_output_;
  PoseTrajectory trajectory_;
  detail::PosePlanInfo info_;
  PoseInput last_;               // the user's input of the last plan
  PoseState produced_;           // the state produced last cycle
  bool has_plan_ = false;
  bool hold_twist_ = false;      // a target twist was reached: keep it
  bool reanchor_ = false;        // re-plan from the produced state next cycle
};

}  // namespace softmotion
