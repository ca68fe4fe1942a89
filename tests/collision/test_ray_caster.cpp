// Rays against meshes (collision/ray_caster.h): distances, normals and items against closed-form answers.
#include <gtest/gtest.h>

#include <random>

#include "collision/ray_caster.h"

namespace anthroplan {
namespace {

TEST(RayCaster, HitsABoxAtTheDistanceOfItsFaceFromManyRandomOrigins) {
  // Item 0: nothing; item 1: a 1 x 2 x 3 box centred at (2, 0, 0).
  const Shape box = Shape::box(Vec3(1, 2, 3));
  const TriangleMesh mesh = surface_mesh({PlacedShape{box, Pose(Eigen::Translation3d(2, 0, 0))}});
  const RayCaster rays({TriangleMesh{}, mesh});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.45, 0.45);
  for (int i = 0; i < 500; ++i) {
    // From x = -1 towards +x, through the face x = 1.5 at a random point of it.
    const Vec3 target(1.5, 2 * u(rng), 3 * u(rng));
    const Vec3 origin(-1, u(rng), u(rng));
    const Vec3 dir = (target - origin).normalized();
    const RayCaster::Hit h = rays.cast(origin, dir, 0.0, 1e30);
    ASSERT_TRUE(h.hit);
    EXPECT_EQ(h.item, 1);
    EXPECT_NEAR(h.distance, (target - origin).norm(), 1e-5);
    EXPECT_NEAR(h.normal.x(), -1.0, 1e-6);
    EXPECT_TRUE(rays.occluded(origin, dir, 0.0, 1e30));
    EXPECT_FALSE(rays.occluded(origin, dir, 0.0, h.distance - 1e-3));  // stops short of the face
  }
  EXPECT_FALSE(rays.cast(Vec3(-1, 0, 0), Vec3(-1, 0, 0), 0.0, 1e30).hit);  // facing away
  // From inside the box: the far face, its normal facing the origin.
  const RayCaster::Hit inside = rays.cast(Vec3(2, 0, 0), Vec3(0, 0, 1), 0.0, 1e30);
  ASSERT_TRUE(inside.hit);
  EXPECT_NEAR(inside.distance, 1.5, 1e-6);
  EXPECT_NEAR(inside.normal.z(), -1.0, 1e-6);
}

}  // namespace
}  // namespace anthroplan
