#include "collision/sphere_cover.h"

#include "geometry/exact_geometry.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace anthroplan {

Sphere bounding_sphere(const std::vector<Vec3>& points) {
  Aabb box;
  for (const Vec3& p : points) box.extend(p);
  Sphere s;
  if (box.empty()) return s;
  s.center = 0.5 * (box.lo + box.hi);
  for (const Vec3& p : points) s.radius = std::max(s.radius, (p - s.center).norm());
  return s;
}

namespace {

/// True when p is certainly at distance > reach from the solid `mesh` (false when unsure): far from its
/// surface, and — for a closed mesh — outside it by CGAL's exact inside test.
bool certainly_far(const TriangleMesh& mesh, const ExactMesh* exact, const Vec3& p, double reach) {
  if (surface_distance(mesh, p) <= reach) return false;
  return !(exact && exact->closed() && exact->contains(p));
}

}  // namespace

void SphereCover::append(const SphereCover& other, const Pose& X_AB) {
  for (size_t i = 0; i < other.spheres.size(); ++i) {
    spheres.push_back({X_AB * other.spheres[i].center, other.spheres[i].radius});
    children.emplace_back();
    for (const Sphere& c : other.children[i]) children.back().push_back({X_AB * c.center, c.radius});
  }
}

SphereCover cover_with_spheres(const TriangleMesh& polyhedron, bool closed, double cell_m) {
  const std::unique_ptr<ExactMesh> exact = closed ? std::make_unique<ExactMesh>(polyhedron) : nullptr;
  const Aabb box = polyhedron.bounds();
  const Vec3 extent = box.hi - box.lo;
  int n[3];
  Vec3 cell;
  for (int k = 0; k < 3; ++k) {
    n[k] = std::max(1, static_cast<int>(std::ceil(extent[k] / cell_m - 1e-9)));
    cell[k] = extent[k] / n[k];
  }
  const double radius = 0.5 * cell.norm() * (1 + 1e-12);
  SphereCover cover;
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k) {
        const Vec3 c = box.lo + Vec3((i + 0.5) * cell.x(), (j + 0.5) * cell.y(), (k + 0.5) * cell.z());
        // The cell lies within `radius` of its centre: it misses the solid when the centre is farther.
        if (certainly_far(polyhedron, exact.get(), c, radius)) continue;
        cover.spheres.push_back({c, radius});
        std::vector<Sphere> octants;
        for (int o = 0; o < 8; ++o) {
          const Vec3 q = c + 0.25 * Vec3((o & 1) ? cell.x() : -cell.x(), (o & 2) ? cell.y() : -cell.y(),
                                         (o & 4) ? cell.z() : -cell.z());
          if (!certainly_far(polyhedron, exact.get(), q, 0.5 * radius)) octants.push_back({q, 0.5 * radius});
        }
        cover.children.push_back(std::move(octants));
      }
  return cover;
}

SphereCover sphere_cover(const Shape& shape, const TriangleMesh& polyhedron, bool closed) {
  if (shape.type == ShapeType::sphere) {
    double r = 0;
    for (const Vec3& v : polyhedron.vertices) r = std::max(r, v.norm());
    return {{Sphere{Vec3::Zero(), r * (1 + 1e-12)}}, {{}}};
  }
  if (shape.type == ShapeType::cylinder && shape.length >= shape.radius) {
    // The polyhedron lies in the cylinder through its vertices (radius R); slices of height 0.6 R, each in a
    // sphere of radius sqrt(R^2 + (0.3 R)^2) ~ 1.044 R.
    double R = 0;
    for (const Vec3& v : polyhedron.vertices) R = std::max(R, std::hypot(v.x(), v.y()));
    const int slices = std::max(1, static_cast<int>(std::ceil(shape.length / (0.6 * R))));
    const double h = shape.length / slices;
    const double r = std::hypot(R, 0.5 * h) * (1 + 1e-12);
    SphereCover out;
    for (int i = 0; i < slices; ++i) {
      out.spheres.push_back({Vec3(0, 0, -0.5 * shape.length + (i + 0.5) * h), r});
      out.children.emplace_back();
    }
    return out;
  }
  const Vec3 extent = polyhedron.bounds().hi - polyhedron.bounds().lo;
  const double cell = std::max(extent.minCoeff(), extent.maxCoeff() / 6.0);
  return cover_with_spheres(polyhedron, closed, std::max(cell, 1e-6));
}

}  // namespace anthroplan
