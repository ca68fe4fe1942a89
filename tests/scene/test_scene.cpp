#include <gtest/gtest.h>

#include "collision/collision_fixtures.h"
#include "core/error.h"

namespace anthroplan {
namespace {

using test::TempDir;

TEST(PlanningScene, MotionBenchMakerSceneLoadsWithItsObstaclesAndAllowedMatrix) {
  const PlanningScene s = load_planning_scene(test::mbm_scene(test::kMbmEasy, 1), SceneFrames{});
  ASSERT_EQ(s.environment.obstacles.size(), 15u);
  EXPECT_EQ(s.environment.obstacles[0].id, "Can1");
  ASSERT_EQ(s.environment.obstacles[0].shapes.size(), 1u);
  const PlacedShape& can = s.environment.obstacles[0].shapes[0];
  EXPECT_EQ(can.shape.type, ShapeType::cylinder);
  EXPECT_DOUBLE_EQ(can.shape.length, 0.14);  // dimensions: [height, radius]
  EXPECT_DOUBLE_EQ(can.shape.radius, 0.03);
  EXPECT_NEAR(can.X_FS.translation().x(), 1.309383135219835, 1e-15);
  EXPECT_TRUE(s.allowed.allowed("collision_head_link_1", "collision_head_link_2"));
  EXPECT_TRUE(s.allowed.allowed("torso", "pedestal"));
  EXPECT_FALSE(s.allowed.allowed("left_hand", "right_hand"));
  EXPECT_EQ(s.robot_state.size(), 19u);
}

TEST(MotionRequest, StartAndJointGoal) {
  const MotionRequest r = load_motion_request(test::mbm_request(test::kMbmEasy, 1));
  ASSERT_EQ(r.start.size(), 19u);
  EXPECT_EQ(r.start[1].first, "left_s0");
  ASSERT_EQ(r.goal.size(), 14u);
  EXPECT_EQ(r.goal[0].first, "left_s0");
  EXPECT_NEAR(r.goal[0].second, -1.453073767345553, 1e-15);
}

TEST(PlanningScene, PosesComposeObjectPosePrimitivePoseAndTheRootFrame) {
  TempDir dir;
  const std::string path = dir.file("s.yaml", R"(world:
  collision_objects:
    - id: a
      header: {frame_id: pelvis}
      pose: {position: [1, 0, 0], orientation: [0, 0, 0.7071067811865476, 0.7071067811865476]}
      primitives: [{type: box, dimensions: [0.1, 0.2, 0.3]}]
      primitive_poses: [{position: {x: 1, y: 0, z: 0}}]
    - id: b
      header: {frame_id: world}
      primitives: [{type: sphere, dimensions: [0.5]}]
      primitive_poses: [{position: [0, 0, 2]}]
      meshes: [{vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: [[0, 1, 2]]}]
      mesh_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]
)");
  SceneFrames frames;
  frames.root_link = "pelvis";
  frames.X_W_root = pose_from_xyz_rpy(Vec3(0, 0, 0.9), Vec3::Zero());
  const PlanningScene s = load_planning_scene(path, frames);
  ASSERT_EQ(s.environment.obstacles.size(), 2u);
  // root (0,0,0.9) * object (1,0,0) rotated 90 deg about z * primitive (1,0,0) -> (1, 1, 0.9)
  EXPECT_LT((s.environment.obstacles[0].shapes[0].X_FS.translation() - Vec3(1, 1, 0.9)).norm(), 1e-12);
  ASSERT_EQ(s.environment.obstacles[1].shapes.size(), 2u);
  EXPECT_EQ(s.environment.obstacles[1].shapes[1].shape.type, ShapeType::mesh);
}

void expect_scene_error(const std::string& yaml, const std::string& fragment, int line) {
  TempDir dir;
  const std::string path = dir.file("bad.yaml", yaml);
  try {
    load_planning_scene(path, SceneFrames{});
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), line) << e.what();
  }
}

TEST(PlanningScene, BadScenesNameTheLineAndWhatWasExpected) {
  const std::string head = "world:\n  collision_objects:\n    - id: x\n";
  expect_scene_error(head + "      primitve_poses: []\n", "unknown key 'primitve_poses'", 4);
  expect_scene_error(head + "      primitives: [{type: box, dimensions: [1, -1, 1]}]\n      primitive_poses: [{}]\n",
                     "dimensions must be positive", 4);
  expect_scene_error(head + "      primitives: [{type: box, dimensions: [1, .nan, 1]}]\n      primitive_poses: [{}]\n",
                     "non-finite", 4);
  expect_scene_error(head + "      primitives: [{type: cone, dimensions: [1, 1]}]\n      primitive_poses: [{}]\n",
                     "unsupported primitive type 'cone'", 4);
  expect_scene_error(head + "      primitives: [{type: box, dimensions: [1, 1, 1]}]\n", "without primitive_poses", 4);
  expect_scene_error(head + "      header: {frame_id: elsewhere}\n", "frame_id 'elsewhere'", 4);
  expect_scene_error(head + "      primitives: [{type: sphere, dimensions: [1]}]\n      primitive_poses: [{orientation: [0, 0, 0, 0]}]\n",
                     "zero quaternion", 5);
  expect_scene_error("world:\n  collision_objects:\n    - id: x\n    - id: x\n", "duplicate collision object id", 4);
  expect_scene_error("world: [1, 2\n", "malformed YAML", 2);
  expect_scene_error("wrold: {}\n", "unknown key 'wrold'", 1);
}

TEST(Problem, StartGoalDefaultsAndLimits) {
  TempDir dir;
  const std::string ok = test::kTestData + "/broken/ok/";
  const std::string path = dir.file("p.yaml", "format: anthroplan-problem/1\nname: demo\nfigure: " + ok +
                                                  "arm.urdf\nbase:\n  type: planar\n  limits: {base_x: [-1, 2], base_y: [-1, 1]}\n"
                                                  "start: {j1: 0.1, base_x: 1.5}\ngoal: {j2: -0.5}\n");
  const Problem p = load_problem(path);
  EXPECT_EQ(p.name, "demo");
  ASSERT_EQ(p.figure->dof_count(), 5);
  EXPECT_EQ(p.figure->dof_names()[0], "base_x");
  EXPECT_DOUBLE_EQ(p.start[0], 1.5);
  EXPECT_DOUBLE_EQ(p.start[3], 0.1);
  EXPECT_DOUBLE_EQ(p.goal[3], 0.0);   // not named: 0 clamped into the limits
  EXPECT_DOUBLE_EQ(p.goal[4], -0.5);
  EXPECT_DOUBLE_EQ(p.goal[1], 0.0);
}

}  // namespace
}  // namespace anthroplan
