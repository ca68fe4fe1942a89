#pragma once
/// The exact geometry backend (CGAL, exact predicates on the double coordinates given). The only part of
/// anthroplan that includes CGAL; nothing of it shows in this header.
#include <memory>

#include "geometry/shape.h"

namespace anthroplan {

/// A static triangle mesh prepared for exact queries (AABB tree; inside test when closed). All arguments are in
/// the frame of the mesh's vertices.
class ExactMesh {
 public:
  explicit ExactMesh(const TriangleMesh& mesh);
  ~ExactMesh();
  ExactMesh(ExactMesh&&) noexcept;
  ExactMesh& operator=(ExactMesh&&) noexcept;

  /// Bounds a solid (TriangleMesh::is_closed and accepted as a CGAL surface mesh).
  bool closed() const;
  const Aabb& bounds() const;
  const TriangleMesh& mesh() const;

  /// Exact: do the two shapes share a point? Surfaces touching or crossing, or — for closed meshes — one
  /// lying inside the other. O(m log n) for an `other` of m triangles.
  bool intersects(const TriangleMesh& other, bool other_closed) const;
  /// Exact: p inside or on the boundary. @pre closed().
  bool contains(const Vec3& p) const;
  /// Distance (m) from p to the surface; O(log n).
  double surface_distance(const Vec3& p) const;
  /// Distance (m) between the solids: 0 when they intersect, else the smallest distance between the surfaces
  /// over all vertex-triangle and edge-edge pairs (exact up to rounding of the final square root).
  double distance(const TriangleMesh& other, bool other_closed) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// True when a whole connected component of `other` lies inside the closed mesh `solid` (exact inside test on
/// one vertex of each component whose bounding box lies inside the solid's). The TriangleMesh form builds a
/// tree only when some component's box fits.
bool holds_component(const ExactMesh& solid, const TriangleMesh& other);
bool holds_component(const TriangleMesh& solid, const TriangleMesh& other);

/// The convex hull of `points` as a closed, outward-oriented triangle mesh. Its vertices are input points: every
/// extreme point, and possibly points that lie on the hull's faces. Empty when the points lie in one plane.
TriangleMesh convex_hull(const std::vector<Vec3>& points);

/// Exact intersection of two meshes given in one frame, containment included for closed ones; for small
/// meshes (no tree is built unless one bounding box lies inside the other).
bool meshes_intersect(const TriangleMesh& a, bool a_closed, const TriangleMesh& b, bool b_closed);

}  // namespace anthroplan
