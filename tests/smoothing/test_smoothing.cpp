// The smoothing stage: its gradients, its certificate, its determinism, and what it does to the shipped plans.
#include <gtest/gtest.h>

#include <filesystem>

#include "collision/collision_fixtures.h"
#include "collision/motion_bound.h"
#include "planner/planner.h"
#include "scene/problem.h"
#include "smoothing/smooth_plan.h"
#include "smoothing/waypoint_problem.h"
#include "test_support.h"

namespace anthroplan {
namespace {

struct Planned {
  Problem problem;
  std::unique_ptr<CollisionWorld> world;
  PlanResult result;
  explicit Planned(const std::string& name) : problem(load_problem(test::kData + "/problems/" + name + ".yaml")) {
    world = std::make_unique<CollisionWorld>(*problem.figure, problem.scene.environment, problem.scene.allowed);
    result = plan(problem, PlannerSettings{}, *world);
  }
};

/// A MotionBenchMaker Baxter problem (bookshelf easy `n`) planned with lazy cells and `seed`.
struct PlannedBaxter {
  Problem problem;
  std::unique_ptr<CollisionWorld> world;
  PlannerSettings settings;
  PlanResult result;
  PlannedBaxter(int n, uint64_t seed) : problem(test::baxter_problem(test::kMbmEasy, n)) {
    world = std::make_unique<CollisionWorld>(*problem.figure, problem.scene.environment, problem.scene.allowed);
    settings.search.search = GroupSearchSettings::Search::cells;
    settings.search.evaluation = GroupSearchSettings::Evaluation::lazy;
    settings.seed = seed;
    result = plan(problem, settings, *world);
  }
};

/// A waypoint problem over the planner's trajectory, every DOF that moves active, all links required to keep
/// 5 cm.
WaypointProblem waypoint_problem(const PathCertifier& certifier, const std::vector<Eigen::VectorXd>& path) {
  WaypointProblem wp;
  wp.certifier = &certifier;
  for (size_t i = 0; i < path.size(); i += std::max<size_t>(1, path.size() / 10)) wp.P.push_back(path[i]);
  wp.P.push_back(path.back());
  const Figure& f = certifier.world().figure();
  for (int d = 0; d < f.dof_count(); ++d)
    if (std::abs(path.front()[d] - path.back()[d]) > 1e-6) wp.active.push_back(d);
  std::vector<int> links;
  for (int l : certifier.world().full_query().environment_links()) links.push_back(l);
  wp.moving = certifier.world().make_query(links, {});
  wp.required.assign(links.size(), 0.05);
  wp.cutoff = 0.3;
  return wp;
}

std::vector<double> variables(const WaypointProblem& wp) {
  std::vector<double> x;
  for (int k = 1; k + 1 < static_cast<int>(wp.P.size()); ++k)
    for (int d : wp.active) x.push_back(wp.P[k][d]);
  return x;
}

TEST(WaypointProblem, ObjectiveGradientAgreesWithFiniteDifferences) {
  Planned p("bomb_robot_clutter");
  ASSERT_EQ(p.result.status, "solved");
  const PathCertifier certifier(*p.world, p.world->full_query(), 0.01);
  WaypointProblem wp = waypoint_problem(certifier, p.result.trajectory);
  std::vector<double> x = variables(wp), grad(x.size());
  wp.objective(x.data(), grad.data());
  for (size_t i = 0; i < x.size(); i += 3) {
    const double h = 1e-6;
    std::vector<double> xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    const double fd = (wp.objective(xp.data(), nullptr) - wp.objective(xm.data(), nullptr)) / (2 * h);
    EXPECT_NEAR(grad[i], fd, 1e-5 * std::max(1.0, std::abs(fd))) << i;
  }
}

TEST(WaypointProblem, ClearanceGradientAgreesWithFiniteDifferences) {
  Planned p("bomb_robot_clutter");
  ASSERT_EQ(p.result.status, "solved");
  const PathCertifier certifier(*p.world, p.world->full_query(), 0.01);
  const WaypointProblem wp = waypoint_problem(certifier, p.result.trajectory);
  int compared = 0;
  std::vector<double> value, plus, minus;
  std::vector<Eigen::VectorXd> gradients;
  for (size_t k = 1; k + 1 < wp.P.size(); ++k) {
    wp.clearances(wp.P[k], value, &gradients);
    for (size_t l = 0; l < value.size(); ++l) {
      if (!(value[l] < wp.cutoff - 0.05)) continue;  // no witness within reach
      for (size_t a = 0; a < wp.active.size(); ++a) {
        const double h = 1e-6;
        Eigen::VectorXd qp = wp.P[k], qm = wp.P[k];
        qp[wp.active[a]] += h;
        qm[wp.active[a]] -= h;
        wp.clearances(qp, plus, nullptr);
        wp.clearances(qm, minus, nullptr);
        const double fd = (plus[l] - minus[l]) / (2 * h);
        // The lower bound is piecewise smooth: compare where the witness does not switch within +-h.
        if (std::abs((plus[l] - value[l]) - (value[l] - minus[l])) > 1e-9) continue;
        EXPECT_NEAR(gradients[l][a], fd, 1e-4) << "waypoint " << k << " link " << l << " dof " << wp.active[a];
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 20);
}

TEST(WaypointProblem, ClearanceGradientAgreesWithFiniteDifferencesInCollision) {
  // Waypoints on the straight motion of bomb_robot_simple, which drives the robot's front through the ball:
  // links overlap it (sphere covers with their centres outside the ball and inside it), and each one's
  // gradient must still point the way its clearance grows.
  Planned p("bomb_robot_simple");
  ASSERT_EQ(p.result.status, "solved");
  const PathCertifier certifier(*p.world, p.world->full_query(), 0.01);
  std::vector<Eigen::VectorXd> straight;
  for (int k = 0; k <= 120; ++k) straight.push_back(p.problem.start + (p.problem.goal - p.problem.start) * (k / 120.0));
  const WaypointProblem wp = waypoint_problem(certifier, straight);
  int compared = 0;
  std::vector<double> value, plus, minus;
  std::vector<Eigen::VectorXd> gradients;
  for (const Eigen::VectorXd& q : straight) {
    wp.clearances(q, value, &gradients);
    for (size_t l = 0; l < value.size(); ++l) {
      if (!(value[l] < 0)) continue;  // in collision
      for (size_t a = 0; a < wp.active.size(); ++a) {
        const double h = 1e-6;
        Eigen::VectorXd qp = q, qm = q;
        qp[wp.active[a]] += h;
        qm[wp.active[a]] -= h;
        wp.clearances(qp, plus, nullptr);
        wp.clearances(qm, minus, nullptr);
        const double fd = (plus[l] - minus[l]) / (2 * h);
        if (std::abs((plus[l] - value[l]) - (value[l] - minus[l])) > 1e-9) continue;  // the witness switches
        EXPECT_NEAR(gradients[l][a], fd, 1e-4) << "base_x " << q[0] << " link " << l << " dof " << wp.active[a];
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 20);
}

TEST(WaypointProblem, ExtraConstraintPointsLieOnTheirSegmentsWithGradientsThatAgreeWithFiniteDifferences) {
  Planned p("bomb_robot_clutter");
  ASSERT_EQ(p.result.status, "solved");
  const PathCertifier certifier(*p.world, p.world->full_query(), 0.01);
  WaypointProblem wp = waypoint_problem(certifier, p.result.trajectory);
  const int m = static_cast<int>(wp.P.size());
  const int plain = wp.constraints();
  for (int k = 0; k + 1 < m; ++k) wp.extra.emplace_back(k, k % 2 ? 0.25 : 0.875);
  ASSERT_EQ(wp.constraints(), plain + m - 1);
  std::vector<double> x = variables(wp), c(wp.constraints()), g(static_cast<size_t>(wp.constraints()) * x.size());
  wp.constraint_values(x.data(), c.data(), g.data());
  int compared = 0;
  for (int e = 0; e < m - 1; ++e) {
    const auto [k, u] = wp.extra[e];
    const int i = plain + e;
    // The point u of the way along segment k, whichever link falls shortest there.
    EXPECT_DOUBLE_EQ(c[i], wp.shortfall_at((1 - u) * wp.waypoint(x.data(), k) + u * wp.waypoint(x.data(), k + 1)));
    for (size_t j = 0; j < x.size(); ++j) {
      const double h = 1e-6;
      std::vector<double> xp = x, xm = x, cp(c.size()), cm(c.size());
      xp[j] += h;
      xm[j] -= h;
      wp.constraint_values(xp.data(), cp.data(), nullptr);
      wp.constraint_values(xm.data(), cm.data(), nullptr);
      if (std::abs((cp[i] - c[i]) - (c[i] - cm[i])) > 1e-9) continue;  // the worst link or its witness switches
      EXPECT_NEAR(g[static_cast<size_t>(i) * x.size() + j], (cp[i] - cm[i]) / (2 * h), 1e-4) << "point " << i << " variable " << j;
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
}

TEST(WaypointProblem, SplitsIntoPartsThatMoveDisjointSetsOfLinks) {
  // Baxter's arms hang from a torso that does not move: each arm's DOFs move its own links alone, so each arm
  // is a part of its own. The human's base moves every link: its problem is one part.
  const Problem baxter = test::baxter_problem(test::kMbmEasy, 1);
  const CollisionWorld world(*baxter.figure, baxter.scene.environment, baxter.scene.allowed);
  const PathCertifier certifier(world, world.full_query(), 0.01);
  WaypointProblem wp = waypoint_problem(certifier, {baxter.start, baxter.goal});
  wp.active.clear();
  for (int d = 0; d < baxter.figure->dof_count(); ++d) wp.active.push_back(d);
  const MotionBound bound(world);
  const std::vector<DofPart> parts = split_by_links(wp, bound);
  ASSERT_EQ(parts.size(), 2u);
  std::vector<int> part_of_link(baxter.figure->links().size(), -1);
  for (size_t c = 0; c < parts.size(); ++c) {
    ASSERT_EQ(parts[c].dofs.size(), 7u);
    const std::string side = baxter.figure->dof_names()[wp.active[parts[c].dofs[0]]].substr(0, 5);
    for (int a : parts[c].dofs) EXPECT_EQ(baxter.figure->dof_names()[wp.active[a]].substr(0, 5), side);
    EXPECT_FALSE(parts[c].links.empty());
    for (int l : parts[c].links) {
      EXPECT_EQ(part_of_link[l], -1);
      part_of_link[l] = static_cast<int>(c);
    }
  }
  // Every link that an active DOF moves is in the part of that DOF, and in no other.
  for (int l : wp.moving.environment_links())
    for (size_t c = 0; c < parts.size(); ++c)
      for (int a : parts[c].dofs)
        if (bound.coefficients()(l, wp.active[a]) > 0) {
          EXPECT_EQ(part_of_link[l], static_cast<int>(c));
        }

  Planned human("two_apertures");
  const PathCertifier human_certifier(*human.world, human.world->full_query(), 0.01);
  WaypointProblem hp = waypoint_problem(human_certifier, human.result.trajectory);
  hp.active.clear();  // the base among them
  for (int d = 0; d < human.problem.figure->dof_count(); ++d) hp.active.push_back(d);
  const std::vector<DofPart> one = split_by_links(hp, MotionBound(*human.world));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].dofs.size(), hp.active.size());
}

TEST(Smoothing, TheStraightStartTakesTheDirectWayWhereTheShortcutPathTurnsHalfRound) {
  // bomb_robot_simple: the planner's base path turns the robot half round on its way past a ball, and no
  // shortcut undoes that; the optimizer's straight start, pushed out of the ball, drives past it without
  // turning.
  Planned simple("bomb_robot_simple");
  ASSERT_EQ(simple.result.status, "solved");
  PlanResult a = simple.result;
  smooth_plan(*simple.world, 0.01, SmoothingSettings{}, a);
  EXPECT_TRUE(a.smoothing_straight_start);
  EXPECT_TRUE(a.certified);
  EXPECT_LT(a.metrics.length_rad, 0.5 * a.raw_metrics.length_rad);
  EXPECT_LT(a.metrics.smoothness, 0.2 * a.raw_metrics.smoothness);
}

TEST(Smoothing, IsCertifiedWithinLimitsDeterministicAndBetterOnEveryShippedPlan) {
  int problems = 0;
  for (const auto& path : test::shipped_problems()) {
    const std::string name = path.stem().string();
    SCOPED_TRACE(name);
    ++problems;
    Planned p(name);
    ASSERT_EQ(p.result.status, "solved");
    SmoothingSettings s;
    PlanResult a = p.result, b = p.result;
    smooth_plan(*p.world, 0.01, s, a);
    smooth_plan(*p.world, 0.01, s, b);
    EXPECT_EQ(a.smoothing, "nlopt");
    EXPECT_TRUE(a.certified);
    ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
    for (size_t i = 0; i < a.trajectory.size(); ++i) EXPECT_EQ(a.trajectory[i], b.trajectory[i]);
    // An independent replay of the smoothed trajectory at 0.005 steps with the exact backend.
    FigureState state;
    for (size_t i = 0; i + 1 < a.trajectory.size(); ++i) {
      const Eigen::VectorXd& qa = a.trajectory[i];
      const Eigen::VectorXd& qb = a.trajectory[i + 1];
      EXPECT_TRUE(p.problem.figure->within_limits(qa, 1e-9));
      const int steps = std::max(1, static_cast<int>(std::ceil((qb - qa).cwiseAbs().maxCoeff() / 0.005)));
      for (int k = 0; k <= steps; ++k) {
        forward_kinematics(*p.problem.figure, qa + (qb - qa) * (double(k) / steps), state);
        ASSERT_FALSE(p.world->in_collision_exact(state, p.world->full_query())) << "segment " << i;
      }
    }
    EXPECT_LE((a.trajectory.front() - p.problem.start).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE((a.trajectory.back() - p.problem.goal).cwiseAbs().maxCoeff(), 1e-12);
    if (p.result.direct) {  // the plan is the straight line already (human_simple): returned as it is
      EXPECT_EQ(a.trajectory, p.result.trajectory);
      EXPECT_EQ(a.smoothing_evaluations, 0);
      EXPECT_EQ(a.metrics.length_rad, a.raw_metrics.length_rad);
    } else {
      EXPECT_LT(a.metrics.smoothness, a.raw_metrics.smoothness);
      EXPECT_LT(a.metrics.length_rad, a.raw_metrics.length_rad);
    }
    EXPECT_GE(a.metrics.min_clearance_m, std::min(s.safety_distance_m, a.raw_metrics.min_clearance_m) - 1.5e-3);
  }
  EXPECT_GE(problems, 8);
}

TEST(Smoothing, ItsOwnCertificateIsOneThatTheWholeCertificateConfirms) {
  // The smoother certifies each segment of the path it resamples; where it says the resampled trajectory is
  // proven continuously, certify_trajectory on that trajectory must find it free as well.
  int own = 0;
  for (const auto& path : test::shipped_problems()) {
    const std::string name = path.stem().string();
    SCOPED_TRACE(name);
    Planned p(name);
    ASSERT_EQ(p.result.status, "solved");
    const PathCertifier certifier(*p.world, p.world->full_query(), 0.01);
    const SmoothingResult s = smooth_trajectory(certifier, p.result.trajectory, SmoothingSettings{});
    if (!s.certificate) continue;
    ++own;
    EXPECT_TRUE(s.certificate->certified);
    EXPECT_TRUE(s.certificate->continuous);
    ASSERT_EQ(s.certificate->segments.size() + 1, s.trajectory.size());
    const TrajectoryCertificate whole = certify_trajectory(certifier, s.trajectory);
    EXPECT_TRUE(whole.certified) << whole.contact;
  }
  EXPECT_GE(own, 6);  // every shipped plan but the straight one smooths to a continuously proven path
}

TEST(Smoothing, AnOptimizedSegmentThatFailsTheCertificateGoesBackAndTheRestIsKept) {
  // MotionBenchMaker bookshelf easy 0007, lazy cells, seed 8: three optimized segments fail the certificate
  // (the optimizer sees the environment alone, each arm on its own); they go back to their unsmoothed form and
  // the rest of the smoothing stands. (Re-certified by the quicker segment check, which may miss a collision
  // thinner than its grid, easy 0004 with seed 8 had passed, then failed the certificate afterwards, and the
  // planner's path was returned.)
  PlannedBaxter b(7, 8);
  PlanResult& r = b.result;
  ASSERT_EQ(r.status, "solved") << r.failure_reason;
  SmoothingSettings s;
  s.seed = 8;
  smooth_plan(*b.world, b.settings.certify_step, s, r);
  EXPECT_EQ(r.smoothing, "nlopt");  // not "nlopt (rejected: ...)"
  EXPECT_TRUE(r.certified);
  EXPECT_GT(r.smoothing_reverted, 0);
  EXPECT_LT(r.metrics.length_rad, 0.5 * r.raw_metrics.length_rad);
}

TEST(Smoothing, AShortcutSegmentThatFailsTheCertificateIsRepairedAndTheSmoothingStands) {
  // MotionBenchMaker bookshelf easy 0001, lazy cells, seed 8: a segment of the shortcut path (taken by the
  // quicker segment check) has the right gripper's finger through the left one's, which the certificate finds
  // when the smoothed path's segments are certified. It has no unsmoothed form to go back to; before, the
  // smoothed path failed its certificate and the planner's 77 rad path was returned. It is repaired locally.
  const PlannedBaxter b(1, 8);
  const PlanResult& r = b.result;
  ASSERT_EQ(r.status, "solved") << r.failure_reason;
  const PathCertifier certifier(*b.world, b.world->full_query(), b.settings.certify_step);
  SmoothingSettings s;
  s.seed = 8;
  const SmoothingResult out = smooth_trajectory(certifier, r.trajectory, s);
  EXPECT_GT(out.repaired_segments, 0);
  EXPECT_TRUE(certify_trajectory(certifier, out.trajectory).certified);
  EXPECT_LT(path_length(out.trajectory), 0.5 * path_length(r.trajectory));
  for (const Eigen::VectorXd& q : out.trajectory) EXPECT_TRUE(b.problem.figure->within_limits(q, 1e-9));
}

TEST(Smoothing, ASmoothedPathThatFailsItsCertificateIsRejectedAndThePlannersPathKeepsItsMetrics) {
  // A smoother that returns the straight motion through two_apertures' wall: the certificate refutes it, the
  // planner's trajectory stays, and the record's raw metrics are that trajectory's (they were left empty).
  Planned p("two_apertures");
  ASSERT_EQ(p.result.status, "solved");
  PlanResult r = p.result;
  apply_smoother(*p.world, 0.01, "straight",
                 [](const PathCertifier&, const std::vector<Eigen::VectorXd>& t) {
                   SmoothingResult out;
                   out.trajectory = resample_path({t.front(), t.back()}, 0.05);
                   return out;
                 },
                 r);
  EXPECT_EQ(r.smoothing.rfind("straight (rejected: ", 0), 0u) << r.smoothing;
  EXPECT_EQ(r.trajectory, p.result.trajectory);
  EXPECT_EQ(r.raw_metrics.length_rad, r.metrics.length_rad);
  EXPECT_GT(r.raw_metrics.length_rad, 0);
}

TEST(Smoothing, PushesLinksThatRanNearerThanTheEndsAwayToTheEndsClearance) {
  // These plans run nearer an obstacle (a doorway's frame, an aperture's) than their start and goal lie to
  // anything (a track's or a foot's 1 cm over the floor): the smoothed path keeps the ends' clearance (up to
  // the safety distance) between the optimizer's constraint points too, to 1 um (the least clearance is a lower
  // bound within 0.01 mm: metrics/path_metrics.h). Requiring no more than each link's own least clearance, as
  // the smoother once did, the first two came to 8.7 mm (ends 10 mm) and 6.4 mm (ends 11.9 mm); with
  // constraints at the waypoints and the segments' midpoints alone, two_apertures came to 5.2 mm and
  // human48_two_apertures to 7.6 mm; with those and the dips between them, but within the optimizer's
  // constraint tolerance (10 um) alone, two_apertures came to 8 um short of 1 cm.
  for (const std::string name : {"three_doorways", "human48_two_apertures", "two_apertures"}) {
    SCOPED_TRACE(name);
    Planned p(name);
    ASSERT_EQ(p.result.status, "solved");
    double ends = 1.0;
    for (const Eigen::VectorXd* q : {&p.problem.start, &p.problem.goal}) {
      FigureState state;
      forward_kinematics(*p.problem.figure, *q, state);
      std::vector<DistanceBound> bounds;
      p.world->link_clearance_lower_bounds(state, p.world->full_query(), 0.1, bounds);
      for (const DistanceBound& b : bounds) ends = std::min(ends, b.lower_m);
    }
    SmoothingSettings s;
    PlanResult a = p.result;
    smooth_plan(*p.world, 0.01, s, a);
    ASSERT_TRUE(a.certified);
    const double wanted = std::min(s.safety_distance_m, ends);
    EXPECT_LT(a.raw_metrics.min_clearance_m, wanted - 1e-3);
    EXPECT_GE(a.metrics.min_clearance_m, wanted - 1e-6);
  }
}

TEST(PartialShortcuts, ShortenOneJointAtATimeKeepTheEndsAndTheCertificate) {
  const Planned planned("box_reach");
  ASSERT_EQ(planned.result.status, "solved");
  const PathCertifier certifier(*planned.world, planned.world->full_query(), 0.01);
  std::vector<Eigen::VectorXd> path = resample_path(planned.result.trajectory, 0.2);
  const std::vector<Eigen::VectorXd> before = path;
  Rng rng(3);
  const int taken = partial_shortcut_path(certifier, path, 200, 16, 0.02, rng);
  EXPECT_GT(taken, 0);
  ASSERT_EQ(path.size(), before.size());
  EXPECT_EQ(path.front(), before.front());
  EXPECT_EQ(path.back(), before.back());
  EXPECT_LT(path_length(path), path_length(before) - 1e-6);
  EXPECT_TRUE(certify_trajectory(certifier, path).certified);
  Rng again(3);
  std::vector<Eigen::VectorXd> repeat = before;
  partial_shortcut_path(certifier, repeat, 200, 16, 0.02, again);
  EXPECT_EQ(repeat, path);  // deterministic for a seed
}

TEST(PartialShortcuts, CollinearPointsAreDroppedAndCornersKept) {
  std::vector<Eigen::VectorXd> p{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 2), Eigen::Vector2d(3, 2),
                                 Eigen::Vector2d(4, 2)};
  drop_collinear_points(p);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[1], Eigen::VectorXd(Eigen::Vector2d(2, 2)));
  std::vector<Eigen::VectorXd> two{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)};
  drop_collinear_points(two);
  EXPECT_EQ(two.size(), 2u);
}

TEST(Smoothing, NoneLeavesThePlanAsItIsAndShortcutOnlyShortens) {
  Planned p("bomb_robot_simple");
  ASSERT_EQ(p.result.status, "solved");
  SmoothingSettings s;
  s.method = SmoothingSettings::Method::none;
  PlanResult none = p.result;
  smooth_plan(*p.world, 0.01, s, none);
  EXPECT_EQ(none.trajectory, p.result.trajectory);
  s.method = SmoothingSettings::Method::shortcut;
  PlanResult cut = p.result;
  smooth_plan(*p.world, 0.01, s, cut);
  EXPECT_TRUE(cut.certified);
  EXPECT_LT(cut.metrics.length_rad, cut.raw_metrics.length_rad);
  EXPECT_EQ(cut.smoothing_evaluations, 0);
  EXPECT_THROW(parse_smoothing_method("spline"), std::invalid_argument);
}

}  // namespace
}  // namespace anthroplan
