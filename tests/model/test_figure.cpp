#include <gtest/gtest.h>

#include "core/error.h"
#include "model/tiny_arm.h"
#include "model/urdf_loader.h"
#include "test_support.h"

namespace anthroplan {
namespace {

using test::TempDir;

Figure load(const std::string& urdf, const std::string& srdf = "", BaseSpec base = {}) {
  FigureSource s;
  s.urdf_path = urdf;
  s.srdf_path = srdf;
  s.base = base;
  return load_figure(s);
}

TEST(LoadFigure, BaxterHasFourteenJointsAndFortyTwoLinksWithGeometry) {
  const Figure f = load(test::kBaxterUrdf, test::kBaxterSrdf);
  EXPECT_EQ(f.dof_count(), 14);
  EXPECT_EQ(f.links().size(), 49u);
  EXPECT_EQ(f.links_with_geometry(), 42);
  // 450 SRDF pairs, of which 338 name two links of this URDF (the rest name sensor links it lacks).
  EXPECT_EQ(f.srdf_disabled_count(), 338);
  // Depth-first, children in document order: the URDF lists the right arm first.
  EXPECT_EQ(f.dof_names().front(), "right_s0");
  EXPECT_EQ(f.find_dof("left_w2"), 13);
  for (int i = 0; i < f.dof_count(); ++i) EXPECT_EQ(f.joints()[f.dof_joint(i)].type, JointType::revolute);
  const Figure mbm = load(test::kBaxterMbmUrdf, test::kBaxterSrdf);
  EXPECT_EQ(mbm.dof_count(), 14);
  EXPECT_EQ(mbm.links_with_geometry(), 42);
}

TEST(LoadFigure, HumanGazeboHasFortyEightRevoluteJoints) {
  const Figure f = load(test::kHumanGazeboUrdf);
  EXPECT_EQ(f.dof_count(), 48);
  for (int i = 0; i < f.dof_count(); ++i) {
    EXPECT_EQ(f.joints()[f.dof_joint(i)].type, JointType::revolute);
    EXPECT_LT(f.lower(i), f.upper(i));
  }
  EXPECT_EQ(f.links().front().name, "Pelvis");
  EXPECT_EQ(f.links_with_geometry(), 23);
}

TEST(LoadFigure, OurHumanAndBombRobot) {
  const Figure human = load(test::kData + "/figures/human.urdf", test::kData + "/figures/human.srdf");
  EXPECT_EQ(human.dof_count(), 31);  // waist 3, two 7-DOF arms, neck 2, two 6-DOF legs
  EXPECT_EQ(human.links().front().name, "pelvis");
  EXPECT_EQ(human.dof_names().front(), "waist_flex");
  EXPECT_GT(human.srdf_disabled_count(), 0);
  const Figure bomb = load(test::kData + "/figures/bomb_robot.urdf", test::kData + "/figures/bomb_robot.srdf");
  EXPECT_EQ(bomb.dof_count(), 19);  // waist 3, two 7-DOF arms, head 2
  EXPECT_EQ(bomb.links().front().name, "transport");
  EXPECT_GE(bomb.find_dof("head_tilt"), 0);
}

TEST(LoadFigure, JointKindsMimicAndContinuousLimits) {
  TempDir dir;
  const Figure f = load(dir.file("tiny.urdf", test::kTinyArmUrdf));
  ASSERT_EQ(f.dof_count(), 4);  // j1 j2 j3 j5; j4 mimics j1
  EXPECT_EQ(f.dof_names(), (std::vector<std::string>{"j1", "j2", "j3", "j5"}));
  EXPECT_EQ(f.joints()[f.dof_joint(2)].type, JointType::prismatic);
  EXPECT_EQ(f.joints()[f.dof_joint(3)].type, JointType::continuous);
  EXPECT_DOUBLE_EQ(f.lower(3), -M_PI);
  EXPECT_DOUBLE_EQ(f.upper(3), M_PI);
  EXPECT_EQ(f.find_dof("j4"), -1);
  EXPECT_GE(f.find_joint("j4"), 0);
  // "tool" is fixed to "lower": one rigid body.
  EXPECT_EQ(f.links()[f.find_link("tool")].body, f.links()[f.find_link("lower")].body);
}

TEST(LoadFigure, BaseJointsComeFirst) {
  TempDir dir;
  BaseSpec base;
  base.type = BaseSpec::Type::planar_z;
  base.x_lo = -1; base.x_hi = 2; base.y_lo = -3; base.y_hi = 4; base.z_lo = 0; base.z_hi = 1;
  const Figure f = load(dir.file("tiny.urdf", test::kTinyArmUrdf), "", base);
  ASSERT_EQ(f.dof_count(), 8);
  EXPECT_EQ(f.dof_names()[0], "base_x");
  EXPECT_EQ(f.dof_names()[1], "base_y");
  EXPECT_EQ(f.dof_names()[2], "base_z");
  EXPECT_EQ(f.dof_names()[3], "base_yaw");
  EXPECT_EQ(f.dof_names()[4], "j1");
  EXPECT_DOUBLE_EQ(f.upper(1), 4.0);
  EXPECT_DOUBLE_EQ(f.lower(3), -M_PI);
}

TEST(SelfCollisionPairs, SkipSameBodyAdjacentAndSrdfPairs) {
  TempDir dir;
  const std::string urdf = dir.file("tiny.urdf", test::kTinyArmUrdf);
  const Figure f = load(urdf);
  const int base = f.find_link("base"), upper = f.find_link("upper"), lower = f.find_link("lower"),
            tool = f.find_link("tool");
  EXPECT_FALSE(f.self_collision_enabled(lower, tool));   // one rigid body
  EXPECT_FALSE(f.self_collision_enabled(base, upper));   // one movable joint apart
  EXPECT_FALSE(f.self_collision_enabled(upper, lower));
  EXPECT_TRUE(f.self_collision_enabled(base, lower));
  EXPECT_TRUE(f.self_collision_enabled(base, tool));
  const std::string srdf = dir.file("tiny.srdf", R"(<robot name="tiny"><disable_collisions link1="base" link2="tool" reason="Never"/></robot>)");
  const Figure g = load(urdf, srdf);
  EXPECT_FALSE(g.self_collision_enabled(base, tool));
  EXPECT_FALSE(g.self_collision_enabled(tool, base));
  EXPECT_TRUE(g.self_collision_enabled(base, lower));
}

TEST(SelfCollisionPairs, ChainThroughLinksWithoutGeometryIsAdjacent) {
  // a --j1--> (no geometry) --j2--> b : a and b are adjacent (MoveIt Setup Assistant's rule).
  TempDir dir;
  const Figure f = load(dir.file("chain.urdf", R"(<robot name="c">
    <link name="a"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
    <link name="mid"/>
    <link name="b"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
    <link name="c"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
    <joint name="j1" type="revolute"><parent link="a"/><child link="mid"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="j2" type="revolute"><parent link="mid"/><child link="b"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="j3" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  </robot>)"));
  EXPECT_FALSE(f.self_collision_enabled(f.find_link("a"), f.find_link("b")));
  EXPECT_TRUE(f.self_collision_enabled(f.find_link("a"), f.find_link("c")));
}

void expect_error(const std::string& urdf, const std::string& fragment, int line = -1) {
  try {
    load(urdf);
    ADD_FAILURE() << "no error for " << urdf;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), urdf);
    if (line >= 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
  }
}

std::string robot(const std::string& body) {
  return "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n" + body + "</robot>\n";
}

TEST(LoadFigure, BrokenUrdfsGiveFileLineAndWhatWasExpected) {
  TempDir dir;
  expect_error(dir.path() + "/none.urdf", "cannot open");
  expect_error(dir.file("float.urdf", robot("<joint name=\"j\" type=\"floating\"><parent link=\"a\"/><child link=\"b\"/></joint>\n")),
               "expected revolute, continuous, prismatic or fixed", 4);
  expect_error(dir.file("planar.urdf", robot("<joint name=\"j\" type=\"planar\"><parent link=\"a\"/><child link=\"b\"/></joint>\n")),
               "type 'planar'");
  expect_error(dir.file("nan.urdf", robot("<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>\n<origin xyz=\"0 nan 0\"/></joint>\n")),
               "non-finite", 5);
  expect_error(dir.file("neg.urdf", "<robot name=\"r\">\n<link name=\"a\"><collision><geometry>\n<box size=\"0.1 -0.2 0.1\"/></geometry></collision></link>\n</robot>\n"),
               "dimensions must be positive", 3);
  expect_error(dir.file("xml.urdf", "<robot name=\"r\">\n<link name=\"a\">\n</robot>\n"), "malformed XML");
  expect_error(dir.file("mesh.urdf", "<robot name=\"r\"><link name=\"a\"><collision><geometry><mesh filename=\"package://x/nothere.stl\"/></geometry></collision></link></robot>"),
               "collision mesh 'package://x/nothere.stl' not found");
  expect_error(dir.file("limits.urdf", robot("<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>\n<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/></joint>\n")),
               "lower limit");
  expect_error(dir.file("mimic.urdf", robot("<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/><mimic joint=\"ghost\"/></joint>\n")),
               "mimics 'ghost'");
  expect_error(dir.file("nolimit.urdf", robot("<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>\n")),
               "");  // urdfdom itself rejects a revolute joint without limits
}

TEST(ResolveMeshPath, PackageFileRelativeAndParents) {
  TempDir dir;
  dir.file("pkg/meshes/m.stl", "x");
  const std::string urdf = dir.file("pkg/urdf/r.urdf", "<robot/>");
  const std::string want = dir.path() + "/pkg/meshes/m.stl";
  EXPECT_EQ(resolve_mesh_path("package://pkg/meshes/m.stl", urdf, {}), want);
  EXPECT_EQ(resolve_mesh_path("package://other/meshes/m.stl", urdf, {}), want);  // dir named as the package
  EXPECT_EQ(resolve_mesh_path("../meshes/m.stl", urdf, {}), want);
  EXPECT_EQ(resolve_mesh_path("file://" + want, urdf, {}), want);
  EXPECT_EQ(resolve_mesh_path("package:///meshes/m.stl", urdf, {dir.path() + "/pkg"}), want);
  EXPECT_EQ(resolve_mesh_path("meshes/none.stl", urdf, {}), "");
}

}  // namespace
}  // namespace anthroplan
