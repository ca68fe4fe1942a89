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

TEST(HullSeparation, BoxesWhoseSimplexFlattensAreNotProvenToOverlap) {
  // The bomb robot's left gripper and its torso (boxes, world frame), 44 um apart: GJK's four points came to
  // lie in one plane, and the sign of the fourth's side of the other three, which is then rounding, passed the
  // tetrahedron test; the fast check said collision where the exact one said free.
  const std::vector<Vec3> gripper{
    {-0.26386412314460778, 0.24047851009194576, 0.6291400400006093},
    {-0.31540007533610082, 0.25268752468939037, 0.60094455110122103},
    {-0.23947755447737723, 0.3578090743679746, 0.63537172960352684},
    {-0.29101350666887033, 0.37001808896541921, 0.60717624070413856},
    {-0.23566182804517033, 0.23742488368608841, 0.57626938730085819},
    {-0.28719778023666342, 0.24963389828353302, 0.54807389840146992},
    {-0.21127525937793984, 0.35475544796211728, 0.58250107690377573},
    {-0.26281121156943288, 0.36696446255956189, 0.55430558800438745}};
  const std::vector<Vec3> torso{
    {-0.48983992471904558, -0.17510494828138751, 0.60999999999999999},
    {-0.23027975631993708, -0.1599881040132729, 0.60999999999999999},
    {-0.51309660820845271, 0.22421838771724101, 0.60999999999999999},
    {-0.25353643980934415, 0.23933523198535561, 0.60999999999999999},
    {-0.48983992471904558, -0.17510494828138751, 1.0800000000000001},
    {-0.23027975631993708, -0.1599881040132729, 1.0800000000000001},
    {-0.51309660820845271, 0.22421838771724101, 1.0800000000000001},
    {-0.25353643980934415, 0.23933523198535561, 1.0800000000000001}};
  EXPECT_NE(hull_relation(gripper, Pose::Identity(), torso, Pose::Identity(), 1e-9), HullRelation::overlap);
  EXPECT_NEAR(hull_distance_lower_bound(gripper, Pose::Identity(), torso, Pose::Identity()), 4.444e-5, 1e-6);
  EXPECT_FALSE(meshes_intersect(convex_hull(gripper), true, convex_hull(torso), true));
}

/// Whether two boxes (half extents, poses) intersect, by the separating axis test (their 15 axes).
bool boxes_intersect(const Vec3& half_a, const Pose& X_WA, const Vec3& half_b, const Pose& X_WB) {
  std::vector<Vec3> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(X_WA.linear().col(i));
    axes.push_back(X_WB.linear().col(i));
    for (int j = 0; j < 3; ++j) {
      const Vec3 c = X_WA.linear().col(i).cross(X_WB.linear().col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  }
  const Vec3 d = X_WB.translation() - X_WA.translation();
  for (const Vec3& n : axes) {
    double r = 0;
    for (int i = 0; i < 3; ++i)
      r += half_a[i] * std::abs(n.dot(X_WA.linear().col(i))) + half_b[i] * std::abs(n.dot(X_WB.linear().col(i)));
    if (std::abs(n.dot(d)) > r) return false;
  }
  return true;
}

TEST(HullSeparation, BoxesWithinAMillimetreOfTouchingAreProvenToOverlapOnlyWhereTheyDo) {
  // Boxes (8 corners each: coplanar faces, where GJK's simplex can flatten), one turned at random and one
  // about the vertical alone, placed along a random direction within 1 mm of touching (the touching distance bisected by the separating axis test):
  // an overlap is proven only where CGAL finds the two intersect, and a plane only where they do not.
  Rng rng(11);
  int overlaps = 0, proven = 0, apart = 0;
  auto corners = [](const Vec3& half) {
    std::vector<Vec3> out;
    for (int i = 0; i < 8; ++i)
      out.emplace_back(i & 1 ? half.x() : -half.x(), i & 2 ? half.y() : -half.y(), i & 4 ? half.z() : -half.z());
    return out;
  };
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec3 half_a(rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.3));
    const Vec3 half_b(rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.3));
    const Pose X_WA = random_pose(rng, 0.0);
    Pose X_WB = Pose::Identity();  // turned about z alone, as a mobile robot's body is: its vertical edges
    X_WB.linear() = Eigen::AngleAxisd(rng.uniform(-M_PI, M_PI), Vec3::UnitZ()).toRotationMatrix();
    const Vec3 dir = random_pose(rng, 0.0).linear().col(0);
    double lo = 0, hi = 2.0;  // intersecting at 0 (both centred at the origin), apart at 2 m
    for (int k = 0; k < 60; ++k) {
      X_WB.translation() = 0.5 * (lo + hi) * dir;
      (boxes_intersect(half_a, X_WA, half_b, X_WB) ? lo : hi) = 0.5 * (lo + hi);
    }
    X_WB.translation() = (lo + rng.uniform(-1e-3, 1e-3)) * dir;
    const std::vector<Vec3> a = corners(half_a), b = corners(half_b);
    const bool intersect = meshes_intersect(convex_hull(posed(a, X_WA)), true, convex_hull(posed(b, X_WB)), true);
    overlaps += intersect;
    const HullRelation r = hull_relation(a, X_WA, b, X_WB, 1e-9);
    if (r == HullRelation::overlap) {
      ++proven;
      ASSERT_TRUE(intersect) << "trial " << trial;
    }
    if (r == HullRelation::apart) {
      ++apart;
      ASSERT_FALSE(intersect) << "trial " << trial;
    }
  }
  EXPECT_GT(overlaps, 1000);
  EXPECT_GT(proven, overlaps / 2) << proven << " of " << overlaps << " overlaps proven";
  EXPECT_GT(apart, (3000 - overlaps) / 2);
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
