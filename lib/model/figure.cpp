#include "model/figure.h"

#include <algorithm>
#include <atomic>
#include <set>

#include "core/error.h"

namespace anthroplan {

Figure::Figure(std::string name, std::vector<Link> links, std::vector<Body> bodies, std::vector<Joint> joints,
               const std::vector<std::pair<std::string, std::string>>& disabled_pairs)
    : name_(std::move(name)), links_(std::move(links)), bodies_(std::move(bodies)), joints_(std::move(joints)) {
  static std::atomic<uint64_t> assembled{0};
  id_ = ++assembled;
  for (size_t j = 0; j < joints_.size(); ++j) {
    Joint& J = joints_[j];
    J.turns_frame = J.X_PJ.linear() != Eigen::Matrix3d::Identity();
    if (J.type == JointType::fixed || J.mimic_leader >= 0) continue;
    J.dof = static_cast<int>(dof_joint_.size());
    dof_joint_.push_back(static_cast<int>(j));
    dof_names_.push_back(J.name);
  }

  // Body graph: adjacency through movable joints.
  const size_t nb = bodies_.size();
  std::vector<std::set<int>> neighbours(nb);
  for (const Joint& J : joints_)
    if (J.parent_body >= 0 && J.child_body >= 0 && J.parent_body != J.child_body) {
      neighbours[J.parent_body].insert(J.child_body);
      neighbours[J.child_body].insert(J.parent_body);
    }
  std::vector<char> has_geometry(nb, 0);
  for (const Link& L : links_)
    if (!L.collision.empty()) has_geometry[L.body] = 1;
  // MoveIt Setup Assistant: the neighbours of a body without geometry are adjacent to each other; repeated
  // until nothing changes, so chains of such bodies connect their ends.
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t b = 0; b < nb; ++b) {
      if (has_geometry[b]) continue;
      const std::vector<int> nbrs(neighbours[b].begin(), neighbours[b].end());
      for (int u : nbrs)
        for (int v : nbrs)
          if (u != v && neighbours[u].insert(v).second) changed = true;
    }
  }

  const size_t nl = links_.size();
  pair_enabled_.assign(nl * nl, 1);
  for (size_t a = 0; a < nl; ++a)
    for (size_t b = 0; b < nl; ++b) {
      const int ba = links_[a].body, bb = links_[b].body;
      if (a == b || ba == bb || neighbours[ba].count(bb)) pair_enabled_[a * nl + b] = 0;
    }
  for (const auto& [n1, n2] : disabled_pairs) {
    const int a = find_link(n1), b = find_link(n2);
    if (a < 0 || b < 0) continue;  // SRDFs routinely name links of other variants of a robot
    ++srdf_disabled_count_;
    pair_enabled_[a * nl + b] = pair_enabled_[b * nl + a] = 0;
  }
}

int Figure::find_dof(const std::string& name) const {
  auto it = std::find(dof_names_.begin(), dof_names_.end(), name);
  return it == dof_names_.end() ? -1 : static_cast<int>(it - dof_names_.begin());
}

int Figure::find_link(const std::string& name) const {
  for (size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

int Figure::find_joint(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

int Figure::links_with_geometry() const {
  return static_cast<int>(std::count_if(links_.begin(), links_.end(), [](const Link& L) { return !L.collision.empty(); }));
}

Eigen::VectorXd Figure::neutral_configuration() const {
  Eigen::VectorXd q(dof_count());
  for (int i = 0; i < dof_count(); ++i) q[i] = std::clamp(0.0, lower(i), upper(i));
  return q;
}

Eigen::VectorXd Figure::random_configuration(Rng& rng) const {
  Eigen::VectorXd q(dof_count());
  for (int i = 0; i < dof_count(); ++i) q[i] = rng.uniform(lower(i), upper(i));
  return q;
}

bool Figure::within_limits(const Eigen::VectorXd& q, double tol) const {
  if (q.size() != dof_count()) return false;
  for (int i = 0; i < dof_count(); ++i)
    if (!(q[i] >= lower(i) - tol && q[i] <= upper(i) + tol)) return false;
  return true;
}

LimitViolations limit_violations(const Figure& figure, const std::vector<Eigen::VectorXd>& trajectory, double tolerance) {
  LimitViolations out;
  for (size_t k = 0; k < trajectory.size(); ++k) {
    const Eigen::VectorXd& q = trajectory[k];
    for (int d = 0; d < figure.dof_count() && d < q.size(); ++d) {
      const double excess = std::max(figure.lower(d) - q[d], q[d] - figure.upper(d));
      if (excess <= tolerance) continue;
      if (out.first_point < 0) {
        out.first_point = static_cast<int>(k);
        out.first_dof = d;
        out.first_excess = excess;
      }
      ++out.points_outside;
      break;
    }
  }
  return out;
}

}  // namespace anthroplan
