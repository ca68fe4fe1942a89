#include "io/gltf_export.h"

#include <tiny_gltf.h>

#include <cstring>
#include <sstream>
#include <stdexcept>

#include "io/result_record.h"
#include "metrics/path_metrics.h"
#include "model/kinematics.h"

namespace anthroplan {

namespace {

/// Appends raw bytes to the single buffer, 4-byte aligned, and returns a buffer view over them.
int add_view(tinygltf::Model& model, const void* data, size_t bytes, int target) {
  std::vector<unsigned char>& buf = model.buffers[0].data;
  while (buf.size() % 4) buf.push_back(0);
  const size_t offset = buf.size();
  buf.resize(offset + bytes);
  std::memcpy(buf.data() + offset, data, bytes);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = bytes;
  if (target) view.target = target;
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

/// An accessor over `count` float elements of `components` each (type: TINYGLTF_TYPE_*).
int add_float_accessor(tinygltf::Model& model, const std::vector<float>& values, int components, int type, int target,
                       bool with_bounds) {
  tinygltf::Accessor a;
  a.bufferView = add_view(model, values.data(), values.size() * sizeof(float), target);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.count = values.size() / components;
  a.type = type;
  if (with_bounds) {
    a.minValues.assign(components, 1e300);
    a.maxValues.assign(components, -1e300);
    for (size_t i = 0; i < values.size(); ++i) {
      a.minValues[i % components] = std::min<double>(a.minValues[i % components], values[i]);
      a.maxValues[i % components] = std::max<double>(a.maxValues[i % components], values[i]);
    }
  }
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size()) - 1;
}

int add_material(tinygltf::Model& model, const std::string& name, double r, double g, double b) {
  tinygltf::Material m;
  m.name = name;
  m.pbrMetallicRoughness.baseColorFactor = {r, g, b, 1.0};
  m.pbrMetallicRoughness.metallicFactor = 0.0;
  m.pbrMetallicRoughness.roughnessFactor = 0.8;
  model.materials.push_back(m);
  return static_cast<int>(model.materials.size()) - 1;
}

/// A flat-shaded mesh (three vertices per triangle, face normals); -1 for an empty one.
int add_mesh(tinygltf::Model& model, const std::string& name, const TriangleMesh& mesh, int material) {
  if (mesh.triangles.empty()) return -1;
  std::vector<float> positions, normals;
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    Vec3 n = (b - a).cross(c - a);
    n = n.norm() > 0 ? n.normalized() : Vec3::UnitZ();
    for (const Vec3* v : {&a, &b, &c})
      for (int k = 0; k < 3; ++k) {
        positions.push_back(static_cast<float>((*v)[k]));
        normals.push_back(static_cast<float>(n[k]));
      }
  }
  tinygltf::Primitive p;
  p.attributes["POSITION"] = add_float_accessor(model, positions, 3, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  p.attributes["NORMAL"] = add_float_accessor(model, normals, 3, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  p.material = material;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh m;
  m.name = name;
  m.primitives.push_back(p);
  model.meshes.push_back(m);
  return static_cast<int>(model.meshes.size()) - 1;
}

void set_pose(tinygltf::Node& node, const Pose& X) {
  const Eigen::Quaterniond q(X.rotation());
  node.translation = {X.translation().x(), X.translation().y(), X.translation().z()};
  node.rotation = {q.x(), q.y(), q.z(), q.w()};
}

}  // namespace

GltfSummary export_gltf(const Problem& problem, const std::vector<Eigen::VectorXd>& trajectory, const std::string& path) {
  if (trajectory.empty()) throw std::invalid_argument("export_gltf: the trajectory has no points");
  const Figure& f = *problem.figure;
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "anthroplan";
  model.buffers.resize(1);
  tinygltf::Scene scene;
  scene.name = problem.name;
  GltfSummary summary;

  const int obstacle_material = add_material(model, "obstacle", 0.72, 0.72, 0.76);
  for (const Obstacle& o : problem.scene.environment.obstacles) {
    tinygltf::Node node;
    node.name = o.id;
    node.mesh = add_mesh(model, o.id, surface_mesh(o.shapes), obstacle_material);
    model.nodes.push_back(node);
    scene.nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
    ++summary.obstacle_nodes;
  }

  // Keyframes: the points where time advances (the first always).
  const std::vector<double> time = timestamps_at_velocity_limits(f, trajectory);
  std::vector<size_t> kept{0};
  for (size_t i = 1; i < trajectory.size(); ++i)
    if (static_cast<float>(time[i]) > static_cast<float>(time[kept.back()])) kept.push_back(i);
  summary.keyframes = static_cast<int>(kept.size());
  summary.duration_s = time[kept.back()];
  std::vector<float> times;
  for (size_t i : kept) times.push_back(static_cast<float>(time[i]));
  std::vector<FigureState> states(kept.size());
  for (size_t k = 0; k < kept.size(); ++k) forward_kinematics(f, trajectory[kept[k]], states[k]);

  const int figure_material = add_material(model, "figure", 0.90, 0.56, 0.32);
  tinygltf::Animation animation;
  animation.name = "motion";
  const int input = add_float_accessor(model, times, 1, TINYGLTF_TYPE_SCALAR, 0, true);
  for (size_t l = 0; l < f.links().size(); ++l) {
    const Link& link = f.links()[l];
    tinygltf::Node node;
    node.name = link.name;
    node.mesh = add_mesh(model, link.name, surface_mesh(link.collision), figure_material);
    set_pose(node, link_pose(f, states[0], static_cast<int>(l)));
    model.nodes.push_back(node);
    const int index = static_cast<int>(model.nodes.size()) - 1;
    scene.nodes.push_back(index);
    ++summary.link_nodes;
    std::vector<float> translations, rotations;
    for (const FigureState& s : states) {
      const Pose X = link_pose(f, s, static_cast<int>(l));
      Eigen::Quaterniond q(X.rotation());
      if (!rotations.empty()) {  // the shorter way round from the previous keyframe
        const size_t r = rotations.size() - 4;
        if (q.x() * rotations[r] + q.y() * rotations[r + 1] + q.z() * rotations[r + 2] + q.w() * rotations[r + 3] < 0)
          q.coeffs() *= -1;
      }
      for (int k = 0; k < 3; ++k) translations.push_back(static_cast<float>(X.translation()[k]));
      for (double c : {q.x(), q.y(), q.z(), q.w()}) rotations.push_back(static_cast<float>(c));
    }
    const std::pair<const char*, std::pair<const std::vector<float>*, int>> channels[] = {
        {"translation", {&translations, TINYGLTF_TYPE_VEC3}}, {"rotation", {&rotations, TINYGLTF_TYPE_VEC4}}};
    for (const auto& [target, values] : channels) {
      tinygltf::AnimationSampler sampler;
      sampler.input = input;
      sampler.output = add_float_accessor(model, *values.first, values.second == TINYGLTF_TYPE_VEC3 ? 3 : 4,
                                          values.second, 0, false);
      sampler.interpolation = "LINEAR";
      animation.samplers.push_back(sampler);
      tinygltf::AnimationChannel channel;
      channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
      channel.target_node = index;
      channel.target_path = target;
      animation.channels.push_back(channel);
    }
  }
  model.animations.push_back(animation);
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/false, /*writeBinary=*/true))
    throw std::runtime_error(path + ": cannot encode the glTF binary");
  write_file_atomically(path, out.str());
  return summary;
}

}  // namespace anthroplan
