// softmotion — rotation maths on Eigen: exponential and logarithm maps, the
// double cover, the SO(3) Jacobians and their time derivatives, and the paper's
// quaternion-rate conversions (paper §IV-A; docs/math/pose.md §2-4).
//
// Conventions (Eigen's): Hamilton quaternions q = (w, x, y, z), q ⊗ v ⊗ q⁻¹
// rotates v from the tool frame into the world frame. A rotation vector r = θ u
// (angle θ [rad], unit axis u) has exp(r) = (cos θ/2, sin θ/2 u). Angular
// velocities ω are in the world frame unless a name says `body` (Ω = Rᵀω).
//
// For Q(t) = exp(r(t)) the world angular velocity is ω = J(r) ṙ with the left
// Jacobian J(r) = I + a K + b K², K = [r]×, a = (1 - cos θ)/θ², b = (θ - sin θ)/θ³.
// Its time derivatives give α and the angular jerk exactly (no finite
// differences); a, b and their derivatives in s = θ² use series near 0 (the
// closed forms cancel catastrophically there) and closed forms beyond.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace softmotion::so3 {

/// The skew-symmetric matrix [v]× with [v]× x = v × x.
[[nodiscard]] inline Eigen::Matrix3d hat(const Eigen::Vector3d& v) noexcept {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

/// The coefficients of J(r) = I + a K + b K² and their first and second
/// derivatives with respect to s = θ² (docs/derivations/so3_bounds.py).
struct JacobianCoefficients {
  double a = 0.5;         ///< a = (1 - cos θ)/θ² (dimensionless; 1/2 at θ = 0)
  double b = 1.0 / 6.0;   ///< b = (θ - sin θ)/θ³ [1/rad] (1/6 at θ = 0)
  double a_s = 0.0;       ///< da/ds, s = θ² [rad²]
  double b_s = 0.0;       ///< db/ds
  double a_ss = 0.0;      ///< d²a/ds²
  double b_ss = 0.0;      ///< d²b/ds²
};

namespace detail {

/// 1/n! as a double (exact for n <= 22, correctly rounded beyond to a few ulps).
constexpr double inverse_factorial(int n) noexcept {
  double f = 1.0;
  for (int i = 2; i <= n; ++i) f *= static_cast<double>(i);
  return 1.0 / f;
}

/// Number of terms of the series: for s < 4 the first term left out is below 1e-20
/// of the sum's leading term.
inline constexpr int kSeriesTerms = 14;

/// Coefficients of Σ_{k>=d} (-1)^k k(k-1)..(k-d+1) s^(k-d) / (2k+offset)!, the d-th
/// s-derivative of Σ (-1)^k s^k/(2k+offset)!; computed at compile time.
struct SeriesTable {
  double c[kSeriesTerms] = {};
};

constexpr SeriesTable series_table(int offset, int d) noexcept {
  SeriesTable t;
  for (int m = 0; m < kSeriesTerms; ++m) {
    const int k = d + m;
    double c = (k % 2 == 0 ? 1.0 : -1.0) * inverse_factorial(2 * k + offset);
    for (int q = 0; q < d; ++q) c *= static_cast<double>(k - q);
    t.c[m] = c;
  }
  return t;
}

inline constexpr SeriesTable kSeries[2][3] = {{series_table(2, 0), series_table(2, 1), series_table(2, 2)},
                                              {series_table(3, 0), series_table(3, 1), series_table(3, 2)}};

/// Horner evaluation of one table at s.
inline double series(const SeriesTable& t, double s) noexcept {
  double sum = 0.0;
  for (int m = kSeriesTerms - 1; m >= 0; --m) sum = sum * s + t.c[m];
  return sum;
}

/// Below this θ² the series are used (cancellation in the closed forms grows like
/// 1/θ⁴ for the second derivatives); above it the closed forms lose < 1e-15 absolute.
inline constexpr double kSeriesBelow = 4.0;

}  // namespace detail

/// a, b and their s-derivatives at s = θ² >= 0.
[[nodiscard]] inline JacobianCoefficients jacobian_coefficients(double theta2) noexcept {
  JacobianCoefficients c;
  if (theta2 < detail::kSeriesBelow) {
    c.a = detail::series(detail::kSeries[0][0], theta2);
    c.b = detail::series(detail::kSeries[1][0], theta2);
    c.a_s = detail::series(detail::kSeries[0][1], theta2);
    c.b_s = detail::series(detail::kSeries[1][1], theta2);
    c.a_ss = detail::series(detail::kSeries[0][2], theta2);
    c.b_ss = detail::series(detail::kSeries[1][2], theta2);
    return c;
  }
  const double t = std::sqrt(theta2), st = std::sin(t), ct = std::cos(t);
  const double t2 = theta2, t3 = t2 * t, t4 = t2 * t2, t5 = t4 * t, t6 = t4 * t2, t7 = t6 * t;
  const double half = std::sin(0.5 * t);
  c.a = 2.0 * half * half / t2;  // (1 - cos θ)/θ² without cancellation
  c.b = (t - st) / t3;
  c.a_s = (0.5 * t * st + ct - 1.0) / t4;
  c.b_s = (3.0 * st - t * ct - 2.0 * t) / (2.0 * t5);
  c.a_ss = (t2 * ct - 5.0 * t * st - 8.0 * ct + 8.0) / (4.0 * t6);
  c.b_ss = (t2 * st + 7.0 * t * ct + 8.0 * t - 15.0 * st) / (4.0 * t7);
  return c;
}

/// The unit quaternion of rotation vector `r` [rad]: (cos θ/2, sin(θ/2) r/θ).
[[nodiscard]] inline Eigen::Quaterniond exp(const Eigen::Vector3d& r) noexcept {
  const double t2 = r.squaredNorm();
  const double t = std::sqrt(t2);
  // sin(θ/2)/θ, with its series below 1e-4 rad (next term θ⁶/322560 < 1e-27).
  const double k = t < 1e-4 ? 0.5 - t2 / 48.0 + t2 * t2 / 3840.0 : std::sin(0.5 * t) / t;
  return Eigen::Quaterniond(std::cos(0.5 * t), k * r.x(), k * r.y(), k * r.z());
}

/// The representative of {q, -q} used by `log`: w > 0, or, when w = 0 (a half turn),
/// the one whose largest vector component is positive (the first of equal ones).
/// q and -q give the same result bit for bit, so they plan the same motion.
[[nodiscard]] inline Eigen::Quaterniond canonical(const Eigen::Quaterniond& q) noexcept {
  bool flip = q.w() < 0.0;
  if (q.w() == 0.0) {
    int big = 0;
    for (int i = 1; i < 3; ++i) {
      if (std::fabs(q.vec()[i]) > std::fabs(q.vec()[big])) big = i;
    }
    flip = q.vec()[big] < 0.0;
  }
  return flip ? Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z()) : q;
}

/// Rotation vector of `q` on the short arc: |log(q)| <= π, and log(q) == log(-q)
/// (the double cover handled by `canonical`). `q` need not be exactly unit: the
/// angle is 2 atan2(|vec|, w), which ignores the norm.
[[nodiscard]] inline Eigen::Vector3d log(const Eigen::Quaterniond& q) noexcept {
  const Eigen::Quaterniond c = canonical(q);
  const double n = c.vec().norm(), w = c.w();
  if (n < 1e-6 * w) {
    // 2 atan(n/w)/n = (2/w)(1 - x²/3 + x⁴/5), x = n/w < 1e-6 (next term < 1e-36).
    const double x2 = (n / w) * (n / w);
    return (2.0 / w) * (1.0 - x2 / 3.0 + x2 * x2 / 5.0) * c.vec();
  }
  return (2.0 * std::atan2(n, w) / n) * c.vec();
}

/// Geodesic angle [rad] between two orientations, in [0, π] (either sign of either).
[[nodiscard]] inline double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) noexcept {
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::fabs(d.w()));
}

/// Left Jacobian J(r) = I + a K + b K²: ω = J(r) ṙ is the world angular velocity
/// of exp(r(t)). Its singular values are 1 (along r) and sin(θ/2)/(θ/2) <= 1, so
/// |J(r) x| <= |x| for every r (docs/math/pose.md §4).
[[nodiscard]] inline Eigen::Matrix3d left_jacobian(const Eigen::Vector3d& r) noexcept {
  const JacobianCoefficients c = jacobian_coefficients(r.squaredNorm());
  const Eigen::Matrix3d K = hat(r);
  return Eigen::Matrix3d::Identity() + c.a * K + c.b * K * K;
}

/// Right Jacobian J(-r): Ω = Jr(r) ṙ is the body angular velocity of exp(r(t)).
[[nodiscard]] inline Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& r) noexcept {
  return left_jacobian(-r);
}

/// Coefficient e of J(r)⁻¹ = I - K/2 + e K²: e = 1/θ² - cot(θ/2)/(2θ); series
/// (Bernoulli numbers) below θ² = 1. Precondition: |r| < 2π (J is singular at 2π).
[[nodiscard]] inline double inverse_jacobian_coefficient(double theta2) noexcept {
  if (theta2 < 1.0) {
    constexpr double c[] = {1.0 / 12.0,
                            1.0 / 720.0,
                            1.0 / 30240.0,
                            1.0 / 1209600.0,
                            1.0 / 47900160.0,
                            691.0 / 1307674368000.0,
                            1.0 / 74724249600.0,
                            3617.0 / 10670622842880000.0,
                            43867.0 / 5109094217170944000.0,
                            174611.0 / 802857662698291200000.0};
    double sum = 0.0;
    for (int k = 9; k >= 0; --k) sum = sum * theta2 + c[k];
    return sum;
  }
  const double t = std::sqrt(theta2);
  return 1.0 / theta2 - std::cos(0.5 * t) / (2.0 * t * std::sin(0.5 * t));
}

/// J(r)⁻¹ (closed form). Precondition: |r| < 2π; the planner uses it for |r| <= π.
[[nodiscard]] inline Eigen::Matrix3d left_jacobian_inverse(const Eigen::Vector3d& r) noexcept {
  const Eigen::Matrix3d K = hat(r);
  return Eigen::Matrix3d::Identity() - 0.5 * K + inverse_jacobian_coefficient(r.squaredNorm()) * K * K;
}

/// Jr(r)⁻¹ = J(-r)⁻¹.
[[nodiscard]] inline Eigen::Matrix3d right_jacobian_inverse(const Eigen::Vector3d& r) noexcept {
  return left_jacobian_inverse(-r);
}

/// H[x, v] = (dJ/dt)(r, ṙ = x) v, the bilinear term of the angular acceleration
/// and jerk: dJ/dt = a_s ṡ K + a [ṙ]× + b_s ṡ K² + b([ṙ]× K + K [ṙ]×), ṡ = 2 r·ṙ.
[[nodiscard]] inline Eigen::Vector3d jacobian_rate_times(const Eigen::Vector3d& r, const JacobianCoefficients& c,
                                                         const Eigen::Vector3d& x, const Eigen::Vector3d& v) noexcept {
  const double sd = 2.0 * r.dot(x);
  const Eigen::Vector3d rv = r.cross(v);
  return c.a_s * sd * rv + c.a * x.cross(v) + c.b_s * sd * r.cross(rv) + c.b * (x.cross(rv) + r.cross(x.cross(v)));
}

/// ω = J(r) ṙ: world angular velocity [rad/s] of exp(r(t)).
[[nodiscard]] inline Eigen::Vector3d angular_velocity(const Eigen::Vector3d& r, const Eigen::Vector3d& r_dot) noexcept {
  return left_jacobian(r) * r_dot;
}

/// α = dω/dt = J(r) r̈ + (dJ/dt) ṙ [rad/s²].
[[nodiscard]] inline Eigen::Vector3d angular_acceleration(const Eigen::Vector3d& r, const Eigen::Vector3d& r_dot,
                                                          const Eigen::Vector3d& r_ddot) noexcept {
  const JacobianCoefficients c = jacobian_coefficients(r.squaredNorm());
  const Eigen::Matrix3d K = hat(r);
  const Eigen::Matrix3d J = Eigen::Matrix3d::Identity() + c.a * K + c.b * K * K;
  return J * r_ddot + jacobian_rate_times(r, c, r_dot, r_dot);
}

/// World angular velocity, acceleration and jerk of exp(r(t)).
struct AngularMotion {
  Eigen::Vector3d velocity;      ///< ω [rad/s]
  Eigen::Vector3d acceleration;  ///< α [rad/s²]
  Eigen::Vector3d jerk;          ///< dα/dt [rad/s³]
};

/// ω, α and dα/dt of exp(r(t)) from (r, ṙ, r̈, r⃛) with one evaluation of the
/// coefficients (the jerk as in angular_jerk below).
[[nodiscard]] inline AngularMotion angular_motion(const Eigen::Vector3d& r, const Eigen::Vector3d& r_dot,
                                                  const Eigen::Vector3d& r_ddot, const Eigen::Vector3d& r_dddot) noexcept {
  const JacobianCoefficients c = jacobian_coefficients(r.squaredNorm());
  const Eigen::Matrix3d K = hat(r);
  const Eigen::Matrix3d J = Eigen::Matrix3d::Identity() + c.a * K + c.b * K * K;
  const double sd = 2.0 * r.dot(r_dot), n2 = r_dot.squaredNorm();
  const Eigen::Vector3d rx = r.cross(r_dot);
  const Eigen::Vector3d cubic = (c.a_ss * sd * sd + 2.0 * c.a_s * n2) * rx +
                                (c.b_ss * sd * sd + 2.0 * c.b_s * n2) * r.cross(rx) + 2.0 * c.b_s * sd * r_dot.cross(rx);
  AngularMotion m;
  m.velocity = J * r_dot;
  m.acceleration = J * r_ddot + jacobian_rate_times(r, c, r_dot, r_dot);
  m.jerk = J * r_dddot + jacobian_rate_times(r, c, r_ddot, r_dot) + 2.0 * jacobian_rate_times(r, c, r_dot, r_ddot) + cubic;
  return m;
}

/// ζ = dα/dt = J r⃛ + 2 (dJ/dt) r̈ + (d²J/dt²) ṙ [rad/s³], written as
/// J r⃛ + H[r̈, ṙ] + 2 H[ṙ, r̈] + C[ṙ] with C the part of (d²J/dt²) ṙ cubic in ṙ:
/// C = (a_ss ṡ² + 2 a_s|ṙ|²) r×ṙ + (b_ss ṡ² + 2 b_s|ṙ|²) r×(r×ṙ) + 2 b_s ṡ ṙ×(r×ṙ).
[[nodiscard]] inline Eigen::Vector3d angular_jerk(const Eigen::Vector3d& r, const Eigen::Vector3d& r_dot,
                                                  const Eigen::Vector3d& r_ddot, const Eigen::Vector3d& r_dddot) noexcept {
  return angular_motion(r, r_dot, r_ddot, r_dddot).jerk;
}

/// ṙ = J(r)⁻¹ ω: the rotation-vector rate that gives world angular velocity ω at r
/// (|r| < 2π).
[[nodiscard]] inline Eigen::Vector3d rotation_vector_rate(const Eigen::Vector3d& r, const Eigen::Vector3d& omega) noexcept {
  return left_jacobian_inverse(r) * omega;
}

/// r̈ = J(r)⁻¹ (α - (dJ/dt) ṙ): the rotation-vector acceleration that gives world
/// angular acceleration α at (r, ṙ) (|r| < 2π).
[[nodiscard]] inline Eigen::Vector3d rotation_vector_acceleration(const Eigen::Vector3d& r, const Eigen::Vector3d& r_dot,
                                                                  const Eigen::Vector3d& alpha) noexcept {
  const JacobianCoefficients c = jacobian_coefficients(r.squaredNorm());
  return left_jacobian_inverse(r) * (alpha - jacobian_rate_times(r, c, r_dot, r_dot));
}

/// A pure quaternion (0, v).
[[nodiscard]] inline Eigen::Quaterniond pure(const Eigen::Vector3d& v) noexcept {
  return Eigen::Quaterniond(0.0, v.x(), v.y(), v.z());
}

/// Q̇ = ½ Q ⊗ (0, Ω) with Ω the body angular velocity (paper §IV-B).
[[nodiscard]] inline Eigen::Quaterniond quaternion_derivative_body(const Eigen::Quaterniond& q,
                                                                   const Eigen::Vector3d& omega_body) noexcept {
  const Eigen::Quaterniond p = q * pure(omega_body);
  return Eigen::Quaterniond(0.5 * p.w(), 0.5 * p.x(), 0.5 * p.y(), 0.5 * p.z());
}

/// Q̇ = ½ (0, ω) ⊗ Q with ω the world angular velocity (= ½ Q ⊗ (0, Rᵀω)).
[[nodiscard]] inline Eigen::Quaterniond quaternion_derivative(const Eigen::Quaterniond& q,
                                                              const Eigen::Vector3d& omega) noexcept {
  const Eigen::Quaterniond p = pure(omega) * q;
  return Eigen::Quaterniond(0.5 * p.w(), 0.5 * p.x(), 0.5 * p.y(), 0.5 * p.z());
}

/// The paper's 4×4 matrix Q_r (§IV-A) of Q = (n, [i j k]), acting on quaternions
/// stored as (i, j, k, n) — Eigen's coeffs() order.
[[nodiscard]] inline Eigen::Matrix4d paper_q_r(const Eigen::Quaterniond& q) noexcept {
  const double n = q.w(), i = q.x(), j = q.y(), k = q.z();
  Eigen::Matrix4d m;
  m << n, k, -j, i,  //
      -k, n, i, j,   //
      j, -i, n, k,   //
      -i, -j, -k, n;
  return m;
}

/// The paper's [Ω; 0] = 2 Q_rᵀ Q̇ (§IV-A). With Hamilton quaternions (Eigen's) the
/// vector it gives is the angular velocity in the world (reference) frame,
/// ω = 2 vec(Q̇ ⊗ Q*), and the fourth entry is 2 Q·Q̇ = 0 for a unit Q. `q_dot`
/// is stored like any quaternion (coeffs() = (i, j, k, n)).
[[nodiscard]] inline Eigen::Vector4d paper_angular_velocity(const Eigen::Quaterniond& q,
                                                            const Eigen::Quaterniond& q_dot) noexcept {
  return 2.0 * paper_q_r(q).transpose() * q_dot.coeffs();
}

/// World angular velocity from (Q, Q̇): 2 vec(Q̇ ⊗ Q*) (the paper's formula).
[[nodiscard]] inline Eigen::Vector3d angular_velocity_from_derivative(const Eigen::Quaterniond& q,
                                                                     const Eigen::Quaterniond& q_dot) noexcept {
  return paper_angular_velocity(q, q_dot).head<3>();
}

/// Body angular velocity from (Q, Q̇): 2 vec(Q* ⊗ Q̇) (inverse of quaternion_derivative_body).
[[nodiscard]] inline Eigen::Vector3d body_angular_velocity_from_derivative(const Eigen::Quaterniond& q,
                                                                          const Eigen::Quaterniond& q_dot) noexcept {
  return 2.0 * (q.conjugate() * q_dot).vec();
}

/// Q̈ = ½ (0, α) ⊗ Q - ¼ |ω|² Q (world ω, α): the derivative of ½ (0, ω) ⊗ Q, using
/// (0, ω) ⊗ (0, ω) = -|ω|².
[[nodiscard]] inline Eigen::Quaterniond quaternion_second_derivative(const Eigen::Quaterniond& q,
                                                                     const Eigen::Vector3d& omega,
                                                                     const Eigen::Vector3d& alpha) noexcept {
  const Eigen::Quaterniond p = pure(alpha) * q;
  const double k = -0.25 * omega.squaredNorm();
  return Eigen::Quaterniond(0.5 * p.w() + k * q.w(), 0.5 * p.x() + k * q.x(), 0.5 * p.y() + k * q.y(),
                            0.5 * p.z() + k * q.z());
}

/// World angular acceleration from (Q, Q̈): α = 2 vec(Q̈ ⊗ Q*) (the term Q̇ ⊗ Q̇* is real).
[[nodiscard]] inline Eigen::Vector3d angular_acceleration_from_second_derivative(const Eigen::Quaterniond& q,
                                                                                const Eigen::Quaterniond& q_ddot) noexcept {
  return 2.0 * (q_ddot * q.conjugate()).vec();
}

}  // namespace softmotion::so3
