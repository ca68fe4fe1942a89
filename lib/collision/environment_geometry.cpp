#include "collision/environment_geometry.h"

#include <embree3/rtcore.h>
#include <sys/mman.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <new>
#include <stdexcept>
#include <thread>

#include "core/once.h"

namespace anthroplan {

namespace {

/// Embree keeps float copies of the vertices and of the query point: searches reach this much further than
/// asked (plus 8 float epsilons of the largest coordinate involved) so that no triangle is culled by
/// rounding; every distance reported is recomputed in double.
constexpr double kFloatSlack_m = 1e-5;
double float_slack(const Vec3& p, double scene_extent) {
  return kFloatSlack_m + 8.0 * std::numeric_limits<float>::epsilon() * std::max(p.cwiseAbs().maxCoeff(), scene_extent);
}
/// Subtracted from a node's value before it is stored (rounded down to the field's quantum), so that the stored
/// value stays a lower bound.
constexpr double kFieldSlack_m = 1e-6;

double box_distance(const Aabb& b, const Vec3& p) {
  return (b.lo - p).cwiseMax(p - b.hi).cwiseMax(0.0).norm();
}

bool box_contains(const Aabb& b, const Vec3& p) {
  return (p.array() >= b.lo.array()).all() && (p.array() <= b.hi.array()).all();
}

/// p inside or on the piece: a plane test (1e-12 m towards "inside") for convex pieces, the exact test for
/// closed meshes; never for open ones.
bool piece_contains(const ObstaclePiece& piece, const Vec3& p) {
  if (piece.convex) {
    for (const auto& pl : piece.planes)
      if (pl.head<3>().dot(p) - pl[3] > 1e-12) return false;
    return true;
  }
  return piece.exact().closed() && piece.exact().contains(p);
}

/// Outward face planes (n, d: n·p <= d inside) of a convex mesh.
std::vector<Eigen::Vector4d> face_planes(const TriangleMesh& m) {
  std::vector<Eigen::Vector4d> planes;
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const Vec3 n = (b - a).cross(c - a).normalized();
    planes.emplace_back(n.x(), n.y(), n.z(), n.dot(a));
  }
  return planes;
}

struct QueryState {
  const std::vector<ObstaclePiece>* pieces;
  const std::vector<int>* geometry_piece;
  double extent;
  Vec3 p;
  double best_sq;
  Vec3 closest;
};

bool closest_point_callback(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<QueryState*>(args->userPtr);
  const ObstaclePiece& piece = (*s->pieces)[(*s->geometry_piece)[args->geomID]];
  const auto& t = piece.mesh_W.triangles[args->primID];
  const Vec3 c = closest_point_on_triangle(s->p, piece.mesh_W.vertices[t[0]], piece.mesh_W.vertices[t[1]],
                                           piece.mesh_W.vertices[t[2]]);
  const double d2 = (c - s->p).squaredNorm();
  if (d2 < s->best_sq) {
    s->best_sq = d2;
    s->closest = c;
    args->query->radius = static_cast<float>(std::sqrt(d2) + float_slack(s->p, s->extent));
    return true;
  }
  return false;
}

struct PerPieceState {
  const std::vector<ObstaclePiece>* pieces;
  const std::vector<int>* geometry_piece;
  Vec3 p;
  std::vector<EnvironmentGeometry::PieceHit>* hits;
};

bool per_piece_callback(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<PerPieceState*>(args->userPtr);
  const int index = (*s->geometry_piece)[args->geomID];
  const ObstaclePiece& piece = (*s->pieces)[index];
  const auto& t = piece.mesh_W.triangles[args->primID];
  const Vec3 c = closest_point_on_triangle(s->p, piece.mesh_W.vertices[t[0]], piece.mesh_W.vertices[t[1]],
                                           piece.mesh_W.vertices[t[2]]);
  const double d = (c - s->p).norm();
  for (auto& h : *s->hits)
    if (h.piece == index) {
      if (d < h.distance_m) {
        h.distance_m = d;
        h.closest_W = c;
      }
      return false;
    }
  s->hits->push_back({index, d, c, false});
  return false;  // the radius stays: every piece within it is wanted
}

/// Runs an Embree closest-point query around p, reaching max_m (plus the float slack).
void point_query(RTCScene scene, const Vec3& p, double max_m, double scene_extent, RTCPointQueryFunction callback,
                 void* user) {
  RTCPointQuery q;
  q.x = static_cast<float>(p.x());
  q.y = static_cast<float>(p.y());
  q.z = static_cast<float>(p.z());
  q.time = 0.f;
  q.radius = max_m >= 1e30 ? std::numeric_limits<float>::infinity()
                           : static_cast<float>(max_m + float_slack(p, scene_extent));
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scene, &q, &context, callback, user);
}

}  // namespace

/// One Embree device for the process, with a reference for the caller (also ray_caster.cpp's): creating one
/// costs milliseconds, and every link and body field has a scene of its own. Single-threaded builds
/// ("threads=1": scenes are small, and the callers' threads do the work). Thread-safe.
RTCDevice retain_shared_embree_device() {
  // Created on first use and kept for the process's life (its own reference is never released: scenes
  // released during static destruction would otherwise outlive it).
  static const RTCDevice device = rtcNewDevice("threads=1");
  if (!device) throw std::runtime_error("Embree: cannot create a device");
  rtcRetainDevice(device);
  return device;
}

struct EnvironmentGeometry::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<int> geometry_piece;  // Embree geometry id -> piece
  ~Embree() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

/// The distance field, computed lazily: in bricks of 8 x 8 x 8 nodes, each set up once on first use (which
/// pieces can matter to its nodes, or its one value when it is saturated), and within a brick node by node,
/// each on first use (kUnset until then), by whichever thread needs it: a node's value does not depend on which
/// thread computes it, nor when.
struct EnvironmentGeometry::Field {
  static constexpr int kBrick = 8;
  static constexpr int kNodes = kBrick * kBrick * kBrick;
  /// The pieces that can matter to a brick's nodes: closed-form ones nearest first, and the others.
  struct BrickPieces {
    std::vector<int> closed_form, others;
  };
  Vec3 origin;
  double h = 0, inv_h = 0;
  int n[3] = {0, 0, 0};
  int nb[3] = {0, 0, 0};
  std::unique_ptr<OnceFlag[]> once;  // per brick (core/once.h: no system call per brick)
  std::unique_ptr<std::unique_ptr<BrickPieces>[]> pieces;  // per brick not saturated
  std::unique_ptr<std::atomic<int16_t*>[]> bricks;  // published once set up (release/acquire)
  std::unique_ptr<int16_t[]> saturated_free, saturated_inside;  // the values of a saturated brick, per sign
  bool empty() const { return n[0] == 0; }

  /// Values are stored in 16 bits, as multiples of `quantum` (cap / kLevels, m): a node's value v is stored as
  /// floor((v - kFieldSlack_m) / quantum), a lower bound of v within quantum + kFieldSlack_m of it. Half the
  /// memory of floats: a brick's first touch of a page costs more than its computed nodes (most bricks have a
  /// few dozen), and more nodes share a cache line. kUnset: not yet computed.
  static constexpr int kLevels = 32000;
  static constexpr int16_t kUnset = std::numeric_limits<int16_t>::min();
  double quantum = 0;
  int16_t encode(double v) const {
    const double q = std::floor((v - kFieldSlack_m) / quantum);
    return static_cast<int16_t>(std::clamp(q, -kLevels - 2.0, static_cast<double>(kLevels)));
  }
  double decode(int16_t stored) const { return stored * quantum; }

  /// The values of a brick not saturated: kNodes of them, kUnset, from chunks that double in size from 32 KiB
  /// (a link's own field sets up a few bricks) to 2 MiB, each of those asked to be one huge page (the
  /// environment's field sets up thousands: a few page faults then, not one per four bricks).
  int16_t* new_brick_values() {
    std::lock_guard<std::mutex> lock(chunk_mutex);
    if (chunks.empty() || chunk_used + kNodes > chunk_values) {
      chunk_values = chunks.empty() ? kFirstChunkBytes / sizeof(int16_t) : std::min(2 * chunk_values, kHugeChunkBytes / sizeof(int16_t));
      const size_t bytes = chunk_values * sizeof(int16_t);
      void* chunk = std::aligned_alloc(bytes == kHugeChunkBytes ? kHugeChunkBytes : 64, bytes);
      if (!chunk) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
      if (bytes == kHugeChunkBytes) madvise(chunk, bytes, MADV_HUGEPAGE);  // a hint: without it, ordinary pages
#endif
      chunks.emplace_back(static_cast<int16_t*>(chunk));
      chunk_used = 0;
    }
    int16_t* values = chunks.back().get() + chunk_used;
    chunk_used += kNodes;
    std::fill(values, values + kNodes, kUnset);
    return values;
  }
  static constexpr size_t kFirstChunkBytes = size_t{32} << 10;
  static constexpr size_t kHugeChunkBytes = size_t{2} << 20;
  struct FreeChunk {
    void operator()(int16_t* p) const { std::free(p); }
  };
  std::mutex chunk_mutex;
  std::vector<std::unique_ptr<int16_t, FreeChunk>> chunks;
  size_t chunk_values = 0;
  size_t chunk_used = 0;
};

EnvironmentGeometry::EnvironmentGeometry(const Environment& environment, const DistanceFieldSettings& settings,
                                         const std::vector<char>& convex)
    : settings_(settings), embree_(std::make_unique<Embree>()) {
  size_t shape = 0;
  for (size_t o = 0; o < environment.obstacles.size(); ++o)
    for (const PlacedShape& s : environment.obstacles[o].shapes) {
      ObstaclePiece piece;
      piece.obstacle = static_cast<int>(o);
      piece.mesh_W = circumscribing_polyhedron(s.shape).transformed(s.X_FS);
      // (A convex mesh in the sense of is_convex, every edge paired and every vertex behind every face, bounds
      // a solid: the exact mesh would call it closed.)
      piece.convex = convex.empty() ? piece.mesh_W.is_convex() : convex[shape] != 0;
      ++shape;
      if (piece.convex) piece.planes = face_planes(piece.mesh_W);
      piece.bounds = piece.mesh_W.bounds();
      piece.box_centre = s.X_FS.translation();
      piece.box_axes = s.X_FS.linear();
      if (s.shape.type == ShapeType::box) {
        piece.is_box = true;
        piece.box_half = 0.5 * s.shape.size;
      } else if (s.shape.type == ShapeType::cylinder) {
        piece.is_prism = true;
        piece.prism_apothem = s.shape.radius;
        piece.prism_half_side = s.shape.radius * std::tan(M_PI / kCylinderSides);
        piece.prism_half_length = 0.5 * s.shape.length;
      }
      bounds_.extend(piece.bounds);
      pieces_.push_back(std::move(piece));
    }
  // Closed-form pieces pay off while a linear scan over them is cheap.
  constexpr size_t kMaxClosedFormPieces = 64;
  for (size_t i = 0; i < pieces_.size(); ++i)
    if (pieces_[i].closed_form()) closed_form_pieces_.push_back(static_cast<int>(i));
  if (closed_form_pieces_.size() > kMaxClosedFormPieces) {
    for (int i : closed_form_pieces_) pieces_[i].is_box = pieces_[i].is_prism = false;
    closed_form_pieces_.clear();
  }
  embree_->device = retain_shared_embree_device();
  embree_->scene = rtcNewScene(embree_->device);
  for (size_t i = 0; i < pieces_.size(); ++i) {
    if (pieces_[i].closed_form()) continue;
    embree_empty_ = false;
    embree_pieces_.push_back(static_cast<int>(i));
    const TriangleMesh& m = pieces_[i].mesh_W;
    RTCGeometry g = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), m.vertices.size()));
    for (size_t k = 0; k < m.vertices.size(); ++k)
      for (int a = 0; a < 3; ++a) v[3 * k + a] = static_cast<float>(m.vertices[k][a]);
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), m.triangles.size()));
    for (size_t k = 0; k < m.triangles.size(); ++k)
      for (int a = 0; a < 3; ++a) idx[3 * k + a] = static_cast<unsigned>(m.triangles[k][a]);
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(embree_->scene, g);
    rtcReleaseGeometry(g);
    if (embree_->geometry_piece.size() <= id) embree_->geometry_piece.resize(id + 1, -1);
    embree_->geometry_piece[id] = static_cast<int>(i);
  }
  rtcCommitScene(embree_->scene);
  extent_ = bounds_.empty() ? 0.0 : std::max(bounds_.lo.cwiseAbs().maxCoeff(), bounds_.hi.cwiseAbs().maxCoeff());
}

EnvironmentGeometry::~EnvironmentGeometry() = default;

bool EnvironmentGeometry::inside(const Vec3& p) const {
  for (const ObstaclePiece& piece : pieces_) {
    if (box_contains(piece.bounds, p) && piece_contains(piece, p)) return true;
  }
  return false;
}

namespace {

/// The nearest point of a box piece's surface to p, and its squared distance.
double box_surface_closest(const ObstaclePiece& b, const Vec3& p, Vec3& closest) {
  const Vec3 l = b.box_axes.transpose() * (p - b.box_centre);
  const Vec3 q = l.cwiseMax(-b.box_half).cwiseMin(b.box_half);
  if (q != l) {  // outside: the clamped point
    closest = b.box_centre + b.box_axes * q;
    return (l - q).squaredNorm();
  }
  // Inside or on it: the nearest face.
  int axis = 0;
  double depth = b.box_half[0] - std::abs(l[0]);
  for (int a = 1; a < 3; ++a)
    if (b.box_half[a] - std::abs(l[a]) < depth) depth = b.box_half[(axis = a)] - std::abs(l[a]);
  Vec3 f = l;
  f[axis] = l[axis] >= 0 ? b.box_half[axis] : -b.box_half[axis];
  closest = b.box_centre + b.box_axes * f;
  return depth * depth;
}

/// The same for a cylinder's prism: a regular polygon (vertices at angles 2 pi i / sides, as
/// geometry/shape.h builds it) times the length. A point's polar angle picks the side it faces (outside, the
/// nearest point of the polygon lies on that side; inside, that side's line is the nearest), and the
/// distance to a product of two convex sets is the root of the sum of the squared distances to each.
double prism_surface_closest(const ObstaclePiece& b, const Vec3& p, Vec3& closest) {
  const Vec3 l = b.box_axes.transpose() * (p - b.box_centre);
  // The side's outward normal, at angle (k + 1/2) 2 pi / sides.
  struct Normals {
    std::array<double, kCylinderSides> c, s;
    Normals() {
      for (int k = 0; k < kCylinderSides; ++k) {
        c[k] = std::cos((k + 0.5) * 2.0 * M_PI / kCylinderSides);
        s[k] = std::sin((k + 0.5) * 2.0 * M_PI / kCylinderSides);
      }
    }
  };
  static const Normals normals;
  // The side whose normal is nearest the point's polar angle is the one whose normal has the largest dot
  // product with it. A polynomial atan2 (within 1e-5 rad; a side spans 0.2) finds it or a neighbour, and the
  // three dot products decide exactly.
  const double ax = std::abs(l.x()), ay = std::abs(l.y()), big = std::max(ax, ay);
  double angle = 0.0;
  if (big > 0) {
    const double t = std::min(ax, ay) / big, t2 = t * t;
    angle = ((-0.0464964749 * t2 + 0.15931422) * t2 - 0.327622764) * t2 * t + t;
    if (ay > ax) angle = 0.5 * M_PI - angle;
    if (l.x() < 0) angle = M_PI - angle;
    if (l.y() < 0) angle = -angle;
  }
  const int k = static_cast<int>(std::floor(angle * (kCylinderSides / (2.0 * M_PI))));
  int side = 0;
  double best = -std::numeric_limits<double>::infinity();
  for (int j = k - 1; j <= k + 1; ++j) {
    const int candidate = ((j % kCylinderSides) + kCylinderSides) % kCylinderSides;
    const double along = normals.c[candidate] * l.x() + normals.s[candidate] * l.y();
    if (along > best) {
      best = along;
      side = candidate;
    }
  }
  const double c = normals.c[side], s = normals.s[side];
  const double u = c * l.x() + s * l.y(), v = -s * l.x() + c * l.y();  // along the normal, along the side
  const double a = b.prism_apothem, hz = b.prism_half_length;
  double cu = u, cv = v, cz = l.z(), d2;
  if (u > a || std::abs(l.z()) > hz) {  // outside: the nearest point of the polygon, the nearest height
    if (u > a) {
      cu = a;
      cv = std::clamp(v, -b.prism_half_side, b.prism_half_side);
    }
    cz = std::clamp(l.z(), -hz, hz);
    d2 = (u - cu) * (u - cu) + (v - cv) * (v - cv) + (l.z() - cz) * (l.z() - cz);
  } else if (a - u <= hz - std::abs(l.z())) {  // inside, nearer the side
    cu = a;
    d2 = (a - u) * (a - u);
  } else {  // inside, nearer an end
    cz = l.z() >= 0 ? hz : -hz;
    d2 = (cz - l.z()) * (cz - l.z());
  }
  closest = b.box_centre + b.box_axes * Vec3(c * cu - s * cv, s * cu + c * cv, cz);
  return d2;
}

/// A closed-form piece's (box or prism) nearest surface point to p, and its squared distance.
double closed_form_closest(const ObstaclePiece& b, const Vec3& p, Vec3& closest) {
  return b.is_box ? box_surface_closest(b, p, closest) : prism_surface_closest(b, p, closest);
}

}  // namespace

double EnvironmentGeometry::signed_distance(const Vec3& p, double max_m, Vec3* closest_W) const {
  const bool in = inside(p);
  const double d = surface_distance(p, max_m, closest_W);
  if (!std::isfinite(d)) return in ? -max_m : d;
  return in ? -d : d;
}

double EnvironmentGeometry::surface_distance(const Vec3& p, double max_m, Vec3* closest_W) const {
  if (pieces_.empty()) return std::numeric_limits<double>::infinity();
  QueryState s{&pieces_, &embree_->geometry_piece, extent_, p, std::numeric_limits<double>::infinity(), Vec3::Zero()};
  for (int i : closed_form_pieces_) {
    const ObstaclePiece& b = pieces_[i];
    const double cull = box_distance(b.bounds, p);
    if (cull > max_m || cull * cull >= s.best_sq) continue;
    Vec3 c;
    const double d2 = closed_form_closest(b, p, c);
    if (d2 < s.best_sq && d2 <= max_m * max_m) {
      s.best_sq = d2;
      s.closest = c;
    }
  }
  if (!embree_empty_)
    point_query(embree_->scene, p, std::isfinite(s.best_sq) ? std::min(max_m, std::sqrt(s.best_sq)) : max_m, extent_,
                closest_point_callback, &s);
  if (!std::isfinite(s.best_sq)) return std::numeric_limits<double>::infinity();
  if (closest_W) *closest_W = s.closest;
  return std::sqrt(s.best_sq);
}

namespace {

struct AnyWithinState {
  const std::vector<ObstaclePiece>* pieces;
  const std::vector<int>* geometry_piece;
  Vec3 p;
  double r_sq;
  bool hit;
};

bool any_within_callback(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<AnyWithinState*>(args->userPtr);
  const ObstaclePiece& piece = (*s->pieces)[(*s->geometry_piece)[args->geomID]];
  const auto& t = piece.mesh_W.triangles[args->primID];
  const Vec3 c = closest_point_on_triangle(s->p, piece.mesh_W.vertices[t[0]], piece.mesh_W.vertices[t[1]],
                                           piece.mesh_W.vertices[t[2]]);
  if ((c - s->p).squaredNorm() <= s->r_sq) {
    s->hit = true;
    args->query->radius = 0.f;  // found one: the query may stop
    return true;
  }
  return false;
}

}  // namespace

bool EnvironmentGeometry::ball_free(const Vec3& p, double r) const {
  for (int i : closed_form_pieces_) {
    const ObstaclePiece& b = pieces_[i];
    if (box_distance(b.bounds, p) > r) continue;
    if (b.is_box) {
      const Vec3 l = b.box_axes.transpose() * (p - b.box_centre);
      if ((l.cwiseAbs() - b.box_half).cwiseMax(0.0).squaredNorm() <= r * r) return false;  // inside counts as 0
    } else {
      Vec3 c;
      if (closed_form_closest(b, p, c) <= r * r || piece_contains(b, p)) return false;
    }
  }
  if (embree_empty_) return true;
  AnyWithinState s{&pieces_, &embree_->geometry_piece, p, r * r, false};
  point_query(embree_->scene, p, r, extent_, any_within_callback, &s);
  if (s.hit) return false;
  // No surface within r: p is outside every other piece, or more than r deep inside one.
  for (int i : embree_pieces_)
    if (box_contains(pieces_[i].bounds, p) && piece_contains(pieces_[i], p)) return false;
  return true;
}

void EnvironmentGeometry::nearby_pieces(const Vec3& p, double max_m, std::vector<PieceHit>& hits) const {
  hits.clear();
  if (pieces_.empty()) return;
  for (int i : closed_form_pieces_) {
    if (box_distance(pieces_[i].bounds, p) > max_m) continue;
    Vec3 c;
    const double d = std::sqrt(closed_form_closest(pieces_[i], p, c));
    hits.push_back({i, d, c, false});
  }
  PerPieceState s{&pieces_, &embree_->geometry_piece, p, &hits};
  if (!embree_empty_) point_query(embree_->scene, p, max_m, extent_, per_piece_callback, &s);
  // Keep the pieces truly within max_m, and those farther that contain p; decide inside-ness for those.
  // (An Embree piece beyond max_m is known only to lie at least max_m away.)
  size_t kept = 0;
  for (auto& h : hits) {
    const ObstaclePiece& piece = pieces_[h.piece];
    const bool near = h.distance_m <= max_m;
    if (!near && !box_contains(piece.bounds, p)) continue;
    h.inside = piece_contains(piece, p);
    if (!near && !h.inside) continue;
    if (!near && !piece.closed_form()) h.distance_m = max_m;
    hits[kept++] = h;
  }
  hits.resize(kept);
  // A piece with no surface within max_m still holds p when p lies that deep inside it.
  for (int i : embree_pieces_) {
    const ObstaclePiece& piece = pieces_[i];
    if (!box_contains(piece.bounds, p)) continue;
    if (std::any_of(hits.begin(), hits.end(), [&](const PieceHit& h) { return h.piece == i; })) continue;
    if (piece_contains(piece, p)) hits.push_back({i, max_m, p, true});
  }
}

double EnvironmentGeometry::piece_signed_distance(int k, const Vec3& p, Vec3* closest_W) const {
  const ObstaclePiece& piece = pieces_[k];
  Vec3 c = p;
  double d = std::numeric_limits<double>::infinity();
  if (piece.closed_form()) {
    d = std::sqrt(closed_form_closest(piece, p, c));
  } else if (piece.mesh_W.triangles.size() <= kBruteForceTriangles) {
    for (const auto& t : piece.mesh_W.triangles) {
      const Vec3 q = closest_point_on_triangle(p, piece.mesh_W.vertices[t[0]], piece.mesh_W.vertices[t[1]],
                                               piece.mesh_W.vertices[t[2]]);
      const double e = (q - p).norm();
      if (e < d) {
        d = e;
        c = q;
      }
    }
  } else {  // a large mesh: the BVH query, out to the far corner of the piece's box
    std::vector<PieceHit> hits;
    const double reach = box_distance(piece.bounds, p) + (piece.bounds.hi - piece.bounds.lo).norm();
    nearby_pieces(p, reach, hits);
    for (const PieceHit& h : hits)
      if (h.piece == k && h.distance_m < d) {
        d = h.distance_m;
        c = h.closest_W;
      }
  }
  if (closest_W) *closest_W = c;
  return piece_contains(piece, p) ? -d : d;
}

void EnvironmentGeometry::build_field() const {
  if (field_ready_.load(std::memory_order_acquire)) return;
  std::call_once(field_once_, [this] {
    auto f = std::make_unique<Field>();
    if (!bounds_.empty()) {
      const Vec3 lo = bounds_.lo - Vec3::Constant(settings_.margin_m);
      const Vec3 extent = bounds_.hi - bounds_.lo + Vec3::Constant(2 * settings_.margin_m);
      double h = settings_.resolution_m;
      // Counted in doubles: an extent of many kilometres must not overflow the count (the inputs' lengths are
      // bounded: geometry/shape.h kMaxLength_m).
      if (!extent.allFinite()) throw std::invalid_argument("the obstacles' extent is not finite");
      auto count = [&](double hh) {
        double c = 1;
        for (int k = 0; k < 3; ++k) c *= std::ceil(extent[k] / hh) + 1;
        return c;
      };
      while (count(h) > static_cast<double>(settings_.max_nodes)) h *= 1.1;
      f->origin = lo;
      f->h = h;
      f->inv_h = 1.0 / h;
      size_t bricks = 1;
      for (int k = 0; k < 3; ++k) {
        f->n[k] = static_cast<int>(std::ceil(extent[k] / h)) + 1;
        f->nb[k] = (f->n[k] + Field::kBrick - 1) / Field::kBrick;
        bricks *= f->nb[k];
      }
      f->once = std::make_unique<OnceFlag[]>(bricks);
      f->pieces = std::make_unique<std::unique_ptr<Field::BrickPieces>[]>(bricks);
      f->bricks = std::make_unique<std::atomic<int16_t*>[]>(bricks);
      for (size_t b = 0; b < bricks; ++b) f->bricks[b].store(nullptr, std::memory_order_relaxed);
      constexpr int kNodes = Field::kNodes;
      f->quantum = settings_.cap_m / Field::kLevels;
      f->saturated_free = std::make_unique<int16_t[]>(kNodes);
      f->saturated_inside = std::make_unique<int16_t[]>(kNodes);
      std::fill(f->saturated_free.get(), f->saturated_free.get() + kNodes, f->encode(settings_.cap_m));
      std::fill(f->saturated_inside.get(), f->saturated_inside.get() + kNodes, f->encode(-settings_.cap_m));
    }
    field_ = std::move(f);
    field_ready_.store(true, std::memory_order_release);
  });
}

[[gnu::always_inline]] inline double EnvironmentGeometry::field_value(int x, int y, int z) const {
  const Field& f = *field_;
  constexpr int B = Field::kBrick;
  const size_t b = (static_cast<size_t>(z / B) * f.nb[1] + y / B) * f.nb[0] + x / B;
  const size_t offset = ((z % B) * B + (y % B)) * B + (x % B);
  int16_t* values = f.bricks[b].load(std::memory_order_acquire);
  if (!values) values = set_up_brick(b, x, y, z);
  const int16_t v = std::atomic_ref<int16_t>(values[offset]).load(std::memory_order_relaxed);
  if (v != Field::kUnset) return f.decode(v);
  return compute_node(b, x, y, z, values[offset]);
}

int16_t* EnvironmentGeometry::set_up_brick(size_t b, int x, int y, int z) const {
  Field& f = *field_;
  constexpr int B = Field::kBrick;
  f.once[b].call([&] {
    const int x0 = x / B * B, y0 = y / B * B, z0 = z / B * B;
    // A brick with no surface within cap of any of its nodes saturates whole: one query at its centre, out to
    // cap plus the nodes' farthest distance from it, decides (the value each node's own query would give).
    const double reach = 0.5 * (B - 1) * f.h * std::sqrt(3.0);
    const Vec3 centre = f.origin + f.h * (Vec3(x0, y0, z0) + Vec3::Constant(0.5 * (B - 1)));
    const double dc = signed_distance(centre, settings_.cap_m + reach);
    if (dc == std::numeric_limits<double>::infinity() || dc <= -(settings_.cap_m + reach)) {
      // Saturated bricks share one array per sign (their values are all the same).
      f.bricks[b].store(dc > 0 ? f.saturated_free.get() : f.saturated_inside.get(), std::memory_order_release);
      return;
    }
    // Only pieces within cap of some node matter (a farther piece neither comes nearer than cap nor holds a
    // node), so each node's value is computed from those alone (compute_node).
    auto pieces = std::make_unique<Field::BrickPieces>();
    for (size_t i = 0; i < pieces_.size(); ++i) {
      if (box_distance(pieces_[i].bounds, centre) > settings_.cap_m + reach) continue;
      (pieces_[i].closed_form() ? pieces->closed_form : pieces->others).push_back(static_cast<int>(i));
    }
    // Nearest pieces first, so that the others are mostly culled (the minimum does not depend on the order).
    std::stable_sort(pieces->closed_form.begin(), pieces->closed_form.end(), [&](int a, int c) {
      return box_distance(pieces_[a].bounds, centre) < box_distance(pieces_[c].bounds, centre);
    });
    f.pieces[b] = std::move(pieces);
    f.bricks[b].store(f.new_brick_values(), std::memory_order_release);
  });
  return f.bricks[b].load(std::memory_order_acquire);
}

double EnvironmentGeometry::compute_node(size_t b, int x, int y, int z, int16_t& slot) const {
  const Field& f = *field_;
  const Field::BrickPieces& near = *f.pieces[b];
  const Vec3 p = f.origin + f.h * Vec3(x, y, z);
  const double cap = settings_.cap_m;
  // The value signed_distance(p, cap) gives (a minimum over pieces, clamped to +-cap), from the brick's
  // pieces alone: the unsigned distance to the surfaces within cap (+infinity when none) and the sign.
  // Boxes and cylinders are closed-form; other pieces go through Embree, searched out to the nearest
  // closed-form surface or cap.
  bool in = false;
  double best_sq = std::numeric_limits<double>::infinity();
  for (int k : near.closed_form) {
    const ObstaclePiece& piece = pieces_[k];
    // A piece whose box lies beyond the nearest surface so far (or beyond cap) can neither be nearer nor
    // hold p.
    const double cull = box_distance(piece.bounds, p);
    if (cull > 0 && cull * cull > std::min(best_sq, cap * cap)) continue;
    in = in || (box_contains(piece.bounds, p) && piece_contains(piece, p));
    Vec3 c;
    const double d2 = closed_form_closest(piece, p, c);
    if (d2 <= cap * cap) best_sq = std::min(best_sq, d2);
  }
  if (!near.others.empty()) {
    for (int o : near.others) in = in || (box_contains(pieces_[o].bounds, p) && piece_contains(pieces_[o], p));
    QueryState s{&pieces_, &embree_->geometry_piece, extent_, p, best_sq, Vec3::Zero()};
    point_query(embree_->scene, p, std::min(cap, std::sqrt(best_sq)), extent_, closest_point_callback, &s);
    best_sq = s.best_sq;
  }
  const double d = std::sqrt(best_sq);
  const double value = d <= cap ? (in ? -d : d) : (in ? -cap : cap);
  const int16_t v = f.encode(value);
  std::atomic_ref<int16_t>(slot).store(v, std::memory_order_relaxed);
  return f.decode(v);
}

double EnvironmentGeometry::field_resolution() const {
  build_field();
  return field_->h;
}

[[gnu::always_inline]] inline bool EnvironmentGeometry::nearest_node(const Vec3& p, Vec3& node, double& value) const {
  if (!field_ready_.load(std::memory_order_acquire)) build_field();
  const Field& f = *field_;
  if (f.empty()) return false;
  const Vec3 u = (p - f.origin) * f.inv_h + Vec3::Constant(0.5);
  // In the grid u >= 0, so truncation rounds to the nearest node.
  if (!(u.x() >= 0 && u.y() >= 0 && u.z() >= 0 && u.x() < f.n[0] && u.y() < f.n[1] && u.z() < f.n[2])) return false;
  const int x = static_cast<int>(u.x()), y = static_cast<int>(u.y()), z = static_cast<int>(u.z());
  node = f.origin + f.h * Vec3(x, y, z);
  value = field_value(x, y, z);
  return true;
}

double EnvironmentGeometry::distance_upper_bound(const Vec3& p) const {
  Vec3 node;
  double v;
  if (!nearest_node(p, node, v)) return std::numeric_limits<double>::infinity();
  // Stored values are the clamped value minus the slack, rounded down to the quantum. Clamping raises values
  // below -cap (still an upper bound) and lowers those above +cap (no longer one): saturated nodes, and those
  // within two quanta of cap, bound nothing from above.
  const Field& f = *field_;
  if (v >= settings_.cap_m - 2 * f.quantum - 2 * kFieldSlack_m) return std::numeric_limits<double>::infinity();
  return v + f.quantum + 2 * kFieldSlack_m + (p - node).norm();
}

bool EnvironmentGeometry::clear_of(const Vec3& p, double r) const {
  Vec3 node;
  double v;
  if (!nearest_node(p, node, v)) {
    // Beyond the grid: clear when farther than r from the obstacles' box. Squared, without a root (the factor
    // covers the rounding of both squares).
    if (field_->empty()) return true;
    const double d2 = (bounds_.lo - p).cwiseMax(p - bounds_.hi).cwiseMax(0.0).squaredNorm();
    return r < 0 || d2 > r * r * (1 + 1e-12);
  }
  const double margin = v - r;  // clear when value - |p - node| > r
  return margin > 0 && margin * margin > (p - node).squaredNorm();
}

double EnvironmentGeometry::distance_lower_bound(const Vec3& p) const {
  Vec3 node;
  double v;
  if (!nearest_node(p, node, v)) return field_->empty() ? 1e300 : box_distance(bounds_, p);
  return v - (p - node).norm();
}

}  // namespace anthroplan
