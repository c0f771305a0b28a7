// softmotion — motions whose acceleration keeps one sign (docs/math/reachability.md §4).
#include "monotone.hpp"

#include <cmath>

namespace softmotion::detail {

bool monotone_duration_range(const Problem1& q_in, int sign, double& shortest, double& longest) noexcept {
  // Written for sign -1 (a < 0 all the way); sign +1 is the mirrored problem.
  const Problem1 q = sign < 0 ? q_in : q_in.negated();
  const double j = q.j;
  const ArrivalLevels s = arrival_levels(q.v0, q.a0, j), t = arrival_levels(q.vf, q.af, j);
  // (The levels compared within their rounding, as check_arrival compares them.)
  const double eps =
      tolerance::kArrivalRounding * (std::fabs(q.v0) + std::fabs(q.vf) + (s.falling - s.rising) + (t.falling - t.rising));
  if (!(q.a0 < 0 && q.af < 0) || s.falling < t.falling - eps || s.rising < t.rising - eps) return false;
  // +j first: along it the rising level stays s.rising while the falling one drops
  // to the target's; the corner (t.falling, s.rising) has a = -sqrt(j (F - R)), at
  // most as deep as either end, so no hold.
  const double corner_up = -std::sqrt(std::fmax(0.0, j * (t.falling - s.rising)));
  const double up = ((corner_up - q.a0) + (corner_up - q.af)) / j;
  // -j first: the falling level stays s.falling while the rising one drops; its
  // corner (s.falling, t.rising) may lie beyond a_min, where the path holds a_min
  // (both levels drop together there at |a_min| per second) from the falling level
  // s.falling down to t.rising + a_min²/j.
  const double corner_down = -std::sqrt(std::fmax(0.0, j * (s.falling - t.rising)));
  double down;
  if (corner_down >= q.a_min) {
    down = ((q.a0 - corner_down) + (q.af - corner_down)) / j;
  } else {
    const double hold = (s.falling - t.rising - q.a_min * q.a_min / j) / -q.a_min;
    down = ((q.a0 - q.a_min) + (q.af - q.a_min)) / j + std::fmax(0.0, hold);
  }
  shortest = std::fmax(0.0, std::fmin(up, down));
  longest = std::fmax(0.0, std::fmax(up, down));
  return true;
}

}  // namespace softmotion::detail
