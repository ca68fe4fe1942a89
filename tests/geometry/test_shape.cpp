#include <gtest/gtest.h>

#include "core/rng.h"
#include "geometry/shape.h"

namespace anthroplan {
namespace {

/// Distance from the centre to the nearest face plane, and the largest vertex radius.
std::pair<double, double> inscribed_and_circumscribed(const TriangleMesh& m) {
  double inner = 1e300, outer = 0;
  for (const auto& t : m.triangles) {
    const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
    inner = std::min(inner, n.dot(m.vertices[t[0]]));
  }
  for (const auto& v : m.vertices) outer = std::max(outer, v.norm());
  return {inner, outer};
}

TEST(CircumscribingPolyhedron, IsClosedForEveryPrimitive) {
  EXPECT_TRUE(circumscribing_polyhedron(Shape::box(Vec3(0.1, 0.2, 0.3))).is_closed());
  EXPECT_TRUE(circumscribing_polyhedron(Shape::cylinder(0.05, 0.4)).is_closed());
  EXPECT_TRUE(circumscribing_polyhedron(Shape::sphere(0.1)).is_closed());
}

TEST(CircumscribingPolyhedron, SphereContainsTheSphereAndExceedsItByAtMostTwoPercent) {
  const auto [inner, outer] = inscribed_and_circumscribed(circumscribing_polyhedron(Shape::sphere(0.2)));
  EXPECT_GE(inner, 0.2);  // every face plane outside the sphere: outward normals, positive offsets
  EXPECT_LE(outer, 0.2 * 1.02);
}

TEST(CircumscribingPolyhedron, CylinderContainsTheCylinder) {
  const double r = 0.05, l = 0.4;
  const TriangleMesh m = circumscribing_polyhedron(Shape::cylinder(r, l));
  // Every point of the real cylinder's surface is on the inner side of every face plane.
  Rng rng(3);
  for (int i = 0; i < 2000; ++i) {
    const double a = rng.uniform(0, 2 * M_PI), z = rng.uniform(-l / 2, l / 2);
    const Vec3 p(r * std::cos(a), r * std::sin(a), z);
    for (const auto& t : m.triangles) {
      const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
      ASSERT_LE(n.dot(p - m.vertices[t[0]]), 1e-12);
    }
  }
  double outer = 0;
  for (const auto& v : m.vertices) outer = std::max(outer, std::hypot(v.x(), v.y()));
  EXPECT_LE(outer, r * 1.005);
}

TEST(ClosestPointOnTriangle, MatchesBruteForceSampling) {
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Vec3 b(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Vec3 c(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Vec3 p(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
    const double d = (closest_point_on_triangle(p, a, b, c) - p).norm();
    double best = 1e300;
    for (int i = 0; i <= 60; ++i)
      for (int j = 0; i + j <= 60; ++j) best = std::min(best, (a + (b - a) * (i / 60.0) + (c - a) * (j / 60.0) - p).norm());
    EXPECT_LE(d, best + 1e-12);
    EXPECT_GE(d, best - 0.05);
  }
}

}  // namespace
}  // namespace anthroplan
