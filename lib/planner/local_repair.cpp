#include "planner/local_repair.h"

#include <algorithm>
#include <cmath>

namespace anthroplan {

namespace {

struct Tree {
  std::vector<Eigen::VectorXd> nodes;
  std::vector<int> parent;
  int nearest(const Eigen::VectorXd& q) const {
    int best = 0;
    double best_d = (nodes[0] - q).squaredNorm();
    for (size_t i = 1; i < nodes.size(); ++i) {
      const double d = (nodes[i] - q).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(i);
      }
    }
    return best;
  }
  std::vector<Eigen::VectorXd> to_root(int i) const {
    std::vector<Eigen::VectorXd> out;
    for (; i >= 0; i = parent[i]) out.push_back(nodes[i]);
    return out;
  }
};

/// Moves from `from` towards `to` by at most `step` (max norm).
Eigen::VectorXd steer(const Eigen::VectorXd& from, const Eigen::VectorXd& to, double step) {
  const Eigen::VectorXd d = to - from;
  const double m = d.cwiseAbs().maxCoeff();
  return m <= step ? to : Eigen::VectorXd(from + d * (step / m));
}

/// Extends `tree` towards q; returns the new node's index, or -1 when the first step is blocked. With
/// `connect`, keeps stepping until q is reached or blocked (returns the last node added).
int extend(const PathCertifier& c, Tree& tree, const Eigen::VectorXd& q, double step, bool connect, bool& reached) {
  reached = false;
  int from = tree.nearest(q);
  int last = -1;
  while (true) {
    const Eigen::VectorXd next = steer(tree.nodes[from], q, step);
    if (!c.segment_free(tree.nodes[from], next)) return last;
    tree.nodes.push_back(next);
    tree.parent.push_back(from);
    last = from = static_cast<int>(tree.nodes.size()) - 1;
    if ((next - q).cwiseAbs().maxCoeff() < 1e-12) {
      reached = true;
      return last;
    }
    if (!connect) return last;
  }
}

std::vector<Eigen::VectorXd> rrt_connect(const PathCertifier& c, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                         const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                         const std::vector<char>& active, const RepairSettings& s, Rng& rng) {
  if (c.segment_free(a, b)) return {a, b};
  Tree ta{{a}, {-1}}, tb{{b}, {-1}};
  Tree* grow = &ta;
  Tree* other = &tb;
  Eigen::VectorXd sample = a;
  for (int it = 0; it < s.iterations; ++it) {
    if (it % 64 == 0 && std::chrono::steady_clock::now() > s.deadline) return {};
    for (Eigen::Index d = 0; d < sample.size(); ++d)
      sample[d] = active[d] ? rng.uniform(lo[d], hi[d]) : a[d];
    bool reached = false;
    const int added = extend(c, *grow, sample, s.extend_step, false, reached);
    if (added >= 0) {
      const int joined = extend(c, *other, grow->nodes[added], s.extend_step, true, reached);
      if (reached && joined >= 0) {
        std::vector<Eigen::VectorXd> from_grow = grow->to_root(added);
        std::reverse(from_grow.begin(), from_grow.end());
        std::vector<Eigen::VectorXd> to_other = other->to_root(joined);
        from_grow.insert(from_grow.end(), to_other.begin() + 1, to_other.end());
        if (grow == &tb) std::reverse(from_grow.begin(), from_grow.end());
        return from_grow;
      }
    }
    std::swap(grow, other);
  }
  return {};
}

}  // namespace

bool repair_segment(const PathCertifier& certifier, std::vector<Eigen::VectorXd>& trajectory, int failed_segment,
                    const std::vector<char>& active, const RepairSettings& settings, Rng& rng) {
  const int n = static_cast<int>(trajectory.size());
  FigureState state;
  auto free_point = [&](int i) {
    forward_kinematics(certifier.world().figure(), trajectory[i], state);
    return !certifier.world().in_collision(state, certifier.query());
  };
  const Figure& figure = certifier.world().figure();
  for (int w : settings.windows) {
    int i0 = std::max(0, failed_segment - w + 1), i1 = std::min(n - 1, failed_segment + w);
    while (i0 > 0 && !free_point(i0)) --i0;
    while (i1 < n - 1 && !free_point(i1)) ++i1;
    if (!free_point(i0) || !free_point(i1)) return false;
    Eigen::VectorXd lo = trajectory[i0], hi = trajectory[i0];
    for (int i = i0; i <= i1; ++i) {
      lo = lo.cwiseMin(trajectory[i]);
      hi = hi.cwiseMax(trajectory[i]);
    }
    for (int d = 0; d < figure.dof_count(); ++d) {
      if (!active[d]) continue;
      lo[d] = std::max(figure.lower(d), lo[d] - settings.box_margin);
      hi[d] = std::min(figure.upper(d), hi[d] + settings.box_margin);
    }
    std::vector<Eigen::VectorXd> detour = rrt_connect(certifier, trajectory[i0], trajectory[i1], lo, hi, active, settings, rng);
    if (detour.empty()) {
      if (i0 == 0 && i1 == n - 1) return false;
      continue;
    }
    shortcut_path(certifier, detour, settings.shortcut_tries, rng);
    // Resampled so that no joint moves more than max_point_step between points (the same, certified, motion).
    const std::vector<Eigen::VectorXd> dense = resample_path(detour, settings.max_point_step);
    std::vector<Eigen::VectorXd> out(trajectory.begin(), trajectory.begin() + i0);
    out.insert(out.end(), dense.begin(), dense.end());
    out.insert(out.end(), trajectory.begin() + i1 + 1, trajectory.end());
    trajectory = std::move(out);
    return true;
  }
  return false;
}

}  // namespace anthroplan
