#include <gtest/gtest.h>

#include <algorithm>

#include "model/kinematics.h"
#include "model/tiny_arm.h"
#include "model/urdf_loader.h"
#include "test_support.h"

namespace anthroplan {
namespace {

using test::TempDir;

Figure tiny(const BaseSpec& base = {}) {
  static TempDir dir;
  FigureSource s;
  s.urdf_path = dir.file("tiny.urdf", test::kTinyArmUrdf);
  s.base = base;
  return load_figure(s);
}

TEST(ForwardKinematics, MatchesHandComputedPoses) {
  const Figure f = tiny();
  FigureState state;
  const double a = 0.7, b = -0.4, d = 0.05, spin = 1.1;
  Eigen::VectorXd q(4);
  q << a, b, d, spin;
  forward_kinematics(f, q, state);
  // tool = T(0,0,0.5) Rz(a) T(0.3,0,0) Ry(b) T(0.2,0,0)
  const Vec3 p_tool(std::cos(a) * (0.3 + 0.2 * std::cos(b)), std::sin(a) * (0.3 + 0.2 * std::cos(b)),
                    0.5 - 0.2 * std::sin(b));
  const Pose X_tool = link_pose(f, state, f.find_link("tool"));
  EXPECT_LT((X_tool.translation() - p_tool).norm(), 1e-12);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(a, Vec3::UnitZ()) * Eigen::AngleAxisd(b, Vec3::UnitY())).toRotationMatrix();
  EXPECT_LT((X_tool.linear() - R).norm(), 1e-12);
  // slider = lower frame moved d along lower's x axis.
  const Pose X_lower = link_pose(f, state, f.find_link("lower"));
  const Pose X_slider = link_pose(f, state, f.find_link("slider"));
  EXPECT_LT((X_slider.translation() - (X_lower.translation() + d * X_lower.linear().col(0))).norm(), 1e-12);
  // flag mimics j1: rotation 2a + 0.1 about z, relative to upper.
  const Pose X_upper = link_pose(f, state, f.find_link("upper"));
  const Pose X_flag = link_pose(f, state, f.find_link("flag"));
  const double flag_angle = std::atan2((X_upper.linear().transpose() * X_flag.linear())(1, 0),
                                       (X_upper.linear().transpose() * X_flag.linear())(0, 0));
  EXPECT_NEAR(flag_angle, 2 * a + 0.1, 1e-12);
  EXPECT_NEAR(state.joint_value[f.find_joint("j4")], 2 * a + 0.1, 1e-15);
  // spinner: rotation about x by `spin`.
  const Eigen::Matrix3d R_spin = X_upper.linear().transpose() * link_pose(f, state, f.find_link("spinner")).linear();
  EXPECT_LT((R_spin - Eigen::AngleAxisd(spin, Vec3::UnitX()).toRotationMatrix()).norm(), 1e-12);
}

TEST(ForwardKinematics, BaseIsOriginTimesTranslationTimesYaw) {
  BaseSpec base;
  base.type = BaseSpec::Type::planar_z;
  base.origin = pose_from_xyz_rpy(Vec3(0.1, 0.2, 0.95), Vec3(0, 0, 0.3));
  base.x_lo = -5; base.x_hi = 5; base.y_lo = -5; base.y_hi = 5; base.z_lo = -1; base.z_hi = 1;
  const Figure f = tiny(base);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(f.dof_count());
  q.head(4) << 1.0, -2.0, 0.25, 0.6;
  FigureState state;
  forward_kinematics(f, q, state);
  Pose expected = base.origin;
  expected.translate(Vec3(1.0, -2.0, 0.25));
  expected.rotate(Eigen::AngleAxisd(0.6, Vec3::UnitZ()));
  const Pose X_root = link_pose(f, state, f.find_link("base"));
  EXPECT_LT((X_root.matrix() - expected.matrix()).norm(), 1e-12);
}

/// d p / dq by central differences.
Eigen::MatrixXd numeric_jacobian(const Figure& f, const Eigen::VectorXd& q, int link, const Vec3& p_L) {
  Eigen::MatrixXd J(3, f.dof_count());
  FigureState s;
  const double h = 1e-6;
  for (int i = 0; i < f.dof_count(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    forward_kinematics(f, qp, s);
    const Vec3 pp = link_pose(f, s, link) * p_L;
    forward_kinematics(f, qm, s);
    const Vec3 pm = link_pose(f, s, link) * p_L;
    J.col(i) = (pp - pm) / (2 * h);
  }
  return J;
}

void expect_jacobians_match(const Figure& f, uint64_t seed) {
  Rng rng(seed);
  FigureState state;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = f.random_configuration(rng);
    forward_kinematics(f, q, state);
    for (size_t l = 0; l < f.links().size(); l += 3) {
      const Vec3 p_L(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
      const Eigen::MatrixXd J = point_jacobian(f, state, static_cast<int>(l), p_L);
      const Eigen::MatrixXd Jn = numeric_jacobian(f, q, static_cast<int>(l), p_L);
      ASSERT_LT((J - Jn).cwiseAbs().maxCoeff(), 1e-6) << f.links()[l].name;
    }
  }
}

TEST(PointJacobian, AgreesWithFiniteDifferencesOnTheTinyArmWithBaseAndMimic) {
  BaseSpec base;
  base.type = BaseSpec::Type::planar;
  base.origin = pose_from_xyz_rpy(Vec3(0, 0, 0.3), Vec3(0.1, 0, 0));
  base.x_lo = -1; base.x_hi = 1; base.y_lo = -1; base.y_hi = 1;
  expect_jacobians_match(tiny(base), 5);
}

TEST(PointJacobian, AgreesWithFiniteDifferencesOnBaxterAndTheHuman) {
  FigureSource b;
  b.urdf_path = test::kBaxterUrdf;
  expect_jacobians_match(load_figure(b), 6);
  FigureSource h;
  h.urdf_path = test::kHumanGazeboUrdf;
  h.base.type = BaseSpec::Type::planar_z;
  h.base.x_lo = -1; h.base.x_hi = 1; h.base.y_lo = -1; h.base.y_hi = 1; h.base.z_lo = 0.5; h.base.z_hi = 1.2;
  expect_jacobians_match(load_figure(h), 7);
}

/// Poses from a state reused across configurations (only changed joints recomputed) against a fresh state's,
/// bit for bit.
void expect_reuse_matches_fresh(const Figure& f, uint64_t seed) {
  Rng rng(seed);
  FigureState reused;
  Eigen::VectorXd q = f.random_configuration(rng);
  for (int step = 0; step < 300; ++step) {
    // Change a few DOFs (none, one, some, all), sometimes to 0 (no rotation) or back to an earlier value.
    const Eigen::VectorXd r = f.random_configuration(rng);
    const int kind = step % 4;
    for (int d = 0; d < f.dof_count(); ++d) {
      const bool change = kind == 3 || (kind == 1 && d == step % f.dof_count()) || (kind == 2 && rng.uniform() < 0.2);
      if (change) q[d] = rng.uniform() < 0.3 ? std::clamp(0.0, f.lower(d), f.upper(d)) : r[d];
    }
    forward_kinematics(f, q, reused);
    FigureState fresh;
    forward_kinematics(f, q, fresh);
    ASSERT_EQ(reused.X_WB.size(), fresh.X_WB.size());
    for (size_t b = 0; b < fresh.X_WB.size(); ++b)
      ASSERT_TRUE(reused.X_WB[b].matrix() == fresh.X_WB[b].matrix()) << "step " << step << ", body " << b;
    ASSERT_EQ(reused.joint_value, fresh.joint_value);
  }
}

TEST(ForwardKinematics, AReusedStateRecomputesWhatChangedAndGivesTheSamePosesBitForBit) {
  BaseSpec base;
  base.type = BaseSpec::Type::planar;
  base.x_lo = -1; base.x_hi = 1; base.y_lo = -1; base.y_hi = 1;
  expect_reuse_matches_fresh(tiny(base), 1);  // mimic joints follow their leader
  FigureSource h;
  h.urdf_path = test::kHumanGazeboUrdf;
  h.base.type = BaseSpec::Type::planar_z;
  h.base.x_lo = -1; h.base.x_hi = 1; h.base.y_lo = -1; h.base.y_hi = 1; h.base.z_lo = 0.5; h.base.z_hi = 1.2;
  expect_reuse_matches_fresh(load_figure(h), 2);
}

TEST(ForwardKinematics, AStateHandedToAnotherFigurePosesThatFigure) {
  // Two figures of the same shape (same counts) but other joint origins: the state must not keep the first's.
  BaseSpec near, far;
  near.type = far.type = BaseSpec::Type::planar;
  near.x_lo = far.x_lo = -1; near.x_hi = far.x_hi = 1; near.y_lo = far.y_lo = -1; near.y_hi = far.y_hi = 1;
  far.origin = pose_from_xyz_rpy(Vec3(0, 0, 0.5), Vec3(0, 0, 0));
  const Figure a = tiny(near), b = tiny(far);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(a.dof_count());
  FigureState shared, fresh;
  forward_kinematics(a, q, shared);
  forward_kinematics(b, q, shared);
  forward_kinematics(b, q, fresh);
  for (size_t k = 0; k < fresh.X_WB.size(); ++k) EXPECT_TRUE(shared.X_WB[k].matrix() == fresh.X_WB[k].matrix());
  EXPECT_NE(a.id(), b.id());
}

}  // namespace
}  // namespace anthroplan
