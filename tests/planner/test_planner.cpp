// The Cspace-group planner on constructed trees and on the shipped problems.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <filesystem>
#include <functional>
#include <sstream>

#include "collision/collision_fixtures.h"
#include "io/result_record.h"
#include "model/urdf_loader.h"
#include "planner/planner.h"
#include "test_support.h"

namespace anthroplan {
namespace {

using test::TempDir;

/// A random tree of box links: a trunk with `branches` chains of 2-5 revolute joints each, axes and
/// origins drawn from the seed.
std::string random_tree_urdf(uint64_t seed, int branches) {
  Rng rng(seed);
  std::ostringstream u;
  u << "<robot name=\"tree\">\n<link name=\"trunk\"><collision><geometry><box size=\"0.2 0.2 0.2\"/></geometry></collision></link>\n";
  int joint = 0;
  const char* axes[] = {"1 0 0", "0 1 0", "0 0 1"};
  for (int b = 0; b < branches; ++b) {
    std::string parent = "trunk";
    const int length = 2 + static_cast<int>(rng.uniform(0, 4));
    for (int k = 0; k < length; ++k, ++joint) {
      const std::string link = "b" + std::to_string(b) + "_l" + std::to_string(k);
      u << "<link name=\"" << link << "\"><collision><origin xyz=\"0.1 0 0\"/><geometry><box size=\"0.15 0.04 0.04\"/></geometry></collision></link>\n";
      u << "<joint name=\"j" << joint << "\" type=\"revolute\"><parent link=\"" << parent << "\"/><child link=\"" << link
        << "\"/><origin xyz=\"" << (k == 0 ? 0.0 : 0.2) << " " << (k == 0 ? rng.uniform(-0.1, 0.1) : 0.0) << " "
        << (k == 0 ? rng.uniform(-0.1, 0.1) : 0.0) << "\" rpy=\"0 0 " << (k == 0 ? 2 * M_PI * b / branches : 0.0)
        << "\"/><axis xyz=\"" << axes[static_cast<int>(rng.uniform(0, 3))] << "\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
      parent = link;
    }
  }
  u << "</robot>\n";
  return u.str();
}

Problem free_problem(const std::string& urdf, uint64_t seed, BaseSpec base = {}) {
  Problem p;
  p.name = "tree";
  p.figure_source.urdf_path = urdf;
  p.figure_source.base = base;
  p.figure = std::make_shared<const Figure>(load_figure(p.figure_source));
  Rng rng(seed);
  p.start = p.figure->neutral_configuration();
  p.goal = p.start;
  for (int d = 0; d < p.figure->dof_count(); ++d) p.goal[d] = rng.uniform(0.5 * p.figure->lower(d), 0.5 * p.figure->upper(d));
  return p;
}

/// The planner's progress lines, kept, and how many hold a text.
struct ProgressLines {
  std::vector<std::string> lines;
  std::function<void(const std::string&)> sink() {
    return [this](const std::string& line) { lines.push_back(line); };
  }
  long count(const std::string& what) const {
    return std::count_if(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(what) != std::string::npos; });
  }
};

/// Lazy cell search settings, with progress lines into `log`.
PlannerSettings lazy_cells(ProgressLines& log) {
  PlannerSettings s;
  s.search.search = GroupSearchSettings::Search::cells;
  s.search.evaluation = GroupSearchSettings::Evaluation::lazy;
  s.progress = log.sink();
  return s;
}

TEST(Playback, RecoversEveryJointFromTheFinalParameterOnRandomTrees) {
  TempDir dir;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    for (int jpg : {1, 2, 3}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", joints per group " + std::to_string(jpg));
      BaseSpec base;
      if (seed % 2 == 0) {
        base.type = BaseSpec::Type::planar;
        base.x_lo = -1; base.x_hi = 1; base.y_lo = -1; base.y_hi = 1;
      }
      const Problem p = free_problem(dir.file("tree" + std::to_string(seed) + ".urdf", random_tree_urdf(seed, 1 + seed % 3)), seed, base);
      PlannerSettings s;
      s.grouping.joints_per_group = jpg;
      s.resolution = 12;
      const PlanResult r = plan(p, s);
      ASSERT_EQ(r.status, "solved") << r.failure_reason;
      ASSERT_TRUE(r.certified);
      // Every joint reaches its goal, starts at its start, stays in its limits, and moves in small steps.
      EXPECT_LT((r.trajectory.front() - p.start).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((r.trajectory.back() - p.goal).cwiseAbs().maxCoeff(), 1e-12);
      for (size_t i = 0; i < r.trajectory.size(); ++i) {
        EXPECT_TRUE(p.figure->within_limits(r.trajectory[i], 1e-6));
        if (i > 0) {
          EXPECT_LE((r.trajectory[i] - r.trajectory[i - 1]).cwiseAbs().maxCoeff(), s.playback_step + 1e-12);
        }
      }
      // Every group's path starts at t = 0 and ends at t = 1 of its predecessor.
      for (const auto& g : r.groups)
        if (g.spec.has_parameter) {
          EXPECT_DOUBLE_EQ(g.path.front()[0], 0.0);
          EXPECT_DOUBLE_EQ(g.path.back()[0], 1.0);
        }
    }
  }
}

TEST(Grouping, DerivedDepthFirstRightArmLeftArmHeadThenLegs) {
  FigureSource fs;
  fs.urdf_path = test::kData + "/figures/human.urdf";
  fs.base.type = BaseSpec::Type::planar_z;
  fs.base.x_lo = -1; fs.base.x_hi = 1; fs.base.y_lo = -1; fs.base.y_hi = 1; fs.base.z_lo = -0.2; fs.base.z_hi = 0;
  const Figure f = load_figure(fs);
  const auto groups = derive_groups(f, {});
  ASSERT_GE(groups.size(), 10u);
  EXPECT_EQ(groups[0].branch, "base");
  EXPECT_FALSE(groups[0].has_parameter);
  EXPECT_EQ(groups[0].dofs.size(), 3u);  // base_x, base_y, base_yaw; base_z joins the spine
  std::vector<std::string> order;
  for (const auto& g : groups)
    if (order.empty() || order.back() != g.branch) order.push_back(g.branch);
  EXPECT_EQ(order, (std::vector<std::string>{"base", "spine", "right_arm", "left_arm", "head", "right_leg", "left_leg"}));
  int dofs = 0;
  for (const auto& g : groups) {
    dofs += static_cast<int>(g.dofs.size());
    if (g.branch != "base") {
      EXPECT_LE(g.dofs.size(), 3u);
      EXPECT_FALSE(g.links.empty()) << "a group that moves no geometry";  // e.g. the wrist joins the hand
    }
    EXPECT_TRUE(g.has_parameter || &g == &groups[0]);
  }
  EXPECT_EQ(dofs, f.dof_count());
  GroupingSettings head_first;
  head_first.branch_order = {"head", "left_arm", "right_arm"};
  const auto other = derive_groups(f, head_first);
  std::vector<std::string> order2;
  for (const auto& g : other)
    if (order2.empty() || order2.back() != g.branch) order2.push_back(g.branch);
  EXPECT_EQ(order2[2], "head");
  EXPECT_EQ(order2[3], "left_arm");
}

TEST(Planner, EveryShippedProblemIsSolvedWithACertifiedTrajectory) {
  int problems = 0;
  for (const auto& path : test::shipped_problems()) {
    const std::string name = path.stem().string();
    SCOPED_TRACE(name);
    ++problems;
    const Problem p = load_problem(path.string());
    PlannerSettings s;
    const PlanResult r = plan(p, s);
    ASSERT_EQ(r.status, "solved") << r.failure_reason;
    EXPECT_TRUE(r.certified);
    EXPECT_LE(r.certified_max_step, s.certify_step + 1e-12);
    EXPECT_EQ(r.certified_max_step == 0.0, r.certified_continuous);
    EXPECT_GE(r.metrics.min_clearance_m, -1e-6);
    ASSERT_GE(r.trajectory.size(), 2u);
    EXPECT_LE((r.trajectory.front() - p.start).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE((r.trajectory.back() - p.goal).cwiseAbs().maxCoeff(), 1e-9);
    for (const auto& q : r.trajectory) EXPECT_TRUE(p.figure->within_limits(q, 1e-9));
    const std::string json = result_record_json(p, name, s, r);
    EXPECT_NE(json.find("\"status\":\"solved\""), std::string::npos);
    EXPECT_NE(json.find("\"format\":\"anthroplan-result/1\""), std::string::npos);
  }
  EXPECT_GE(problems, 8);
}

TEST(Planner, TheTwoAperturesNeedTheLocalRepairAndItIsDeterministic) {
  const Problem p = load_problem(test::kData + "/problems/two_apertures.yaml");
  PlannerSettings s;
  std::vector<std::string> lines;
  s.progress = [&](const std::string& line) { lines.push_back(line); };
  const PlanResult a = plan(p, s);
  ASSERT_EQ(a.status, "solved") << a.failure_reason;
  EXPECT_GT(a.repairs, 0);
  // The right arm's guess with the later joints moving: the left arm's straight line meets the wall
  // whatever the right arm does, which one check per slice of t shows before any cell is classified.
  EXPECT_TRUE(std::any_of(lines.begin(), lines.end(), [](const std::string& l) {
    return l.find("(0 cells classified): the later groups' links collide at t = ") != std::string::npos &&
           l.find("whatever the group's joints") != std::string::npos;
  }));
  s.progress = nullptr;
  const PlanResult b = plan(p, s);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (size_t i = 0; i < a.trajectory.size(); ++i) EXPECT_EQ(a.trajectory[i], b.trajectory[i]);
  s.repair = false;
  s.time_limit_s = 5;  // unsolved either way: by the budget, or by the clock while re-planning finer
  const PlanResult without = plan(p, s);
  EXPECT_NE(without.status, "solved");
  EXPECT_FALSE(without.failure_reason.empty());
}

TEST(Planner, AGraspThatSkimsACanIsRepairedLocallyOrReplannedOnFinerGrids) {
  // MotionBenchMaker bookshelf easy 0052: the left gripper's goal is millimetres from a can. The groups' path
  // fails its certificate at nine places along the approach. With the default repair budget each is repaired
  // locally; with a budget of 8 the planner re-plans, and neither more clearance nor local repair fixes the
  // new path, but the finer grids do (before the region search: the cell search's plans come first); with a
  // temporal parameter, which searches cells alone, too.
  const Problem p = test::baxter_problem(test::kMbmEasy, 52);
  ProgressLines log;
  PlannerSettings s = lazy_cells(log);
  s.time_limit_s = 30;
  auto replanned_at = [&](const std::string& what) { return log.count(what) > 0; };
  const PlanResult repaired = plan(p, s);
  ASSERT_EQ(repaired.status, "solved") << repaired.failure_reason;
  EXPECT_TRUE(repaired.certified);
  EXPECT_GT(repaired.repairs, 8);
  EXPECT_LE(repaired.repairs, s.repair_budget);
  EXPECT_FALSE(replanned_at("re-planning"));

  log.lines.clear();
  s.repair_budget = 8;
  const PlanResult r = plan(p, s);
  ASSERT_EQ(r.status, "solved") << r.failure_reason;
  EXPECT_TRUE(r.certified);
  EXPECT_EQ(r.trajectory.front(), p.start);
  EXPECT_EQ(r.trajectory.back(), p.goal);
  EXPECT_TRUE(replanned_at("re-planning with clearance 4, 48 cells per axis"));
  EXPECT_FALSE(replanned_at("region search"));

  log.lines.clear();
  s.search.temporal = true;
  const PlanResult temporal = plan(p, s);
  ASSERT_EQ(temporal.status, "solved") << temporal.failure_reason;
  EXPECT_TRUE(temporal.certified);
  EXPECT_TRUE(replanned_at("re-planning with clearance 4, 48 cells per axis"));
  EXPECT_FALSE(replanned_at("region search"));
}

TEST(Planner, WhereEveryPlanOfOneSearchFailsItsCertificateTheOtherSearchPlansAgain) {
  // MotionBenchMaker bookshelf easy 0001 with lazy cells and seed 3: in all four plans of the cell search (as
  // set, with more clearance, on finer grids) the left wrist's group finds no way, takes its straight motion,
  // and the local repair cannot fix it; the region search leads the arm elsewhere, and its first plan
  // certifies. (Seed 1's repair succeeds in the cell search's first plan.)
  const Problem p = test::baxter_problem(test::kMbmEasy, 1);
  ProgressLines log;
  PlannerSettings s = lazy_cells(log);
  s.seed = 3;
  s.time_limit_s = 60;
  auto count = [&](const std::string& what) { return log.count(what); };
  const PlanResult r = plan(p, s);
  ASSERT_EQ(r.status, "solved") << r.failure_reason;
  EXPECT_TRUE(r.certified);
  EXPECT_EQ(r.trajectory.front(), p.start);
  EXPECT_EQ(r.trajectory.back(), p.goal);
  EXPECT_EQ(count("re-planning"), 4);
  EXPECT_EQ(count("re-planning with clearance 4, 72 cells per axis"), 1);
  EXPECT_EQ(count("re-planning with the region search, clearance 2, 32 cells per axis"), 1);
  EXPECT_EQ(count("re-planning with the cell search"), 0);
  EXPECT_EQ(r.plans, 5);
  EXPECT_EQ(r.last_plan_search.search, GroupSearchSettings::Search::regions);
  EXPECT_EQ(r.last_plan_search.evaluation, GroupSearchSettings::Evaluation::eager);
  EXPECT_EQ(r.last_plan_search.clearance_cells, 2);
  EXPECT_EQ(r.last_plan_resolution, 32);
  // Deterministic: planned again, the same trajectory.
  log.lines.clear();
  const PlanResult again = plan(p, s);
  ASSERT_EQ(again.status, "solved");
  EXPECT_EQ(again.trajectory, r.trajectory);
  // Without the other search the four plans of the cell search are all there is.
  log.lines.clear();
  s.replan_other_search = false;
  const PlanResult alone = plan(p, s);
  EXPECT_NE(alone.status, "solved");
  EXPECT_EQ(count("region search"), 0);
  EXPECT_EQ(alone.plans, 4);
  EXPECT_EQ(alone.last_plan_search.search, GroupSearchSettings::Search::cells);
  EXPECT_EQ(alone.last_plan_resolution, 72);
}

TEST(Planner, TheRegionSearchReplansWithTheLazyCellSearchBeforeItsFinerGrids) {
  // Generated human_aperture medium 0001 with the region search and seed 3: the first plan's trajectory fails
  // its certificate (a hand against the wall) and so does the one with more clearance; the lazy cell search's
  // first plan certifies, long before the region search's 48-cell grids would have been classified.
  const Problem p = load_problem(test::kData + "/generated/human_aperture-medium/0001.yaml");
  ProgressLines log;
  PlannerSettings s;
  s.seed = 3;
  s.time_limit_s = 60;
  s.progress = log.sink();
  const PlanResult r = plan(p, s);
  ASSERT_EQ(r.status, "solved") << r.failure_reason;
  EXPECT_TRUE(r.certified);
  EXPECT_GE(r.plans, 3);
  EXPECT_LE(r.plans, 4);
  EXPECT_EQ(r.last_plan_search.search, GroupSearchSettings::Search::cells);
  EXPECT_EQ(r.last_plan_search.evaluation, GroupSearchSettings::Evaluation::lazy);
  EXPECT_EQ(r.last_plan_resolution, 32);
  EXPECT_EQ(log.count("48 cells per axis"), 0);
}

TEST(Planner, TheBombRobotDrivesPastTheBallInsteadOfTurningAboutToKeepTwoCells) {
  // bomb_robot_simple with the cell search: at clearance 2 the base group's only path turns the robot about
  // (yaw to pi and back) to keep two cells from the wall; the path at clearance 1, half as long, drives past.
  const Problem p = load_problem(test::kData + "/problems/bomb_robot_simple.yaml");
  const int yaw = p.figure->find_dof("base_yaw");
  PlannerSettings s;
  s.search.search = GroupSearchSettings::Search::cells;
  s.search.evaluation = GroupSearchSettings::Evaluation::lazy;
  auto largest_yaw = [&](const PlanResult& r) {
    double m = 0;
    for (const auto& q : r.trajectory) m = std::max(m, std::abs(q[yaw]));
    return m;
  };
  const PlanResult straight = plan(p, s);
  ASSERT_EQ(straight.status, "solved") << straight.failure_reason;
  EXPECT_TRUE(straight.certified);
  EXPECT_EQ(straight.groups[0].clearance_cells_used, 1);
  EXPECT_LE(largest_yaw(straight), p.goal[yaw] + 1e-9);
  s.search.clearance_detour = 0;  // the paper's rule alone
  const PlanResult about = plan(p, s);
  ASSERT_EQ(about.status, "solved") << about.failure_reason;
  EXPECT_EQ(about.groups[0].clearance_cells_used, 2);
  EXPECT_GT(largest_yaw(about), 2.5);
  EXPECT_LT(straight.metrics.length_rad, 0.5 * about.metrics.length_rad);
}

TEST(Planner, LookaheadGuessesThatCannotDifferInWhatBlocksThemAreSkipped) {
  // The base group's first guess fails: upright (the waist's start and goal), the torso meets the lintel.
  // The other guesses move only the arms (their start and goal differ), and the search without the arms'
  // links finds no way either, so neither is tried.
  const Problem p = load_problem(test::kData + "/problems/bomb_robot_clutter.yaml");
  PlannerSettings s;
  std::vector<std::string> lines;
  s.progress = [&](const std::string& line) { lines.push_back(line); };
  const PlanResult r = plan(p, s);
  ASSERT_EQ(r.status, "solved") << r.failure_reason;
  auto said = [&](const std::string& text) {
    return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(said("group 0: no path with the later joints moving"));
  EXPECT_TRUE(said("group 0: the later joints' other poses cannot help"));
  EXPECT_FALSE(said("group 0: no path with the later joints at their goal"));
  EXPECT_FALSE(said("group 0: no path with the later joints at their start"));
}

TEST(Planner, BlockClassificationChangesNothingButTheWork) {
  const Problem p = load_problem(test::kData + "/problems/bomb_robot_simple.yaml");
  PlannerSettings s;
  s.resolution = 24;
  const PlanResult with = plan(p, s);
  s.block_classification = false;
  const PlanResult without = plan(p, s);
  ASSERT_EQ(with.status, "solved");
  ASSERT_EQ(with.trajectory.size(), without.trajectory.size());
  for (size_t i = 0; i < with.trajectory.size(); ++i) EXPECT_EQ(with.trajectory[i], without.trajectory[i]);
  ASSERT_EQ(with.groups.size(), without.groups.size());
  for (size_t g = 0; g < with.groups.size(); ++g) EXPECT_EQ(with.groups[g].free_fraction, without.groups[g].free_fraction);
}

TEST(Planner, ThreadCountAndEvaluationOrderDoNotChangeTheResult) {
  const Problem p = load_problem(test::kData + "/problems/bomb_robot_simple.yaml");
  PlannerSettings s;
  s.resolution = 20;
  s.search.search = GroupSearchSettings::Search::cells;
  s.search.threads = 1;
  const PlanResult one = plan(p, s);
  s.search.threads = 2;
  const PlanResult two = plan(p, s);
  s.search.evaluation = GroupSearchSettings::Evaluation::lazy;
  const PlanResult lazy = plan(p, s);
  ASSERT_EQ(one.status, "solved");
  ASSERT_EQ(one.trajectory.size(), two.trajectory.size());
  ASSERT_EQ(one.trajectory.size(), lazy.trajectory.size());
  for (size_t i = 0; i < one.trajectory.size(); ++i) {
    EXPECT_EQ(one.trajectory[i], two.trajectory[i]);
    EXPECT_EQ(one.trajectory[i], lazy.trajectory[i]);
  }
  EXPECT_LT(lazy.cells, one.cells);
  EXPECT_EQ(one.cells, two.cells);
  EXPECT_EQ(one.collision_checks, two.collision_checks);
}

TEST(Planner, TheCheckCountRepeatsWhereCertificatesFailAndAreRepaired) {
  // two_apertures' first trajectory fails its certificate twice; the certificates run on two threads, and
  // what one thread checks past the other's collision is not counted.
  const Problem p = load_problem(test::kData + "/problems/two_apertures.yaml");
  PlannerSettings s;
  s.search.search = GroupSearchSettings::Search::cells;
  s.search.evaluation = GroupSearchSettings::Evaluation::lazy;
  const PlanResult first = plan(p, s);
  ASSERT_EQ(first.status, "solved");
  EXPECT_GE(first.repairs, 1);
  for (int run = 0; run < 3; ++run) {
    const PlanResult again = plan(p, s);
    EXPECT_EQ(again.collision_checks, first.collision_checks);
    EXPECT_EQ(again.trajectory, first.trajectory);
  }
}

TEST(Planner, TheBombRobotBendsForwardUnderTheLintel) {
  const Problem p = load_problem(test::kData + "/problems/bomb_robot_clutter.yaml");
  const PlanResult r = plan(p, PlannerSettings{});
  ASSERT_EQ(r.status, "solved") << r.failure_reason;
  const int x = p.figure->find_dof("base_x"), pitch = p.figure->find_dof("waist_pitch");
  double bend_at_wall = 0;
  for (const auto& q : r.trajectory)
    if (std::abs(q[x] - 1.5) < 0.1) bend_at_wall = std::max(bend_at_wall, q[pitch]);
  EXPECT_GT(bend_at_wall, 0.5);  // the 1.39 m robot passes a 1.15 m opening only bent forward
  EXPECT_TRUE(r.certified);
}

TEST(Planner, ThePapersThirteenGroupSchemeFromAGroupsFile) {
  const Problem p = load_problem(test::kData + "/problems/bomb_robot_clutter_paper_groups.yaml");
  ASSERT_EQ(p.groups.size(), 13u);
  const PlanResult r = plan(p, PlannerSettings{});
  ASSERT_EQ(r.status, "solved") << r.failure_reason;
  EXPECT_TRUE(r.certified);
  ASSERT_EQ(r.groups.size(), 13u);
  EXPECT_EQ(r.groups[2].spec.dofs.size(), 1u);  // waist_roll alone, as in the paper
  EXPECT_EQ(r.groups[12].spec.dofs, std::vector<int>{p.figure->find_dof("head_tilt")});
}

/// Adds an axis-aligned box obstacle to the problem's scene.
void add_box(Problem& p, const char* id, const Vec3& centre, const Vec3& size) {
  Obstacle o;
  o.id = id;
  o.shapes.push_back({Shape::box(size), pose_from_xyz_rpy(centre, Vec3::Zero())});
  p.scene.environment.obstacles.push_back(o);
}

/// A mobile base (a 0.3 m box) carrying a disc of radius 0.35 m on a vertical arm joint, to cross from x = -2 to
/// x = 2 past a block with two corridors: the straight north one (0.4 m wide: the base fits, the disc does
/// not) and a detour through the south one (1.6 m wide).
Problem two_corridor_problem(const TempDir& dir) {
  Problem p;
  p.name = "two_corridors";
  p.figure_source.urdf_path = dir.file("carrier.urdf", R"(<robot name="carrier">
  <link name="base_link"><collision><origin xyz="0 0 0.1"/><geometry><box size="0.3 0.3 0.2"/></geometry></collision></link>
  <link name="disc"><collision><origin xyz="0 0 0.35"/><geometry><cylinder radius="0.35" length="0.05"/></geometry></collision></link>
  <joint name="arm" type="revolute"><parent link="base_link"/><child link="disc"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/></joint>
</robot>
)");
  p.figure_source.base.type = BaseSpec::Type::planar;
  p.figure_source.base.x_lo = -2.5;
  p.figure_source.base.x_hi = 2.5;
  p.figure_source.base.y_lo = -2.3;
  p.figure_source.base.y_hi = 1.1;
  p.figure = std::make_shared<const Figure>(load_figure(p.figure_source));
  auto wall = [&](const char* id, Vec3 centre, Vec3 size) { add_box(p, id, centre, size); };
  wall("block", {0, 0, 0.5}, {2, 0.8, 1});
  wall("north_wall", {0, 0.9, 0.5}, {2, 0.2, 1});
  wall("south_wall", {0, -2.1, 0.5}, {2, 0.2, 1});
  p.start = p.figure->neutral_configuration();
  p.start[p.figure->find_dof("base_x")] = -2.0;
  p.start[p.figure->find_dof("base_y")] = 0.6;
  p.goal = p.start;
  p.goal[p.figure->find_dof("base_x")] = 2.0;
  p.goal[p.figure->find_dof("arm")] = 0.5;
  return p;
}

/// The same carrier between two corridors equally wide (1.6 m): the north one, on the straight way, under an
/// overhang 0.25 m above the floor that the base passes under and the disc does not; the south one open.
Problem overhang_problem(const TempDir& dir) {
  Problem p = two_corridor_problem(dir);
  p.name = "overhang";
  p.figure_source.base.y_hi = 2.3;
  p.figure = std::make_shared<const Figure>(load_figure(p.figure_source));
  p.scene.environment.obstacles.clear();
  auto wall = [&](const char* id, Vec3 centre, Vec3 size) { add_box(p, id, centre, size); };
  wall("block", {0, 0, 0.5}, {2, 0.8, 1});
  wall("north_wall", {0, 2.1, 0.5}, {2, 0.2, 1});
  wall("south_wall", {0, -2.1, 0.5}, {2, 0.2, 1});
  wall("overhang", {0, 1.2, 0.625}, {2, 1.6, 0.75});
  p.start = p.figure->neutral_configuration();
  p.start[p.figure->find_dof("base_x")] = -2.0;
  p.start[p.figure->find_dof("base_y")] = 1.2;
  p.goal = p.start;
  p.goal[p.figure->find_dof("base_x")] = 2.0;
  p.goal[p.figure->find_dof("arm")] = 0.5;
  return p;
}

// Backtracking that needs a different way, not another clearance or search: the base's first path runs under
// the overhang, where the disc cannot follow; clearance and search variants find the same corridor again (it is
// as wide as the other), and only the variant that keeps away from the failed path takes the south corridor.
TEST(Planner, BacktrackingFindsADifferentWayWhereClearanceAndSearchCannot) {
  TempDir dir;
  const Problem p = overhang_problem(dir);
  PlannerSettings s;
  s.lookahead = false;  // the paper's groups: the base does not see the disc
  s.repair = false;     // only backtracking can solve it
  ProgressLines log;
  s.progress = log.sink();
  const PlanResult r = plan(p, s);
  ASSERT_EQ(r.status, "solved") << r.failure_reason;
  EXPECT_TRUE(r.certified);
  EXPECT_GE(r.backtracks, 4);  // more clearance, the other search, no clearance, then away from the path
  // The first three find the base's north path again, from which the disc's group failed: counted as the
  // backtracks they would take, not searched again.
  EXPECT_EQ(log.count("group 0: the same path as an earlier variant's"), 3);
  EXPECT_EQ(log.count("group 1: goal region unreachable"), 1);
  s.progress = nullptr;
  double least_y = 1e9;
  for (const auto& q : r.trajectory) least_y = std::min(least_y, q[p.figure->find_dof("base_y")]);
  EXPECT_LT(least_y, -0.4);  // through the south corridor
  s.backtrack_budget = 3;    // the three variants before it: no way through
  EXPECT_EQ(plan(p, s).status, "no_path");
}

TEST(Planner, AConstructedProblemThatNeedsBacktracking) {
  TempDir dir;
  const Problem p = two_corridor_problem(dir);
  PlannerSettings s;
  s.lookahead = false;  // the paper's groups: the base does not see the disc
  s.repair = false;     // no straight-motion fallback: only backtracking can solve it
  s.search.search = GroupSearchSettings::Search::cells;
  s.search.clearance_cells = 0;  // the shortest path for the base: the north corridor
  const PlanResult r = plan(p, s);
  ASSERT_EQ(r.status, "solved") << r.failure_reason;
  EXPECT_TRUE(r.certified);
  EXPECT_GT(r.backtracks, 0);
  double least_y = 1e9;
  for (const auto& q : r.trajectory) least_y = std::min(least_y, q[p.figure->find_dof("base_y")]);
  EXPECT_LT(least_y, -0.4);  // through the south corridor
  s.backtrack_budget = 0;
  const PlanResult without = plan(p, s);
  EXPECT_EQ(without.status, "no_path");
  EXPECT_EQ(without.failure_group, 1);  // the disc's group: the base went north
  EXPECT_NE(without.failure_reason.find("backtracking budget spent"), std::string::npos);
}

TEST(Planner, EveryFirstGroupLinkageOfFigureThreePlansAndCertifies) {
  const Problem p = load_problem(test::kData + "/problems/bomb_robot_simple.yaml");
  PlannerSettings s;
  const PlanResult own = plan(p, s);
  ASSERT_EQ(own.status, "solved");
  for (FirstGroupLinkage l : {FirstGroupLinkage::full_torso, FirstGroupLinkage::upright_thickness,
                              FirstGroupLinkage::minimum_dimension}) {
    SCOPED_TRACE(first_group_linkage_name(l));
    s.first_group_linkage = l;
    const PlanResult r = plan(p, s);
    ASSERT_EQ(r.status, "solved") << r.failure_reason;
    EXPECT_TRUE(r.certified);
    ASSERT_FALSE(r.groups.empty());
    EXPECT_NE(r.groups[0].path, own.groups[0].path);  // the base group checks the linkage, not the lookahead
    EXPECT_EQ(parse_first_group_linkage(first_group_linkage_name(l)), l);
  }
  EXPECT_THROW(parse_first_group_linkage("whole_body"), std::invalid_argument);
}

/// Where the base group's path (x, y, yaw) crosses the plane x = x0 (the first crossing); NaN if it does not.
double crossing_y(const std::vector<std::vector<double>>& path, double x0) {
  for (size_t i = 1; i < path.size(); ++i) {
    const double a = path[i - 1][0] - x0, b = path[i][0] - x0;
    if (a * b <= 0 && a != b) return path[i - 1][1] + a / (a - b) * (path[i][1] - path[i - 1][1]);
  }
  return std::nan("");
}

// three_doorways: a lintel at 0.95 m straight ahead, a slot as wide as the torso is thick to the right, a
// full-height doorway to the left. Each linkage of Figure 3 takes its own: the column of the smallest dimension
// ducks under the lintel, the upright column passes the slot, the full torso needs the tall doorway.
TEST(Planner, TheThreeLinkagesOfFigureThreeTakeThreeDifferentDoorways) {
  const Problem p = load_problem(test::kData + "/problems/three_doorways.yaml");
  const std::pair<FirstGroupLinkage, std::pair<double, double>> cases[] = {
      {FirstGroupLinkage::minimum_dimension, {-0.6, 0.6}},       // A, under the lintel
      {FirstGroupLinkage::upright_thickness, {-1.77, -1.38}},    // B, through the slot
      {FirstGroupLinkage::full_torso, {1.125, 2.325}}};          // C, the tall doorway
  for (const auto& [linkage, doorway] : cases) {
    SCOPED_TRACE(first_group_linkage_name(linkage));
    PlannerSettings s;
    s.first_group_linkage = linkage;
    const PlanResult r = plan(p, s);
    ASSERT_EQ(r.status, "solved") << r.failure_reason;
    EXPECT_TRUE(r.certified);
    ASSERT_FALSE(r.groups.empty());
    const double y = crossing_y(r.groups[0].path, 2.0);
    EXPECT_GT(y, doorway.first);
    EXPECT_LT(y, doorway.second);
  }
}

/// Groups whose path moves the preceding group's parameter t backwards somewhere (back-up motion).
int groups_backing_up(const PlanResult& r) {
  int n = 0;
  for (const GroupOutcome& g : r.groups) {
    if (!g.spec.has_parameter) continue;
    bool back = false;
    for (size_t i = 1; i < g.path.size(); ++i) back = back || g.path[i][0] < g.path[i - 1][0] - 1e-12;
    n += back;
  }
  return n;
}

// The whole planner with either parameter: box_reach backs up somewhere when it may (nontemporal, the
// default), and never with a temporal parameter, solving and certifying both ways.
TEST(Planner, ATemporalParameterNeverBacksUpWhereTheNontemporalOneDoes) {
  const Problem p = load_problem(test::kData + "/problems/box_reach.yaml");
  PlannerSettings s;
  const PlanResult free_t = plan(p, s);
  ASSERT_EQ(free_t.status, "solved") << free_t.failure_reason;
  EXPECT_TRUE(free_t.certified);
  EXPECT_GE(groups_backing_up(free_t), 1);
  s.search.temporal = true;
  const PlanResult temporal = plan(p, s);
  ASSERT_EQ(temporal.status, "solved") << temporal.failure_reason;
  EXPECT_TRUE(temporal.certified);
  EXPECT_EQ(groups_backing_up(temporal), 0);
}

TEST(Planner, AFreeStraightMotionIsThePlanAndOtherwiseTheGroupsPlanAsWithoutTheOffer) {
  // human_simple: the straight start-goal motion is free; it is the plan, certified, no group searched.
  const Problem simple = load_problem(test::kData + "/problems/human_simple.yaml");
  PlannerSettings s;
  const PlanResult direct = plan(simple, s);
  ASSERT_EQ(direct.status, "solved");
  EXPECT_TRUE(direct.direct);
  EXPECT_TRUE(direct.certified);
  EXPECT_TRUE(direct.groups.empty());
  EXPECT_EQ(direct.cells, 0);
  EXPECT_EQ(direct.trajectory.front(), simple.start);
  EXPECT_EQ(direct.trajectory.back(), simple.goal);
  const Eigen::VectorXd line = simple.goal - simple.start;
  for (size_t i = 1; i < direct.trajectory.size(); ++i) {
    EXPECT_LE((direct.trajectory[i] - direct.trajectory[i - 1]).cwiseAbs().maxCoeff(), s.playback_step + 1e-12);
    const Eigen::VectorXd off = direct.trajectory[i] - simple.start;
    EXPECT_LE((off - off.dot(line) / line.squaredNorm() * line).norm(), 1e-12);  // on the line
  }
  s.direct_first = false;  // the paper's groups alone
  const PlanResult groups = plan(simple, s);
  ASSERT_EQ(groups.status, "solved");
  EXPECT_FALSE(groups.direct);
  EXPECT_GE(groups.groups.size(), 10u);
  // human_clutter: the straight motion collides; the groups' plan is the one made without the offer.
  const Problem clutter = load_problem(test::kData + "/problems/human_clutter.yaml");
  const PlanResult offered = plan(clutter, PlannerSettings{});
  const PlanResult not_offered = plan(clutter, s);
  ASSERT_EQ(offered.status, "solved");
  EXPECT_FALSE(offered.direct);
  EXPECT_EQ(offered.trajectory, not_offered.trajectory);
}

TEST(Planner, StartInCollisionIsAResultNotAnError) {
  Problem p = load_problem(test::kData + "/problems/human_simple.yaml");
  p.start[p.figure->find_dof("base_x")] = 0.8;  // inside the table
  const PlanResult r = plan(p, PlannerSettings{});
  EXPECT_EQ(r.status, "start_in_collision");
}

}  // namespace
}  // namespace anthroplan
