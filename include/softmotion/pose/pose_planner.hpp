// softmotion — planning a pose motion (paper §IV-A, ALGORITHM.md §11,
// docs/math/pose.md).
//
// Rest to rest (every twist and twist rate zero): the geodesic. The translation
// is a straight line, the rotation turns about the fixed axis k of the short arc
// Q0⁻¹Qf = exp(θf k); each is a 1-D problem in its path parameter (s along the
// line, θ about k) under limits that hold exactly (|v| = |ṡ|, |ω| = |θ̇|, |α| = |θ̈|,
// |dα/dt| = |θ⃛|). The two are synchronised by the 6-axis calculate() on chart
// coordinates that only move along their first axes: Time synchronisation gives
// max(T_line, T_rotation) — no duration is shorter, since each part needs its own
// optimum, and a rest-to-rest axis has no blocked interval — so it is exact and
// time-optimal; Phase makes both progress together (one 1-D motion with the
// tighter of the scaled limits), also exact but slower when different limits bind.
//
// Otherwise: the rotation-vector formulation re-anchored at the start (Q_ref =
// the start orientation, r = 0, ṙ = ω, r̈ = α), six axes time-synchronised, with
// per-coordinate limits from a budget that provably keeps |ω|, |α| and the angular
// jerk within the user's limits (so3_bounds.hpp, detail/pose_allocation.hpp).
#pragma once

#include <cmath>
#include <limits>

#include "softmotion/core/result.hpp"
#include "softmotion/detail/phase_sync.hpp"
#include "softmotion/detail/pose_allocation.hpp"
#include "softmotion/detail/pose_extrema.hpp"
#include "softmotion/pose/pose_chart.hpp"
#include "softmotion/pose/pose_trajectory.hpp"
#include "softmotion/pose/pose_validate.hpp"
#include "softmotion/pose/so3.hpp"
#include "softmotion/pose/so3_bounds.hpp"
#include "softmotion/sync/synchronizer.hpp"

namespace softmotion {

namespace detail {

/// True when the motion starts and ends at rest under position control.
inline bool rest_to_rest(const PoseInput& in) noexcept {
  return in.control_interface == ControlInterface::Position && in.current_twist.linear.isZero(0) &&
         in.current_twist.angular.isZero(0) && in.current_twist_rate.linear.isZero(0) &&
         in.current_twist_rate.angular.isZero(0) && in.target_twist.linear.isZero(0) &&
         in.target_twist.angular.isZero(0) && in.target_twist_rate.linear.isZero(0) &&
         in.target_twist_rate.angular.isZero(0);
}

/// Limits of a straight line along unit `u` (ALGORITHM.md §9): per-axis limits scaled
/// by 1/|u_i|, and the norm limits directly, the smallest of each kind.
inline AxisLimits line_limits(const PoseLimits& l, const Eigen::Vector3d& u) noexcept {
  const double inf = std::numeric_limits<double>::infinity();
  double v = inf, a = inf, j = inf;
  for (int i = 0; i < 3; ++i) {
    const double ui = std::fabs(u[i]);
    if (ui == 0) continue;  // (every moving axis bounds the line: make_line)
    v = std::fmin(v, l.max_linear_velocity[i] / ui);
    a = std::fmin(a, l.max_linear_acceleration[i] / ui);
    j = std::fmin(j, l.max_linear_jerk[i] / ui);
  }
  if (l.linear_norm_limits) {
    v = std::fmin(v, l.linear_norm_limits->max_velocity);
    a = std::fmin(a, l.linear_norm_limits->max_acceleration);
    j = std::fmin(j, l.linear_norm_limits->max_jerk);
  }
  // A direction along which only infinite per-axis limits act (no norm limits: then
  // validation required finite ones) cannot occur; keep the limits finite anyway.
  const double big = tolerance::kMaxMagnitude;
  return AxisLimits::symmetric(std::fmin(v, big), std::fmin(a, big), std::fmin(j, big));
}

inline void set_axis_limits(Input<6>& in, int axis, double v, double a, double j) noexcept {
  in.max_velocity[axis] = v;
  in.max_acceleration[axis] = a;
  in.max_jerk[axis] = j;
}

/// Chart axes with nothing to do (at rest at both ends, no displacement) are planned
/// under velocity control: they stay exactly at rest whatever the common duration.
/// (A position-controlled axis asked to last a very short duration without moving
/// may get a motion within the solver's end tolerance instead.)
inline void hold_idle_axes(Input<6>& six) noexcept {
  if (six.control_interface != ControlInterface::Position || six.synchronization == Synchronization::Phase) return;
  AxisArray<ControlInterface, 6> interfaces{};
  bool any = false;
  for (int i = 0; i < 6; ++i) {
    const bool idle = six.current_velocity[i] == 0 && six.current_acceleration[i] == 0 && six.target_velocity[i] == 0 &&
                      six.target_acceleration[i] == 0 && six.target_position[i] == six.current_position[i];
    interfaces[static_cast<std::size_t>(i)] = idle ? ControlInterface::Velocity : ControlInterface::Position;
    any = any || idle;
  }
  if (any) six.per_axis_control_interface = interfaces;
}

/// Set to exactly zero the chart components that are rounding errors of projecting
/// the group's vectors onto its basis: below 1e-14 of the largest component of the
/// same vector (the rounding of Bᵀx is a few ulps of |x|, whatever the other vectors
/// are). The scale used to be the largest component of the whole group, which mixes
/// velocities with accelerations and the user's start with chart targets: a start
/// angular acceleration of 5e-11 rad/s² was zeroed because the chart's target
/// acceleration r̈_f = J⁻¹(α_f − H[ṙ_f, ṙ_f]) is 2129 (|α_f| = 0.019, |ṙ_f| = 86), and
/// the motion started 7e-12 rad/s² off its current twist rate (fuzz_pose 57d4c520…).
inline void snap_rounding(Eigen::Vector3d* const (&v)[5]) noexcept {
  for (Eigen::Vector3d* x : v) {
    const double tiny = 1e-14 * x->cwiseAbs().maxCoeff();
    for (int i = 0; i < 3; ++i) {
      if (std::fabs((*x)[i]) <= tiny) (*x)[i] = 0.0;
    }
  }
}

/// The chart problem of a rest-to-rest move: the line on chart axis 0, the
/// rotation angle on chart axis 3, the other axes at rest.
inline void fixed_axis_problem(const PoseInput& in, PosePlanInfo& info, Input<6>& six) noexcept {
  const Eigen::Quaterniond q0 = detail::unit(in.current_pose.orientation);
  const Eigen::Quaterniond qf = detail::unit(in.target_pose.orientation);
  const Eigen::Vector3d r = so3::log(q0.conjugate() * qf);  // short arc: |r| <= π, q ≡ -q
  const double theta = r.norm();
  const Eigen::Vector3d k = theta > 0 ? Eigen::Vector3d(r / theta) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d d = in.target_pose.position - in.current_pose.position;
  const double length = d.norm();
  const Eigen::Vector3d u = length > 0 ? Eigen::Vector3d(d / length) : Eigen::Vector3d::UnitX();

  info.method = PoseMethod::FixedAxis;
  info.synchronization = in.synchronization;
  info.chart.anchor_position = in.current_pose.position;
  info.chart.translation_basis = basis_from(u);
  info.chart.reference_orientation = q0;
  info.chart.reference_rotation = q0.toRotationMatrix();
  info.chart.rotation_basis = basis_from(k);
  info.axis = theta > 0 ? Eigen::Vector3d(info.chart.reference_rotation * k) : Eigen::Vector3d::Zero();
  info.angle = theta;
  info.length = length;
  info.certified = true;  // |ω| = |θ̇|, |α| = |θ̈|, |dα/dt| = |θ⃛| and the line: the limits hold exactly
  const PoseLimits& l = in.limits;

  six = Input<6>();
  six.target_position << length, 0.0, 0.0, theta, 0.0, 0.0;
  const AxisLimits line = line_limits(l, u);
  for (int i = 0; i < 3; ++i) set_axis_limits(six, i, line.max_velocity, line.max_acceleration, line.max_jerk);
  for (int i = 3; i < 6; ++i) {
    set_axis_limits(six, i, l.max_angular_velocity, l.max_angular_acceleration, l.max_angular_jerk);
  }
  // Nothing to do (no translation, no rotation) is planned as Time whatever was asked:
  // there is no line for Phase to follow, and calculate() would then synchronise six
  // position-controlled axes that must last minimum_duration without moving, each of
  // which may get a tiny motion at full jerk within the end tolerance — the three
  // rotation axes together √3 × max_angular_jerk (fuzz_pose). Under Time the idle axes
  // are held exactly at rest (hold_idle_axes). The motion is the same: none.
  const bool phase = in.synchronization == PoseSynchronization::Phase && (length > 0 || theta > 0);
  six.synchronization = phase ? Synchronization::Phase : Synchronization::Time;
  six.minimum_duration = in.minimum_duration;
  hold_idle_axes(six);
}

/// Data of one 3-axis group (translation or rotation) in its chart basis.
struct GroupData {
  Eigen::Vector3d v0, a0, d, vf, af;  // start rate and acceleration, displacement, target rate and acceleration
};

/// Whether every vector of the group lies on one line through the origin, and its direction.
inline bool collinear(const GroupData& g, double position_scale, Eigen::Vector3d& u) noexcept {
  const Eigen::Vector3d* c[5] = {&g.d, &g.v0, &g.a0, &g.vf, &g.af};
  double best = 0.0;
  for (const Eigen::Vector3d* x : c) {
    const double n = x->norm();
    if (n > best) {
      best = n;
      u = *x / n;
    }
  }
  if (!(best > 0)) return false;
  for (const Eigen::Vector3d* x : c) {
    if (!parallel<3>(*x, u, x == &g.d ? position_scale : 0.0)) return false;
  }
  return true;
}

/// Per-axis limits of a group planned in `basis` under norm budgets: jerk first (no
/// data to contain), then acceleration, then velocity (whose need includes the
/// overshoot the start acceleration causes at that jerk).
struct GroupLimits {
  BallAllocation v, a, j;
  [[nodiscard]] bool fits() const noexcept { return v.fits && a.fits && j.fits; }
};

inline GroupLimits allocate_group(const GroupData& g, const Eigen::Matrix3d& basis, const Eigen::Vector3d& direction,
                                  double v_target, double a_target, double j_target, double spread) noexcept {
  const Eigen::Matrix3d bt = basis.transpose();
  const Eigen::Vector3d v0 = bt * g.v0, a0 = bt * g.a0, vf = bt * g.vf, af = bt * g.af, dir = bt * direction;
  const Eigen::Vector3d dv = vf - v0;
  const double ndv = dv.norm();
  const Eigen::Vector3d change = ndv > 0 ? Eigen::Vector3d(dv.cwiseAbs() / ndv) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d want_v = shares(dir.cwiseAbs() + v0.cwiseAbs() / v_target + vf.cwiseAbs() / v_target);
  // Acceleration and jerk go where the velocity changes and where the start and
  // target accelerations are (a start acceleration needs jerk to be taken back).
  const Eigen::Vector3d want_a =
      shares(dir.cwiseAbs() + change + a0.cwiseAbs() / a_target + af.cwiseAbs() / a_target);
  GroupLimits out;
  out.j = allocate_ball(Eigen::Vector3d::Zero(), want_a, j_target, spread);
  Eigen::Vector3d need_a, need_v;
  for (int i = 0; i < 3; ++i) {
    need_a[i] = std::fmax(std::fabs(a0[i]), std::fabs(af[i]));
    need_v[i] = velocity_need(v0[i], a0[i], vf[i], af[i], out.j.limit[i]);
  }
  out.a = allocate_ball(need_a, want_a, a_target, spread);
  out.v = allocate_ball(need_v, want_v, v_target, spread);
  return out;
}

/// The chart problem of the rotation-vector formulation (any start and target).
/// Under velocity control the target twist is mapped at the anchor (r = 0, J = I);
/// plan_pose then re-maps it at the end of the motion (remap_velocity_target), the
/// online generator re-anchors there. `spread` chooses the per-axis limits
/// (allocate_ball); returns true when they fit the norm budgets by construction.
inline bool rotation_vector_problem(const PoseInput& in, PosePlanInfo& info, Input<6>& six,
                                    double spread = 1.0) noexcept {
  const PoseLimits& l = in.limits;
  const bool position = in.control_interface == ControlInterface::Position;
  const Eigen::Quaterniond q0 = detail::unit(in.current_pose.orientation);
  const Eigen::Matrix3d R = q0.toRotationMatrix(), Rt = R.transpose();
  info.method = PoseMethod::RotationVector;
  info.synchronization = PoseSynchronization::Time;
  info.chart.anchor_position = in.current_pose.position;
  info.chart.reference_orientation = q0;
  info.chart.reference_rotation = R;

  // Rotation, in the Q_ref frame: r = 0, ṙ = ω, r̈ = α at the start (J(0) = I, dJ/dt(0) ṙ = 0).
  GroupData rot;
  rot.v0 = Rt * in.current_twist.angular;
  rot.a0 = Rt * in.current_twist_rate.angular;
  if (position) {
    rot.d = so3::log(q0.conjugate() * detail::unit(in.target_pose.orientation));
    rot.vf = so3::rotation_vector_rate(rot.d, Rt * in.target_twist.angular);
    rot.af = so3::rotation_vector_acceleration(rot.d, rot.vf, Rt * in.target_twist_rate.angular);
  } else {
    // Position free: the target rates at the anchor, where J = I (the motion ends where
    // J(r) ≈ I; see remap_velocity_target and the online generator's re-anchoring).
    rot.d.setZero();
    rot.vf = Rt * in.target_twist.angular;
    rot.af = Rt * in.target_twist_rate.angular;
  }
  info.angle = rot.d.norm();
  info.axis = info.angle > 0 ? Eigen::Vector3d(R * rot.d / info.angle) : Eigen::Vector3d::Zero();
  const RotationVectorBudget b = rotation_vector_budget(l.max_angular_velocity, l.max_angular_acceleration,
                                                        l.max_angular_jerk);
  const Eigen::Vector3d rot_y = rot.vf.norm() > 0 ? rot.vf : rot.d;
  info.chart.rotation_basis = motion_basis(rot.v0, rot_y, b.velocity);
  const Eigen::Vector3d rot_dir =
      position && info.angle > 0 ? Eigen::Vector3d(rot.d / info.angle)
                                 : ((rot.vf - rot.v0).norm() > 0 ? Eigen::Vector3d((rot.vf - rot.v0).normalized())
                                                                 : Eigen::Vector3d::Zero());
  const GroupLimits rl =
      allocate_group(rot, info.chart.rotation_basis, rot_dir, b.velocity, b.acceleration_target, b.jerk, spread);
  bool fits = rl.fits();

  // Translation, in the world frame.
  GroupData lin;
  lin.v0 = in.current_twist.linear;
  lin.a0 = in.current_twist_rate.linear;
  lin.d = position ? Eigen::Vector3d(in.target_pose.position - in.current_pose.position) : Eigen::Vector3d::Zero();
  lin.vf = in.target_twist.linear;
  lin.af = in.target_twist_rate.linear;
  info.length = lin.d.norm();
  Eigen::Vector3d lv, la, lj;  // per chart axis
  Eigen::Vector3d u;
  const double scale = in.current_pose.position.norm() + in.target_pose.position.norm();
  if (l.linear_norm_limits) {
    // The ball budget, no larger than any per-axis limit (|x_i| <= |x|).
    const NormLimits& nl = *l.linear_norm_limits;
    const double nv = std::fmin(nl.max_velocity, l.max_linear_velocity.minCoeff());
    const double na = std::fmin(nl.max_acceleration, l.max_linear_acceleration.minCoeff());
    const double nj = std::fmin(nl.max_jerk, l.max_linear_jerk.minCoeff());
    const Eigen::Vector3d y = lin.vf.norm() > 0 ? lin.vf : lin.d;
    info.chart.translation_basis = motion_basis(lin.v0, y, nv);
    const Eigen::Vector3d dir = info.length > 0 ? Eigen::Vector3d(lin.d / info.length)
                                                : ((lin.vf - lin.v0).norm() > 0 ? Eigen::Vector3d((lin.vf - lin.v0).normalized())
                                                                                 : Eigen::Vector3d::Zero());
    const GroupLimits g = allocate_group(lin, info.chart.translation_basis, dir, nv, na, nj, spread);
    fits = fits && g.fits();
    lv = g.v.limit;
    la = g.a.limit;
    lj = g.j.limit;
  } else if (collinear(lin, scale, u)) {
    // A straight line along u with the per-axis limits scaled (exact); the other chart
    // axes have no data and stay at rest.
    info.chart.translation_basis = basis_from(u);
    const AxisLimits line = line_limits(l, u);
    lv.setConstant(line.max_velocity);
    la.setConstant(line.max_acceleration);
    lj.setConstant(line.max_jerk);
  } else {
    info.chart.translation_basis.setIdentity();
    lv = l.max_linear_velocity;
    la = l.max_linear_acceleration;
    lj = l.max_linear_jerk;
  }

  // Whether the plan keeps the limits is decided from the planned motion (certify).

  const Eigen::Matrix3d bp = info.chart.translation_basis.transpose(), br = info.chart.rotation_basis.transpose();
  Eigen::Vector3d pv0 = bp * lin.v0, pa0 = bp * lin.a0, pd = bp * lin.d, pvf = bp * lin.vf, paf = bp * lin.af;
  Eigen::Vector3d rv0 = br * rot.v0, ra0 = br * rot.a0, rd = br * rot.d, rvf = br * rot.vf, raf = br * rot.af;
  snap_rounding({&pv0, &pa0, &pd, &pvf, &paf});
  snap_rounding({&rv0, &ra0, &rd, &rvf, &raf});
  six = Input<6>();
  six.current_velocity << pv0, rv0;
  six.current_acceleration << pa0, ra0;
  six.target_position << pd, rd;
  six.target_velocity << pvf, rvf;
  six.target_acceleration << paf, raf;
  for (int i = 0; i < 3; ++i) {
    set_axis_limits(six, i, lv[i], la[i], lj[i]);
    set_axis_limits(six, 3 + i, rl.v.limit[i], rl.a.limit[i], rl.j.limit[i]);
  }
  six.control_interface = in.control_interface;
  six.synchronization = Synchronization::Time;
  six.minimum_duration = in.minimum_duration;
  hold_idle_axes(six);
  return fits;
}

/// The a-posteriori certificate of a plan: the exact largest norms of the chart
/// rates over the motion, piece by piece (detail/pose_extrema.hpp), bound |ω|, |α|,
/// |dα/dt| through so3::angular_bounds with the angle each piece reaches (FixedAxis:
/// exactly, the rotation being collinear), and the linear rates directly (world
/// components through the translation basis).
inline void certify(const PoseLimits& l, const Trajectory<6>& t, PosePlanInfo& info) noexcept {
  if (info.method == PoseMethod::FixedAxis) {  // certified by construction; the bounds are the exact extrema
    const GroupExtrema rot = group_extrema(t, 3, Eigen::Matrix3d::Identity());
    info.bounds = AngularBounds{rot.velocity, rot.acceleration, rot.jerk};
    return;
  }
  const GroupExtrema lin = group_extrema(t, 0, info.chart.translation_basis);
  info.bounds = rotation_bounds(t, 3);
  constexpr double kSlack = 1 + 1e-9;  // rounding of the closed forms (tolerance::kLimit, relative)
  bool ok = info.bounds.max_velocity <= l.max_angular_velocity * kSlack &&
            info.bounds.max_acceleration <= l.max_angular_acceleration * kSlack &&
            info.bounds.max_jerk <= l.max_angular_jerk * kSlack;
  for (int i = 0; i < 3; ++i) {
    ok = ok && lin.velocity_component[i] <= l.max_linear_velocity[i] * kSlack &&
         lin.acceleration_component[i] <= l.max_linear_acceleration[i] * kSlack &&
         lin.jerk_component[i] <= l.max_linear_jerk[i] * kSlack;
  }
  if (l.linear_norm_limits) {
    ok = ok && lin.velocity <= l.linear_norm_limits->max_velocity * kSlack &&
         lin.acceleration <= l.linear_norm_limits->max_acceleration * kSlack &&
         lin.jerk <= l.linear_norm_limits->max_jerk * kSlack;
  }
  info.certified = ok;
}

/// Velocity control: the end of the motion is not known before it is planned, and the
/// twist reached is R_ref J(r_end) ṙ_f, not the target unless J(r_end) ṙ_f = ṙ_f.
/// So pin the end: keep the rotation vector r_end where the velocity-controlled plan
/// ends, and plan the rotation coordinates again under position control to r_end with
/// ṙ_f = J(r_end)⁻¹ R_refᵀ ω_f (and r̈_f to match α_f): the twist is then reached
/// up to the pinned plan's own end errors, its rates' and that of its position (within
/// the solver's tolerance of r_end), which moves α by about ½ |δr × r̈| (fuzz_pose
/// 37e366f1…: δr = 5.1e-9, |r̈| = 20, α 4.1e-8 off). The translation stays under
/// velocity control. The per-axis limits are
/// raised only where the new target needs more (certify decides). When the pinned
/// problem has no solution the velocity-controlled plan is kept.
inline void pin_velocity_target(const PoseInput& in, const PosePlanInfo& info, Input<6>& six,
                                Trajectory<6>& coordinates) noexcept {
  constexpr double kPi = 3.14159265358979323846;
  Vector<6> c, cd, cdd, cddd;
  coordinates.at_time(coordinates.duration(), c, cd, cdd, cddd);
  const Eigen::Vector3d r_end = info.chart.rotation_basis * c.tail<3>();
  if (!(r_end.norm() < kPi)) return;  // J⁻¹ is well conditioned below π (singular at 2π)
  const Eigen::Matrix3d Rt = info.chart.reference_rotation.transpose(), br = info.chart.rotation_basis.transpose();
  const Eigen::Vector3d vf = so3::rotation_vector_rate(r_end, Rt * in.target_twist.angular);
  const Eigen::Vector3d af = so3::rotation_vector_acceleration(r_end, vf, Rt * in.target_twist_rate.angular);
  const Eigen::Vector3d pv = br * vf, pa = br * af;
  Input<6> pinned = six;
  AxisArray<ControlInterface, 6> interfaces{};
  for (int i = 0; i < 6; ++i) interfaces[static_cast<std::size_t>(i)] = i < 3 ? ControlInterface::Velocity : ControlInterface::Position;
  pinned.control_interface = ControlInterface::Position;
  pinned.per_axis_control_interface = interfaces;
  for (int i = 0; i < 3; ++i) {
    const int k = 3 + i;
    pinned.target_position[k] = c[k];
    pinned.target_velocity[k] = pv[i];
    pinned.target_acceleration[k] = pa[i];
    pinned.max_acceleration[k] = std::fmax(pinned.max_acceleration[k], std::fabs(pa[i]));
    pinned.max_velocity[k] = std::fmax(pinned.max_velocity[k], velocity_need(pinned.current_velocity[k],
                                                                             pinned.current_acceleration[k], pv[i],
                                                                             pa[i], pinned.max_jerk[k]));
  }
  Trajectory<6> t;
  if (calculate(pinned, t) != Result::Finished) return;
  coordinates = t;
  six = pinned;
}

/// The allocations tried in turn (allocate_ball) until a plan is certified: every axis
/// its share of the budget; then the budget split exactly (sound whatever the axes do,
/// when the start fits it); then smaller shares.
inline constexpr double kSpreads[] = {1.0, 0.0, 0.7, 0.5, 0.35};

/// The pose field a failure of the chart problem's coordinate `axis` (0-2 the
/// translation, 3-5 the rotation vector) on the solver field `f` belongs to. The chart
/// axes are not world axes, so the field is named as a whole (axis -1).
inline Field chart_field(Field f, int axis) noexcept {
  const bool rot = axis >= 3;
  switch (f) {
    case Field::CurrentPosition: return rot ? Field::CurrentOrientation : Field::CurrentPosePosition;
    case Field::TargetPosition: return rot ? Field::TargetOrientation : Field::TargetPosePosition;
    case Field::CurrentVelocity: return rot ? Field::CurrentTwistAngular : Field::CurrentTwistLinear;
    case Field::CurrentAcceleration: return rot ? Field::CurrentTwistRateAngular : Field::CurrentTwistRateLinear;
    case Field::TargetVelocity: return rot ? Field::TargetTwistAngular : Field::TargetTwistLinear;
    case Field::TargetAcceleration: return rot ? Field::TargetTwistRateAngular : Field::TargetTwistRateLinear;
    case Field::MinimumDuration:
    case Field::Duration: return Field::MinimumDuration;
    default: return Field::None;
  }
}

/// The report of a chart problem the solver refused, in pose terms: the pose field the
/// failing chart coordinate belongs to (describe() then says "the motion for
/// target_pose.orientation lies beyond the supported range"; it used to say "the
/// motion for  = 0", naming no field, fuzz_pose). Value and bound are the solver's.
inline Validation chart_failure(Result r, const Validation& inner) noexcept {
  return Validation{r, chart_field(inner.field, inner.axis), -1, inner.value, inner.bound};
}


}  // namespace detail

/// Plan the motion from `input.current_pose` (with its twist and twist rate) to the
/// target (pose, twist and twist rate; or, under velocity control, twist and twist
/// rate with the pose free). Rest to rest it is the exact, time-optimal geodesic
/// move (PoseMethod::FixedAxis); otherwise the rotation-vector formulation
/// (PoseMethod::RotationVector, see PoseTrajectory::limits_certified).
///
/// Returns Finished or an error code (validate(PoseInput) for input errors;
/// `details` names the field and axis). noexcept, no allocation.
[[nodiscard]] inline Result plan_pose(const PoseInput& input, PoseTrajectory& trajectory,
                                      Validation* details = nullptr) noexcept {
  const Validation v = validate(input);
  if (!v.ok()) {
    if (details) *details = v;
    return v.code;
  }
  detail::PosePlanInfo info;
  Input<6> six;
  Trajectory<6>& coordinates = detail::PoseTrajectoryAccess::coordinates(trajectory);
  Validation inner;
  Result r = Result::Finished;
  if (detail::rest_to_rest(input)) {
    detail::fixed_axis_problem(input, info, six);
    r = calculate(six, coordinates, &inner);
  } else {
    // The allocations in turn until one is certified. A later allocation that fails
    // (smaller shares make the slowest coordinate slower: fuzz_pose b7b332ba…, whose
    // translation takes 4925 s at spread 1 and 14069 s at spread 0.35, beyond the
    // supported 1e4 s, so that the solver refuses to stretch a rotation coordinate to
    // it) does not undo an earlier one that finished: that plan, uncertified, is the
    // answer (as in PoseOnlineGenerator). The answer used to be the last failure,
    // ErrorOutOfRange, for an input whose first chart problem lies inside the range.
    Trajectory<6> kept;
    detail::PosePlanInfo kept_info;
    bool have_kept = false;
    for (const double spread : detail::kSpreads) {
      const bool fits = detail::rotation_vector_problem(input, info, six, spread);
      if (spread == 0 && !fits) continue;  // the exact split needs a start inside the budget
      r = calculate(six, coordinates, &inner);
      if (r == Result::Finished && input.control_interface == ControlInterface::Velocity) {
        detail::pin_velocity_target(input, info, six, coordinates);
      }
      if (r != Result::Finished) {
        if (have_kept) {
          coordinates = kept;
          info = kept_info;
          r = Result::Finished;
        }
        break;
      }
      detail::certify(input.limits, coordinates, info);
      if (info.certified) break;
      kept = coordinates;
      kept_info = info;
      have_kept = true;
    }
  }
  if (r != Result::Finished) {
    // The chart problem is built valid; a failure here is the solver's (beyond the
    // supported range, or ErrorNoSolution, a bug to report), reported on the pose
    // field its chart coordinate belongs to.
    if (details) *details = detail::chart_failure(r, inner);
    return r;
  }
  if (info.method == PoseMethod::FixedAxis) detail::certify(input.limits, coordinates, info);
  detail::PoseTrajectoryAccess::set(trajectory, info);
  if (details) *details = Validation{};
  return Result::Finished;
}

}  // namespace softmotion
