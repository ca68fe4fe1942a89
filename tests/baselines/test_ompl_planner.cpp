// OMPL's planners on our figures, collision world, certificate and metrics.
#include <gtest/gtest.h>

#include "baselines/ompl_planner.h"
#include "scene/problem.h"
#include "smoothing/smooth_plan.h"
#include "smoothing/smoothing.h"
#include "test_support.h"

namespace anthroplan {
namespace {

TEST(OmplPlanner, EveryNamedPlannerRunsAndReportsACertifiedSuccessOrANamedFailure) {
  const Problem p = load_problem(test::kData + "/problems/human_simple.yaml");
  const CollisionWorld world(*p.figure, p.scene.environment, p.scene.allowed);
  int solved = 0;
  for (const std::string& name : ompl_planner_names()) {
    SCOPED_TRACE(name);
    OmplSettings s;
    s.planner = name;
    s.time_limit_s = 2.0;
    const PlanResult r = plan_with_ompl(p, s, world);
    EXPECT_EQ(r.planner, "ompl:" + name);
    if (r.status == "solved") {
      ++solved;
      EXPECT_TRUE(r.certified);
      ASSERT_GE(r.trajectory.size(), 2u);
      EXPECT_LE((r.trajectory.front() - p.start).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LE((r.trajectory.back() - p.goal).cwiseAbs().maxCoeff(), 1e-12);
      for (size_t i = 1; i < r.trajectory.size(); ++i)
        EXPECT_LE((r.trajectory[i] - r.trajectory[i - 1]).cwiseAbs().maxCoeff(), s.point_step + 1e-12);
      EXPECT_GT(r.metrics.length_rad, 0.0);
    } else {
      EXPECT_FALSE(r.failure_reason.empty());
    }
  }
  EXPECT_GE(solved, 3);  // the simple problem is within reach of most of them in 2 s
}

// QRRT's levels are the grouping's branches; whatever the group size, the levels cover every DOF and the
// whole-figure level certifies what it returns (0.1 s on human_simple: the 5 s limit is slack).
TEST(OmplPlanner, QrrtPlansOnTheGroupingsLevelsForEveryGroupSize) {
  const Problem p = load_problem(test::kData + "/problems/human_simple.yaml");
  const CollisionWorld world(*p.figure, p.scene.environment, p.scene.allowed);
  for (int joints : {1, 2, 3}) {
    SCOPED_TRACE(joints);
    OmplSettings s;
    s.planner = "QRRT";
    s.time_limit_s = 5.0;
    s.grouping.joints_per_group = joints;
    const PlanResult r = plan_with_ompl(p, s, world);
    ASSERT_EQ(r.status, "solved") << r.failure_reason;
    EXPECT_TRUE(r.certified);
    EXPECT_LE((r.trajectory.front() - p.start).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE((r.trajectory.back() - p.goal).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(OmplPlanner, UnknownPlannerAndInvalidStartAreReported) {
  Problem p = load_problem(test::kData + "/problems/human_simple.yaml");
  const CollisionWorld world(*p.figure, p.scene.environment, p.scene.allowed);
  OmplSettings s;
  s.planner = "RRTsharpest";
  EXPECT_THROW(plan_with_ompl(p, s, world), std::invalid_argument);
  s.planner = "RRTConnect";
  p.start[p.figure->find_dof("base_x")] = 0.8;  // inside the table
  EXPECT_EQ(plan_with_ompl(p, s, world).status, "start_in_collision");
}

TEST(OmplPathSimplifier, EitherACertifiedSimplerPathOrTheRejectionIsRecorded) {
  for (const char* name : {"human_simple", "bomb_robot_clutter", "box_reach"}) {
    SCOPED_TRACE(name);
    const Problem p = load_problem(test::kData + "/problems/" + std::string(name) + ".yaml");
    const CollisionWorld world(*p.figure, p.scene.environment, p.scene.allowed);
    PlanResult r = plan(p, PlannerSettings{}, world);
    ASSERT_EQ(r.status, "solved");
    const std::vector<Eigen::VectorXd> raw = r.trajectory;
    apply_smoother(world, 0.01, "ompl:PathSimplifier",
                   [](const PathCertifier& c, const std::vector<Eigen::VectorXd>& t) { return simplify_with_ompl(c, t, 0.05, 1); },
                   r);
    ASSERT_EQ(r.smoothing.rfind("ompl:PathSimplifier", 0), 0u);
    const PathCertifier certifier(world, world.full_query(), 0.01);
    EXPECT_TRUE(certify_trajectory(certifier, r.trajectory).certified);
    if (r.smoothing == "ompl:PathSimplifier") {
      EXPECT_LE(r.metrics.length_rad, r.raw_metrics.length_rad + 1e-9);
      EXPECT_LE((r.trajectory.back() - p.goal).cwiseAbs().maxCoeff(), 1e-12);
    } else {
      EXPECT_EQ(r.trajectory, raw);  // rejected: the planner's trajectory stays
    }
  }
}

TEST(OmplPathSimplifier, GivenTheSafetyDistanceItKeepsEachLinkAsFarAsTheSmootherKeepsIt) {
  // Unconstrained, PathSimplifier brings human_clutter's links to 8.2 mm and bomb_robot_clutter's tracks into
  // the dividing wall (the certificate refuses that path); required to keep what our smoother keeps at the
  // least (1 cm, or the raw path's least where less), it does, and both certify.
  for (const char* name : {"human_clutter", "bomb_robot_clutter"}) {
    SCOPED_TRACE(name);
    const Problem p = load_problem(test::kData + "/problems/" + std::string(name) + ".yaml");
    const CollisionWorld world(*p.figure, p.scene.environment, p.scene.allowed);
    PlanResult planned = plan(p, PlannerSettings{}, world);
    ASSERT_EQ(planned.status, "solved");
    PlanResult plain = planned, keeping = planned;
    for (PlanResult* r : {&plain, &keeping})
      apply_smoother(world, 0.01, "ompl",
                     [&](const PathCertifier& c, const std::vector<Eigen::VectorXd>& t) {
                       return simplify_with_ompl(c, t, 0.05, 1, r == &keeping ? 0.01 : 0.0);
                     },
                     *r);
    EXPECT_TRUE(plain.smoothing != "ompl" || plain.metrics.min_clearance_m < 0.009) << plain.smoothing;
    ASSERT_EQ(keeping.smoothing, "ompl");  // not rejected
    EXPECT_TRUE(keeping.certified);
    EXPECT_LT(keeping.metrics.length_rad, 0.9 * planned.metrics.length_rad);
    const PathCertifier certifier(world, world.full_query(), 0.01);
    const ClearanceRequirements asked =
        clearance_requirements(world, world.full_query(), planned.trajectory, 0.01, 0.05, 0.06);
    const ClearanceRequirements kept =
        clearance_requirements(world, world.full_query(), keeping.trajectory, 0.01, 0.05, 0.06);
    for (size_t l = 0; l < asked.kept.size(); ++l) EXPECT_GE(kept.kept[l], asked.kept[l] - 1e-3) << "link " << l;
  }
}

}  // namespace
}  // namespace anthroplan
