#include "scene/problem.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "core/error.h"
#include "geometry/shape.h"
#include "scene/yaml_reader.h"

namespace anthroplan {

namespace {

constexpr double kLimitTolerance = 1e-6;

/// A number for a message: 6 significant digits (1e308 as 1e+308, not 309 digits).
std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

BaseSpec read_base(const yaml::File& f, const YAML::Node& b) {
  f.expect_map(b, {"type", "origin", "limits"}, "base");
  BaseSpec base;
  const std::string type = f.string(f.required(b, "type", "base"), "base type");
  if (type == "fixed") base.type = BaseSpec::Type::fixed;
  else if (type == "planar") base.type = BaseSpec::Type::planar;
  else if (type == "planar_z") base.type = BaseSpec::Type::planar_z;
  else f.fail(b["type"], "base type '" + type + "': expected fixed, planar or planar_z");
  if (const YAML::Node o = b["origin"]) {
    f.expect_map(o, {"xyz", "rpy"}, "base origin");
    const Vec3 xyz = o["xyz"] ? f.vec3(o["xyz"], "base origin xyz") : Vec3::Zero();
    if (!(xyz.cwiseAbs().maxCoeff() <= kMaxLength_m))
      f.fail(o["xyz"], "base origin xyz: beyond the largest length allowed, 1e4 m");
    const Vec3 rpy = o["rpy"] ? f.vec3(o["rpy"], "base origin rpy") : Vec3::Zero();
    base.origin = pose_from_xyz_rpy(xyz, rpy);
  }
  std::vector<std::string> names;
  if (base.type != BaseSpec::Type::fixed) names = {"base_x", "base_y", "base_yaw"};
  if (base.type == BaseSpec::Type::planar_z) names.insert(names.begin() + 2, "base_z");
  const YAML::Node limits = b["limits"];
  if (limits) {
    if (!limits.IsMap()) f.fail(limits, "base limits: expected a map");
    std::set<std::string> seen;
    for (const auto& kv : limits) {
      const std::string name = kv.first.Scalar();
      if (!seen.insert(name).second) f.fail(kv.first, "duplicate key '" + name + "' in base limits");
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        f.fail(kv.first, "unknown key '" + name + "' in base limits; a " + type + " base has: " +
                             (list.empty() ? std::string("no joints") : list));
      }
      const auto v = f.numbers(kv.second, "base limits " + name, 2);
      if (v[0] > v[1]) f.fail(kv.second, "base limits " + name + ": lower above upper");
      if (name != "base_yaw" && !(std::abs(v[0]) <= kMaxLength_m && std::abs(v[1]) <= kMaxLength_m))
        f.fail(kv.second, "base limits " + name + ": beyond the largest length allowed, 1e4 m");
      double* lo = name == "base_x" ? &base.x_lo : name == "base_y" ? &base.y_lo : name == "base_z" ? &base.z_lo : &base.yaw_lo;
      double* hi = name == "base_x" ? &base.x_hi : name == "base_y" ? &base.y_hi : name == "base_z" ? &base.z_hi : &base.yaw_hi;
      *lo = v[0];
      *hi = v[1];
    }
  }
  for (const auto& n : names)
    if (n != "base_yaw" && !(limits && limits[n]))
      f.fail(limits ? limits : b, "base limits: the translation " + n + " needs limits [lower, upper]");
  return base;
}

/// The key node of `key` in the map `map` (for messages about its value: a null value has no line of its
/// own), or the map itself.
YAML::Node key_node(const YAML::Node& map, const std::string& key) {
  for (const auto& kv : map)
    if (kv.first.Scalar() == key) return kv.first;
  return map;
}

std::vector<std::pair<std::string, double>> read_named(const yaml::File& f, const YAML::Node& n, const std::string& what,
                                                       const YAML::Node& key) {
  std::vector<std::pair<std::string, double>> out;
  // Null (the key with nothing after it, or a file cut off there) is not an empty map: {} says "none".
  if (!n.IsMap()) f.fail(n.IsNull() ? key : n, what + ": expected a map of joint name to value ({} for none)");
  std::set<std::string> seen;
  for (const auto& kv : n)
    if (!seen.insert(kv.first.Scalar()).second) f.fail(kv.first, what + ": joint '" + kv.first.Scalar() + "' given twice");
  for (const auto& kv : n) out.emplace_back(kv.first.Scalar(), f.number(kv.second, what + " " + kv.first.Scalar()));
  return out;
}

/// Start and goal from a request, warnings for joints the figure lacks.
void apply_request(Problem& p, const MotionRequest& r) {
  p.start = configuration_from_names(*p.figure, r.start, false, r.source, r.start_line, p.warnings);
  p.goal = configuration_from_names(*p.figure, r.goal, false, r.source, r.goal_line, p.warnings);
}

void load_parts(Problem& p) {
  p.figure = std::make_shared<const Figure>(load_figure(p.figure_source, &p.warnings));
  SceneFrames frames;
  frames.root_link = p.figure->links().front().name;
  frames.X_W_root = p.figure_source.base.origin;
  if (!p.scene_path.empty()) p.scene = load_planning_scene(p.scene_path, frames);
  // Allowed-collision names that are neither a link nor an object allow nothing: said once (MotionBenchMaker's
  // scenes name links of other Baxter models).
  std::set<std::string> known;
  for (const auto& link : p.figure->links()) known.insert(link.name);
  for (const auto& o : p.scene.environment.obstacles) known.insert(o.id);
  std::vector<std::string> unknown;
  for (const auto& name : p.scene.allowed_names)
    if (!known.count(name) && std::find(unknown.begin(), unknown.end(), name) == unknown.end()) unknown.push_back(name);
  if (!unknown.empty())
    p.warnings.push_back(p.scene_path + ":" + std::to_string(p.scene.allowed_line) + ": " +
                         (unknown.size() == 1 ? std::string("1 name of the allowed collision matrix is")
                                              : std::to_string(unknown.size()) + " names of the allowed collision matrix are") +
                         " neither a link of figure '" + p.figure->name() + "' nor an object of the scene, ignored (the first: '" +
                         unknown.front() + "')");
}

}  // namespace

Eigen::VectorXd configuration_from_names(const Figure& figure, const std::vector<std::pair<std::string, double>>& named,
                                         bool strict, const std::string& file, int line,
                                         std::vector<std::string>& warnings) {
  Eigen::VectorXd q = figure.neutral_configuration();
  std::string ignored;
  for (const auto& [name, value] : named) {
    const int dof = figure.find_dof(name);
    if (dof < 0) {
      if (strict)
        throw InputError(file, line, "joint '" + name + "' is not a movable joint of figure '" + figure.name() + "'");
      ignored += (ignored.empty() ? "" : ", ") + name;
      continue;
    }
    const double lo = figure.lower(dof), hi = figure.upper(dof);
    if (!std::isfinite(value) || value < lo - kLimitTolerance || value > hi + kLimitTolerance)
      throw InputError(file, line, "joint '" + name + "' = " + number_text(value) + " is outside its limits [" +
                                       number_text(lo) + ", " + number_text(hi) + "]");
    q[dof] = std::clamp(value, lo, hi);
  }
  if (!ignored.empty())
    warnings.push_back(file + ": ignoring joints the figure does not have as degrees of freedom: " + ignored);
  return q;
}

std::vector<NamedGroup> load_groups(const std::string& path, const Figure& figure) {
  const yaml::File f(path);
  const YAML::Node root = f.root();
  f.expect_map(root, {"format", "groups"}, "groups file");
  const std::string format = f.string(f.required(root, "format", "groups file"), "format");
  if (format != "anthroplan-groups/1") f.fail(root["format"], "format '" + format + "': expected anthroplan-groups/1");
  const YAML::Node list = f.required(root, "groups", "groups file");
  f.expect_sequence(list, "groups");
  if (list.size() == 0) f.fail(list, "groups: expected at least one group");
  std::vector<NamedGroup> groups;
  std::set<std::string> used;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node g = list[i];
    const std::string where = "group " + std::to_string(i);
    f.expect_map(g, {"branch", "joints"}, where);
    NamedGroup ng;
    ng.branch = g["branch"] ? f.string(g["branch"], where + " branch") : "group" + std::to_string(i);
    const YAML::Node joints = f.required(g, "joints", where);
    ng.joints = f.strings(joints, where + " joints");
    const size_t most = i == 0 ? 4 : 3;
    if (ng.joints.empty() || ng.joints.size() > most)
      f.fail(joints, where + ": expected 1 to " + std::to_string(most) + " joints, got " + std::to_string(ng.joints.size()));
    for (const auto& j : ng.joints) {
      if (figure.find_dof(j) < 0) f.fail(joints, where + ": '" + j + "' is not a movable joint of figure '" + figure.name() + "'");
      if (!used.insert(j).second) f.fail(joints, where + ": joint '" + j + "' is already in an earlier group");
    }
    groups.push_back(std::move(ng));
  }
  return groups;
}

Problem load_problem(const std::string& path, const std::vector<std::string>& package_paths) {
  const yaml::File f(path);
  const YAML::Node root = f.root();
  f.expect_map(root, {"format", "name", "figure", "srdf", "base", "scene", "start", "goal", "request", "groups"},
               "problem");
  const std::string format = f.string(f.required(root, "format", "problem"), "format");
  if (format != "anthroplan-problem/1")
    f.fail(root["format"], "format '" + format + "': expected anthroplan-problem/1");
  Problem p;
  p.source = path;
  p.name = root["name"] ? f.string(root["name"], "name") : std::filesystem::path(path).stem().string();
  p.figure_source.urdf_path = f.relative_path(f.required(root, "figure", "problem"), "figure");
  if (root["srdf"]) p.figure_source.srdf_path = f.relative_path(root["srdf"], "srdf");
  if (root["base"]) p.figure_source.base = read_base(f, root["base"]);
  p.figure_source.package_paths = package_paths;
  if (root["scene"]) p.scene_path = f.relative_path(root["scene"], "scene");
  if (root["groups"]) {
    p.groups_path = f.relative_path(root["groups"], "groups");
    if (!std::filesystem::is_regular_file(p.groups_path))
      f.fail(root["groups"], "groups file '" + p.groups_path + "' not found");
  }
  const bool has_request = static_cast<bool>(root["request"]);
  if (has_request && (root["start"] || root["goal"]))
    f.fail(root["request"], "give either request or start/goal, not both");
  if (!has_request && !root["goal"]) f.fail(root, "problem: missing key 'goal' (or 'request')");
  load_parts(p);
  if (!p.groups_path.empty()) p.groups = load_groups(p.groups_path, *p.figure);
  if (has_request) {
    p.request_path = f.relative_path(root["request"], "request");
    apply_request(p, load_motion_request(p.request_path));
  } else {
    const YAML::Node start = root["start"];
    if (start) {
      p.start = configuration_from_names(*p.figure, read_named(f, start, "start", key_node(root, "start")), true, path,
                                         yaml::File::line(start), p.warnings);
    } else {
      // No start: the scene's robot_state (joints the figure lacks are skipped with a warning).
      p.start = configuration_from_names(*p.figure, p.scene.robot_state, false, p.scene_path, 0, p.warnings);
    }
    const YAML::Node goal = root["goal"];
    p.goal = configuration_from_names(*p.figure, read_named(f, goal, "goal", key_node(root, "goal")), true, path,
                                      yaml::File::line(goal), p.warnings);
  }
  // A groups file plans its joints alone: one that moves between start and goal must be in a group.
  if (!p.groups_path.empty()) {
    std::set<std::string> grouped;
    for (const auto& g : p.groups) grouped.insert(g.joints.begin(), g.joints.end());
    for (int d = 0; d < p.figure->dof_count(); ++d)
      if (!grouped.count(p.figure->dof_names()[d]) && std::abs(p.start[d] - p.goal[d]) > 1e-12) {
        const yaml::File g(p.groups_path);
        throw InputError(p.groups_path, yaml::File::line(g.root()["groups"]),
                         "joint '" + p.figure->dof_names()[d] + "' is in no group, but its start and goal differ (" +
                             number_text(p.start[d]) + " and " + number_text(p.goal[d]) + "): a group must move it");
      }
  }
  return p;
}

Problem assemble_problem(const FigureSource& figure, const std::string& scene_path, const std::string& request_path) {
  Problem p;
  p.name = std::filesystem::path(request_path.empty() ? scene_path : request_path).stem().string();
  p.figure_source = figure;
  p.scene_path = scene_path;
  p.request_path = request_path;
  load_parts(p);
  if (!request_path.empty()) {
    apply_request(p, load_motion_request(request_path));
  } else {
    p.start = configuration_from_names(*p.figure, p.scene.robot_state, false, scene_path, 0, p.warnings);
    p.goal = p.start;
  }
  return p;
}

}  // namespace anthroplan
