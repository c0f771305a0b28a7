// softmotion — detail/roots.hpp: real roots in an interval, no complex arithmetic.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "softmotion/detail/roots.hpp"

namespace softmotion::detail {
namespace {

TEST(RootsTest, QuadraticIsCancellationFree) {
  double r[2];
  // x² - 1e8 x + 1 = 0: the small root 1e-8 is lost by the textbook formula.
  ASSERT_EQ(solve_quadratic(1.0, -1e8, 1.0, r), 2);
  EXPECT_NEAR(r[0], 1e-8, 1e-22);
  EXPECT_NEAR(r[1], 1e8, 1e-6);
}

TEST(RootsTest, QuadraticDegenerateCases) {
  double r[2];
  EXPECT_EQ(solve_quadratic(0.0, 2.0, -4.0, r), 1);
  EXPECT_DOUBLE_EQ(r[0], 2.0);
  EXPECT_EQ(solve_quadratic(0.0, 0.0, 1.0, r), 0);
  EXPECT_EQ(solve_quadratic(1.0, 0.0, 1.0, r), 0);
  ASSERT_EQ(solve_quadratic(1.0, -2.0, 1.0, r), 2);  // double root
  EXPECT_DOUBLE_EQ(r[0], 1.0);
  EXPECT_DOUBLE_EQ(r[1], 1.0);
}

TEST(RootsTest, QuarticWithFourKnownRoots) {
  // (x+2)(x-0.5)(x-1)(x-3) = x⁴ - 2.5x³ - 4.5x² + 11.5x - 3... expanded below.
  const double roots[4] = {-2.0, 0.5, 1.0, 3.0};
  double c[5] = {1, 0, 0, 0, 0};
  // Multiply (x - r) in turn.
  int deg = 0;
  for (double x0 : roots) {
    for (int i = deg + 1; i >= 1; --i) c[i] = c[i] - x0 * c[i - 1];
    ++deg;
  }
  double r[4];
  const int m = roots_in_interval(c, 4, -10, 10, r);
  ASSERT_EQ(m, 4);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r[i], roots[i], 1e-12) << i;
  // Restricting the interval keeps only the roots inside it.
  EXPECT_EQ(roots_in_interval(c, 4, 0.0, 2.0, r), 2);
  EXPECT_NEAR(r[0], 0.5, 1e-12);
  EXPECT_NEAR(r[1], 1.0, 1e-12);
}

TEST(RootsTest, DoubleRootAtACriticalPointIsFound) {
  // (x - 1)² (x + 1)(x - 4): touches zero at x = 1 without a sign change.
  double c[5] = {1, 0, 0, 0, 0};
  int deg = 0;
  for (double x0 : {1.0, 1.0, -1.0, 4.0}) {
    for (int i = deg + 1; i >= 1; --i) c[i] = c[i] - x0 * c[i - 1];
    ++deg;
  }
  double r[4];
  const int m = roots_in_interval(c, 4, 0.0, 2.0, r);
  ASSERT_GE(m, 1);
  EXPECT_NEAR(r[0], 1.0, 1e-7);
}

TEST(RootsTest, LeadingZerosLowerTheDegree) {
  const double c[5] = {0, 0, 1, -3, 2};  // x² - 3x + 2
  double r[4];
  ASSERT_EQ(roots_in_interval(c, 4, -5, 5, r), 2);
  EXPECT_DOUBLE_EQ(r[0], 1.0);
  EXPECT_DOUBLE_EQ(r[1], 2.0);
}

TEST(RootsTest, EmptyOrInvertedIntervalHasNoRoots) {
  const double c[3] = {1, 0, -1};
  double r[2];
  EXPECT_EQ(roots_in_interval(c, 2, 2.0, 1.0, r), 0);
  EXPECT_EQ(roots_in_interval(c, 2, 2.0, 3.0, r), 0);
}

// --- The shortcuts of roots_in_interval (Taylor exclusion and monotonicity,
// split at the inflection points, division by an exact root at 0) must answer
// exactly like the reference isolation by critical points. ------------------

// c0 (x - r0)(x - r1)... expanded, with `pairs` factors x² - 2 a x + a² + b² in place
// of two real roots each.
template <int N>
void expand(double c0, const double* real, int n_real, const double (*pairs)[2], int n_pairs, double* c) {
  for (int i = 0; i <= N; ++i) c[i] = i == 0 ? c0 : 0.0;
  int deg = 0;
  for (int k = 0; k < n_real; ++k, ++deg) {
    for (int i = deg + 1; i >= 1; --i) c[i] -= real[k] * c[i - 1];
  }
  for (int k = 0; k < n_pairs; ++k, deg += 2) {
    const double p = -2 * pairs[k][0], q = pairs[k][0] * pairs[k][0] + pairs[k][1] * pairs[k][1];
    for (int i = deg + 2; i >= 2; --i) c[i] += p * c[i - 1] + q * c[i - 2];
    c[1] += p * c[0];
  }
}

template <int N>
void expect_same_as_reference(const double* c, double lo, double hi, long& checked) {
  double r[N + 4], ref[N + 4];  // room to see an overflow of the "at most N" promise
  const int k = roots_in_interval(c, N, lo, hi, r);
  const double X = std::fmax(std::fabs(lo), std::fabs(hi));
  const int kr = roots_impl::isolate_by_critical_points<N>(c, lo, hi, X, ref);
  ASSERT_LE(k, N);
  ASSERT_EQ(k, kr) << "lo " << lo << " hi " << hi << " c " << c[0] << " " << c[1] << " " << c[2] << " " << c[3];
  for (int i = 0; i < k; ++i) {
    // Simple roots agree to their conditioning: both refinements stop where f is
    // rounding noise, a few ulps of magnitude(x), so each lies within
    // noise / |f'| of the root. 1e-13 magnitude / |f'| is the zero test's scale;
    // it matters for clusters such as four roots 0.01 apart, which the
    // coefficients fix only to ~2e-8. A double root is reported at the same
    // critical point by both (the shortcuts leave such cases to the reference);
    // the cap keeps the bound finite there.
    double f, df;
    roots_impl::eval2<N>(c, ref[i], f, df);
    const double conditioning = 1e-13 * roots_impl::magnitude<N>(c, std::fabs(ref[i])) / std::fabs(df);
    const double tolerance = std::fmax(1e-9 * (1 + X), std::fmin(conditioning, 1e-6 * (1 + X)));
    EXPECT_NEAR(r[i], ref[i], tolerance) << i << " of " << k << ", lo " << lo << " hi " << hi;
    EXPECT_GE(r[i], lo);
    EXPECT_LE(r[i], hi);
    if (i > 0) {
      EXPECT_GT(r[i], r[i - 1]);
    }
  }
  ++checked;
}

TEST(RootsTest, ShortcutsAgreeWithTheReferenceIsolation) {
  std::mt19937_64 g(20261212);
  std::uniform_real_distribution<double> u(-3.0, 3.0), unit(0.0, 1.0);
  const double gaps[] = {0.0, 1e-12, 1e-8, 1e-5, 1e-2};
  long checked = 0;
  for (int it = 0; it < 100000 && !::testing::Test::HasFailure(); ++it) {
    // Real roots, some of them (nearly) double, or complex pairs close to the
    // real axis: the tangencies that separate the solver's families.
    double real[4], pairs[2][2];
    const int n_pairs = static_cast<int>(g() % 3);
    const int n_real = 4 - 2 * n_pairs;
    for (int i = 0; i < n_real; ++i) real[i] = i > 0 && g() % 2 ? real[i - 1] + gaps[g() % 5] : u(g);
    for (int i = 0; i < n_pairs; ++i) {
      pairs[i][0] = u(g);
      pairs[i][1] = gaps[1 + g() % 4] + (g() % 2 ? unit(g) : 0.0);
    }
    double c4[5];
    expand<4>(g() % 2 ? 1.0 : -0.37, real, n_real, pairs, n_pairs, c4);
    // Intervals around a root, ending on a root, tiny, or arbitrary.
    const double anchor = n_real > 0 ? real[g() % n_real] : pairs[0][0];
    double lo, hi;
    switch (g() % 4) {
      case 0: lo = anchor - unit(g); hi = anchor + unit(g); break;
      case 1: lo = anchor; hi = anchor + 2 * unit(g); break;
      case 2: lo = anchor - 1e-9 * unit(g); hi = anchor + 1e-9 * unit(g); break;
      default: lo = u(g); hi = lo + 3 * unit(g); break;
    }
    expect_same_as_reference<4>(c4, lo, hi, checked);
    // The cubic derivative, as the solver's profile queries and the isolation itself use it.
    const double c3[4] = {4 * c4[0], 3 * c4[1], 2 * c4[2], c4[3]};
    expect_same_as_reference<3>(c3, lo, hi, checked);
  }
  EXPECT_EQ(checked, 200000);
}

TEST(RootsTest, TangencyWithinTheZeroTestIsReportedOnce) {
  // (x - 1)² (x + 2)(x + 3) lifted by eps: a double root for eps within the zero
  // test (1e-13 of the magnitude), no root for a visible eps.
  double c[5];
  const double real[4] = {1.0, 1.0, -2.0, -3.0};
  expand<4>(1.0, real, 4, nullptr, 0, c);
  double r[4];
  c[4] += 1e-15;
  ASSERT_EQ(roots_in_interval(c, 4, 0.0, 2.0, r), 1);
  EXPECT_NEAR(r[0], 1.0, 1e-7);
  c[4] += 1e-6;
  EXPECT_EQ(roots_in_interval(c, 4, 0.0, 2.0, r), 0);
  // The same tangency at the end of the interval.
  c[4] -= 1e-6;
  ASSERT_EQ(roots_in_interval(c, 4, -0.5, 1.0, r), 1);
  EXPECT_NEAR(r[0], 1.0, 1e-7);
}

TEST(RootsTest, ExactRootAtZeroIsDividedOut) {
  // x (x - 1)(x - 2)(x + 3): the UDU quartic of a rest-to-rest problem has such
  // a root at the start of its interval.
  double c[5];
  const double real[4] = {0.0, 1.0, 2.0, -3.0};
  expand<4>(1.0, real, 4, nullptr, 0, c);
  ASSERT_EQ(c[4], 0.0);
  double r[4];
  ASSERT_EQ(roots_in_interval(c, 4, 0.0, 2.5, r), 3);
  EXPECT_EQ(r[0], 0.0);
  EXPECT_NEAR(r[1], 1.0, 1e-14);
  EXPECT_NEAR(r[2], 2.0, 1e-14);
  ASSERT_EQ(roots_in_interval(c, 4, -4.0, 4.0, r), 4);
  EXPECT_NEAR(r[0], -3.0, 1e-14);
  EXPECT_EQ(r[1], 0.0);
  // A double root at zero is reported once.
  const double twice[4] = {0.0, 0.0, 1.0, -2.0};
  expand<4>(1.0, twice, 4, nullptr, 0, c);
  ASSERT_EQ(roots_in_interval(c, 4, -1.0, 0.5, r), 1);
  EXPECT_EQ(r[0], 0.0);
  // w⁴ - 4 D j² w (rest to rest, D = 2, j = 1.5): w = cbrt(18).
  const double rr[5] = {1.0, 0.0, 0.0, -18.0, 0.0};
  ASSERT_EQ(roots_in_interval(rr, 4, 0.0, 10.0, r), 2);
  EXPECT_EQ(r[0], 0.0);
  EXPECT_NEAR(r[1], std::cbrt(18.0), 1e-14);
}

TEST(RootsTest, RootsAreRefinedToRounding) {
  // Newton approaches a root from one side; its last correction rounds to zero,
  // which must end the refinement at the root (not restart bisection).
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int it = 0; it < 20000; ++it) {
    const double real[4] = {u(g), u(g), u(g), u(g)};
    double c[5];
    expand<4>(1.0, real, 4, nullptr, 0, c);
    double r[4];
    const int k = roots_in_interval(c, 4, -3.5, 3.5, r);
    for (int i = 0; i < k; ++i) {
      double f, df;
      poly_eval2(c, 4, r[i], f, df);
      EXPECT_LE(std::fabs(f), 1e-13 * poly_magnitude(c, 4, r[i]) + 4e-16 * std::fabs(df * r[i])) << r[i];
    }
  }
}

TEST(RootsTest, RootFarFromTheMidpointOfAWideBracket) {
  // The acc0 quartic of a rest-to-rest problem (a_max = A, a_min = -5.4e5, D, j = 1):
  // 0.5 x⁴ - A x³ + 0.5 A² x² - D A on [a_min, -A/2], one root at -2.53e-3. Newton
  // from the midpoint -2.7e5 gains only a quarter of the distance per step there,
  // and its 64 steps stopped at -2.77e-3 (fuzzing; the candidate missed its target
  // by 1.4e-8 against a tolerance of 1e-8).
  const double A = 0.0010485754357005066, D = 3.9029583037697435e-08;
  const double c[5] = {0.5, -A, 0.5 * A * A, 0.0, -D * A};
  double r[4];
  ASSERT_EQ(roots_in_interval(c, 4, -537890.06468543864, -0.00051068536996649253, r), 1);
  double f, df;
  poly_eval2(c, 4, r[0], f, df);
  EXPECT_LE(std::fabs(f), 1e-13 * poly_magnitude(c, 4, r[0]) + 4e-16 * std::fabs(df * r[0])) << r[0];
  EXPECT_NEAR(r[0], -0.0025289118602794159, 1e-15);
  // The same with the root 1e12 times nearer zero than the bracket's far end.
  const double c2[5] = {1.0, 0.0, 0.0, 0.0, -1e-24};  // x⁴ = 1e-24: x = -1e-6
  ASSERT_EQ(roots_in_interval(c2, 4, -1e6, -1e-7, r), 1);
  EXPECT_NEAR(r[0], -1e-6, 1e-20);
}

}  // namespace
}  // namespace softmotion::detail
