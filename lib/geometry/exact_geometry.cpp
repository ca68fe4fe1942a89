#include "geometry/exact_geometry.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/convex_hull_3_to_face_graph.h>
#include <CGAL/squared_distance_3.h>

#include <cmath>
#include <limits>
#include <map>
#include <mutex>

namespace anthroplan {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using Segment = K::Segment_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
using Inside = CGAL::Side_of_triangle_mesh<Mesh, K>;

Point to_point(const Vec3& v) { return Point(v.x(), v.y(), v.z()); }

Triangle to_triangle(const TriangleMesh& m, const std::array<int, 3>& t) {
  return Triangle(to_point(m.vertices[t[0]]), to_point(m.vertices[t[1]]), to_point(m.vertices[t[2]]));
}

bool boxes_overlap(const Aabb& a, const Aabb& b) {
  return (a.lo.array() <= b.hi.array()).all() && (b.lo.array() <= a.hi.array()).all();
}

Aabb triangle_box(const TriangleMesh& m, const std::array<int, 3>& t) {
  Aabb b;
  for (int k = 0; k < 3; ++k) b.extend(m.vertices[t[k]]);
  return b;
}

double box_squared_distance(const Aabb& a, const Aabb& b) {
  const Vec3 gap = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0);
  return gap.squaredNorm();
}

/// Smallest squared distance between the surfaces of two disjoint triangles: vertex-triangle and edge-edge.
double triangle_squared_distance(const Triangle& s, const Triangle& t) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    best = std::min(best, CGAL::to_double(CGAL::squared_distance(s.vertex(i), t)));
    best = std::min(best, CGAL::to_double(CGAL::squared_distance(t.vertex(i), s)));
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      best = std::min(best, CGAL::to_double(CGAL::squared_distance(Segment(s.vertex(i), s.vertex((i + 1) % 3)),
                                                                   Segment(t.vertex(j), t.vertex((j + 1) % 3)))));
  return best;
}

bool box_inside(const Aabb& inner, const Aabb& outer) {
  return (inner.lo.array() >= outer.lo.array()).all() && (inner.hi.array() <= outer.hi.array()).all();
}

}  // namespace

/// True when a whole component of `other` lies inside the closed `solid` (its surfaces being apart): tested
/// on one vertex of each component whose box lies inside the solid's box.
template <class Solid>
bool holds_component_impl(const Solid& solid, const Aabb& solid_box, const TriangleMesh& other) {
  for (const auto& c : other.components())
    if (box_inside(c.box, solid_box) && solid.contains(c.vertex)) return true;
  return false;
}

bool holds_component(const ExactMesh& solid, const TriangleMesh& other) {
  return holds_component_impl(solid, solid.bounds(), other);
}

bool holds_component(const TriangleMesh& solid, const TriangleMesh& other) {
  const Aabb box = solid.bounds();
  bool any = false;
  for (const auto& c : other.components()) any = any || box_inside(c.box, box);
  if (!any) return false;
  const ExactMesh s(solid);
  return s.closed() && holds_component_impl(s, box, other);
}

struct ExactMesh::Impl {
  TriangleMesh source;
  std::vector<TriangleMesh::Component> components;  // of source
  Aabb bounds;
  Mesh mesh;
  bool closed = false;
  /// The tree of the faces (and, when closed, the inside test on it), built on the first query: many meshes
  /// (links' own distance fields, obstacles whose links are settled by the fast tiers) never get one.
  std::once_flag built;
  std::unique_ptr<Tree> tree_;
  std::unique_ptr<Inside> inside_;
  void build() {
    std::call_once(built, [this] {
      tree_ = std::make_unique<Tree>(faces(mesh).first, faces(mesh).second, mesh);
      tree_->build();
      tree_->accelerate_distance_queries();
      if (closed) inside_ = std::make_unique<Inside>(*tree_);
    });
  }
  const Tree& tree() {
    build();
    return *tree_;
  }
  const Inside* inside() {
    build();
    return inside_.get();
  }
};

ExactMesh::ExactMesh(const TriangleMesh& m) : impl_(std::make_unique<Impl>()) {
  impl_->source = m;
  impl_->components = m.components();
  impl_->bounds = m.bounds();
  std::vector<Mesh::Vertex_index> vi;
  vi.reserve(m.vertices.size());
  for (const Vec3& v : m.vertices) vi.push_back(impl_->mesh.add_vertex(to_point(v)));
  bool manifold = true;
  std::vector<std::array<int, 3>> rejected;
  for (const auto& t : m.triangles)
    if (impl_->mesh.add_face(vi[t[0]], vi[t[1]], vi[t[2]]) == Mesh::null_face()) {
      manifold = false;
      rejected.push_back(t);
    }
  if (!manifold) {
    // A non-manifold soup: keep every triangle (as isolated faces) for the surface queries; no inside test.
    for (const auto& t : rejected) {
      auto a = impl_->mesh.add_vertex(to_point(m.vertices[t[0]]));
      auto b = impl_->mesh.add_vertex(to_point(m.vertices[t[1]]));
      auto c = impl_->mesh.add_vertex(to_point(m.vertices[t[2]]));
      impl_->mesh.add_face(a, b, c);
    }
  }
  impl_->closed = manifold && m.is_closed() && CGAL::is_closed(impl_->mesh);
}

ExactMesh::~ExactMesh() = default;
ExactMesh::ExactMesh(ExactMesh&&) noexcept = default;
ExactMesh& ExactMesh::operator=(ExactMesh&&) noexcept = default;

bool ExactMesh::closed() const { return impl_->closed; }
const Aabb& ExactMesh::bounds() const { return impl_->bounds; }
const TriangleMesh& ExactMesh::mesh() const { return impl_->source; }

bool ExactMesh::contains(const Vec3& p) const {
  const Inside* inside = impl_->inside();
  return inside && (*inside)(to_point(p)) != CGAL::ON_UNBOUNDED_SIDE;
}

double ExactMesh::surface_distance(const Vec3& p) const {
  return std::sqrt(CGAL::to_double(impl_->tree().squared_distance(to_point(p))));
}

bool ExactMesh::intersects(const TriangleMesh& other, bool other_closed) const {
  const Aabb ob = other.bounds();
  if (!boxes_overlap(ob, impl_->bounds)) return false;
  for (const auto& t : other.triangles) {
    if (!boxes_overlap(triangle_box(other, t), impl_->bounds)) continue;
    if (impl_->tree().do_intersect(to_triangle(other, t))) return true;
  }
  // Surfaces apart: one solid may still hold a whole component of the other.
  if (impl_->closed && holds_component(*this, other)) return true;
  if (!other_closed) return false;
  bool fits = false;  // some component of this mesh fits in the other's box: only then build the other's tree
  for (const auto& c : impl_->components) fits = fits || box_inside(c.box, ob);
  if (!fits) return false;
  const ExactMesh o(other);
  if (!o.closed()) return false;
  for (const auto& c : impl_->components)
    if (box_inside(c.box, ob) && o.contains(c.vertex)) return true;
  return false;
}

double ExactMesh::distance(const TriangleMesh& other, bool other_closed) const {
  if (intersects(other, other_closed)) return 0.0;
  // Start from vertex-to-surface distances (tree queries), then refine with every triangle pair whose boxes
  // are closer than the best so far.
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& v : other.vertices) best = std::min(best, CGAL::to_double(impl_->tree().squared_distance(to_point(v))));
  const TriangleMesh& self = impl_->source;
  std::vector<Aabb> other_boxes;
  other_boxes.reserve(other.triangles.size());
  for (const auto& t : other.triangles) other_boxes.push_back(triangle_box(other, t));
  const Aabb other_bounds = other.bounds();
  for (const auto& s : self.triangles) {
    const Aabb sb = triangle_box(self, s);
    if (box_squared_distance(sb, other_bounds) >= best) continue;
    const Triangle ts = to_triangle(self, s);
    for (size_t j = 0; j < other.triangles.size(); ++j) {
      if (box_squared_distance(sb, other_boxes[j]) >= best) continue;
      best = std::min(best, triangle_squared_distance(ts, to_triangle(other, other.triangles[j])));
    }
  }
  return std::sqrt(best);
}

TriangleMesh convex_hull(const std::vector<Vec3>& points) {
  // From the Delaunay triangulation (exact predicates, degeneracies resolved symbolically), not CGAL 5.5's
  // quickhull: that one reads and unlinks freed list nodes on inputs with many coplanar points, such as a
  // cylinder's prism posed in a link frame (seen under valgrind on Baxter's right_upper_elbow_visual).
  // Points on the hull's faces may stay as vertices of the triangulated faces.
  std::vector<Point> pts;
  pts.reserve(points.size());
  for (const Vec3& p : points) pts.push_back(to_point(p));
  const CGAL::Delaunay_triangulation_3<K> dt(pts.begin(), pts.end());
  if (dt.dimension() < 3) return {};
  Mesh hull;
  CGAL::convex_hull_3_to_face_graph(dt, hull);
  TriangleMesh out;
  std::map<Mesh::Vertex_index, int> index;
  for (auto v : hull.vertices()) {
    index[v] = static_cast<int>(out.vertices.size());
    const Point& p = hull.point(v);
    out.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (auto f : hull.faces()) {
    std::vector<int> ids;
    for (auto v : CGAL::vertices_around_face(hull.halfedge(f), hull)) ids.push_back(index[v]);
    for (size_t k = 1; k + 1 < ids.size(); ++k) out.triangles.push_back({ids[0], ids[k], ids[k + 1]});
  }
  return out;
}

bool meshes_intersect(const TriangleMesh& a, bool a_closed, const TriangleMesh& b, bool b_closed) {
  const Aabb ab = a.bounds(), bb = b.bounds();
  if (!boxes_overlap(ab, bb)) return false;
  std::vector<Aabb> b_boxes;
  b_boxes.reserve(b.triangles.size());
  for (const auto& t : b.triangles) b_boxes.push_back(triangle_box(b, t));
  for (const auto& s : a.triangles) {
    const Aabb sb = triangle_box(a, s);
    if (!boxes_overlap(sb, bb)) continue;
    const Triangle ts = to_triangle(a, s);
    for (size_t j = 0; j < b.triangles.size(); ++j)
      if (boxes_overlap(sb, b_boxes[j]) && CGAL::do_intersect(ts, to_triangle(b, b.triangles[j]))) return true;
  }
  return (a_closed && holds_component(a, b)) || (b_closed && holds_component(b, a));
}

}  // namespace anthroplan
