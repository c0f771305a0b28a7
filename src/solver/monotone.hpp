// softmotion — motions whose acceleration keeps one sign all the way
// (docs/math/reachability.md): the targets only some starts reach, and the starts
// doomed to leave the limits that reach a target before they do.
#pragma once

#include "problem.hpp"

namespace softmotion::detail {

/// The arrival levels of a state (v, a) under the jerk limit j
/// (docs/math/reachability.md §1): `falling` = v + a²/(2j), `rising` = v - a²/(2j).
/// With a < 0 the first is the velocity the state had when its acceleration left
/// zero at -j, the second the one it reaches when the acceleration returns to zero
/// at +j; with a > 0 the roles swap. Along a motion whose acceleration keeps its
/// sign, both levels move one way only: down while a < 0, up while a > 0.
struct ArrivalLevels {
  double falling, rising;
};
[[nodiscard]] inline ArrivalLevels arrival_levels(double v, double a, double j) noexcept {
  const double r = a * a / (2 * j);
  return ArrivalLevels{v + r, v - r};
}

/// Whether a motion whose acceleration keeps the sign `sign` (-1 or +1) all the way
/// can bring (v0, a0) to (vf, af) (docs/math/reachability.md §3): 0 when it can (the
/// levels move the right way, within `eps`); 1 when the start's acceleration has the
/// other sign or its level on the approach side (falling for sign -1, rising for
/// +1) is short of the target's; 2 when its other level is.
[[nodiscard]] inline int monotone_arrival_failure(double v0, double a0, double vf, double af, double j, int sign,
                                                  double eps) noexcept {
  const ArrivalLevels s = arrival_levels(v0, a0, j), t = arrival_levels(vf, af, j);
  const double g = -sign;  // the levels decrease along a < 0: g (start - target) >= 0
  const double approach = sign < 0 ? s.falling - t.falling : s.rising - t.rising;
  const double other = sign < 0 ? s.rising - t.rising : s.falling - t.falling;
  if (!(sign * a0 > 0 && sign * af > 0 && g * approach >= -eps)) return 1;
  if (!(g * other >= -eps)) return 2;
  return 0;
}

/// The sign (-1 or +1) that the acceleration of every motion of q inside its
/// velocity limits must keep all the way, 0 when none is forced, 2 when both are
/// (docs/math/reachability.md §3). `tv` is the excess allowed over the limits.
/// -1 is forced by a target arrived at decelerating from above v_max
/// (af < 0, vf + af²/(2j) > v_max) and by a start that cannot keep above v_min
/// (a0 < 0, v0 - a0²/(2j) < v_min: planned without its brake, prepare()); +1 by the
/// mirrors. Such motions last a bounded time and cover a bounded displacement.
[[nodiscard]] inline int forced_acceleration_sign(const Problem1& q, double tv) noexcept {
  const ArrivalLevels s = arrival_levels(q.v0, q.a0, q.j), t = arrival_levels(q.vf, q.af, q.j);
  const bool down = (q.af < 0 && t.falling > q.v_max + tv) || (q.a0 < 0 && s.rising < q.v_min - tv);
  const bool up = (q.af > 0 && t.rising < q.v_min - tv) || (q.a0 > 0 && s.falling > q.v_max + tv);
  return down ? (up ? 2 : -1) : (up ? 1 : 0);
}

/// For a motion whose acceleration must keep the sign `sign` (forced_acceleration_sign)
/// and that can arrive (monotone_arrival_failure is 0): the shortest and the longest
/// duration of a motion from (v0, a0) to (vf, af) with the position free
/// (docs/math/reachability.md §4). Every duration between them is feasible; they are
/// the two corner paths in the arrival levels, +j first or -j first for sign -1
/// (the second with a hold at a_min when its corner lies beyond it), mirrored for +1.
/// False when the levels do not allow the motion.
bool monotone_duration_range(const Problem1& q, int sign, double& shortest, double& longest) noexcept;

}  // namespace softmotion::detail
