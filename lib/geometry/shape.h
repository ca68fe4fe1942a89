#pragma once
/// Collision shapes and triangle meshes. Frames: a PlacedShape's X_FS is the pose of the shape's own frame S
/// in the frame F it is attached to (a link, or the world). Lengths in metres.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/pose.h"

namespace anthroplan {

/// An indexed triangle mesh. Triangles are counter-clockwise seen from outside when the mesh is closed.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;

  Aabb bounds() const;
  /// True when every edge is shared by exactly two triangles with opposite orientations (a closed,
  /// consistently oriented 2-manifold): only then does the mesh bound a solid.
  bool is_closed() const;
  /// Closed, of positive volume, and every vertex on the inner side of every face plane (relative
  /// tolerance 1e-9 of the bounding-box diagonal).
  bool is_convex() const;
  /// One vertex and the bounding box of each connected component (triangles sharing vertices), for
  /// containment tests: a component can lie inside a solid only if its box lies inside the solid's box.
  struct Component {
    Vec3 vertex;
    Aabb box;
  };
  std::vector<Component> components() const;
  /// The mesh with every vertex mapped through X_AB (vertices given in B, returned in A).
  TriangleMesh transformed(const Pose& X_AB) const;
};

enum class ShapeType { box, cylinder, sphere, mesh };

/// A primitive or a mesh in its own frame S: box centred at S with full extents `size`; cylinder along S's z
/// axis, centred, `radius` and `length`; sphere centred, `radius`; mesh vertices in S (URDF scale applied).
struct Shape {
  ShapeType type = ShapeType::box;
  Vec3 size = Vec3::Zero();
  double radius = 0.0;
  double length = 0.0;
  std::shared_ptr<const TriangleMesh> mesh;
  std::string source;  ///< where a mesh came from (file path), for messages

  static Shape box(const Vec3& size);
  static Shape cylinder(double radius, double length);
  static Shape sphere(double radius);
  static Shape from_mesh(std::shared_ptr<const TriangleMesh> mesh, std::string source);
};

struct PlacedShape {
  Shape shape;
  Pose X_FS = Pose::Identity();
};

/// The largest length (m) a scene or a figure may give: a dimension, a coordinate of a position or of a mesh
/// vertex (10 km). Inputs beyond it are errors; the distance fields and grids are sized from these extents.
constexpr double kMaxLength_m = 1e4;

/// Sides of the prism a cylinder is checked as: a regular polygon with vertices at angles 2 pi i / sides and
/// the cylinder's circle inscribed, times the cylinder's length along z.
constexpr int kCylinderSides = 32;

/// A closed polyhedron, in S, that contains the shape: boxes and meshes as they are, cylinders as a
/// circumscribing kCylinderSides-gon prism, spheres as a circumscribing subdivided icosahedron. Free for the polyhedron
/// implies free for the real shape; the polyhedron exceeds the shape by at most 0.5% of the radius
/// (cylinder) or 2% (sphere).
TriangleMesh circumscribing_polyhedron(const Shape& shape);

/// The shapes' circumscribing polyhedra placed in their common frame F, as one mesh: what pictures and
/// exported scenes show of a link or an obstacle.
TriangleMesh surface_mesh(const std::vector<PlacedShape>& shapes);

/// A closed torus about the z axis through the origin (major radius R, tube radius r, metres) as
/// `around` x `tube` quads, each two triangles, wound outwards: a curved, non-convex obstacle for tests and
/// benchmarks. @pre R > r > 0, around >= 3, tube >= 3.
TriangleMesh torus_mesh(double R, double r, int around, int tube);

/// The point of triangle (a, b, c) closest to p (Ericson, Real-Time Collision Detection, 5.1.5). O(1).
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Distance (m) from p to the surface of `mesh` by brute force over its triangles. O(triangles).
double surface_distance(const TriangleMesh& mesh, const Vec3& p);

/// Short human-readable name of the shape: "box 0.1x0.2x0.3", "cylinder r=0.05 l=0.4", "mesh foo.stl".
std::string describe(const Shape& shape);

}  // namespace anthroplan
