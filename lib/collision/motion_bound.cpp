#include "collision/motion_bound.h"

#include <algorithm>
#include <cmath>

namespace anthroplan {

MotionBound::MotionBound(const CollisionWorld& world) {
  const Figure& figure = world.figure();
  const auto& joints = figure.joints();
  const auto& bodies = figure.bodies();
  c_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(figure.links().size()), figure.dof_count());
  cz_ = c_;
  // Base joints (at the root; their parents rotate only with base joints after them) that move points
  // horizontally only: translations with a horizontal world axis, rotations about a vertical one.
  FigureState neutral;
  forward_kinematics(figure, figure.neutral_configuration(), neutral);
  std::vector<char> horizontal(joints.size(), 0);
  for (size_t j = 0; j < joints.size(); ++j) {
    const Joint& J = joints[j];
    if (!J.is_base || J.type == JointType::fixed) continue;
    Eigen::Matrix3d R_WP = Eigen::Matrix3d::Identity();
    if (J.parent_body >= 0) R_WP = neutral.X_WB[J.parent_body].linear();
    const Vec3 a_W = R_WP * J.X_PJ.linear() * J.axis;
    horizontal[j] = J.type == JointType::prismatic ? std::abs(a_W.z()) < 1e-12 : a_W.head<2>().norm() < 1e-12;
  }
  auto travel = [&](const Joint& J) {
    return J.type == JointType::prismatic ? std::max(std::abs(J.lower), std::abs(J.upper)) : 0.0;
  };
  for (size_t l = 0; l < figure.links().size(); ++l) {
    if (!world.has_geometry(static_cast<int>(l))) continue;
    const Sphere& bound_B = world.link_bound(static_cast<int>(l));
    // Body frames are joint frames after their joint's motion: a revolute joint's origin is its child
    // body's origin; a prismatic joint's origin is up to its travel away from it.
    double reach = bound_B.center.norm() + bound_B.radius;
    for (int body = figure.links()[l].body; body >= 0;) {
      const int j = bodies[body].parent_joint;
      if (j < 0) break;
      const Joint& J = joints[j];
      reach += travel(J);
      int leader = j;
      double scale = 1.0;
      while (joints[leader].mimic_leader >= 0) {
        scale *= std::abs(joints[leader].mimic_multiplier);
        leader = joints[leader].mimic_leader;
      }
      const int dof = joints[leader].dof;
      if (dof >= 0 && J.type != JointType::fixed) {
        const double c = scale * (J.type == JointType::prismatic ? 1.0 : reach);
        c_(static_cast<Eigen::Index>(l), dof) += c;
        if (!horizontal[j]) cz_(static_cast<Eigen::Index>(l), dof) += c;
      }
      // Up to the parent body's origin (the parent's joint origin, within that joint's travel).
      reach += J.X_PJ.translation().norm();
      body = J.parent_body;
    }
  }
}

void MotionBound::link_margins(const Eigen::VectorXd& abs_dq, LinkMargins& margins) const {
  margins.any_m.resize(static_cast<size_t>(c_.rows()));
  margins.vertical_m.resize(static_cast<size_t>(c_.rows()));
  Eigen::Map<Eigen::VectorXd>(margins.any_m.data(), c_.rows()).noalias() = c_ * abs_dq;
  Eigen::Map<Eigen::VectorXd>(margins.vertical_m.data(), c_.rows()).noalias() = cz_ * abs_dq;
}

}  // namespace anthroplan
