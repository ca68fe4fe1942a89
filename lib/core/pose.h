#pragma once
/// Rigid transforms and small geometric vocabulary. Frames are named in variables: X_AB is the pose of frame
/// B in frame A; p_AQ is point Q in frame A. Lengths in metres, angles in radians.
#include <Eigen/Geometry>

namespace anthroplan {

using Pose = Eigen::Isometry3d;
using Vec3 = Eigen::Vector3d;

/// URDF convention: R = Rz(yaw) * Ry(pitch) * Rx(roll).
inline Eigen::Matrix3d rotation_from_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

inline Pose pose_from_xyz_rpy(const Vec3& xyz, const Vec3& rpy) {
  Pose X = Pose::Identity();
  X.linear() = rotation_from_rpy(rpy.x(), rpy.y(), rpy.z());
  X.translation() = xyz;
  return X;
}

/// X_AB * p_B, written out so that it inlines (Eigen's Transform * vector does not, in hot loops). The
/// 4 x 4 matrix is column-major: columns 0-2 the rotation, column 3 the translation.
[[gnu::always_inline]] inline Vec3 transform_point(const Pose& X_AB, const Vec3& p_B) {
  const double* m = X_AB.matrix().data();
  const double x = p_B.x(), y = p_B.y(), z = p_B.z();
  return Vec3(m[0] * x + m[4] * y + m[8] * z + m[12], m[1] * x + m[5] * y + m[9] * z + m[13],
              m[2] * x + m[6] * y + m[10] * z + m[14]);
}

/// X_AB^-1 * p_A: a point of frame A in frame B, without forming the inverse (the rotation transposed).
[[gnu::always_inline]] inline Vec3 inverse_transform_point(const Pose& X_AB, const Vec3& p_A) {
  const double* m = X_AB.matrix().data();
  const double x = p_A.x() - m[12], y = p_A.y() - m[13], z = p_A.z() - m[14];
  return Vec3(m[0] * x + m[1] * y + m[2] * z, m[4] * x + m[5] * y + m[6] * z, m[8] * x + m[9] * y + m[10] * z);
}

/// X_AB = X_WA^-1 * X_WB for rigid transforms, written out (transpose, no general inverse): entry (i, j) of
/// the rotation is column i of R_WA dotted with column j of R_WB.
[[gnu::always_inline]] inline Pose relative_pose(const Pose& X_WA, const Pose& X_WB) {
  const double* a = X_WA.matrix().data();
  const double* b = X_WB.matrix().data();
  Pose X_AB;
  double* m = X_AB.matrix().data();
  const double d[3] = {b[12] - a[12], b[13] - a[13], b[14] - a[14]};
  for (int i = 0; i < 3; ++i) {
    const double* ai = a + 4 * i;
    for (int j = 0; j < 3; ++j) {
      const double* bj = b + 4 * j;
      m[4 * j + i] = ai[0] * bj[0] + ai[1] * bj[1] + ai[2] * bj[2];
    }
    m[12 + i] = ai[0] * d[0] + ai[1] * d[1] + ai[2] * d[2];
    m[4 * i + 3] = 0.0;
  }
  m[15] = 1.0;
  return X_AB;
}

/// Axis-aligned box; empty when lo > hi on any axis.
struct Aabb {
  Vec3 lo = Vec3::Constant(1e300);
  Vec3 hi = Vec3::Constant(-1e300);
  void extend(const Vec3& p) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  void extend(const Aabb& b) { lo = lo.cwiseMin(b.lo); hi = hi.cwiseMax(b.hi); }
  bool empty() const { return (lo.array() > hi.array()).any(); }
};

}  // namespace anthroplan
