#include <gtest/gtest.h>

#include "core/rng.h"
#include "geometry/exact_geometry.h"

namespace anthroplan {
namespace {

TriangleMesh box_at(const Vec3& size, const Vec3& centre) {
  Pose X = Pose::Identity();
  X.translation() = centre;
  return circumscribing_polyhedron(Shape::box(size)).transformed(X);
}

TEST(ExactMesh, SurfacesThatCrossIntersect) {
  const ExactMesh a(box_at(Vec3(1, 1, 1), Vec3::Zero()));
  EXPECT_TRUE(a.closed());
  EXPECT_TRUE(a.intersects(box_at(Vec3(1, 1, 1), Vec3(0.9, 0, 0)), true));
  EXPECT_FALSE(a.intersects(box_at(Vec3(1, 1, 1), Vec3(1.1, 0, 0)), true));
}

TEST(ExactMesh, TouchingCountsAsIntersecting) {
  const ExactMesh a(box_at(Vec3(1, 1, 1), Vec3::Zero()));
  EXPECT_TRUE(a.intersects(box_at(Vec3(1, 1, 1), Vec3(1.0, 0, 0)), true));
}

TEST(ExactMesh, ContainmentEitherWayIsIntersection) {
  const ExactMesh big(box_at(Vec3(2, 2, 2), Vec3::Zero()));
  const TriangleMesh small = box_at(Vec3(0.1, 0.1, 0.1), Vec3(0.2, 0.3, -0.1));
  EXPECT_TRUE(big.intersects(small, true));          // small inside big
  const ExactMesh small_exact(small);
  EXPECT_TRUE(small_exact.intersects(box_at(Vec3(2, 2, 2), Vec3::Zero()), true));  // big around small
  EXPECT_TRUE(meshes_intersect(big.mesh(), true, small, true));
  EXPECT_TRUE(meshes_intersect(small, true, big.mesh(), true));
  EXPECT_FALSE(meshes_intersect(small, true, box_at(Vec3(0.1, 0.1, 0.1), Vec3(1, 1, 1)), true));
}

TEST(ExactMesh, DistanceBetweenBoxesIsTheGap) {
  const ExactMesh a(box_at(Vec3(1, 1, 1), Vec3::Zero()));
  EXPECT_NEAR(a.distance(box_at(Vec3(1, 1, 1), Vec3(1.25, 0, 0)), true), 0.25, 1e-12);
  // Edge to edge: boxes offset diagonally in x and y.
  EXPECT_NEAR(a.distance(box_at(Vec3(1, 1, 1), Vec3(1.3, 1.4, 0)), true), std::hypot(0.3, 0.4), 1e-12);
  EXPECT_EQ(a.distance(box_at(Vec3(1, 1, 1), Vec3(0.5, 0, 0)), true), 0.0);
}

TEST(ExactMesh, ContainsAndSurfaceDistance) {
  const ExactMesh a(box_at(Vec3(1, 1, 1), Vec3::Zero()));
  EXPECT_TRUE(a.contains(Vec3(0.1, 0.2, 0.3)));
  EXPECT_FALSE(a.contains(Vec3(0.6, 0, 0)));
  EXPECT_NEAR(a.surface_distance(Vec3(0.1, 0, 0)), 0.4, 1e-12);
  EXPECT_NEAR(a.surface_distance(Vec3(1.5, 0, 0)), 1.0, 1e-12);
}

TEST(ExactMesh, ContainmentIsTestedForEveryShellOfAMesh) {
  // One closed mesh with two shells; a small box lies wholly inside the second shell only.
  TriangleMesh two = box_at(Vec3(0.1, 0.1, 0.1), Vec3::Zero());
  const TriangleMesh second = box_at(Vec3(0.4, 0.4, 0.4), Vec3(2, 0, 0));
  const int offset = static_cast<int>(two.vertices.size());
  two.vertices.insert(two.vertices.end(), second.vertices.begin(), second.vertices.end());
  for (auto t : second.triangles) two.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  ASSERT_TRUE(two.is_closed());
  EXPECT_EQ(two.components().size(), 2u);
  const TriangleMesh inner = box_at(Vec3(0.05, 0.05, 0.05), Vec3(2.05, 0, 0));
  EXPECT_TRUE(ExactMesh(two).intersects(inner, true));
  EXPECT_TRUE(ExactMesh(inner).intersects(two, true));
  EXPECT_TRUE(meshes_intersect(two, true, inner, true));
  EXPECT_TRUE(meshes_intersect(inner, true, two, true));
}

TEST(TriangleMesh, ADoubleSidedSheetIsClosedButNotConvex) {
  TriangleMesh sheet;
  sheet.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 1}};
  EXPECT_TRUE(sheet.is_closed());
  EXPECT_FALSE(sheet.is_convex());
  EXPECT_TRUE(box_at(Vec3(1, 2, 3), Vec3::Zero()).is_convex());
}

TEST(ExactMesh, OpenMeshHasNoInside) {
  TriangleMesh sheet;
  sheet.vertices = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  const ExactMesh s(sheet);
  EXPECT_FALSE(s.closed());
  EXPECT_TRUE(s.intersects(box_at(Vec3(0.1, 0.1, 0.1), Vec3(0, 0, 0.04)), true));
  EXPECT_FALSE(s.intersects(box_at(Vec3(0.1, 0.1, 0.1), Vec3(0, 0, 0.06)), true));
}

TEST(TriangleMesh, ClosedNeedsEveryEdgeOnceEachWay) {
  TriangleMesh box = box_at(Vec3(1, 1, 1), Vec3::Zero());
  ASSERT_TRUE(box.is_closed());
  TriangleMesh holed = box;
  holed.triangles.pop_back();  // one triangle missing: three edges without their reverse
  EXPECT_FALSE(holed.is_closed());
  TriangleMesh doubled = box;
  doubled.triangles.push_back(box.triangles.front());  // one triangle twice: its edges twice
  EXPECT_FALSE(doubled.is_closed());
  TriangleMesh flipped = box;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);  // one triangle inside out
  EXPECT_FALSE(flipped.is_closed());
  EXPECT_FALSE(TriangleMesh{}.is_closed());
}

/// Every point lies inside or on the hull (each face plane, with rounding slack).
void expect_holds(const TriangleMesh& hull, const std::vector<Vec3>& points) {
  for (const auto& t : hull.triangles) {
    const Vec3 &a = hull.vertices[t[0]], &b = hull.vertices[t[1]], &c = hull.vertices[t[2]];
    const Vec3 n = (b - a).cross(c - a).normalized();
    for (const Vec3& p : points) ASSERT_LE(n.dot(p - a), 1e-12);
  }
}

TEST(ConvexHull, APosedCylinderPrismIsItsOwnHull) {
  // Many coplanar points (two caps, the sides' quads) in a tilted frame: the input on which CGAL 5.5's
  // quickhull read freed memory. The hull is closed, holds every point, and keeps every corner.
  Pose X = Pose::Identity();
  X.linear() = (Eigen::AngleAxisd(-1.5707963, Vec3::UnitY()) * Eigen::AngleAxisd(1.5707963, Vec3::UnitX())).matrix();
  X.translation() = Vec3(0.069, 0, 0.26);
  const TriangleMesh prism = circumscribing_polyhedron(Shape::cylinder(0.06, 0.273)).transformed(X);
  const TriangleMesh hull = convex_hull(prism.vertices);
  EXPECT_TRUE(hull.is_closed());
  EXPECT_TRUE(hull.is_convex());
  expect_holds(hull, prism.vertices);
  const Vec3 axis = X.linear() * Vec3::UnitZ();
  for (const Vec3& v : prism.vertices) {
    const Vec3 off = v - X.translation();
    if ((off - off.dot(axis) * axis).norm() < 0.01) continue;  // a cap's centre: on a face, not a corner
    bool kept = false;
    for (const Vec3& h : hull.vertices) kept = kept || h == v;
    EXPECT_TRUE(kept);
  }
  for (const Vec3& h : hull.vertices) {  // and its vertices are input points
    bool input = false;
    for (const Vec3& v : prism.vertices) input = input || h == v;
    EXPECT_TRUE(input);
  }
}

TEST(ConvexHull, RepeatedAndInteriorPointsAreNotCorners) {
  std::vector<Vec3> points = box_at(Vec3(1, 2, 3), Vec3(0.5, 0, 0)).vertices;
  const std::vector<Vec3> corners = points;
  points.insert(points.end(), corners.begin(), corners.end());
  points.push_back(Vec3(0.5, 0.1, 0.2));
  const TriangleMesh hull = convex_hull(points);
  EXPECT_TRUE(hull.is_closed());
  EXPECT_EQ(hull.vertices.size(), 8u);
  expect_holds(hull, points);
}

TEST(ConvexHull, PointsInOnePlaneHaveNoSolidHull) {
  const std::vector<Vec3> flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 0}};
  EXPECT_TRUE(convex_hull(flat).triangles.empty());
}

TEST(ExactMesh, EveryConvexMeshBoundsASolid) {
  // EnvironmentGeometry takes is_convex() for "closed and convex" without building the exact mesh.
  std::vector<TriangleMesh> meshes = {circumscribing_polyhedron(Shape::box(Vec3(0.1, 0.2, 0.3))),
                                      circumscribing_polyhedron(Shape::cylinder(0.05, 0.4)),
                                      circumscribing_polyhedron(Shape::sphere(0.1))};
  Rng rng(11);
  for (int k = 0; k < 200; ++k) {
    std::vector<Vec3> points;
    const int n = 4 + static_cast<int>(rng.uniform(0, 60));
    for (int i = 0; i < n; ++i) points.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.01, 0.01) + (k % 2 ? 0 : rng.uniform(-1, 1)));
    const TriangleMesh hull = convex_hull(points);
    if (!hull.triangles.empty()) meshes.push_back(hull);
  }
  int convex = 0;
  for (const TriangleMesh& m : meshes) {
    if (!m.is_convex()) continue;
    ++convex;
    EXPECT_TRUE(ExactMesh(m).closed());
  }
  EXPECT_GE(convex, 150);
}

}  // namespace
}  // namespace anthroplan
