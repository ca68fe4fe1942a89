// The exact replay (collision/exact_replay.h): what it checks, where it says a trajectory fails, and that its
// report does not depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "collision/exact_replay.h"
#include "collision/path_certificate.h"
#include "collision_fixtures.h"

namespace anthroplan {
namespace {

using test::ShippedProblem;

bool collides(const ShippedProblem& h, const Eigen::VectorXd& q) {
  FigureState state;
  forward_kinematics(*h.problem.figure, q, state);
  return h.world->in_collision_exact(state, h.world->full_query());
}

size_t expected_configurations(const std::vector<Eigen::VectorXd>& path, double step) {
  size_t n = 1;
  for (size_t k = 0; k + 1 < path.size(); ++k)
    n += std::max<size_t>(1, static_cast<size_t>(std::ceil((path[k + 1] - path[k]).cwiseAbs().maxCoeff() / step)));
  return n;
}

TEST(ExactReplay, AStraightMotionThroughFreeSpaceHoldsEveryClaim) {
  // human_simple's straight start-goal motion is what the planner returns for it (the direct motion).
  const ShippedProblem h("human_simple");
  const std::vector<Eigen::VectorXd> path{h.problem.start, h.problem.goal};
  const ReplayReport r = replay_exactly(*h.world, h.problem.start, h.problem.goal, path);
  EXPECT_TRUE(r.valid(1e-6));
  EXPECT_EQ(r.points, 2u);
  EXPECT_EQ(r.configurations, expected_configurations(path, 0.01));
  EXPECT_GT(r.configurations, 100u);
  EXPECT_EQ(r.start_error, 0.0);
  EXPECT_EQ(r.goal_error, 0.0);
  EXPECT_EQ(r.points_outside_limits, 0u);
  EXPECT_EQ(r.colliding_configurations, 0u);
  EXPECT_EQ(r.collision_segment, -1);
  EXPECT_NEAR(r.length, (h.problem.goal - h.problem.start).norm(), 1e-12);
  // A coarser step checks fewer configurations, the same verdict.
  ReplaySettings coarse;
  coarse.step = 0.1;
  const ReplayReport c = replay_exactly(*h.world, h.problem.start, h.problem.goal, path, coarse);
  EXPECT_TRUE(c.valid(1e-6));
  EXPECT_EQ(c.configurations, expected_configurations(path, 0.1));
}

TEST(ExactReplay, FindsTheFirstCollidingConfigurationOfAMotionThroughAShelfAndNamesThePairs) {
  // human_clutter's straight motion takes the hands through a shelf board (the planner goes round it).
  const ShippedProblem h("human_clutter");
  const Eigen::VectorXd mid = 0.5 * (h.problem.start + h.problem.goal);
  const std::vector<Eigen::VectorXd> path{h.problem.start, mid, h.problem.goal};
  const ReplayReport r = replay_exactly(*h.world, h.problem.start, h.problem.goal, path);
  EXPECT_FALSE(r.valid(1e-6));
  EXPECT_EQ(r.configurations, expected_configurations(path, 0.01));
  ASSERT_GE(r.collision_segment, 0);
  EXPECT_GT(r.colliding_configurations, 0u);
  // The configuration it names collides, and the one checked just before it does not.
  const size_t k = static_cast<size_t>(r.collision_segment);
  const double pieces = std::ceil((path[k + 1] - path[k]).cwiseAbs().maxCoeff() / 0.01);
  const double j = std::round(r.collision_at * pieces);
  EXPECT_NEAR(r.collision_at * pieces, j, 1e-9);
  EXPECT_TRUE(collides(h, path[k] + (j / pieces) * (path[k + 1] - path[k])));
  const Eigen::VectorXd before = j > 1 ? Eigen::VectorXd(path[k] + ((j - 1) / pieces) * (path[k + 1] - path[k]))
                                       : path[k];
  EXPECT_FALSE(collides(h, before));
  ASSERT_FALSE(r.contacts.empty());
  for (const Contact& c : r.contacts) {
    const std::string pair = h.world->describe(c);
    EXPECT_NE(pair.find("hand"), std::string::npos) << pair;
    EXPECT_NE(pair.find("shelf"), std::string::npos) << pair;
  }
  // The same report on one thread and on several.
  for (size_t threads : {1, 2, 3}) {
    ReplaySettings s;
    s.threads = threads;
    const ReplayReport t = replay_exactly(*h.world, h.problem.start, h.problem.goal, path, s);
    EXPECT_EQ(t.configurations, r.configurations);
    EXPECT_EQ(t.colliding_configurations, r.colliding_configurations);
    EXPECT_EQ(t.collision_segment, r.collision_segment);
    EXPECT_EQ(t.collision_at, r.collision_at);
    EXPECT_EQ(t.contacts.size(), r.contacts.size());
  }
}

TEST(ExactReplay, ReportsEndsAwayFromTheStartAndGoalAndPointsOutsideTheLimits) {
  const ShippedProblem h("human_simple");
  const Figure& f = *h.problem.figure;
  std::vector<Eigen::VectorXd> path{h.problem.start, h.problem.goal};
  path.back()[4] += 2e-6;  // beyond the 1e-6 tolerance
  ReplayReport r = replay_exactly(*h.world, h.problem.start, h.problem.goal, path);
  EXPECT_EQ(r.start_error, 0.0);
  EXPECT_NEAR(r.goal_error, 2e-6, 1e-12);
  EXPECT_FALSE(r.valid(1e-6));
  path.back()[4] -= 1.5e-6;  // within it
  EXPECT_TRUE(replay_exactly(*h.world, h.problem.start, h.problem.goal, path).valid(1e-6));

  // A joint taken past its upper limit at an inner point.
  path = {h.problem.start, h.problem.start, h.problem.goal};
  const int d = f.dof_count() - 1;
  path[1][d] = f.upper(d) + 0.25;
  r = replay_exactly(*h.world, h.problem.start, h.problem.goal, path);
  EXPECT_FALSE(r.valid(1e-6));
  EXPECT_EQ(r.points_outside_limits, 1u);
  EXPECT_EQ(r.limit_point, 1);
  EXPECT_EQ(r.limit_dof, d);
  EXPECT_NEAR(r.limit_excess, 0.25, 1e-12);

  // One point: that configuration alone; no points: no claim holds.
  r = replay_exactly(*h.world, h.problem.start, h.problem.start, {h.problem.start});
  EXPECT_EQ(r.configurations, 1u);
  EXPECT_TRUE(r.valid(1e-6));
  EXPECT_FALSE(replay_exactly(*h.world, h.problem.start, h.problem.goal, {}).valid(1e-6));
}

TEST(ExactReplay, RefusesPointsOfTheWrongSizeNonFiniteOnesAndReplaysTooLongToRun) {
  const ShippedProblem h("human_simple");
  const Eigen::VectorXd& a = h.problem.start;
  EXPECT_THROW(replay_exactly(*h.world, a, a, {a, Eigen::VectorXd::Zero(a.size() - 1)}), std::invalid_argument);
  Eigen::VectorXd nan = a;
  nan[0] = std::nan("");
  EXPECT_THROW(replay_exactly(*h.world, a, a, {a, nan}), std::invalid_argument);
  ReplaySettings tiny;
  tiny.step = 1e-9;
  tiny.max_configurations = 1e6;
  EXPECT_THROW(replay_exactly(*h.world, a, h.problem.goal, {a, h.problem.goal}, tiny), std::invalid_argument);
  tiny.step = 0;
  EXPECT_THROW(replay_exactly(*h.world, a, a, {a}, tiny), std::invalid_argument);
}

TEST(ExactReplay, AndTheCertificateFindTheCollisionThatLiesBetweenChecksAtTheStep) {
  // A segment of a smoothed path that the certificate once passed, its discrete checks (pieces no longer than
  // the step: ends and midpoints 3.2 mrad apart) all free, while a gripper meets the torso between them, where
  // a replay at 0.01 rad lands. The certificate now halves such pieces further and finds it.
  const Problem p = load_problem(test::kData + "/generated/bomb_shelves-medium/0003.yaml");
  const Figure& f = *p.figure;
  std::ifstream in(test::kTestData + "/certificate/bomb_shelves_0003_thin_collision.txt");
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  std::istringstream names(lines[0]);
  std::vector<int> dof;
  for (std::string name; names >> name;) dof.push_back(f.find_dof(name));
  ASSERT_EQ(static_cast<int>(dof.size()), f.dof_count());
  std::vector<Eigen::VectorXd> q(2, Eigen::VectorXd(f.dof_count()));
  for (int k = 0; k < 2; ++k) {
    std::istringstream values(lines[1 + k]);
    for (int d : dof) {
      ASSERT_GE(d, 0);
      values >> q[k][d];
    }
  }
  const CollisionWorld world(f, p.scene.environment, p.scene.allowed);
  const ReplayReport r = replay_exactly(world, q[0], q[1], q);
  ASSERT_GT(r.colliding_configurations, 0u);
  ASSERT_FALSE(r.contacts.empty());
  EXPECT_EQ(world.describe(r.contacts.front()), "torso - r_gripper");
  const PathCertifier certifier(world, world.full_query(), 0.01);
  const SegmentCertificate c = certifier.segment(q[0], q[1]);
  EXPECT_FALSE(c.free);
  FigureState state;
  forward_kinematics(f, q[0] + c.collision_at * (q[1] - q[0]), state);
  EXPECT_TRUE(world.in_collision_exact(state, world.full_query()));
  EXPECT_FALSE(certify_trajectory(certifier, q).certified);
}

}  // namespace
}  // namespace anthroplan
