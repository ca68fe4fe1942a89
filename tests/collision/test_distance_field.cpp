// The environment's distance field (collision/environment_geometry.h): its node values are the clamped signed
// distance, and its bounds hold the exact (CGAL) distance, in a scene of overlapping boxes, cylinders and
// spheres (closed-form pieces and Embree pieces side by side).
#include <gtest/gtest.h>

#include <algorithm>

#include "collision/environment_geometry.h"
#include "core/rng.h"
#include "geometry/exact_geometry.h"

namespace anthroplan {
namespace {

Environment mixed_scene(Rng& rng) {
  Environment env;
  for (int i = 0; i < 24; ++i) {
    Pose X = Pose::Identity();
    X.linear() = Eigen::AngleAxisd(rng.uniform(0, 3.1), Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), 1).normalized())
                     .toRotationMatrix();
    X.translation() = Vec3(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(-0.3, 0.3));
    const int kind = i % 3;
    const Shape shape = kind == 0   ? Shape::box(Vec3(rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4)))
                        : kind == 1 ? Shape::cylinder(rng.uniform(0.03, 0.15), rng.uniform(0.1, 0.5))
                                    : Shape::sphere(rng.uniform(0.03, 0.15));
    env.obstacles.push_back({"obstacle" + std::to_string(i), {{shape, X}}});
  }
  return env;
}

/// The exact signed distance to the obstacles' surfaces: negative inside any piece.
double exact_signed_distance(const EnvironmentGeometry& geometry, const Vec3& p) {
  double d = 1e300;
  bool in = false;
  for (const ObstaclePiece& piece : geometry.pieces()) {
    d = std::min(d, piece.exact().surface_distance(p));
    in = in || piece.exact().contains(p);
  }
  return in ? -d : d;
}

TEST(DistanceField, NodeValuesAreTheClampedSignedDistance) {
  Rng rng(11);
  const Environment env = mixed_scene(rng);
  const DistanceFieldSettings settings;
  const EnvironmentGeometry geometry(env, settings);
  const double h = geometry.field_resolution();
  const Vec3 origin = geometry.bounds().lo - Vec3::Constant(settings.margin_m);
  int near = 0, inside = 0;
  for (int i = 0; i < 6000; ++i) {
    const Vec3 p(rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9), rng.uniform(-0.6, 0.6));
    const Eigen::Vector3i index = ((p - origin) / h).array().round().cast<int>();
    const Vec3 node = origin + h * Vec3(index.x(), index.y(), index.z());
    const double expected = std::clamp(geometry.signed_distance(node, settings.cap_m), -settings.cap_m, settings.cap_m);
    near += std::abs(expected) < settings.cap_m;
    inside += expected < 0;
    // The stored value: the clamped distance less a micrometre of slack, rounded down to the field's quantum
    // (cap / 32000: values are stored in 16 bits).
    const double quantum = settings.cap_m / 32000;
    const double stored = geometry.distance_lower_bound(node);
    EXPECT_LE(stored, expected - 1e-6) << "node " << node.transpose();
    EXPECT_GT(stored, expected - 1e-6 - quantum * (1 + 1e-9)) << "node " << node.transpose();
  }
  EXPECT_GT(near, 3000);
  EXPECT_GT(inside, 300);
}

TEST(DistanceField, BoundsHoldTheExactDistance) {
  Rng rng(12);
  const Environment env = mixed_scene(rng);
  const EnvironmentGeometry geometry(env);
  int proved_inside = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 p(rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9), rng.uniform(-0.6, 0.6));
    const double exact = exact_signed_distance(geometry, p);
    EXPECT_LE(geometry.distance_lower_bound(p), exact + 1e-12) << p.transpose();
    const double upper = geometry.distance_upper_bound(p);
    EXPECT_GE(upper, exact - 1e-12) << p.transpose();
    proved_inside += upper < 0;
    const double r = rng.uniform(0, 0.2);
    if (geometry.clear_of(p, r)) {
      EXPECT_GT(exact, r) << p.transpose();
    }
  }
  EXPECT_GT(proved_inside, 100);
}

}  // namespace
}  // namespace anthroplan
