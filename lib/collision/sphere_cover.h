#pragma once
/// Conservative sphere covers of collision shapes: every point of the shape's circumscribing polyhedron
/// (geometry/shape.h) lies inside at least one sphere, so "every sphere free" implies "the shape is free".
#include <vector>

#include "geometry/shape.h"

namespace anthroplan {

struct Sphere {
  Vec3 center = Vec3::Zero();
  double radius = 0.0;
};

/// A two-level cover: `spheres` cover the solid; children[i] (possibly empty) cover the part of the solid
/// inside spheres[i] with spheres of half the radius, so that a sphere that cannot be cleared may be cleared
/// by its children. An empty children[i] means spheres[i] has no finer cover.
struct SphereCover {
  std::vector<Sphere> spheres;
  std::vector<std::vector<Sphere>> children;
  void append(const SphereCover& other, const Pose& X_AB);  ///< adds `other`, mapped from frame B to A
};

/// Covers `polyhedron` (in its own frame; a closed mesh, or a triangle soup treated as its surface plus
/// whatever it encloses) with the circumscribed spheres of cells of edge about `cell_m` (children: the
/// cells' eight octants). Cells of the polyhedron's bounding box are kept unless they certainly miss the
/// solid. @pre cell_m > 0.
SphereCover cover_with_spheres(const TriangleMesh& polyhedron, bool closed, double cell_m);

/// The sphere cover anthroplan uses for a shape: a sphere as itself (circumscribing its polyhedron), a
/// cylinder as slices along its axis when it is long, everything else as cells of edge
/// max(smallest extent, largest extent / 6).
SphereCover sphere_cover(const Shape& shape, const TriangleMesh& polyhedron, bool closed);

/// The smallest-radius sphere centred on the bounding-box centre that holds every point.
Sphere bounding_sphere(const std::vector<Vec3>& points);

}  // namespace anthroplan
