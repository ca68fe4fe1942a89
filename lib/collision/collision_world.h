#pragma once
/// The collision world: a figure's links against the environment and against each other.
///
/// Two ways to ask, with identical answers:
///  - exact: CGAL on the links' and obstacles' circumscribing polyhedra (spheres and cylinders are slightly
///    enlarged, so "free" holds for the real shapes too);
///  - fast: conservative sphere covers against an Embree-built distance field of the environment (and, for
///    link pairs, against a distance field of the other link in its own frame), then exact Embree point
///    distances; then points certainly inside (a collision), a plane separating the convex hulls (free),
///    or, for convex shapes, a proven overlap of the hulls or an obstacle's surface point inside the link (a
///    collision); and the exact CGAL test only where those could not decide. It never says free where the
///    exact test says collision, and the fallback makes it agree with the exact test everywhere (but for
///    overlaps thinner than 1 nm). Each thread remembers, per world, the balls its field look-ups proved free,
///    so that the next check of a sphere that has moved little needs none (collision_world.cpp, FreeBalls).
#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "collision/environment.h"
#include "collision/environment_geometry.h"
#include "collision/hull_separation.h"
#include "collision/sphere_cover.h"
#include "model/kinematics.h"

namespace anthroplan {

struct CollisionSettings {
  DistanceFieldSettings field;
};

/// Which checks one query makes: links against the environment, and link pairs against each other.
/// Built by CollisionWorld (it precomputes the body-level structure the fast path walks).
class CollisionQuery {
 public:
  const std::vector<int>& environment_links() const { return env_links_; }
  const std::vector<std::pair<int, int>>& self_pairs() const { return self_pairs_; }

 private:
  friend class CollisionWorld;
  std::vector<int> env_links_;
  std::vector<std::pair<int, int>> self_pairs_;
  struct BodyCheck { int body; std::vector<int> links; };        // links of one body checked against the world
  std::vector<BodyCheck> env_bodies_;
  /// Per env_bodies_ entry, whether it is a body fixed to the world that the first check found free (it is
  /// posed the same in every state); shared by the query's copies.
  struct FixedBodies {
    mutable std::once_flag once;
    mutable std::vector<char> settled_free;
  };
  std::shared_ptr<const FixedBodies> fixed_bodies_ = std::make_shared<const FixedBodies>();
  /// The self pairs between two bodies, walked in the frame of the `other` body (the one with the larger
  /// bound), where its links' bounds are constants: per link of the `moving` body (a group), its bound in the
  /// moving body's frame and its partners' bounds as a structure of arrays (so that the tests vectorize).
  /// Squared distances: reach2 is (r_moving + r_other)^2 of the two body bounds, to_body2 that of the group's
  /// link bound and the other body's bound, partner_reach2 that of the two link bounds.
  struct LinkGroup {
    int link;
    Vec3 centre_M;
    double to_body2;
    uint32_t first, count;  // its partners: partner_*_[first, first + count)
  };
  struct BodyPair {
    int moving, other;
    double reach2;
    uint32_t first_group, group_count;  // groups_[first_group, first_group + group_count)
    uint32_t partners;                  // over its groups
  };
  std::vector<BodyPair> body_pairs_;
  std::vector<LinkGroup> groups_;
  std::vector<double> partner_x_, partner_y_, partner_z_, partner_reach2_;  // other body's frame
  std::vector<int> partner_link_;
  std::vector<int> pair_bodies_;  // the bodies of body_pairs_, ascending, each once
  std::vector<int> pair_links_;   // the links of self_pairs_ with geometry, ascending, each once
};

/// One colliding pair: a link and an obstacle (link_b = -1), or two links (obstacle = -1).
struct Contact {
  int link_a = -1;
  int link_b = -1;
  int obstacle = -1;
};

/// How far each link (by index) may move: at most any_m in any direction, and at most vertical_m along the
/// world's vertical (vertical_m <= any_m). Metres.
struct LinkMargins {
  std::vector<double> any_m, vertical_m;
  /// How far the points of links a and b may move relative to each other (m): the joints above both move
  /// them alike, so only the joints below their common ancestor count. At most any_m[a] + any_m[b].
  double pair_m(int a, int b) const {
    if (!chain_offset) return any_m[a] + any_m[b];
    const size_t shared = shared_terms(a, b);
    return std::min(any_m[a] + any_m[b],
                    below_m[(*chain_offset)[a] + shared] + below_m[(*chain_offset)[b] + shared]);
  }
  /// How far the points of link `link` within `reach_m` of its body's origin (body frame) may move: the
  /// motion bound's terms with that reach in place of the link's whole (MotionBound). At most any_m[link].
  double point_m(int link, double reach_m) const {
    if (!chain_offset) return any_m[link];
    const size_t k = (*chain_offset)[link];
    return std::min(any_m[link], below_turn[k] * reach_m + below_shift_m[k]);
  }
  /// pair_m for the points of link a within `reach_m` of its body's origin against every point of link b.
  double pair_point_m(int a, int b, double reach_m) const {
    if (!chain_offset) return any_m[a] + any_m[b];
    const size_t shared = shared_terms(a, b);
    const size_t ka = (*chain_offset)[a] + shared;
    return std::min({pair_m(a, b), point_m(a, reach_m) + any_m[b],
                     below_turn[ka] * reach_m + below_shift_m[ka] + below_m[(*chain_offset)[b] + shared]});
  }
  /// Set by MotionBound::link_margins: per link, over the moving joints of its chain (root first), the motion
  /// its joints from the k-th on give it, at below_m[chain_offset[link] + k]; that bound for points within a
  /// reach r of the body's origin is below_turn[...] * r + below_shift_m[...] (the joints' turns, rad, and what
  /// the chain's lengths and prismatic joints add, m). And per link pair (a * links + b) how many leading
  /// joints of their chains they share. Without them pair_m is any_m[a] + any_m[b], point_m any_m.
  std::vector<double> below_m, below_turn, below_shift_m;
  const std::vector<size_t>* chain_offset = nullptr;
  const std::vector<uint8_t>* chain_shared = nullptr;

 private:
  size_t shared_terms(int a, int b) const {
    return (*chain_shared)[static_cast<size_t>(a) * any_m.size() + static_cast<size_t>(b)];
  }
};

/// An interval (m) that holds the exact distance.
struct DistanceBound {
  double lower_m = 0.0;
  double upper_m = 0.0;
  /// Where the upper bound is attained (when finite and the link is free): a point on the link's surface
  /// and the nearest obstacle point to it, world frame; and that link. For distance gradients.
  int link = -1;
  Vec3 link_point_W = Vec3::Zero();
  Vec3 obstacle_point_W = Vec3::Zero();
  /// link_point_W lies inside the obstacle: the bound grows as it moves towards obstacle_point_W (else as it
  /// moves away from it).
  bool link_point_inside = false;
};

class CollisionWorld {
 public:
  /// @pre `figure` outlives the world. Obstacles and figure links named together in `allowed` are skipped.
  CollisionWorld(const Figure& figure, const Environment& environment, const AllowedCollisions& allowed = {},
                 const CollisionSettings& settings = {});
  ~CollisionWorld();

  const Figure& figure() const { return figure_; }
  const Environment& environment() const { return environment_; }
  const EnvironmentGeometry& environment_geometry() const { return *env_; }

  /// Every link with geometry against the environment and every enabled self-collision pair: pairs the
  /// figure enables (figure.h) and the scene's allowed collision matrix does not allow.
  const CollisionQuery& full_query() const { return full_; }
  /// A query over chosen links against the environment and chosen link pairs (each must be enabled).
  CollisionQuery make_query(std::vector<int> environment_links, std::vector<std::pair<int, int>> self_pairs) const;

  /// Exact answer. With `contacts`, lists every colliding pair; without, stops at the first.
  /// @pre forward_kinematics(figure(), q, state) was called.
  bool in_collision_exact(const FigureState& state, const CollisionQuery& query,
                          std::vector<Contact>* contacts = nullptr) const;
  /// Fast answer, equal to the exact one.
  bool in_collision(const FigureState& state, const CollisionQuery& query) const;
  /// The conservative tiers alone, without the exact fallback: false means certainly free; true means
  /// "could not prove free" (for measuring the tiers; planners use in_collision).
  bool maybe_in_collision(const FigureState& state, const CollisionQuery& query) const;

  /// Distance between link `link` and the environment (every obstacle, allowed ones too), as an interval
  /// holding the exact value. Branch and
  /// bound over the link's surface triangles: a triangle's lower bound is the distance from its centroid to
  /// each nearby convex obstacle piece plus the least change of that (convex) distance over the triangle's
  /// vertices (centroid distance minus circumradius for non-convex pieces); its centroid gives an upper
  /// bound. Triangles are split until the interval is narrower than `tolerance_m` or `budget` point queries
  /// are spent; the width returned is the error bound of this answer. Collision: upper 0 and lower <= 0.
  DistanceBound link_clearance(const FigureState& state, int link, double tolerance_m = 5e-4,
                               int budget = 4000) const;
  /// link_clearance, refined only as far as it takes to tell whether its lower bound exceeds `above_m`: it
  /// stops once the upper bound shows it cannot (the bound returned then is the one found so far, its lower
  /// end below above_m), and once the sphere cover shows it does. `(link_clearance(...).lower_m > above_m)`
  /// and `(link_clearance_above(..., above_m).lower_m > above_m)` agree for every state.
  DistanceBound link_clearance_above(const FigureState& state, int link, double above_m, double tolerance_m,
                                     int budget) const;
  /// The distance between the query's environment links and the environment, as an interval holding the
  /// exact value (the smallest link_clearance; links that cannot be the nearest are not refined).
  /// With `nearest_link`, also the link with the smallest upper bound (-1 when none).
  DistanceBound clearance(const FigureState& state, const CollisionQuery& query, double tolerance_m = 5e-4,
                          int budget = 4000, int* nearest_link = nullptr) const;
  /// Per environment link of the query (in its order), a lower bound of its clearance that is smooth almost
  /// everywhere, with its witness (a point of the link and the obstacle point it is measured to), for
  /// optimization. Per obstacle piece within `cutoff_m`: for a convex piece, the best separating face plane
  /// (the least signed distance of the link's hull vertices to it, exact when the nearest features are
  /// that face and a vertex); for any other piece, or where that is not positive, the sphere cover (exact
  /// point distances from the spheres' centres, minus their radii). `cutoff_m` (link -1) when nothing is nearer.
  void link_clearance_lower_bounds(const FigureState& state, const CollisionQuery& query, double cutoff_m,
                                   std::vector<DistanceBound>& out) const;
  /// The sphere-cover lower bound of a link's distance to the environment (exact point distances). O(spheres).
  double sphere_lower_bound(const FigureState& state, int link) const;
  /// The exact distance (CGAL, every vertex-triangle and edge-edge pair) between a link and the environment.
  double link_clearance_exact(const FigureState& state, int link) const;

  /// True when every environment link of the query stays free of the environment (every obstacle, allowed
  /// ones too) while each of its points moves by at most its margin, and every self pair (a, b) while both
  /// do. Conservative: false means "could not prove it". Tiers: sphere covers grown by the margin against the
  /// distance fields; then, per convex obstacle piece near the link, a face plane that the link's hull
  /// vertices stay outside of (the displacement along the plane's normal bounded by both margins); then,
  /// with `refine`, the clearance bound. Pairs by their covers only. A link with margin 0 does not move: the
  /// collision test decides it.
  bool clear_by(const FigureState& state, const CollisionQuery& query, const LinkMargins& margins,
                bool refine = true) const;

  /// True when the query certainly collides while each link's points move by at most their margins (and
  /// each self pair's relative to each other by pair_m): some point of an environment link's solid lies
  /// deeper inside an obstacle than its margin, by the distance field's upper bound (the signed distance is
  /// 1-Lipschitz), or a point of a pair's link deeper inside the other link than the pair's margin. So the
  /// exact test says collision wherever the links are within their margins. Conservative: false means "could
  /// not prove it". Points tried: the link's probes (vertices and centroids) and the centres of the cover
  /// spheres a convex link holds. O(links x points), no exact queries.
  bool collides_throughout(const FigureState& state, const CollisionQuery& query, const LinkMargins& margins) const;

  /// Whether a link has collision geometry, and the sphere (body frame) that holds its polyhedra.
  bool has_geometry(int link) const;
  const Sphere& link_bound(int link) const;

  /// Human-readable pair: "left_hand - obstacle 'Shelf'", "left_hand - right_hand".
  std::string describe(const Contact& contact) const;

  /// Number of configuration checks made (all kinds) since construction, and how many needed the exact
  /// fallback on the fast path.
  uint64_t checks() const { return checks_.load(std::memory_order_relaxed); }
  /// Checks made on the calling thread, by every world: what one piece of work cost, for work done on two
  /// threads that must count only what one thread would have done (path_certificate.cpp).
  static uint64_t thread_checks();
  /// Takes `n` checks back from checks(): work done ahead on another thread and discarded.
  void discount_checks(uint64_t n) const { checks_.fetch_sub(n, std::memory_order_relaxed); }
  uint64_t exact_fallbacks() const { return fallbacks_.load(std::memory_order_relaxed); }

  /// Sets up now what the fast path otherwise sets up on first use (the distance fields of the environment,
  /// of every link and of the bodies the full query's self-collision walk looks up; their bricks are still
  /// computed where first queried). Optional.
  void prepare() const;

  /// The sphere cover of a link in its body's frame (for tests and pictures).
  const std::vector<Sphere>& link_spheres(int link) const;

 private:
  struct LinkGeometry;
  struct LinkField;
  /// A link's collision shapes in its body frame, as its own fields take them, and per shape whether the
  /// polyhedron the field builds of it is convex (known from construction).
  void append_body_frame_shapes(int link, std::vector<PlacedShape>& out, std::vector<char>& convex) const;
  /// The signed distance field of a link's own polyhedra, in its body frame (built on first use).
  const EnvironmentGeometry& link_field(int link) const;
  /// The same for all links of a body.
  const EnvironmentGeometry& body_field(int body) const;
  /// link_clearance_above with the link's sphere bound (sphere_lower_bound) already computed. @pre the link
  /// has geometry and the environment obstacles.
  DistanceBound link_clearance_from(const FigureState& state, int link, double sphere_lower, double above_m,
                                    double tolerance_m, int budget) const;
  /// link_clearance_above's answer for a convex link whose obstacle pieces within reach are all convex: the
  /// least GJK distance of its hull to them below, a link point's distance to the nearest above (both with the
  /// clearance slack), and that point with its obstacle point; link -1 where it does not apply (a non-convex or
  /// containing piece in reach, a link that meets one). `sphere_lower`: a lower bound already known.
  DistanceBound convex_link_clearance(const FigureState& state, int link, double sphere_lower) const;
  /// link_clearance_lower_bounds for one link (hits and hull_W: scratch).
  DistanceBound link_lower_bound(const FigureState& state, int link, double cutoff_m,
                                 std::vector<EnvironmentGeometry::PieceHit>& hits, std::vector<Vec3>& hull_W) const;
  bool link_env_exact(const FigureState& state, int link, std::vector<Contact>* contacts,
                      bool respect_allowed = true) const;
  bool link_pair_exact(const FigureState& state, int a, int b) const;
  /// The two links' bounding spheres are apart.
  bool bounds_apart(const FigureState& state, int a, int b) const;
  bool link_env_conservative(const FigureState& state, int link) const;
  /// How the link's hull lies against the obstacle pieces within reach while its points move by the margins
  /// (any_m in any direction, vertical_m of it vertically). `apart`: every piece is convex, and a face plane of
  /// it, or a plane that GJK finds between it and the hull (collision/hull_separation.h), has the hull more than
  /// the motion beyond it. `within`: the link is convex, no non-convex piece is within reach, and for some convex
  /// piece neither plane is found: the link lies within any_m of it (within GJK's resolution), so no
  /// refinement of the clearance can show it farther. `unknown`: otherwise (a non-convex link or piece, a
  /// centre inside a piece).
  enum class Separation { apart, within, unknown };
  /// Without `gjk`, only the face planes are tried (`apart` or `unknown`).
  Separation link_env_separation(const FigureState& state, int link, double any_m, double vertical_m,
                                 bool gjk) const;
  bool link_pair_conservative(const FigureState& state, int a, int b) const;
  /// link_pair_conservative's test after the bounds: the smaller link's sphere cover against the larger's field.
  bool link_pair_covers_clear(const FigureState& state, int a, int b) const;
  /// The two links' convex hulls (collision/hull_separation.h): apart (a plane separates them), overlap
  /// (only when both links are convex: a collision), or unknown.
  HullRelation link_pair_hull_relation(const FigureState& state, int a, int b) const;
  /// The link's convex hull against every obstacle piece within its bounding sphere (but those the scene
  /// allows it to touch): apart when each is convex and separated from it by a plane; overlap when the link
  /// and some convex piece certainly share a point; else unknown.
  HullRelation link_env_hull_relation(const FigureState& state, int link) const;
  bool run_fast(const FigureState& state, const CollisionQuery& query, bool fallback) const;
  /// True when a link of the body check collides with the environment (without `fallback`: may collide).
  bool body_env_hits(const FigureState& state, const CollisionQuery::BodyCheck& bc, bool fallback) const;
  /// True when a point of the link is certainly inside an obstacle (so the exact test would say collision).
  bool link_env_certain(const FigureState& state, int link) const;
  /// True when the link is convex and holds a point of an obstacle's surface (so the exact test would say
  /// collision): the surface point nearest to a cover sphere's centre, searched within the sphere, or the
  /// centre itself when it lies inside an obstacle. Finds the contacts of a link with a curved obstacle that
  /// holds none of the link's own points; O(spheres) exact point queries.
  bool link_holds_obstacle_point(const FigureState& state, int link) const;
  /// True when a point of link a is certainly inside link b.
  bool link_pair_certain(const FigureState& state, int a, int b) const;

  const Figure& figure_;
  Environment environment_;
  AllowedCollisions allowed_;
  std::unique_ptr<EnvironmentGeometry> env_;
  std::vector<LinkGeometry> links_;          // per figure link (empty geometry for links without shapes)
  std::unique_ptr<LinkField[]> link_fields_; // per figure link
  std::unique_ptr<LinkField[]> body_fields_; // per body
  std::vector<int> body_single_link_;         // per body: its one link with geometry (its field serves), or -1
  std::vector<Sphere> body_bound_;           // per body, in the body frame, over its links' covers
  std::vector<int> nonconvex_pieces_;        // the environment pieces that are not convex, ascending
  std::vector<std::vector<char>> link_obstacle_allowed_;  // per link, per obstacle
  std::vector<char> link_has_allowed_obstacle_;
  CollisionQuery full_;
  uint64_t serial_ = 0;               // this world's number among those built in the process (free-ball caches)
  size_t ball_slots_ = 0;             // environment free-ball slots: per body bound, then per link cover sphere
  std::vector<size_t> sphere_slot_;   // per link: the slot of its first cover sphere
  std::vector<size_t> pair_index_;    // per link pair a < b (a * links + b) that the figure checks: its number
  size_t pair_count_ = 0;
  mutable std::atomic<uint64_t> checks_{0};
  void count_check() const;  ///< one more in checks() and in thread_checks()
  mutable std::atomic<uint64_t> fallbacks_{0};
};

}  // namespace anthroplan
