#pragma once
// Scenes for the collision tests: Baxter in MotionBenchMaker scenes, the 48-DOF human in random clutter.
#include <memory>
#include <string>

#include "collision/collision_world.h"
#include "scene/problem.h"
#include "test_support.h"

namespace anthroplan::test {

inline const std::string kMbmEasy = ANTHROPLAN_MBM_DIR "/problems/bookshelf_tall_both_arms_easy_baxter/";
inline const std::string kMbmMedium = ANTHROPLAN_MBM_DIR "/problems/bookshelf_tall_both_arms_medium_baxter/";

inline std::string mbm_scene(const std::string& dir, int n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "scene%04d.yaml", n);
  return dir + buf;
}
inline std::string mbm_request(const std::string& dir, int n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "request%04d.yaml", n);
  return dir + buf;
}

/// A shipped problem (data/problems/NAME.yaml) and its collision world.
struct ShippedProblem {
  Problem problem;
  std::unique_ptr<CollisionWorld> world;
  explicit ShippedProblem(const std::string& name)
      : problem(load_problem(kData + "/problems/" + name + ".yaml")),
        world(std::make_unique<CollisionWorld>(*problem.figure, problem.scene.environment, problem.scene.allowed)) {}
};

inline Problem baxter_problem(const std::string& dir, int n) {
  FigureSource fs;
  fs.urdf_path = kBaxterMbmUrdf;
  fs.srdf_path = kBaxterSrdf;
  return assemble_problem(fs, mbm_scene(dir, n), mbm_request(dir, n));
}

/// `count` random boxes, cylinders and spheres within `radius` of `centre`, seeded.
inline Environment random_clutter(int count, const Vec3& centre, double radius, uint64_t seed) {
  Rng rng(seed);
  Environment env;
  for (int i = 0; i < count; ++i) {
    Obstacle o;
    o.id = "clutter" + std::to_string(i);
    PlacedShape ps;
    const int kind = static_cast<int>(rng.uniform(0, 3));
    if (kind == 0) ps.shape = Shape::box(Vec3(rng.uniform(0.03, 0.4), rng.uniform(0.03, 0.4), rng.uniform(0.03, 0.4)));
    else if (kind == 1) ps.shape = Shape::cylinder(rng.uniform(0.02, 0.15), rng.uniform(0.05, 0.6));
    else ps.shape = Shape::sphere(rng.uniform(0.03, 0.2));
    ps.X_FS = pose_from_xyz_rpy(centre + Vec3(rng.uniform(-radius, radius), rng.uniform(-radius, radius),
                                              rng.uniform(-radius, radius)),
                                Vec3(rng.uniform(-M_PI, M_PI), rng.uniform(-M_PI, M_PI), rng.uniform(-M_PI, M_PI)));
    o.shapes.push_back(ps);
    env.obstacles.push_back(o);
  }
  return env;
}

/// The 48-DOF human on a planar_z base (pelvis near 1 m) in random clutter around it.
struct HumanInClutter {
  std::shared_ptr<const Figure> figure;
  std::unique_ptr<CollisionWorld> world;
  explicit HumanInClutter(uint64_t seed, int obstacles = 40) {
    FigureSource fs;
    fs.urdf_path = kHumanGazeboUrdf;
    fs.base.type = BaseSpec::Type::planar_z;
    fs.base.origin = pose_from_xyz_rpy(Vec3(0, 0, 1.0), Vec3::Zero());
    fs.base.x_lo = -0.3; fs.base.x_hi = 0.3; fs.base.y_lo = -0.3; fs.base.y_hi = 0.3;
    fs.base.z_lo = -0.1; fs.base.z_hi = 0.1;
    figure = std::make_shared<const Figure>(load_figure(fs));
    world = std::make_unique<CollisionWorld>(*figure, random_clutter(obstacles, Vec3(0, 0, 1.0), 1.2, seed));
  }
};

}  // namespace anthroplan::test
