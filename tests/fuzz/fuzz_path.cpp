// softmotion fuzzing — the path planner: plan_path(PathInput<N>) through 2–7 points
// for 1–6 axes (fixed N = 3 and Dynamic): repeated points, collinear runs, U-turns,
// tiny (1e-15) and long steps, per-axis and norm limits, corner tolerances from 0 up,
// stops, per-segment limits, and (exotic inputs) NaN / huge coordinates, bad stop
// indices, negative tolerances, points of the wrong size.
//
// Checked on every input:
//  * an invalid input gets validate()'s code and report, with a message naming the field;
//  * a valid one gets Finished, or ErrorPositionUnreachable / ErrorInvalidWaypoint
//    only with a forward-only axis (min_velocity = 0) that forbids a segment's direction;
//  * a path starts at the first point at rest, ends at the last at rest, its sections
//    join without jumps (end-state tolerances), every section is finite and within the
//    per-axis limits everywhere (brake phases included), norm limits hold at dense
//    samples, every via point is passed within its corner tolerance (independent dense
//    sampling of the final path) or exactly when stopped, and the path is never slower
//    than stopping at every via point.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "fuzz_check.hpp"
#include "fuzz_input.hpp"
#include "softmotion/path/path_planner.hpp"

namespace softmotion::fuzz {
namespace {

template <int N>
PathInput<N> make_path_input(int n) {
  if constexpr (N == Dynamic) {
    return PathInput<N>(n);
  } else {
    (void)n;
    return PathInput<N>();
  }
}

template <int N>
std::string vec(const Vector<N>& x) {
  std::string r = "[";
  for (int i = 0; i < x.size(); ++i) r += (i ? ", " : "") + number(x[i]);
  return r + "]";
}

template <int N>
std::string dump(const PathInput<N>& in) {
  std::string s = "axes " + std::to_string(in.axes()) + (N == Dynamic ? " (Dynamic)" : " (fixed N)") +
                  ", corner_tolerance " + number(in.corner_tolerance) + "\n  max_velocity " + vec(in.max_velocity) +
                  "\n  max_acceleration " + vec(in.max_acceleration) + "\n  max_jerk " + vec(in.max_jerk);
  if (in.min_velocity) s += "\n  min_velocity " + vec(*in.min_velocity);
  if (in.min_acceleration) s += "\n  min_acceleration " + vec(*in.min_acceleration);
  if (in.norm_limits) {
    s += "\n  norm_limits {" + number(in.norm_limits->max_velocity) + ", " + number(in.norm_limits->max_acceleration) +
         ", " + number(in.norm_limits->max_jerk) + "}";
  }
  for (std::size_t k = 0; k < in.positions.size(); ++k) s += "\n  P" + std::to_string(k) + " " + vec(in.positions[k]);
  s += "\n  stop_at [";
  for (std::size_t k = 0; k < in.stop_at.size(); ++k) s += (k ? ", " : "") + std::to_string(in.stop_at[k]);
  s += "]";
  for (std::size_t k = 0; k < in.segment_limits.size(); ++k) {
    const auto& sl = in.segment_limits[k];
    s += "\n  segment " + std::to_string(k) + " limits " +
         (sl ? vec(sl->max_velocity) + " " + vec(sl->max_acceleration) + " " + vec(sl->max_jerk) : std::string("-"));
  }
  return s;
}

template <int N>
PathInput<N> decode(Bytes& b, const Options& o, int n) {
  PathInput<N> in = make_path_input<N>(n);
  const double s = unit_scale(b);
  Vector<N> vmin = in.max_velocity, amin = in.max_velocity;
  bool directional = false;
  for (int i = 0; i < n; ++i) {
    const AxisLimits l = limits(b, o, s);
    in.max_velocity[i] = l.max_velocity;
    in.max_acceleration[i] = l.max_acceleration;
    in.max_jerk[i] = l.max_jerk;
    vmin[i] = l.min_velocity;
    amin[i] = l.min_acceleration;
    directional = directional || l.min_velocity != -l.max_velocity || l.min_acceleration != -l.max_acceleration;
  }
  if (directional) {
    in.min_velocity = vmin;
    in.min_acceleration = amin;
  }
  const int points = 2 + b.below(6);
  Vector<N> p = in.max_velocity;
  for (int i = 0; i < n; ++i) p[i] = position(b, o, s);
  in.positions.push_back(p);
  for (int k = 1; k < points; ++k) {
    const Vector<N> last = in.positions.back();
    const Vector<N> prev_step = in.positions.size() >= 2 ? Vector<N>(last - in.positions[in.positions.size() - 2])
                                                         : Vector<N>(Vector<N>::Ones(n) * s);
    Vector<N> next = last;
    switch (b.below(10)) {
      case 0: break;  // repeated point
      case 1: next = last + prev_step * decade(b, -2, 1); break;  // collinear continuation
      case 2: next = last - prev_step * decade(b, -2, 0.2); break;  // U-turn
      case 3:
        for (int i = 0; i < n; ++i) {
          const double step = b.flag() ? 1e-15 : s * 1e-9;
          next[i] = last[i] + step * random_sign(b);
        }
        break;
      case 4: {  // one axis only (the step first: an assignment's right operand comes first)
        const double m = s * decade(b, -3, 2);
        const double step = m * random_sign(b);
        next[b.below(n)] += step;
        break;
      }
      case 5:
        if (o.exotic) {
          const double value = exotic_value(b, s);  // the value, then the axis
          next[b.below(n)] = value;
          break;
        }
        [[fallthrough]];
      case 6:
        for (int i = 0; i < n; ++i) {
          const double m = s * decade(b, 1, 4);
          next[i] = last[i] + m * random_sign(b);
        }
        break;
      default:
        for (int i = 0; i < n; ++i) {
          if (b.below(4) == 0) continue;  // this axis stays
          const double u = 2 * b.unit() - 1;
          next[i] = last[i] + s * u * decade(b, -2, 1);
        }
        break;
    }
    in.positions.push_back(next);
  }
  switch (b.below(8)) {
    case 0: in.corner_tolerance = 0.0; break;
    case 1:
    case 2: in.corner_tolerance = s * decade(b, -6, 0); break;
    case 3:
      if (o.exotic) in.corner_tolerance = exotic_value(b, s);
      break;
    default: break;  // no tolerance
  }
  for (int k = 1; k + 1 < points; ++k) {
    if (b.below(6) == 0) in.stop_at.push_back(k);
  }
  if (o.exotic && b.below(6) == 0) in.stop_at.push_back(b.flag() ? 0 : points - 1);
  if (b.below(5) == 0) {
    NormLimits nl;
    nl.max_velocity = limit_value(b, o, in.max_velocity.minCoeff(), 1e-3 * s, 1e6 * s);
    nl.max_acceleration = limit_value(b, o, in.max_acceleration.minCoeff(), 1e-3 * s, 1e6 * s);
    nl.max_jerk = limit_value(b, o, in.max_jerk.minCoeff(), 1e-3 * s, 1e9 * s);
    in.norm_limits = nl;
  }
  if (b.below(8) == 0) {
    const int segments = points - 1 + (o.exotic && b.below(4) == 0 ? 1 : 0);
    for (int k = 0; k < segments; ++k) {
      if (b.flag()) {
        in.segment_limits.emplace_back();
        continue;
      }
      SegmentLimits<N> sl{in.max_velocity, in.max_acceleration, in.max_jerk};
      for (int i = 0; i < n; ++i) {
        sl.max_velocity[i] *= decade(b, -1, 0.3);
        sl.max_acceleration[i] *= decade(b, -1, 0.3);
        sl.max_jerk[i] *= decade(b, -1, 0.3);
      }
      in.segment_limits.emplace_back(sl);
    }
  }
  if constexpr (N == Dynamic) {
    if (o.exotic && b.below(8) == 0) {
      const auto k = static_cast<std::size_t>(b.below(points));  // the point, then its size
      const int size = b.flag() ? n + 1 : n - 1;
      in.positions[k].conservativeResize(size);
    }
  }
  return in;
}

/// Limits for the checks: the path's own, or, with per-segment limits, the loosest
/// of all of them (every section obeys the limits of the segments it belongs to).
template <int N>
std::vector<AxisLimits> check_limits(const PathInput<N>& in) {
  std::vector<AxisLimits> l(static_cast<std::size_t>(in.axes()));
  for (int i = 0; i < in.axes(); ++i) {
    AxisLimits& a = l[static_cast<std::size_t>(i)];
    a.max_velocity = in.max_velocity[i];
    a.max_acceleration = in.max_acceleration[i];
    a.max_jerk = in.max_jerk[i];
    a.min_velocity = in.min_velocity ? (*in.min_velocity)[i] : -a.max_velocity;
    a.min_acceleration = in.min_acceleration ? (*in.min_acceleration)[i] : -a.max_acceleration;
    for (const auto& sl : in.segment_limits) {
      if (!sl) continue;
      a.max_velocity = std::fmax(a.max_velocity, sl->max_velocity[i]);
      a.min_velocity = std::fmin(a.min_velocity, -sl->max_velocity[i]);
      a.max_acceleration = std::fmax(a.max_acceleration, sl->max_acceleration[i]);
      a.min_acceleration = std::fmin(a.min_acceleration, -sl->max_acceleration[i]);
      a.max_jerk = std::fmax(a.max_jerk, sl->max_jerk[i]);
    }
  }
  return l;
}

/// Limits at every phase border, the velocity extremum inside each phase and 8
/// samples per phase, brake phases included (a path never starts outside its limits).
std::string limits_everywhere(const Profile& prof, const AxisLimits& l) {
  const double tv = tolerance::scaled(tolerance::kLimit, std::fmax(l.max_velocity, -l.min_velocity));
  const double ta = tolerance::scaled(tolerance::kLimit, std::fmax(l.max_acceleration, -l.min_acceleration));
  auto bad = [&](const Sample& s) {
    return s.velocity > l.max_velocity + tv || s.velocity < l.min_velocity - tv ||
           s.acceleration > l.max_acceleration + ta || s.acceleration < l.min_acceleration - ta ||
           std::fabs(s.jerk) > l.max_jerk * (1 + 1e-12);
  };
  for (int k = 0; k < prof.phase_count(); ++k) {
    const Phase ph = prof.phase(k);
    const State& s = prof.phase_start_state(k);
    const double t0 = prof.phase_start_time(k);
    double probes[10];
    int m = 0;
    for (int q = 0; q <= 8; ++q) probes[m++] = ph.duration * q / 8.0;
    if (ph.jerk != 0 && -s.acceleration / ph.jerk > 0 && -s.acceleration / ph.jerk < ph.duration) {
      probes[m++] = -s.acceleration / ph.jerk;
    }
    for (int q = 0; q < m; ++q) {
      const Sample x = integrate_sample(s, probes[q], ph.jerk);
      if (bad(x)) {
        return "limits exceeded in phase " + std::to_string(k) + " at t = " + number(t0 + probes[q]) + ": v " +
               number(x.velocity) + ", a " + number(x.acceleration) + ", j " + number(x.jerk);
      }
    }
  }
  return {};
}

/// A lower bound on the duration of segment k's straight-line motion [s]: its length
/// over the fastest speed the line allows, min_i(max_velocity_i / |u_i|) (the
/// segment's own limits when it has them) and the norm limit. A path is built from
/// these 1-D motions (ALGORITHM.md §10), so a segment lasting longer than 1e4 s lies
/// beyond the supported range (docs/reliability.md: durations up to 1e4 s) whatever its
/// length: 1e4 at a norm velocity limit of 1e-3 lasts 1e7 s (fuzz_path 7f038518…,
/// whose segment is 1e4 long, on the edge the length test accepts).
template <int N>
double segment_duration_bound(const PathInput<N>& in, std::size_t k) {
  const Vector<N> d = in.positions[k + 1] - in.positions[k];
  const double length = d.norm();
  if (!(length > 0)) return 0;
  const bool own = k < in.segment_limits.size() && in.segment_limits[k];
  double speed = kInf;
  for (int i = 0; i < in.axes(); ++i) {
    const double ui = std::fabs(d[i]) / length;
    if (ui == 0) continue;
    double v = own ? in.segment_limits[k]->max_velocity[i] : in.max_velocity[i];
    if (!own && d[i] < 0 && in.min_velocity) v = -(*in.min_velocity)[i];
    speed = std::fmin(speed, v / ui);
  }
  if (in.norm_limits) speed = std::fmin(speed, in.norm_limits->max_velocity);
  return length / speed;
}

template <int N>
bool has_forward_only(const PathInput<N>& in) {
  if (!in.min_velocity) return false;
  for (int i = 0; i < in.axes(); ++i) {
    if ((*in.min_velocity)[i] == 0) return true;
  }
  return false;
}

template <int N>
void run(Bytes& b, const Options& o, int n) {
  const PathInput<N> in = decode<N>(b, o, n);
  const std::string what = dump(in);
  decoded(what);
  const Validation v = validate(in);
  PathTrajectory<N> path;
  Validation details;
  const Result r = plan_path(in, path, &details);
  if (!v.ok()) {
    check_rejection(v, r, details, "plan_path", what);
    return;
  }
  if (r != Result::Finished) {
    bool explained =
        (r == Result::ErrorPositionUnreachable || r == Result::ErrorInvalidWaypoint) && has_forward_only(in);
    // Beyond the supported range (limits, or segments longer than 1e4) a clear code
    // is the contract (docs/reliability.md).
    if (!explained && (r == Result::ErrorOutOfRange || r == Result::ErrorNoCommonDuration)) {
      for (const AxisLimits& l : check_limits(in)) explained = explained || limits_beyond_range(l);
      for (std::size_t k = 1; k < in.positions.size(); ++k) {
        explained = explained || (in.positions[k] - in.positions[k - 1]).cwiseAbs().maxCoeff() > 1e4;
        explained = explained || segment_duration_bound(in, k - 1) > 1e4;
      }
    }
    if (!explained) finding(std::string("valid path answered with ") + to_string(r) + " (" + describe(details) + ")", what);
    return;
  }
  const std::vector<AxisLimits> lim = check_limits(in);
  double pscale = 0, length = 0;
  for (std::size_t k = 0; k < in.positions.size(); ++k) {
    pscale = std::fmax(pscale, in.positions[k].cwiseAbs().maxCoeff());
    if (k > 0) length += (in.positions[k] - in.positions[k - 1]).norm();
  }
  const double tp = tolerance::scaled(tolerance::kPosition, pscale) + tolerance::kTravelRelative * 4 * length;
  if (!std::isfinite(path.duration()) || path.duration() < 0) finding("duration " + number(path.duration()), what);
  if (path.section_count() < 1) finding("no section", what);
  for (int k = 0; k < path.section_count(); ++k) {
    const Trajectory<N>& sec = path.section(k);
    if (sec.axes() != n) finding("section " + std::to_string(k) + " has " + std::to_string(sec.axes()) + " axes", what);
    if (k > 0 && std::fabs(path.section_start(k) - (path.section_start(k - 1) + path.section(k - 1).duration())) >
                     1e-12 * (1 + path.section_start(k))) {
      finding("section " + std::to_string(k) + " does not start where the previous one ends", what);
    }
    for (int i = 0; i < n; ++i) {
      const Profile& prof = sec.profile(i);
      const AxisLimits& l = lim[static_cast<std::size_t>(i)];
      const std::string where = "section " + std::to_string(k) + " axis " + std::to_string(i) + ": ";
      std::string e = profile_finite(prof);
      if (e.empty()) e = limits_everywhere(prof, l);
      if (e.empty()) {
        // The reference checker: re-integration against the stored end state, at_time.
        AxisProblem ap{prof.start_state(), prof.end_state(), l};
        e = profile_problem(prof, ap);
      }
      if (!e.empty()) finding(where + e, what);
      if (!close(prof.duration(), sec.duration()) && sec.synchronization() != Synchronization::None) {
        finding(where + "lasts " + number(prof.duration()) + ", the section " + number(sec.duration()), what);
      }
      const State& s0 = prof.start_state();
      const double tv = tolerance::scaled(tolerance::kVelocity, std::fmax(l.max_velocity, -l.min_velocity));
      const double ta = tolerance::scaled(tolerance::kAcceleration, std::fmax(l.max_acceleration, -l.min_acceleration));
      const State want = k == 0 ? State{in.positions.front()[i], 0, 0} : path.section(k - 1).profile(i).end_state();
      if (std::fabs(s0.position - want.position) > tp || std::fabs(s0.velocity - want.velocity) > tv ||
          std::fabs(s0.acceleration - want.acceleration) > ta) {
        finding(where + "starts at (" + number(s0.position) + ", " + number(s0.velocity) + ", " +
                    number(s0.acceleration) + "), the previous section ends at (" + number(want.position) + ", " +
                    number(want.velocity) + ", " + number(want.acceleration) + ")",
                what);
      }
      if (k + 1 == path.section_count()) {
        const State& e1 = prof.end_state();
        if (std::fabs(e1.position - in.positions.back()[i]) > tp || std::fabs(e1.velocity) > tv ||
            std::fabs(e1.acceleration) > ta) {
          finding(where + "the path ends at (" + number(e1.position) + ", " + number(e1.velocity) + ", " +
                      number(e1.acceleration) + "), not at the last point at rest",
                  what);
        }
      }
    }
  }
  if (path.duration() > path.duration_stop_at_via() * (1 + 1e-9) + 1e-12) {
    finding("the path lasts " + number(path.duration()) + ", stopping everywhere " + number(path.duration_stop_at_via()),
            what);
  }
  Vector<N> x = in.positions.front(), vel = x, acc = x, jerk = x;
  for (const TransitionReport<N>& t : path.transitions()) {
    const Vector<N>& P = in.positions[static_cast<std::size_t>(t.via)];
    const double span = t.stopped ? 0.0 : t.t_imp;
    // The closest approach of the final path, sampled: 2048 samples over the
    // transition, then the best 8 local minima of those zoomed into, 64 samples a
    // level, until the step is a few ulps. Every value is a distance of the path
    // itself (at_time), so the result can only be too large, never too small.
    // (This used to refine the single best sample once, to span / 2^21: a
    // transition of 3.7e5 s whose closest approach, 4.1e-6 from the via point,
    // lies 0.05 s after its start was sampled every 0.18 s and reported 8.2e-5
    // against a tolerance of 1.4e-5; and a collinear transition that passes
    // 2.8e-6 from its via point early and through it later was refined in the
    // wrong basin. A dense scan of the final path confirmed both approaches.)
    auto dist = [&](double tk) {
      path.at_time(std::clamp(tk, t.start_time, t.start_time + span), x);
      return (x - P).norm();
    };
    constexpr int kCoarse = 2048, kFine = 64, kMinima = 8;
    std::vector<double> coarse(kCoarse + 1);
    double closest = kInf;
    for (int k = 0; k <= kCoarse; ++k) {
      coarse[static_cast<std::size_t>(k)] = dist(t.start_time + span * k / kCoarse);
      closest = std::fmin(closest, coarse[static_cast<std::size_t>(k)]);
    }
    std::vector<int> minima;
    for (int k = 0; k <= kCoarse; ++k) {
      const double d = coarse[static_cast<std::size_t>(k)];
      if ((k == 0 || d <= coarse[static_cast<std::size_t>(k - 1)]) &&
          (k == kCoarse || d <= coarse[static_cast<std::size_t>(k + 1)])) {
        minima.push_back(k);
      }
    }
    const auto by_distance = [&](int i, int j) {
      return coarse[static_cast<std::size_t>(i)] < coarse[static_cast<std::size_t>(j)];
    };
    const std::size_t zoomed = std::min<std::size_t>(minima.size(), kMinima);
    std::partial_sort(minima.begin(), minima.begin() + static_cast<std::ptrdiff_t>(zoomed), minima.end(), by_distance);
    for (std::size_t q = 0; q < zoomed; ++q) {
      const double t_end = t.start_time + span;
      double lo = std::fmax(t.start_time + span * (minima[q] - 1) / kCoarse, t.start_time);
      double hi = std::fmin(t.start_time + span * (minima[q] + 1) / kCoarse, t_end);
      for (int level = 0; level < 16; ++level) {
        double best_d = kInf, best_t = lo;
        for (int k = 0; k <= kFine; ++k) {
          const double tk = lo + (hi - lo) * k / kFine;
          const double d = dist(tk);
          if (d < best_d) best_d = d, best_t = tk;
        }
        closest = std::fmin(closest, best_d);
        const double h = (hi - lo) / kFine;
        if (!(h > 8 * std::numeric_limits<double>::epsilon() * (1 + std::fabs(best_t)))) break;
        lo = std::fmax(best_t - h, t.start_time);
        hi = std::fmin(best_t + h, t_end);
      }
    }
    const std::string where = "via point " + std::to_string(t.via) + ": ";
    if (!std::isfinite(t.corner_deviation)) finding(where + "corner deviation " + number(t.corner_deviation), what);
    if (t.stopped) {
      if (closest > tp) finding(where + "stopped, yet the path passes " + number(closest) + " away", what);
    } else if (t.corner_deviation > in.corner_tolerance * (1 + 1e-9) ||
               closest > in.corner_tolerance * (1 + 1e-6) + tp) {
      finding(where + "deviation reported " + number(t.corner_deviation) + ", sampled " + number(closest) +
                  ", tolerance " + number(in.corner_tolerance),
              what);
    }
  }
  if (in.norm_limits) {
    const NormLimits& nl = *in.norm_limits;
    for (int k = 0; k <= 4096; ++k) {
      const double tk = path.duration() * k / 4096.0;
      path.at_time(tk, x, vel, acc, jerk);
      if (vel.norm() > nl.max_velocity * (1 + 1e-6) || acc.norm() > nl.max_acceleration * (1 + 1e-6) ||
          jerk.norm() > nl.max_jerk * (1 + 1e-6)) {
        finding("norm limits exceeded at t = " + number(tk) + ": |v| " + number(vel.norm()) + ", |a| " +
                    number(acc.norm()) + ", |j| " + number(jerk.norm()),
                what);
      }
    }
  }
}

}  // namespace
}  // namespace softmotion::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softmotion::fuzz;
  Bytes b(data, size);
  const Header h = read_header(b);
  const std::uint8_t mode = h.mode;
  const Options& o = h.options;
  const int n = 1 + (mode >> 1) % 6;  // 1 .. 6 axes
  if ((mode & 0x80) != 0 && n == 3) {
    run<3>(b, o, n);
  } else {
    run<softmotion::Dynamic>(b, o, n);
  }
  return 0;
}
