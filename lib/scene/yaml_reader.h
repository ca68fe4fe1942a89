#pragma once
/// Validated reading of YAML files: every error names the file, the line and what was expected. Internal to
/// lib/scene (it exposes yaml-cpp).
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "core/pose.h"

namespace anthroplan::yaml {

class File {
 public:
  /// Loads and parses `path`. @throws InputError for a missing file or malformed YAML (with its line), a
  /// second document, a key given twice in any map, a NUL byte.
  explicit File(std::string path);
  const std::string& path() const { return path_; }
  const YAML::Node& root() const { return root_; }

  /// 1-based line of a node (0 when unknown).
  static int line(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const;

  /// `n` must be a map whose keys are all in `allowed`; `where` names it in messages ("collision object").
  void expect_map(const YAML::Node& n, std::initializer_list<const char*> allowed, const std::string& where) const;
  void expect_sequence(const YAML::Node& n, const std::string& where) const;
  /// Map node `key` of `parent`, which must be present.
  YAML::Node required(const YAML::Node& parent, const char* key, const std::string& where) const;

  double number(const YAML::Node& n, const std::string& what) const;          ///< finite
  std::string string(const YAML::Node& n, const std::string& what) const;
  bool boolean(const YAML::Node& n, const std::string& what) const;
  std::vector<double> numbers(const YAML::Node& n, const std::string& what, int count = -1) const;
  std::vector<std::string> strings(const YAML::Node& n, const std::string& what) const;
  /// `[x, y, z]` or `{x: , y: , z: }`.
  Vec3 vec3(const YAML::Node& n, const std::string& what) const;
  /// A geometry_msgs/Pose: position ([x,y,z] or map), orientation ([x,y,z,w] or map; absent: identity).
  Pose pose(const YAML::Node& n, const std::string& what) const;
  /// A path inside the file, made relative to the file's directory.
  std::string relative_path(const YAML::Node& n, const std::string& what) const;

 private:
  /// The parse-event checks of File(): a second document, duplicate keys, text after the document.
  void check_events(const std::string& text) const;
  std::string path_;
  YAML::Node root_;
};

}  // namespace anthroplan::yaml
