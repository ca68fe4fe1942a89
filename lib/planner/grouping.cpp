#include "planner/grouping.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <stdexcept>

namespace anthroplan {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool has(const std::string& s, std::initializer_list<const char*> words) {
  for (const char* w : words)
    if (s.find(w) != std::string::npos) return true;
  return false;
}

/// A link belongs to the group of the last DOF on its path to the world (none: fixed to the world).
void assign_links(const Figure& figure, std::vector<GroupSpec>& groups) {
  const auto& joints = figure.joints();
  const auto& bodies = figure.bodies();
  std::vector<int> group_of_dof(figure.dof_count(), -1);
  for (size_t g = 0; g < groups.size(); ++g)
    for (int d : groups[g].dofs) group_of_dof[d] = static_cast<int>(g);
  for (size_t l = 0; l < figure.links().size(); ++l) {
    if (figure.links()[l].collision.empty()) continue;
    int latest = -1;
    for (int body = figure.links()[l].body; body >= 0;) {
      const int j = bodies[body].parent_joint;
      if (j < 0) break;
      int leader = j;
      while (joints[leader].mimic_leader >= 0) leader = joints[leader].mimic_leader;
      if (joints[leader].dof >= 0) latest = std::max(latest, group_of_dof[joints[leader].dof]);
      body = joints[j].parent_body;
    }
    if (latest >= 0) groups[latest].links.push_back(static_cast<int>(l));
  }
}

}  // namespace

std::vector<GroupSpec> groups_from_names(const Figure& figure,
                                         const std::vector<std::pair<std::string, std::vector<std::string>>>& named) {
  std::vector<GroupSpec> groups;
  for (const auto& [branch, joints] : named) {
    GroupSpec g;
    g.branch = branch;
    g.has_parameter = !groups.empty();
    for (const auto& j : joints) {
      const int d = figure.find_dof(j);
      if (d < 0) throw std::invalid_argument("'" + j + "' is not a movable joint of the figure");
      g.dofs.push_back(d);
    }
    groups.push_back(std::move(g));
  }
  assign_links(figure, groups);
  return groups;
}

std::string branch_label(const std::string& name) {
  const std::string n = lower(name);
  const bool right = n.rfind("r_", 0) == 0 || has(n, {"right", "_r_"});
  const bool left = n.rfind("l_", 0) == 0 || has(n, {"left", "_l_"});
  if (has(n, {"hip", "knee", "ankle", "thigh", "shank", "leg", "foot", "toe"}))
    return right ? "right_leg" : left ? "left_leg" : "";
  if (has(n, {"neck", "head", "camera"})) return "head";
  if (right) return "right_arm";
  if (left) return "left_arm";
  return "";
}

std::vector<GroupSpec> derive_groups(const Figure& figure, const GroupingSettings& settings) {
  if (settings.joints_per_group < 1 || settings.joints_per_group > 3)
    throw std::invalid_argument("joints per group must be 1, 2 or 3");
  const auto& joints = figure.joints();
  const auto& bodies = figure.bodies();
  // Child joints of every body, in depth-first (joint index) order.
  std::vector<std::vector<int>> children(bodies.size());
  std::vector<int> roots;
  for (size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].is_base) continue;
    if (joints[j].parent_body >= 0) children[joints[j].parent_body].push_back(static_cast<int>(j));
  }
  // A chain: joints along single-child bodies. Branch label: the first label found in the chain's subtree.
  struct Chain {
    std::vector<int> joints;
    std::vector<int> sub;  // child chains
    std::string label;
    int rank = 0;
  };
  std::vector<Chain> chains;
  std::function<int(int)> build = [&](int first_joint) {
    const int id = static_cast<int>(chains.size());
    chains.push_back({});
    int j = first_joint;
    while (true) {
      chains[id].joints.push_back(j);
      const auto& next = children[joints[j].child_body];
      if (next.size() != 1) {
        for (int c : next) {
          const int sub = build(c);
          chains[id].sub.push_back(sub);
        }
        break;
      }
      j = next[0];
    }
    return id;
  };
  // The root body: the child of the last base joint, or the world-fixed body 0.
  int root_body = 0;
  for (const Joint& J : joints)
    if (J.is_base) root_body = J.child_body;
  std::vector<int> top;
  for (int c : children[root_body]) top.push_back(build(c));

  auto order_rank = [&](const std::string& label) {
    auto it = std::find(settings.branch_order.begin(), settings.branch_order.end(), label);
    return it == settings.branch_order.end() ? static_cast<int>(settings.branch_order.size())
                                             : static_cast<int>(it - settings.branch_order.begin());
  };
  // Rank of a chain: its own label's, else the best of its subtree (a spine carrying the arms comes first).
  std::function<int(int)> rank = [&](int c) {
    // From the joint names; else from the links the chain's first joint moves.
    std::string label;
    for (int j : chains[c].joints)
      if (label.empty()) label = branch_label(joints[j].name);
    for (int l : bodies[joints[chains[c].joints.front()].child_body].links)
      if (label.empty()) label = branch_label(figure.links()[l].name);
    chains[c].label = label.empty() ? "spine" : label;
    int r = label.empty() ? static_cast<int>(settings.branch_order.size()) + 1 : order_rank(label);
    int best_sub = 1 << 20;
    for (int s : chains[c].sub) best_sub = std::min(best_sub, rank(s));
    if (label.empty() && !chains[c].sub.empty()) r = std::min(r, best_sub) - 1;  // a spine before its branches
    chains[c].rank = r;
    return r;
  };
  for (int c : top) rank(c);

  std::vector<GroupSpec> groups;
  // Base group.
  std::vector<int> base_dofs;
  int base_z = -1;
  for (const Joint& J : joints)
    if (J.is_base && J.dof >= 0) {
      if (J.name == "base_z") base_z = J.dof;
      else base_dofs.push_back(J.dof);
    }
  if (!base_dofs.empty()) groups.push_back({base_dofs, false, {}, "base"});
  bool base_z_placed = base_z < 0;
  std::function<void(int)> emit = [&](int c) {
    std::vector<int> dofs;
    for (int j : chains[c].joints)
      if (joints[j].dof >= 0) dofs.push_back(joints[j].dof);
    size_t i = 0;
    while (i < dofs.size()) {
      GroupSpec g;
      g.branch = chains[c].label;
      g.has_parameter = !groups.empty();
      if (!base_z_placed) {
        g.dofs.push_back(base_z);
        base_z_placed = true;
      }
      while (static_cast<int>(g.dofs.size()) < settings.joints_per_group && i < dofs.size()) g.dofs.push_back(dofs[i++]);
      groups.push_back(std::move(g));
    }
    std::vector<int> subs = chains[c].sub;
    std::stable_sort(subs.begin(), subs.end(), [&](int a, int b) { return chains[a].rank < chains[b].rank; });
    for (int s : subs) emit(s);
  };
  std::stable_sort(top.begin(), top.end(), [&](int a, int b) { return chains[a].rank < chains[b].rank; });
  for (int c : top) emit(c);
  if (!base_z_placed) groups.push_back({{base_z}, !groups.empty(), {}, "base"});
  assign_links(figure, groups);
  // A group whose joints move no geometry of their own cannot see anything: it takes joints from the next
  // group of its branch (up to 3 in all) until it moves some, so that, say, the wrist joints are planned
  // with the hand they carry and the hip joints with the thigh.
  for (size_t g = 0; g + 1 < groups.size();) {
    GroupSpec& here = groups[g];
    GroupSpec& next = groups[g + 1];
    if (here.links.empty() && here.branch != "base" && next.branch == here.branch && here.dofs.size() < 3) {
      here.dofs.push_back(next.dofs.front());
      next.dofs.erase(next.dofs.begin());
      if (next.dofs.empty()) groups.erase(groups.begin() + g + 1);
      for (auto& grp : groups) grp.links.clear();
      assign_links(figure, groups);
      continue;
    }
    ++g;
  }
  return groups;
}

}  // namespace anthroplan
