// softmotion fuzzing — decoding the fuzzer's bytes into problems (docs/reliability.md §Fuzzing).
//
// Every value is chosen by a selector byte among *edge cases* first and ordinary
// values second: exactly at a limit, one or a few ulps above or below it, zero,
// ±1e-15, the borders of the admissible target set (v ± a²/(2 j) = limit), the
// critical length (the type 1 / type 2 boundary), the ends of the supported range
// (ALGORITHM.md §8), kMaxMagnitude and one ulp beyond, raw bit patterns (NaN,
// ±inf, subnormals). Problems come in units picked per problem (SI, mm, µm, any
// power of ten), so "jerk 1e7 in mm" is as likely as "jerk 1 in m".
//
// Reading past the end yields zeros: a short input is still a complete problem,
// and zero selectors pick the most ordinary choice, so the corpus starts simple.
//
// Every read of the bytes is its own statement (or the initialiser of its own
// declaration), never one of two reads in one expression, here and in every harness:
// C++17 leaves unspecified the order in which function and constructor arguments and
// the operands of `*`, `+`, `-` are evaluated. clang evaluates them left to right,
// g++ evaluates call arguments right to left, so `decade(b, …) * random_sign(b)` or
// `Vec3(b.unit(), b.unit(), b.unit())` could decode one file into two problems: the
// clang-built libFuzzer harness found one, the g++-built replay of
// tests/fuzz/regression/ tested another. The order kept is clang's (left to right),
// the one the corpus and the findings were recorded with. (Braced initialisers, `&&`,
// `?:`, and an assignment's right operand before its left are sequenced by C++17.)
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "softmotion/core/tolerance.hpp"
#include "softmotion/profile/duration_set.hpp"
#include "softmotion/solver/solver.hpp"

namespace softmotion::fuzz {

/// The fuzzer's bytes, read front to back; 0 once exhausted.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) noexcept : data_(data), size_(size) {}

  std::uint8_t u8() noexcept { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint16_t u16() noexcept {
    const unsigned lo = u8();
    const unsigned hi = u8();
    return static_cast<std::uint16_t>(lo | (hi << 8));
  }
  std::uint64_t u64() noexcept {
    std::uint64_t x = 0;
    for (int i = 0; i < 8; ++i) x |= static_cast<std::uint64_t>(u8()) << (8 * i);
    return x;
  }
  /// Any bit pattern: NaN, ±inf, subnormals, 1e308 ...
  double raw() noexcept {
    const std::uint64_t b = u64();
    double x;
    std::memcpy(&x, &b, sizeof x);
    return x;
  }
  /// [0, 1] in 65536 steps (both ends included: 0 and 1 are edge cases too).
  double unit() noexcept { return u16() / 65535.0; }
  /// 0 .. n-1.
  int below(int n) noexcept { return u8() % n; }
  bool flag() noexcept { return (u8() & 1) != 0; }
  [[nodiscard]] bool exhausted() const noexcept { return pos_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// x moved by `ulps` representable doubles (negative: downwards).
inline double ulps(double x, int n) noexcept {
  for (; n > 0; --n) x = std::nextafter(x, kInf);
  for (; n < 0; ++n) x = std::nextafter(x, -kInf);
  return x;
}

/// ±1 to ±4 ulps, or none.
inline double jitter(Bytes& b, double x) noexcept {
  const int k = b.below(9) - 4;
  return ulps(x, k);
}

/// +1 or -1.
inline double random_sign(Bytes& b) noexcept { return b.flag() ? 1 : -1; }

/// 10^(lo + (hi - lo) u).
inline double decade(Bytes& b, double lo, double hi) noexcept { return std::pow(10.0, lo + (hi - lo) * b.unit()); }

/// Unit factor of a problem: SI, mm, µm, km or any power of ten in [1e-3, 1e3].
inline double unit_scale(Bytes& b) noexcept {
  switch (b.below(8)) {
    case 3:
    case 4: return 1e3;  // millimetres: jerks of 1e7 are ordinary
    case 5: return 1e-3;
    case 6: return 1e6;  // micrometres: limits near kMaxMagnitude
    case 7: return std::pow(10.0, std::round(-3 + 6 * b.unit()));
    default: return 1.0;
  }
}

/// What the bytes may produce. `exotic` allows invalid and out-of-range values
/// (NaN, ±inf, zero or negative limits, beyond kMaxMagnitude): the answer must then
/// be a clean error code, never a crash or a NaN.
struct Options {
  bool exotic = false;
};

/// The first byte of every harness input: bit 0 asks for exotic values, the
/// other bits choose the harness's mode.
struct Header {
  std::uint8_t mode = 0;
  Options options;
};
inline Header read_header(Bytes& b) noexcept {
  Header h;
  h.mode = b.u8();
  h.options.exotic = (h.mode & 1) != 0;
  return h;
}

/// Values outside every supported range, valid or not: the solver must answer
/// them with a profile or a clear code.
inline double exotic_value(Bytes& b, double typical) noexcept {
  switch (b.below(16)) {
    case 0: return kNaN;
    case 1: return kInf;
    case 2: return -kInf;
    case 3: return 0.0;
    case 4: return -typical;
    case 5: return tolerance::kMaxMagnitude;
    case 6: return ulps(tolerance::kMaxMagnitude, 1);
    case 7: return -tolerance::kMaxMagnitude;
    case 8: return std::numeric_limits<double>::denorm_min();
    case 9: return 1e-300;
    case 10: return 1e-15;
    case 11: return typical * 1e-9;
    case 12: return typical * 1e9;
    case 13: return 1e300;
    case 14: return -0.0;
    default: return b.raw();
  }
}

/// One positive limit in the problem's units: mostly within a decade of `typical`,
/// often anywhere in the supported range [lo, hi] (ALGORITHM.md §8) or exactly at
/// its ends, sometimes exotic.
inline double limit_value(Bytes& b, const Options& o, double typical, double lo, double hi) noexcept {
  const int k = b.u8();
  if (k < 110) return typical * decade(b, -1, 1);
  if (k < 190) return decade(b, std::log10(lo), std::log10(hi));
  if (k < 200) return typical;
  if (k < 210) return lo;
  if (k < 220) return hi;
  if (k < 230) return jitter(b, typical);
  if (k < 240 || !o.exotic) return typical * decade(b, -3, 3);
  return exotic_value(b, typical);
}

/// Limits of one axis in units `s`: v, a in [1e-3, 1e6] s, j in [1e-3, 1e9] s;
/// symmetric mostly, directional or forward-only (min_velocity = 0) often.
inline AxisLimits limits(Bytes& b, const Options& o, double s) noexcept {
  AxisLimits l;
  l.max_velocity = limit_value(b, o, s, 1e-3 * s, 1e6 * s);
  l.max_acceleration = limit_value(b, o, s, 1e-3 * s, 1e6 * s);
  l.max_jerk = limit_value(b, o, s, 1e-3 * s, 1e9 * s);
  switch (b.below(8)) {
    case 4: l.min_velocity = 0.0; break;  // forward-only axis
    case 5:
    case 6: l.min_velocity = -limit_value(b, o, s, 1e-3 * s, 1e6 * s); break;
    case 7: l.min_velocity = o.exotic ? exotic_value(b, -s) : -jitter(b, l.max_velocity); break;
    default: l.min_velocity = -l.max_velocity; break;
  }
  switch (b.below(6)) {
    case 3:
    case 4: l.min_acceleration = -limit_value(b, o, s, 1e-3 * s, 1e6 * s); break;
    case 5: l.min_acceleration = o.exotic ? exotic_value(b, -s) : -jitter(b, l.max_acceleration); break;
    default: l.min_acceleration = -l.max_acceleration; break;
  }
  return l;
}

inline double safe_sqrt(double x) noexcept { return x > 0 ? std::sqrt(x) : 0.0; }

/// A velocity: at the limits, one ulp either side, zero, ±1e-15, inside, or
/// (`outside`) beyond the limits (start states only; they get a brake pre-profile).
inline double velocity(Bytes& b, const Options& o, const AxisLimits& l, bool outside) noexcept {
  const double hi = l.max_velocity, lo = l.min_velocity;
  switch (b.below(24)) {
    case 0:
    case 1: return 0.0;
    case 2: return hi;
    case 3: return lo;
    case 4: return ulps(hi, -1);
    case 5: return ulps(lo, 1);
    case 6: return ulps(hi, outside ? 1 : -2);
    case 7: return ulps(lo, outside ? -1 : 2);
    case 8: return 1e-15;
    case 9: return -1e-15;
    case 10: return 0.5 * (lo + hi);
    case 11: return hi * 1e-9;
    case 12: return outside ? hi * (1 + 3 * b.unit()) : hi * b.unit();
    case 13: {
      if (!outside) return lo * b.unit();
      const double u1 = b.unit();
      const double u2 = b.unit();
      return lo * (1 + 3 * u1) - hi * u2;
    }
    case 14: return o.exotic ? exotic_value(b, hi) : hi * b.unit();
    case 15: return jitter(b, hi * b.unit());
    default: return lo + (hi - lo) * b.unit();
  }
}

/// An acceleration for a state at velocity v: at the limits (± ulps), zero, ±1e-15,
/// inside, on the *border* where a²/(2 j) equals the distance to a velocity limit
/// (the velocity then just touches the limit: the "doomed" edge for a start state,
/// the reachable / holdable edge for a target), or beyond the limits when `outside`.
inline double acceleration(Bytes& b, const Options& o, const AxisLimits& l, double v, bool outside) noexcept {
  const double hi = l.max_acceleration, lo = l.min_acceleration, j = l.max_jerk;
  const double up_room = safe_sqrt(2 * j * (l.max_velocity - v));   // a > 0 reaches v_max exactly
  const double down_room = safe_sqrt(2 * j * (v - l.min_velocity));  // a < 0 reaches v_min exactly
  switch (b.below(24)) {
    case 0:
    case 1:
    case 2: return 0.0;
    case 3: return hi;
    case 4: return lo;
    case 5: return jitter(b, hi);
    case 6: return jitter(b, lo);
    case 7: return up_room;
    case 8: return -down_room;
    case 9: return -up_room;   // arriving from v_max (target) / heading away (start)
    case 10: return down_room;
    case 11: return jitter(b, up_room);
    case 12: return jitter(b, -down_room);
    case 13: return 1e-15;
    case 14: return -1e-15;
    case 15: return outside ? hi * (1 + 3 * b.unit()) : hi * b.unit();
    case 16: return outside ? lo * (1 + 3 * b.unit()) : lo * b.unit();
    case 17: return o.exotic ? exotic_value(b, hi) : 0.0;
    case 18: return std::fmin(up_room, hi) * b.unit();
    case 19: return -std::fmin(down_room, -lo) * b.unit();
    default: return lo + (hi - lo) * b.unit();
  }
}

/// A position in units s: zero, ordinary, far from the origin (1e4 s, up to kMaxMagnitude).
inline double position(Bytes& b, const Options& o, double s) noexcept {
  switch (b.below(12)) {
    case 0:
    case 1:
    case 2:
    case 3: return 0.0;
    case 4: {
      const double m = s * decade(b, -3, 1);
      return m * random_sign(b);
    }
    case 5: {
      const double m = s * decade(b, 1, 4);
      return m * random_sign(b);
    }
    case 6: return 1e4 * s;
    case 7: {
      const double m = decade(b, 4, 12);
      return m * random_sign(b);
    }
    case 8: return b.flag() ? tolerance::kMaxMagnitude : -tolerance::kMaxMagnitude;
    case 9: return o.exotic ? exotic_value(b, s) : 1e-15;
    default: return s * (2 * b.unit() - 1);
  }
}

/// Target position p0 + D: zero or tiny displacements, ordinary and long ones (up to
/// 1e4 s), the critical length (type boundary) exactly and a few ulps either side.
inline double target_position(Bytes& b, const Options& o, double s, const AxisProblem& p) noexcept {
  const double p0 = p.current.position;
  switch (b.below(16)) {
    case 0: return p0;
    case 1: return p0 + 1e-15;
    case 2: return p0 - 1e-15;
    case 3: return ulps(p0, b.below(9) - 4);
    case 4:
    case 5: {
      double L = 0;
      if (critical_length(p.current, p.target.velocity, p.target.acceleration, p.limits, L) != Result::Finished) L = 0;
      return jitter(b, p0 + L);
    }
    case 6: {
      const double m = s * decade(b, 2, 4);
      return p0 + m * random_sign(b);
    }
    case 7: return p0 + (b.flag() ? 1e4 : -1e4) * s;
    case 8: return position(b, o, s);
    case 9: {
      const double m = s * decade(b, -12, -3);
      return p0 + m * random_sign(b);
    }
    default: {
      const double m = s * decade(b, -3, 1);
      return p0 + m * random_sign(b);
    }
  }
}

/// One whole axis problem. The start state may lie outside the limits (brake),
/// the target is mostly valid (inside, reachable, holdable) and often on its borders.
inline AxisProblem axis_problem(Bytes& b, const Options& o) noexcept {
  const double s = unit_scale(b);
  AxisProblem p;
  p.limits = limits(b, o, s);
  const bool outside = b.below(4) == 0;
  p.current.position = position(b, o, s);
  p.current.velocity = velocity(b, o, p.limits, outside);
  p.current.acceleration = acceleration(b, o, p.limits, p.current.velocity, outside);
  switch (b.below(8)) {
    case 0:
    case 1:
    case 2: break;  // target at rest
    case 3: {
      // The acceleration first, then the velocity exactly on a border of the admissible set.
      const double af = acceleration(b, o, p.limits, 0.0, false);
      const double r = af * af / (2 * p.limits.max_jerk);
      p.target.acceleration = af;
      p.target.velocity = b.flag() ? p.limits.max_velocity - r : p.limits.min_velocity + r;
      break;
    }
    default:
      p.target.velocity = velocity(b, o, p.limits, false);
      p.target.acceleration = acceleration(b, o, p.limits, p.target.velocity, false);
      break;
  }
  p.target.position = target_position(b, o, s, p);
  return p;
}

/// A duration [s] near the feature of `ds` that step 2 finds hardest: t_min and the
/// blocked-interval ends exactly, a few ulps either side, relative offsets of
/// 1e-12 .. 1e-6, the midpoints of blocked intervals, ordinary later durations,
/// over two hours, the longest allowed (kMaxDuration) and beyond, and invalid ones.
inline double duration_near(Bytes& b, const Options& o, const DurationSet& ds) noexcept {
  double edges[1 + 2 * DurationSet::kMaxBlocked];
  int n = 0;
  edges[n++] = ds.t_min;
  for (int i = 0; i < ds.n_blocked; ++i) {
    edges[n++] = ds.blocked[i].lo;
    if (std::isfinite(ds.blocked[i].hi)) edges[n++] = ds.blocked[i].hi;
  }
  const double e = edges[b.below(n)];
  const double sign = b.flag() ? 1 : -1;
  switch (b.below(20)) {
    case 0: return e;
    case 1:
    case 2: return ulps(e, b.below(9) - 4);
    case 3: return e * (1 + sign * decade(b, -12, -6));
    case 4: return e + sign * decade(b, -12, -6);
    case 5:
      if (ds.n_blocked > 0) {
        const Interval& iv = ds.blocked[b.below(ds.n_blocked)];
        return std::isfinite(iv.hi) ? 0.5 * (iv.lo + iv.hi) : 2 * iv.lo + 1;
      }
      return ds.t_min * 1.5;
    case 6: return ds.t_min + 1e4 * b.unit();
    case 7: return 7200.0 + ds.t_min + 3600 * b.unit();  // over two hours
    case 8: return tolerance::kMaxDuration;
    case 9: return ulps(tolerance::kMaxDuration, 1);
    case 10: return o.exotic ? exotic_value(b, ds.t_min) : 0.0;
    case 11: return ds.t_min * b.unit();  // shorter than the optimum
    case 12: return 0.0;
    default: {
      const double u1 = b.unit();
      const double u2 = b.unit();
      return e + (ds.t_min + 1) * 4 * u1 * u2;
    }
  }
}

}  // namespace softmotion::fuzz
