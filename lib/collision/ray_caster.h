#pragma once
/// Rays against triangle meshes with Embree, for pictures (io/render.h): the same ray engine the collision
/// queries use. World frame W, metres. No Embree type appears here.
#include <memory>
#include <vector>

#include "geometry/shape.h"

namespace anthroplan {

class RayCaster {
 public:
  /// The meshes (in W) become items 0, 1, ... in the order given. Empty meshes are allowed (never hit).
  explicit RayCaster(const std::vector<TriangleMesh>& meshes);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  struct Hit {
    bool hit = false;
    double distance = 0.0;  ///< along the unit direction (m)
    Vec3 normal = Vec3::Zero();  ///< unit geometric normal of the triangle hit, facing the ray's origin
    int item = -1;          ///< index of the mesh hit
  };
  /// The nearest hit of the ray origin + t * direction (direction unit length) with t in [t_near, t_far].
  Hit cast(const Vec3& origin, const Vec3& direction, double t_near, double t_far) const;
  /// True when something lies on the ray within [t_near, t_far] (shadow rays).
  bool occluded(const Vec3& origin, const Vec3& direction, double t_near, double t_far) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace anthroplan
