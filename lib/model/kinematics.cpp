#include "model/kinematics.h"

namespace anthroplan {

namespace {

/// Motion of a joint at value v, in the joint frame.
inline Pose joint_motion(const Joint& J, double v) {
  Pose M = Pose::Identity();
  if (J.type == JointType::prismatic) {
    M.translation() = J.axis * v;
  } else if (J.type != JointType::fixed) {
    M.linear() = Eigen::AngleAxisd(v, J.axis).toRotationMatrix();
  }
  return M;
}

}  // namespace

void forward_kinematics(const Figure& figure, const Eigen::VectorXd& q, FigureState& state) {
  const auto& joints = figure.joints();
  state.X_WB.resize(figure.bodies().size());
  state.joint_value.assign(joints.size(), 0.0);
  // Bodies without a moving joint are fixed to the world at identity.
  for (size_t b = 0; b < figure.bodies().size(); ++b)
    if (figure.bodies()[b].parent_joint < 0) state.X_WB[b] = Pose::Identity();
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j].dof >= 0) state.joint_value[j] = q[joints[j].dof];
  for (size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].mimic_leader < 0) continue;
    // q_j = m * q_leader + offset, through a chain of mimics (acyclic: checked when loading).
    double m = 1.0, offset = 0.0;
    int k = static_cast<int>(j);
    while (joints[k].mimic_leader >= 0) {
      offset += m * joints[k].mimic_offset;
      m *= joints[k].mimic_multiplier;
      k = joints[k].mimic_leader;
    }
    state.joint_value[j] = m * state.joint_value[k] + offset;
  }
  for (size_t j = 0; j < joints.size(); ++j) {
    const Joint& J = joints[j];
    const Pose X_WP = J.parent_body >= 0 ? state.X_WB[J.parent_body] : Pose::Identity();
    state.X_WB[J.child_body] = X_WP * J.X_PJ * joint_motion(J, state.joint_value[j]);
  }
}

Eigen::MatrixXd point_jacobian(const Figure& figure, const FigureState& state, int link, const Vec3& p_LQ) {
  const Vec3 p_WQ = link_pose(figure, state, link) * p_LQ;
  Eigen::MatrixXd Jac = Eigen::MatrixXd::Zero(3, figure.dof_count());
  const auto& joints = figure.joints();
  // Walk from the link's body to the world; a mimic joint adds to its leader's column.
  for (int body = figure.links()[link].body; body >= 0;) {
    const int j = figure.bodies()[body].parent_joint;
    if (j < 0) break;
    const Joint& J = joints[j];
    if (J.type != JointType::fixed) {
      int leader = j;
      double scale = 1.0;
      while (joints[leader].mimic_leader >= 0) {
        scale *= joints[leader].mimic_multiplier;
        leader = joints[leader].mimic_leader;
      }
      const int dof = joints[leader].dof;
      if (dof >= 0) {
        // The joint frame after its motion has the same axis direction and origin as before it.
        const Pose X_WP = J.parent_body >= 0 ? state.X_WB[J.parent_body] : Pose::Identity();
        const Pose X_WJ = X_WP * J.X_PJ;
        const Vec3 a_W = X_WJ.linear() * J.axis;
        if (J.type == JointType::prismatic) Jac.col(dof) += scale * a_W;
        else Jac.col(dof) += scale * a_W.cross(p_WQ - X_WJ.translation());
      }
    }
    body = J.parent_body;
  }
  return Jac;
}

}  // namespace anthroplan
