#pragma once
/// The environment prepared for queries: its obstacles' circumscribing polyhedra (geometry/shape.h) as exact
/// CGAL meshes, an Embree scene for point (and later ray) queries, and a distance field computed lazily in
/// bricks. Frame: world W. Lengths in metres. Thread-safe after construction (each brick is computed once,
/// on first use).
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "collision/environment.h"
#include "geometry/exact_geometry.h"

namespace anthroplan {

struct DistanceFieldSettings {
  double resolution_m = 0.02;       ///< node spacing; coarsened when the grid would exceed max_nodes
  double margin_m = 0.3;            ///< the grid covers the obstacles' bounds grown by this
  double cap_m = 0.3;               ///< field values saturate here (still valid lower bounds); they are
                                    ///< stored to cap_m / 32000 (rounded down), so a larger cap is coarser
  size_t max_nodes = 64'000'000;    ///< virtual: nodes are computed in bricks, only where queried
};

/// One polyhedron of one obstacle.
struct ObstaclePiece {
  int obstacle = -1;                ///< index into Environment::obstacles
  TriangleMesh mesh_W;
  /// The exact (CGAL) form of mesh_W, built on first use (thread-safe): most pieces of a link's or a body's
  /// own field are never asked an exact question.
  const ExactMesh& exact() const {
    std::call_once(*exact_once_, [this] { exact_ = std::make_unique<ExactMesh>(mesh_W); });
    return *exact_;
  }
  bool convex = false;              ///< closed and convex (TriangleMesh::is_convex): the inside test is a plane test
  std::vector<Eigen::Vector4d> planes;  ///< outward face planes n·p <= d of a convex piece (n, d)
  Aabb bounds;
  /// A box or a cylinder primitive: distances to it are computed in closed form. Frame: centre and axes (as
  /// columns; a cylinder's along the third). A box's half extents; a cylinder's circumscribing prism
  /// (geometry/shape.h: kCylinderSides sides): apothem (the cylinder's radius), half side, half length.
  bool is_box = false;
  bool is_prism = false;
  bool closed_form() const { return is_box || is_prism; }
  Vec3 box_centre = Vec3::Zero();
  Eigen::Matrix3d box_axes = Eigen::Matrix3d::Identity();
  Vec3 box_half = Vec3::Zero();
  double prism_apothem = 0.0, prism_half_side = 0.0, prism_half_length = 0.0;

 private:
  std::unique_ptr<std::once_flag> exact_once_ = std::make_unique<std::once_flag>();
  mutable std::unique_ptr<ExactMesh> exact_;
};

class EnvironmentGeometry {
 public:
  /// `convex`, when not empty, holds per shape (every obstacle's shapes, in order) whether its circumscribing
  /// polyhedron, placed, is convex (TriangleMesh::is_convex): known to the caller, it is not tested again (a
  /// link's own field: the collision world tested its polyhedra). @pre empty or one entry per shape, each the
  /// value is_convex gives.
  EnvironmentGeometry(const Environment& environment, const DistanceFieldSettings& settings = {},
                      const std::vector<char>& convex = {});
  ~EnvironmentGeometry();
  EnvironmentGeometry(const EnvironmentGeometry&) = delete;
  EnvironmentGeometry& operator=(const EnvironmentGeometry&) = delete;

  const std::vector<ObstaclePiece>& pieces() const { return pieces_; }
  /// Bounds of all obstacles (empty when there are none).
  const Aabb& bounds() const { return bounds_; }

  /// True when p is inside or on a closed obstacle piece (exact test for meshes; plane test, with 1e-12 m
  /// slack towards "inside", for convex pieces).
  bool inside(const Vec3& p) const;

  /// Distance from p to the nearest obstacle surface, searched up to max_m: the exact distance (double
  /// precision on the piece's triangles) when one lies within max_m, else +infinity. Negative when p is
  /// inside an obstacle (minus the surface distance, or -max_m when no surface lies within max_m). Writes the nearest surface point when asked and found.
  /// O(log n) through Embree's BVH.
  double signed_distance(const Vec3& p, double max_m = 1e300, Vec3* closest_W = nullptr) const;
  /// The same without the sign: the exact distance from p to the nearest obstacle surface when one lies within
  /// max_m (and that surface point, when asked), else +infinity. No inside test.
  double surface_distance(const Vec3& p, double max_m = 1e300, Vec3* closest_W = nullptr) const;

  /// True when the ball of radius r around p holds no point of any obstacle: exact (double precision; box
  /// pieces in closed form), stopping at the first piece that comes within r. Cheaper than signed_distance.
  bool ball_free(const Vec3& p, double r) const;

  /// Per obstacle piece within max_m of p: its index, the distance from p to the piece's surface, the nearest
  /// point, and whether p is inside the piece; and every piece that holds p, however deep (inside; for a mesh
  /// piece whose surface lies beyond max_m, distance_m is max_m, a lower bound, and the nearest point p
  /// itself). Unordered. O(log n + hits).
  struct PieceHit {
    int piece;
    double distance_m;
    Vec3 closest_W;
    bool inside;
  };
  void nearby_pieces(const Vec3& p, double max_m, std::vector<PieceHit>& hits) const;

  /// Distance from p to the surface of piece k (negative inside it), and the nearest surface point: closed
  /// form for boxes, every triangle for small meshes, the BVH for large ones.
  double piece_signed_distance(int k, const Vec3& p, Vec3* closest_W = nullptr) const;
  static constexpr size_t kBruteForceTriangles = 256;

  /// A lower bound of min(signed_distance(p), cap) that is also <= 0 inside obstacles, O(1) from the distance
  /// field (built on first call): the value at the nearest node minus the distance to that node (the signed
  /// distance is 1-Lipschitz). Beyond the grid, the distance to the obstacles' bounding box.
  double distance_lower_bound(const Vec3& p) const;

  /// distance_lower_bound(p) > r, without a square root.
  bool clear_of(const Vec3& p, double r) const;

  /// An upper bound of signed_distance(p) from the field: the nearest node's value plus the distance to it;
  /// +infinity beyond the grid and at saturated nodes. A negative answer proves p inside an obstacle.
  double distance_upper_bound(const Vec3& p) const;

  /// Node spacing of the field (builds it).
  double field_resolution() const;

 private:
  struct Field;
  struct Embree;
  void build_field() const;
  /// The node nearest p and the field's value there; false beyond the grid. Builds the field.
  bool nearest_node(const Vec3& p, Vec3& node, double& value) const;
  /// The value at node (x, y, z), computed on first use. @pre the node is in the grid.
  double field_value(int x, int y, int z) const;
  /// Sets up brick b (holding node (x, y, z)) once, on first use; returns its values (Field::kUnset: not yet computed).
  [[gnu::noinline]] int16_t* set_up_brick(size_t b, int x, int y, int z) const;
  /// Computes node (x, y, z) of brick b into `slot` (its place in the brick's values) and returns it.
  [[gnu::noinline]] double compute_node(size_t b, int x, int y, int z, int16_t& slot) const;

  std::vector<ObstaclePiece> pieces_;
  /// Box and cylinder pieces answered in closed form (when there are few); every other piece is in the Embree
  /// scene.
  std::vector<int> closed_form_pieces_;
  /// The pieces in the Embree scene (every piece not answered in closed form).
  std::vector<int> embree_pieces_;
  bool embree_empty_ = true;
  Aabb bounds_;
  double extent_ = 0.0;  ///< largest |coordinate| of the obstacles (for float rounding bounds)
  DistanceFieldSettings settings_;
  std::unique_ptr<Embree> embree_;
  mutable std::unique_ptr<Field> field_;
  mutable std::once_flag field_once_;
  mutable std::atomic<bool> field_ready_{false};
};

}  // namespace anthroplan
