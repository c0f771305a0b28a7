// softmotion — the coordinates a pose trajectory is planned in, and the exact map
// from them to pose, twist, twist rate and twist jerk (docs/math/pose.md §3).
//
// A pose motion is six 1-D profiles c(t) = (π(t), ρ(t)) in a chart fixed at
// planning time:
//   position     p = p_a + B_p π                    (B_p orthonormal)
//   orientation  Q = Q_ref ⊗ exp(r),  r = B_r ρ     (r in the Q_ref frame)
// Linear rates map through B_p alone. The rotation maps through the SO(3)
// Jacobian: ω = R_ref J(r) ṙ, α = R_ref (J r̈ + H[ṙ,ṙ]), and the angular jerk
// likewise (so3::angular_motion) — exact, no finite differences.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "softmotion/pose/pose_types.hpp"
#include "softmotion/pose/so3.hpp"
#include "softmotion/sync/types.hpp"

namespace softmotion {

/// The chart of a pose trajectory (see the file comment).
/// Invariant: both bases orthonormal with determinant +1; reference_rotation is
/// the rotation matrix of the unit quaternion reference_orientation.
struct PoseChart {
  Eigen::Vector3d anchor_position = Eigen::Vector3d::Zero();          ///< [m] p_a, the start position
  Eigen::Matrix3d translation_basis = Eigen::Matrix3d::Identity();    ///< B_p (columns: world directions)
  Eigen::Quaterniond reference_orientation = Eigen::Quaterniond::Identity();  ///< Q_ref, the start orientation
  Eigen::Matrix3d reference_rotation = Eigen::Matrix3d::Identity();   ///< R(Q_ref)
  Eigen::Matrix3d rotation_basis = Eigen::Matrix3d::Identity();       ///< B_r (columns: directions in the Q_ref frame)

  /// The pose at chart coordinates `c` (π = c[0..2], ρ = c[3..5]).
  [[nodiscard]] Pose pose(const Vector<6>& c) const noexcept {
    Pose p;
    p.position = anchor_position + translation_basis * c.head<3>();
    p.orientation = reference_orientation * so3::exp(rotation_basis * c.tail<3>());
    return p;
  }

  /// The full state from chart coordinates and their first three derivatives.
  [[nodiscard]] PoseState state(const Vector<6>& c, const Vector<6>& c_dot, const Vector<6>& c_ddot,
                                const Vector<6>& c_dddot) const noexcept {
    PoseState s;
    s.pose = pose(c);
    s.twist.linear = translation_basis * c_dot.head<3>();
    s.twist_rate.linear = translation_basis * c_ddot.head<3>();
    s.twist_jerk.linear = translation_basis * c_dddot.head<3>();
    const so3::AngularMotion m =
        so3::angular_motion(rotation_basis * c.tail<3>(), rotation_basis * c_dot.tail<3>(),
                            rotation_basis * c_ddot.tail<3>(), rotation_basis * c_dddot.tail<3>());
    s.twist.angular = reference_rotation * m.velocity;
    s.twist_rate.angular = reference_rotation * m.acceleration;
    s.twist_jerk.angular = reference_rotation * m.jerk;
    return s;
  }
};

namespace detail {

/// An orthonormal basis (columns, right-handed) whose first column is the unit vector `e1`.
inline Eigen::Matrix3d basis_from(const Eigen::Vector3d& e1) noexcept {
  Eigen::Matrix3d b;
  b.col(0) = e1;
  b.col(1) = e1.unitOrthogonal();
  b.col(2) = e1.cross(b.col(1));
  return b;
}

}  // namespace detail

}  // namespace softmotion
