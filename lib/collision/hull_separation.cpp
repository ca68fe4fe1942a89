#include "collision/hull_separation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "geometry/shape.h"

namespace anthroplan {

namespace {

/// min over the set of n_W . (X p), and the world point attaining it. Exhaustive: the value is the set's.
double min_along(const std::vector<Vec3>& points, const Pose& X, const Vec3& n_W, Vec3& at_W) {
  const Vec3 n_B = X.linear().transpose() * n_W;
  size_t best = 0;
  double m = n_B.dot(points[0]);
  for (size_t i = 1; i < points.size(); ++i) {
    const double d = n_B.dot(points[i]);
    if (d < m) {
      m = d;
      best = i;
    }
  }
  at_W = transform_point(X, points[best]);
  return m + n_W.dot(X.translation());
}

/// The origin lies on d's side of plane (a, b, c), farther than `margin` from it and nearer than d. (Without
/// the last, four points that lie in one plane (GJK's simplex can flatten so) passed by the sign of d's side,
/// which is then rounding: the bomb robot's torso and gripper, 44 um apart, were "proven" to overlap.)
bool origin_beside(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, double margin) {
  const Vec3 n = (b - a).cross(c - a);
  const double side = n.dot(d - a), origin = n.dot(-a);
  return side * origin > 0 && std::abs(origin) > margin * n.norm() && std::abs(side) > std::abs(origin);
}

}  // namespace

namespace {

/// The search behind hull_relation and hull_distance_lower_bound. A Gap (when given) receives the largest
/// gap along a unit direction found, with its point of A and the direction.
struct Gap {
  double m = -std::numeric_limits<double>::infinity();
  Vec3 point_A_W = Vec3::Zero(), normal_W = Vec3::Zero();
};

HullRelation gjk(const std::vector<Vec3>& points_A, const Pose& X_WA, const std::vector<Vec3>& points_B,
                 const Pose& X_WB, double margin_m, Vec3* direction_W, Gap* gap) {
  constexpr int kMaxIterations = 48;
  constexpr double kTiny = 1e-24;  // m^2: a closest point this near the origin is a touch
  // The GJK simplex: points of the Minkowski difference A - B; v its point nearest the origin.
  std::array<Vec3, 3> simplex;
  int n = 0;
  Vec3 v = direction_W && direction_W->squaredNorm() > kTiny
               ? *direction_W
               : Vec3(transform_point(X_WA, points_A[0]) - transform_point(X_WB, points_B[0]));
  if (v.squaredNorm() <= kTiny) v = Vec3::UnitX();
  bool searching_across = false;  // v is a normal to the simplex, not a point of the difference
  for (int it = 0; it < kMaxIterations; ++it) {
    // The support point of A - B least along v, and the gap along v: (min over A) - (max over B).
    Vec3 a, b;
    const double min_a = min_along(points_A, X_WA, v, a);
    const double max_b = -min_along(points_B, X_WB, -v, b);
    const double vv = v.squaredNorm();
    if (gap && (min_a - max_b) / std::sqrt(vv) > gap->m) {
      gap->m = (min_a - max_b) / std::sqrt(vv);
      gap->point_A_W = a;
      gap->normal_W = v / std::sqrt(vv);
    }
    if (min_a - max_b > margin_m * std::sqrt(vv)) {
      if (direction_W) *direction_W = v;
      return HullRelation::apart;
    }
    const Vec3 w = a - b;
    // Converged: v is as near the origin as the difference gets, and not far enough.
    if (n > 0 && !searching_across && vv - v.dot(w) <= 1e-12 * vv) return HullRelation::unknown;
    Vec3 next = v;
    if (n == 0) {
      simplex[0] = w;
      n = 1;
      next = w;
    } else if (n == 1) {
      const Vec3 d = w - simplex[0];
      const double t = d.squaredNorm() > kTiny ? std::clamp(-simplex[0].dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
      simplex[1] = w;
      n = 2;
      next = simplex[0] + t * d;
    } else if (n == 2) {
      simplex[2] = w;
      n = 3;
      next = closest_point_on_triangle(Vec3::Zero(), simplex[0], simplex[1], w);
    } else {
      const Vec3 &p0 = simplex[0], &p1 = simplex[1], &p2 = simplex[2];
      const bool inside = origin_beside(p0, p1, p2, w, 0) && origin_beside(p0, p1, w, p2, 0) &&
                          origin_beside(p0, p2, w, p1, 0) && origin_beside(p1, p2, w, p0, 0);
      if (inside) {  // the hulls overlap; proven when the origin is inside by more than the margin
        const bool deep = origin_beside(p0, p1, p2, w, margin_m) && origin_beside(p0, p1, w, p2, margin_m) &&
                          origin_beside(p0, p2, w, p1, margin_m) && origin_beside(p1, p2, w, p0, margin_m);
        return deep ? HullRelation::overlap : HullRelation::unknown;
      }
      // The nearest point now lies on a face through w (else v was already the nearest).
      const std::array<std::array<Vec3, 3>, 3> faces{{{p0, p1, w}, {p1, p2, w}, {p0, p2, w}}};
      double best = std::numeric_limits<double>::infinity();
      for (const auto& f : faces) {
        const Vec3 c = closest_point_on_triangle(Vec3::Zero(), f[0], f[1], f[2]);
        if (c.squaredNorm() < best) {
          best = c.squaredNorm();
          next = c;
          simplex = f;
        }
      }
    }
    if (next.squaredNorm() <= kTiny) {
      // The origin lies on the segment or triangle: search on across it (an overlap may still be proven by a
      // tetrahedron around the origin), along a direction normal to it.
      Vec3 normal = Vec3::Zero();
      if (n == 2) {
        const Vec3 d = simplex[1] - simplex[0];
        normal = d.cross(Vec3::UnitX());
        if (normal.squaredNorm() < 1e-6 * d.squaredNorm()) normal = d.cross(Vec3::UnitY());
      } else if (n == 3) {
        normal = (simplex[1] - simplex[0]).cross(simplex[2] - simplex[0]);
      }
      if (normal.squaredNorm() <= kTiny) return HullRelation::unknown;  // touching, or a degenerate simplex
      if (n == 2) {
        v = normal;
        searching_across = true;
        continue;
      }
      // The origin is on the triangle: the support points farthest below and above its plane make two
      // tetrahedra on it; the origin is inside their union, by more than the margin, when it lies on each
      // side face's inner side by more than that (and the two points on either side of the plane).
      Vec3 a_lo, b_lo, a_hi, b_hi;
      const double below = min_along(points_A, X_WA, normal, a_lo) + min_along(points_B, X_WB, -normal, b_lo);
      const double above = -min_along(points_A, X_WA, -normal, a_hi) - min_along(points_B, X_WB, normal, b_hi);
      const double scale = margin_m * normal.norm();
      if (!(below < -scale && above > scale)) return HullRelation::unknown;
      const Vec3 lo = a_lo - b_lo, hi = a_hi - b_hi;
      for (const Vec3& apex : {lo, hi})
        for (int e = 0; e < 3; ++e)
          if (!origin_beside(simplex[e], simplex[(e + 1) % 3], apex, simplex[(e + 2) % 3], margin_m))
            return HullRelation::unknown;
      return HullRelation::overlap;
    }
    if (n > 1 && !searching_across && next.squaredNorm() >= vv * (1 - 1e-12)) return HullRelation::unknown;  // no progress
    searching_across = false;
    v = next;
  }
  return HullRelation::unknown;
}

}  // namespace

HullRelation hull_relation(const std::vector<Vec3>& points_A, const Pose& X_WA, const std::vector<Vec3>& points_B,
                           const Pose& X_WB, double margin_m, Vec3* direction_W) {
  return gjk(points_A, X_WA, points_B, X_WB, margin_m, direction_W, nullptr);
}

bool hulls_apart(const std::vector<Vec3>& points_A, const Pose& X_WA, const std::vector<Vec3>& points_B,
                 const Pose& X_WB, double margin_m, Vec3* direction_W) {
  return gjk(points_A, X_WA, points_B, X_WB, margin_m, direction_W, nullptr) == HullRelation::apart;
}

double hull_distance_lower_bound(const std::vector<Vec3>& points_A, const Pose& X_WA,
                                 const std::vector<Vec3>& points_B, const Pose& X_WB, Vec3* point_A_W,
                                 Vec3* normal_W) {
  Gap gap;
  gjk(points_A, X_WA, points_B, X_WB, std::numeric_limits<double>::infinity(), nullptr, &gap);
  if (point_A_W) *point_A_W = gap.point_A_W;
  if (normal_W) *normal_W = gap.normal_W;
  return gap.m;
}

}  // namespace anthroplan
