#include "planner/planner.h"

#include "core/zeroed_array.h"
#include "collision/path_certificate.h"
#include "planner/local_repair.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

namespace anthroplan {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// A group's path normalized by arc length (in axis-range units): its parameter t in [0, 1].
struct ParameterizedPath {
  std::vector<std::vector<double>> points;
  std::vector<double> s;  // cumulative normalized length in [0, 1]

  ParameterizedPath(std::vector<std::vector<double>> pts, const std::vector<GridAxis>& axes) : points(std::move(pts)) {
    s.assign(points.size(), 0.0);
    for (size_t i = 1; i < points.size(); ++i) {
      double d = 0;
      for (size_t a = 0; a < axes.size(); ++a) d += std::pow((points[i][a] - points[i - 1][a]) / (axes[a].hi - axes[a].lo), 2);
      s[i] = s[i - 1] + std::sqrt(d);
    }
    const double total = s.back();
    for (double& v : s) v = total > 0 ? v / total : 0.0;
  }

  /// Widens [lo, hi] (per axis) to hold every point of the path with parameter in [t0, t1] (exact: the path
  /// is piecewise linear in t).
  void range(double t0, double t1, std::vector<double>& lo, std::vector<double>& hi) const {
    auto hold = [&](const std::vector<double>& p) {
      for (size_t a = 0; a < p.size(); ++a) {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    };
    lo.assign(points.front().size(), std::numeric_limits<double>::infinity());
    hi.assign(points.front().size(), -std::numeric_limits<double>::infinity());
    hold(at(t0));
    hold(at(t1));
    for (size_t i = 0; i < points.size(); ++i)
      if (s[i] > t0 && s[i] < t1) hold(points[i]);
  }

  std::vector<double> at(double t) const {
    std::vector<double> p(points.front().size());
    at(t, p.data());
    return p;
  }

  /// The same into out[0 .. points' size), without allocating (the cell tests' inner loop).
  void at(double t, double* out) const {
    const size_t n = points.front().size();
    if (points.size() == 1 || t <= 0 || s.back() <= 0) {  // a path that does not move
      std::copy_n(points.front().begin(), n, out);
      return;
    }
    if (t >= 1) {
      std::copy_n(points.back().begin(), n, out);
      return;
    }
    const size_t i = std::min<size_t>(std::upper_bound(s.begin(), s.end(), t) - s.begin(), points.size() - 1);
    const double span = s[i] - s[i - 1];
    const double u = span > 0 ? (t - s[i - 1]) / span : 0.0;
    for (size_t a = 0; a < n; ++a) out[a] = points[i - 1][a] + u * (points[i][a] - points[i - 1][a]);
  }
};

class Planner {
 public:
  Planner(const Problem& problem, const PlannerSettings& settings, const CollisionWorld& world)
      : problem_(problem), figure_(*problem.figure), settings_(settings), world_(world), bound_(world_),
        groups_(planning_groups(problem, settings.grouping)) {
    prepare_first_group_linkage();
  }

  PlanResult run() {
    const auto t0 = t0_ = Clock::now();
    PlanResult r;
    r.status = endpoint_status(problem_, world_);
    if (r.status != "no_path") {
      r.time_total_s = seconds_since(t0);
      return r;
    }
    check_ungrouped_joints();
    if (!(settings_.direct_first && certify_direct(r))) plan_by_groups(r, t0);
    // The time to a certified path; measuring it (metrics/path_metrics.h) is not part of planning.
    r.time_total_s = seconds_since(t0);
    if (r.status == "solved") r.metrics = measure_path(world_, r.trajectory);
    r.collision_checks = world_.checks();
    return r;
  }

 private:
  /// The groups plan, and their trajectory is certified; certification failures re-plan. Work already in `r`
  /// (the straight motion's certificate) still counts in its times.
  void plan_by_groups(PlanResult& r, Clock::time_point t0) {
    assumed_failures_.clear();
    // Certification failures (after local repair, when on) re-plan, while the time limit allows: with 2 cells
    // more clearance, then on grids 1.5 and 2.25 times as fine (finer grids leave less between the cell centres
    // that the groups test: a grasp's goal a few millimetres from the object defeats the repair's windows more
    // often than the finer grids), and with the other search (the cell search with lazy evaluation for the
    // region search, the region search for the cell search): the two lead the groups along different paths,
    // and where one leaves a later group no way the other often does. In the order of their cost
    // (kPlanOrder): the region search's finer grids cost it most, so its re-plans try the lazy cell search as
    // set and with clearance before them (generated human_aperture medium 0001 and 0002, seeds 1-10, 10 s:
    // 12 of 20 solved, against 6 with the cell search after all four region plans); the cell search's plans
    // cost less than the region search's, so they all come first (the same family's 0003 with lazy cells is
    // solved by its third or fourth plan in 7-10 s, and the region search's plans before them ran it out of
    // time; MotionBenchMaker easy 0001, lazy cells, seeds 3, 4, 5, 8 and 9: solved by the region search's first
    // plan, the fifth in all). A temporal parameter searches cells either way: it has no other search, and
    // plans four times at most, as without replan_other_search.
    const bool one_search = settings_.search.temporal || !settings_.replan_other_search;
    const int attempts = one_search ? kPlansPerSearch : 2 * kPlansPerSearch;
    for (int attempt = 0; attempt < attempts; ++attempt) {
      // Work of earlier attempts still counts in the times and counts reported.
      PlanResult next;
      next.time_cspace_s = r.time_cspace_s;
      next.time_search_s = r.time_search_s;
      next.time_certify_s = r.time_certify_s;
      next.cells = r.cells;
      const std::string earlier = r.failure_reason;
      r = std::move(next);
      assumed_failures_.clear();
      const bool regions_first = settings_.search.search == GroupSearchSettings::Search::regions;
      const auto [other, variant] = one_search ? PlanVariant{false, attempt} : kPlanOrder[regions_first][attempt];
      GroupSearchSettings search = !other ? settings_.search : other_search(settings_.search);
      if (variant > 0) search.clearance_cells += 2;
      resolution_ = settings_.resolution;
      for (int finer = 1; finer < variant; ++finer) resolution_ = resolution_ * 3 / 2;
      if (attempt > 0 && settings_.progress)
        settings_.progress("certification failed (" + certification_failure_ + "); re-planning with " +
                           (!other                                                  ? ""
                            : search.search == GroupSearchSettings::Search::cells ? "the cell search (lazy), "
                                                                                  : "the region search, ") +
                           "clearance " + std::to_string(search.clearance_cells) + ", " + std::to_string(resolution_) +
                           " cells per axis");
      r.plans = attempt + 1;
      r.last_plan_search = search;
      r.last_plan_resolution = resolution_;
      plan_groups(search, r, t0);
      if (r.status == "timeout" && attempt > 0) r.failure_reason += " while re-planning after: " + earlier;
      if (r.status != "solved") break;
      certify(r);
      if (r.certified) break;
      r.status = "no_path";
      r.failure_reason = "trajectory failed certification at step " + std::to_string(settings_.certify_step) + " (" +
                         certification_failure_ + ")";
    }
    if (r.status != "solved" && !assumed_failures_.empty()) {
      std::string groups;
      for (const auto& f : assumed_failures_) groups += (groups.empty() ? "" : "; ") + f;
      r.failure_reason = groups + "; local repair of the straight-line motion failed: " + r.failure_reason;
    }
  }

  void check_ungrouped_joints() const {
    std::vector<char> grouped(figure_.dof_count(), 0);
    for (const auto& g : groups_)
      for (int d : g.dofs) grouped[d] = 1;
    for (int d = 0; d < figure_.dof_count(); ++d)
      if (!grouped[d] && std::abs(problem_.start[d] - problem_.goal[d]) > 1e-12)
        throw std::invalid_argument("joint '" + figure_.dof_names()[d] + "' is in no group but its start and goal differ");
  }

  /// The group's grid, aligned so that the goal lies on a cell centre: t's centres run from 0 to 1 (both
  /// ends included), a joint's centres are goal + k h inside its limits, h = range / (resolution - 1).
  bool start_equals_goal(const GroupSpec& g) const {
    for (int d : g.dofs)
      if (problem_.start[d] != problem_.goal[d]) return false;
    return true;
  }

  std::vector<GridAxis> axes_of(const GroupSpec& g) const {
    // Four axes (a parameter and three joints) at full resolution would be res^4 cells: half as many per axis,
    // at most 24.
    const int axes_count = static_cast<int>(g.dofs.size()) + (g.has_parameter ? 1 : 0);
    const int n = std::max(2, axes_count >= 4 ? std::min(24, std::max(16, resolution_ / 2)) : resolution_);
    std::vector<GridAxis> axes;
    if (g.has_parameter) axes.push_back({-0.5 / (n - 1), 1.0 + 0.5 / (n - 1), n});
    for (int d : g.dofs) {
      const double lo = figure_.lower(d), hi = figure_.upper(d), goal = problem_.goal[d];
      if (!(hi > lo)) {
        axes.push_back({lo - 0.5e-9, lo + 0.5e-9, 1});
        continue;
      }
      const double h = (hi - lo) / (n - 1);
      const int k_lo = static_cast<int>(std::ceil((lo - goal) / h - 1e-9));
      const int k_hi = static_cast<int>(std::floor((hi - goal) / h + 1e-9));
      axes.push_back({goal + (k_lo - 0.5) * h, goal + (k_hi + 0.5) * h, k_hi - k_lo + 1});
    }
    return axes;
  }

  /// How far a point of group g's Cspace is along the motion, in [0, 1], for lookahead: its parameter, or
  /// for a group without one its distance from its start over the sum of its distances from start and goal
  /// (joints scaled by their ranges).
  double progress(const GroupSpec& g, const std::vector<double>& p) const {
    if (g.has_parameter) return std::clamp(p[0], 0.0, 1.0);
    double to_start = 0, to_goal = 0;
    for (size_t i = 0; i < g.dofs.size(); ++i) {
      const int d = g.dofs[i];
      const double span = std::max(1e-9, figure_.upper(d) - figure_.lower(d));
      to_start += std::pow((p[i] - problem_.start[d]) / span, 2);
      to_goal += std::pow((p[i] - problem_.goal[d]) / span, 2);
    }
    to_start = std::sqrt(to_start);
    to_goal = std::sqrt(to_goal);
    return to_start + to_goal > 0 ? to_start / (to_start + to_goal) : 0.0;
  }

  /// Whether the points path[a..b] are all free (`forbidden` false), settled from the first on. With a block
  /// test, runs of points are first given to it as the box that holds them: a run it proves free is passed
  /// and the next run is twice as long; one it cannot settle is halved, and below kMinLineRun points each
  /// point is checked alone (a block test costs a few checks).
  static bool samples_free(const std::vector<std::vector<double>>& path, int a, int b,
                           const std::function<bool(const std::vector<double>&)>& forbidden, const BlockTest& block_test) {
    constexpr int kMinLineRun = 8;
    int run = block_test ? 2 * kMinLineRun : 0;
    std::vector<double> lo, hi, centre, half;
    for (int i = a; i <= b;) {
      const int n = std::min(run, b - i + 1);
      if (n < kMinLineRun) {
        for (const int end = std::min(b, i + kMinLineRun - 1); i <= end; ++i)
          if (forbidden(path[i])) return false;
        run = block_test ? 2 * kMinLineRun : 0;
        continue;
      }
      lo = hi = path[i];
      for (int m = i + 1; m < i + n; ++m)
        for (size_t j = 0; j < lo.size(); ++j) {
          lo[j] = std::min(lo[j], path[m][j]);
          hi[j] = std::max(hi[j], path[m][j]);
        }
      centre.resize(lo.size());
      half.resize(lo.size());
      for (size_t j = 0; j < lo.size(); ++j) {
        centre[j] = 0.5 * (lo[j] + hi[j]);
        half[j] = 0.5 * (hi[j] - lo[j]);
      }
      const BlockVerdict verdict = block_test(centre, half);
      if (verdict == BlockVerdict::forbidden) return false;
      if (verdict == BlockVerdict::free) {
        i += n;
        run = 2 * n;
      } else {
        run = n / 2;
      }
    }
    return true;
  }

  /// The motion group k's joints were assumed to make while earlier groups planned with lookahead: the
  /// straight line from start to goal at the preceding group's progress (t from 0 to 1 at 4 x resolution
  /// samples). With lookahead, when that motion is free at those samples it is group k's path: no grid
  /// needed. A group that finds no path at all may also take it unchecked (`forbidden` null), for the
  /// local repair to fix. With a block test, runs of samples are settled at once by the box that holds them
  /// (a sound test: the verdict is the samples' own), halved where it cannot tell, down to single samples.
  bool assumed_path(int k, const std::vector<double>& from, const std::vector<double>& to,
                    const std::function<bool(const std::vector<double>&)>& forbidden, GroupSearchResult& out,
                    const BlockTest& block_test = nullptr) const {
    std::vector<std::vector<double>> path;
    if (!groups_[k].has_parameter) {
      path = {from, to};
    } else {
      const GroupSpec& prev = groups_[k - 1];
      const int samples = 4 * std::max(2, resolution_);
      for (int i = 0; i <= samples; ++i) {
        const double t = static_cast<double>(i) / samples;
        const double u = progress(prev, paths_[k - 1].at(t));
        std::vector<double> p{t};
        for (size_t j = 1; j < from.size(); ++j) p.push_back(from[j] + u * (to[j] - from[j]));
        path.push_back(std::move(p));
      }
      if (forbidden && !samples_free(path, 1, samples - 1, forbidden, block_test)) return false;
      path.front() = from;
      path.back() = to;
    }
    out = GroupSearchResult{};
    out.found = true;
    out.path = std::move(path);
    out.clearance_cells_used = 0;
    return true;
  }

  /// Writes into q the DOFs of groups 0..k at parameter t of group k.
  void playback(int k, double t, Eigen::VectorXd& q) const {
    for (; k >= 0; --k) {
      double p[4];  // a group's Cspace point: at most four axes (scene/problem.h)
      paths_[k].at(t, p);
      const GroupSpec& g = groups_[k];
      const int off = g.has_parameter ? 1 : 0;
      for (size_t i = 0; i < g.dofs.size(); ++i) q[g.dofs[i]] = p[off + i];
      if (!g.has_parameter) break;
      t = p[0];
    }
  }

  /// The first group's linkage (FirstGroupLinkage): its query, and for the column linkages a figure with the
  /// column added to the root body and a world of it.
  void prepare_first_group_linkage() {
    const FirstGroupLinkage linkage = settings_.first_group_linkage;
    if (linkage == FirstGroupLinkage::own_links || groups_.empty() || groups_[0].branch != "base") return;
    std::vector<int> spine;
    for (const GroupSpec& g : groups_)
      if (g.branch == "spine") spine.insert(spine.end(), g.links.begin(), g.links.end());
    std::vector<int> links = groups_[0].links;
    if (linkage == FirstGroupLinkage::full_torso || spine.empty()) {
      links.insert(links.end(), spine.begin(), spine.end());
      first_query_ = std::make_unique<CollisionQuery>(world_.make_query(links, {}));
      return;
    }
    // The torso's world box in the start posture.
    FigureState state;
    forward_kinematics(figure_, problem_.start, state);
    Aabb box;
    for (int l : spine) {
      const Pose X_WL = link_pose(figure_, state, l);
      for (const PlacedShape& ps : figure_.links()[l].collision)
        for (const Vec3& v : circumscribing_polyhedron(ps.shape).vertices) box.extend(X_WL * (ps.X_FS * v));
    }
    const Vec3 extent = box.hi - box.lo;
    const double thickness = std::min(extent.x(), extent.y());
    const double least = std::min(thickness, extent.z());
    const bool upright = linkage == FirstGroupLinkage::upright_thickness;
    const double height = upright ? extent.z() : least;
    const Vec3 centre(0.5 * (box.lo.x() + box.hi.x()), 0.5 * (box.lo.y() + box.hi.y()), box.lo.z() + 0.5 * height);
    // The body the base joints move (the child of the base group's last joint).
    const int root = figure_.joints()[figure_.dof_joint(groups_[0].dofs.back())].child_body;
    std::vector<Link> all = figure_.links();
    std::vector<Body> bodies = figure_.bodies();
    Link column;
    column.name = "first_group_column";
    column.body = root;
    column.X_BL = state.X_WB[root].inverse() * Pose(Eigen::Translation3d(centre));
    column.collision.push_back({Shape::cylinder(0.5 * (upright ? thickness : least), height), Pose::Identity()});
    bodies[root].links.push_back(static_cast<int>(all.size()));
    all.push_back(column);
    proxy_figure_ = std::make_unique<Figure>(figure_.name(), all, bodies, figure_.joints(),
                                             std::vector<std::pair<std::string, std::string>>{});
    proxy_world_ = std::make_unique<CollisionWorld>(*proxy_figure_, problem_.scene.environment, problem_.scene.allowed);
    links.push_back(static_cast<int>(all.size()) - 1);
    first_query_ = std::make_unique<CollisionQuery>(proxy_world_->make_query(links, {}));
  }

  /// Widens [lo, hi] (per DOF) to hold the values of the DOFs of groups 0..k while group k's parameter runs
  /// over [t0, t1].
  void chain_ranges(int k, double t0, double t1, Eigen::VectorXd& lo, Eigen::VectorXd& hi) const {
    thread_local std::vector<double> plo, phi;  // reused: no allocation per block
    for (; k >= 0; --k) {
      paths_[k].range(std::clamp(t0, 0.0, 1.0), std::clamp(t1, 0.0, 1.0), plo, phi);
      const GroupSpec& g = groups_[k];
      const int off = g.has_parameter ? 1 : 0;
      for (size_t i = 0; i < g.dofs.size(); ++i) {
        lo[g.dofs[i]] = std::min(lo[g.dofs[i]], plo[off + i]);
        hi[g.dofs[i]] = std::max(hi[g.dofs[i]], phi[off + i]);
      }
      if (!g.has_parameter) break;
      t0 = plo[0];
      t1 = phi[0];
    }
  }

  /// Group k's links (with lookahead: also every later group's) against the environment and against every
  /// link already planned or fixed to the world.
  /// Links that keep their start pose in every cell of group k's grid: no DOF that varies there (the group's
  /// own, the earlier groups' along their paths, the lookahead's) moves them. They are where they are in the
  /// start configuration, which is free, so no cell need check them (nor pairs of two of them).
  std::vector<char> still_links(int k, bool lookahead) const {
    const int n = figure_.dof_count();
    std::vector<char> varying(n, 0);
    for (int d : groups_[k].dofs) varying[d] = figure_.upper(d) > figure_.lower(d);
    if (groups_[k].has_parameter) {
      Eigen::VectorXd lo = problem_.start, hi = problem_.start;
      chain_ranges(k - 1, 0.0, 1.0, lo, hi);
      for (int d = 0; d < n; ++d) varying[d] = varying[d] || hi[d] > lo[d];
    }
    if (lookahead)
      for (size_t j = k + 1; j < groups_.size(); ++j)
        for (int d : groups_[j].dofs) varying[d] = varying[d] || problem_.start[d] != problem_.goal[d];
    std::vector<char> still(figure_.links().size(), 1);
    for (size_t l = 0; l < still.size(); ++l)
      for (int d = 0; d < n; ++d)
        if (varying[d] && bound_.coefficients()(static_cast<Eigen::Index>(l), d) > 0) still[l] = 0;
    return still;
  }

  CollisionQuery query_for(int k, bool lookahead) const {
    std::vector<int> group_of_link(figure_.links().size(), -1);  // -1: fixed to the world
    for (size_t g = 0; g < groups_.size(); ++g)
      for (int l : groups_[g].links) group_of_link[l] = static_cast<int>(g);
    const std::vector<char> still = still_links(k, lookahead);
    auto moving = [&](int g) { return lookahead ? g >= k : g == k; };
    std::vector<int> links;
    for (size_t l = 0; l < group_of_link.size(); ++l)
      if (group_of_link[l] >= 0 && moving(group_of_link[l]) && !still[l]) links.push_back(static_cast<int>(l));
    std::vector<std::pair<int, int>> pairs;
    for (auto [a, b] : world_.full_query().self_pairs()) {
      if (still[a] && still[b]) continue;
      const int ga = group_of_link[a], gb = group_of_link[b];
      if ((moving(ga) && (gb <= k || moving(gb))) || (moving(gb) && ga <= k)) pairs.emplace_back(a, b);
    }
    return world_.make_query(links, pairs);
  }

  /// The links and link pairs of query a that b does not check.
  CollisionQuery minus(const CollisionQuery& a, const CollisionQuery& b) const {
    const size_t n = figure_.links().size();
    std::vector<char> in_b_links(n, 0), in_b_pairs(n * n, 0);  // by link, by (first link) * n + second link
    for (int l : b.environment_links()) in_b_links[l] = 1;
    for (auto [x, y] : b.self_pairs()) in_b_pairs[x * n + y] = 1;
    std::vector<int> links;
    std::vector<std::pair<int, int>> pairs;
    for (int l : a.environment_links())
      if (!in_b_links[l]) links.push_back(l);
    for (const auto& pr : a.self_pairs())
      if (!in_b_pairs[pr.first * n + pr.second]) pairs.push_back(pr);
    return world_.make_query(std::move(links), std::move(pairs));
  }

  /// A query split in two: the links and link pairs that none of `dofs` moves, and the rest (a pair is moved
  /// when the DOFs move its links relative to each other: one of them below the pair's common ancestor; a pair's
  /// verdict depends on nothing else). Used twice: with group k's own DOFs, the first part is posed by t alone in its grid
  /// (earlier groups played back, later ones with their lookahead progress) and has one verdict per slice of
  /// t; with the later DOFs whose start and goal differ, the first part is posed alike by every lookahead
  /// guess (the straight line, held at the goal, held at the start).
  struct QuerySplit {
    CollisionQuery unmoved, moved;
    bool unmoved_any = false, moved_any = false;
  };
  QuerySplit split_by_dofs(const CollisionQuery& query, const std::vector<int>& dofs) const {
    const LinkMargins by_dofs = bound_.moved_by(dofs);
    std::vector<int> unmoved_links, moved_links;
    std::vector<std::pair<int, int>> unmoved_pairs, moved_pairs;
    for (int l : query.environment_links()) (by_dofs.any_m[l] > 0 ? moved_links : unmoved_links).push_back(l);
    for (auto [a, b] : query.self_pairs()) (by_dofs.pair_m(a, b) > 0 ? moved_pairs : unmoved_pairs).emplace_back(a, b);
    QuerySplit out;
    out.unmoved_any = !unmoved_links.empty() || !unmoved_pairs.empty();
    out.moved_any = !moved_links.empty() || !moved_pairs.empty();
    out.unmoved = world_.make_query(std::move(unmoved_links), std::move(unmoved_pairs));
    out.moved = world_.make_query(std::move(moved_links), std::move(moved_pairs));
    return out;
  }
  /// The later DOFs whose pose differs between the lookahead guesses of group k.
  std::vector<int> guessed_dofs(int k) const {
    std::vector<int> guessed;
    for (size_t j = k + 1; j < groups_.size(); ++j)
      for (int d : groups_[j].dofs)
        if (problem_.start[d] != problem_.goal[d]) guessed.push_back(d);
    return guessed;
  }

  /// The queries group k checks, with or without lookahead (query_for), and, when checked by parts (see
  /// plan_groups), their parts: the group's own query; the rest split by the group's DOFs (split); the rest
  /// and split.moved split by the later DOFs the lookahead guesses move (alike_rest, alike_slice). They depend
  /// on the group and the lookahead alone: built once per plan, on the group's first visit.
  struct GroupQueries {
    CollisionQuery query, own;
    QuerySplit split, alike_rest, alike_slice;
  };
  const GroupQueries& group_queries(int k, bool lookahead, bool linkage, bool by_parts) {
    std::unique_ptr<GroupQueries>& slot = group_queries_[{k, lookahead}];
    if (slot) return *slot;
    slot = std::make_unique<GroupQueries>();
    GroupQueries& q = *slot;
    q.query = linkage ? *first_query_ : query_for(k, lookahead);
    if (lookahead && by_parts) {
      q.own = query_for(k, false);
      const CollisionQuery rest = minus(q.query, q.own);
      if (groups_[k].has_parameter) q.split = split_by_dofs(rest, groups_[k].dofs);
      const std::vector<int> guessed = guessed_dofs(k);
      q.alike_rest = split_by_dofs(rest, guessed);
      if (q.split.unmoved_any) q.alike_slice = split_by_dofs(q.split.moved, guessed);
    }
    return q;
  }

  void plan_groups(const GroupSearchSettings& base, PlanResult& r, Clock::time_point t0) {
    const int n = static_cast<int>(groups_.size());
    paths_.clear();
    r.groups.clear();
    std::vector<int> variant(n, 0);
    // With lookahead, what later groups' joints are assumed to do: 0 the straight start-goal line, 1 held at
    // their goal, 2 held at their start (each tried when the one before finds no path).
    std::vector<int> pose_mode(n, 0);
    constexpr int kPoseModes = 3;
    // Per lookahead mode: as set; more clearance; the other search; no clearance; away from its last path.
    constexpr int kPerMode = 5;
    constexpr int64_t kMinLookaheadCells = 2048;  // small grids: a lookahead guess may classify them whole
    const int kVariants = settings_.lookahead ? 2 * kPerMode : kPerMode;
    // Each group's last path found, for the variant that keeps away from it.
    std::vector<std::vector<std::vector<double>>> last_path(n);
    // Per group, the paths its variants found since it was last reached from the group before (the earlier
    // groups' paths unchanged since), from each of which the later groups failed, and the backtracks that took
    // (the last one, back to this group, included); and the backtrack count when it found its current path.
    struct FailedPath {
      std::vector<std::vector<double>> path;
      int backtracks;
    };
    std::vector<std::vector<FailedPath>> failed_paths(n);
    std::vector<int> found_at_backtracks(n, 0);
    // Per group, each cell's verdicts, two bits each (0 unknown, 1 free, 2 forbidden; one byte per cell, so
    // that a grid's verdicts take few pages: a page's first touch costs about 12 us on this machine): bits 0-1
    // for the group's own query (query_for(k, false)), shared by its lookahead guesses and its variants;
    // bits 2-3 for the lookahead's links that no later joint with a motion of its own moves (start != goal),
    // which every lookahead guess poses alike. They hold while the earlier groups' paths stay, so they are
    // cleared whenever the group is reached from the one before.
    std::vector<ZeroedArray<uint8_t>> verdicts(n);
    int k = 0;
    while (k < n) {
      if (seconds_since(t0) > settings_.time_limit_s) {
        r.status = "timeout";
        r.failure_group = k;
        r.failure_reason = "time limit reached before group " + std::to_string(k);
        return;
      }
      const GroupSpec& g = groups_[k];
      // Variants for backtracking: as set; more clearance; the other search; no clearance; away from its last
      // path; then, with lookahead, the same five without it.
      // A first group with a linkage of the paper's Figure 3 checks that linkage instead (no lookahead).
      const bool linkage = k == 0 && first_query_ != nullptr;
      const bool lookahead = settings_.lookahead && variant[k] < kVariants / 2 && !linkage;
      GroupSearchSettings s = base;
      const int v = variant[k] % kPerMode;
      if (v == 1) s.clearance_cells += 2;
      if (v == 2) s.search = s.search == GroupSearchSettings::Search::regions ? GroupSearchSettings::Search::cells
                                                                             : GroupSearchSettings::Search::regions;
      if (v == 3) s.clearance_cells = 0;
      // A different way: the regions (or cells) away from the path this group took before, whose later groups
      // found no path; the clearance and search variants above mostly find the same way again.
      if (v == 4) s.avoid_path = last_path[k];
      CspaceGrid grid(axes_of(g));
      if (lookahead && settings_.lookahead_cell_fraction > 0)
        s.max_classified_cells = std::max<int64_t>(
            kMinLookaheadCells,
            static_cast<int64_t>(std::ceil(settings_.lookahead_cell_fraction * static_cast<double>(grid.cell_count()))));
      std::vector<double> from, to;
      if (g.has_parameter) {
        from.push_back(0.0);
        to.push_back(1.0);
      }
      for (int d : g.dofs) {
        from.push_back(problem_.start[d]);
        to.push_back(problem_.goal[d]);
      }
      const CollisionWorld& checker = linkage && proxy_world_ ? *proxy_world_ : world_;
      const bool by_parts = &checker == &world_ && !linkage;
      const GroupQueries& queries = group_queries(k, lookahead, linkage, by_parts);
      const CollisionQuery& query = queries.query;
      const Eigen::VectorXd start = problem_.start;
      std::vector<char> later(figure_.dof_count(), 0);
      for (size_t j = k + 1; j < groups_.size(); ++j)
        for (int d : groups_[j].dofs) later[d] = 1;
      auto configure = [&](const std::vector<double>& p, Eigen::VectorXd& q) {
        q = start;
        const int off = g.has_parameter ? 1 : 0;
        if (lookahead) {  // later joints on the straight line from start to goal, at the preceding parameter
          // (the first group has none: there, its own progress from its start towards its goal); or, as
          // the next guesses, held at their goal, or at their start
          const double u = pose_mode[k] == 0 ? progress(g, p) : pose_mode[k] == 1 ? 1.0 : 0.0;
          for (int d = 0; d < figure_.dof_count(); ++d)
            if (later[d]) q[d] = problem_.start[d] + u * (problem_.goal[d] - problem_.start[d]);
        }
        if (g.has_parameter) playback(k - 1, p[0], q);
        for (size_t i = 0; i < g.dofs.size(); ++i) q[g.dofs[i]] = p[off + i];
      };
      auto configuration = [&](const std::vector<double>& p) {
        Eigen::VectorXd q;
        configure(p, q);
        return q;
      };
      // A cell's verdict, taken apart (each part is an "any pair collides", so the whole is their "or" and
      // the map is the same): the group's own query, remembered per cell across the group's guesses and
      // variants; with lookahead, the rest. Of the rest, with a parameter, the links the group's joints do
      // not move (other branches' later links) are checked once per slice of t: a slice where they collide
      // is forbidden whole, and a cell at a slice's t checks only what is left. Points that represent no
      // cell (the straight line's samples) check the whole query.
      const CollisionQuery& own_query = lookahead ? queries.own : query;
      ZeroedArray<uint8_t>& verdict = verdicts[k];
      if (by_parts && verdict.empty()) verdict.reset(static_cast<size_t>(grid.cell_count()));
      std::vector<double> slice_t;
      std::vector<char> slice_blocked;
      const QuerySplit& split = queries.split;
      if (lookahead && by_parts && g.has_parameter) {
        if (split.unmoved_any) {
          const GridAxis& a = grid.axes()[0];
          for (int i = 0; i < a.cells; ++i) {
            std::vector<double> p = from;
            p[0] = a.lo + (i + 0.5) * (a.hi - a.lo) / a.cells;  // as CspaceGrid::centre
            FigureState state;
            forward_kinematics(figure_, configuration(p), state);
            slice_t.push_back(p[0]);
            slice_blocked.push_back(checker.in_collision(state, split.unmoved));
          }
        }
      }
      // What a cell checks beyond its own query (at a slice's t, what the slice left), split into the part
      // every guess poses alike (its verdict remembered per cell) and the part the guess moves.
      const QuerySplit& alike_rest = queries.alike_rest;
      const QuerySplit no_split;
      const QuerySplit& alike_slice = slice_t.empty() ? no_split : queries.alike_slice;
      // A cell's verdict from its own query and the guesses' common part alone (with `whole`, also the part
      // this guess moves and the slices it blocks): each verdict remembered per cell.
      auto cell_forbidden = [&](const std::vector<double>& p, bool whole) {
        thread_local Eigen::VectorXd config;  // reused: no allocation per cell
        thread_local FigureState state;
        const int64_t cell = by_parts ? grid.represented_cell(p) : -1;
        if (cell < 0) {
          configure(p, config);
          forward_kinematics(figure_, config, state);
          if (whole) return checker.in_collision(state, query);
          return checker.in_collision(state, own_query) || (lookahead && checker.in_collision(state, alike_rest.unmoved));
        }
        const QuerySplit* parts = &alike_rest;
        if (!slice_t.empty()) {
          const GridAxis& a = grid.axes()[0];
          const int i = std::clamp(static_cast<int>(std::floor((p[0] - a.lo) / (a.hi - a.lo) * a.cells)), 0, a.cells - 1);
          if (p[0] == slice_t[i]) {
            if (whole && slice_blocked[i]) return true;
            parts = &alike_slice;
          }
        }
        configure(p, config);
        forward_kinematics(figure_, config, state);
        // Each cell is tested by one thread.
        uint8_t& known = verdict[static_cast<size_t>(cell)];
        if ((known & 3) == 0) known |= checker.in_collision(state, own_query) ? 2 : 1;
        if ((known & 3) == 2) return true;
        if (!lookahead) return false;
        if ((known >> 2) == 0) known |= (checker.in_collision(state, parts->unmoved) ? 2 : 1) << 2;
        if ((known >> 2) == 2) return true;
        return whole && checker.in_collision(state, parts->moved);
      };
      auto forbidden = [&](const std::vector<double>& p) { return cell_forbidden(p, true); };
      // An interior slice forbidden whole cuts the grid in two (every step moves t by at most one slice):
      // the guess fails without a search.
      int cut_slice = -1;
      for (int i = 1; i + 1 < static_cast<int>(slice_blocked.size()) && cut_slice < 0; ++i)
        if (slice_blocked[i]) cut_slice = i;
      // A box of the group's Cspace is free when, at its centre, every checked link keeps more clearance
      // than it can move within the box: its own joints by the box's half-widths, earlier groups' joints as
      // far as their paths take them over the box's range of t, and lookahead joints with their progress.
      // It is forbidden when some link lies deeper in an obstacle (or another link) than it can move: every
      // cell's test checks the whole query, so it says forbidden too.
      auto block_verdict = [&](const std::vector<double>& c, const std::vector<double>& half, bool may_forbid) {
        thread_local Eigen::VectorXd q, lo, hi, dev;  // reused: no allocation per block
        thread_local LinkMargins margins;
        thread_local FigureState state;
        configure(c, q);
        lo = q;
        hi = q;
        const int off = g.has_parameter ? 1 : 0;
        if (g.has_parameter) chain_ranges(k - 1, c[0] - half[0], c[0] + half[0], lo, hi);
        for (size_t i = 0; i < g.dofs.size(); ++i) {
          lo[g.dofs[i]] = std::min(lo[g.dofs[i]], c[off + i] - half[off + i]);
          hi[g.dofs[i]] = std::max(hi[g.dofs[i]], c[off + i] + half[off + i]);
        }
        dev = (hi - q).cwiseMax(q - lo);
        if (lookahead && pose_mode[k] == 0) {
          const double u = progress(g, c);
          const double du = g.has_parameter ? std::max(std::clamp(c[0] + half[0], 0.0, 1.0) - u, u - std::clamp(c[0] - half[0], 0.0, 1.0))
                                            : std::max(u, 1.0 - u);
          for (int d = 0; d < figure_.dof_count(); ++d)
            if (later[d]) dev[d] = std::max(dev[d], std::abs(problem_.goal[d] - problem_.start[d]) * du);
        }
        bound_.link_margins(dev, margins);
        forward_kinematics(figure_, q, state);
        if (world_.clear_by(state, query, margins, false)) return BlockVerdict::free;
        return may_forbid && world_.collides_throughout(state, query, margins) ? BlockVerdict::forbidden
                                                                               : BlockVerdict::unknown;
      };
      auto block_test = [&](const std::vector<double>& c, const std::vector<double>& half) {
        return block_verdict(c, half, true);
      };
      // The straight line's runs of samples lie near its free cells' boundary or far from all obstacles:
      // proving one forbidden seldom happens, so only freedom is tried.
      auto line_block_test = [&](const std::vector<double>& c, const std::vector<double>& half) {
        return block_verdict(c, half, false);
      };
      // (The motion bound is of the planning world: not for a linkage's own world.)
      const bool line_blocks = settings_.block_classification && &checker == &world_;
      const auto tg = Clock::now();
      GroupSearchResult found;
      bool others_hopeless = false;  // the other lookahead guesses cannot find a path either
      int64_t common_cells = 0;      // classified by the search without the links the guesses move
      if (!g.has_parameter && from == to) {  // the first group does not move: its start is its path
        found.found = true;
        found.path = {from, to};
        found.clearance_cells_used = s.clearance_cells;
      } else if (lookahead && pose_mode[k] == 0 && g.has_parameter &&
                 assumed_path(k, from, to, forbidden, found, line_blocks ? BlockTest(line_block_test) : BlockTest())) {
        // The straight line was free: no grid searched. A picture still wants the group's Cspace, so with
        // a snapshot observer the grid is classified for it (after the timing that counts).
        if (settings_.on_group_search) {
          CspaceGrid picture(axes_of(g));
          picture.classify_all(forbidden, s.threads);
          settings_.on_group_search(GroupSnapshot{k, &g, &picture, &found, lookahead, "straight_line"});
        }
      } else if (cut_slice >= 0) {
        std::ostringstream why;
        why << "the later groups' links collide at t = " << slice_t[cut_slice] << " whatever the group's joints";
        found.failure = why.str();
      } else {
        // (The motion bound is of the planning world: not for a linkage's own world.)
        const bool blocks = settings_.block_classification && &checker == &world_;
        s.keep_decomposition = static_cast<bool>(settings_.on_group_search);
        // An eager lookahead guess is first probed by a lazy cell search (within the guess' budget) at
        // clearance 0: a guess that fails then costs what the bidirectional search classifies before one
        // side runs dry, not a whole grid. The probe's cells stay classified for the eager search, which runs
        // only when the probe found a way.
        const bool lazy = s.search == GroupSearchSettings::Search::cells &&
                          s.evaluation == GroupSearchSettings::Evaluation::lazy;
        GroupSearchSettings probe = s;
        probe.search = GroupSearchSettings::Search::cells;
        probe.evaluation = GroupSearchSettings::Evaluation::lazy;
        probe.clearance_cells = 0;
        probe.keep_decomposition = false;
        // Every guess forbids at least what the group's own query and the guesses' common part forbid. Where
        // the guesses differ, the first guess first searches with those alone (their verdicts are remembered
        // for the guesses): when they leave no way, no guess can find one.
        const bool guesses_differ = alike_rest.moved_any || alike_slice.moved_any;
        const bool may_skip = lookahead && pose_mode[k] == 0 && by_parts && s.max_classified_cells == 0;
        bool common_failed = false;
        if (may_skip && guesses_differ) {
          CspaceGrid common(axes_of(g));
          const GroupSearchResult without = search_group(
              common, from, to, [&](const std::vector<double>& p) { return cell_forbidden(p, false); }, probe);
          common_cells = common.classified();
          if (!without.found) {
            common_failed = true;
            found = without;
            found.failure += " without the links the guesses move";
          }
        }
        bool probe_failed = common_failed;
        if (!probe_failed && !lazy && lookahead) {
          found = search_group(grid, from, to, forbidden, probe);
          probe_failed = !found.found;
        }
        if (!probe_failed) found = search_group(grid, from, to, forbidden, s, blocks ? BlockTest(block_test) : BlockTest());
        // Guesses that differ in nothing fail alike.
        if (!found.found && may_skip) others_hopeless = common_failed || !guesses_differ;
        if (settings_.on_group_search)
          settings_.on_group_search(GroupSnapshot{k, &g, &grid, &found, lookahead,
                                                  s.search == GroupSearchSettings::Search::regions ? "regions" : "cells"});
      }
      // Eager classification is the Cspace time; the rest (searches, lazy cells, the lookahead check) search.
      r.time_cspace_s += found.classify_s;
      r.time_search_s += seconds_since(tg) - found.classify_s;
      r.cells += grid.classified() + common_cells;
      // A group left with no path after backtracking takes its assumed straight-line motion, unchecked, and the
      // certificate's local repair is left to fix what collides (reported per group as "assumed").
      bool assumed = false;
      if (!found.found && !lookahead && settings_.repair && !(!g.has_parameter && from == to)) {
        const bool out_of_budget = r.backtracks >= settings_.backtrack_budget;
        int back = k - 1;
        while (back >= 0 && (variant[back] + 1 >= kVariants ||
                             (!groups_[back].has_parameter && start_equals_goal(groups_[back]))))
          --back;
        if (out_of_budget || back < 0) {
          if (settings_.progress) settings_.progress("group " + std::to_string(k) + ": " + found.failure + "; taking its straight-line motion for local repair");
          assumed_failures_.push_back("group " + std::to_string(k) + ": " + found.failure);
          assumed_path(k, from, to, nullptr, found);
          assumed = true;
        }
      }
      // A variant that finds a path the later groups already failed from would have them search and fail
      // alike again (their searches depend on the earlier paths alone), spending as many backtracks: where the
      // budget holds them and this group has a variant left, that is taken as done (the backtracks counted,
      // the next variant tried) instead of done again. The same plan, in less time.
      if (found.found && !assumed) {
        const auto failed = std::find_if(failed_paths[k].begin(), failed_paths[k].end(),
                                         [&](const FailedPath& f) { return f.path == found.path; });
        if (failed != failed_paths[k].end() && variant[k] + 1 < kVariants &&
            r.backtracks + failed->backtracks <= settings_.backtrack_budget) {
          if (settings_.progress)
            settings_.progress("group " + std::to_string(k) + ": the same path as an earlier variant's, from which the "
                               "later groups found none; its next variant");
          r.backtracks += failed->backtracks;
          last_path[k] = found.path;  // as the search again would have left it (the path variant 4 keeps from)
          ++variant[k];
          for (int j = k + 1; j < n; ++j) {
            variant[j] = pose_mode[j] = 0;
            failed_paths[j].clear();
          }
          continue;
        }
      }
      if (found.found) {
        found_at_backtracks[k] = r.backtracks;
        GroupOutcome out;
        out.assumed = assumed;
        out.spec = g;
        for (const auto& a : grid.axes()) out.resolution.push_back(a.cells);
        out.free_fraction = grid.free_fraction();
        out.path = found.path;
        out.clearance_cells_used = found.clearance_cells_used;
        out.regions = found.regions;
        out.cells_classified = grid.classified();
        r.regions += found.regions;
        last_path[k] = found.path;
        paths_.erase(paths_.begin() + k, paths_.end());
        paths_.emplace_back(found.path, grid.axes());
        r.groups.resize(k);
        r.groups.push_back(std::move(out));
        if (settings_.progress) {
          std::ostringstream line;
          line << "group " << k << " (" << g.branch << ", " << g.dofs.size() << " joints): path of " << found.path.size()
               << " points, clearance " << found.clearance_cells_used << " cells, " << grid.classified() << " cells classified";
          settings_.progress(line.str());
        }
        ++k;
        if (k < n) {
          variant[k] = pose_mode[k] = 0;
          verdicts[k].reset(0);
          failed_paths[k].clear();
        }
        continue;
      }
      // A group that finds no path with lookahead tries once without it (the paper's group, not a re-plan of
      // an earlier one: no budget). Its other variants cannot help: the search already relaxes the clearance
      // to 0, and both searches see the same connectivity. So backtrack: the nearest earlier group with a
      // variant left re-plans and the later ones start over. A first group that does not move has no other path.
      if (lookahead) {
        if (settings_.progress)
          settings_.progress("group " + std::to_string(k) + ": no path with the later joints " +
                             (pose_mode[k] == 0 ? "moving" : pose_mode[k] == 1 ? "at their goal" : "at their start") +
                             " (" + std::to_string(grid.classified() + common_cells) + " cells classified): " + found.failure);
        if (others_hopeless) {
          if (settings_.progress)
            settings_.progress("group " + std::to_string(k) + ": the later joints' other poses cannot help (the links they "
                               "move are not what blocks it)");
          variant[k] = kVariants / 2;
        } else if (pose_mode[k] < kPoseModes - 1) {
          ++pose_mode[k];  // the later joints held at their goal, then at their start
        } else {
          variant[k] = kVariants / 2;
        }
        continue;
      }
      if (r.backtracks >= settings_.backtrack_budget) {
        r.status = "no_path";
        r.failure_group = k;
        r.failure_reason = found.failure + " (backtracking budget spent)";
        return;
      }
      ++r.backtracks;
      int back = k - 1;
      auto fixed = [&](int j) { return !groups_[j].has_parameter && start_equals_goal(groups_[j]); };
      while (back >= 0 && (variant[back] + 1 >= kVariants || fixed(back))) --back;
      if (back < 0) {
        r.status = "no_path";
        r.failure_group = k;
        r.failure_reason = found.failure;
        return;
      }
      ++variant[back];
      // The path group `back` holds is one its later groups failed from.
      failed_paths[back].push_back({last_path[back], r.backtracks - found_at_backtracks[back]});
      for (int j = back + 1; j < n; ++j) {
        variant[j] = pose_mode[j] = 0;
        failed_paths[j].clear();
      }
      if (settings_.progress)
        settings_.progress("group " + std::to_string(k) + ": " + found.failure + "; backtracking to group " + std::to_string(back));
      k = back;
    }
    // Playback of the whole figure from the last parameter, sampled so that no joint moves more than
    // playback_step between consecutive points.
    r.status = "solved";
    auto at = [&](double t) {
      Eigen::VectorXd q = problem_.start;
      playback(n - 1, t, q);
      return q;
    };
    std::vector<double> ts{0.0, 1.0};
    for (size_t i = 0; i + 1 < ts.size();) {
      const double max_step = (at(ts[i + 1]) - at(ts[i])).cwiseAbs().maxCoeff();
      if (max_step > settings_.playback_step && ts[i + 1] - ts[i] > 1e-9) ts.insert(ts.begin() + i + 1, 0.5 * (ts[i] + ts[i + 1]));
      else ++i;
    }
    for (double t : ts) r.trajectory.push_back(at(t));
    r.trajectory.front() = problem_.start;
    r.trajectory.back() = problem_.goal;
  }

  /// The straight start-goal motion, resampled at the playback step, as the plan when its certificate
  /// passes. A breadth-first check of the whole segment comes first: it refutes a colliding line in a few
  /// checks. The time counts as certification.
  bool certify_direct(PlanResult& r) const {
    const auto tc = Clock::now();
    const PathCertifier certifier(world_, world_.full_query(), settings_.certify_step);
    bool certified = false;
    if (certifier.segment_free(problem_.start, problem_.goal)) {
      std::vector<Eigen::VectorXd> line = resample_path({problem_.start, problem_.goal}, settings_.playback_step);
      const TrajectoryCertificate c = certify_trajectory(certifier, line);
      if (c.certified) {
        certified = true;
        r.status = "solved";
        r.direct = true;
        r.trajectory = std::move(line);
        r.certified = true;
        r.certified_continuous = c.continuous;
        r.certified_max_step = c.max_discrete_step;
      }
    }
    r.time_certify_s += seconds_since(tc);
    if (settings_.progress)
      settings_.progress(certified ? "the straight motion from start to goal is certified: no group searched"
                                   : "the straight motion from start to goal collides: planning by groups");
    return certified;
  }

  /// Certifies the trajectory (path_certificate.h: the motion bound, with checks at certify_step where it
  /// cannot decide). A segment found in collision is repaired locally (local_repair.h), a few times at most.
  void certify(PlanResult& r) {
    const auto tc = Clock::now();
    const PathCertifier certifier(world_, world_.full_query(), settings_.certify_step);
    std::vector<char> active(figure_.dof_count(), 0);
    for (const auto& q : r.trajectory)
      for (int d = 0; d < figure_.dof_count(); ++d)
        if (std::abs(q[d] - problem_.start[d]) > 1e-12) active[d] = 1;
    Rng rng(settings_.seed);
    RepairSettings repair;
    repair.max_point_step = settings_.playback_step;
    repair.deadline = t0_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(settings_.time_limit_s));
    RepairSettings last_resort = repair;
    last_resort.windows = {static_cast<int>(r.trajectory.size())};
    last_resort.box_margin = 1e9;  // clamped to the joint limits
    last_resort.iterations = 5000;
    TrajectoryCertificate c = certify_trajectory(certifier, r.trajectory);
    for (int attempt = 0; settings_.repair && !c.certified && attempt < settings_.repair_budget; ++attempt) {
      const std::string failure = "segment " + std::to_string(c.failed_segment) + " of " +
                                  std::to_string(r.trajectory.size() - 1) + (c.contact.empty() ? "" : ": " + c.contact);
      // Local windows first; then, as a last resort, the whole trajectory in the whole joint range.
      const std::vector<Eigen::VectorXd> before = r.trajectory;
      if (!repair_segment(certifier, r.trajectory, c.failed_segment, active, repair, rng) &&
          !repair_segment(certifier, r.trajectory, c.failed_segment, active, last_resort, rng))
        break;
      ++r.repairs;
      if (settings_.progress) settings_.progress("certificate failed at " + failure + "; repaired locally");
      // The segments before the first point the repair moved are those certified free before it.
      size_t same = 0;
      while (same < before.size() && same < r.trajectory.size() && before[same] == r.trajectory[same]) ++same;
      c.segments.resize(std::min(c.segments.size(), same > 0 ? same - 1 : 0));
      c = certify_trajectory(certifier, r.trajectory, c.segments);
    }
    r.certified = c.certified;
    r.certified_continuous = c.certified && c.continuous;
    r.certified_max_step = c.max_discrete_step;
    if (!c.certified)
      certification_failure_ = "segment " + std::to_string(c.failed_segment) + " of " +
                               std::to_string(r.trajectory.size() - 1) + (c.contact.empty() ? "" : ": " + c.contact);
    r.time_certify_s += seconds_since(tc);  // over the re-planning attempts (run() carries the earlier ones)
  }

  const Problem& problem_;
  const Figure& figure_;
  PlannerSettings settings_;
  const CollisionWorld& world_;
  MotionBound bound_;
  std::vector<GroupSpec> groups_;
  std::vector<ParameterizedPath> paths_;
  std::string certification_failure_;
  Clock::time_point t0_;  ///< when run() started (the time limit counts from here)
  std::vector<std::string> assumed_failures_;  ///< groups that took their straight-line motion, and why
  /// The first group's linkage (null: its own links), and the figure and world with a column, when it has one.
  std::unique_ptr<CollisionQuery> first_query_;
  /// group_queries(), per group and lookahead.
  std::map<std::pair<int, bool>, std::unique_ptr<GroupQueries>> group_queries_;
  std::unique_ptr<Figure> proxy_figure_;
  std::unique_ptr<CollisionWorld> proxy_world_;
  int resolution_ = 0;  ///< cells per axis of the current attempt
  /// Plans of one problem with one search at most: the first and three re-plans after certification failures,
  /// with more clearance and then finer grids (plan_by_groups); as many again with the other search.
  static constexpr int kPlansPerSearch = 4;
  /// One plan: with the other search or the settings', and its variant: 0 as set, 1 with 2 cells more
  /// clearance, 2 and 3 with that and grids 1.5 and 2.25 times as fine.
  struct PlanVariant {
    bool other;
    int variant;
  };
  /// The plans in turn (plan_by_groups): [0] where the settings' search is the cell search, [1] the region
  /// search.
  static constexpr PlanVariant kPlanOrder[2][2 * kPlansPerSearch] = {
      {{false, 0}, {false, 1}, {false, 2}, {false, 3}, {true, 0}, {true, 1}, {true, 2}, {true, 3}},
      {{false, 0}, {false, 1}, {true, 0}, {true, 1}, {false, 2}, {true, 2}, {false, 3}, {true, 3}}};
  /// The search that re-plans try besides the settings': regions for cells, and cells (lazy: the same path
  /// as eager, classifying less) for regions.
  static GroupSearchSettings other_search(GroupSearchSettings s) {
    if (s.search == GroupSearchSettings::Search::cells) {
      s.search = GroupSearchSettings::Search::regions;
      s.evaluation = GroupSearchSettings::Evaluation::eager;
    } else {
      s.search = GroupSearchSettings::Search::cells;
      s.evaluation = GroupSearchSettings::Evaluation::lazy;
    }
    return s;
  }
};

}  // namespace

const char* first_group_linkage_name(FirstGroupLinkage l) {
  switch (l) {
    case FirstGroupLinkage::own_links: return "own_links";
    case FirstGroupLinkage::full_torso: return "full_torso";
    case FirstGroupLinkage::upright_thickness: return "upright_thickness";
    case FirstGroupLinkage::minimum_dimension: return "minimum_dimension";
  }
  return "own_links";
}

FirstGroupLinkage parse_first_group_linkage(const std::string& name) {
  for (FirstGroupLinkage l : {FirstGroupLinkage::own_links, FirstGroupLinkage::full_torso,
                              FirstGroupLinkage::upright_thickness, FirstGroupLinkage::minimum_dimension})
    if (name == first_group_linkage_name(l)) return l;
  throw std::invalid_argument("first-group linkage must be own_links, full_torso, upright_thickness or minimum_dimension, not '" +
                              name + "'");
}

std::vector<GroupSpec> planning_groups(const Problem& problem, const GroupingSettings& grouping) {
  if (problem.groups.empty()) return derive_groups(*problem.figure, grouping);
  std::vector<std::pair<std::string, std::vector<std::string>>> named;
  for (const auto& g : problem.groups) named.emplace_back(g.branch, g.joints);
  return groups_from_names(*problem.figure, named);
}

std::string endpoint_status(const Problem& problem, const CollisionWorld& world) {
  FigureState state;
  forward_kinematics(*problem.figure, problem.start, state);
  if (world.in_collision_exact(state, world.full_query())) return "start_in_collision";
  forward_kinematics(*problem.figure, problem.goal, state);
  if (world.in_collision_exact(state, world.full_query())) return "goal_in_collision";
  return "no_path";
}

PlanResult plan(const Problem& problem, const PlannerSettings& settings, const CollisionWorld& world) {
  return Planner(problem, settings, world).run();
}

PlanResult plan(const Problem& problem, const PlannerSettings& settings) {
  const CollisionWorld world(*problem.figure, problem.scene.environment, problem.scene.allowed);
  return plan(problem, settings, world);
}

}  // namespace anthroplan
