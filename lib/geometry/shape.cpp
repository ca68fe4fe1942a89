#include "geometry/shape.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

namespace anthroplan {

Aabb TriangleMesh::bounds() const {
  Aabb b;
  for (const Vec3& v : vertices) b.extend(v);
  return b;
}

bool TriangleMesh::is_closed() const {
  if (triangles.empty()) return false;
  // Every directed edge once, and its reverse once: the directed edges, sorted, hold no repeat, and each one's
  // reverse is among them.
  std::vector<std::pair<int, int>> directed;
  directed.reserve(3 * triangles.size());
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) directed.emplace_back(t[k], t[(k + 1) % 3]);
  std::sort(directed.begin(), directed.end());
  if (std::adjacent_find(directed.begin(), directed.end()) != directed.end()) return false;
  for (const auto& [a, b] : directed)
    if (!std::binary_search(directed.begin(), directed.end(), std::make_pair(b, a))) return false;
  return true;
}

bool TriangleMesh::is_convex() const {
  if (!is_closed()) return false;
  const Aabb b = bounds();
  const double scale = std::max(1e-12, (b.hi - b.lo).norm());
  double volume6 = 0;  // six times the signed volume (divergence theorem)
  for (const auto& t : triangles) volume6 += vertices[t[0]].dot(vertices[t[1]].cross(vertices[t[2]]));
  if (!(volume6 > 1e-9 * scale * scale * scale)) return false;
  for (const auto& t : triangles) {
    const Vec3 &a = vertices[t[0]], &b2 = vertices[t[1]], &c = vertices[t[2]];
    const Vec3 n = (b2 - a).cross(c - a).normalized();
    const double d = n.dot(a);
    for (const Vec3& v : vertices)
      if (n.dot(v) - d > 1e-9 * scale) return false;
  }
  return true;
}

std::vector<TriangleMesh::Component> TriangleMesh::components() const {
  std::vector<int> parent(vertices.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> used(vertices.size(), 0);
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) used[t[k]] = 1;
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  std::vector<Component> out;
  std::vector<int> index(vertices.size(), -1);  // root -> component
  for (size_t i = 0; i < vertices.size(); ++i) {
    if (!used[i]) continue;
    const int r = find(static_cast<int>(i));
    if (index[r] < 0) {
      index[r] = static_cast<int>(out.size());
      out.push_back({vertices[i], Aabb{}});
    }
    out[index[r]].box.extend(vertices[i]);
  }
  return out;
}

TriangleMesh TriangleMesh::transformed(const Pose& X_AB) const {
  TriangleMesh out;
  out.triangles = triangles;
  out.vertices.reserve(vertices.size());
  for (const Vec3& v : vertices) out.vertices.push_back(X_AB * v);
  return out;
}

Shape Shape::box(const Vec3& size) {
  Shape s;
  s.type = ShapeType::box;
  s.size = size;
  return s;
}
Shape Shape::cylinder(double radius, double length) {
  Shape s;
  s.type = ShapeType::cylinder;
  s.radius = radius;
  s.length = length;
  return s;
}
Shape Shape::sphere(double radius) {
  Shape s;
  s.type = ShapeType::sphere;
  s.radius = radius;
  return s;
}
Shape Shape::from_mesh(std::shared_ptr<const TriangleMesh> mesh, std::string source) {
  Shape s;
  s.type = ShapeType::mesh;
  s.mesh = std::move(mesh);
  s.source = std::move(source);
  return s;
}

namespace {

TriangleMesh box_mesh(const Vec3& size) {
  TriangleMesh m;
  const Vec3 h = 0.5 * size;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  // Outward counter-clockwise faces.
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.triangles.push_back({t[0], t[1], t[2]});
  return m;
}

TriangleMesh cylinder_mesh(double radius, double length, int sides) {
  TriangleMesh m;
  const double R = radius / std::cos(M_PI / sides);  // the polygon's inscribed circle is the cylinder's
  const double hz = 0.5 * length;
  for (int i = 0; i < sides; ++i) {
    const double a = 2.0 * M_PI * i / sides;
    m.vertices.emplace_back(R * std::cos(a), R * std::sin(a), -hz);
    m.vertices.emplace_back(R * std::cos(a), R * std::sin(a), hz);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, -hz);
  const int top = bottom + 1;
  m.vertices.emplace_back(0, 0, hz);
  for (int i = 0; i < sides; ++i) {
    const int j = (i + 1) % sides;
    const int b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
    m.triangles.push_back({b0, b1, t1});
    m.triangles.push_back({b0, t1, t0});
    m.triangles.push_back({bottom, b1, b0});
    m.triangles.push_back({top, t0, t1});
  }
  return m;
}

TriangleMesh unit_icosphere(int subdivisions) {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  m.vertices = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
                {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  for (auto& v : m.vertices) v.normalize();
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      const int id = static_cast<int>(m.vertices.size()) - 1;
      midpoint[key] = id;
      return id;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& t : m.triangles) {
      const int a = mid(t[0], t[1]), b = mid(t[1], t[2]), c = mid(t[2], t[0]);
      next.push_back({t[0], a, c});
      next.push_back({t[1], b, a});
      next.push_back({t[2], c, b});
      next.push_back({a, b, c});
    }
    m.triangles = std::move(next);
  }
  return m;
}

}  // namespace

TriangleMesh circumscribing_polyhedron(const Shape& shape) {
  switch (shape.type) {
    case ShapeType::box:
      return box_mesh(shape.size);
    case ShapeType::cylinder:
      return cylinder_mesh(shape.radius, shape.length, kCylinderSides);
    case ShapeType::sphere: {
      TriangleMesh m = unit_icosphere(2);
      // Scale so that every face plane is at least `radius` from the centre.
      double min_plane = 1.0;
      for (const auto& t : m.triangles) {
        const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
        min_plane = std::min(min_plane, std::abs(n.dot(m.vertices[t[0]])));
      }
      const double scale = shape.radius / min_plane * (1.0 + 1e-9);
      for (auto& v : m.vertices) v *= scale;
      return m;
    }
    case ShapeType::mesh:
      return *shape.mesh;
  }
  return {};
}

TriangleMesh torus_mesh(double R, double r, int around, int tube) {
  TriangleMesh m;
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < tube; ++j) {
      const double u = 2 * M_PI * i / around, v = 2 * M_PI * j / tube;
      m.vertices.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  auto at = [&](int i, int j) { return (i % around) * tube + (j % tube); };
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < tube; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

TriangleMesh surface_mesh(const std::vector<PlacedShape>& shapes) {
  TriangleMesh out;
  for (const PlacedShape& s : shapes) {
    const TriangleMesh m = circumscribing_polyhedron(s.shape).transformed(s.X_FS);
    const int base = static_cast<int>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), m.vertices.begin(), m.vertices.end());
    for (const auto& t : m.triangles) out.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return out;
}

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double surface_distance(const TriangleMesh& mesh, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles)
    best = std::min(best, (closest_point_on_triangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]) - p).squaredNorm());
  return std::sqrt(best);
}

std::string describe(const Shape& shape) {
  std::ostringstream o;
  switch (shape.type) {
    case ShapeType::box:
      o << "box " << shape.size.x() << "x" << shape.size.y() << "x" << shape.size.z();
      break;
    case ShapeType::cylinder:
      o << "cylinder r=" << shape.radius << " l=" << shape.length;
      break;
    case ShapeType::sphere:
      o << "sphere r=" << shape.radius;
      break;
    case ShapeType::mesh:
      o << "mesh " << shape.source << " (" << shape.mesh->triangles.size() << " triangles)";
      break;
  }
  return o.str();
}

}  // namespace anthroplan
