#pragma once
/// The kinematic tree of a figure: links with collision shapes, joints, degrees of freedom. A Figure never
/// changes after loading; forward kinematics writes into a FigureState the caller owns (kinematics.h).
///
/// Links joined by fixed joints form one rigid *body*; kinematics works on bodies, and every link is a fixed
/// offset X_BL from its body's frame. Virtual base joints (FORMATS.md: base_x, base_y, base_z, base_yaw)
/// are ordinary joints in front of the root link whose intermediate bodies carry no link.
#include <cstdint>
#include <string>
#include <vector>

#include "core/pose.h"
#include "core/rng.h"
#include "geometry/shape.h"

namespace anthroplan {

enum class JointType { revolute, continuous, prismatic, fixed };

struct Joint {
  std::string name;
  JointType type = JointType::fixed;
  int parent_body = -1;           ///< -1: the world
  int child_body = -1;
  Pose X_PJ = Pose::Identity();   ///< joint frame in the parent body's frame (at q = 0)
  bool turns_frame = true;        ///< X_PJ's rotation is not exactly the identity (set by Figure)
  Vec3 axis = Vec3::UnitZ();      ///< unit axis in the joint frame
  double lower = 0.0, upper = 0.0;  ///< limits (rad or m); continuous: [-pi, pi] unless the URDF says more
  int dof = -1;                   ///< index in the configuration vector; -1 for mimic joints
  int mimic_leader = -1;          ///< index into Figure::joints() of the leader; -1 when not mimic
  double mimic_multiplier = 1.0, mimic_offset = 0.0;
  bool is_base = false;           ///< a virtual base joint, not from the URDF
  /// Velocity limit (rad/s or m/s): the URDF's <limit velocity>, when positive; otherwise 1 rad/s for
  /// rotations and 0.5 m/s for translations (base joints included).
  double velocity = 0.0;
  double velocity_limit() const { return velocity > 0 ? velocity : type == JointType::prismatic ? 0.5 : 1.0; }
};

struct Link {
  std::string name;
  int body = -1;
  Pose X_BL = Pose::Identity();   ///< link frame in its body's frame
  std::vector<PlacedShape> collision;  ///< shapes with X_FS in the link frame
};

/// One rigid body: the links fixed to each other. Its frame is the frame of its first link.
struct Body {
  int parent_joint = -1;          ///< the movable joint that moves it; -1 only for a world-fixed root
  std::vector<int> links;
};

/// Virtual base joints in front of the URDF root (FORMATS.md "Problem": base).
struct BaseSpec {
  enum class Type { fixed, planar, planar_z } type = Type::fixed;
  Pose origin = Pose::Identity();
  /// Limits of base_x, base_y, base_z (m) and base_yaw (rad); translations of a non-fixed base must be set.
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0, z_lo = 0, z_hi = 0, yaw_lo = -M_PI, yaw_hi = M_PI;
};

class Figure {
 public:
  /// Assembles a figure. `joints` in depth-first order (a parent body's joint before its children's);
  /// `disabled_pairs` from the SRDF (link names; pairs naming other links are skipped).
  Figure(std::string name, std::vector<Link> links, std::vector<Body> bodies, std::vector<Joint> joints,
         const std::vector<std::pair<std::string, std::string>>& disabled_pairs);

  const std::string& name() const { return name_; }
  /// Unique to this figure among those assembled in the process (copies share it: they are the same figure).
  uint64_t id() const { return id_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<Joint>& joints() const { return joints_; }

  /// Degrees of freedom: base joints first, then the URDF's movable non-mimic joints in depth-first order.
  int dof_count() const { return static_cast<int>(dof_joint_.size()); }
  const std::vector<std::string>& dof_names() const { return dof_names_; }
  int dof_joint(int dof) const { return dof_joint_[dof]; }
  double lower(int dof) const { return joints_[dof_joint_[dof]].lower; }
  double upper(int dof) const { return joints_[dof_joint_[dof]].upper; }
  double velocity_limit(int dof) const { return joints_[dof_joint_[dof]].velocity_limit(); }
  /// Index of the DOF named `name`, or -1.
  int find_dof(const std::string& name) const;
  /// Index of the link named `name`, or -1.
  int find_link(const std::string& name) const;
  /// Index of the joint named `name`, or -1.
  int find_joint(const std::string& name) const;

  /// Links that have at least one collision shape.
  int links_with_geometry() const;
  /// False when the pair is skipped for self-collision: same rigid body, adjacent bodies (one movable joint
  /// apart, or a chain through bodies without collision geometry, MoveIt Setup Assistant's rule), or
  /// disabled in the SRDF. Symmetric; false for a == b.
  bool self_collision_enabled(int link_a, int link_b) const { return pair_enabled_[link_a * links_.size() + link_b]; }
  /// Number of SRDF pairs that named links of this figure.
  int srdf_disabled_count() const { return srdf_disabled_count_; }

  /// The configuration with every DOF at 0 clamped into its limits.
  Eigen::VectorXd neutral_configuration() const;
  /// A configuration drawn uniformly within the joint limits.
  Eigen::VectorXd random_configuration(Rng& rng) const;
  /// True when every DOF of q lies within its limits (+- tol).
  bool within_limits(const Eigen::VectorXd& q, double tol = 1e-9) const;

 private:
  std::string name_;
  uint64_t id_ = 0;
  std::vector<Link> links_;
  std::vector<Body> bodies_;
  std::vector<Joint> joints_;
  std::vector<int> dof_joint_;
  std::vector<std::string> dof_names_;
  std::vector<char> pair_enabled_;
  int srdf_disabled_count_ = 0;
};

/// Where a trajectory (points in the figure's DOF order) leaves the joint limits by more than `tolerance` (rad,
/// m for translations): how many points do, and the first of them, its first such DOF and by how much.
struct LimitViolations {
  size_t points_outside = 0;
  int first_point = -1, first_dof = -1;
  double first_excess = 0.0;
};
LimitViolations limit_violations(const Figure& figure, const std::vector<Eigen::VectorXd>& trajectory, double tolerance);

}  // namespace anthroplan
