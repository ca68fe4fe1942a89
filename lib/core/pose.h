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

/// Axis-aligned box; empty when lo > hi on any axis.
struct Aabb {
  Vec3 lo = Vec3::Constant(1e300);
  Vec3 hi = Vec3::Constant(-1e300);
  void extend(const Vec3& p) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  void extend(const Aabb& b) { lo = lo.cwiseMin(b.lo); hi = hi.cwiseMax(b.hi); }
  bool empty() const { return (lo.array() > hi.array()).any(); }
};

}  // namespace anthroplan
