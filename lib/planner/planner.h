#pragma once
/// The Cspace-group planner of Ching and Badler: the sequential algorithm along each branch, the control
/// algorithm over the tree (depth first, each group parameterized by the path of the group planned before
/// it — the paper's re-parameterization), playback of the whole-body motion from the last parameter,
/// backtracking, and certification of the result by the collision world.
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "collision/collision_world.h"
#include "cspace/group_search.h"
#include "metrics/path_metrics.h"
#include "planner/grouping.h"
#include "scene/problem.h"

namespace anthroplan {

/// What the first group (the base point: x, y, yaw) checks, after the paper's Figure 3. `own_links`: the
/// links that group moves (with lookahead, the later groups' too); `full_torso` (3b): also the spine's links
/// in their start posture, so that the torso need not move; `upright_thickness` (3c): a vertical column as
/// thick as the upright torso (its smaller horizontal extent) and as tall, so that the torso may have to
/// turn; `minimum_dimension` (3d): a column of the torso's smallest extent at its bottom, so that the torso
/// may have to bend (the paper's Figure 4).
enum class FirstGroupLinkage { own_links, full_torso, upright_thickness, minimum_dimension };
const char* first_group_linkage_name(FirstGroupLinkage l);
/// @throws std::invalid_argument for another name.
FirstGroupLinkage parse_first_group_linkage(const std::string& name);

/// One group's Cspace as the planner searched it: what `--dump-cspace` writes (io/cspace_dump.h).
struct GroupSnapshot {
  int group = 0;
  const GroupSpec* spec = nullptr;
  const CspaceGrid* grid = nullptr;
  const GroupSearchResult* result = nullptr;
  bool lookahead = false;
  /// How the path was found: "regions" or "cells" (a search of the grid), or "straight_line" (the
  /// lookahead's straight-line guess was free; the grid was classified for the snapshot only).
  const char* method = "regions";
};

struct PlannerSettings {
  GroupingSettings grouping;
  FirstGroupLinkage first_group_linkage = FirstGroupLinkage::own_links;
  int resolution = 32;               ///< cells per axis of every group grid
  GroupSearchSettings search;        ///< clearance variable, parameter interpretation, search, evaluation
  int backtrack_budget = 12;         ///< re-plans of earlier groups allowed after a group finds no path
  /// Beyond the paper: a group also checks the links of the groups after it, their joints on the straight
  /// line from start to goal at the preceding parameter, so that (say) the wrist's path leaves room for the
  /// hand. Groups that find no path this way are retried without it (a backtracking variant).
  bool lookahead = true;
  /// A lookahead guess gives up once it has classified this fraction of its group's grid (at least 2,048
  /// cells) with lazy evaluation, or in the lazy probe that precedes an eager search. 0: no budget.
  double lookahead_cell_fraction = 0.0;
  /// Beyond the paper: a group that finds no path within the backtracking budget takes its straight-line
  /// motion, and the certificate's local repair (local_repair.h) fixes the collisions of the whole-body
  /// trajectory; without it such a problem is unsolved.
  bool repair = true;
  /// Local repairs of one trajectory's certificate failures, at most, before the planner re-plans (with more
  /// clearance, finer grids and the other search: planner.cpp, plan_by_groups). A grasp's approach that
  /// skims an object fails its certificate at many places along the stretch, each repaired in a small
  /// window: MotionBenchMaker bookshelf easy 1-100 with
  /// the region search needed up to 18 (at 8, ten of them re-planned, on grids of up to 72^3 cells).
  int repair_budget = 32;
  /// Beyond the paper: re-plans after certification failures also try the other search (the cell search
  /// with lazy evaluation for the region search, the region search for the cell search), before the finer
  /// grids (planner.cpp, plan_by_groups). Off: every plan searches as `search` says (for ablations of the
  /// searches).
  bool replan_other_search = true;
  /// Beyond the paper: before any group is searched, the straight joint-space motion from start to goal is
  /// offered to the certificate; when it passes, it is the plan (no grid is built). Off: the groups always
  /// plan (the paper's algorithm alone).
  bool direct_first = true;
  /// Classify blocks of cells at once where the motion bound proves them free (same map, maybe faster).
  bool block_classification = true;
  double playback_step = 0.05;       ///< largest joint change (rad, or m for base translations) between points
  double certify_step = 0.01;        ///< where the motion bound cannot decide, pieces are checked at this step
  double time_limit_s = 60.0;
  uint64_t seed = 1;                 ///< seeds the local repair sampler: same seed, same result
  /// Called with one line per planned group (and per backtrack); may be empty.
  std::function<void(const std::string&)> progress;
  /// Called after every search of a group's Cspace (a group searched again, after backtracking or with
  /// another guess, calls it again); may be empty. With it, searches keep their region decomposition.
  std::function<void(const GroupSnapshot&)> on_group_search;
};

struct GroupOutcome {
  GroupSpec spec;
  std::vector<int> resolution;
  double free_fraction = 0.0;
  std::vector<std::vector<double>> path;  ///< (t, q...) or (q...) for a group without parameter
  int clearance_cells_used = -1;
  int regions = 0;
  int64_t cells_classified = 0;
  bool assumed = false;  ///< no path found: the straight-line motion was taken for local repair
};

struct PlanResult {
  std::string planner = "cgroups";  ///< "cgroups" (this planner) or "ompl:NAME" (baselines/ompl_planner.h)
  std::string status = "no_path";  ///< solved, no_path, start_in_collision, goal_in_collision, timeout
  int failure_group = -1;
  std::string failure_reason;
  std::vector<Eigen::VectorXd> trajectory;  ///< start first, goal last
  bool certified = false;
  bool certified_continuous = false;  ///< every segment proven by the motion bound (no discrete fallback)
  double certified_max_step = 0.0;    ///< largest step checked discretely; 0 when continuous
  int repairs = 0;                    ///< segments replaced by local repair after a failed certificate
  bool direct = false;                ///< the straight start-goal motion was certified (direct_first): no groups
  /// Plans made by groups (the first and its re-plans; 0 when the straight motion was the plan), and the
  /// search, evaluation, clearance and resolution of the last of them (the one the trajectory comes from).
  int plans = 0;
  GroupSearchSettings last_plan_search;
  int last_plan_resolution = 0;
  double time_total_s = 0, time_cspace_s = 0, time_search_s = 0, time_certify_s = 0;  ///< cspace: eager classification
  uint64_t collision_checks = 0;
  int64_t cells = 0;
  int regions = 0, backtracks = 0;
  std::vector<GroupOutcome> groups;
  PathMetrics metrics;             ///< of the trajectory returned (after smoothing, when it ran)
  /// Smoothing (smoothing/smooth_plan.h), when it ran: the method, the metrics before it, its work.
  std::string smoothing = "none";
  PathMetrics raw_metrics;
  double time_smoothing_s = 0.0;
  int smoothing_shortcuts = 0, smoothing_partial_shortcuts = 0, smoothing_evaluations = 0, smoothing_reverted = 0;
  std::string smoothing_stop;        ///< why the optimizer stopped (NLopt's return code), when it ran
  bool smoothing_straight_start = false;  ///< the optimizer's straight start gave the path (smoothing.h)
};

/// The groups the planner plans, in order: the problem's groups file when it has one, else derived from the
/// figure's tree with `grouping`.
std::vector<GroupSpec> planning_groups(const Problem& problem, const GroupingSettings& grouping);

/// "start_in_collision" or "goal_in_collision" (exact test) when the problem's start or goal collides, else
/// "no_path": where every planner's result begins.
std::string endpoint_status(const Problem& problem, const CollisionWorld& world);

/// Plans the problem. Expected failures are results (status and failure); misuse throws
/// std::invalid_argument (e.g. a joint in no group whose start and goal differ).
PlanResult plan(const Problem& problem, const PlannerSettings& settings);
/// The same in a collision world the caller owns (of the problem's figure, environment and allowed
/// collisions), so that later stages (smoothing) reuse what it prepared.
PlanResult plan(const Problem& problem, const PlannerSettings& settings, const CollisionWorld& world);

}  // namespace anthroplan
