// Separating planes between convex hulls (collision/hull_separation.h) and per-piece distances, against
// the exact CGAL answers.
#include <gtest/gtest.h>

#include "collision/environment_geometry.h"
#include "collision/hull_separation.h"
#include "core/rng.h"
#include "geometry/exact_geometry.h"

namespace anthroplan {
namespace {

Pose random_pose(Rng& rng, double spread_m) {
  const Eigen::Quaterniond q(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  Pose X = Pose::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = Vec3(rng.uniform(-spread_m, spread_m), rng.uniform(-spread_m, spread_m), rng.uniform(-spread_m, spread_m));
  return X;
}

/// 6 to 40 points in a box of random proportions (a link's hull vertices, in its body frame).
std::vector<Vec3> random_points(Rng& rng) {
  const Vec3 half(rng.uniform(0.01, 0.2), rng.uniform(0.01, 0.2), rng.uniform(0.01, 0.2));
  std::vector<Vec3> p(6 + static_cast<int>(rng.uniform() * 35));
  for (auto& v : p) v = Vec3(rng.uniform(-1, 1) * half.x(), rng.uniform(-1, 1) * half.y(), rng.uniform(-1, 1) * half.z());
  return p;
}

std::vector<Vec3> posed(const std::vector<Vec3>& p, const Pose& X) {
  std::vector<Vec3> out;
  for (const Vec3& v : p) out.push_back(transform_point(X, v));
  return out;
}

TEST(HullSeparation, ProvesNearlyEveryGapOverAMillimetreAndOverlapAndNeverWrongly) {
  Rng rng(3);
  int apart_proven = 0, apart_exact = 0, wide_gaps = 0, wide_missed = 0, touching = 0, overlap_proven = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const std::vector<Vec3> a = random_points(rng), b = random_points(rng);
    const Pose X_WA = random_pose(rng, 0.25), X_WB = random_pose(rng, 0.25);
    const TriangleMesh hull_a = convex_hull(posed(a, X_WA)), hull_b = convex_hull(posed(b, X_WB));
    const bool intersect = meshes_intersect(hull_a, true, hull_b, true);
    const double gap = intersect ? 0.0 : ExactMesh(hull_a).distance(hull_b, true);
    Vec3 n = Vec3::Zero();
    const bool apart = hulls_apart(a, X_WA, b, X_WB, 1e-9, &n);
    const HullRelation relation = hull_relation(a, X_WA, b, X_WB, 1e-9);
    EXPECT_EQ(relation == HullRelation::apart, apart);
    if (relation == HullRelation::overlap) {
      ASSERT_TRUE(intersect) << "trial " << trial;
      ++overlap_proven;
    }
    touching += intersect;
    apart_exact += !intersect;
    apart_proven += apart;
    if (apart) {
      ASSERT_FALSE(intersect) << "trial " << trial;
      // The direction returned separates the posed points themselves.
      double min_a = 1e300, max_b = -1e300;
      for (const Vec3& p : hull_a.vertices) min_a = std::min(min_a, n.dot(p));
      for (const Vec3& p : hull_b.vertices) max_b = std::max(max_b, n.dot(p));
      EXPECT_GT(min_a, max_b) << "trial " << trial;
      // Given as the first guess, the direction proves the same pair again.
      Vec3 again = n;
      EXPECT_TRUE(hulls_apart(a, X_WA, b, X_WB, 1e-9, &again));
    }
    if (gap > 1e-3) {
      ++wide_gaps;
      wide_missed += !apart;
    }
  }
  EXPECT_GT(touching, 300);
  EXPECT_GT(wide_gaps, 1000);
  EXPECT_LE(wide_missed, wide_gaps / 1000) << wide_missed << " of " << wide_gaps << " gaps over 1 mm not proven";
  EXPECT_GE(apart_proven, apart_exact * 99 / 100);
  EXPECT_GE(overlap_proven, touching * 9 / 10) << overlap_proven << " of " << touching << " overlaps proven";
}

TEST(HullSeparation, AMarginWiderThanTheGapIsNotProven) {
  // Two unit cubes' corners, 5 cm apart along x.
  std::vector<Vec3> cube;
  for (int i = 0; i < 8; ++i) cube.emplace_back(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
  Pose X_WB = Pose::Identity();
  X_WB.translation() = Vec3(1.05, 0, 0);
  EXPECT_TRUE(hulls_apart(cube, Pose::Identity(), cube, X_WB, 0.04));
  EXPECT_FALSE(hulls_apart(cube, Pose::Identity(), cube, X_WB, 0.06));
  X_WB.translation() = Vec3(1.0, 0, 0);  // faces touch
  EXPECT_FALSE(hulls_apart(cube, Pose::Identity(), cube, X_WB, 1e-9));
  EXPECT_NE(hull_relation(cube, Pose::Identity(), cube, X_WB, 1e-9), HullRelation::overlap);
  X_WB.translation() = Vec3(0.3, 0.2, 0);  // overlap
  EXPECT_FALSE(hulls_apart(cube, Pose::Identity(), cube, X_WB, 1e-9));
  EXPECT_EQ(hull_relation(cube, Pose::Identity(), cube, X_WB, 1e-9), HullRelation::overlap);
}

}  // namespace
}  // namespace anthroplan

namespace anthroplan {
namespace {

TEST(PieceSignedDistance, MatchesTheExactSurfaceDistanceAndTheInsideTest) {
  // A rotated box and a rotated cylinder (closed form), and a sphere (a mesh: every triangle).
  Environment env;
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  env.obstacles.push_back({"box", {{Shape::box(Vec3(0.4, 0.2, 0.3)), X}}});
  X.translation() = Vec3(0.8, 0, 0);
  env.obstacles.push_back({"cylinder", {{Shape::cylinder(0.1, 0.5), X}}});
  X.translation() = Vec3(0, 0.8, 0);
  env.obstacles.push_back({"sphere", {{Shape::sphere(0.15), X}}});
  const EnvironmentGeometry geometry(env);
  Rng rng(4);
  int inside = 0;
  for (int i = 0; i < 6000; ++i) {
    // Half the points anywhere, half near the cylinder (its sides, edges and ends: closed form too).
    const Vec3 p = i % 2 ? Vec3(rng.uniform(-0.5, 1.2), rng.uniform(-0.5, 1.2), rng.uniform(-0.5, 0.5))
                         : Vec3(0.8, 0, 0) + X.linear() * Vec3(rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15),
                                                               rng.uniform(-0.3, 0.3));
    for (int k = 0; k < static_cast<int>(geometry.pieces().size()); ++k) {
      const ObstaclePiece& piece = geometry.pieces()[k];
      Vec3 closest;
      const double d = geometry.piece_signed_distance(k, p, &closest);
      const bool in = piece.exact().contains(p);
      inside += in;
      EXPECT_EQ(d < 0, in) << "piece " << k << " point " << p.transpose();
      EXPECT_NEAR(std::abs(d), piece.exact().surface_distance(p), 1e-9);
      EXPECT_NEAR((closest - p).norm(), std::abs(d), 1e-9);
    }
  }
  EXPECT_GT(inside, 700);
}

}  // namespace
}  // namespace anthroplan
