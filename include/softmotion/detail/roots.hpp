// softmotion — real roots of low-degree polynomials (internal, not API).
//
// ALGORITHM.md §4.2: we never compute complex roots. Quadratics use the
// cancellation-free formula; higher degrees isolate the real roots inside a
// caller-given interval [lo, hi] with the roots of the derivative (recursively)
// and then refine each bracketed root with safeguarded Newton/bisection.
// Coefficients are stored highest degree first: c[0] x^n + ... + c[n].
//
// The solver calls roots_in_interval a few times per solve, and three calls in
// four have no root in the interval. So before isolating, cheap tests decide
// most calls: a Taylor bound that proves the absence of roots or the
// monotonicity of f, and for degrees 3 and 4 a split at the inflection points
// (roots_impl::isolate). Each test only answers when the full isolation
// provably gives the same roots; otherwise the full isolation runs.
#pragma once

#include <cmath>

namespace softmotion::detail {

/// Horner evaluation of a degree-n polynomial (c[0] is the leading coefficient).
[[nodiscard]] inline double poly_eval(const double* c, int n, double x) noexcept {
  double r = c[0];
  for (int i = 1; i <= n; ++i) r = r * x + c[i];
  return r;
}

/// Value and first derivative by Horner.
inline void poly_eval2(const double* c, int n, double x, double& f, double& df) noexcept {
  f = c[0];
  df = 0.0;
  for (int i = 1; i <= n; ++i) {
    df = df * x + f;
    f = f * x + c[i];
  }
}

/// Sum of |c_i| |x|^(n-i): the scale against which a value of the polynomial is "zero".
[[nodiscard]] inline double poly_magnitude(const double* c, int n, double x) noexcept {
  const double ax = std::fabs(x);
  double r = std::fabs(c[0]);
  for (int i = 1; i <= n; ++i) r = r * ax + std::fabs(c[i]);
  return r;
}

/// Real roots of a x² + b x + c (a may be 0). Writes up to 2 roots in ascending
/// order, returns their number. A slightly negative discriminant within rounding
/// of the coefficients is treated as a double root.
inline int solve_quadratic(double a, double b, double c, double* r) noexcept {
  if (a == 0.0) {
    if (b == 0.0) return 0;
    r[0] = -c / b;
    return 1;
  }
  double disc = b * b - 4.0 * a * c;
  const double disc_scale = b * b + std::fabs(4.0 * a * c);
  if (disc < 0.0) {
    if (disc < -1e-14 * disc_scale) return 0;
    disc = 0.0;
  }
  const double sq = std::sqrt(disc);
  const double q = -0.5 * (b + (b >= 0.0 ? sq : -sq));
  if (q == 0.0) {  // b == 0 and c == 0
    r[0] = 0.0;
    r[1] = 0.0;
    return 2;
  }
  double x1 = q / a;
  double x2 = c / q;
  if (x1 > x2) {
    const double t = x1;
    x1 = x2;
    x2 = t;
  }
  r[0] = x1;
  r[1] = x2;
  return 2;
}

namespace roots_impl {

// The degree is a template parameter so that every Horner loop unrolls (loop
// overhead was a large part of the cost at these degrees).

template <int N>
[[nodiscard]] inline double eval(const double* c, double x) noexcept {
  double r = c[0];
  for (int i = 1; i <= N; ++i) r = r * x + c[i];
  return r;
}

template <int N>
inline void eval2(const double* c, double x, double& f, double& df) noexcept {
  f = c[0];
  df = 0.0;
  for (int i = 1; i <= N; ++i) {
    df = df * x + f;
    f = f * x + c[i];
  }
}

// poly_magnitude at |x| = ax >= 0. Nondecreasing in ax, also in floating point
// (every operation has nonnegative operands), so magnitude(X) bounds it on |x| <= X.
template <int N>
[[nodiscard]] inline double magnitude(const double* c, double ax) noexcept {
  double r = std::fabs(c[0]);
  for (int i = 1; i <= N; ++i) r = r * ax + std::fabs(c[i]);
  return r;
}

// f and f' at x, and the bracket [lo, hi] (f(lo) = flo) narrowed to the side x is
// on; true when x is a root.
template <int N>
inline bool evaluate_and_narrow(const double* c, double x, double& lo, double& hi, double& flo, double& f,
                                double& df) noexcept {
  eval2<N>(c, x, f, df);
  if (f == 0.0) return true;
  if ((f < 0.0) == (flo < 0.0)) {
    lo = x;
    flo = f;
  } else {
    hi = x;
  }
  return false;
}

// The continuation of refine() after kNewtonSteps Newton steps without convergence.
// Newton approaches a root from one side and only steps out of the bracket near
// it, so far from every root of f it keeps inside and converges linearly: where
// the leading term dominates, each step removes 1/N of the distance (3/4 remains
// for a quartic), and 64 steps cover only a factor 1e8. The acceleration searches
// span [a_min, a_max] with limits 5e8 apart (a_min = -5.4e5 against a root at
// -2.5e-3, a_max = 1e-3: fuzzing), where those 64 steps ended 10 % short of the
// root and the candidate missed its target. Here a Newton step must at least
// halve the one before it (the safeguard of Numerical Recipes' rtsafe), else the
// bracket is bisected, which takes at most ~2100 halvings for any double bracket.
template <int N>
[[nodiscard]] double refine_slow(const double* c, double lo, double hi, double flo, double x) noexcept {
  double last_step = hi - lo;
  for (int it = 0; it < 2200; ++it) {
    double f, df;
    if (evaluate_and_narrow<N>(c, x, lo, hi, flo, f, df)) return x;
    if (hi - lo <= 4e-16 * std::fabs(x) + 1e-300) return x;
    double next = (df != 0.0) ? x - f / df : 0.5 * (lo + hi);
    if (std::fabs(next - x) <= 4e-16 * std::fabs(x)) return next >= lo && next <= hi ? next : x;
    if (!(next > lo && next < hi) || !(std::fabs(next - x) <= 0.5 * last_step)) next = 0.5 * (lo + hi);
    if (next == x) return x;  // the bracket holds no double between its ends
    last_step = std::fabs(next - x);
    x = next;
  }
  return x;
}

// Root in [lo, hi] of a polynomial monotone there, f(lo) = flo and f(hi) of
// opposite signs: Newton from x, safeguarded by bisection of the bracket (and by
// refine_slow when Newton has not converged after kNewtonSteps steps).
inline constexpr int kNewtonSteps = 64;
template <int N>
[[nodiscard]] inline double refine(const double* c, double lo, double hi, double flo, double x) noexcept {
  for (int it = 0; it < kNewtonSteps; ++it) {
    double f, df;
    if (evaluate_and_narrow<N>(c, x, lo, hi, flo, f, df)) return x;
    double next = (df != 0.0) ? x - f / df : 0.5 * (lo + hi);
    // Converged: the Newton correction is below the rounding of x. Tested before
    // the safeguard because x has usually just become a bracket end (Newton
    // approaches a root from one side), so a correction that rounds away would
    // look like leaving the bracket and restart bisection from the far end —
    // which is what a quarter of all refinements used to do, for 30 more steps.
    if (std::fabs(next - x) <= 4e-16 * std::fabs(x)) return next >= lo && next <= hi ? next : x;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = std::fabs(next - x);
    x = next;
    if (step <= 4e-16 * std::fabs(x) || hi - lo <= 4e-16 * std::fabs(x) + 1e-300) return x;
  }
  return refine_slow<N>(c, lo, hi, flo, x);
}

template <int N>
int isolate(const double* c, double lo, double hi, double* r) noexcept;

template <>
inline int isolate<1>(const double* c, double lo, double hi, double* r) noexcept {
  const double x = -c[1] / c[0];
  if (x >= lo && x <= hi) {
    r[0] = x;
    return 1;
  }
  return 0;
}

template <>
inline int isolate<2>(const double* c, double lo, double hi, double* r) noexcept {
  double q[2];
  const int m = solve_quadratic(c[0], c[1], c[2], q);
  int k = 0;
  for (int i = 0; i < m; ++i) {
    if (q[i] >= lo && q[i] <= hi && (k == 0 || q[i] != r[k - 1])) r[k++] = q[i];
  }
  return k;
}

// The reference isolation on the pieces pts[0..np-1] = lo, the critical points
// inside, hi, on each of which f is monotone: one bracketed root per sign change.
// Its zero test |f(x)| <= 1e-13 magnitude(x) reports double roots (at critical
// points) and tangencies (at hi); X = max(|lo|, |hi|).
template <int N>
int roots_on_monotone_pieces(const double* c, const double* pts, int np, double X, double* r) noexcept {
  // magnitude(X) bounds magnitude(x), so the exact one is needed only when f(x) is that small.
  const double zero_bound = 1e-13 * magnitude<N>(c, X);
  auto is_zero = [&](double fx, double x) {
    return std::fabs(fx) <= zero_bound && std::fabs(fx) <= 1e-13 * magnitude<N>(c, std::fabs(x));
  };
  double fp[N + 1];
  fp[0] = eval<N>(c, pts[0]);
  int k = 0;
  for (int i = 0; i + 1 < np; ++i) {
    const double a = pts[i];
    const double b = pts[i + 1];
    const double fa = fp[i];
    const double fb = fp[i + 1] = eval<N>(c, b);
    if (fa == 0.0 || (i > 0 && is_zero(fa, a))) {
      // Root (possibly a double root) at the piece start.
      if (k == 0 || r[k - 1] != a) r[k++] = a;
      continue;
    }
    if ((fa < 0.0) != (fb < 0.0) || fb == 0.0) {
      if (fb == 0.0) {
        if (i + 2 == np) r[k++] = b;  // the interval end; interior ends are caught as next piece start
        continue;
      }
      r[k++] = refine<N>(c, a, b, fa, 0.5 * (a + b));
    }
  }
  // A root touching zero exactly at hi from a critical point is covered above; a
  // near-zero value at hi that did not change sign is a tangency at the boundary.
  // At most one root per piece was reported; the tangency would make N + 1 when
  // rounding noise around a (nearly) quadruple root puts a root in every piece,
  // more than the caller has room for.
  const double hi = pts[np - 1], fb = fp[np - 1];
  if (k < N && fb != 0.0 && is_zero(fb, hi) && (k == 0 || r[k - 1] != hi)) {
    if ((fp[np - 2] < 0.0) == (fb < 0.0)) r[k++] = hi;
  }
  return k;
}

template <int N>
int isolate_by_critical_points(const double* c, double lo, double hi, double X, double* r) noexcept {
  double pts[N + 1];
  int np = 0;
  pts[np++] = lo;
  double d[N];
  for (int i = 0; i < N; ++i) d[i] = c[i] * static_cast<double>(N - i);
  double crit[N];
  const int nc = isolate<N - 1>(d, lo, hi, crit);
  for (int i = 0; i < nc; ++i) {
    if (crit[i] > lo && crit[i] < hi) pts[np++] = crit[i];
  }
  pts[np++] = hi;
  return roots_on_monotone_pieces<N>(c, pts, np, X, r);
}

// The roots on a piece [a, b] where g = s f is convex, positive at both ends and
// has its minimum inside (slopes da < 0 < db), when the end tangents do not
// settle it. g' is increasing on [a, b] and changes sign there, so the critical
// point is the one root of f' in the piece; Newton starts from the root of the
// secant of g'. Beyond the margin on either side, g at the minimum settles the
// piece as the reference would (its critical point differs from this one by
// rounding, where g is flat); within it only the reference's zero test can, and
// this returns -1. Out of line: one quartic isolation in 500 of the general
// bench file gets here, and inlined it measured 1-2 % slower on that file's mean.
template <int N>
__attribute__((noinline)) int roots_around_minimum(const double* c, double a, double b, double s, double fa,
                                                   double fb, double dfa, double dfb, double margin,
                                                   double* r) noexcept {
  const double d[4] = {N * c[0], (N - 1) * c[1], (N - 2) * c[2], N == 4 ? c[3] : 0.0};  // f', degree N - 1
  const double da = s * dfa, db = s * dfb;
  const double xm = refine<N - 1>(d, a, b, dfa, a + (b - a) * (da / (da - db)));
  const double fm = eval<N>(c, xm);
  const double gm = s * fm;
  if (gm > margin) return 0;
  if (!(gm < -margin)) return -1;
  // Two roots, one on each side of the minimum; Newton from the end where g > 0
  // stays on that side of the root (g lies above its tangents).
  double xl = a - fa / dfa, xr = b - fb / dfb;
  if (!(xl > a && xl < xm)) xl = 0.5 * (a + xm);
  if (!(xr > xm && xr < b)) xr = 0.5 * (xm + b);
  r[0] = refine<N>(c, a, xm, fa, xl);
  r[1] = refine<N>(c, xm, b, fm, xr);
  return 2;
}

// Degrees 3 and 4 have closed-form inflection points. On a piece where g = ±f
// is convex, f has at most one critical point and two roots, and the values and
// slopes at the piece ends usually settle the roots without locating that
// critical point. Every decision keeps a margin of 1e-12 magnitude(X) from
// zero, ten times the zero test of the reference isolation and far above the
// rounding of these values: when f is that far from zero at every critical point
// and at hi, the reference reports exactly the sign changes, and so does this.
// Returns -1 (nothing decided) when an end value is within the margin or a
// piece would need its critical point located.
template <int N>
int isolate_by_convexity(const double* c, double lo, double hi, double M, double* r) noexcept {
  static_assert(N == 3 || N == 4, "inflection points in closed form");
  double pts[4];
  int np = 0;
  pts[np++] = lo;
  double q[2];
  // f'' = 12 c0 x² + 6 c1 x + 2 c2 (quartic) or 6 c0 x + 2 c1 (cubic).
  int nq = 1;
  if constexpr (N == 4) {
    nq = solve_quadratic(12 * c[0], 6 * c[1], 2 * c[2], q);
  } else {
    q[0] = -c[1] / (3 * c[0]);
  }
  for (int i = 0; i < nq; ++i) {
    if (q[i] > lo && q[i] < hi && q[i] != pts[np - 1]) pts[np++] = q[i];
  }
  pts[np++] = hi;
  const double margin = 1e-12 * M;
  double f[4], df[4];
  for (int i = 0; i < np; ++i) {
    eval2<N>(c, pts[i], f[i], df[i]);
    if (!(std::fabs(f[i]) > margin)) return -1;
  }
  int k = 0;
  for (int i = 0; i + 1 < np; ++i) {
    const double a = pts[i], b = pts[i + 1], m = 0.5 * (a + b);
    const double curv = N == 4 ? (12 * c[0] * m + 6 * c[1]) * m + 2 * c[2] : 6 * c[0] * m + 2 * c[1];
    const double s = curv >= 0 ? 1.0 : -1.0;  // g = s f is convex on [a, b]
    const double ga = s * f[i], gb = s * f[i + 1];
    if ((ga < 0) != (gb < 0)) {
      // One sign change, one root; a critical point inside would be the minimum
      // of g, below the negative end value, so no near-zero either. Newton from
      // the end where g > 0 stays on that side of the root (g lies above its
      // tangents), so its first step from there is a safe start.
      const double x = ga > 0 ? a : b, fx = ga > 0 ? f[i] : f[i + 1], dfx = ga > 0 ? df[i] : df[i + 1];
      double x0 = x - fx / dfx;
      if (!(x0 > a && x0 < b)) x0 = m;
      r[k++] = refine<N>(c, a, b, f[i], x0);
      continue;
    }
    if (ga < 0) continue;  // negative at both ends: g <= max(ga, gb) < -margin on [a, b]
    // Positive at both ends: no root when g is monotone, or when the end
    // tangents, which g lies above, cross above the margin.
    const double da = s * df[i], db = s * df[i + 1];
    if (da >= 0 || db <= 0) continue;
    const double lower = (ga * db - da * gb + da * db * (b - a)) / (db - da);
    if (lower > margin) continue;
    const int found = roots_around_minimum<N>(c, a, b, s, f[i], f[i + 1], df[i], df[i + 1], margin, r + k);
    if (found < 0) return -1;
    k += found;
  }
  return k;
}

template <int N>
int isolate(const double* c, double lo, double hi, double* r) noexcept {
  if (c[N] == 0.0 && lo <= 0.0 && hi >= 0.0) {
    // x = 0 is an exact root: divide it out (f = x g, g = c[0..N-1]) and isolate
    // the rest. Rest-to-rest problems (K = 0) put such a root at the end of the
    // UDU search interval, where it would defeat every shortcut below.
    double rg[N];
    const int kg = isolate<N - 1>(c, lo, hi, rg);
    int k = 0, i = 0;
    while (i < kg && rg[i] < 0.0) r[k++] = rg[i++];
    r[k++] = 0.0;
    while (i < kg && rg[i] == 0.0) ++i;
    while (i < kg) r[k++] = rg[i++];
    return k;
  }
  // Taylor expansion at the midpoint m: for |x - m| <= h,
  // |f(x) - f(m)| <= sum_k |f^(k)(m)/k!| h^k. When |f(m)| exceeds that bound by
  // 2e-13 magnitude(X), twice the zero test plus room for the rounding of the
  // bound (whose terms sum to about magnitude(X)), f has no value the reference
  // could report, so there is no root. The same bound on f' proves that f is
  // monotone: no critical points to isolate.
  const double alo = std::fabs(lo), ahi = std::fabs(hi);
  const double X = alo > ahi ? alo : ahi;
  const double mid = 0.5 * (lo + hi);
  const double h = hi - mid > mid - lo ? hi - mid : mid - lo;
  double t[N + 1];  // t[k] = f^(k)(mid) / k!, by repeated synthetic division
  for (int i = 0; i <= N; ++i) t[N - i] = c[i];
  for (int i = 0; i < N; ++i) {
    for (int k = N - 1; k >= i; --k) t[k] += mid * t[k + 1];
  }
  const double M = magnitude<N>(c, X);
  double b0 = 0;
  for (int k = N; k >= 1; --k) b0 = (b0 + std::fabs(t[k])) * h;
  if (std::fabs(t[0]) > b0 + 2e-13 * M) return 0;
  double b1 = 0, md = 0;  // bound on |f'(x) - f'(m)|, magnitude of f' at X
  for (int k = N; k >= 2; --k) b1 = (b1 + k * std::fabs(t[k])) * h;
  for (int i = 0; i < N; ++i) md = md * X + (N - i) * std::fabs(c[i]);
  if (std::fabs(t[1]) > b1 + 2e-13 * md) {
    const double pts[2] = {lo, hi};
    return roots_on_monotone_pieces<N>(c, pts, 2, X, r);
  }
  if constexpr (N == 3 || N == 4) {
    const int k = isolate_by_convexity<N>(c, lo, hi, M, r);
    if (k >= 0) return k;
  }
  return isolate_by_critical_points<N>(c, lo, hi, X, r);
}

}  // namespace roots_impl

/// Root of a polynomial on [lo, hi] where it is monotone and f(lo), f(hi) have
/// opposite signs (or one is zero): safeguarded Newton with bisection fallback.
[[nodiscard]] inline double refine_bracketed_root(const double* c, int n, double lo, double hi, double flo) noexcept {
  const double x = 0.5 * (lo + hi);
  switch (n) {
    case 1: return roots_impl::refine<1>(c, lo, hi, flo, x);
    case 2: return roots_impl::refine<2>(c, lo, hi, flo, x);
    case 3: return roots_impl::refine<3>(c, lo, hi, flo, x);
    case 4: return roots_impl::refine<4>(c, lo, hi, flo, x);
    case 5: return roots_impl::refine<5>(c, lo, hi, flo, x);
    default: return roots_impl::refine<6>(c, lo, hi, flo, x);
  }
}

/// Real roots of the degree-n polynomial c (n <= 6) inside [lo, hi], ascending.
/// Double roots (the polynomial touches zero at a critical point) are reported
/// once. Returns the number written to r (at most n).
inline int roots_in_interval(const double* c, int n, double lo, double hi, double* r) noexcept {
  if (!(lo <= hi)) return 0;
  // Strip leading zeros so the degree is honest.
  while (n > 0 && c[0] == 0.0) {
    ++c;
    --n;
  }
  switch (n) {
    case 1: return roots_impl::isolate<1>(c, lo, hi, r);
    case 2: return roots_impl::isolate<2>(c, lo, hi, r);
    case 3: return roots_impl::isolate<3>(c, lo, hi, r);
    case 4: return roots_impl::isolate<4>(c, lo, hi, r);
    case 5: return roots_impl::isolate<5>(c, lo, hi, r);
    case 6: return roots_impl::isolate<6>(c, lo, hi, r);
    default: return 0;
  }
}

}  // namespace softmotion::detail
