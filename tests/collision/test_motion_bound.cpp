// The motion bound, clearance by margins, and the path certificate, against the exact backend.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>

#include "collision/motion_bound.h"
#include "collision/path_certificate.h"
#include "collision_fixtures.h"
#include "geometry/shape.h"
#include "model/urdf_loader.h"
#include "scene/problem.h"

namespace anthroplan {
namespace {

/// World-frame vertices of every collision polyhedron of a link.
std::vector<Vec3> link_points(const Figure& f, const FigureState& s, int link) {
  std::vector<Vec3> out;
  const Pose X_WL = link_pose(f, s, link);
  for (const PlacedShape& ps : f.links()[link].collision)
    for (const Vec3& v : circumscribing_polyhedron(ps.shape).vertices) out.push_back(X_WL * (ps.X_FS * v));
  return out;
}

/// The same vertices' distances from the origin of the link's body frame (as LinkMargins::point_m takes them).
std::vector<double> link_point_reaches(const Figure& f, int link) {
  std::vector<double> out;
  const Link& L = f.links()[link];
  for (const PlacedShape& ps : L.collision)
    for (const Vec3& v : circumscribing_polyhedron(ps.shape).vertices) out.push_back((L.X_BL * (ps.X_FS * v)).norm());
  return out;
}

std::shared_ptr<const Figure> our_figure(const std::string& name, BaseSpec::Type base) {
  FigureSource fs;
  fs.urdf_path = test::kData + "/figures/" + name + ".urdf";
  fs.base.type = base;
  fs.base.x_lo = -2; fs.base.x_hi = 2; fs.base.y_lo = -2; fs.base.y_hi = 2;
  if (base == BaseSpec::Type::planar_z) { fs.base.z_lo = -0.3; fs.base.z_hi = 0.1; }
  return std::make_shared<const Figure>(load_figure(fs));
}

/// Along random segments (short and long) of `figure`, no vertex of any link's collision polyhedra moves
/// farther than its link's margin, in any direction or vertically. Returns the number of vertex positions checked.
int expect_no_point_outruns_its_margin(const std::shared_ptr<const Figure>& figure, uint64_t seed, int trials) {
  const CollisionWorld world(*figure, Environment{});
  const MotionBound bound(world);
  Rng rng(seed);
  FigureState sa, ss;
  LinkMargins margins;
  int checked = 0, tighter = 0;
  std::vector<std::vector<double>> reach(figure->links().size());
  for (size_t l = 0; l < reach.size(); ++l) reach[l] = link_point_reaches(*figure, static_cast<int>(l));
  for (int trial = 0; trial < trials; ++trial) {
    const Eigen::VectorXd a = figure->random_configuration(rng);
    Eigen::VectorXd b = figure->random_configuration(rng);
    const double scale = trial % 2 ? 0.05 : 1.0;  // short and long segments
    b = a + scale * (b - a);
    bound.link_margins((b - a).cwiseAbs(), margins);
    forward_kinematics(*figure, a, sa);
    for (int k = 1; k <= 8; ++k) {
      forward_kinematics(*figure, a + (b - a) * (k / 8.0), ss);
      for (size_t l = 0; l < figure->links().size(); ++l) {
        const auto pa = link_points(*figure, sa, static_cast<int>(l));
        const auto ps = link_points(*figure, ss, static_cast<int>(l));
        for (size_t v = 0; v < pa.size(); ++v, ++checked) {
          EXPECT_LE((ps[v] - pa[v]).norm(), margins.any_m[l] + 1e-12) << figure->links()[l].name;
          EXPECT_LE(std::abs(ps[v].z() - pa[v].z()), margins.vertical_m[l] + 1e-12) << figure->links()[l].name;
          // Each vertex within its own reach's bound, which is never looser than the link's.
          const double own = margins.point_m(static_cast<int>(l), reach[l][v]);
          EXPECT_LE(own, margins.any_m[l]);
          EXPECT_LE((ps[v] - pa[v]).norm(), own + 1e-12) << figure->links()[l].name << " vertex " << v;
          tighter += k == 1 && own < margins.any_m[l] - 1e-9;
          if (::testing::Test::HasFailure()) return checked;
        }
      }
    }
  }
  EXPECT_GT(tighter, checked / 100) << "the vertices near their body's origin get a smaller bound";
  return checked;
}

TEST(MotionBound, NoPointMovesFartherThanItsMarginAlongRandomSegments) {
  for (const auto& [name, base] : {std::pair{"human", BaseSpec::Type::planar_z}, std::pair{"bomb_robot", BaseSpec::Type::planar}}) {
    SCOPED_TRACE(name);
    EXPECT_GT(expect_no_point_outruns_its_margin(our_figure(name, base), 7, 200), 10000);
  }
}

TEST(MotionBound, AMimicFingerReachesAsFarAsItsLeaderTakesIt) {
  // The follower finger mimics the leader at twice its value: it slides out to 0.08 m, beyond its own limits
  // (0 to 0.04 m, which kinematics does not apply to a mimic joint). The wrist's reach to it must count 0.08.
  const char* urdf = R"(<?xml version="1.0"?>
<robot name="gripper">
  <link name="base"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="palm"><collision><origin xyz="0.05 0 0"/><geometry><box size="0.1 0.04 0.04"/></geometry></collision></link>
  <link name="finger"><collision><geometry><box size="0.01 0.01 0.01"/></geometry></collision></link>
  <link name="follower"><collision><geometry><box size="0.01 0.01 0.01"/></geometry></collision></link>
  <joint name="wrist" type="revolute"><parent link="base"/><child link="palm"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="slide" type="prismatic"><parent link="palm"/><child link="finger"/><origin xyz="0.1 0 0"/><axis xyz="1 0 0"/><limit lower="0" upper="0.04" effort="1" velocity="1"/></joint>
  <joint name="slide_mimic" type="prismatic"><parent link="palm"/><child link="follower"/><origin xyz="0.1 0.02 0"/><axis xyz="1 0 0"/><limit lower="0" upper="0.04" effort="1" velocity="1"/><mimic joint="slide" multiplier="2" offset="0"/></joint>
</robot>
)";
  test::TempDir dir;
  FigureSource fs;
  fs.urdf_path = dir.file("gripper.urdf", urdf);
  const auto figure = std::make_shared<const Figure>(load_figure(fs));
  ASSERT_EQ(figure->dof_count(), 2);
  EXPECT_GT(expect_no_point_outruns_its_margin(figure, 11, 400), 10000);
  // Directly: the wrist turning by 0.2 rad with the fingers out moves the follower's far corner by at least
  // 2 sin(0.1) * |its distance from the wrist axis| > 2 sin(0.1) * 0.185 m.
  const CollisionWorld world(*figure, Environment{});
  const MotionBound bound(world);
  LinkMargins margins;
  Eigen::VectorXd dq(2);
  dq << 0.2, 0.0;
  bound.link_margins(dq, margins);
  EXPECT_GT(margins.any_m[figure->find_link("follower")], 2 * std::sin(0.1) * 0.185);
}

TEST(MotionBound, NoPairOfPointsOnTwoLinksComesNearerThanTheirPairMarginAllows) {
  // clear_by grows one link's spheres by pair_m against the other link: sound when the distance between a
  // point of one and a point of the other changes by at most pair_m along the segment.
  for (const auto& [name, base] : {std::pair{"human", BaseSpec::Type::planar_z}, std::pair{"bomb_robot", BaseSpec::Type::planar}}) {
    SCOPED_TRACE(name);
    const auto figure = our_figure(name, base);
    const CollisionWorld world(*figure, Environment{});
    const MotionBound bound(world);
    const int links = static_cast<int>(figure->links().size());
    Rng rng(11);
    FigureState sa, ss;
    LinkMargins margins;
    int checked = 0, tighter = 0;
    for (int trial = 0; trial < 60; ++trial) {
      const Eigen::VectorXd a = figure->random_configuration(rng);
      Eigen::VectorXd b = figure->random_configuration(rng);
      b = a + (trial % 2 ? 0.05 : 1.0) * (b - a);
      bound.link_margins((b - a).cwiseAbs(), margins);
      forward_kinematics(*figure, a, sa);
        std::vector<std::vector<Vec3>> pa(links);
      for (int l = 0; l < links; ++l) pa[l] = link_points(*figure, sa, l);
      std::vector<std::vector<double>> reach(links);
      for (int l = 0; l < links; ++l) reach[l] = link_point_reaches(*figure, l);
      for (int k = 1; k <= 4; ++k) {
        forward_kinematics(*figure, a + (b - a) * (k / 4.0), ss);
        for (int la = 0; la < links; ++la) {
          const auto pa_s = link_points(*figure, ss, la);
          for (int lb = la + 1; lb < links; ++lb) {
            if (pa[la].empty() || pa[lb].empty()) continue;
            const double m = margins.pair_m(la, lb);
            ASSERT_LE(m, margins.any_m[la] + margins.any_m[lb]);
            if (k == 1 && m < margins.any_m[la] + margins.any_m[lb] - 1e-9) ++tighter;
            const auto pb_s = link_points(*figure, ss, lb);
            // A few vertices of each: every pair of them keeps its distance within m.
            for (size_t u = 0; u < pa[la].size(); u += 1 + pa[la].size() / 4)
              for (size_t v = 0; v < pa[lb].size(); v += 1 + pa[lb].size() / 4, ++checked) {
                const double change = std::abs((pa_s[u] - pb_s[v]).norm() - (pa[la][u] - pa[lb][v]).norm());
                ASSERT_LE(change, m + 1e-12) << figure->links()[la].name << " - " << figure->links()[lb].name;
                // A vertex of one link against any point of the other: within the bound for the vertex's reach,
                // taken from either side.
                const double own_a = margins.pair_point_m(la, lb, reach[la][u]);
                const double own_b = margins.pair_point_m(lb, la, reach[lb][v]);
                ASSERT_LE(std::max(own_a, own_b), m);
                ASSERT_LE(change, std::min(own_a, own_b) + 1e-12) << figure->links()[la].name << " - " << figure->links()[lb].name;
              }
          }
        }
      }
    }
    EXPECT_GT(checked, 100000);
    EXPECT_GT(tighter, 1000);  // the joints above both links count for nothing
  }
}

TEST(MotionBound, TheBaseAloneMovesNoLinkRelativeToAnother) {
  const auto figure = our_figure("bomb_robot", BaseSpec::Type::planar);
  const CollisionWorld world(*figure, Environment{});
  const MotionBound bound(world);
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(figure->dof_count());
  for (const char* dof : {"base_x", "base_y", "base_yaw"}) dq[figure->find_dof(dof)] = 0.3;
  LinkMargins margins;
  bound.link_margins(dq, margins);
  const int links = static_cast<int>(figure->links().size());
  for (int a = 0; a < links; ++a)
    for (int b = 0; b < links; ++b) {
      if (!world.has_geometry(a) || !world.has_geometry(b)) continue;
      EXPECT_GT(margins.any_m[a], 0.29);
      EXPECT_EQ(margins.pair_m(a, b), 0.0) << figure->links()[a].name << " - " << figure->links()[b].name;
    }
}

TEST(MotionBound, BaseTranslationsAndYawMoveNothingVertically) {
  const auto figure = our_figure("bomb_robot", BaseSpec::Type::planar);
  const CollisionWorld world(*figure, Environment{});
  const MotionBound bound(world);
  for (const char* dof : {"base_x", "base_y", "base_yaw"}) {
    const int d = figure->find_dof(dof);
    EXPECT_EQ(bound.vertical_coefficients().col(d).norm(), 0.0) << dof;
    EXPECT_GT(bound.coefficients().col(d).norm(), 0.0) << dof;
  }
}

Eigen::VectorXd lower(const Figure& f) {
  Eigen::VectorXd v(f.dof_count());
  for (int d = 0; d < f.dof_count(); ++d) v[d] = f.lower(d);
  return v;
}
Eigen::VectorXd upper(const Figure& f) {
  Eigen::VectorXd v(f.dof_count());
  for (int d = 0; d < f.dof_count(); ++d) v[d] = f.upper(d);
  return v;
}

/// What a box proof claims: every configuration in the box free (clear_by), or every one colliding
/// (collides_throughout).
enum class Claim { free, colliding };

/// Every configuration in the box around q that the margins were computed for is what the proof claims, by the
/// exact test. `around`: box centres drawn this far from `home` (0: anywhere within the limits).
void expect_box_proofs_are_sound(const CollisionWorld& world, Claim claim, uint64_t seed, int trials, double spread,
                                 double around = 0, const Eigen::VectorXd& home = {}) {
  const Figure& figure = world.figure();
  const MotionBound bound(world);
  Rng rng(seed);
  FigureState state;
  LinkMargins margins;
  int proven = 0;
  for (int trial = 0; trial < trials; ++trial) {
    Eigen::VectorXd q = figure.random_configuration(rng);
    if (around > 0) q = (home + around * (q - home).normalized()).cwiseMax(lower(figure)).cwiseMin(upper(figure));
    // A box over all DOFs, or (for the many-DOF human) over three of them, as a Cspace group's box is.
    Eigen::VectorXd half = Eigen::VectorXd::Zero(figure.dof_count());
    if (figure.dof_count() <= 20) {
      for (int d = 0; d < figure.dof_count(); ++d) half[d] = rng.uniform(0, spread);
    } else {
      for (int k = 0; k < 3; ++k) half[static_cast<int>(rng.uniform(0, figure.dof_count()))] = rng.uniform(0, spread);
    }
    bound.link_margins(half, margins);
    forward_kinematics(figure, q, state);
    const bool proof = claim == Claim::free ? world.clear_by(state, world.full_query(), margins, trial % 2 == 0)
                                            : world.collides_throughout(state, world.full_query(), margins);
    if (!proof) continue;
    ++proven;
    for (int k = 0; k < 6; ++k) {
      Eigen::VectorXd p = q;
      for (int d = 0; d < figure.dof_count(); ++d) p[d] += half[d] * (k == 0 ? (rng.uniform() < 0.5 ? -1 : 1) : rng.uniform(-1, 1));
      forward_kinematics(figure, p, state);
      ASSERT_EQ(world.in_collision_exact(state, world.full_query()), claim == Claim::colliding) << "trial " << trial;
    }
  }
  EXPECT_GT(proven, trials / 100);  // not vacuous
}

TEST(BoxProofs, ProvenBoxesAreFreeOrCollidingAsClaimedForBaxterOnTheBookshelf) {
  const Problem p = test::baxter_problem(test::kMbmEasy, 1);
  const CollisionWorld world(*p.figure, p.scene.environment, p.scene.allowed);
  expect_box_proofs_are_sound(world, Claim::free, 3, 1500, 0.05);
  expect_box_proofs_are_sound(world, Claim::colliding, 7, 1500, 0.05);
}

TEST(BoxProofs, ProvenBoxesAreFreeOrCollidingAsClaimedForTheHumanInTheClutteredRoom) {
  const Problem p = load_problem(test::kData + "/problems/human_clutter.yaml");
  const CollisionWorld world(*p.figure, p.scene.environment, p.scene.allowed);
  expect_box_proofs_are_sound(world, Claim::free, 5, 1500, 0.05, 0.8, p.start);
  expect_box_proofs_are_sound(world, Claim::colliding, 9, 1500, 0.05, 0.8, p.start);
}

/// A problem, its collision world and a certifier of the whole query at a 0.01 step.
struct CertifiedWorld {
  explicit CertifiedWorld(Problem problem)
      : p(std::move(problem)), world(*p.figure, p.scene.environment, p.scene.allowed),
        certifier(world, world.full_query(), 0.01) {}
  Problem p;
  CollisionWorld world;
  PathCertifier certifier;
};

TEST(PathCertifier, CertifiedSegmentsAreFreeAtFineStepsAndCollisionsAreExact) {
  const CertifiedWorld setup(test::baxter_problem(test::kMbmEasy, 2));
  const auto& [p, world, certifier] = setup;
  Rng rng(9);
  FigureState state;
  int free_segments = 0, colliding = 0, continuous = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const Eigen::VectorXd a = p.figure->random_configuration(rng);
    const Eigen::VectorXd b = a + 0.3 * (p.figure->random_configuration(rng) - a);
    const SegmentCertificate c = certifier.segment(a, b);
    if (c.free) {
      ++free_segments;
      continuous += c.continuous;
      const int steps = static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / 0.002));
      for (int s = 0; s <= steps; ++s) {
        forward_kinematics(*p.figure, a + (b - a) * (double(s) / steps), state);
        ASSERT_FALSE(world.in_collision_exact(state, world.full_query())) << "trial " << trial << " step " << s;
      }
    } else {
      ++colliding;
      forward_kinematics(*p.figure, a + (b - a) * c.collision_at, state);
      EXPECT_TRUE(world.in_collision_exact(state, world.full_query()));
    }
  }
  EXPECT_GT(free_segments, 10);
  EXPECT_GT(colliding, 10);
  EXPECT_GT(continuous, 0);
}

/// segment_free gives segment()'s verdict on random segments from free configurations, short and long.
void expect_segment_free_agrees(const Problem& p, uint64_t seed, int trials) {
  const CollisionWorld world(*p.figure, p.scene.environment, p.scene.allowed);
  const PathCertifier certifier(world, world.full_query(), 0.01);
  Rng rng(seed);
  FigureState state;
  int free_segments = 0, colliding = 0;
  for (int trial = 0; trial < trials; ++trial) {
    Eigen::VectorXd a;
    do {
      a = p.start + 0.4 * (p.figure->random_configuration(rng) - p.start);
      forward_kinematics(*p.figure, a, state);
    } while (world.in_collision(state, world.full_query()));
    const Eigen::VectorXd b = a + rng.uniform(0.01, 0.6) * (p.figure->random_configuration(rng) - a);
    const bool free = certifier.segment(a, b).free;
    ASSERT_EQ(certifier.segment_free(a, b), free) << "trial " << trial;
    free ? ++free_segments : ++colliding;
  }
  EXPECT_GT(free_segments, trials / 10);
  EXPECT_GT(colliding, trials / 10);
}

TEST(PathCertifier, SegmentFreeGivesTheCertificatesVerdict) {
  expect_segment_free_agrees(test::baxter_problem(test::kMbmEasy, 3), 21, 250);
  expect_segment_free_agrees(load_problem(test::kData + "/problems/human_clutter.yaml"), 22, 150);
}

/// A configuration drawn uniformly within the limits until the exact test finds it in collision (with
/// `contacts`, its colliding pairs).
Eigen::VectorXd random_colliding(const Problem& p, const CollisionWorld& world, Rng& rng,
                                 std::vector<Contact>* contacts = nullptr) {
  FigureState state;
  Eigen::VectorXd q;
  do {
    q = p.figure->random_configuration(rng);
    forward_kinematics(*p.figure, q, state);
    if (contacts) contacts->clear();
  } while (!world.in_collision_exact(state, world.full_query(), contacts));
  return q;
}

TEST(PathCertifier, ATrajectoryThroughAnObstacleNamesTheSegmentAndThePair) {
  const CertifiedWorld setup(test::baxter_problem(test::kMbmEasy, 1));
  const auto& [p, world, certifier] = setup;
  Rng rng(4);
  // A colliding configuration between two free ones.
  const Eigen::VectorXd hit = random_colliding(p, world, rng);
  const TrajectoryCertificate c = certify_trajectory(certifier, {p.start, hit, p.goal});
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.failed_segment, 0);
  EXPECT_FALSE(c.contact.empty());
  const TrajectoryCertificate ends = certify_trajectory(certifier, {p.start});
  EXPECT_TRUE(ends.certified);
}

TEST(PathCertifier, ALinkBuriedDeepInAnObstacleAtBothEndsIsACollision) {
  // A box far larger than the link holds it at both ends of a short segment: no obstacle surface lies
  // within the link's bound and margin, so only an inside test can tell. Checked for boxes answered in closed
  // form and for the same box as a mesh (an Embree piece).
  const auto figure = our_figure("human", BaseSpec::Type::planar_z);
  const int link = figure->find_link("head");
  ASSERT_GE(link, 0);
  const Eigen::VectorXd a = figure->neutral_configuration();
  Eigen::VectorXd b = a;
  b[figure->find_dof("base_x")] += 0.01;
  FigureState state;
  forward_kinematics(*figure, a, state);
  Pose X_WO = Pose::Identity();
  X_WO.translation() = link_pose(*figure, state, link).translation();
  for (bool as_mesh : {false, true}) {
    SCOPED_TRACE(as_mesh ? "mesh" : "box");
    const Shape box = Shape::box(Vec3(2, 2, 2));
    const Shape shape =
        as_mesh ? Shape::from_mesh(std::make_shared<const TriangleMesh>(circumscribing_polyhedron(box)), "block") : box;
    Environment env;
    env.obstacles.push_back({"block", {{shape, X_WO}}});
    const CollisionWorld world(*figure, env);
    const CollisionQuery query = world.make_query({link}, {});
    const PathCertifier certifier(world, query, 0.01);
    EXPECT_TRUE(world.in_collision_exact(state, query));
    EXPECT_FALSE(certifier.segment(a, b).free);
    EXPECT_FALSE(certifier.segment_free(a, b));
    const TrajectoryCertificate c = certify_trajectory(certifier, {a, b});
    EXPECT_FALSE(c.certified);
    // The environment's piece query names the piece that holds the link's origin, however deep.
    std::vector<EnvironmentGeometry::PieceHit> hits;
    world.environment_geometry().nearby_pieces(X_WO.translation(), 0.05, hits);
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_TRUE(hits[0].inside);
    EXPECT_GE(hits[0].distance_m, 0.05);
  }
}

TEST(PathCertifier, SegmentFreeForAQueryChecksThatQueryAlone) {
  // A segment into a collision: free for a query of links that stay clear, not for the full one, and for a
  // query of the colliding links exactly as for the full one.
  const CertifiedWorld setup(test::baxter_problem(test::kMbmEasy, 1));
  const auto& [p, world, certifier] = setup;
  Rng rng(5);
  FigureState state;
  std::vector<Contact> contacts;
  const Eigen::VectorXd hit = random_colliding(p, world, rng, &contacts);
  std::vector<char> touching(p.figure->links().size(), 0);
  for (const Contact& c : contacts) {
    touching[c.link_a] = 1;
    if (c.link_b >= 0) touching[c.link_b] = 1;
  }
  std::vector<int> clear_links, touching_links;
  for (int l : world.full_query().environment_links()) (touching[l] ? touching_links : clear_links).push_back(l);
  const CollisionQuery clear = world.make_query(clear_links, {});
  const CollisionQuery colliding = world.make_query(touching_links, world.full_query().self_pairs());
  EXPECT_FALSE(certifier.segment_free(p.start, hit));
  EXPECT_FALSE(certifier.segment_free(p.start, hit, &colliding));
  // The clear links may still meet something on the way; at the colliding end they do not.
  forward_kinematics(*p.figure, hit, state);
  ASSERT_FALSE(world.in_collision(state, clear));
  EXPECT_EQ(certifier.segment_free(hit, hit, &clear), true);
  EXPECT_EQ(certifier.segment_free(hit, hit), false);
}

TEST(PathCertifier, ATrajectorysCertificateIsWhatItsSegmentsSayInOrder) {
  // Long enough for two threads: the first failing segment, and the discrete step and continuity of those
  // before it, are those of the segments certified one by one in order.
  const CertifiedWorld setup(test::baxter_problem(test::kMbmEasy, 1));
  const auto& [p, world, certifier] = setup;
  Rng rng(6);
  FigureState state;
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<Eigen::VectorXd> points{p.start};
    while (points.size() < 24) {  // free points close to the start: short segments, some of them colliding
      Eigen::VectorXd q = points.back();
      for (int d = 0; d < q.size(); ++d)
        q[d] = std::clamp(q[d] + rng.uniform(-0.15, 0.15) * (trial + 1), p.figure->lower(d), p.figure->upper(d));
      forward_kinematics(*p.figure, q, state);
      if (!world.in_collision_exact(state, world.full_query())) points.push_back(q);
    }
    // Colliding points late in the trajectory (trial 0 keeps it free): the earlier one must be reported,
    // whichever thread meets which first.
    for (size_t at : {size_t{17}, size_t{21}}) {
      if (trial == 0) break;
      points[at] = random_colliding(p, world, rng);
    }
    const TrajectoryCertificate c = certify_trajectory(certifier, points);
    int first = -1;
    double step = 0;
    bool continuous = true;
    for (size_t i = 0; i + 1 < points.size(); ++i) {
      const SegmentCertificate s = certifier.segment(points[i], points[i + 1]);
      continuous = continuous && s.continuous;
      step = std::max(step, s.max_discrete_step);
      if (!s.free) {
        first = static_cast<int>(i);
        EXPECT_EQ(c.collision_at, s.collision_at);
        break;
      }
    }
    EXPECT_EQ(c.failed_segment, first) << "trial " << trial;
    if (trial > 0) {
      EXPECT_GE(first, 0);
    }
    EXPECT_EQ(c.certified, first < 0);
    EXPECT_EQ(c.continuous, first < 0 && continuous);
    EXPECT_EQ(c.max_discrete_step, step);
    EXPECT_EQ(c.segments.size(), static_cast<size_t>(first < 0 ? points.size() - 1 : first));
    // With its first segments' certificates given, the same certificate, without checking those again.
    const size_t given = c.segments.size() / 2;
    const std::vector<SegmentCertificate> proven(c.segments.begin(), c.segments.begin() + static_cast<long>(given));
    const uint64_t checks = world.checks();
    const TrajectoryCertificate again = certify_trajectory(certifier, points, proven);
    const uint64_t rechecks = world.checks() - checks;
    EXPECT_EQ(again.certified, c.certified);
    EXPECT_EQ(again.failed_segment, c.failed_segment);
    EXPECT_EQ(again.collision_at, c.collision_at);
    EXPECT_EQ(again.continuous, c.continuous);
    EXPECT_EQ(again.max_discrete_step, c.max_discrete_step);
    EXPECT_EQ(again.contact, c.contact);
    EXPECT_EQ(again.segments.size(), c.segments.size());
    if (given > 0) {
      const uint64_t before = world.checks();
      certify_trajectory(certifier, points);
      EXPECT_LT(rechecks, world.checks() - before);
    }
  }
}

}  // namespace
}  // namespace anthroplan
