#include <gtest/gtest.h>

#include "collision/collision_fixtures.h"
#include "collision/motion_bound.h"
#include "model/tiny_arm.h"
#include "model/urdf_loader.h"

namespace anthroplan {
namespace {

using test::TempDir;

/// A single 0.2 m cube link on a planar base, so that the base position moves it around.
struct CubeFigure {
  TempDir dir;
  std::unique_ptr<Figure> figure;
  CubeFigure() {
    FigureSource s;
    s.urdf_path = dir.file("cube.urdf", R"(<robot name="cube"><link name="cube"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link></robot>)");
    s.base.type = BaseSpec::Type::planar;
    s.base.x_lo = -5; s.base.x_hi = 5; s.base.y_lo = -5; s.base.y_hi = 5;
    figure = std::make_unique<Figure>(load_figure(s));
  }
  FigureState at(double x, double y) const {
    Eigen::VectorXd q(3);
    q << x, y, 0;
    FigureState st;
    forward_kinematics(*figure, q, st);
    return st;
  }
};

Environment one(const Shape& shape, const Vec3& where, const std::string& id = "thing") {
  Environment env;
  env.obstacles.push_back({id, {PlacedShape{shape, pose_from_xyz_rpy(where, Vec3::Zero())}}});
  return env;
}

TEST(CollisionWorld, CubeAgainstABoxAtKnownPositions) {
  const CubeFigure cube;
  const CollisionWorld world(*cube.figure, one(Shape::box(Vec3(0.2, 0.2, 0.2)), Vec3(1, 0, 0)));
  for (double x : {0.0, 0.5, 0.79, 0.81, 1.0, 1.19, 1.21, 2.0}) {
    const bool expected = std::abs(x - 1.0) <= 0.2;
    const FigureState s = cube.at(x, 0);
    EXPECT_EQ(world.in_collision_exact(s, world.full_query()), expected) << x;
    EXPECT_EQ(world.in_collision(s, world.full_query()), expected) << x;
  }
  std::vector<Contact> contacts;
  EXPECT_TRUE(world.in_collision_exact(cube.at(0.9, 0), world.full_query(), &contacts));
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(world.describe(contacts[0]), "cube - obstacle 'thing'");
}

TEST(CollisionWorld, AMovingCubeIsProvenClearOfABoxThatFacesItWithAnEdgeAndItsClearanceIsTight) {
  // The box is turned 45 degrees about the vertical, its edge towards the cube: no face plane of the box has
  // the whole cube beyond it, but the cube's own face separates the two (found by GJK). The cube's face at
  // x + 0.1, the box's edge at 1 - 0.1 * sqrt(2): 5.86 cm apart at x = 0.7.
  const CubeFigure cube;
  Environment env;
  env.obstacles.push_back({"edge", {PlacedShape{Shape::box(Vec3(0.2, 0.2, 0.2)),
                                                pose_from_xyz_rpy(Vec3(1, 0, 0), Vec3(0, 0, M_PI / 4))}}});
  const CollisionWorld world(*cube.figure, env);
  const MotionBound bound(world);
  LinkMargins margins;
  const FigureState at = cube.at(0.7, 0);
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(3);
  for (double dx : {0.03, 0.05}) {
    dq[0] = dx;
    bound.link_margins(dq, margins);
    // Proven by the certificate's tiers (a GJK plane, where no face plane of the box has the cube beyond it).
    EXPECT_TRUE(world.clear_by(at, world.full_query(), margins, true)) << dx;
    for (double u : {-1.0, -0.5, 0.0, 0.5, 1.0})
      EXPECT_FALSE(world.in_collision_exact(cube.at(0.7 + u * dx, 0), world.full_query())) << dx << " " << u;
  }
  // Moved 7 cm towards it the cube meets the box: no proof, with the refinement or without.
  dq[0] = 0.07;
  bound.link_margins(dq, margins);
  EXPECT_FALSE(world.clear_by(at, world.full_query(), margins, false));
  EXPECT_FALSE(world.clear_by(at, world.full_query(), margins, true));
  EXPECT_TRUE(world.in_collision_exact(cube.at(0.77, 0), world.full_query()));
  // The clearance, to a hundredth of a millimetre (a convex link and piece: by GJK), holds the exact gap.
  const double gap = 1.0 - 0.1 * std::sqrt(2.0) - 0.8;
  const DistanceBound b = world.link_clearance(at, world.full_query().environment_links().front(), 1e-5, 400);
  EXPECT_LE(b.lower_m, gap);
  EXPECT_GE(b.upper_m, gap);
  EXPECT_LE(b.upper_m - b.lower_m, 1e-5);
}

TEST(CollisionWorld, ALinkWhollyInsideAnObstacleCollidesAndSoDoesAnObstacleInsideALink) {
  const CubeFigure cube;
  const CollisionWorld big(*cube.figure, one(Shape::box(Vec3(2, 2, 2)), Vec3::Zero()));
  EXPECT_TRUE(big.in_collision_exact(cube.at(0.3, 0.2), big.full_query()));
  EXPECT_TRUE(big.in_collision(cube.at(0.3, 0.2), big.full_query()));
  const CollisionWorld small(*cube.figure, one(Shape::sphere(0.02), Vec3(0.5, 0.5, 0)));
  EXPECT_TRUE(small.in_collision_exact(cube.at(0.52, 0.49), small.full_query()));
  EXPECT_TRUE(small.in_collision(cube.at(0.52, 0.49), small.full_query()));
  EXPECT_FALSE(small.in_collision(cube.at(0.0, 0.0), small.full_query()));
  // A closed obstacle mesh holding the cube.
  Environment shell;
  auto mesh = std::make_shared<const TriangleMesh>(circumscribing_polyhedron(Shape::box(Vec3(3, 3, 3))));
  shell.obstacles.push_back({"shell", {PlacedShape{Shape::from_mesh(mesh, "shell"), Pose::Identity()}}});
  const CollisionWorld inside(*cube.figure, shell);
  EXPECT_TRUE(inside.in_collision_exact(cube.at(0.1, 0.1), inside.full_query()));
  EXPECT_TRUE(inside.in_collision(cube.at(0.1, 0.1), inside.full_query()));
}

TEST(CollisionWorld, AllowedCollisionMatrixSkipsLinkObstaclePairs) {
  const CubeFigure cube;
  AllowedCollisions acm;
  acm.allow("cube", "thing");
  const CollisionWorld world(*cube.figure, one(Shape::box(Vec3(0.2, 0.2, 0.2)), Vec3(1, 0, 0)), acm);
  EXPECT_FALSE(world.in_collision_exact(cube.at(1.0, 0), world.full_query()));
  EXPECT_FALSE(world.in_collision(cube.at(1.0, 0), world.full_query()));
}

TEST(CollisionWorld, SelfCollisionOfTheTinyArmFoldedBackOnItsBase) {
  TempDir dir;
  FigureSource s;
  s.urdf_path = dir.file("tiny.urdf", test::kTinyArmUrdf);
  const Figure f = load_figure(s);
  const CollisionWorld world(f, Environment{});
  FigureState st;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(4);
  forward_kinematics(f, q, st);
  EXPECT_FALSE(world.in_collision_exact(st, world.full_query()));
  EXPECT_FALSE(world.in_collision(st, world.full_query()));
  q[1] = 1.95;  // fold the lower link down towards the base box (upper at z=0.5, lower 0.3 m out)
  forward_kinematics(f, q, st);
  const bool exact = world.in_collision_exact(st, world.full_query());
  EXPECT_EQ(world.in_collision(st, world.full_query()), exact);
  // Allowing the pair in the scene's matrix removes it.
  AllowedCollisions acm;
  acm.allow("base", "lower");
  acm.allow("base", "tool");
  const CollisionWorld allowed(f, Environment{}, acm);
  EXPECT_FALSE(allowed.in_collision_exact(st, allowed.full_query()));
  EXPECT_LT(allowed.full_query().self_pairs().size(), world.full_query().self_pairs().size());
}

TEST(CollisionWorld, ABodyFixedToTheWorldIsSettledOnceButStillCollidesEveryTime) {
  // The tiny arm's base box (0.2 m, at the origin) has no joint above it: the fast path checks it against the
  // environment once per query. A box through the base collides in every pose, first check or later, copy or
  // not; a box beside it (and clear of the arm below z = 0.4) is free in every pose.
  TempDir dir;
  FigureSource s;
  s.urdf_path = dir.file("tiny.urdf", test::kTinyArmUrdf);
  const Figure f = load_figure(s);
  const CollisionWorld through(f, one(Shape::box(Vec3(0.1, 0.1, 0.1)), Vec3(0.1, 0, 0)));
  const CollisionWorld beside(f, one(Shape::box(Vec3(0.1, 0.1, 0.1)), Vec3(0.3, 0, 0)));
  const CollisionQuery copy = through.full_query();
  FigureState st;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(4);
  for (int i = 0; i < 6; ++i) {
    q[0] = -2.5 + i;
    q[1] = 0.3 * i - 0.9;
    forward_kinematics(f, q, st);
    EXPECT_TRUE(through.in_collision(st, through.full_query())) << i;
    EXPECT_TRUE(through.maybe_in_collision(st, through.full_query())) << i;
    EXPECT_TRUE(through.in_collision(st, copy)) << i;
    EXPECT_TRUE(through.in_collision_exact(st, through.full_query())) << i;
    EXPECT_EQ(beside.in_collision(st, beside.full_query()), beside.in_collision_exact(st, beside.full_query())) << i;
    EXPECT_FALSE(beside.in_collision(st, beside.make_query({0}, {}))) << i;  // the base alone
  }
}

TEST(CollisionWorld, SmallStepsAgreeWithTheExactTestWhenOneThreadAlternatesWorlds) {
  // The fast path remembers, per thread and world, balls known free around each sphere it looked up: a cube
  // stepping 1 mm at a time sits inside them most steps. Three worlds with their boxes in different places
  // alternate on this thread, and the third is built anew at every step (in the place the last one freed):
  // a ball from one world must never answer for another.
  const CubeFigure cube;
  const CollisionWorld a(*cube.figure, one(Shape::box(Vec3(0.2, 0.2, 0.2)), Vec3(1.0, 0, 0)));
  const CollisionWorld b(*cube.figure, one(Shape::box(Vec3(0.2, 0.2, 0.2)), Vec3(0.4, 0, 0)));
  int hits_a = 0, hits_b = 0, hits_c = 0;
  for (int step = 0; step <= 1600; ++step) {
    const double x = -0.0995 + 0.001 * step;  // half a step off the boxes' millimetres: never just touching
    const FigureState s = cube.at(x, 0.05);
    const double box_c = 0.1 + 0.001 * (step % 700);  // moves about, so that old balls would be wrong
    const CollisionWorld c(*cube.figure, one(Shape::box(Vec3(0.2, 0.2, 0.2)), Vec3(box_c, 0, 0)));
    const bool in_a = a.in_collision(s, a.full_query()), in_b = b.in_collision(s, b.full_query());
    const bool in_c = c.in_collision(s, c.full_query());
    EXPECT_EQ(in_c, c.in_collision_exact(s, c.full_query())) << "x = " << x << ", box at " << box_c;
    // The cube and the boxes are 0.2 m wide and aligned: they touch when their centres are 0.2 m apart or less.
    EXPECT_EQ(in_a, std::abs(x - 1.0) <= 0.2) << "x = " << x;
    EXPECT_EQ(in_b, std::abs(x - 0.4) <= 0.2) << "x = " << x;
    EXPECT_EQ(in_c, std::abs(x - box_c) <= 0.2) << "x = " << x << ", box at " << box_c;
    hits_a += in_a;
    hits_b += in_b;
    hits_c += in_c;
  }
  EXPECT_GT(hits_a, 300);
  EXPECT_GT(hits_b, 300);
  EXPECT_GT(hits_c, 100);
}

TEST(CollisionWorld, AnArmFoldingOntoItselfInSmallStepsAgreesWithTheExactTest) {
  // Three bars in a horizontal plane, each turning about z at the end of the one before: with both joints at
  // theta the last bar comes back across the first (not adjacent to it, so the pair is checked) once theta
  // passes about 110 degrees. Swept a milliradian at a time, there and back: the pair's remembered free balls
  // (in the larger link's frame) engage, and must never hide the contact.
  TempDir dir;
  FigureSource s;
  s.urdf_path = dir.file("fold.urdf", R"(<robot name="fold">
    <link name="first"><collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.05 0.05"/></geometry></collision></link>
    <link name="second"><collision><origin xyz="0.075 0 0"/><geometry><box size="0.15 0.05 0.05"/></geometry></collision></link>
    <link name="third"><collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.05 0.05"/></geometry></collision></link>
    <joint name="j1" type="revolute"><parent link="first"/><child link="second"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
    <joint name="j2" type="revolute"><parent link="second"/><child link="third"/><origin xyz="0.15 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  </robot>)");
  const Figure f = load_figure(s);
  const CollisionWorld world(f, Environment{});
  ASSERT_EQ(world.full_query().self_pairs().size(), 1u);
  FigureState st;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
  int colliding = 0, free = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (int step = 0; step <= 1600; ++step) {
      const double theta = 1.0 + 0.001 * (pass == 0 ? step : 1600 - step);  // 57 to 149 degrees
      q << theta, theta + 0.05 * std::sin(0.02 * step);
      forward_kinematics(f, q, st);
      const bool exact = world.in_collision_exact(st, world.full_query());
      ASSERT_EQ(world.in_collision(st, world.full_query()), exact) << "q = " << q.transpose();
      (exact ? colliding : free) += 1;
    }
  EXPECT_GT(colliding, 200);
  EXPECT_GT(free, 200);
}

TEST(CollisionWorld, ACubeAcrossTheTubeOfATorusCollidesWithoutTheExactFallback) {
  // A torus mesh (major radius 0.5 m, tube 0.05 m, about z) and the 0.2 m cube sliding along x through its
  // tube at y = 0: the tube pokes into the cube's face and then runs through it, but no corner of the cube
  // ever lies inside the tube (they are 0.1 m above and below its axis). The fast path must find the collision
  // itself (a point of the torus's surface inside the cube), agree with the exact test at every step, and
  // leave the exact fallback to the few steps where no such point is found: the first centimetre of contact,
  // where only the cube's edges graze the tube (without the tier, 231 of the 311 colliding steps fell back).
  const CubeFigure cube;
  Environment env;
  const auto ring = std::make_shared<const TriangleMesh>(torus_mesh(0.5, 0.05, 120, 48));
  env.obstacles.push_back({"ring", {PlacedShape{Shape::from_mesh(ring, "ring"), Pose::Identity()}}});
  const CollisionWorld world(*cube.figure, env);
  int colliding = 0, free = 0, colliding_by_fallback = 0;
  for (int step = 0; step <= 600; ++step) {
    const double x = 0.2005 + 0.001 * step;  // half a step off the millimetres: never just touching
    const FigureState s = cube.at(x, 0);
    const uint64_t fallbacks = world.exact_fallbacks();
    const bool fast = world.in_collision(s, world.full_query());
    ASSERT_EQ(fast, world.in_collision_exact(s, world.full_query())) << "x = " << x;
    if (fast) {
      ++colliding;
      if (world.exact_fallbacks() != fallbacks) {
        ++colliding_by_fallback;
        EXPECT_LT(x, 0.35) << "only the first centimetre of contact may need the exact test";
      }
    } else {
      ++free;
    }
  }
  EXPECT_LE(colliding_by_fallback, 12);
  // The cube meets the tube from x = 0.34 (its face reaches the tube's inner side at the cube's edges, y = +-0.1,
  // where the tube has curved 1 cm towards it) to x = 0.65 (its back face leaves the tube's outer side, 0.55).
  EXPECT_NEAR(colliding, 311, 3);
  EXPECT_NEAR(free, 290, 3);
}

TEST(CollisionWorld, CountsChecks) {
  const CubeFigure cube;
  const CollisionWorld world(*cube.figure, one(Shape::box(Vec3(0.2, 0.2, 0.2)), Vec3(1, 0, 0)));
  for (int i = 0; i < 5; ++i) world.in_collision(cube.at(0.1 * i, 0), world.full_query());
  for (int i = 0; i < 3; ++i) world.in_collision_exact(cube.at(0.1 * i, 0), world.full_query());
  EXPECT_EQ(world.checks(), 8u);
}

TEST(Clearance, CubeToBoxIsTheGap) {
  const CubeFigure cube;
  const CollisionWorld world(*cube.figure, one(Shape::box(Vec3(0.2, 0.2, 0.2)), Vec3(1, 0, 0)));
  const FigureState s = cube.at(0.3, 0.05);
  const DistanceBound b = world.link_clearance(s, 0);
  const double exact = world.link_clearance_exact(s, 0);
  EXPECT_NEAR(exact, 0.5, 1e-12);
  EXPECT_LE(b.lower_m, exact);
  EXPECT_GE(b.upper_m, exact);
  EXPECT_LT(b.upper_m - b.lower_m, 0.05);
}

/// The interval holds the exact (CGAL) distance on random collision-free poses; report its typical width.
void expect_bounds_hold(const CollisionWorld& world, int wanted, uint64_t seed) {
  const Figure& f = world.figure();
  Rng rng(seed);
  FigureState state;
  std::vector<double> widths;
  for (int tries = 0; static_cast<int>(widths.size()) < wanted && tries < 50 * wanted; ++tries) {
    forward_kinematics(f, f.random_configuration(rng), state);
    if (world.in_collision_exact(state, world.full_query())) continue;
    for (int link : world.full_query().environment_links()) {
      const DistanceBound b = world.link_clearance(state, link);
      ASSERT_LE(b.lower_m, b.upper_m);
      if (b.upper_m > 0.2) continue;  // the oracle is slow: spend it where the distance is small
      const double exact = world.link_clearance_exact(state, link);
      ASSERT_LE(b.lower_m, exact + 1e-9) << f.links()[link].name;
      ASSERT_GE(b.upper_m, exact - 1e-9) << f.links()[link].name;
      if (exact < 0.1) widths.push_back(b.upper_m - b.lower_m);
    }
  }
  ASSERT_FALSE(widths.empty());
  std::sort(widths.begin(), widths.end());
  std::cout << "clearance interval width for links within 0.1 m: median " << widths[widths.size() / 2]
            << " m, 90th percentile " << widths[widths.size() * 9 / 10] << " m over " << widths.size() << "\n";
  EXPECT_LT(widths[widths.size() / 2], 0.03);
}

TEST(Clearance, IntervalHoldsTheExactDistanceForBaxterInABookshelf) {
  const Problem p = test::baxter_problem(test::kMbmEasy, 12);
  const CollisionWorld world(*p.figure, p.scene.environment, p.scene.allowed);
  expect_bounds_hold(world, 200, 9);
}

TEST(Clearance, IntervalHoldsTheExactDistanceForTheHumanInClutter) {
  const test::HumanInClutter h(3, 25);
  expect_bounds_hold(*h.world, 200, 10);
}

TEST(Clearance, RefinedOnlyAsFarAsTheThresholdItTellsTheSameAsTheFullRefinement) {
  // What the certificate asks (PathCertifier::segment, through clear_by): does a link's lower bound exceed
  // its margin. Asked with thresholds around each link's clearance on random Baxter poses in a bookshelf.
  const Problem p = test::baxter_problem(test::kMbmEasy, 12);
  const CollisionWorld world(*p.figure, p.scene.environment, p.scene.allowed);
  const Figure& f = world.figure();
  Rng rng(31);
  FigureState state;
  int asked = 0, above = 0, below = 0;
  for (int pose = 0; pose < 150; ++pose) {
    forward_kinematics(f, f.random_configuration(rng), state);
    for (int link : world.full_query().environment_links()) {
      const DistanceBound full = world.link_clearance(state, link, 1e-4, 400);
      if (!(full.upper_m < 0.1)) continue;  // far links settle before any refinement
      for (double m : {0.25 * full.lower_m, 0.9 * full.lower_m, full.lower_m, 0.5 * (full.lower_m + full.upper_m),
                       full.upper_m, 1.5 * full.upper_m, 1e-3, 0.02}) {
        const double tolerance = std::max(1e-4, 0.05 * m);
        const bool expected = world.link_clearance(state, link, tolerance, 400).lower_m > m;
        const DistanceBound quick = world.link_clearance_above(state, link, m, tolerance, 400);
        ASSERT_EQ(quick.lower_m > m, expected) << f.links()[link].name << " pose " << pose << " threshold " << m;
        EXPECT_LE(quick.lower_m, quick.upper_m);
        ++asked;
        (expected ? above : below) += 1;
      }
    }
  }
  EXPECT_GT(above, 100);
  EXPECT_GT(below, 100);
  EXPECT_GT(asked, 1000);
}

}  // namespace
}  // namespace anthroplan
