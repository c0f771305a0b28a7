// softmotion tests — random problem generators.
#include "support/random_problems.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace softmotion::testing {

double Rng::log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }

std::uint64_t test_seed(std::uint64_t default_seed) {
  if (const char* s = std::getenv("SOFTMOTION_SEED")) return std::strtoull(s, nullptr, 10);
  return default_seed;
}

long property_cases(long default_count) {
  if (const char* s = std::getenv("SOFTMOTION_PROPERTY_CASES")) return std::strtol(s, nullptr, 10);
  return default_count;
}

long scaled_cases(long default_count) {
  long n = property_cases(default_count);
  if (const char* s = std::getenv("SOFTMOTION_PROPERTY_SCALE")) n = static_cast<long>(static_cast<double>(n) * std::strtod(s, nullptr));
  return n;
}

const char* family_name(ProblemFamily f) {
  switch (f) {
    case ProblemFamily::RestToRest: return "rest_to_rest";
    case ProblemFamily::General: return "general";
    case ProblemFamily::Asymmetric: return "asymmetric";
    case ProblemFamily::BrakeStart: return "brake_start";
    case ProblemFamily::Edge: return "edge";
    case ProblemFamily::WideLimits: return "wide_limits";
    case ProblemFamily::LongDuration: return "long_duration";
    case ProblemFamily::Unholdable: return "unholdable";
    case ProblemFamily::SomeStarts: return "some_starts";
  }
  return "?";
}

AxisLimits random_limits(Rng& rng, bool asymmetric, double lo, double hi) {
  AxisLimits l;
  l.max_velocity = rng.uniform(lo, hi);
  l.max_acceleration = rng.uniform(lo, hi);
  l.max_jerk = rng.uniform(lo, hi);
  if (asymmetric) {
    l.min_velocity = rng.chance(0.2) ? 0.0 : -rng.uniform(lo, hi);
    l.min_acceleration = -rng.uniform(lo, hi);
  } else {
    l.min_velocity = -l.max_velocity;
    l.min_acceleration = -l.max_acceleration;
  }
  return l;
}

State random_admissible_state(Rng& rng, const AxisLimits& l) {
  for (;;) {
    const double v = rng.uniform(l.min_velocity, l.max_velocity);
    const double a = rng.uniform(l.min_acceleration, l.max_acceleration);
    const double r = a * a / (2 * l.max_jerk);
    if (a > 0 && v + r > l.max_velocity) continue;
    if (a < 0 && v - r < l.min_velocity) continue;
    return State{0.0, v, a};
  }
}

State random_target_state(Rng& rng, const AxisLimits& l) {
  // Arrivable (the velocity just before stays inside) and holdable (the one after does).
  for (;;) {
    const double v = rng.uniform(l.min_velocity, l.max_velocity);
    const double a = rng.uniform(l.min_acceleration, l.max_acceleration);
    const double r = a * a / (2 * l.max_jerk);
    if (v + r > l.max_velocity || v - r < l.min_velocity) continue;
    return State{0.0, v, a};
  }
}

State random_moving_target(Rng& rng, const AxisLimits& l, bool hold) {
  for (;;) {
    const bool up = rng.chance(0.5);
    const double a = up ? rng.uniform(0.05, 1.0) * l.max_acceleration : rng.uniform(0.05, 1.0) * l.min_acceleration;
    const double r = a * a / (2 * l.max_jerk);
    // Arrivable: v - r >= v_min for a > 0, v + r <= v_max for a < 0.
    const double lo = up ? l.min_velocity + r : l.min_velocity, hi = up ? l.max_velocity : l.max_velocity - r;
    if (!(lo < hi)) continue;
    const double v = rng.uniform(lo, hi);
    const double settled = v + (up ? r : -r);
    const double margin = 1e-9 * (l.max_velocity - l.min_velocity);  // clear of the border either way
    const bool holds = settled <= l.max_velocity - margin && settled >= l.min_velocity + margin;
    const bool crosses = settled > l.max_velocity + margin || settled < l.min_velocity - margin;
    if (hold ? holds : crosses) return State{0.0, v, a};
  }
}

namespace {

// Snap some values onto the exact degeneracies the closed forms must survive.
void snap_edges(Rng& rng, AxisProblem& p) {
  const AxisLimits& l = p.limits;
  State& s = p.current;
  State& t = p.target;
  switch (rng.integer(0, 11)) {
    case 0: s.velocity = l.max_velocity; s.acceleration = 0; break;
    case 1: t.velocity = l.max_velocity; t.acceleration = 0; break;
    case 2: s.velocity = t.velocity = l.max_velocity; s.acceleration = t.acceleration = 0; break;
    case 3: t.position = s.position; break;
    case 4: t.position = s.position + rng.uniform(-1e-9, 1e-9); break;
    case 5: t = s; break;
    case 6:  // target acceleration exactly on its border
      t.acceleration = l.min_acceleration;
      t.velocity = l.max_velocity - t.acceleration * t.acceleration / (2 * l.max_jerk);
      break;
    case 7:  // start on the edge of the admissible set
      s.acceleration = l.max_acceleration;
      s.velocity = l.max_velocity - s.acceleration * s.acceleration / (2 * l.max_jerk);
      break;
    case 8: s.velocity = l.min_velocity; s.acceleration = 0; t.velocity = l.max_velocity; t.acceleration = 0; break;
    case 9: s.acceleration = 0; t.acceleration = 0; s.velocity = 0; break;
    case 10: s.velocity = rng.uniform(-1e-15, 1e-15); s.acceleration = rng.uniform(-1e-15, 1e-15); break;
    default: t.position = s.position + rng.uniform(-1e-6, 1e-6); break;
  }
}

}  // namespace

namespace {
AxisProblem random_problem_once(Rng& rng, ProblemFamily family);
}  // namespace

bool target_approachable_and_holdable(const AxisProblem& p) {
  const State& t = p.target;
  const AxisLimits& l = p.limits;
  const double r = t.acceleration * t.acceleration / (2 * l.max_jerk);
  // (The solver's own excess over the limits, as validate() allows it.)
  const double tv = 5e-13 * std::fmax(1.0, std::fmax(l.max_velocity, -l.min_velocity));
  return t.velocity + r <= l.max_velocity + tv && t.velocity - r >= l.min_velocity - tv;
}

State random_box_state(Rng& rng, const AxisLimits& l) {
  return State{0.0, rng.uniform(l.min_velocity, l.max_velocity), rng.uniform(l.min_acceleration, l.max_acceleration)};
}

bool backward_start(Rng& rng, const AxisLimits& l, const State& target, int sign, int pieces, State& start,
                    double& duration, std::vector<Phase>* motion, bool interior) {
  if (motion) motion->clear();
  if (!(sign * target.acceleration > 0)) return false;
  const double j = l.max_jerk;
  // A piece of jerk u lasting h that ends at s starts at s integrated over -h.
  auto back = [](const State& s, double h, double u) {
    return State{s.position - h * (s.velocity - h * (0.5 * s.acceleration - h * (u / 6.0))),
                 s.velocity - h * (s.acceleration - h * (0.5 * u)), s.acceleration - h * u};
  };
  // The piece keeps the sign and the limits on the whole of it (a is linear in time,
  // v has one extremum where a = 0, which the sign excludes inside the piece).
  auto fits = [&](const State& s) {
    return sign * s.acceleration > 0 && s.acceleration <= l.max_acceleration && s.acceleration >= l.min_acceleration &&
           s.velocity <= l.max_velocity && s.velocity >= l.min_velocity;
  };
  State s = target;
  duration = 0;
  const double scale = l.max_acceleration / j + 0.5 * (l.max_velocity - l.min_velocity) / l.max_acceleration;
  int made = 0;
  for (int k = 0; k < 4 * pieces && made < pieces; ++k) {
    const double choice = rng.uniform(0, 1);
    const double u = interior ? rng.uniform(-0.9, 0.9) * j
                     : choice < 0.35 ? -j : choice < 0.7 ? j : choice < 0.85 ? 0.0 : rng.uniform(-j, j);
    double h = rng.uniform(0.0, 1.0) * scale;
    State p = back(s, h, u);
    for (int it = 0; it < 30 && !fits(p); ++it) {
      h *= 0.5;
      p = back(s, h, u);
    }
    if (!fits(p) || !(h > 0)) continue;
    s = p;
    duration += h;
    ++made;
    if (motion) motion->insert(motion->begin(), Phase{h, u});
  }
  start = s;
  return made > 0;
}

AxisProblem random_some_starts_problem(Rng& rng, double& built_duration, bool asymmetric, std::vector<Phase>* motion,
                                       bool interior) {
  for (;;) {
    AxisProblem p;
    p.limits = random_limits(rng, asymmetric);
    const AxisLimits& l = p.limits;
    // A target only some starts reach (it cannot be approached from a = 0 inside the
    // limits), or one doomed to leave them (a start built back from it may be doomed
    // too: the motion into it keeps the sign of its acceleration either way).
    State t = random_box_state(rng, l);
    const double r = t.acceleration * t.acceleration / (2 * l.max_jerk);
    const int sign = t.acceleration < 0 ? -1 : 1;
    const bool only_some = sign < 0 ? t.velocity + r > l.max_velocity : t.velocity - r < l.min_velocity;
    const bool doomed = sign < 0 ? t.velocity - r < l.min_velocity : t.velocity + r > l.max_velocity;
    if (!only_some && !(doomed && rng.chance(0.5))) continue;
    t.position = rng.uniform(-4, 4);
    State s;
    if (!backward_start(rng, l, t, sign, rng.integer(interior ? 2 : 1, 4), s, built_duration, motion, interior)) continue;
    p.current = s;
    p.target = t;
    if (validate(p).ok()) return p;
  }
}

AxisProblem random_problem(Rng& rng, ProblemFamily family) {
  // Some transforms (snapping, zeroing) can make the target invalid, or one that only
  // some starts reach; the classic families keep to targets every start reaches and
  // can hold (the Unholdable and SomeStarts families draw the others): draw again then.
  const bool classic = family != ProblemFamily::Unholdable && family != ProblemFamily::SomeStarts;
  for (;;) {
    AxisProblem p = random_problem_once(rng, family);
    if (validate(p).ok() && (!classic || target_approachable_and_holdable(p))) return p;
  }
}

namespace {
AxisProblem random_problem_once(Rng& rng, ProblemFamily family) {
  AxisProblem p;
  switch (family) {
    case ProblemFamily::RestToRest: {
      p.limits = random_limits(rng, rng.chance(0.3));
      p.current.position = rng.uniform(-5, 5);
      p.target.position = rng.chance(0.1) ? p.current.position + rng.uniform(-1e-3, 1e-3) : rng.uniform(-5, 5);
      if (p.limits.min_velocity == 0 && p.target.position < p.current.position) {
        std::swap(p.target.position, p.current.position);
      }
      break;
    }
    case ProblemFamily::General:
    case ProblemFamily::Asymmetric: {
      p.limits = random_limits(rng, family == ProblemFamily::Asymmetric);
      p.current = random_admissible_state(rng, p.limits);
      p.target = random_target_state(rng, p.limits);
      if (rng.chance(0.25)) p.current.acceleration = 0;
      if (rng.chance(0.25)) p.target.acceleration = 0;
      if (rng.chance(0.1)) p.target.velocity = 0;
      p.current.position = rng.uniform(-4, 4);
      p.target.position = rng.uniform(-4, 4);
      break;
    }
    case ProblemFamily::BrakeStart: {
      p.limits = random_limits(rng, rng.chance(0.3));
      const AxisLimits& l = p.limits;
      p.current.velocity = rng.uniform(2 * l.min_velocity - 1, 2 * l.max_velocity + 1);
      p.current.acceleration = rng.uniform(2 * l.min_acceleration - 1, 2 * l.max_acceleration + 1);
      p.target = random_target_state(rng, l);
      p.current.position = rng.uniform(-4, 4);
      p.target.position = rng.uniform(-4, 4);
      break;
    }
    case ProblemFamily::Edge: {
      p.limits = random_limits(rng, rng.chance(0.3));
      p.current = random_admissible_state(rng, p.limits);
      p.target = random_target_state(rng, p.limits);
      p.current.position = rng.uniform(-2, 2);
      p.target.position = rng.uniform(-2, 2);
      snap_edges(rng, p);
      if (rng.chance(0.3)) snap_edges(rng, p);
      break;
    }
    case ProblemFamily::WideLimits: {
      // Limits spread over [1e-3, 1e6] (jerk up to 1e9), displacements up to 1e4 and
      // durations up to 1e4 s (ALGORITHM.md §8): draw a velocity scale, then the time
      // to reach it and the time to build up the acceleration, so that the motion
      // stays inside the supported range.
      auto clamp = [](double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); };
      AxisLimits l;
      l.max_velocity = rng.log_uniform(1e-3, 1e6);
      l.max_acceleration = clamp(l.max_velocity / rng.log_uniform(1e-3, 1e2), 1e-3, 1e6);
      l.max_jerk = clamp(l.max_acceleration / rng.log_uniform(1e-4, 1e2), 1e-3, 1e9);
      const bool asym = rng.chance(0.3);
      l.min_velocity = asym ? -l.max_velocity * rng.uniform(0.2, 5) : -l.max_velocity;
      l.min_acceleration = asym ? -l.max_acceleration * rng.uniform(0.2, 5) : -l.max_acceleration;
      p.limits = l;
      p.current = random_admissible_state(rng, l);
      p.target = random_target_state(rng, l);
      if (rng.chance(0.3)) p.current.acceleration = 0;
      if (rng.chance(0.3)) p.target.acceleration = 0;
      const double span = std::fmin(1e4, l.max_velocity * rng.log_uniform(1e-3, 1e3));
      p.current.position = rng.uniform(-span, span);
      p.target.position = rng.uniform(-span, span);
      break;
    }
    case ProblemFamily::Unholdable: {
      // Approachable from rest, but doomed after arriving: a > 0 with v + a²/(2j) above
      // v_max, or the mirror; from a start in the admissible set.
      p.limits = random_limits(rng, rng.chance(0.3));
      const AxisLimits& l = p.limits;
      p.current = random_admissible_state(rng, l);
      for (;;) {
        State t = random_box_state(rng, l);
        const double r = t.acceleration * t.acceleration / (2 * l.max_jerk);
        const bool doomed = t.acceleration > 0 ? t.velocity + r > l.max_velocity : t.velocity - r < l.min_velocity;
        const bool approachable = t.acceleration > 0 ? t.velocity - r >= l.min_velocity : t.velocity + r <= l.max_velocity;
        if (doomed && approachable) {
          p.target = t;
          break;
        }
      }
      if (rng.chance(0.2)) p.current.acceleration = 0;
      p.current.position = rng.uniform(-4, 4);
      p.target.position = rng.uniform(-4, 4);
      if (p.limits.min_velocity == 0 && p.target.position < p.current.position) {
        std::swap(p.target.position, p.current.position);
      }
      break;
    }
    case ProblemFamily::SomeStarts: {
      double built = 0;
      p = random_some_starts_problem(rng, built, rng.chance(0.3));
      break;
    }
    case ProblemFamily::LongDuration: {
      // Slow axes over long distances: durations from 1e2 to 1e4 s.
      AxisLimits l = random_limits(rng, rng.chance(0.3), 0.05, 2.0);
      l.max_velocity = rng.uniform(0.1, 1.0);
      if (l.min_velocity != 0) l.min_velocity = -rng.uniform(0.1, 1.0);
      p.limits = l;
      p.current = random_admissible_state(rng, l);
      p.target = random_target_state(rng, l);
      p.current.position = rng.uniform(-10, 10);
      p.target.position = p.current.position + rng.uniform(50, 1000) * (rng.chance(0.8) ? 1 : -1);
      if (l.min_velocity == 0) p.target.position = p.current.position + std::fabs(p.target.position - p.current.position);
      break;
    }
  }
  return p;
}
}  // namespace

std::string csv_row(const AxisProblem& p) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g",
                p.current.position, p.current.velocity, p.current.acceleration, p.target.position, p.target.velocity,
                p.target.acceleration, p.limits.max_velocity, p.limits.min_velocity, p.limits.max_acceleration,
                p.limits.min_acceleration, p.limits.max_jerk);
  return buf;
}

std::string g17(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string describe_problem(const AxisProblem& p) {
  return "{p0,v0,a0,pf,vf,af,v_max,v_min,a_max,a_min,j_max} = " + csv_row(p);
}

}  // namespace softmotion::testing
