#include "planner/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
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

  std::vector<double> at(double t) const {
    if (points.size() == 1 || t <= 0 || s.back() <= 0) return points.front();  // a path that does not move
    if (t >= 1) return points.back();
    const size_t i = std::min<size_t>(std::upper_bound(s.begin(), s.end(), t) - s.begin(), points.size() - 1);
    const double span = s[i] - s[i - 1];
    const double u = span > 0 ? (t - s[i - 1]) / span : 0.0;
    std::vector<double> p(points[i].size());
    for (size_t a = 0; a < p.size(); ++a) p[a] = points[i - 1][a] + u * (points[i][a] - points[i - 1][a]);
    return p;
  }
};

std::vector<GroupSpec> named_groups(const Problem& problem) {
  std::vector<std::pair<std::string, std::vector<std::string>>> named;
  for (const auto& g : problem.groups) named.emplace_back(g.branch, g.joints);
  return groups_from_names(*problem.figure, named);
}

class Planner {
 public:
  Planner(const Problem& problem, const PlannerSettings& settings)
      : problem_(problem), figure_(*problem.figure), settings_(settings),
        world_(figure_, problem.scene.environment, problem.scene.allowed),
        groups_(problem.groups.empty() ? derive_groups(figure_, settings.grouping) : named_groups(problem)) {}

  PlanResult run() {
    const auto t0 = Clock::now();
    PlanResult r;
    FigureState state;
    forward_kinematics(figure_, problem_.start, state);
    if (world_.in_collision_exact(state, world_.full_query())) r.status = "start_in_collision";
    forward_kinematics(figure_, problem_.goal, state);
    if (r.status == "no_path" && world_.in_collision_exact(state, world_.full_query())) r.status = "goal_in_collision";
    if (r.status != "no_path") {
      r.time_total_s = seconds_since(t0);
      return r;
    }
    check_ungrouped_joints();
    // Certification failures re-plan with more clearance, then with finer grids (cell centres are what the
    // groups test; finer cells leave less between them), at most three times.
    GroupSearchSettings search = settings_.search;
    resolution_ = settings_.resolution;
    for (int attempt = 0; attempt < 4; ++attempt) {
      r = PlanResult{};
      plan_groups(search, r, t0);
      if (r.status != "solved") break;
      certify(r);
      if (r.certified) break;
      r.status = "no_path";
      r.failure_reason = "trajectory failed certification at step " + std::to_string(settings_.certify_step) + " (" +
                         certification_failure_ + ")";
      if (attempt == 0) search.clearance_cells += 2;
      else resolution_ = resolution_ * 3 / 2;
      if (settings_.progress)
        settings_.progress("certification failed (" + certification_failure_ + "); re-planning with clearance " +
                           std::to_string(search.clearance_cells) + ", " + std::to_string(resolution_) + " cells per axis");
    }
    if (r.status == "solved") measure(r);
    r.collision_checks = world_.checks();
    r.time_total_s = seconds_since(t0);
    return r;
  }

 private:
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

  /// With lookahead, group k-1 planned assuming group k's joints on the straight start-goal line at
  /// k-1's own progress (its axis-0 value, or for a first group its progress towards its goal). When that
  /// assumed motion is free at 4 x resolution samples along t, it is group k's path: no grid needed.
  template <class Test>
  bool follow_lookahead(int k, const std::vector<double>& from, const std::vector<double>& to, const Test& forbidden,
                        GroupSearchResult& out) const {
    const GroupSpec& prev = groups_[k - 1];
    const int samples = 4 * std::max(2, resolution_);
    std::vector<std::vector<double>> path;
    for (int i = 0; i <= samples; ++i) {
      const double t = static_cast<double>(i) / samples;
      const double u = progress(prev, paths_[k - 1].at(t));
      std::vector<double> p{t};
      for (size_t j = 1; j < from.size(); ++j) p.push_back(from[j] + u * (to[j] - from[j]));
      if (i > 0 && i < samples && forbidden(p)) return false;
      path.push_back(std::move(p));
    }
    path.front() = from;
    path.back() = to;
    out = GroupSearchResult{};
    out.found = true;
    out.path = std::move(path);
    out.clearance_cells_used = 0;
    return true;
  }

  /// Writes into q the DOFs of groups 0..k at parameter t of group k.
  void playback(int k, double t, Eigen::VectorXd& q) const {
    for (; k >= 0; --k) {
      const std::vector<double> p = paths_[k].at(t);
      const GroupSpec& g = groups_[k];
      const int off = g.has_parameter ? 1 : 0;
      for (size_t i = 0; i < g.dofs.size(); ++i) q[g.dofs[i]] = p[off + i];
      if (!g.has_parameter) break;
      t = p[0];
    }
  }

  /// Group k's links (with lookahead: also every later group's) against the environment and against every
  /// link already planned or fixed to the world.
  CollisionQuery query_for(int k, bool lookahead) const {
    std::vector<int> group_of_link(figure_.links().size(), -1);  // -1: fixed to the world
    for (size_t g = 0; g < groups_.size(); ++g)
      for (int l : groups_[g].links) group_of_link[l] = static_cast<int>(g);
    auto moving = [&](int g) { return lookahead ? g >= k : g == k; };
    std::vector<int> links;
    for (size_t l = 0; l < group_of_link.size(); ++l)
      if (group_of_link[l] >= 0 && moving(group_of_link[l])) links.push_back(static_cast<int>(l));
    std::vector<std::pair<int, int>> pairs;
    for (auto [a, b] : world_.full_query().self_pairs()) {
      const int ga = group_of_link[a], gb = group_of_link[b];
      if ((moving(ga) && (gb <= k || moving(gb))) || (moving(gb) && ga <= k)) pairs.emplace_back(a, b);
    }
    return world_.make_query(links, pairs);
  }

  void plan_groups(const GroupSearchSettings& base, PlanResult& r, Clock::time_point t0) {
    const int n = static_cast<int>(groups_.size());
    paths_.clear();
    r.groups.clear();
    std::vector<int> variant(n, 0);
    const int kVariants = settings_.lookahead ? 8 : 4;
    int k = 0;
    while (k < n) {
      if (seconds_since(t0) > settings_.time_limit_s) {
        r.status = "timeout";
        r.failure_group = k;
        r.failure_reason = "time limit reached before group " + std::to_string(k);
        return;
      }
      const GroupSpec& g = groups_[k];
      // Variants for backtracking: as set; more clearance; the other search; no clearance; then, with
      // lookahead, the same four without it.
      const bool lookahead = settings_.lookahead && variant[k] < kVariants / 2;
      GroupSearchSettings s = base;
      const int v = variant[k] % 4;
      if (v == 1) s.clearance_cells += 2;
      if (v == 2) s.search = s.search == GroupSearchSettings::Search::regions ? GroupSearchSettings::Search::cells
                                                                             : GroupSearchSettings::Search::regions;
      if (v == 3) s.clearance_cells = 0;
      CspaceGrid grid(axes_of(g));
      std::vector<double> from, to;
      if (g.has_parameter) {
        from.push_back(0.0);
        to.push_back(1.0);
      }
      for (int d : g.dofs) {
        from.push_back(problem_.start[d]);
        to.push_back(problem_.goal[d]);
      }
      const CollisionQuery query = query_for(k, lookahead);
      const Eigen::VectorXd start = problem_.start;
      std::vector<char> later(figure_.dof_count(), 0);
      for (size_t j = k + 1; j < groups_.size(); ++j)
        for (int d : groups_[j].dofs) later[d] = 1;
      auto forbidden = [&](const std::vector<double>& p) {
        Eigen::VectorXd q = start;
        const int off = g.has_parameter ? 1 : 0;
        if (lookahead) {  // later joints on the straight line from start to goal, at the preceding parameter
          // (the first group has none: there, its own progress from its start towards its goal)
          const double u = progress(g, p);
          for (int d = 0; d < figure_.dof_count(); ++d)
            if (later[d]) q[d] = problem_.start[d] + u * (problem_.goal[d] - problem_.start[d]);
        }
        if (g.has_parameter) playback(k - 1, p[0], q);
        for (size_t i = 0; i < g.dofs.size(); ++i) q[g.dofs[i]] = p[off + i];
        FigureState state;
        forward_kinematics(figure_, q, state);
        return world_.in_collision(state, query);
      };
      const auto tg = Clock::now();
      GroupSearchResult found;
      if (!g.has_parameter && from == to) {  // the first group does not move: its start is its path
        found.found = true;
        found.path = {from, to};
        found.clearance_cells_used = s.clearance_cells;
      } else if (!(lookahead && g.has_parameter && follow_lookahead(k, from, to, forbidden, found))) {
        found = search_group(grid, from, to, forbidden, s);
      }
      // Eager classification is the Cspace time; the rest (searches, lazy cells, the lookahead check) search.
      r.time_cspace_s += found.classify_s;
      r.time_search_s += seconds_since(tg) - found.classify_s;
      r.cells += grid.classified();
      if (found.found) {
        GroupOutcome out;
        out.spec = g;
        for (const auto& a : grid.axes()) out.resolution.push_back(a.cells);
        out.free_fraction = grid.free_fraction();
        out.path = found.path;
        out.clearance_cells_used = found.clearance_cells_used;
        out.regions = found.regions;
        out.cells_classified = grid.classified();
        r.regions += found.regions;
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
        if (k < n) variant[k] = 0;
        continue;
      }
      // First this group's own variants; then backtrack: the nearest earlier group with a variant left
      // re-plans and the later ones start over. A first group that does not move has no other path.
      if (r.backtracks >= settings_.backtrack_budget) {
        r.status = "no_path";
        r.failure_group = k;
        r.failure_reason = found.failure + " (backtracking budget spent)";
        return;
      }
      ++r.backtracks;
      if (variant[k] + 1 < kVariants) {
        ++variant[k];
        continue;
      }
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
      for (int j = back + 1; j < n; ++j) variant[j] = 0;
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

  /// Checks every segment at certify_step with the collision world (fast answers equal the exact ones).
  void certify(PlanResult& r) {
    const auto tc = Clock::now();
    FigureState state;
    r.certified = true;
    double max_step = 0;
    for (size_t i = 0; i + 1 < r.trajectory.size() && r.certified; ++i) {
      const Eigen::VectorXd& a = r.trajectory[i];
      const Eigen::VectorXd& b = r.trajectory[i + 1];
      const int steps = std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / settings_.certify_step)));
      max_step = std::max(max_step, (b - a).cwiseAbs().maxCoeff() / steps);
      for (int s = (i == 0 ? 0 : 1); s <= steps; ++s) {
        forward_kinematics(figure_, a + (b - a) * (static_cast<double>(s) / steps), state);
        if (world_.in_collision(state, world_.full_query())) {
          r.certified = false;
          std::vector<Contact> contacts;
          world_.in_collision_exact(state, world_.full_query(), &contacts);
          certification_failure_ = "segment " + std::to_string(i) + " of " + std::to_string(r.trajectory.size() - 1) +
                                   (contacts.empty() ? std::string() : ": " + world_.describe(contacts.front()));
          break;
        }
      }
    }
    r.certified_max_step = max_step;
    r.time_certify_s = seconds_since(tc);
  }

  void measure(PlanResult& r) const {
    FigureState state;
    double sum = 0;
    r.min_clearance_m = 1e300;
    for (size_t i = 0; i < r.trajectory.size(); ++i) {
      if (i > 0) r.length += (r.trajectory[i] - r.trajectory[i - 1]).norm();
      forward_kinematics(figure_, r.trajectory[i], state);
      const double c = world_.clearance(state, world_.full_query(), 2e-3, 300).lower_m;
      r.min_clearance_m = std::min(r.min_clearance_m, c);
      sum += c;
    }
    r.mean_clearance_m = r.trajectory.empty() ? 0 : sum / r.trajectory.size();
  }

  const Problem& problem_;
  const Figure& figure_;
  PlannerSettings settings_;
  CollisionWorld world_;
  std::vector<GroupSpec> groups_;
  std::vector<ParameterizedPath> paths_;
  std::string certification_failure_;
  int resolution_ = 0;  ///< cells per axis of the current attempt
};

}  // namespace

PlanResult plan(const Problem& problem, const PlannerSettings& settings) { return Planner(problem, settings).run(); }

}  // namespace anthroplan
