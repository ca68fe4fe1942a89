// The fast query against the exact CGAL oracle on many random poses (issue: >= 100,000 configurations).
#include <gtest/gtest.h>

#include "collision/collision_fixtures.h"

namespace anthroplan {
namespace {

struct Tally {
  long configurations = 0, exact_collisions = 0, fast_free_but_colliding = 0, disagreements = 0;
  long tier_free_but_colliding = 0, tier_undecided = 0;
};

/// Compares, at q: fast vs exact, and the conservative tiers alone vs exact.
void compare(const CollisionWorld& world, const Eigen::VectorXd& q, FigureState& state, Tally& t) {
  forward_kinematics(world.figure(), q, state);
  const bool exact = world.in_collision_exact(state, world.full_query());
  const bool fast = world.in_collision(state, world.full_query());
  const bool maybe = world.maybe_in_collision(state, world.full_query());
  ++t.configurations;
  t.exact_collisions += exact;
  t.fast_free_but_colliding += (exact && !fast);
  t.disagreements += (exact != fast);
  t.tier_free_but_colliding += (exact && !maybe);
  t.tier_undecided += (!exact && maybe);
}

/// Random configurations, plus configurations on both sides of the free/colliding boundary found by
/// bisection between a free and a colliding one (where a conservative test is most likely to be wrong), plus
/// a walk of small steps.
Tally sweep(const CollisionWorld& world, int uniform, int boundary_pairs, uint64_t seed) {
  const Figure& f = world.figure();
  Rng rng(seed);
  FigureState state;
  Tally t;
  std::vector<Eigen::VectorXd> free_qs, hit_qs;
  for (int i = 0; i < uniform; ++i) {
    const Eigen::VectorXd q = f.random_configuration(rng);
    compare(world, q, state, t);
    forward_kinematics(f, q, state);
    (world.in_collision_exact(state, world.full_query()) ? hit_qs : free_qs).push_back(q);
  }
  for (int i = 0; i < boundary_pairs && !free_qs.empty() && !hit_qs.empty(); ++i) {
    Eigen::VectorXd lo = free_qs[i % free_qs.size()], hi = hit_qs[(i * 7) % hit_qs.size()];
    for (int step = 0; step < 16; ++step) {
      const Eigen::VectorXd mid = 0.5 * (lo + hi);
      forward_kinematics(f, mid, state);
      (world.in_collision_exact(state, world.full_query()) ? hi : lo) = mid;
    }
    for (double s : {-1e-3, -1e-4, 0.0, 1e-4, 1e-3}) compare(world, lo + s * (hi - lo).normalized(), state, t);
  }
  // A random walk of small steps (at most 0.02 rad or m per joint) from a free configuration, as a grid's
  // cells or a segment's pieces follow each other: the fast path's per-thread caches of free space engage.
  if (!free_qs.empty()) {
    Eigen::VectorXd q = free_qs.front();
    for (int step = 0; step < uniform / 10; ++step) {
      for (int d = 0; d < f.dof_count(); ++d)
        q[d] = std::clamp(q[d] + rng.uniform(-0.02, 0.02), f.lower(d), f.upper(d));
      compare(world, q, state, t);
    }
  }
  return t;
}

void expect_conservative_and_agreeing(const Tally& t, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(t.fast_free_but_colliding, 0);
  EXPECT_EQ(t.tier_free_but_colliding, 0);  // the tiers alone never prove a colliding pose free
  EXPECT_LE(t.disagreements, t.configurations / 1000);  // >= 99.9% agreement
  EXPECT_GT(t.exact_collisions, 0);
  EXPECT_LT(t.exact_collisions, t.configurations);
  std::cout << what << ": " << t.configurations << " configurations, " << t.exact_collisions
            << " colliding (exact), fast/exact disagreements " << t.disagreements
            << ", conservative tiers undecided on " << t.tier_undecided << " free ones\n";
}

TEST(FastVersusExact, BaxterInFiveMotionBenchMakerScenesNeverCallsACollisionFree) {
  const std::vector<std::pair<std::string, int>> scenes = {{test::kMbmEasy, 1},   {test::kMbmEasy, 77},
                                                           {test::kMbmEasy, 301}, {test::kMbmMedium, 5},
                                                           {test::kMbmMedium, 420}};
  long total = 0;
  for (size_t i = 0; i < scenes.size(); ++i) {
    const Problem p = test::baxter_problem(scenes[i].first, scenes[i].second);
    const CollisionWorld world(*p.figure, p.scene.environment, p.scene.allowed);
    const Tally t = sweep(world, 14000, 400, 100 + i);
    expect_conservative_and_agreeing(t, p.scene.source);
    total += t.configurations;
  }
  EXPECT_GE(total, 80000);
}

TEST(FastVersusExact, OurHumanInTheClutteredRoomNeverCallsACollisionFree) {
  const Problem p = load_problem(test::kData + "/problems/human_clutter.yaml");
  const CollisionWorld world(*p.figure, p.scene.environment, p.scene.allowed);
  const Tally t = sweep(world, 20000, 500, 300);
  expect_conservative_and_agreeing(t, "human.urdf in cluttered_room");
  EXPECT_GE(t.configurations, 20000);
}

TEST(FastVersusExact, HumanInClutterNeverCallsACollisionFree) {
  long total = 0;
  for (uint64_t seed : {1, 2}) {
    const test::HumanInClutter h(seed);
    const Tally t = sweep(*h.world, 9000, 300, 200 + seed);
    expect_conservative_and_agreeing(t, "human-gazebo in clutter, seed " + std::to_string(seed));
    total += t.configurations;
  }
  EXPECT_GE(total, 20000);
}

TEST(FastVersusExact, TheBombRobotInTwoScenesNeverCallsACollisionFree) {
  long total = 0, disagreements = 0;
  for (const std::string name : {"problems/bomb_robot_clutter.yaml", "generated/bomb_aperture-medium/0001.yaml"}) {
    const Problem p = load_problem(test::kData + "/" + name);
    const CollisionWorld world(*p.figure, p.scene.environment, p.scene.allowed);
    const Tally t = sweep(world, 10000, 400, 400 + total);
    expect_conservative_and_agreeing(t, "bomb_robot.urdf, " + name);
    total += t.configurations;
    disagreements += t.disagreements;
  }
  EXPECT_GE(total, 20000);
  EXPECT_EQ(disagreements, 0);
}

TEST(FastVersusExact, TheBombRobotsGripperBesideItsTorsoIsFreeByBoth) {
  // A smoothed path's configuration on generated bomb_aperture 0001 (seed 10, the region search): the left
  // gripper 44 um from the torso, both boxes. The hulls' overlap proof had flattened into a plane
  // (HullSeparation.BoxesWhoseSimplexFlattensAreNotProvenToOverlap) and the fast check said collision: the
  // smoothed path failed its certificate with no contact to name, and the planner's path was kept.
  const Problem p = load_problem(test::kData + "/generated/bomb_aperture-medium/0001.yaml");
  const CollisionWorld world(*p.figure, p.scene.environment, p.scene.allowed);
  const std::vector<double> v{-0.67118068426316624, 0.014672629234928748, 0.058174516258662018, 0, 0, 0,
                              0.69504003138294446,  0.060291403775917324, -0.0090914584947131543,
                              0.31838399727761213,  -0.089419406888287117, 0.8497257692147735,
                              -0.20589337388888962, 0.65458366084137776, 0.12296215358338161,
                              0.084483440023629064, 0.4047390089588358,  0.070479953210389482,
                              0.82073808931560266,  -0.15777491449137679, 0, 0};
  ASSERT_EQ(static_cast<int>(v.size()), p.figure->dof_count());
  FigureState state;
  forward_kinematics(*p.figure, Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())), state);
  EXPECT_FALSE(world.in_collision_exact(state, world.full_query()));
  EXPECT_FALSE(world.in_collision(state, world.full_query()));
}

}  // namespace
}  // namespace anthroplan
