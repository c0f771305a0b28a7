// softmotion fuzzing — the pose layer: plan_pose(PoseInput) rest to rest (FixedAxis,
// Time and Phase) and from any twist (RotationVector, position and velocity
// control), PoseOnlineGenerator over a few cycles with a changing target pose or
// twist command, and plan_pose_path through 2–4 poses. Quaternions come unit, near
// unit (within and just beyond tolerance::kQuaternionNorm), negated, zero; target
// rotations exactly π (w = 0), π ± 1e-12 / 1e-6, tiny (1e-9 .. 1e-15) and zero;
// linear limits per axis, on the norms, or both (per-axis +inf with norm limits);
// and (exotic inputs) NaN / ±inf / huge values in any field and invalid enum values.
//
// Mode byte: bit 0 exotic; (mode >> 1) % 5 chooses the kind: 0 rest to rest,
// 1 any twist under position control, 2 velocity control, 3 online, 4 pose path.
//
// Checked on every input:
//  * validate() rejects every input with a non-finite or out-of-range value or a
//    non-unit quaternion in a field it checks (independently computed here); a rejected
//    input gets validate()'s code and report from plan_pose / the online generator /
//    plan_pose_path, the report names a pose field (not a 1-D solver field) and the
//    message names it (and the axis);
//  * a valid input gets Finished, or ErrorOutOfRange only when some chart coordinate
//    of the plan lies beyond the solver's supported range (fuzz_check.hpp);
//  * a trajectory has a finite duration >= minimum_duration, starts at the current
//    pose, twist and twist rate, ends at the target pose (1e-8 m / 1e-8 rad, the pose
//    unit tests' tolerances, scaled like the solver's end tolerances) with the target
//    twist and twist rate (velocity control: when the chart turns less than π), keeps
//    every sampled quaternion unit within 1e-13, holds the linear and angular limits
//    at dense samples when limits_certified() (always, for FixedAxis) and its own
//    angular_bounds() always (tests/support/pose_checks.hpp);
//  * FixedAxis: on the straight line, about the fixed axis, time-optimal (Time: the
//    longer of the two 1-D optima; Phase: not faster); q and -q (target or start)
//    plan the same motion;
//  * online: each cycle succeeds, the state is unit, continuous (|Δα| <= bound·dt,
//    |Δω|, the angle turned), within the limits when certified and within the plan's
//    bounds always; an invalid input leaves the output unchanged; a pose target at
//    rest, once Finished, is reached;
//  * pose path: starts and ends at the first and last pose at rest, stops exactly
//    where asked, unit quaternions and the limits at dense samples.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "fuzz_input.hpp"
#include "softmotion/pose/pose_online.hpp"
#include "softmotion/pose/pose_path.hpp"
#include "softmotion/pose/pose_planner.hpp"
#include "support/pose_checks.hpp"

namespace softmotion::fuzz {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

// ---------------------------------------------------------------------------------
// Decoding
//
// Every read of `b` is its own statement (or an initialiser of its own declaration),
// never two in one expression: the order in which function arguments and the
// operands of `*` are evaluated is unspecified in C++17, and clang evaluates them
// left to right where g++ evaluates constructor and call arguments right to left.
// `Vec3 v(2 * b.unit() - 1, 2 * b.unit() - 1, 2 * b.unit() - 1)` was read as
// (x, y, z) by the clang harness and as (z, y, x) by the g++ replay, so the same
// finding file was two different problems (15 of the 20 open fuzz_pose inputs
// decoded differently; the six pose paths that "passed with g++ but failed with
// clang" were other paths). The order kept is clang's: the one the findings were
// recorded with.

Vec3 unit_vector(Bytes& b) {
  switch (b.below(8)) {
    case 0: return Vec3::UnitX();
    case 1: return Vec3::UnitY();
    case 2: return Vec3::UnitZ();
    case 3: return Vec3(1, 1, 1).normalized();
    case 4: {  // one component exactly zero
      const double y = 2 * b.unit() - 1;
      const double z = 2 * b.unit() - 1;
      Vec3 v(0, y, z);
      if (!(v.norm() > 1e-3)) return Vec3::UnitY();
      return v.normalized();
    }
    default: {
      const double x = 2 * b.unit() - 1;
      const double y = 2 * b.unit() - 1;
      const double z = 2 * b.unit() - 1;
      Vec3 v(x, y, z);
      if (!(v.norm() > 1e-3)) return Vec3::UnitZ();
      return v.normalized();
    }
  }
}

Quat axis_angle(double angle, const Vec3& axis) { return Quat(Eigen::AngleAxisd(angle, axis)); }

/// A unit quaternion: identity, a random one (Shoemake), a half turn with w = 0
/// exactly, about a coordinate axis.
Quat orientation(Bytes& b) {
  switch (b.below(6)) {
    case 0: return Quat::Identity();
    case 1: {
      const Vec3 k = unit_vector(b);
      return Quat(0, k.x(), k.y(), k.z());
    }
    case 2: {
      const double angle = kPi * (2 * b.unit() - 1);
      return axis_angle(angle, unit_vector(b));
    }
    default: {
      constexpr double kTwoPi = 6.283185307179586476925;
      const double u1 = b.unit(), u2 = kTwoPi * b.unit(), u3 = kTwoPi * b.unit();
      const double a = std::sqrt(1 - u1), c = std::sqrt(u1);
      return Quat(a * std::sin(u2), a * std::cos(u2), c * std::sin(u3), c * std::cos(u3));
    }
  }
}

/// The rotation from the current to the target orientation: zero, tiny, ordinary,
/// near π and exactly π (w = 0).
Quat relative_rotation(Bytes& b) {
  const Vec3 k = unit_vector(b);
  switch (b.below(16)) {
    case 0: return Quat::Identity();
    case 1: return Quat(0, k.x(), k.y(), k.z());
    case 2: return axis_angle(kPi, k);
    case 3: return axis_angle(kPi - 1e-12, k);
    case 4: return axis_angle(kPi - 1e-6, k);
    case 5: return axis_angle(kPi + 1e-12, k);
    case 6: return axis_angle(kPi + 1e-6, k);
    case 7: return axis_angle(1e-9, k);
    case 8: return axis_angle(1e-12, k);
    case 9: return axis_angle(1e-15, k);
    case 10: return axis_angle(ulps(kPi, b.below(9) - 4), k);
    case 11: return axis_angle(2 * kPi * b.unit(), k);
    default: return axis_angle(kPi * b.unit(), k);
  }
}

/// Negated, or scaled off unit: within the tolerance (accepted and normalised), at it,
/// just beyond it, far beyond, zero.
void perturb_quaternion(Bytes& b, Quat& q) {
  if (b.flag()) q.coeffs() = -q.coeffs();
  switch (b.below(24)) {
    case 0: q.coeffs() *= 1 + 1e-7; break;
    case 1: q.coeffs() *= 1 - 0.9e-6; break;
    case 2: q.coeffs() *= 1 + 0.999e-6; break;
    case 3: q.coeffs() *= 1 + 1.001e-6; break;
    case 4: q.coeffs() *= 1 - 1.001e-6; break;
    case 5: q.coeffs() *= 1e-3; break;
    case 6: q.coeffs() *= 1.1; break;
    case 7: q.coeffs().setZero(); break;
    case 8: q.coeffs() *= 1 + 1e-12; break;
    case 9: q.coeffs() *= 1 + (2 * b.unit() - 1) * 1e-6; break;
    default: break;
  }
}

/// A vector of norm chosen relative to `bound`: zero, tiny, inside, exactly at it,
/// beyond (start states only), exotic.
Vec3 vector_near(Bytes& b, const Options& o, double bound, bool outside) {
  const Vec3 u = unit_vector(b);
  double n = 0;
  switch (b.below(12)) {
    case 0:
    case 1:
    case 2: return Vec3::Zero();
    case 3: n = 1e-15; break;
    case 4: n = bound; break;
    case 5: n = ulps(bound, -1); break;
    case 6: n = outside ? bound * (1 + 3 * b.unit()) : bound * b.unit(); break;
    case 7: n = outside ? ulps(bound, 1) : bound * 1e-9; break;
    case 8: n = o.exotic ? exotic_value(b, bound) : bound * b.unit(); break;
    default: n = bound * b.unit(); break;
  }
  return n * u;
}

/// Per-axis symmetric 1-D limits for decoding linear twist components.
AxisLimits component_limits(const PoseLimits& l, int i) {
  auto fin = [](double x, double y) { return std::isfinite(x) && x > 0 ? x : (std::isfinite(y) && y > 0 ? y : 1.0); };
  const double k = 1 / std::sqrt(3.0);
  const NormLimits nl = l.linear_norm_limits.value_or(NormLimits{1, 1, 1});
  double v = fin(l.max_linear_velocity[i], nl.max_velocity * k);
  double a = fin(l.max_linear_acceleration[i], nl.max_acceleration * k);
  double j = fin(l.max_linear_jerk[i], nl.max_jerk * k);
  if (l.linear_norm_limits) {
    v = std::fmin(v, nl.max_velocity * k);
    a = std::fmin(a, nl.max_acceleration * k);
    j = std::fmin(j, nl.max_jerk * k);
  }
  if (!(v > 0) || !std::isfinite(v)) v = 1;
  if (!(a > 0) || !std::isfinite(a)) a = 1;
  if (!(j > 0) || !std::isfinite(j)) j = 1;
  return AxisLimits::symmetric(v, a, j);
}

PoseLimits pose_limits(Bytes& b, const Options& o, double s) {
  PoseLimits l;
  const double inf = kInf;
  const int kind = b.below(6);  // 0-2 per axis, 3 norm only, 4 both, 5 one axis infinite + norm
  for (int i = 0; i < 3; ++i) {
    const bool same = i > 0 && b.below(3) == 0;
    l.max_linear_velocity[i] = same ? l.max_linear_velocity[0] : limit_value(b, o, s, 1e-3 * s, 1e6 * s);
    l.max_linear_acceleration[i] = same ? l.max_linear_acceleration[0] : limit_value(b, o, s, 1e-3 * s, 1e6 * s);
    l.max_linear_jerk[i] = same ? l.max_linear_jerk[0] : limit_value(b, o, s, 1e-3 * s, 1e9 * s);
  }
  if (kind >= 3) {
    l.linear_norm_limits = NormLimits{limit_value(b, o, s, 1e-3 * s, 1e6 * s), limit_value(b, o, s, 1e-3 * s, 1e6 * s),
                                      limit_value(b, o, s, 1e-3 * s, 1e9 * s)};
    if (kind == 3) {
      l.max_linear_velocity.setConstant(inf);
      l.max_linear_acceleration.setConstant(inf);
      l.max_linear_jerk.setConstant(inf);
    } else if (kind == 5) {
      const int i = b.below(3);
      l.max_linear_velocity[i] = inf;
      l.max_linear_acceleration[b.below(3)] = inf;
      l.max_linear_jerk[i] = inf;
    }
  }
  // Angular limits around the paper's (0.1, 0.2, 0.6) or 1 rad/s.
  const double w = b.flag() ? 0.1 : 1.0;
  l.max_angular_velocity = limit_value(b, o, w, 1e-3, 1e6);
  l.max_angular_acceleration = limit_value(b, o, 2 * w, 1e-3, 1e6);
  l.max_angular_jerk = limit_value(b, o, 6 * w, 1e-3, 1e9);
  return l;
}

/// A linear start or target twist and rate, per component like a 1-D state.
void linear_state(Bytes& b, const Options& o, const PoseLimits& l, bool outside, Vec3& v, Vec3& a) {
  for (int i = 0; i < 3; ++i) {
    const AxisLimits al = component_limits(l, i);
    if (b.below(3) == 0) {
      v[i] = 0;
      a[i] = 0;
      continue;
    }
    v[i] = velocity(b, o, al, outside);
    a[i] = acceleration(b, o, al, v[i], outside);
  }
  if (l.linear_norm_limits && !outside && b.flag()) {
    // Scale into the norm ball (the target must be within the norm limits).
    const double nv = v.norm(), na = a.norm();
    if (nv > l.linear_norm_limits->max_velocity && nv > 0) v *= l.linear_norm_limits->max_velocity / nv * 0.999;
    if (na > l.linear_norm_limits->max_acceleration && na > 0) {
      a *= l.linear_norm_limits->max_acceleration / na * 0.999;
    }
  }
}

/// One of the input's values set to an exotic one (NaN, ±inf, huge, zero, negative).
void corrupt(Bytes& b, PoseInput& in) {
  const int which = b.below(40);
  const int i = b.below(3);
  auto x = [&](double typical) { return exotic_value(b, typical); };
  PoseLimits& l = in.limits;
  switch (which) {
    case 0: in.current_pose.position[i] = x(1); break;
    case 1: in.target_pose.position[i] = x(1); break;
    case 2: {
      const double value = x(1);  // C++17 order of `a[b.below(4)] = x(1)`: the value first
      in.current_pose.orientation.coeffs()[b.below(4)] = value;
      break;
    }
    case 3: {
      const double value = x(1);
      in.target_pose.orientation.coeffs()[b.below(4)] = value;
      break;
    }
    case 4: in.current_twist.linear[i] = x(1); break;
    case 5: in.current_twist.angular[i] = x(1); break;
    case 6: in.current_twist_rate.linear[i] = x(1); break;
    case 7: in.current_twist_rate.angular[i] = x(1); break;
    case 8: in.target_twist.linear[i] = x(1); break;
    case 9: in.target_twist.angular[i] = x(1); break;
    case 10: in.target_twist_rate.linear[i] = x(1); break;
    case 11: in.target_twist_rate.angular[i] = x(1); break;
    case 12: l.max_linear_velocity[i] = x(1); break;
    case 13: l.max_linear_acceleration[i] = x(1); break;
    case 14: l.max_linear_jerk[i] = x(1); break;
    case 15: l.max_angular_velocity = x(1); break;
    case 16: l.max_angular_acceleration = x(1); break;
    case 17: l.max_angular_jerk = x(1); break;
    case 18:
      if (l.linear_norm_limits) l.linear_norm_limits->max_velocity = x(1);
      break;
    case 19:
      if (l.linear_norm_limits) l.linear_norm_limits->max_acceleration = x(1);
      break;
    case 20:
      if (l.linear_norm_limits) l.linear_norm_limits->max_jerk = x(1);
      break;
    case 21: in.minimum_duration = x(1); break;
    case 22: in.control_interface = static_cast<ControlInterface>(b.flag() ? 2 : -1); break;
    case 23: in.synchronization = static_cast<PoseSynchronization>(b.flag() ? 2 : -1); break;
    case 24: l.max_linear_velocity[i] = kInf; break;  // +inf without norm limits: invalid
    case 25: l.max_angular_velocity = std::numeric_limits<double>::denorm_min(); break;
    case 26: l.max_linear_jerk[i] = 1e-300; break;
    case 27: l.max_angular_jerk = 1e-13; break;
    default: break;
  }
}

PoseInput decode(Bytes& b, const Options& o, int kind) {
  PoseInput in;
  const double s = unit_scale(b);
  in.limits = pose_limits(b, o, s);
  const PoseLimits& l = in.limits;
  for (int i = 0; i < 3; ++i) in.current_pose.position[i] = position(b, o, s);
  in.current_pose.orientation = orientation(b);
  // Target: a displacement along a direction (or independent per axis).
  switch (b.below(4)) {
    case 0: {
      Vec3 d;
      for (int i = 0; i < 3; ++i) {
        AxisProblem p;
        p.current.position = in.current_pose.position[i];
        p.limits = component_limits(l, i);
        d[i] = target_position(b, o, s, p);
      }
      in.target_pose.position = d;
      break;
    }
    default: {
      double len = 0;
      switch (b.below(10)) {
        case 0: len = 0; break;
        case 1: len = 1e-15 * s; break;
        case 2: len = s * decade(b, -12, -3); break;
        case 3: len = s * decade(b, 2, 4); break;
        case 4: len = 1e4 * s; break;
        default: len = s * decade(b, -3, 1); break;
      }
      in.target_pose.position = in.current_pose.position + len * unit_vector(b);
      break;
    }
  }
  in.target_pose.orientation = in.current_pose.orientation * relative_rotation(b);
  if (b.below(4) == 1) in.target_pose.orientation = orientation(b);
  if (b.below(8) == 1) perturb_quaternion(b, in.current_pose.orientation);
  if (b.below(8) == 1) perturb_quaternion(b, in.target_pose.orientation);
  if (b.below(4) == 1) in.current_pose.orientation.coeffs() *= -1;
  if (b.below(4) == 1) in.target_pose.orientation.coeffs() *= -1;

  in.synchronization = b.below(3) == 1 ? PoseSynchronization::Phase : PoseSynchronization::Time;
  switch (b.below(10)) {
    case 7: in.minimum_duration = decade(b, -3, 2); break;
    case 8: in.minimum_duration = decade(b, 2, 4); break;
    case 9: in.minimum_duration = b.flag() ? tolerance::kMaxDuration : ulps(tolerance::kMaxDuration, 1); break;
    default: break;
  }
  if (kind != 0) {
    const bool outside = b.below(4) == 3;
    linear_state(b, o, l, outside, in.current_twist.linear, in.current_twist_rate.linear);
    in.current_twist.angular = vector_near(b, o, l.max_angular_velocity, outside);
    in.current_twist_rate.angular = vector_near(b, o, l.max_angular_acceleration, outside);
    if (b.below(3) != 1) {
      linear_state(b, o, l, false, in.target_twist.linear, in.target_twist_rate.linear);
      in.target_twist.angular = vector_near(b, o, l.max_angular_velocity, false);
      in.target_twist_rate.angular = vector_near(b, o, l.max_angular_acceleration, false);
    }
    if (kind == 2) in.control_interface = ControlInterface::Velocity;
  } else if (b.below(8) == 1) {
    in.current_twist.linear[b.below(3)] = -0.0;  // still at rest
  }
  if (o.exotic) {
    const int n = 1 + b.below(3);
    for (int k = 0; k < n; ++k) corrupt(b, in);
  }
  return in;
}

// ---------------------------------------------------------------------------------
// Checks

std::string dump(const PoseInput& in) { return testing::describe_pose_input(in); }

bool is_pose_field(Field f) {
  switch (f) {
    case Field::CurrentOrientation:
    case Field::TargetOrientation:
    case Field::MinimumDuration:
    case Field::ControlInterface:
    case Field::ControlPeriod:
    case Field::CornerTolerance:
      return true;
    default:
      return static_cast<int>(f) >= static_cast<int>(Field::CurrentPosePosition);
  }
}

bool bad_value(double x) { return !std::isfinite(x) || std::fabs(x) > tolerance::kMaxMagnitude; }
bool bad_vector(const Vec3& v) { return bad_value(v.x()) || bad_value(v.y()) || bad_value(v.z()); }
bool bad_quaternion(const Quat& q) {
  const double n = q.norm();
  return !q.coeffs().allFinite() || !(std::fabs(n - 1) <= tolerance::kQuaternionNorm);
}
bool bad_limit(double x) { return !(x > 0) || !std::isfinite(x) || x > tolerance::kMaxMagnitude; }

/// An independent "must be rejected" predicate (a subset of what validate checks).
bool obviously_invalid(const PoseInput& in) {
  const PoseLimits& l = in.limits;
  if (static_cast<int>(in.control_interface) < 0 || static_cast<int>(in.control_interface) > 1) return true;
  if (static_cast<int>(in.synchronization) < 0 || static_cast<int>(in.synchronization) > 1) return true;
  if (!(in.minimum_duration >= 0 && in.minimum_duration <= tolerance::kMaxDuration)) return true;
  if (bad_limit(l.max_angular_velocity) || bad_limit(l.max_angular_acceleration) || bad_limit(l.max_angular_jerk)) return true;
  if (l.linear_norm_limits) {
    const NormLimits& n = *l.linear_norm_limits;
    if (bad_limit(n.max_velocity) || bad_limit(n.max_acceleration) || bad_limit(n.max_jerk)) return true;
  }
  for (int i = 0; i < 3; ++i) {
    for (double x : {l.max_linear_velocity[i], l.max_linear_acceleration[i], l.max_linear_jerk[i]}) {
      if (l.linear_norm_limits && x == kInf) continue;
      if (bad_limit(x)) return true;
    }
  }
  const bool position = in.control_interface == ControlInterface::Position;
  if (bad_vector(in.current_pose.position) || bad_quaternion(in.current_pose.orientation)) return true;
  if (position && (bad_vector(in.target_pose.position) || bad_quaternion(in.target_pose.orientation))) return true;
  for (const Vec3* v : {&in.current_twist.linear, &in.current_twist.angular, &in.current_twist_rate.linear,
                        &in.current_twist_rate.angular, &in.target_twist.linear, &in.target_twist.angular,
                        &in.target_twist_rate.linear, &in.target_twist_rate.angular}) {
    if (bad_vector(*v)) return true;
  }
  if (in.target_twist.angular.norm() > l.max_angular_velocity * (1 + 1e-15)) return true;
  if (in.target_twist_rate.angular.norm() > l.max_angular_acceleration * (1 + 1e-15)) return true;
  return false;
}

/// A rejected input: the same code and report, a pose field, a message naming it.
void check_pose_rejection(const Validation& v, Result r, const Validation& details, const char* who,
                          const std::string& what) {
  check_rejection(v, r, details, who, what);
  if (!is_pose_field(v.field)) {
    finding(std::string("validate() names a field that is not a pose field: ") + field_name(v.field) + " (" +
                describe(v) + ")",
            what);
  }
}

/// Largest finite linear limit (per axis or norm) of each kind: the scale of the
/// solver's end tolerances on the translation.
struct Scales {
  double v = 0, a = 0;
};
Scales linear_scales(const PoseLimits& l) {
  Scales s;
  for (int i = 0; i < 3; ++i) {
    if (std::isfinite(l.max_linear_velocity[i])) s.v = std::fmax(s.v, l.max_linear_velocity[i]);
    if (std::isfinite(l.max_linear_acceleration[i])) s.a = std::fmax(s.a, l.max_linear_acceleration[i]);
  }
  if (l.linear_norm_limits) {
    s.v = std::fmax(s.v, l.linear_norm_limits->max_velocity);
    s.a = std::fmax(s.a, l.linear_norm_limits->max_acceleration);
  }
  return s;
}

/// The chart problem plan_pose's first attempt hands the solver.
Input<6> chart_problem(const PoseInput& in, bool online = false) {
  detail::PosePlanInfo info;
  Input<6> six;
  if (!online && detail::rest_to_rest(in)) {  // the online generator always uses the rotation vector
    detail::fixed_axis_problem(in, info, six);
  } else {
    (void)detail::rotation_vector_problem(in, info, six, 1.0);
  }
  return six;
}

/// ErrorOutOfRange for a valid pose input: some chart coordinate is beyond the
/// solver's supported range (or its motion lasts longer than 1e4 s), or the minimum
/// duration is.
bool out_of_range_explained(const PoseInput& in, bool online = false) {
  if (in.minimum_duration > 1e4) return true;
  const Input<6> six = chart_problem(in, online);
  for (int i = 0; i < 6; ++i) {
    if (out_of_range_allowed(detail::axis_problem(six, i))) return true;
  }
  return false;
}

std::string vec(const Vec3& v) { return testing::format(v); }

/// Sampled maxima after `from` [s] plus the phase borders (pose_checks' sample_maxima,
/// with fewer samples).
testing::PoseSampleMaxima maxima(const PoseTrajectory& t, int samples) { return testing::sample_maxima(t, samples); }

/// Whether the plan lies within the solver's supported range (fuzz_check.hpp's
/// in_supported_range for every chart coordinate, the duration up to 1e4 s) and its
/// rotation vector stays below 4π. Beyond it the contract is "a valid motion or a
/// clear error" (ALGORITHM.md §8) and only finiteness, the start and the unit norm are
/// judged here (the 1-D and sync harnesses judge the chart layer out there).
bool in_range(const PoseInput& in, const PoseTrajectory& t) {
  const Input<6> six = chart_problem(in);
  for (int i = 0; i < 6; ++i) {
    if (!in_supported_range(detail::axis_problem(six, i), t.duration())) return false;
  }
  Vector<6> c;
  t.coordinates().at_time(t.duration(), c);
  return c.tail<3>().norm() <= 4 * kPi;
}

void check_trajectory(const PoseInput& in, const PoseTrajectory& t, const std::string& what) {
  const double T = t.duration();
  const bool strict = in_range(in, t);
  if (!std::isfinite(T) || T < 0) finding("duration " + number(T), what);
  if (T < in.minimum_duration * (1 - 1e-12)) finding("duration " + number(T) + " below minimum_duration", what);
  const bool rest = detail::rest_to_rest(in);
  if (t.method() != (rest ? PoseMethod::FixedAxis : PoseMethod::RotationVector)) finding("unexpected method", what);
  if (t.method() == PoseMethod::FixedAxis && !t.limits_certified()) finding("FixedAxis not certified", what);
  const PoseLimits& l = in.limits;
  const Scales ls = linear_scales(l);
  const bool position = in.control_interface == ControlInterface::Position;

  // Start state.
  const PoseState s0 = t.at_time(0);
  const Quat q0 = in.current_pose.orientation.normalized();
  const double pscale = std::fmax(in.current_pose.position.norm(), in.target_pose.position.norm());
  if ((s0.pose.position - in.current_pose.position).norm() > 1e-15 * (1 + pscale) * 4 ||
      so3::angle_between(s0.pose.orientation, q0) > 1e-14) {
    finding("does not start at the current pose: " + vec(s0.pose.position) + " " + testing::format(s0.pose.orientation),
            what);
  }
  // The chart rounds each vector's components below 1e-14 of its largest to zero
  // (snap_rounding): within 1e-13 of the group's largest vector, its displacement
  // included.
  const double lin_group = std::max({in.current_twist.linear.norm(), in.current_twist_rate.linear.norm(),
                                      in.target_twist.linear.norm(), in.target_twist_rate.linear.norm(),
                                      position ? (in.target_pose.position - in.current_pose.position).norm() : 0.0});
  const double rot_group =
      std::max({in.current_twist.angular.norm(), in.current_twist_rate.angular.norm(), in.target_twist.angular.norm(),
                 in.target_twist_rate.angular.norm(), kPi});
  auto start_off = [&](const Vec3& got, const Vec3& want, double group) {
    return (got - want).norm() > 1e-13 * group + 1e-15 * want.norm();
  };
  if (start_off(s0.twist.linear, in.current_twist.linear, lin_group) ||
      start_off(s0.twist.angular, in.current_twist.angular, rot_group) ||
      start_off(s0.twist_rate.linear, in.current_twist_rate.linear, lin_group) ||
      start_off(s0.twist_rate.angular, in.current_twist_rate.angular, rot_group)) {
    finding("does not start at the current twist / rate: " + vec(s0.twist.linear) + " " + vec(s0.twist.angular) + " " +
                vec(s0.twist_rate.linear) + " " + vec(s0.twist_rate.angular),
            what);
  }

  {
    const testing::PoseSampleMaxima m = maxima(t, 100);
    if (!(m.norm_error <= 1e-13)) finding("quaternion norm off by " + number(m.norm_error), what);
  }
  if (!strict) return;
  // End state (the solver's end tolerances, scaled like its own, plus the
  // relative travel term).
  const PoseState e = t.at_time(T);
  const Trajectory<6>& c = t.coordinates();
  double lin_path = 0, rot_path = 0, lin_vtravel = 0, rot_vtravel = 0;
  for (int i = 0; i < 6; ++i) {
    const Travel tr = travel(c.profile(i));
    (i < 3 ? lin_path : rot_path) += tr.path;
    (i < 3 ? lin_vtravel : rot_vtravel) += tr.velocity;
  }
  Vector<6> ce, ced, cedd, ceddd;
  c.at_time(T, ce, ced, cedd, ceddd);
  const double r_end = ce.tail<3>().norm();
  if (position) {
    const double tp = tolerance::scaled(tolerance::kPosition, pscale) * 3 + 4 * tolerance::kTravelRelative * lin_path;
    const double ta = tolerance::kPosition * 3 + 4 * tolerance::kTravelRelative * rot_path;
    const ::testing::AssertionResult near = testing::PoseNear(e.pose, in.target_pose, tp, ta);
    if (!near) finding(std::string("end pose: ") + near.message(), what);
  }
  {
    const double tv = tolerance::scaled(tolerance::kVelocity, std::fmax(ls.v, in.current_twist.linear.norm())) * 3 +
                      4 * tolerance::kTravelRelative * lin_vtravel;
    const double ta = tolerance::scaled(tolerance::kAcceleration, std::fmax(ls.a, in.current_twist_rate.linear.norm())) * 3;
    if ((e.twist.linear - in.target_twist.linear).norm() > tv) {
      finding("end linear twist " + vec(e.twist.linear) + ", target " + vec(in.target_twist.linear) + " (tolerance " +
                  number(tv) + ")",
              what);
    }
    if ((e.twist_rate.linear - in.target_twist_rate.linear).norm() > ta + 1e-13 * lin_group) {
      finding("end linear twist rate " + vec(e.twist_rate.linear) + ", target " + vec(in.target_twist_rate.linear), what);
    }
  }
  if (position || r_end < kPi) {
    const double wv = std::fmax(l.max_angular_velocity, in.current_twist.angular.norm());
    const double tw = tolerance::scaled(tolerance::kVelocity, wv) * 3 + 4 * tolerance::kTravelRelative * rot_vtravel;
    const double aa = std::fmax(l.max_angular_acceleration, in.current_twist_rate.angular.norm());
    // α = R J r̈ + R H[ṙ, ṙ]: an error δ in ṙ moves α by up to 2 c1 |ṙ| δ.
    const double ta = tolerance::scaled(tolerance::kAcceleration, aa) * 3 + 2 * 0.32 * 1.6 * wv * tw;
    // ω = R J(r) ṙ also moves with the end error δr of the rotation vector, which
    // the solver allows per chart axis as scaled(kPosition, max(|r0|, |r_f|)) +
    // kTravelRelative × its path (r0 = 0, |r_f| <= π): |δr| <= 3 scaled(kPosition, π)
    // + 4 kTravelRelative rot_path (the factors of the pose check above).
    // J(r_f + δr) ṙ_f - J(r_f) ṙ_f = H_r[δr, ṙ_f] + O(δr²), H[x, y] = (∂J/∂r · x) y
    // (so3::jacobian_rate_times); over every r, |H[x, x]| <= c1 |x|² gives
    // |H[x, y] + H[y, x]| <= 2 c1 |x| |y| (polarisation), |H[y, x] + 2 H[x, y]| <= c2 |x| |y|
    // (so3_bounds.hpp), hence |H[x, y]| <= (c2 + 2 c1) |x| |y|. And |ṙ_f| = |J(r_f)⁻¹ ω_f|
    // <= (π/2) |ω_f| for |r_f| <= π (J's smallest singular value sin(θ/2)/(θ/2) >= 2/π;
    // velocity control: r_f = r_end < π, checked above). Rounding grows with travel:
    // a plan turning 2.6e7 rad in the chart (uncertified, |ṙ| up to 2.7e5 for
    // |ω| <= 100) ended 2.6e-7 rad off, and |ṙ_f| = 43 moved ω by 4.2e-6 (fuzz_pose).
    const double dr = 3 * tolerance::scaled(tolerance::kPosition, kPi) + 4 * tolerance::kTravelRelative * rot_path;
    const double c_h = so3::kJerkBilinearBound + 2 * so3::kJacobianRateBound;
    const double tw_chart = tw + c_h * (kPi / 2) * in.target_twist.angular.norm() * dr;
    if ((e.twist.angular - in.target_twist.angular).norm() > tw_chart) {
      finding("end angular twist " + vec(e.twist.angular) + ", target " + vec(in.target_twist.angular) +
                  " (tolerance " + number(tw_chart) + ")",
              what);
    }
    // α = R J(r) r̈ + R H_r[ṙ, ṙ] moves with the chart's end error δr too, through
    // ∂α/∂r·δr = H_r[δr, r̈] + (∂_r H_r[ṙ, ṙ])·δr: |H[x, y]| <= c_h |x| |y| (above),
    // and |(∂_r H_r[x, x])·d| <= kChartCurvature |d| |x|² over |r| <= 2π. The latter is
    // the derivative of jacobian_rate_times in r, term by term: with θ = |r|,
    // 4|a_ss|θ³ + 4|a_s|θ + 4|b_ss|θ⁴ + 8|b_s|θ² + |b| <= 1.2589 (sup at θ = 4.46;
    // 1.0637 over θ <= π; 1/6 at θ = 0), and 2e6 random (r, x, d) with |r| <= π give at
    // most 0.19 by central differences. The end errors of the chart's position, which
    // the solver allows as kTravelRelative of the distance travelled, are large beside
    // those of its rates on a plan that travels far in the chart: 1fc5d90d… (fuzz_pose)
    // travels 1.3e9 rad, ends 6.2e-7 off r_f — within dr = 5.2e-5 — with |r̈| = 2041 and
    // |ṙ| = 176, which moves α by 3.13e-3 (all of its error: the rate errors account for
    // 3e-9); 92c491c9… ends 1.7e-6 off (dr = 1.7e-4) with |r̈| = 535, α off by 8.9e-5.
    // The measured δr is used (its bound dr is checked here, and through the end pose
    // above), so the term stays as small as the plan's own end error.
    constexpr double kChartCurvature = 1.26;
    double ta_chart = ta;
    if (position) {
      const Quat q0u = in.current_pose.orientation.normalized(), qfu = in.target_pose.orientation.normalized();
      const Vec3 r_f = so3::log(q0u.conjugate() * qfu);
      const Vec3 r_e = t.chart().rotation_basis * ce.tail<3>();
      const double dr_end = (r_e - r_f).norm();
      if (!(dr_end <= dr)) {
        finding("the chart ends " + number(dr_end) + " off its rotation vector (tolerance " + number(dr) + ")", what);
      }
      ta_chart += (c_h * cedd.tail<3>().norm() + kChartCurvature * ced.tail<3>().squaredNorm()) * dr_end;
    } else {
      // Velocity control pins the rotation coordinates to r_pin, where the velocity
      // plan ended, with ṙ_f and r̈_f computed at r_pin (pin_velocity_target); the
      // pinned plan ends within the solver's position tolerance of r_pin, not on it,
      // and α moves with that δr through the same two terms. r_pin is not known here,
      // so δr takes the solver's allowance per chart coordinate (scaled(kPosition,
      // max(|0|, |r_pin,i|)) + kTravelRelative × its path, |r_pin,i| <= |r_e,i| + that
      // allowance, hence the factor 1 + 2e-8), summed over the three (an orthonormal
      // basis). 37e366f1… ends one chart coordinate 5.1e-9 off r_pin (allowed 1e-8)
      // with |r̈| = 20: α moved 4.1e-8 = ½ |δr × r̈| (J(r) = I − ½[r]× + O(r²)).
      double dr_pin = 4 * tolerance::kTravelRelative * rot_path;
      for (int i = 3; i < 6; ++i) dr_pin += tolerance::scaled(tolerance::kPosition, std::fabs(ce[i])) * (1 + 2e-8);
      ta_chart += (c_h * cedd.tail<3>().norm() + kChartCurvature * ced.tail<3>().squaredNorm()) * dr_pin;
    }
    if ((e.twist_rate.angular - in.target_twist_rate.angular).norm() > ta_chart) {
      finding("end angular twist rate " + vec(e.twist_rate.angular) + ", target " + vec(in.target_twist_rate.angular) +
                  " (tolerance " + number(ta_chart) + ")",
              what);
    }
  }

  // Along the way: unit quaternions, the limits when certified, the bounds always.
  const testing::PoseSampleMaxima m = maxima(t, 400);
  if (!(m.norm_error <= 1e-13)) finding("quaternion norm off by " + number(m.norm_error), what);
  const ::testing::AssertionResult bounds = testing::WithinBounds(m, t.angular_bounds());
  if (!bounds) finding(std::string("angular bounds: ") + bounds.message(), what);
  if (t.limits_certified()) {
    const ::testing::AssertionResult lim = testing::WithinLimits(m, l, 1e-9);
    if (!lim) finding(std::string("certified but: ") + lim.message(), what);
  }

  if (t.method() == PoseMethod::FixedAxis) {
    // On the line, about the fixed axis.
    const Vec3 d = in.target_pose.position - in.current_pose.position;
    const Vec3 u = d.norm() > 0 ? Vec3(d.normalized()) : Vec3::UnitX();
    const Vec3 k = t.rotation_axis();
    for (int q = 0; q <= 32; ++q) {
      const PoseState st = t.at_time(T * q / 32);
      const Vec3 x = st.pose.position - in.current_pose.position;
      if ((x - x.dot(u) * u).norm() > 1e-12 * (1 + pscale)) finding("FixedAxis: off the line", what);
      if (k.norm() > 0 && st.twist.angular.cross(k).norm() > 1e-12 * (1 + st.twist.angular.norm())) {
        finding("FixedAxis: ω not along the fixed axis at t = " + number(T * q / 32), what);
      }
    }
  }
}

/// Rest to rest: the duration is the longer of the two 1-D optima (Time), not
/// shorter than it (Phase).
void check_fixed_axis_optimal(const PoseInput& in, const PoseTrajectory& t, const std::string& what) {
  const Input<6> six = chart_problem(in);
  double T = 0;
  for (int i : {0, 3}) {
    AxisProblem p = detail::axis_problem(six, i);
    Profile prof;
    if (solve_min_time(p, prof) != Result::Finished) return;  // beyond the range: not judged here
    T = std::fmax(T, prof.duration());
  }
  T = std::fmax(T, in.minimum_duration);
  if (in.synchronization == PoseSynchronization::Time && in.minimum_duration == 0 &&
      !(std::fabs(t.duration() - T) <= 1e-9 * (1 + T))) {
    finding("FixedAxis Time: duration " + number(t.duration()) + ", the longer 1-D optimum is " + number(T), what);
  }
  if (!(t.duration() >= T * (1 - 1e-9))) {
    finding("FixedAxis: duration " + number(t.duration()) + " below the 1-D optimum " + number(T), what);
  }
}

/// q and -q plan the same motion.
void check_double_cover(PoseInput in, const PoseTrajectory& t, Bytes& b, const std::string& what) {
  const bool start = b.flag();
  if (start) {
    in.current_pose.orientation.coeffs() *= -1;
  } else {
    in.target_pose.orientation.coeffs() *= -1;
  }
  PoseTrajectory u;
  if (plan_pose(in, u) != Result::Finished) finding(std::string("negated ") + (start ? "start" : "target") + " fails", what);
  if (u.duration() != t.duration()) {
    finding(std::string("negated ") + (start ? "start" : "target") + ": duration " + number(u.duration()) + " vs " +
                number(t.duration()),
            what);
  }
  for (int q = 0; q <= 8; ++q) {
    const double s = t.duration() * q / 8;
    const PoseState x = t.at_time(s), y = u.at_time(s);
    if (so3::angle_between(x.pose.orientation, y.pose.orientation) > 1e-14 || x.twist.angular != y.twist.angular) {
      finding(std::string("negated ") + (start ? "start" : "target") + ": another motion at t = " + number(s), what);
    }
  }
}

void run_plan(Bytes& b, const Options& o, int kind) {
  const PoseInput in = decode(b, o, kind);
  const std::string what = dump(in);
  decoded(what);
  const Validation v = validate(in);
  if (obviously_invalid(in) && v.ok()) finding("validate() accepts an invalid input", what);
  PoseTrajectory t;
  Validation details;
  details.code = Result::ErrorNoSolution;
  const Result r = plan_pose(in, t, &details);
  if (!v.ok()) {
    check_pose_rejection(v, r, details, "plan_pose", what);
    return;
  }
  if (r != Result::Finished) {
    // Beyond the solver's supported range the contract is "a valid trajectory or a clear
    // error" (ALGORITHM.md §8): the synchronisation layer may then also answer e.g.
    // ErrorNoCommonDuration for a brake of 1e7 s (not a pose-layer matter).
    if (!(r != Result::ErrorNoSolution && out_of_range_explained(in))) {
      finding(std::string("valid input answered with ") + to_string(r) + " (" + describe(details) + ")", what);
    }
    if (details.code != r) finding("details carry another code than the result", what);
    return;
  }
  if (!details.ok()) finding("Finished with a report", what);
  check_trajectory(in, t, what);
  if (t.method() == PoseMethod::FixedAxis) check_fixed_axis_optimal(in, t, what);
  if (b.below(3) == 0 && in.control_interface == ControlInterface::Position) check_double_cover(in, t, b, what);
}

// ---------------------------------------------------------------------------------
// Online

void run_online(Bytes& b, const Options& o) {
  const int sub = b.below(3);  // 0 rest-to-rest pose targets, 1 pose targets with twists, 2 joystick
  PoseInput in = decode(b, o, sub == 0 ? 0 : (sub == 1 ? 1 : 2));
  const double periods[6] = {0.001, 0.01, 0.004, 0.1, 1.0, 1e-4};
  const double dt = periods[b.below(6)];
  std::string what = dump(in) + "control_period " + number(dt) + "\n";
  decoded(what);
  PoseOnlineGenerator gen(dt);
  PoseOutput out;
  Validation details;
  const Validation v = validate(in);
  if (obviously_invalid(in) && v.ok()) finding("validate() accepts an invalid input", what);
  const int cycles = 8 + b.below(120);
  const int change_at = b.below(cycles);
  bool first = true;
  PoseState last;
  AngularBounds last_bounds;
  Result r = Result::Working;
  for (int k = 0; k < cycles; ++k) {
    if (k == change_at && k > 0) {
      // A new target pose or twist command mid-way (from the current state).
      switch (b.below(4)) {
        case 0: in.target_pose.orientation = in.target_pose.orientation * relative_rotation(b); break;
        case 1:
        {
          const Vec3 step = vector_near(b, Options{}, 1.0, false);
          in.target_pose.position += step * unit_scale(b);
        }
          break;
        case 2:
          if (sub != 0 || in.control_interface == ControlInterface::Velocity) {
            in.target_twist.angular = vector_near(b, Options{}, in.limits.max_angular_velocity, false);
          }
          break;
        default:
          if (sub != 0) linear_state(b, Options{}, in.limits, false, in.target_twist.linear, in.target_twist_rate.linear);
          break;
      }
      what += "cycle " + std::to_string(k) + ": target_pose " + vec(in.target_pose.position) + " " +
              testing::format(in.target_pose.orientation) + ", target_twist " + vec(in.target_twist.linear) + " " +
              vec(in.target_twist.angular) + ", target_twist_rate " + vec(in.target_twist_rate.linear) + "\n";
      decoded(what);
    }
    const Validation vk = validate(in);
    const PoseOutput before = out;
    r = gen.update(in, out, &details);
    if (!vk.ok()) {
      check_pose_rejection(vk, r, details, "PoseOnlineGenerator::update", what);
      if (out.state.pose.position != before.state.pose.position || out.time != before.time) {
        finding("a rejected input changed the output", what);
      }
      return;
    }
    if (!succeeded(r)) {
      if (r != Result::ErrorNoSolution && out_of_range_explained(in, true)) return;  // as in run_plan
      finding("cycle " + std::to_string(k) + ": update answered " + to_string(r) + " (" + describe(details) + ")", what);
    }
    const PoseState& s = out.state;
    const std::string at = "cycle " + std::to_string(k) + " (t = " + number(out.time) + "): ";
    if (!(std::fabs(s.pose.orientation.norm() - 1) <= 1e-13)) finding(at + "quaternion not unit", what);
    if (!s.pose.position.allFinite() || !s.twist.linear.allFinite() || !s.twist.angular.allFinite() ||
        !s.twist_rate.linear.allFinite() || !s.twist_rate.angular.allFinite()) {
      finding(at + "state not finite", what);
    }
    if (out.time > out.trajectory.duration()) {
      // Past the end the chart continues at constant acceleration (a target twist rate
      // that is not zero keeps changing the twist): no bound covers it.
      last = s;
      first = true;
      out.pass_to_input(in);
      if (r == Result::Finished && k > change_at) break;
      continue;
    }
    if (!in_range(in, out.trajectory)) return;  // beyond the supported range: see in_range
    testing::PoseSampleMaxima m;
    m.add(s);
    const AngularBounds& ab = out.trajectory.angular_bounds();
    const ::testing::AssertionResult wb = testing::WithinBounds(m, ab);
    if (!wb) finding(at + "outside the plan's bounds: " + wb.message(), what);
    if (out.limits_certified) {
      const ::testing::AssertionResult wl = testing::WithinLimits(m, in.limits, 1e-9);
      if (!wl) finding(at + "certified but " + wl.message(), what);
    }
    if (!first) {
      // Over one period the angular jerk (bounded by the plans' bounds) moves α by at
      // most jerk·dt, ω by (|α| + jerk dt/2) dt, the orientation by |ω| dt.
      const double j = std::fmax(ab.max_jerk, last_bounds.max_jerk) * (1 + 1e-9);
      const double a = std::fmax(ab.max_acceleration, last_bounds.max_acceleration) * (1 + 1e-9);
      const double w = std::fmax(ab.max_velocity, last_bounds.max_velocity) * (1 + 1e-9);
      const double slack = 1e-12 * (1 + w + a);
      if ((s.twist_rate.angular - last.twist_rate.angular).norm() > j * dt + slack) finding(at + "α jumps", what);
      if ((s.twist.angular - last.twist.angular).norm() > (a + j * dt / 2) * dt + slack) finding(at + "ω jumps", what);
      if (so3::angle_between(s.pose.orientation, last.pose.orientation) > w * dt + slack) {
        finding(at + "the orientation jumps", what);
      }
    }
    last = s;
    last_bounds = ab;
    first = false;
    out.pass_to_input(in);
    if (r == Result::Finished && k > change_at) break;
  }
  if (r == Result::Finished && in.control_interface == ControlInterface::Position &&
      in.target_twist.linear.isZero(0) && in.target_twist.angular.isZero(0) && in.target_twist_rate.linear.isZero(0) &&
      in.target_twist_rate.angular.isZero(0)) {
    const double pscale = std::fmax(in.current_pose.position.norm(), in.target_pose.position.norm());
    const ::testing::AssertionResult near = testing::PoseNear(out.state.pose, in.target_pose,
                                                              tolerance::scaled(tolerance::kPosition, pscale) * 3,
                                                              tolerance::kPosition * 3);
    if (!near) finding(std::string("online Finished away from the target: ") + near.message(), what);
  }
  // An invalid input is refused and changes nothing.
  if (b.below(4) == 1) {
    PoseInput bad = in;
    bad.target_pose.orientation = Quat(2, 0, 0, 0);
    bad.control_interface = ControlInterface::Position;
    // Under the velocity interface the target position is ignored and may be
    // anything (NaN: fuzzing); the position interface checks it first, so make it
    // valid and leave the orientation the only fault.
    bad.target_pose.position = in.current_pose.position;
    const PoseOutput before = out;
    Validation vb;
    const Result rb = gen.update(bad, out, &vb);
    if (rb != Result::ErrorNonUnitQuaternion || vb.field != Field::TargetOrientation) {
      finding("a non-unit target answered " + std::string(to_string(rb)), what);
    }
    if (out.state.pose.position != before.state.pose.position || out.time != before.time) {
      finding("a rejected input changed the output", what);
    }
  }
}

// ---------------------------------------------------------------------------------
// Pose path

void run_path(Bytes& b, const Options& o) {
  PosePathInput in;
  const double s = unit_scale(b);
  in.limits = pose_limits(b, o, s);
  const int n = 2 + b.below(3);
  Pose p;
  for (int i = 0; i < 3; ++i) p.position[i] = position(b, Options{}, s);
  p.orientation = orientation(b);
  for (int k = 0; k < n; ++k) {
    if (k > 0) {
      switch (b.below(4)) {
        case 0: break;  // a repeated pose
        default: {
          const double length = s * decade(b, -3, 0);
          p.position += length * unit_vector(b);
          break;
        }
      }
      p.orientation = p.orientation * relative_rotation(b);
      if (b.below(6) == 1) p.orientation.coeffs() *= -1;
    }
    in.poses.push_back(p);
  }
  switch (b.below(4)) {
    case 0: in.corner_tolerance = 0; break;
    case 1: in.corner_tolerance = s * decade(b, -4, 0); break;
    default: break;
  }
  if (n > 2 && b.below(3) == 0) in.stop_at.push_back(1 + b.below(n - 2));
  if (o.exotic) {
    switch (b.below(6)) {
      case 0: {
        const double value = exotic_value(b, 1);  // the value, then the pose, then the component
        const auto k = static_cast<std::size_t>(b.below(n));
        in.poses[k].position[b.below(3)] = value;
        break;
      }
      case 1: {
        const double value = exotic_value(b, 1);
        const auto k = static_cast<std::size_t>(b.below(n));
        in.poses[k].orientation.coeffs()[b.below(4)] = value;
        break;
      }
      case 2: in.corner_tolerance = exotic_value(b, 1); break;
      case 3: in.stop_at.push_back(b.flag() ? 0 : n - 1); break;
      case 4: in.limits.max_angular_jerk = exotic_value(b, 1); break;
      default: in.poses.resize(1); break;
    }
  }
  std::string what;
  {
    PoseInput li;
    li.limits = in.limits;
    what = dump(li) + "corner_tolerance " + number(in.corner_tolerance) + "\n";
    for (std::size_t k = 0; k < in.poses.size(); ++k) {
      what += "P" + std::to_string(k) + " " + vec(in.poses[k].position) + " " + testing::format(in.poses[k].orientation) + "\n";
    }
    for (int st : in.stop_at) what += "stop_at " + std::to_string(st) + "\n";
  }
  decoded(what);
  const Validation v = validate(in);
  PosePathTrajectory t;
  Validation details;
  const Result r = plan_pose_path(in, t, &details);
  if (!v.ok()) {
    check_pose_rejection(v, r, details, "plan_pose_path", what);
    return;
  }
  if (r != Result::Finished) {
    if (r == Result::ErrorOutOfRange) return;  // beyond the path layer's range (its own harness judges it)
    finding(std::string("valid path answered with ") + to_string(r) + " (" + describe(details) + ")", what);
  }
  const double T = t.duration();
  if (!std::isfinite(T) || T < 0) finding("path duration " + number(T), what);
  double pscale = 0;
  for (const Pose& q : in.poses) pscale = std::fmax(pscale, q.position.norm());
  const double tp = tolerance::scaled(tolerance::kPosition, pscale) * 3, ta = tolerance::kPosition * 3;
  const PoseState s0 = t.at_time(0), e = t.at_time(T);
  const ::testing::AssertionResult a0 = testing::PoseNear(s0.pose, in.poses.front(), tp, ta);
  if (!a0) finding(std::string("path start: ") + a0.message(), what);
  const ::testing::AssertionResult a1 = testing::PoseNear(e.pose, in.poses.back(), tp, ta);
  if (!a1) finding(std::string("path end: ") + a1.message(), what);
  const Scales ls = linear_scales(in.limits);
  if (e.twist.linear.norm() > tolerance::scaled(tolerance::kVelocity, ls.v) * 3 ||
      e.twist.angular.norm() > tolerance::scaled(tolerance::kVelocity, in.limits.max_angular_velocity) * 3) {
    finding("path does not end at rest: " + vec(e.twist.linear) + " " + vec(e.twist.angular), what);
  }
  testing::PoseSampleMaxima m;
  for (int k = 0; k <= 400; ++k) m.add(t.at_time(T * k / 400));
  if (!(m.norm_error <= 1e-13)) finding("path quaternion norm off by " + number(m.norm_error), what);
  const ::testing::AssertionResult lim = testing::WithinLimits(m, in.limits, 1e-9);
  if (!lim) finding(std::string("path limits: ") + lim.message(), what);
  const ::testing::AssertionResult wb = testing::WithinBounds(m, t.angular_bounds());
  if (!wb) finding(std::string("path bounds: ") + wb.message(), what);
}

}  // namespace
}  // namespace softmotion::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softmotion::fuzz;
  Bytes b(data, size);
  const Header h = read_header(b);
  const int kind = (h.mode >> 1) % 5;
  switch (kind) {
    case 3: run_online(b, h.options); break;
    case 4: run_path(b, h.options); break;
    default: run_plan(b, h.options, kind); break;
  }
  return 0;
}
