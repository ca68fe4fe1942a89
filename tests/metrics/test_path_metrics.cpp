// Path metrics (metrics/path_metrics.h) against hand-computed values and the exact (CGAL) clearance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "metrics/path_metrics.h"
#include "collision/collision_fixtures.h"

namespace anthroplan {
namespace {

using test::ShippedProblem;

/// The exact least distance from any link with geometry to the environment at q (CGAL, every link).
double exact_clearance(const CollisionWorld& world, const Eigen::VectorXd& q) {
  FigureState state;
  forward_kinematics(world.figure(), q, state);
  double least = std::numeric_limits<double>::infinity();
  for (int l : world.full_query().environment_links()) least = std::min(least, world.link_clearance_exact(state, l));
  return least;
}

TEST(PathMetrics, LengthReversalsAndDurationOfAStepOutAndBack) {
  // One joint out by 0.3 rad and back: length 0.6, one reversal, duration 0.6 rad at its velocity limit.
  const ShippedProblem s("bomb_robot_simple");
  const Figure& f = *s.problem.figure;
  const int d = f.find_dof("r_arm_1");
  Eigen::VectorXd out = s.problem.start;
  out[d] += 0.3;
  const PathMetrics m = measure_path(*s.world, {s.problem.start, out, s.problem.start});
  EXPECT_NEAR(m.length_rad, 0.6, 1e-12);
  EXPECT_EQ(m.reversals, 1);
  EXPECT_NEAR(m.duration_s, 0.6 / f.velocity_limit(d), 1e-12);
}

TEST(PathMetrics, LeastClearanceIsALowerBoundWithinItsStatedWidthOfTheExactOne) {
  // Points of the bomb robot's straight motion towards the ball and of the human's reach, some of them near
  // an obstacle: the least clearance is a lower bound of the exact least (CGAL, every vertex-triangle and
  // edge-edge pair) and within kMinClearanceTolerance_m of it; the mean within kClearanceTolerance_m.
  for (const char* name : {"bomb_robot_simple", "human_clutter"}) {
    SCOPED_TRACE(name);
    const ShippedProblem s(name);
    std::vector<Eigen::VectorXd> path;
    for (int k = 0; k <= 6; ++k) path.push_back(s.problem.start + (s.problem.goal - s.problem.start) * (k / 12.0));
    double least = std::numeric_limits<double>::infinity(), sum = 0;
    for (const auto& q : path) {
      const double c = std::max(0.0, exact_clearance(*s.world, q));
      least = std::min(least, c);
      sum += c;
    }
    const PathMetrics m = measure_path(*s.world, path);
    EXPECT_LE(m.min_clearance_m, least + 1e-9);
    EXPECT_GE(m.min_clearance_m, least - kMinClearanceTolerance_m - 1e-9);
    EXPECT_NEAR(m.mean_clearance_m, sum / path.size(), kClearanceTolerance_m);
  }
}

}  // namespace
}  // namespace anthroplan
