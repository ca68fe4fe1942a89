#include "scene/planning_scene.h"

#include <sstream>

#include "core/error.h"
#include "geometry/mesh_io.h"
#include "scene/yaml_reader.h"

namespace anthroplan {

namespace {

void read_header(const yaml::File& f, const YAML::Node& h, const std::string& where) {
  f.expect_map(h, {"frame_id", "stamp", "seq"}, where + " header");
}

Pose frame_pose(const yaml::File& f, const YAML::Node& object, const SceneFrames& frames, const std::string& where) {
  const YAML::Node h = object["header"];
  if (!h) return Pose::Identity();
  read_header(f, h, where);
  const std::string frame = h["frame_id"] ? f.string(h["frame_id"], where + " frame_id") : "";
  std::string bare = frame;
  if (!bare.empty() && bare[0] == '/') bare = bare.substr(1);
  if (bare.empty() || bare == "world") return Pose::Identity();
  if (bare == frames.root_link) return frames.X_W_root;
  f.fail(h["frame_id"], where + ": frame_id '" + frame + "' is neither empty, 'world' nor the figure's root link '" +
                            frames.root_link + "'");
}

std::vector<std::pair<std::string, double>> read_joint_state(const yaml::File& f, const YAML::Node& js,
                                                             const std::string& where) {
  f.expect_map(js, {"header", "name", "position", "velocity", "effort"}, where);
  if (js["header"]) read_header(f, js["header"], where);
  std::vector<std::pair<std::string, double>> out;
  if (!js["name"] && !js["position"]) return out;
  const auto names = f.strings(f.required(js, "name", where), where + " name");
  const auto pos = f.numbers(f.required(js, "position", where), where + " position");
  if (names.size() != pos.size())
    f.fail(js["position"], where + ": " + std::to_string(names.size()) + " names but " + std::to_string(pos.size()) +
                               " positions");
  for (size_t i = 0; i < names.size(); ++i) {
    for (size_t k = 0; k < i; ++k)
      if (names[k] == names[i]) f.fail(js["name"], where + ": joint '" + names[i] + "' named twice");
    out.emplace_back(names[i], pos[i]);
  }
  return out;
}

std::vector<std::pair<std::string, double>> read_robot_state(const yaml::File& f, const YAML::Node& rs,
                                                             const std::string& where) {
  f.expect_map(rs, {"joint_state", "multi_dof_joint_state", "attached_collision_objects", "is_diff"}, where);
  if (const YAML::Node m = rs["multi_dof_joint_state"])
    f.expect_map(m, {"header", "joint_names", "transforms", "twist", "wrench"}, where + " multi_dof_joint_state");
  if (const YAML::Node a = rs["attached_collision_objects"]; a && a.size() > 0)
    f.fail(a, where + ": attached collision objects are not supported");
  if (!rs["joint_state"]) return {};
  return read_joint_state(f, rs["joint_state"], where + " joint_state");
}

Shape read_primitive(const yaml::File& f, const YAML::Node& p, const std::string& where) {
  f.expect_map(p, {"type", "dimensions"}, where);
  const YAML::Node t = f.required(p, "type", where);
  const std::string type = f.string(t, where + " type");
  const YAML::Node dn = f.required(p, "dimensions", where);
  std::vector<double> d = f.numbers(dn, where + " dimensions");
  for (double v : d) {
    if (!(v > 0)) f.fail(dn, where + ": dimensions must be positive, got " + std::to_string(v));
    if (v > kMaxLength_m) {
      std::ostringstream value;
      value << v;
      f.fail(dn, where + ": dimension " + value.str() + " m exceeds the largest allowed, 1e4 m");
    }
  }
  // shape_msgs/SolidPrimitive: BOX=1, SPHERE=2, CYLINDER=3 (numeric types as older MoveIt writes them).
  if (type == "box" || type == "1") {
    if (d.size() != 3) f.fail(dn, where + ": a box needs 3 dimensions [x, y, z]");
    return Shape::box(Vec3(d[0], d[1], d[2]));
  }
  if (type == "sphere" || type == "2") {
    if (d.size() != 1) f.fail(dn, where + ": a sphere needs 1 dimension [radius]");
    return Shape::sphere(d[0]);
  }
  if (type == "cylinder" || type == "3") {
    if (d.size() != 2) f.fail(dn, where + ": a cylinder needs 2 dimensions [height, radius]");
    return Shape::cylinder(d[1], d[0]);
  }
  f.fail(t, where + ": unsupported primitive type '" + type + "'; expected box, cylinder or sphere");
}

Shape read_mesh(const yaml::File& f, const YAML::Node& m, const std::string& where) {
  f.expect_map(m, {"resource", "scale", "vertices", "triangles"}, where);
  const Vec3 scale = m["scale"] ? f.vec3(m["scale"], where + " scale") : Vec3::Ones();
  if (m["resource"]) {
    if (m["vertices"] || m["triangles"]) f.fail(m, where + ": give either resource or vertices/triangles");
    const std::string path = f.relative_path(m["resource"], where + " resource");
    try {
      return Shape::from_mesh(std::make_shared<const TriangleMesh>(load_mesh(path, scale)), path);
    } catch (const InputError& e) {  // the scene's line too: the fault may be its scale as well as the mesh
      f.fail(m, where + ": " + e.what());
    }
  }
  TriangleMesh mesh;
  const YAML::Node vs = f.required(m, "vertices", where);
  f.expect_sequence(vs, where + " vertices");
  for (const auto& v : vs) {
    mesh.vertices.push_back(f.vec3(v, where + " vertex").cwiseProduct(scale));
    if (!(mesh.vertices.back().cwiseAbs().maxCoeff() <= kMaxLength_m)) f.fail(v, where + ": a vertex beyond 1e4 m");
  }
  const YAML::Node ts = f.required(m, "triangles", where);
  f.expect_sequence(ts, where + " triangles");
  for (const auto& t : ts) {
    std::vector<double> idx;
    if (t.IsMap()) {
      f.expect_map(t, {"vertex_indices"}, where + " triangle");
      idx = f.numbers(f.required(t, "vertex_indices", where), where + " vertex_indices", 3);
    } else {
      idx = f.numbers(t, where + " triangle", 3);
    }
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k) {
      if (idx[k] < 0 || idx[k] >= static_cast<double>(mesh.vertices.size()) || idx[k] != std::floor(idx[k]))
        f.fail(t, where + ": vertex index " + std::to_string(idx[k]) + " out of range");
      tri[k] = static_cast<int>(idx[k]);
    }
    mesh.triangles.push_back(tri);
  }
  if (mesh.triangles.empty()) f.fail(ts, where + ": a mesh needs at least one triangle");
  return Shape::from_mesh(std::make_shared<const TriangleMesh>(std::move(mesh)), f.path() + " (inline mesh)");
}

/// Shapes and their poses: `shapes` and `poses` lists of equal length.
void read_shapes(const yaml::File& f, const YAML::Node& object, const char* shapes_key, const char* poses_key,
                 const Pose& X_WO, const std::string& where, bool mesh, Obstacle& out) {
  const YAML::Node shapes = object[shapes_key];
  if (!shapes) return;
  f.expect_sequence(shapes, where + " " + shapes_key);
  const YAML::Node poses = object[poses_key];
  if (shapes.size() > 0 && !poses) f.fail(shapes, where + ": " + shapes_key + " given without " + poses_key);
  if (poses) {
    f.expect_sequence(poses, where + " " + poses_key);
    if (poses.size() != shapes.size())
      f.fail(poses, where + ": " + std::to_string(shapes.size()) + " " + shapes_key + " but " +
                        std::to_string(poses.size()) + " " + poses_key);
  }
  for (size_t i = 0; i < shapes.size(); ++i) {
    const std::string w = where + " " + shapes_key + "[" + std::to_string(i) + "]";
    PlacedShape ps;
    ps.shape = mesh ? read_mesh(f, shapes[i], w) : read_primitive(f, shapes[i], w);
    ps.X_FS = X_WO * f.pose(poses[i], w + " pose");
    out.shapes.push_back(std::move(ps));
  }
}

}  // namespace

PlanningScene load_planning_scene(const std::string& path, const SceneFrames& frames) {
  const yaml::File f(path);
  PlanningScene scene;
  scene.source = path;
  const YAML::Node root = f.root();
  f.expect_map(root, {"name", "world", "robot_state", "robot_model_name", "fixed_frame_transforms",
                      "allowed_collision_matrix", "link_padding", "link_scale", "object_colors", "is_diff"},
               "planning scene");
  if (const YAML::Node w = root["world"]) {
    f.expect_map(w, {"collision_objects", "octomap"}, "world");
    if (const YAML::Node objects = w["collision_objects"]) {
      f.expect_sequence(objects, "world.collision_objects");
      for (size_t i = 0; i < objects.size(); ++i) {
        const YAML::Node o = objects[i];
        std::string where = "collision object " + std::to_string(i);
        f.expect_map(o, {"id", "header", "pose", "type", "primitives", "primitive_poses", "meshes", "mesh_poses",
                         "planes", "plane_poses", "subframe_names", "subframe_poses", "operation"},
                     where);
        Obstacle obstacle;
        obstacle.id = f.string(f.required(o, "id", where), where + " id");
        where = "collision object '" + obstacle.id + "'";
        if (const YAML::Node op = o["operation"]) {
          const std::string s = f.string(op, where + " operation");
          if (s != "0" && s != "add" && s != "ADD") f.fail(op, where + ": operation '" + s + "': expected add (0)");
        }
        if (const YAML::Node pl = o["planes"]; pl && !pl.IsNull() && !(pl.IsSequence() && pl.size() == 0))
          f.fail(pl, where + ": plane shapes are not supported (use a thin box)");
        const Pose X_WO = frame_pose(f, o, frames, where) * (o["pose"] ? f.pose(o["pose"], where + " pose") : Pose::Identity());
        read_shapes(f, o, "primitives", "primitive_poses", X_WO, where, false, obstacle);
        read_shapes(f, o, "meshes", "mesh_poses", X_WO, where, true, obstacle);
        for (const auto& other : scene.environment.obstacles)
          if (other.id == obstacle.id) f.fail(o["id"], "duplicate collision object id '" + obstacle.id + "'");
        scene.environment.obstacles.push_back(std::move(obstacle));
      }
    }
    if (const YAML::Node oc = w["octomap"]; oc && !oc.IsNull() && oc.size() > 0)
      f.fail(oc, "world: octomaps are not supported");
  }
  if (const YAML::Node acm = root["allowed_collision_matrix"]) {
    scene.allowed_line = yaml::File::line(acm);
    f.expect_map(acm, {"entry_names", "entry_values", "default_entry_names", "default_entry_values"},
                 "allowed_collision_matrix");
    if (acm["entry_names"] || acm["entry_values"]) {
      const YAML::Node names_node = f.required(acm, "entry_names", "allowed_collision_matrix");
      const auto names = f.strings(names_node, "entry_names");
      for (size_t i = 0; i < names.size(); ++i)
        for (size_t j = 0; j < i; ++j)
          if (names[i] == names[j]) f.fail(names_node[i], "allowed_collision_matrix: '" + names[i] + "' named twice");
      scene.allowed_names.insert(scene.allowed_names.end(), names.begin(), names.end());
      const YAML::Node values = f.required(acm, "entry_values", "allowed_collision_matrix");
      f.expect_sequence(values, "allowed_collision_matrix entry_values");
      if (values.size() != names.size())
        f.fail(values, "allowed_collision_matrix: " + std::to_string(names.size()) + " names but " +
                           std::to_string(values.size()) + " rows");
      for (size_t i = 0; i < names.size(); ++i) {
        const YAML::Node row = values[i];
        f.expect_sequence(row, "allowed_collision_matrix row");
        if (row.size() != names.size())
          f.fail(row, "allowed_collision_matrix row " + std::to_string(i) + ": expected " +
                          std::to_string(names.size()) + " values, got " + std::to_string(row.size()));
      }
      // MoveIt's matrix is symmetric: an entry that says one thing for (a, b) and another for (b, a) is a mistake.
      for (size_t i = 0; i < names.size(); ++i)
        for (size_t j = 0; j < names.size(); ++j) {
          const bool ij = f.boolean(values[i][j], "allowed_collision_matrix value");
          if (j < i && ij != f.boolean(values[j][i], "allowed_collision_matrix value"))
            f.fail(values[i], "allowed_collision_matrix: (" + names[i] + ", " + names[j] + ") is " + (ij ? "true" : "false") +
                                  " but (" + names[j] + ", " + names[i] + ") is " + (ij ? "false" : "true") +
                                  ": expected a symmetric matrix");
          if (ij && i != j) scene.allowed.allow(names[i], names[j]);
        }
    }
    if (acm["default_entry_names"] || acm["default_entry_values"]) {
      const auto names = f.strings(f.required(acm, "default_entry_names", "allowed_collision_matrix"), "default_entry_names");
      scene.allowed_names.insert(scene.allowed_names.end(), names.begin(), names.end());
      const YAML::Node values = f.required(acm, "default_entry_values", "allowed_collision_matrix");
      f.expect_sequence(values, "default_entry_values");
      if (values.size() != names.size()) f.fail(values, "default_entry_values: expected one value per name");
      for (size_t i = 0; i < names.size(); ++i)
        if (f.boolean(values[i], "default_entry_values")) scene.allowed.allow_always(names[i]);
    }
  }
  if (const YAML::Node rs = root["robot_state"]) scene.robot_state = read_robot_state(f, rs, "robot_state");
  if (const YAML::Node ff = root["fixed_frame_transforms"]) {
    f.expect_sequence(ff, "fixed_frame_transforms");
    for (const auto& t : ff) f.expect_map(t, {"header", "child_frame_id", "transform"}, "fixed_frame_transforms entry");
  }
  return scene;
}

MotionRequest load_motion_request(const std::string& path) {
  const yaml::File f(path);
  MotionRequest r;
  r.source = path;
  const YAML::Node root = f.root();
  f.expect_map(root, {"workspace_parameters", "start_state", "goal_constraints", "path_constraints",
                      "trajectory_constraints", "reference_trajectories", "pipeline_id", "planner_id", "group_name",
                      "num_planning_attempts", "allowed_planning_time", "max_velocity_scaling_factor",
                      "max_acceleration_scaling_factor", "cartesian_speed_end_effector_link", "max_cartesian_speed",
                      "cartesian_speed_limited_link"},
               "motion plan request");
  if (const YAML::Node w = root["workspace_parameters"])
    f.expect_map(w, {"header", "min_corner", "max_corner"}, "workspace_parameters");
  if (const YAML::Node s = root["start_state"]) {
    r.start = read_robot_state(f, s, "start_state");
    r.start_line = yaml::File::line(s);
  }
  const YAML::Node goals = f.required(root, "goal_constraints", "motion plan request");
  f.expect_sequence(goals, "goal_constraints");
  if (goals.size() == 0) f.fail(goals, "goal_constraints: expected at least one entry");
  if (goals.size() > 1)
    f.fail(goals[1], "goal_constraints: " + std::to_string(goals.size()) +
                         " entries (any one of them, for MoveIt); anthroplan plans to one goal: give one");
  const YAML::Node g = goals[0];
  r.goal_line = yaml::File::line(g);
  f.expect_map(g, {"name", "joint_constraints", "position_constraints", "orientation_constraints",
                   "visibility_constraints"},
               "goal_constraints[0]");
  for (const char* other : {"position_constraints", "orientation_constraints", "visibility_constraints"})
    if (g[other] && g[other].size() > 0)
      f.fail(g[other], std::string("goal_constraints[0]: ") + other + " are not supported; give joint_constraints");
  const YAML::Node jcs = f.required(g, "joint_constraints", "goal_constraints[0]");
  f.expect_sequence(jcs, "joint_constraints");
  if (jcs.size() == 0) f.fail(jcs, "joint_constraints: expected at least one joint constraint (the goal)");
  for (const auto& jc : jcs) {
    f.expect_map(jc, {"joint_name", "position", "tolerance_above", "tolerance_below", "weight"}, "joint constraint");
    const std::string name = f.string(f.required(jc, "joint_name", "joint constraint"), "joint_name");
    for (const auto& [earlier, value] : r.goal)
      if (earlier == name) f.fail(jc["joint_name"], "joint_constraints: joint '" + name + "' constrained twice");
    r.goal.emplace_back(name, f.number(f.required(jc, "position", "joint constraint"), "position"));
  }
  return r;
}

}  // namespace anthroplan
