// The written-out rigid transforms of core/pose.h against Eigen's general ones.
#include <gtest/gtest.h>

#include <random>

#include "core/pose.h"

namespace anthroplan {
namespace {

Pose random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  return pose_from_xyz_rpy(Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)));
}

TEST(Pose, TransformPointsAgreeWithEigen) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 1000; ++i) {
    const Pose X_AB = random_pose(rng);
    const Vec3 p(u(rng), u(rng), u(rng));
    EXPECT_LT((transform_point(X_AB, p) - X_AB * p).norm(), 1e-12);
    EXPECT_LT((inverse_transform_point(X_AB, p) - X_AB.inverse(Eigen::Isometry) * p).norm(), 1e-12);
    // Into frame B and back.
    EXPECT_LT((transform_point(X_AB, inverse_transform_point(X_AB, p)) - p).norm(), 1e-12);
  }
}

TEST(Pose, RelativePoseIsTheInverseTimesThePose) {
  std::mt19937 rng(11);
  for (int i = 0; i < 1000; ++i) {
    const Pose X_WA = random_pose(rng), X_WB = random_pose(rng);
    const Pose X_AB = relative_pose(X_WA, X_WB);
    EXPECT_LT((X_AB.matrix() - (X_WA.inverse(Eigen::Isometry) * X_WB).matrix()).norm(), 1e-12);
    EXPECT_TRUE(X_AB.matrix().row(3) == Eigen::RowVector4d(0, 0, 0, 1));
  }
}

}  // namespace
}  // namespace anthroplan
