#pragma once
/// What the figure must avoid: static obstacles in the world frame W, and the pairs a scene allows to touch.
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "geometry/shape.h"

namespace anthroplan {

/// One collision object of a scene: its shapes with X_FS = X_WS (world frame).
struct Obstacle {
  std::string id;
  std::vector<PlacedShape> shapes;
};

struct Environment {
  std::vector<Obstacle> obstacles;
};

/// The scene's allowed collision matrix: unordered pairs of names (links or obstacle ids) that may touch.
class AllowedCollisions {
 public:
  void allow(const std::string& a, const std::string& b) { pairs_.insert(std::minmax(a, b)); }
  /// MoveIt's default entry: `name` may touch anything.
  void allow_always(const std::string& name) { always_.insert(name); }
  bool allowed(const std::string& a, const std::string& b) const {
    return always_.count(a) || always_.count(b) || pairs_.count(std::minmax(a, b)) > 0;
  }
  size_t size() const { return pairs_.size() + always_.size(); }

 private:
  std::set<std::pair<std::string, std::string>> pairs_;
  std::set<std::string> always_;
};

}  // namespace anthroplan
