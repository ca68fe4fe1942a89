#include "collision/collision_world.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <queue>
#include <tuple>

#include "collision/hull_separation.h"
#include "core/simd.h"
#include "geometry/exact_geometry.h"

namespace anthroplan {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Room for rounding where a link's bounding sphere stands in for its points (m).
constexpr double kBoundSlack_m = 1e-12;
/// Added to both ends of a clearance interval for the rounding of transformed coordinates.
constexpr double kClearanceSlack_m = 1e-7;
/// A separating plane proves two links apart when they lie at least this far from it, which covers the
/// rounding of posed coordinates (the exact test sees the polyhedra posed with the same poses).
constexpr double kSeparationMargin_m = 1e-9;

double box_distance(const Aabb& b, const Vec3& p) { return (b.lo - p).cwiseMax(p - b.hi).cwiseMax(0.0).norm(); }

thread_local uint64_t t_thread_checks = 0;

/// True when a face plane of a box piece has every point (body frame, placed in the world by X_WB) beyond it by
/// more than margin_m: then the points' hull and the box are apart. Three axes, O(points) each: the axis along
/// which the body's origin lies farthest outside the box first (a track above the floor: the vertical one),
/// and an axis given up as soon as points lie on both sides of its slab's faces.
bool box_face_separates(const std::vector<Vec3>& points_B, const Pose& X_WB, const ObstaclePiece& box, double margin_m) {
  const Vec3 origin_offset = X_WB.translation() - box.box_centre;
  std::array<int, 3> order = {0, 1, 2};
  std::array<double, 3> outside;
  for (int k = 0; k < 3; ++k) outside[k] = std::abs(box.box_axes.col(k).dot(origin_offset)) - box.box_half[k];
  std::sort(order.begin(), order.end(), [&](int a, int b) { return outside[a] > outside[b]; });
  for (int k : order) {
    const Vec3 axis_W = box.box_axes.col(k);
    const Vec3 axis_B = X_WB.linear().transpose() * axis_W;
    const double offset = axis_W.dot(origin_offset);
    const double above = box.box_half[k] + margin_m, below = -box.box_half[k] - margin_m;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vec3& p : points_B) {
      const double along = axis_B.dot(p) + offset;
      lo = std::min(lo, along);
      hi = std::max(hi, along);
      if (lo <= above && hi >= below) break;  // neither face of this axis can separate
    }
    if (lo > above || hi < below) return true;
  }
  return false;
}

/// True when some of the points (frame B, placed in the field's frame F by X_FB) lies deeper inside the field's
/// solids than depth_m(point_B), by the field's upper bound of the signed distance (with depth 0: inside them).
template <class Depth>
bool some_point_deeper(const EnvironmentGeometry& field, const Pose& X_FB, const std::vector<Vec3>& points_B,
                       Depth depth_m) {
  for (const Vec3& p : points_B)
    if (field.distance_upper_bound(transform_point(X_FB, p)) + depth_m(p) < 0) return true;
  return false;
}

bool some_point_inside(const EnvironmentGeometry& field, const Pose& X_FB, const std::vector<Vec3>& points_B) {
  return some_point_deeper(field, X_FB, points_B, [](const Vec3&) { return 0.0; });
}

/// Marks a child sphere in cover_clear_indexed's calls: it has no index of its own.
constexpr size_t kChildSphere = ~size_t{0};
/// A link pair without free-ball slots (one the figure does not check).
constexpr size_t kNoSlot = ~size_t{0};

/// True when `clear(sphere, i)` clears every sphere i of the cover, or else every child of each sphere it
/// cannot clear (those called with i = kChildSphere).
template <class Clear>
bool cover_clear_indexed(const SphereCover& cover, Clear clear) {
  for (size_t i = 0; i < cover.spheres.size(); ++i) {
    if (clear(cover.spheres[i], i)) continue;
    if (cover.children[i].empty()) return false;
    for (const Sphere& child : cover.children[i])
      if (!clear(child, kChildSphere)) return false;
  }
  return true;
}

/// True when `clear(sphere)` clears every sphere of the cover, or else every child of each sphere it cannot
/// clear.
template <class Clear>
bool cover_clear(const SphereCover& cover, Clear clear) {
  return cover_clear_indexed(cover, [&](const Sphere& s, size_t) { return clear(s); });
}

constexpr uint32_t kLanes = 2;  // the lanes of a Double2 (core/simd.h)
/// From this many partner tests in a body pair on, a look-up of the moving body's bound in the other body's
/// distance field goes first (it costs about as much as that many tests, and mostly settles them all).
constexpr uint32_t kFieldLookupPartners = 16;

/// Whether each of n spheres (centres x, y, z; squared reaches r2) has its centre within its reach of c:
/// near[k] = -1 when |c - centre_k|^2 <= r2[k], else 0. Returns whether any does.
/// @pre n is a multiple of kLanes (padding entries have r2 < 0).
bool bounds_near(const double* x, const double* y, const double* z, const double* r2, uint32_t n, const Vec3& c,
                 int64_t* near) {
  const Double2 cx = splat2(c.x()), cy = splat2(c.y()), cz = splat2(c.z());
  Mask2 any = {0, 0};
  for (uint32_t k = 0; k < n; k += kLanes) {
    const Double2 dx = load2(x + k) - cx, dy = load2(y + k) - cy, dz = load2(z + k) - cz;
    const Mask2 hit = dx * dx + dy * dy + dz * dz <= load2(r2 + k);
    std::memcpy(near + k, &hit, sizeof hit);
    any |= hit;
  }
  return (any[0] | any[1]) != 0;
}

/// Balls known to be free, per thread and world (keyed by the world's serial number, never reused, unlike an
/// address), one slot per sphere the fast path looks up in a field: each body's bound and each link's cover
/// spheres in the environment's, and per link pair the smaller link's bound and cover spheres in the larger
/// link's. Neighbouring configurations (a grid's cells, a segment's pieces) move a link little, and a sphere
/// inside the ball its slot last recorded is free without a look-up. Only the tier that decides changes,
/// never an answer.
struct FreeBalls {
  using Ball = std::array<double, 4>;  // centre x, y, z (the field's frame, m) and radius; radius < 0: none
  static constexpr uint32_t kUnassigned = ~uint32_t{0};
  uint64_t world = 0;
  std::vector<Ball> balls;             // the environment's slots
  /// Link pairs' slots, given out on a pair's first use on this thread (few pairs get that far): per pair
  /// its first slot in pair_balls, or kUnassigned.
  std::vector<uint32_t> pair_first;
  std::vector<Ball> pair_balls;
  /// The slots of pair p, `count` of them.
  Ball* pair(size_t p, size_t count) {
    if (pair_first[p] == kUnassigned) {
      pair_first[p] = static_cast<uint32_t>(pair_balls.size());
      pair_balls.resize(pair_balls.size() + count, Ball{0.0, 0.0, 0.0, -1.0});
    }
    return pair_balls.data() + pair_first[p];
  }
};

FreeBalls& free_balls(uint64_t world, size_t slots, size_t pairs) {
  constexpr size_t kWorlds = 4;  // the worlds a thread alternates between (a planner's and a linkage's, ...)
  thread_local std::array<FreeBalls, kWorlds> caches;
  thread_local size_t next = 0;
  for (FreeBalls& c : caches)
    if (c.world == world) return c;
  FreeBalls& c = caches[next++ % kWorlds];
  c.world = world;
  c.balls.assign(slots, {0.0, 0.0, 0.0, -1.0});
  c.pair_first.assign(pairs, FreeBalls::kUnassigned);
  c.pair_balls.clear();
  return c;
}

/// Whether the sphere (c, r) lies inside the slot's ball, with a relative 1e-12 to spare for rounding.
[[gnu::always_inline]] inline bool inside_ball(const FreeBalls::Ball& ball, const Vec3& c, double r) {
  const double room = ball[3] - r;
  if (!(room > 0)) return false;
  const double dx = c.x() - ball[0], dy = c.y() - ball[1], dz = c.z() - ball[2];
  return dx * dx + dy * dy + dz * dz < room * room * (1 - 1e-12);
}

/// The sphere (c, r) is clear of the shapes of `field` (c in the field's frame) by its slot's ball or,
/// failing that, by the field (whose lower bound then becomes the slot's ball).
bool clear_by_ball_or_field(const EnvironmentGeometry& field, const Vec3& c, double r, FreeBalls::Ball& ball) {
  if (inside_ball(ball, c, r)) return true;
  const double free_m = field.distance_lower_bound(c) - 1e-9;
  if (!(free_m > r)) return false;
  ball = {c.x(), c.y(), c.z(), free_m};
  return true;
}

}  // namespace

struct CollisionWorld::LinkGeometry {
  std::vector<TriangleMesh> polyhedra_B;  // circumscribing polyhedra in the body frame
  std::vector<char> closed;
  std::vector<char> convex_pieces;        // per polyhedron: TriangleMesh::is_convex (which implies closed)
  SphereCover cover_B;                    // of the polyhedra
  Sphere bound_B;                         // holds every polyhedron
  std::vector<Vec3> probes_B;             // points of the solid link (vertices, centroids of convex pieces)
  std::vector<Vec3> deep_probes_B;        // probes_B and the cover spheres' centres a convex link holds
  std::vector<Vec3> hull_B;               // points whose hull is that of every polyhedron (its vertices, maybe more)
  bool convex = false;                    // one closed convex polyhedron: the hull is the link
  /// For a convex link, its face planes in the body frame: unit outward normal n and offset d, the solid
  /// being the points p with n.p <= d for every plane.
  struct Plane { Vec3 n; double d; };
  std::vector<Plane> faces_B;
  /// A convex link holds p (body frame) with room to spare: p lies more than kInsideMargin_m inside every face.
  bool holds(const Vec3& p_B) const {
    for (const Plane& f : faces_B)
      if (!(f.n.dot(p_B) <= f.d - kInsideMargin_m)) return false;  // NaN: not held
    return !faces_B.empty();
  }
  static constexpr double kInsideMargin_m = 1e-9;
  bool empty() const { return polyhedra_B.empty(); }
  std::vector<TriangleMesh> posed(const Pose& X_WB) const {
    std::vector<TriangleMesh> out;
    out.reserve(polyhedra_B.size());
    for (const auto& m : polyhedra_B) out.push_back(m.transformed(X_WB));
    return out;
  }
};

struct CollisionWorld::LinkField {
  std::once_flag once;
  std::unique_ptr<EnvironmentGeometry> geometry;
};

CollisionWorld::CollisionWorld(const Figure& figure, const Environment& environment,
                               const AllowedCollisions& allowed, const CollisionSettings& settings)
    : figure_(figure), environment_(environment), allowed_(allowed),
      env_(std::make_unique<EnvironmentGeometry>(environment, settings.field)) {
  const auto& links = figure.links();
  links_.resize(links.size());
  link_fields_ = std::make_unique<LinkField[]>(links.size());
  body_fields_ = std::make_unique<LinkField[]>(figure.bodies().size());
  std::vector<std::vector<Vec3>> body_points(figure.bodies().size());
  for (size_t l = 0; l < links.size(); ++l) {
    LinkGeometry& g = links_[l];
    std::vector<Vec3> points;
    for (const PlacedShape& ps : links[l].collision) {
      TriangleMesh poly_S = circumscribing_polyhedron(ps.shape);
      // A link mesh that does not bound a solid (cracks, holes) is replaced by its convex hull, which holds it:
      // links are solids (FORMATS.md), and the hull keeps "free" true for the mesh.
      bool closed = poly_S.is_closed();
      if (ps.shape.type == ShapeType::mesh && !closed) {
        TriangleMesh hull = convex_hull(poly_S.vertices);
        if (!hull.triangles.empty()) {  // a flat mesh stays as it is: no solid
          poly_S = std::move(hull);
          closed = poly_S.is_closed();
        }
      }
      const Pose X_BS = links[l].X_BL * ps.X_FS;
      g.polyhedra_B.push_back(poly_S.transformed(X_BS));
      g.closed.push_back(closed);
      // Tested once here: the probes below and the link's own field (link_field) take it as it is.
      g.convex_pieces.push_back(closed && g.polyhedra_B.back().is_convex());
      g.cover_B.append(sphere_cover(ps.shape, poly_S, closed), X_BS);
      points.insert(points.end(), g.polyhedra_B.back().vertices.begin(), g.polyhedra_B.back().vertices.end());
    }
    if (points.empty()) continue;
    g.bound_B = bounding_sphere(points);
    g.convex = g.polyhedra_B.size() == 1 && g.convex_pieces[0];
    // Only the hull's vertices are used (support points): any points that hold them and lie in the hull serve.
    if (g.convex) {
      g.hull_B = g.polyhedra_B[0].vertices;
      const TriangleMesh& m = g.polyhedra_B[0];
      Vec3 centroid = Vec3::Zero();
      for (const Vec3& v : m.vertices) centroid += v;
      centroid /= static_cast<double>(m.vertices.size());
      for (const auto& t : m.triangles) {
        const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
        Vec3 n = (b - a).cross(c - a);
        const double len = n.norm();
        if (!(len > 1e-12)) continue;  // a sliver: its neighbours' planes bound the solid
        n /= len;
        double d = n.dot(a);
        if (n.dot(centroid) > d) {  // oriented outwards, whatever the winding
          n = -n;
          d = -d;
        }
        g.faces_B.push_back({n, d});
      }
    } else {
      g.hull_B = convex_hull(points).vertices;
      if (g.hull_B.empty()) g.hull_B = points;  // all in one plane
    }
    for (size_t i = 0; i < g.polyhedra_B.size(); ++i) {
      const TriangleMesh& m = g.polyhedra_B[i];
      const size_t stride = std::max<size_t>(1, m.vertices.size() / 8);
      for (size_t k = 0; k < m.vertices.size(); k += stride) g.probes_B.push_back(m.vertices[k]);
      if (g.convex_pieces[i]) {  // its centroid is inside
        Vec3 c = Vec3::Zero();
        for (const Vec3& v : m.vertices) c += v;
        g.probes_B.push_back(c / static_cast<double>(m.vertices.size()));
      }
    }
    g.deep_probes_B = g.probes_B;
    if (g.convex)
      for (const Sphere& sphere : g.cover_B.spheres)
        if (g.holds(sphere.center)) g.deep_probes_B.push_back(sphere.center);
    auto& bp = body_points[links[l].body];
    bp.insert(bp.end(), points.begin(), points.end());
  }
  body_single_link_.assign(figure.bodies().size(), -1);
  for (size_t b = 0; b < figure.bodies().size(); ++b) {
    std::vector<int> with_geometry;
    for (int l : figure.bodies()[b].links)
      if (!links_[l].empty()) with_geometry.push_back(l);
    if (with_geometry.size() == 1) body_single_link_[b] = with_geometry[0];
  }
  body_bound_.resize(figure.bodies().size());
  for (size_t b = 0; b < body_points.size(); ++b)
    if (!body_points[b].empty()) body_bound_[b] = bounding_sphere(body_points[b]);
  // Free-ball slots: the bodies' bounds first, then each link's cover spheres.
  static std::atomic<uint64_t> worlds{0};
  serial_ = ++worlds;
  ball_slots_ = figure.bodies().size();
  sphere_slot_.resize(links.size());
  for (size_t l = 0; l < links.size(); ++l) {
    sphere_slot_[l] = ball_slots_;
    ball_slots_ += links_[l].cover_B.spheres.size();
  }
  // The link pairs with geometry that the figure checks, numbered (their slots are given out per thread).
  pair_index_.assign(links.size() * links.size(), kNoSlot);
  for (size_t a = 0; a < links.size(); ++a)
    for (size_t b = a + 1; b < links.size(); ++b) {
      const bool checked = figure.self_collision_enabled(static_cast<int>(a), static_cast<int>(b));
      if (!links_[a].empty() && !links_[b].empty() && checked) pair_index_[a * links.size() + b] = pair_count_++;
    }

  for (size_t k = 0; k < env_->pieces().size(); ++k)
    if (!env_->pieces()[k].convex) nonconvex_pieces_.push_back(static_cast<int>(k));
  link_obstacle_allowed_.assign(links.size(), std::vector<char>(environment_.obstacles.size(), 0));
  link_has_allowed_obstacle_.assign(links.size(), 0);
  for (size_t l = 0; l < links.size(); ++l)
    for (size_t o = 0; o < environment_.obstacles.size(); ++o)
      if ((link_obstacle_allowed_[l][o] = allowed_.allowed(links[l].name, environment_.obstacles[o].id)))
        link_has_allowed_obstacle_[l] = 1;

  std::vector<int> env_links;
  std::vector<std::pair<int, int>> pairs;
  for (size_t a = 0; a < links.size(); ++a) {
    if (links_[a].empty()) continue;
    env_links.push_back(static_cast<int>(a));
    for (size_t b = a + 1; b < links.size(); ++b)
      if (!links_[b].empty() && figure.self_collision_enabled(static_cast<int>(a), static_cast<int>(b)) &&
          !allowed_.allowed(links[a].name, links[b].name))
        pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
  }
  full_ = make_query(std::move(env_links), std::move(pairs));
}

CollisionWorld::~CollisionWorld() = default;

CollisionQuery CollisionWorld::make_query(std::vector<int> environment_links,
                                          std::vector<std::pair<int, int>> self_pairs) const {
  CollisionQuery q;
  q.env_links_ = std::move(environment_links);
  q.self_pairs_ = std::move(self_pairs);
  // Sorts `items` stably by key(item) in [0, keys), counting (the planner builds a few queries per group and
  // plan: no comparison sorts).
  const size_t bodies = figure_.bodies().size();
  auto stable_by = [](auto& items, size_t keys, auto key) {
    std::vector<size_t> start(keys + 1, 0);
    for (const auto& it : items) ++start[key(it) + 1];
    for (size_t k = 0; k < keys; ++k) start[k + 1] += start[k];
    std::remove_reference_t<decltype(items)> sorted(items.size());
    for (const auto& it : items) sorted[start[key(it)]++] = it;
    items.swap(sorted);
  };
  // Links grouped by body (bodies ascending, links in the given order).
  std::vector<std::pair<int, int>> body_link;  // (body, link)
  for (int l : q.env_links_)
    if (!links_[l].empty()) body_link.emplace_back(figure_.links()[l].body, l);
  stable_by(body_link, bodies, [](const auto& x) { return static_cast<size_t>(x.first); });
  for (const auto& [body, l] : body_link) {
    if (q.env_bodies_.empty() || q.env_bodies_.back().body != body) q.env_bodies_.push_back({body, {}});
    q.env_bodies_.back().links.push_back(l);
  }
  // Group by body pair; the body with the smaller bound moves against the other body's field. Body pairs
  // ascending, then the moving link ascending, its partners in the given order.
  struct PairEntry {
    int body_a, body_b, a, b;
  };
  std::vector<PairEntry> entries;
  // Pads the partner arrays to a multiple of kLanes with entries that are never near (negative reach).
  auto pad_partners = [&q] {
    while (q.partner_link_.size() % kLanes != 0) {
      for (auto* v : {&q.partner_x_, &q.partner_y_, &q.partner_z_}) v->push_back(0.0);
      q.partner_reach2_.push_back(-1.0);
      q.partner_link_.push_back(-1);
    }
  };
  for (auto [a, b] : q.self_pairs_) {
    if (links_[a].empty() || links_[b].empty()) continue;
    int ba = figure_.links()[a].body, bb = figure_.links()[b].body;
    if (body_bound_[ba].radius > body_bound_[bb].radius || (body_bound_[ba].radius == body_bound_[bb].radius && ba > bb)) {
      std::swap(a, b);
      std::swap(ba, bb);
    }
    entries.push_back({ba, bb, a, b});
  }
  // By (body_a, body_b, a), stably: least significant key first.
  stable_by(entries, links_.size(), [](const PairEntry& e) { return static_cast<size_t>(e.a); });
  stable_by(entries, bodies, [](const PairEntry& e) { return static_cast<size_t>(e.body_b); });
  stable_by(entries, bodies, [](const PairEntry& e) { return static_cast<size_t>(e.body_a); });
  // Squared reaches, widened by a relative 1e-12 so that the rounding of the posed distances never calls
  // touching bounds apart.
  auto reach2 = [](double ra, double rb) { return (ra + rb) * (ra + rb) * (1 + 1e-12); };
  for (const PairEntry& e : entries) {
    if (q.body_pairs_.empty() || q.body_pairs_.back().moving != e.body_a || q.body_pairs_.back().other != e.body_b)
      q.body_pairs_.push_back({e.body_a, e.body_b, reach2(body_bound_[e.body_a].radius, body_bound_[e.body_b].radius),
                               static_cast<uint32_t>(q.groups_.size()), 0, 0});
    CollisionQuery::BodyPair& bp = q.body_pairs_.back();
    if (bp.group_count == 0 || q.groups_.back().link != e.a) {
      pad_partners();
      const Sphere& lb = links_[e.a].bound_B;
      q.groups_.push_back({e.a, lb.center, reach2(lb.radius, body_bound_[e.body_b].radius),
                           static_cast<uint32_t>(q.partner_link_.size()), 0});
      ++bp.group_count;
    }
    const Sphere &lb = links_[e.a].bound_B, &ob = links_[e.b].bound_B;
    q.partner_x_.push_back(ob.center.x());
    q.partner_y_.push_back(ob.center.y());
    q.partner_z_.push_back(ob.center.z());
    q.partner_reach2_.push_back(reach2(lb.radius, ob.radius));
    q.partner_link_.push_back(e.b);
    ++q.groups_.back().count;
    ++bp.partners;
  }
  pad_partners();
  // The bodies and links that take part in pairs, ascending, each once.
  std::vector<char> in_pair(std::max(links_.size(), figure_.bodies().size()), 0);
  for (const PairEntry& e : entries) in_pair[e.body_a] = in_pair[e.body_b] = 1;
  for (size_t b = 0; b < figure_.bodies().size(); ++b)
    if (in_pair[b]) q.pair_bodies_.push_back(static_cast<int>(b));
  std::fill(in_pair.begin(), in_pair.end(), 0);
  for (const PairEntry& e : entries) in_pair[e.a] = in_pair[e.b] = 1;
  for (size_t l = 0; l < links_.size(); ++l)
    if (in_pair[l]) q.pair_links_.push_back(static_cast<int>(l));
  return q;
}

namespace {

/// A distance field of shapes placed in one body frame: 1 cm nodes, 10 cm margin and cap.
std::unique_ptr<EnvironmentGeometry> own_field(const std::string& name, std::vector<PlacedShape> shapes,
                                               const std::vector<char>& convex) {
  Environment own;
  own.obstacles.push_back({name, std::move(shapes)});
  DistanceFieldSettings settings;
  settings.resolution_m = 0.01;
  settings.margin_m = 0.1;
  settings.cap_m = 0.1;
  settings.max_nodes = 1'000'000;
  return std::make_unique<EnvironmentGeometry>(own, settings, convex);
}

}  // namespace

/// The very polyhedra the exact test uses (hulls included), in the body frame: boxes and cylinders as
/// themselves (the field computes their distances in closed form and builds the same polyhedra), other shapes
/// as their polyhedra.
void CollisionWorld::append_body_frame_shapes(int link, std::vector<PlacedShape>& out,
                                              std::vector<char>& convex) const {
  const Link& l = figure_.links()[link];
  for (size_t i = 0; i < l.collision.size(); ++i) {
    const PlacedShape& ps = l.collision[i];
    convex.push_back(links_[link].convex_pieces[i]);  // the polyhedron the field builds from what follows
    if (ps.shape.type == ShapeType::box || ps.shape.type == ShapeType::cylinder)
      out.push_back({ps.shape, l.X_BL * ps.X_FS});
    else
      out.push_back({Shape::from_mesh(std::make_shared<const TriangleMesh>(links_[link].polyhedra_B[i]), l.name),
                     Pose::Identity()});
  }
}

void CollisionWorld::count_check() const {
  checks_.fetch_add(1, std::memory_order_relaxed);
  ++t_thread_checks;
}

uint64_t CollisionWorld::thread_checks() { return t_thread_checks; }

const EnvironmentGeometry& CollisionWorld::link_field(int link) const {
  LinkField& f = link_fields_[link];
  std::call_once(f.once, [&] {
    std::vector<PlacedShape> shapes;
    std::vector<char> convex;
    append_body_frame_shapes(link, shapes, convex);
    f.geometry = own_field(figure_.links()[link].name, std::move(shapes), convex);
  });
  return *f.geometry;
}

const EnvironmentGeometry& CollisionWorld::body_field(int body) const {
  // A body of one link with geometry has that link's shapes in the same frame: the link's field is its own.
  if (body_single_link_[body] >= 0) return link_field(body_single_link_[body]);
  LinkField& f = body_fields_[body];
  std::call_once(f.once, [&] {
    std::vector<PlacedShape> shapes;
    std::vector<char> convex;
    for (int l : figure_.bodies()[body].links) append_body_frame_shapes(l, shapes, convex);
    f.geometry = own_field("body " + std::to_string(body), std::move(shapes), convex);
  });
  return *f.geometry;
}

void CollisionWorld::prepare() const {
  env_->field_resolution();
  for (size_t l = 0; l < links_.size(); ++l)
    if (!links_[l].empty()) link_field(static_cast<int>(l)).field_resolution();
  for (const auto& bp : full_.body_pairs_)
    if (bp.partners >= kFieldLookupPartners) body_field(bp.other).field_resolution();
}

const std::vector<Sphere>& CollisionWorld::link_spheres(int link) const { return links_[link].cover_B.spheres; }

// --- exact ------------------------------------------------------------------------------------------------

bool CollisionWorld::link_env_exact(const FigureState& state, int link, std::vector<Contact>* contacts,
                                    bool respect_allowed) const {
  const LinkGeometry& g = links_[link];
  const Pose& X_WB = state.X_WB[figure_.links()[link].body];
  const Vec3 c = transform_point(X_WB, g.bound_B.center);
  std::vector<TriangleMesh> posed;
  int last_obstacle = -1;
  bool hit = false;
  for (const ObstaclePiece& piece : env_->pieces()) {
    if (respect_allowed && link_obstacle_allowed_[link][piece.obstacle]) continue;
    if (piece.obstacle == last_obstacle) continue;  // this link already touches this obstacle
    if (box_distance(piece.bounds, c) > g.bound_B.radius) continue;
    if (posed.empty()) posed = g.posed(X_WB);
    for (size_t k = 0; k < posed.size(); ++k)
      if (piece.exact().intersects(posed[k], g.closed[k])) {
        hit = true;
        if (!contacts) return true;
        contacts->push_back({link, -1, piece.obstacle});
        last_obstacle = piece.obstacle;
        break;
      }
  }
  return hit;
}

bool CollisionWorld::bounds_apart(const FigureState& state, int a, int b) const {
  const Sphere &sa = links_[a].bound_B, &sb = links_[b].bound_B;
  const Vec3 d = transform_point(state.X_WB[figure_.links()[a].body], sa.center) -
                 transform_point(state.X_WB[figure_.links()[b].body], sb.center);
  return d.squaredNorm() > (sa.radius + sb.radius) * (sa.radius + sb.radius);
}

bool CollisionWorld::link_pair_exact(const FigureState& state, int a, int b) const {
  const LinkGeometry &ga = links_[a], &gb = links_[b];
  const Pose& X_WA = state.X_WB[figure_.links()[a].body];
  const Pose& X_WBb = state.X_WB[figure_.links()[b].body];
  if (bounds_apart(state, a, b)) return false;
  const auto pa = ga.posed(X_WA);
  const auto pb = gb.posed(X_WBb);
  for (size_t i = 0; i < pa.size(); ++i)
    for (size_t j = 0; j < pb.size(); ++j)
      if (meshes_intersect(pa[i], ga.closed[i], pb[j], gb.closed[j])) return true;
  return false;
}

bool CollisionWorld::in_collision_exact(const FigureState& state, const CollisionQuery& query,
                                        std::vector<Contact>* contacts) const {
  count_check();
  bool hit = false;
  for (int l : query.env_links_) {
    if (links_[l].empty()) continue;
    if (link_env_exact(state, l, contacts)) {
      hit = true;
      if (!contacts) return true;
    }
  }
  for (auto [a, b] : query.self_pairs_) {
    if (links_[a].empty() || links_[b].empty()) continue;
    if (link_pair_exact(state, a, b)) {
      hit = true;
      if (!contacts) return true;
      contacts->push_back({a, b, -1});
    }
  }
  return hit;
}

// --- fast -------------------------------------------------------------------------------------------------

bool CollisionWorld::link_env_conservative(const FigureState& state, int link) const {
  const LinkGeometry& g = links_[link];
  const Pose& X_WB = state.X_WB[figure_.links()[link].body];
  if (env_->clear_of(transform_point(X_WB, g.bound_B.center), g.bound_B.radius)) return true;
  FreeBalls::Ball* balls = free_balls(serial_, ball_slots_, pair_count_).balls.data() + sphere_slot_[link];
  return cover_clear_indexed(g.cover_B, [&](const Sphere& s, size_t i) {
    const Vec3 c = transform_point(X_WB, s.center);
    // Cover spheres have slots; their children (after a sphere failed) are looked up directly.
    const bool clear =
        i != kChildSphere ? clear_by_ball_or_field(*env_, c, s.radius, balls[i]) : env_->clear_of(c, s.radius);
    return clear || env_->ball_free(c, s.radius);
  });
}

bool CollisionWorld::link_pair_conservative(const FigureState& state, int a, int b) const {
  return bounds_apart(state, a, b) || link_pair_covers_clear(state, a, b);
}

bool CollisionWorld::link_pair_covers_clear(const FigureState& state, int a, int b) const {
  const LinkGeometry &ga = links_[a], &gb = links_[b];
  const Pose& X_WA = state.X_WB[figure_.links()[a].body];
  const Pose& X_WBb = state.X_WB[figure_.links()[b].body];
  // The smaller link's spheres against the larger link's own distance field, in the larger link's body frame.
  const bool a_small = ga.bound_B.radius <= gb.bound_B.radius;
  const int large = a_small ? b : a;
  const LinkGeometry& small_g = a_small ? ga : gb;
  const Pose X_LS = relative_pose(a_small ? X_WBb : X_WA, a_small ? X_WA : X_WBb);
  const EnvironmentGeometry& field = link_field(large);
  // The pair's free-ball slots (in the large link's frame): the small link's bound, then its cover spheres.
  const size_t pair = pair_index_[std::min(a, b) * links_.size() + std::max(a, b)];
  FreeBalls::Ball* balls = pair == kNoSlot ? nullptr
                                           : free_balls(serial_, ball_slots_, pair_count_)
                                                 .pair(pair, 1 + small_g.cover_B.spheres.size());
  auto clear = [&](const Vec3& c, double r, size_t ball) {
    return ball == kNoSlot || !balls ? field.clear_of(c, r) : clear_by_ball_or_field(field, c, r, balls[ball]);
  };
  // The whole link's bound first: one look-up.
  if (clear(transform_point(X_LS, small_g.bound_B.center), small_g.bound_B.radius, 0)) return true;
  return cover_clear_indexed(small_g.cover_B, [&](const Sphere& s, size_t i) {
    const Vec3 c = transform_point(X_LS, s.center);
    return clear(c, s.radius, i == kChildSphere ? kNoSlot : 1 + i) || field.ball_free(c, s.radius);
  });
}

HullRelation CollisionWorld::link_env_hull_relation(const FigureState& state, int link) const {
  const LinkGeometry& g = links_[link];
  const Pose& X_WB = state.X_WB[figure_.links()[link].body];
  const Vec3 c = transform_point(X_WB, g.bound_B.center);
  bool all_apart = true;
  for (const ObstaclePiece& piece : env_->pieces()) {
    if (box_distance(piece.bounds, c) > g.bound_B.radius || link_obstacle_allowed_[link][piece.obstacle]) continue;
    if (!piece.convex) {
      all_apart = false;
      continue;
    }
    // A box piece's own face planes first: one of them mostly separates a link near it (a track above the
    // floor), at a fraction of the search's cost.
    if (piece.is_box && box_face_separates(g.hull_B, X_WB, piece, kSeparationMargin_m)) continue;
    const HullRelation r = hull_relation(g.hull_B, X_WB, piece.mesh_W.vertices, Pose::Identity(), kSeparationMargin_m);
    if (r == HullRelation::overlap && g.convex) return HullRelation::overlap;
    all_apart = all_apart && r == HullRelation::apart;
  }
  return all_apart ? HullRelation::apart : HullRelation::unknown;
}

HullRelation CollisionWorld::link_pair_hull_relation(const FigureState& state, int a, int b) const {
  const HullRelation r = hull_relation(links_[a].hull_B, state.X_WB[figure_.links()[a].body], links_[b].hull_B,
                                       state.X_WB[figure_.links()[b].body], kSeparationMargin_m);
  if (r == HullRelation::overlap && !(links_[a].convex && links_[b].convex)) return HullRelation::unknown;
  return r;
}

bool CollisionWorld::link_env_certain(const FigureState& state, int link) const {
  if (link_has_allowed_obstacle_[link]) return false;  // the field holds every obstacle
  return some_point_inside(*env_, state.X_WB[figure_.links()[link].body], links_[link].probes_B);
}

bool CollisionWorld::link_holds_obstacle_point(const FigureState& state, int link) const {
  const LinkGeometry& g = links_[link];
  if (!g.convex || link_has_allowed_obstacle_[link]) return false;  // the queries see every obstacle
  const Pose& X_WB = state.X_WB[figure_.links()[link].body];
  auto holds_nearest = [&](const Sphere& s) {
    const Vec3 c_W = transform_point(X_WB, s.center);
    Vec3 q_W;
    if (env_->surface_distance(c_W, s.radius, &q_W) <= s.radius && g.holds(inverse_transform_point(X_WB, q_W)))
      return true;
    // No surface point found held: the centre itself, when the link holds it and it lies inside an obstacle.
    return g.holds(s.center) && env_->inside(c_W);
  };
  for (const Sphere& s : g.cover_B.spheres)
    if (holds_nearest(s)) return true;
  for (const auto& children : g.cover_B.children)
    for (const Sphere& s : children)
      if (holds_nearest(s)) return true;
  return false;
}

bool CollisionWorld::link_pair_certain(const FigureState& state, int a, int b) const {
  const Pose X_BA = relative_pose(state.X_WB[figure_.links()[b].body], state.X_WB[figure_.links()[a].body]);
  return some_point_inside(link_field(b), X_BA, links_[a].probes_B);
}

bool CollisionWorld::body_env_hits(const FigureState& state, const CollisionQuery::BodyCheck& bc, bool fallback) const {
  // Per link, whether a separating plane settled it the last time on this thread: a link that stays near an
  // obstacle without touching it (a track above the floor) tries the planes first next time. Each tier proves
  // what it says, so only the order changes, never the answer.
  thread_local std::vector<uint8_t> apart_last;
  if (apart_last.size() < links_.size()) apart_last.resize(links_.size(), 0);
  const Sphere& bb = body_bound_[bc.body];
  if (clear_by_ball_or_field(*env_, transform_point(state.X_WB[bc.body], bb.center), bb.radius,
                             free_balls(serial_, ball_slots_, pair_count_).balls[static_cast<size_t>(bc.body)]))
    return false;
  for (int l : bc.links) {
    // Tiers: sphere covers; a point certainly inside (a collision, cheap to find); a separating plane; an
    // obstacle's surface point inside the link (a collision; exact point queries); exact.
    // A link the planes settled last time tries them first (its spheres failed then: a track's spheres
    // reach into the floor it runs 1 cm above).
    HullRelation hull = HullRelation::unknown;
    const bool planes_first = apart_last[l] != 0;
    if (planes_first) {
      hull = link_env_hull_relation(state, l);
      if (hull == HullRelation::apart) continue;
      apart_last[l] = 0;
    }
    if (link_env_conservative(state, l)) continue;
    if (fallback && hull != HullRelation::overlap && link_env_certain(state, l)) return true;
    if (!planes_first) hull = link_env_hull_relation(state, l);
    if (hull == HullRelation::apart) {
      apart_last[l] = 1;
      continue;
    }
    if (!fallback || hull == HullRelation::overlap || link_holds_obstacle_point(state, l)) return true;
    fallbacks_.fetch_add(1, std::memory_order_relaxed);
    if (link_env_exact(state, l, nullptr)) return true;
  }
  return false;
}

bool CollisionWorld::run_fast(const FigureState& state, const CollisionQuery& query, bool fallback) const {
  count_check();
  // A body fixed to the world is posed the same in every state: its links are checked against the
  // environment once per query, exactly, on first use; when free, never again.
  const CollisionQuery::FixedBodies& fixed = *query.fixed_bodies_;
  std::call_once(fixed.once, [&] {
    fixed.settled_free.assign(query.env_bodies_.size(), 0);
    for (size_t b = 0; b < query.env_bodies_.size(); ++b)
      if (figure_.bodies()[query.env_bodies_[b].body].parent_joint < 0)
        fixed.settled_free[b] = !body_env_hits(state, query.env_bodies_[b], true);
  });
  auto body_hits = [&](size_t b) {
    return !fixed.settled_free[b] && body_env_hits(state, query.env_bodies_[b], fallback);
  };
  // Neighbouring configurations (a grid's cells, a segment's pieces) mostly collide with the same body: the
  // body that collided last on this thread is tried first. Only the order changes, never the answer.
  thread_local size_t last_hit = 0;
  const size_t bodies = query.env_bodies_.size();
  const size_t first = last_hit < bodies ? last_hit : 0;
  for (size_t k = 0; k < bodies; ++k) {
    const size_t b = (first + k) % bodies;
    if (body_hits(b)) {
      last_hit = b;
      return true;
    }
  }
  // Each body's bound, posed once: a body takes part in several body pairs.
  thread_local std::vector<Vec3> bound_centre_W;
  if (bound_centre_W.size() < body_bound_.size()) bound_centre_W.resize(body_bound_.size());
  for (int b : query.pair_bodies_) bound_centre_W[b] = transform_point(state.X_WB[b], body_bound_[b].center);
  thread_local std::vector<int64_t> near;  // per partner of a group: its bound meets the group link's
  for (const auto& bp : query.body_pairs_) {
    if ((bound_centre_W[bp.moving] - bound_centre_W[bp.other]).squaredNorm() > bp.reach2) continue;
    // In the other body's frame its links' bounds are constants: only the moving links' bounds are posed.
    const Pose X_OM = relative_pose(state.X_WB[bp.other], state.X_WB[bp.moving]);
    const Vec3& other_centre = body_bound_[bp.other].center;
    // Many partner tests to come: one look-up in the other body's own distance field may settle them all.
    const EnvironmentGeometry* other_field = bp.partners >= kFieldLookupPartners ? &body_field(bp.other) : nullptr;
    if (other_field &&
        other_field->clear_of(transform_point(X_OM, body_bound_[bp.moving].center), body_bound_[bp.moving].radius))
      continue;
    for (uint32_t g = bp.first_group; g < bp.first_group + bp.group_count; ++g) {
      const CollisionQuery::LinkGroup& group = query.groups_[g];
      const Vec3 c = transform_point(X_OM, group.centre_M);
      if ((c - other_centre).squaredNorm() > group.to_body2) continue;  // apart from the other body's bound
      const uint32_t padded = (group.count + kLanes - 1) / kLanes * kLanes;
      if (near.size() < padded) near.resize(padded);
      if (!bounds_near(&query.partner_x_[group.first], &query.partner_y_[group.first], &query.partner_z_[group.first],
                       &query.partner_reach2_[group.first], padded, c, near.data()))
        continue;
      for (uint32_t k = 0; k < group.count; ++k) {
        if (!near[k]) continue;  // bounds_apart
        const int b = query.partner_link_[group.first + k];
        if (link_pair_covers_clear(state, group.link, b)) continue;
        if (fallback && (link_pair_certain(state, group.link, b) || link_pair_certain(state, b, group.link))) return true;
        const HullRelation hull = link_pair_hull_relation(state, group.link, b);
        if (hull == HullRelation::apart) continue;
        if (!fallback || hull == HullRelation::overlap) return true;
        fallbacks_.fetch_add(1, std::memory_order_relaxed);
        if (link_pair_exact(state, group.link, b)) return true;
      }
    }
  }
  return false;
}

bool CollisionWorld::in_collision(const FigureState& state, const CollisionQuery& query) const {
  return run_fast(state, query, true);
}

bool CollisionWorld::maybe_in_collision(const FigureState& state, const CollisionQuery& query) const {
  return run_fast(state, query, false);
}

// --- clearance --------------------------------------------------------------------------------------------

DistanceBound CollisionWorld::link_clearance(const FigureState& state, int link, double tolerance_m,
                                             int budget) const {
  return link_clearance_above(state, link, -kInf, tolerance_m, budget);
}

DistanceBound CollisionWorld::link_clearance_above(const FigureState& state, int link, double above_m,
                                                   double tolerance_m, int budget) const {
  const LinkGeometry& g = links_[link];
  if (g.empty() || env_->pieces().empty()) return {kInf, kInf};
  return link_clearance_from(state, link, sphere_lower_bound(state, link), above_m, tolerance_m, budget);
}

DistanceBound CollisionWorld::link_clearance_from(const FigureState& state, int link, double sphere_lower,
                                                  double above_m, double tolerance_m, int budget) const {
  const LinkGeometry& g = links_[link];
  const Pose& X_WB = state.X_WB[figure_.links()[link].body];
  if (sphere_lower <= 0.0) {
    // Clearance counts every obstacle, allowed ones too (as link_clearance_exact does).
    if (link_env_exact(state, link, nullptr, false)) return {sphere_lower - kClearanceSlack_m, 0.0};
    sphere_lower = 0.0;
  }
  // The lower bound returned is the largest of the sphere bound and two that are no larger than the least
  // upper bound found: once that is at most above_m (plus the slack), no refinement can lift it above.
  if (above_m > -kInf && sphere_lower - kClearanceSlack_m > above_m) return {sphere_lower - kClearanceSlack_m, kInf};
  // A convex link among convex pieces: its distance to each is that of its hull, which GJK finds to about
  // 1e-6 m (hull_distance_lower_bound), with the link point that attains it; that point's own distance to the
  // piece bounds it above. Taken when the interval is as narrow as asked; else both bounds start the surface
  // search below.
  double upper = kInf;
  Vec3 witness_link = Vec3::Zero(), witness_obstacle = Vec3::Zero();
  if (g.convex && !g.hull_B.empty()) {
    const DistanceBound b = convex_link_clearance(state, link, sphere_lower);
    if (b.link >= 0) {
      if (b.upper_m - b.lower_m <= tolerance_m || (above_m > -kInf && b.lower_m > above_m)) return b;
      sphere_lower = b.lower_m + kClearanceSlack_m;  // (no less than the sphere bound)
      upper = b.upper_m - kClearanceSlack_m;
      witness_link = b.link_point_W;
      witness_obstacle = b.obstacle_point_W;
    }
  }
  // The link is free, so its distance to the environment is the least distance of its surface.
  struct Node {
    Vec3 v[3];
    double lower;
    bool operator>(const Node& o) const { return lower > o.lower; }
  };
  std::priority_queue<Node, std::vector<Node>, std::greater<Node>> open;
  int evaluations = 0;
  std::vector<EnvironmentGeometry::PieceHit> hits;
  auto evaluate = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 centroid = (a + b + c) / 3.0;
    const double rho = std::max({(a - centroid).norm(), (b - centroid).norm(), (c - centroid).norm()});
    // Pieces beyond `reach` of the centroid cannot come closer than upper over this triangle.
    const double reach = std::isfinite(upper) ? upper + rho : kInf;
    env_->nearby_pieces(centroid, reach, hits);
    ++evaluations;
    double lower = std::isfinite(reach) ? reach - rho : kInf;
    for (const auto& h : hits) {
      const double d = h.inside ? -h.distance_m : h.distance_m;
      if (std::max(0.0, d) < upper) {
        witness_link = centroid;
        witness_obstacle = h.closest_W;
      }
      upper = std::min(upper, std::max(0.0, d));
      double lb = d - rho;
      if (!h.inside && h.distance_m > 0 && env_->pieces()[h.piece].convex) {
        const Vec3 grad = (centroid - h.closest_W) / h.distance_m;  // the convex distance's gradient
        lb = d + std::min({grad.dot(a - centroid), grad.dot(b - centroid), grad.dot(c - centroid)});
      }
      lower = std::min(lower, lb);
    }
    open.push(Node{{a, b, c}, lower});
  };
  for (const auto& m : g.polyhedra_B)
    for (const auto& t : m.triangles) evaluate(X_WB * m.vertices[t[0]], X_WB * m.vertices[t[1]], X_WB * m.vertices[t[2]]);
  auto cannot_exceed = [&] { return upper - kClearanceSlack_m <= above_m; };
  auto found_so_far = [&] {
    const double surface = open.empty() ? upper : std::min(upper, open.top().lower);
    return DistanceBound{std::max(sphere_lower, surface) - kClearanceSlack_m, upper + kClearanceSlack_m, link,
                         witness_link, witness_obstacle};
  };
  if (cannot_exceed()) return found_so_far();
  while (!open.empty() && evaluations + 4 <= budget && open.top().lower < upper - tolerance_m) {
    const Node n = open.top();
    open.pop();
    const Vec3 ab = 0.5 * (n.v[0] + n.v[1]), bc = 0.5 * (n.v[1] + n.v[2]), ca = 0.5 * (n.v[2] + n.v[0]);
    evaluate(n.v[0], ab, ca);
    evaluate(ab, n.v[1], bc);
    evaluate(ca, bc, n.v[2]);
    evaluate(ab, bc, ca);
    if (cannot_exceed()) return found_so_far();
  }
  const double surface_lower = open.empty() ? upper : std::min(upper, open.top().lower);
  // The separating face planes of nearby convex pieces bound it too, and settle what a large link's
  // triangles cannot within the budget (a track along the floor).
  std::vector<Vec3> hull_W;
  const double plane_lower =
      std::isfinite(upper) ? std::min(upper, link_lower_bound(state, link, upper, hits, hull_W).lower_m) : -kInf;
  const double lower = std::max({sphere_lower, surface_lower, plane_lower});
  return {lower - kClearanceSlack_m, upper + kClearanceSlack_m, link, witness_link, witness_obstacle};
}

DistanceBound CollisionWorld::convex_link_clearance(const FigureState& state, int link, double sphere_lower) const {
  const LinkGeometry& g = links_[link];
  const Pose& X_WB = state.X_WB[figure_.links()[link].body];
  // The link's hull vertices' mean lies in the (convex) link: its distance to the obstacles bounds the link's,
  // so only pieces within that of the link's bound can be nearer.
  Vec3 mean_B = Vec3::Zero();
  for (const Vec3& v : g.hull_B) mean_B += v;
  mean_B /= static_cast<double>(g.hull_B.size());
  const Vec3 mean_W = transform_point(X_WB, mean_B);
  Vec3 mean_closest_W = Vec3::Zero();
  const double inner = env_->signed_distance(mean_W, 1e300, &mean_closest_W);
  if (!(inner > 0) || !std::isfinite(inner)) return {};
  thread_local std::vector<EnvironmentGeometry::PieceHit> hits;
  env_->nearby_pieces(transform_point(X_WB, g.bound_B.center), g.bound_B.radius + inner, hits);
  DistanceBound out{kInf, inner, link, mean_W, mean_closest_W};
  thread_local std::vector<Vec3> hull_W;  // posed once: each piece's upper bound looks at every vertex
  hull_W.clear();
  for (const Vec3& v : g.hull_B) hull_W.push_back(transform_point(X_WB, v));
  double lower = kInf;
  for (const auto& h : hits) {
    const ObstaclePiece& piece = env_->pieces()[h.piece];
    if (!piece.convex || h.inside) return {};
    Vec3 at = Vec3::Zero(), normal = Vec3::Zero();
    const double gap = hull_distance_lower_bound(g.hull_B, X_WB, piece.mesh_W.vertices, Pose::Identity(), &at, &normal);
    if (!(gap > 0)) return {};
    lower = std::min(lower, gap);
    // Above: the distance to the piece of the hull vertex least along the gap's direction, and of the mean of
    // all the vertices that lie as low (to 0.1 um): the middle of a face or edge that faces the piece, which
    // its nearest point mostly faces too (a face before an edge, two faces side by side).
    Vec3 support_W = Vec3::Zero();
    int supporting = 0;
    const double least = normal.dot(at);
    for (const Vec3& v_W : hull_W) {
      if (normal.dot(v_W) <= least + 1e-7) {
        support_W += v_W;
        ++supporting;
      }
    }
    for (const Vec3& p : {at, Vec3(support_W / std::max(1, supporting))}) {
      Vec3 closest = Vec3::Zero();
      const double up = env_->piece_signed_distance(h.piece, p, &closest);
      if (up < out.upper_m) {
        out.upper_m = up;
        out.link_point_W = p;
        out.obstacle_point_W = closest;
      }
    }
  }
  lower = std::min(lower, out.upper_m);  // no piece in reach: the link is farther than `inner` from all
  out.lower_m = std::max(sphere_lower, lower) - kClearanceSlack_m;
  out.upper_m += kClearanceSlack_m;
  return out;
}

DistanceBound CollisionWorld::link_lower_bound(const FigureState& state, int l, double cutoff_m,
                                              std::vector<EnvironmentGeometry::PieceHit>& hits,
                                              std::vector<Vec3>& hull_W) const {
  DistanceBound b{cutoff_m, cutoff_m};
  const LinkGeometry& g = links_[l];
  if (g.empty()) return b;
  const Pose& X_WB = state.X_WB[figure_.links()[l].body];
  const Vec3 centre = transform_point(X_WB, g.bound_B.center);
  if (env_->clear_of(centre, g.bound_B.radius + cutoff_m)) return b;
  auto offer = [&](double d, const Vec3& link_point, const Vec3& obstacle_point, bool inside = false) {
    if (d < b.lower_m) {
      b.lower_m = b.upper_m = d;
      b.link = l;
      b.link_point_W = link_point;
      b.obstacle_point_W = obstacle_point;
      b.link_point_inside = inside;
    }
  };
  env_->nearby_pieces(centre, g.bound_B.radius + cutoff_m, hits);
  hull_W.clear();
  for (const Vec3& v : g.hull_B) hull_W.push_back(transform_point(X_WB, v));
  std::vector<int> unresolved;  // pieces neither face planes nor the hull distance bound away from the link
  for (const auto& h : hits) {
    const ObstaclePiece& piece = env_->pieces()[h.piece];
    double best = -kInf;
    Vec3 best_v = Vec3::Zero(), best_n = Vec3::Zero();
    if (piece.convex && !h.inside)
      for (const Eigen::Vector4d& pl : piece.planes) {
        double least = kInf;
        Vec3 at = Vec3::Zero();
        for (const Vec3& v : hull_W) {
          const double s = pl.head<3>().dot(v) - pl[3];
          if (s < least) {
            least = s;
            at = v;
          }
        }
        if (least > best) {
          best = least;
          best_v = at;
          best_n = pl.head<3>();
        }
      }
    if (best > 0) {
      offer(best, best_v, best_v - best * best_n);
      continue;
    }
    // No face plane of the piece separates: the distance between the link's hull and the convex piece.
    Vec3 at = Vec3::Zero(), normal = Vec3::Zero();
    const double gap =
        piece.convex && !h.inside
            ? hull_distance_lower_bound(g.hull_B, X_WB, piece.mesh_W.vertices, Pose::Identity(), &at, &normal)
            : -kInf;
    if (gap > 0) offer(gap, at, at - gap * normal);
    else unresolved.push_back(h.piece);
  }
  if (unresolved.empty()) return b;
  // The sphere cover against the pieces not bounded above (exact point distances, minus the radii); a piece
  // whose bounding box lies beyond the bound so far cannot lower it.
  for (const Sphere& s : g.cover_B.spheres) {
    const Vec3 c = transform_point(X_WB, s.center);
    if (env_->clear_of(c, s.radius + b.lower_m)) continue;
    for (int k : unresolved) {
      const ObstaclePiece& piece = env_->pieces()[k];
      if (box_distance(piece.bounds, c) >= b.lower_m + s.radius) continue;
      Vec3 closest;
      const double d = env_->piece_signed_distance(k, c, &closest);
      offer(d - s.radius, c, closest, d < 0);
    }
  }
  return b;
}

void CollisionWorld::link_clearance_lower_bounds(const FigureState& state, const CollisionQuery& query,
                                                 double cutoff_m, std::vector<DistanceBound>& out) const {
  out.resize(query.env_links_.size());
  std::vector<EnvironmentGeometry::PieceHit> hits;
  std::vector<Vec3> hull_W;
  for (size_t i = 0; i < query.env_links_.size(); ++i)
    out[i] = link_lower_bound(state, query.env_links_[i], cutoff_m, hits, hull_W);
}

double CollisionWorld::sphere_lower_bound(const FigureState& state, int link) const {
  // Every point of the link is in some sphere: dist(link) >= min over spheres of (dist(centre) - radius).
  const Pose& X_WB = state.X_WB[figure_.links()[link].body];
  double lower = kInf;
  for (const Sphere& s : links_[link].cover_B.spheres)
    lower = std::min(lower, env_->signed_distance(transform_point(X_WB, s.center)) - s.radius);
  return lower;
}

DistanceBound CollisionWorld::clearance(const FigureState& state, const CollisionQuery& query, double tolerance_m,
                                        int budget, int* nearest_link) const {
  // Links in order of their sphere bound (then index); a link whose bound is above the best upper bound so far
  // cannot be the nearest, and the lower bounds of those refined already bound the minimum. The sphere bounds
  // (an exact distance query per sphere) are computed as the links come up: each link waits keyed by the
  // distance field's lower bound of its spheres (no greater than the sphere bound), and its sphere bound is
  // computed when that key comes first, then it waits again keyed by it. So the links come out in the same
  // order as if every bound had been computed first, and the links past the break are never computed.
  struct Waiting {
    double key;
    bool exact;  // key is the sphere bound (at equal keys, field keys come out first: they may still drop)
    int link;
    bool operator>(const Waiting& o) const { return std::tie(key, exact, link) > std::tie(o.key, o.exact, o.link); }
  };
  std::priority_queue<Waiting, std::vector<Waiting>, std::greater<Waiting>> waiting;
  for (int l : query.env_links_) {
    if (links_[l].empty()) continue;
    const Pose& X_WB = state.X_WB[figure_.links()[l].body];
    double key = kInf;
    for (const Sphere& s : links_[l].cover_B.spheres)
      key = std::min(key, env_->distance_lower_bound(transform_point(X_WB, s.center)) - s.radius);
    waiting.push({key, false, l});
  }
  DistanceBound out{kInf, kInf};
  if (nearest_link) *nearest_link = -1;
  while (!waiting.empty()) {
    const Waiting next = waiting.top();
    waiting.pop();
    const int l = next.link;
    if (!next.exact) {
      waiting.push({sphere_lower_bound(state, l), true, l});
      continue;
    }
    if (next.key >= out.upper_m) break;
    const DistanceBound b = env_->pieces().empty() ? DistanceBound{kInf, kInf}
                                                   : link_clearance_from(state, l, next.key, -kInf, tolerance_m, budget);
    if (b.upper_m < out.upper_m) {
      if (nearest_link) *nearest_link = l;
      out.link = b.link;
      out.link_point_W = b.link_point_W;
      out.obstacle_point_W = b.obstacle_point_W;
    }
    out.lower_m = std::min(out.lower_m, b.lower_m);
    out.upper_m = std::min(out.upper_m, b.upper_m);
  }
  return out;
}

double CollisionWorld::link_clearance_exact(const FigureState& state, int link) const {
  const LinkGeometry& g = links_[link];
  const auto posed = g.posed(state.X_WB[figure_.links()[link].body]);
  double best = kInf;
  for (const ObstaclePiece& piece : env_->pieces())
    for (size_t k = 0; k < posed.size(); ++k) best = std::min(best, piece.exact().distance(posed[k], g.closed[k]));
  return best;
}

// --- margins ----------------------------------------------------------------------------------------------

bool CollisionWorld::has_geometry(int link) const { return !links_[link].empty(); }
const Sphere& CollisionWorld::link_bound(int link) const { return links_[link].bound_B; }

CollisionWorld::Separation CollisionWorld::link_env_separation(const FigureState& state, int link, double any_m,
                                                                double vertical_m, bool gjk) const {
  const LinkGeometry& g = links_[link];
  const Pose& X_WB = state.X_WB[figure_.links()[link].body];
  thread_local std::vector<EnvironmentGeometry::PieceHit> hits;
  thread_local std::vector<Vec3> hull_W;
  const Vec3 centre_W = transform_point(X_WB, g.bound_B.center);
  const double radius = g.bound_B.radius;
  const double reach = radius + any_m;
  // A non-convex piece in reach has no face planes: settled before collecting the pieces near the link (a
  // large mesh's triangles in reach are many).
  for (int k : nonconvex_pieces_)
    if (box_distance(env_->pieces()[k].bounds, centre_W) <= reach) return Separation::unknown;
  env_->nearby_pieces(centre_W, reach, hits);
  hull_W.clear();
  for (const auto& h : hits) {
    const ObstaclePiece& piece = env_->pieces()[h.piece];
    if (!piece.convex || h.inside) return Separation::unknown;
    bool separated = false;
    for (const Eigen::Vector4d& pl : piece.planes) {
      const Vec3 n = pl.head<3>();
      // Displacement along n: |n_z| times the vertical bound plus |n_xy| times the bound in any direction.
      const double nz = std::abs(n.z());
      const double along = nz * vertical_m + std::sqrt(std::max(0.0, 1.0 - nz * nz)) * any_m;
      const double needed = along + 1e-9;  // every hull vertex farther than this beyond the plane
      // The hull lies in the link's bound: its centre's distance to the plane, less or plus the radius, bounds
      // the vertices' (with room for rounding), so most planes are settled without them.
      const double centre_beyond = n.dot(centre_W) - pl[3];
      if (centre_beyond + radius + kBoundSlack_m <= needed) continue;  // no vertex can be far enough
      if (centre_beyond - radius - kBoundSlack_m > needed) {
        separated = true;
        break;
      }
      if (hull_W.empty())
        for (const Vec3& v : g.hull_B) hull_W.push_back(transform_point(X_WB, v));
      separated = true;
      for (const Vec3& v : hull_W)
        if (!(n.dot(v) - pl[3] > needed)) {
          separated = false;
          break;
        }
      if (separated) break;
    }
    // No face plane of the piece separates (an edge or a face of the link's hull faces it): a plane between
    // the two that GJK finds, with the hull more than the motion in any direction beyond it.
    if (!separated && !gjk) return Separation::unknown;
    if (!separated && !hulls_apart(g.hull_B, X_WB, piece.mesh_W.vertices, Pose::Identity(), any_m))
      return g.convex ? Separation::within : Separation::unknown;  // within of this piece, whatever the others
  }
  return Separation::apart;
}

bool CollisionWorld::collides_throughout(const FigureState& state, const CollisionQuery& query,
                                         const LinkMargins& margins) const {
  count_check();
  // The probes lie within the link's bound: where the field's lower bound at its centre, less its radius, is
  // not below -m, no probe lies deeper than m (one look-up instead of one per probe). Each probe must lie
  // deeper than its own motion, at least the motion of the body's origin (point_m at reach 0).
  for (const CollisionQuery::BodyCheck& bc : query.env_bodies_) {
    const Pose& X_WB = state.X_WB[bc.body];
    for (int l : bc.links) {
      const LinkGeometry& g = links_[l];
      if (link_has_allowed_obstacle_[l]) continue;  // the field holds every obstacle
      const double m = margins.point_m(l, 0.0);
      if (env_->distance_lower_bound(transform_point(X_WB, g.bound_B.center)) - g.bound_B.radius + m >= 0) continue;
      // Each point deeper than its own motion (points near the body's origin move less).
      if (some_point_deeper(*env_, X_WB, g.deep_probes_B, [&](const Vec3& p) { return margins.point_m(l, p.norm()); }))
        return true;
    }
  }
  for (auto [a, b] : query.self_pairs_) {
    if (links_[a].empty() || links_[b].empty() || bounds_apart(state, a, b)) continue;
    for (int k = 0; k < 2; ++k) {  // a's points in b, then b's in a
      const int inner = k == 0 ? a : b, outer = k == 0 ? b : a;
      const double m = margins.pair_point_m(inner, outer, 0.0);
      const LinkGeometry& g = links_[inner];
      const Pose X_OI = relative_pose(state.X_WB[figure_.links()[outer].body], state.X_WB[figure_.links()[inner].body]);
      const EnvironmentGeometry& field = link_field(outer);
      if (field.distance_lower_bound(transform_point(X_OI, g.bound_B.center)) - g.bound_B.radius + m >= 0) continue;
      if (some_point_deeper(field, X_OI, g.deep_probes_B,
                            [&](const Vec3& p) { return margins.pair_point_m(inner, outer, p.norm()); }))
        return true;
    }
  }
  return false;
}

bool CollisionWorld::clear_by(const FigureState& state, const CollisionQuery& query, const LinkMargins& margins,
                              bool refine) const {
  const std::vector<double>& margin_m = margins.any_m;
  count_check();
  for (int l : query.env_links_) {
    const LinkGeometry& g = links_[l];
    if (g.empty()) continue;
    const double m = margin_m[l];
    if (m == 0.0) {  // a link that does not move: the collision test decides (exact answers)
      if (link_env_conservative(state, l)) continue;
      if (link_env_certain(state, l) || link_env_exact(state, l, nullptr, false)) return false;
      continue;
    }
    const Pose& X_WB = state.X_WB[figure_.links()[l].body];
    if (env_->clear_of(transform_point(X_WB, g.bound_B.center), g.bound_B.radius + m)) continue;
    // Each sphere grown by how far the link's points in it may move (points near the body's origin move less).
    const bool spheres_clear = cover_clear(g.cover_B, [&](const Sphere& s) {
      const Vec3 c = transform_point(X_WB, s.center);
      const double r = s.radius + margins.point_m(l, s.center.norm() + s.radius);
      return env_->clear_of(c, r) || env_->ball_free(c, r);
    });
    if (spheres_clear) continue;
    // GJK's planes only where the refinement would come next: for the cheaper tiers alone (the cell search's
    // blocks, segment_free) they cost more than they settle (shipped two_apertures with lazy cells, 27 against
    // 33 ms).
    const Separation separation = link_env_separation(state, l, m, std::min(m, margins.vertical_m[l]), refine);
    if (separation == Separation::apart) continue;
    // Refine only as far as needed to decide "farther than m", and only where the hulls could not decide it (a
    // convex link within m of a convex piece is no farther from it: MotionBenchMaker easy 0029's certificate
    // refined 245 times, 6.4 ms, and never proved more).
    if (!refine || separation == Separation::within ||
        !(link_clearance_above(state, l, m, std::max(1e-4, 0.05 * m), 400).lower_m > m))
      return false;
  }
  // Each pair link's bound centre, posed once: a link takes part in many pairs (Baxter: 561 pairs, 42 links).
  thread_local std::vector<Vec3> bound_centre_W;
  if (bound_centre_W.size() < links_.size()) bound_centre_W.resize(links_.size());
  for (int l : query.pair_links_)
    bound_centre_W[l] = transform_point(state.X_WB[figure_.links()[l].body], links_[l].bound_B.center);
  for (auto [a, b] : query.self_pairs_) {
    const LinkGeometry &ga = links_[a], &gb = links_[b];
    if (ga.empty() || gb.empty()) continue;
    // The bounds apart by more than any_m[a] + any_m[b] (>= pair_m) settle the pair before pair_m is looked up.
    const double d2 = (bound_centre_W[a] - bound_centre_W[b]).squaredNorm();
    const double radii = ga.bound_B.radius + gb.bound_B.radius;
    const double loose = radii + margin_m[a] + margin_m[b];
    if (d2 > loose * loose) continue;
    const double m = margins.pair_m(a, b);
    if (m == 0.0) {
      if (link_pair_conservative(state, a, b)) continue;
      if (link_pair_certain(state, a, b) || link_pair_certain(state, b, a) || link_pair_exact(state, a, b)) return false;
      continue;
    }
    const Pose& X_WA = state.X_WB[figure_.links()[a].body];
    const Pose& X_WBb = state.X_WB[figure_.links()[b].body];
    const double reach = radii + m;
    if (d2 > reach * reach) continue;
    const bool a_small = ga.bound_B.radius <= gb.bound_B.radius;
    const LinkGeometry& small_g = a_small ? ga : gb;
    const Pose X_LS = relative_pose(a_small ? X_WBb : X_WA, a_small ? X_WA : X_WBb);
    const EnvironmentGeometry& field = link_field(a_small ? b : a);
    const int small = a_small ? a : b, large = a_small ? b : a;
    const bool clear = cover_clear(small_g.cover_B, [&](const Sphere& s) {
      const Vec3 c = transform_point(X_LS, s.center);
      const double r = s.radius + margins.pair_point_m(small, large, s.center.norm() + s.radius);
      return field.clear_of(c, r) || field.ball_free(c, r);
    });
    if (clear) continue;
    // Refined: the two hulls (which hold the links) farther apart than the pair moves. Links nearer each
    // other than their covers' spheres reach past them (a gripper beside the torso) are proven so.
    if (!refine || !(hull_distance_lower_bound(ga.hull_B, X_WA, gb.hull_B, X_WBb) > m)) return false;
  }
  return true;
}

std::string CollisionWorld::describe(const Contact& c) const {
  const std::string a = figure_.links()[c.link_a].name;
  if (c.obstacle >= 0) return a + " - obstacle '" + environment_.obstacles[c.obstacle].id + "'";
  return a + " - " + figure_.links()[c.link_b].name;
}

}  // namespace anthroplan
