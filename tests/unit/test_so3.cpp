// softmotion — pose/so3.hpp and pose/so3_bounds.hpp: exp/log and the double cover,
// the Jacobians against finite differences and against each other, the paper's
// quaternion-rate conversions, and the constants of the angular-limit bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "softmotion/pose/so3.hpp"
#include "softmotion/pose/so3_bounds.hpp"
#include "support/pose_checks.hpp"

namespace softmotion::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d rotation(const Eigen::Vector3d& r) { return so3::exp(r).toRotationMatrix(); }

/// World angular velocity of exp(r(t)) by a central difference of the rotation matrix.
Eigen::Vector3d omega_by_difference(const std::function<Eigen::Vector3d(double)>& r, double t, double h) {
  const Eigen::Matrix3d dR = (rotation(r(t + h)) - rotation(r(t - h))) / (2 * h);
  const Eigen::Matrix3d W = dR * rotation(r(t)).transpose();
  return Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
}

TEST(So3Test, ExpAndLogAreInverseOnTheShortArc) {
  Rng rng(test_seed() + 1000);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d r = random_unit(rng) * rng.uniform(0, kPi * (1 - 1e-9));
    const Eigen::Quaterniond q = so3::exp(r);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_LT((so3::log(q) - r).norm(), 1e-14 * (1 + r.norm())) << format(r);
    // Eigen's AngleAxis agrees.
    const Eigen::Quaterniond e(Eigen::AngleAxisd(r.norm(), r.norm() > 0 ? r.normalized() : Eigen::Vector3d::UnitX()));
    EXPECT_LT((q.coeffs() - e.coeffs()).norm(), 1e-15);
  }
}

TEST(So3Test, LogTakesTheShortArcAndIgnoresTheSign) {
  Rng rng(test_seed() + 1001);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Quaterniond q = random_quaternion(rng);
    const Eigen::Quaterniond m(-q.w(), -q.x(), -q.y(), -q.z());
    const Eigen::Vector3d a = so3::log(q), b = so3::log(m);
    EXPECT_EQ(a, b) << format(q);  // bit for bit: the same motion for q and -q
    EXPECT_LE(a.norm(), kPi * (1 + 1e-15));
    EXPECT_LT(so3::angle_between(so3::exp(a), q), 1e-14);
  }
}

TEST(So3Test, HalfTurnsHaveOneCanonicalRotationVector) {
  // w = 0 exactly: q and -q are both short arcs of length π; log picks one, the same for both.
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d(1, -2, 2) / 3,
                                  Eigen::Vector3d(-1, 1, 0).normalized()};
  for (const Eigen::Vector3d& u : axes) {
    const Eigen::Quaterniond q(0.0, u.x(), u.y(), u.z());
    const Eigen::Quaterniond m(-0.0, -u.x(), -u.y(), -u.z());
    const Eigen::Vector3d a = so3::log(q), b = so3::log(m);
    EXPECT_EQ(a, b);
    EXPECT_NEAR(a.norm(), kPi, 1e-15);
    EXPECT_LT(so3::angle_between(so3::exp(a), q), 1e-15);
  }
  // Just short of and just past π: the short arc changes direction, the angle stays <= π.
  const Eigen::Vector3d u = Eigen::Vector3d(1, 2, 3).normalized();
  for (double eps : {1e-12, 1e-9, 1e-6}) {
    const Eigen::Vector3d below = so3::log(so3::exp((kPi - eps) * u));
    const Eigen::Vector3d above = so3::log(so3::exp((kPi + eps) * u));
    EXPECT_NEAR(below.norm(), kPi - eps, 1e-14);
    EXPECT_NEAR(above.norm(), kPi - eps, 1e-14);
    EXPECT_GT(below.dot(u), 0);
    EXPECT_LT(above.dot(u), 0);
  }
}

TEST(So3Test, TinyAndZeroRotations) {
  EXPECT_EQ(so3::exp(Eigen::Vector3d::Zero()).coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_TRUE(so3::log(Eigen::Quaterniond::Identity()).isZero(0));
  for (double t : {1e-15, 1e-12, 1e-9, 1e-6, 1e-4, 1.0001e-4}) {
    const Eigen::Vector3d r = t * Eigen::Vector3d(2, -1, 2) / 3;
    const Eigen::Quaterniond q = so3::exp(r);
    EXPECT_NEAR(q.norm(), 1.0, 1e-16);
    EXPECT_LT((so3::log(q) - r).norm(), 1e-15 * t) << t;
    EXPECT_NEAR(so3::angle_between(Eigen::Quaterniond::Identity(), q), t, 1e-15 * t) << t;
  }
}

TEST(So3Test, SeriesAndClosedFormsAgreeAcrossTheirThresholds) {
  // Long double closed forms as the reference, away from 0 where they are accurate.
  for (double t = 0.5; t < 12; t += 0.0137) {
    const long double x = t, s = std::sin(x), c = std::cos(x);
    const long double a = (1 - c) / (x * x), b = (x - s) / (x * x * x);
    const long double a_s = (x * s / 2 + c - 1) / (x * x * x * x);
    const long double b_s = (3 * s - x * c - 2 * x) / (2 * x * x * x * x * x);
    const long double a_ss = (x * x * c - 5 * x * s - 8 * c + 8) / (4 * std::pow(x, 6.0L));
    const long double b_ss = (x * x * s + 7 * x * c + 8 * x - 15 * s) / (4 * std::pow(x, 7.0L));
    const so3::JacobianCoefficients k = so3::jacobian_coefficients(t * t);
    EXPECT_NEAR(k.a, static_cast<double>(a), 4e-16) << t;
    EXPECT_NEAR(k.b, static_cast<double>(b), 4e-16) << t;
    EXPECT_NEAR(k.a_s, static_cast<double>(a_s), 2e-16) << t;
    EXPECT_NEAR(k.b_s, static_cast<double>(b_s), 2e-16) << t;
    EXPECT_NEAR(k.a_ss, static_cast<double>(a_ss), 2e-16) << t;
    EXPECT_NEAR(k.b_ss, static_cast<double>(b_ss), 2e-16) << t;
    const long double e = 1 / (x * x) - std::cos(x / 2) / (2 * x * std::sin(x / 2));
    if (t < 5.5) {
      EXPECT_NEAR(so3::inverse_jacobian_coefficient(t * t), static_cast<double>(e), 1e-15) << t;
    }
  }
  // At 0 the series give the Taylor coefficients.
  const so3::JacobianCoefficients z = so3::jacobian_coefficients(0.0);
  EXPECT_DOUBLE_EQ(z.a, 0.5);
  EXPECT_DOUBLE_EQ(z.b, 1.0 / 6);
  EXPECT_DOUBLE_EQ(z.a_s, -1.0 / 24);
  EXPECT_DOUBLE_EQ(z.b_s, -1.0 / 120);
  EXPECT_DOUBLE_EQ(z.a_ss, 1.0 / 360);
  EXPECT_DOUBLE_EQ(z.b_ss, 1.0 / 2520);
  EXPECT_DOUBLE_EQ(so3::inverse_jacobian_coefficient(0.0), 1.0 / 12);
}

TEST(So3Test, JacobianGivesTheAngularVelocityOfExp) {
  Rng rng(test_seed() + 1002);
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d r0 = random_unit(rng) * rng.uniform(0, 3 * kPi), r1 = random_vector(rng, -1, 1);
    auto r = [&](double t) { return Eigen::Vector3d(r0 + t * r1); };
    const Eigen::Vector3d w = so3::angular_velocity(r0, r1);
    EXPECT_LT((w - omega_by_difference(r, 0.0, 1e-6)).norm(), 1e-8) << format(r0);
    // Body frame: Jr = Rᵀ J.
    EXPECT_LT((so3::right_jacobian(r0) * r1 - rotation(r0).transpose() * w).norm(), 1e-14);
  }
}

TEST(So3Test, JacobianHasUnitNormAndItsInverseInvertsIt) {
  Rng rng(test_seed() + 1003);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d r = random_unit(rng) * rng.uniform(0, 20);
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(so3::left_jacobian(r));
    EXPECT_NEAR(svd.singularValues()[0], 1.0, 1e-14) << format(r);
    const double t = r.norm();
    EXPECT_NEAR(svd.singularValues()[2], std::fabs(std::sin(t / 2) / (t / 2)), 1e-14);
    if (t <= kPi) {
      EXPECT_LT((so3::left_jacobian(r) * so3::left_jacobian_inverse(r) - Eigen::Matrix3d::Identity()).norm(), 1e-14);
      EXPECT_LT((so3::right_jacobian(r) * so3::right_jacobian_inverse(r) - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    }
  }
}

TEST(So3Test, AccelerationAndJerkMatchDifferencesOfTheExactRates) {
  Rng rng(test_seed() + 1004);
  for (int k = 0; k < 300; ++k) {
    // A cubic r(t) through every regime: near 0, across the series threshold, past π.
    const double scale = k % 3 == 0 ? 1e-3 : (k % 3 == 1 ? 1.0 : 4.0);
    const Eigen::Vector3d p0 = random_vector(rng, -1, 1) * scale, p1 = random_vector(rng, -1, 1),
                          p2 = random_vector(rng, -1, 1), p3 = random_vector(rng, -1, 1);
    auto r = [&](double t) { return Eigen::Vector3d(p0 + t * (p1 + t * (p2 / 2 + t * p3 / 6))); };
    auto rd = [&](double t) { return Eigen::Vector3d(p1 + t * (p2 + t * p3 / 2)); };
    auto rdd = [&](double t) { return Eigen::Vector3d(p2 + t * p3); };
    const double h = 1e-5;
    const so3::AngularMotion m = so3::angular_motion(r(0), rd(0), rdd(0), p3);
    EXPECT_LT((m.velocity - omega_by_difference(r, 0.0, 1e-6)).norm(), 1e-8);
    const Eigen::Vector3d alpha_fd =
        (so3::angular_velocity(r(h), rd(h)) - so3::angular_velocity(r(-h), rd(-h))) / (2 * h);
    EXPECT_LT((m.acceleration - alpha_fd).norm(), 1e-8) << format(p0);
    const Eigen::Vector3d jerk_fd =
        (so3::angular_acceleration(r(h), rd(h), rdd(h)) - so3::angular_acceleration(r(-h), rd(-h), rdd(-h))) / (2 * h);
    EXPECT_LT((m.jerk - jerk_fd).norm(), 1e-7) << format(p0);
    EXPECT_LT((so3::angular_jerk(r(0), rd(0), rdd(0), p3) - m.jerk).norm(), 1e-15);
    EXPECT_LT((so3::angular_acceleration(r(0), rd(0), rdd(0)) - m.acceleration).norm(), 1e-15);
  }
}

TEST(So3Test, RotationVectorRatesInvertTheAngularRates) {
  Rng rng(test_seed() + 1005);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d r = random_unit(rng) * rng.uniform(0, kPi), x = random_vector(rng, -1, 1),
                          y = random_vector(rng, -1, 1);
    const Eigen::Vector3d w = so3::angular_velocity(r, x), a = so3::angular_acceleration(r, x, y);
    EXPECT_LT((so3::rotation_vector_rate(r, w) - x).norm(), 1e-13) << format(r);
    EXPECT_LT((so3::rotation_vector_acceleration(r, x, a) - y).norm(), 1e-13) << format(r);
  }
  // At the anchor the maps are the identity: ṙ = ω, r̈ = α.
  const Eigen::Vector3d w(0.1, -0.2, 0.3), a(-0.5, 0.4, 0.1);
  EXPECT_EQ(so3::rotation_vector_rate(Eigen::Vector3d::Zero(), w), w);
  EXPECT_LT((so3::rotation_vector_acceleration(Eigen::Vector3d::Zero(), w, a) - a).norm(), 1e-17);
}

TEST(So3Test, PaperQrFormulaAndQuaternionProductAgree) {
  Rng rng(test_seed() + 1006);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Quaterniond q = random_quaternion(rng);
    const Eigen::Vector3d w = random_vector(rng, -1, 1);
    const Eigen::Matrix3d R = q.toRotationMatrix();
    // Q̇ = ½ (0, ω) ⊗ Q = ½ Q ⊗ (0, Ω) with Ω = Rᵀ ω.
    const Eigen::Quaterniond qd = so3::quaternion_derivative(q, w);
    const Eigen::Quaterniond qd_body = so3::quaternion_derivative_body(q, R.transpose() * w);
    EXPECT_LT((qd.coeffs() - qd_body.coeffs()).norm(), 1e-15);
    // The paper's [Ω; 0] = 2 Q_rᵀ Q̇ gives the world-frame ω and 0.
    const Eigen::Vector4d paper = so3::paper_angular_velocity(q, qd);
    EXPECT_LT((paper.head<3>() - w).norm(), 1e-14);
    EXPECT_NEAR(paper[3], 0.0, 1e-15);
    EXPECT_LT((so3::body_angular_velocity_from_derivative(q, qd) - R.transpose() * w).norm(), 1e-14);
    // Q_r is orthogonal for a unit Q (so the conversion is an isometry).
    EXPECT_LT((so3::paper_q_r(q).transpose() * so3::paper_q_r(q) - Eigen::Matrix4d::Identity()).norm(), 1e-14);
  }
}

TEST(So3Test, QuaternionDerivativesMatchFiniteDifferences) {
  Rng rng(test_seed() + 1007);
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d p0 = random_unit(rng) * rng.uniform(0, 3), p1 = random_vector(rng, -1, 1),
                          p2 = random_vector(rng, -1, 1);
    auto r = [&](double t) { return Eigen::Vector3d(p0 + t * (p1 + t * p2 / 2)); };
    auto q = [&](double t) { return so3::exp(r(t)); };
    const double h = 1e-4;
    const Eigen::Vector4d qd_fd = (q(h).coeffs() - q(-h).coeffs()) / (2 * h);
    const Eigen::Vector4d qdd_fd = (q(h).coeffs() - 2 * q(0).coeffs() + q(-h).coeffs()) / (h * h);
    const Eigen::Vector3d w = so3::angular_velocity(p0, p1), a = so3::angular_acceleration(p0, p1, p2);
    EXPECT_LT((so3::quaternion_derivative(q(0), w).coeffs() - qd_fd).norm(), 1e-7);
    const Eigen::Quaterniond qdd = so3::quaternion_second_derivative(q(0), w, a);
    EXPECT_LT((qdd.coeffs() - qdd_fd).norm(), 1e-6);
    EXPECT_LT((so3::angular_acceleration_from_second_derivative(q(0), qdd) - a).norm(), 1e-14);
    Eigen::Quaterniond fd;
    fd.coeffs() = qd_fd;
    EXPECT_LT((so3::angular_velocity_from_derivative(q(0), fd) - w).norm(), 1e-7);
  }
}

TEST(So3Test, BoundConstantsHoldAtRandomStates) {
  // |α - J r̈| <= c1 |ṙ|², |ζ - J r⃛ - C| <= c2 |ṙ||r̈|, |C| <= c3 |ṙ|³, for every angle.
  Rng rng(test_seed() + 1008);
  double worst1 = 0, worst2 = 0, worst3 = 0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3d r = random_unit(rng) * rng.uniform(0, k % 2 ? 4.0 : 40.0);
    const Eigen::Vector3d x = random_unit(rng), y = random_unit(rng);
    const Eigen::Matrix3d J = so3::left_jacobian(r);
    const Eigen::Vector3d h1 = so3::angular_acceleration(r, x, Eigen::Vector3d::Zero());
    const Eigen::Vector3d cubic = so3::angular_jerk(r, x, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    const Eigen::Vector3d bil = so3::angular_jerk(r, x, y, Eigen::Vector3d::Zero()) - cubic;
    worst1 = std::fmax(worst1, h1.norm());
    worst2 = std::fmax(worst2, bil.norm());
    worst3 = std::fmax(worst3, cubic.norm());
    EXPECT_LE((J * x).norm(), 1 + 1e-15);
  }
  EXPECT_LE(worst1, so3::kJacobianRateBound);
  EXPECT_LE(worst2, so3::kJerkBilinearBound);
  EXPECT_LE(worst3, so3::kJerkCubicBound);
  // c1 is reached: at θ = π with ṙ ⊥ r, |(dJ/dt) ṙ| = b θ |ṙ|² = |ṙ|²/π.
  const Eigen::Vector3d h = so3::angular_acceleration(kPi * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                                      Eigen::Vector3d::Zero());
  EXPECT_NEAR(h.norm(), 1 / kPi, 1e-15);
  EXPECT_GT(1 / kPi, 0.999 * so3::kJacobianRateBound);
}

TEST(So3Test, BudgetKeepsTheAngularLimits) {
  for (const double w : {0.01, 0.1, 1.0, 10.0}) {
    for (const double a : {0.01, 0.2, 5.0}) {
      for (const double j : {0.05, 0.6, 50.0}) {
        const RotationVectorBudget b = rotation_vector_budget(w, a, j);
        const AngularBounds bounds = so3::angular_bounds(b.velocity, b.acceleration_cap, b.jerk);
        EXPECT_LE(bounds.max_velocity, w);
        EXPECT_LE(bounds.max_acceleration, a * (1 + 1e-15));
        EXPECT_LE(bounds.max_jerk, j * (1 + 1e-15));
        EXPECT_GE(b.acceleration_target, 0.6 * a);
        EXPECT_LT(b.acceleration_target + so3::kJacobianRateBound * b.velocity * b.velocity, b.acceleration_cap);
        EXPECT_GE(b.jerk, 0.5 * j * (1 - 1e-15));
      }
    }
  }
  // The paper's table: the budget costs little.
  const RotationVectorBudget p = rotation_vector_budget(0.1, 0.2, 0.6);
  EXPECT_EQ(p.velocity, 0.1);
  EXPECT_NEAR(p.acceleration_cap, 0.2 - 0.3184 * 0.01, 1e-15);
  EXPECT_GT(p.jerk, 0.58);
}

}  // namespace
}  // namespace softmotion::testing
