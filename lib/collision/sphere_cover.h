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

/// Covers `polyhedron` (in its own frame; a closed mesh, or a triangle soup treated as its surface plus
/// whatever it encloses) with spheres of radius about `cell_m`·(sqrt 3)/2. Cells of the polyhedron's bounding
/// box are kept unless they certainly miss the solid. @pre cell_m > 0.
std::vector<Sphere> cover_with_spheres(const TriangleMesh& polyhedron, bool closed, double cell_m);

/// The sphere cover anthroplan uses for a shape: a sphere as itself (circumscribing its polyhedron), a
/// cylinder as slices along its axis when it is long, everything else as cells of edge
/// max(smallest extent, largest extent / 6).
std::vector<Sphere> sphere_cover(const Shape& shape, const TriangleMesh& polyhedron, bool closed);

/// The smallest-radius sphere centred on the bounding-box centre that holds every point.
Sphere bounding_sphere(const std::vector<Vec3>& points);

}  // namespace anthroplan
