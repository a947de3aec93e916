// The arm as the planner sees it: a serial chain of revolute joints read from URDF (urdfdom), with each
// link's primitive collision shapes, joint limits, forward kinematics, the geometric Jacobian, and inverse
// kinematics for a pose of the tool centre point.
#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace ezs::planner {

struct Srdf;

/// A collision mesh: triangles over vertices, in the shape's frame (the URDF's scale applied).
struct TriangleMesh {
  std::vector<double> vertices;                                                  // x y z per vertex
  std::vector<std::uint32_t> triangles;                                          // three vertex indices per triangle
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();  // the bounding box
};

struct Shape {
  /// mesh: collided as its triangles; convex: as the convex polyhedron `mesh` holds (a mesh's hull).
  enum class Kind { box, cylinder, sphere, mesh, convex };
  Kind kind = Kind::box;
  // box: x y z; cylinder: radius, length, -; sphere: radius; mesh, convex: the bounding box's extents
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  std::shared_ptr<const TriangleMesh> mesh;                  // mesh, convex: shared by every copy of the arm
};

struct Link {
  std::string name;
  std::vector<Shape> shapes;
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();
  int parent = -1;  // index of the parent link (-1 for the base)
  /// The joint between parent and this link: which arm joint moves it (-1 fixed), or which gripper finger.
  int arm_joint = -1;
  bool prismatic = false;  // the arm joint slides along axis (a linear axis) instead of turning about it
  int finger = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // the joint origin in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
};

struct JointLimits {
  std::string name;
  double lower = 0, upper = 0;
  double velocity = 0;      // rad/s, from URDF
  double acceleration = 0;  // rad/s^2: URDF has none; ArmModel::kDefaultAcceleration unless set
  double effort = 0;
};

/// How far each finger of ezskiros's parallel gripper (ArmModel::mount_parallel_gripper) opens. A URDF's own
/// fingers open as far as their joints' limits allow (ArmModel::finger_travel).
inline constexpr double kFingerOpen = 0.04;

/// Most finger joints a gripper may have (the simulation marks each finger's contacts in one bit of an int).
inline constexpr int kMaxFingers = 8;
/// Most joints an arm's chain may have: 6 or 7 revolute joints, and a prismatic one (a linear axis) along it.
inline constexpr int kMaxJoints = 8;
/// Joint values, one per joint of the chain from the base (its size is ArmModel::dof()), stored inline.
using Joints = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;
/// The tip's geometric Jacobian: rows 0-2 linear, 3-5 angular velocity; a column per joint.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;

struct IkResult {
  std::optional<Joints> q;
  std::string reason;  // why there is no solution
  int attempts = 0;
};

class ArmModel {
 public:
  static constexpr double kDefaultAcceleration = 3.0;  // rad/s^2 (URDF gives velocity limits only)

  /// Reads the URDF `path`: the serial chain from its root to `tip` (empty: the tip of its longest serial chain,
  /// the most revolute joints, finger joints last), and the links hanging off that chain (the gripper's fingers).
  /// Mesh files resolve on `package_paths` (urdf_resources.hpp). Throws ontology::InputError naming the file and
  /// the line (urdf_lines.hpp) when the URDF is not XML or not one urdfdom reads, when a value of what the model
  /// uses is outside what the planner and the simulation can take (urdf_values.hpp), when a collision mesh is not
  /// found, or when it is not a serial arm of 6 or 7 revolute joints (a prismatic joint along the chain is
  /// planned as one more joint); std::runtime_error naming a mesh file that cannot be read. What is usable but
  /// incomplete (a visual mesh not found, a turning finger joint held fixed) is in warnings(). A joint axis that
  /// is not of unit length is read as its direction.
  static ArmModel from_urdf(const std::string& path, const std::string& tip = "",
                            const std::vector<std::string>& package_paths = {});

  [[nodiscard]] const std::vector<Link>& links() const { return links_; }
  [[nodiscard]] const std::vector<JointLimits>& limits() const { return limits_; }
  [[nodiscard]] const std::vector<JointLimits>& finger_limits() const { return finger_limits_; }
  /// How far the fingers open, from closed (0, each finger joint at its lower limit) to open (as the simulation
  /// starts, and after gripper_open): the least of the finger joints' upper minus lower limits, so that all move
  /// alike and none past its limit. 0 for an arm without fingers.
  [[nodiscard]] double finger_travel() const { return finger_travel_; }
  [[nodiscard]] int tip_link() const { return tip_; }
  /// How many joints the chain has (the size of every Joints of this arm).
  [[nodiscard]] int dof() const { return static_cast<int>(limits_.size()); }
  /// All joints at 0.
  [[nodiscard]] Joints zero() const { return Joints::Zero(dof()); }
  /// For an arm without finger joints: mounts the demo arm's parallel gripper at the tip, pointing out of the
  /// flange (flange_mounting). A 10 x 4 x 4 cm palm; two 1 x 2 x 5 cm fingers 6.5 cm out, each opening 0 to 4 cm;
  /// the tool centre point 8 cm out, which becomes the tip.
  void mount_parallel_gripper();
  /// How a tool mounts on the tip: the rotation from the tip frame to one whose z is out of the flange, the axis
  /// of the chain's last revolute joint on the side the tip is. ROS-Industrial's tool0 has z out of the flange
  /// (the identity), its ee_link x (a quarter turn): a gripper mounted along the tip's z on ee_link pointed
  /// sideways and started in collision with the wrist.
  [[nodiscard]] Eigen::Matrix3d flange_mounting() const;
  /// Every collision mesh becomes its convex hull (each distinct mesh hulled once): fewer, larger contacts and
  /// faster checks, at the price of filling concave parts (docs/sim-planner.md measures both).
  void use_convex_hulls();
  /// Where it was read from, and what reading it warned about ("ur5.urdf:74: ...").
  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] const std::vector<std::string>& warnings() const { return warnings_; }
  [[nodiscard]] bool within_limits(const Joints& q) const;

  /// The frame of every link in the base frame, for joint values q and finger opening (0: closed; each finger
  /// joint at its lower limit plus the opening).
  [[nodiscard]] std::vector<Eigen::Isometry3d> link_frames(const Joints& q, double finger = 0) const;
  /// The tip (tcp) pose.
  [[nodiscard]] Eigen::Isometry3d fk(const Joints& q) const;
  /// The tip's geometric Jacobian (6 x dof), in the base frame.
  [[nodiscard]] Jacobian jacobian(const Joints& q) const;
  /// How far from the base link's origin the tip can be at most, whatever the joints: the lengths of the links'
  /// origins summed (the chain stretched). A target farther away has no solution (ik says so at once).
  [[nodiscard]] double reach() const;
  /// The base link's origin, in the frame the targets are given in.
  [[nodiscard]] Eigen::Vector3d base_position() const { return links_[0].origin.translation(); }
  /// Inverse kinematics (damped least squares from `seed`, then from random seeds until `attempts` are used),
  /// joint limits respected. Position tolerance 1e-5 m, orientation 1e-4 rad. A redundant arm (7 joints) has
  /// a joint motion left that does not move the tip; every step spends it on the null-space objective, and
  /// once on target 30 more steps do (the tip held): every joint toward the middle of its range, making
  /// sum ((q_i - mid_i) / range_i)^2 smaller, which keeps the solution away from the joint limits (where the
  /// next motion would be cut short). The solution is the last configuration found on target.
  [[nodiscard]] IkResult ik(const Eigen::Isometry3d& target, const Joints& seed, std::mt19937_64& rng,
                            int attempts = 20) const;
  /// Adjacent links (parent and child, or both children of one link) do not collide with each other.
  [[nodiscard]] bool adjacent(int a, int b) const;
  /// Takes the robot's SRDF collision rules (srdf.hpp): the pairs it disables are never checked against each
  /// other, nor a link it disables by default against any other, except the pairs it enables (a later rule for a
  /// pair replaces an earlier one, as MoveIt reads them). Adjacent links stay unchecked whatever it says. Throws
  /// ontology::InputError naming the SRDF and the rule's line for a link this arm does not have; warns when the
  /// SRDF is for a robot of another name.
  void ignore_collisions(const Srdf& srdf);
  /// Whether the collision checker skips links `a` and `b` against each other: adjacent, or the SRDF says so.
  [[nodiscard]] bool self_collision_ignored(int a, int b) const;

 private:
  std::vector<Link> links_;
  std::vector<JointLimits> limits_;
  std::vector<JointLimits> finger_limits_;
  double finger_travel_ = 0;
  int tip_ = -1;
  std::string source_;
  std::string robot_name_;  // the URDF's <robot name>
  std::vector<std::string> warnings_;
  std::map<std::pair<int, int>, bool> pair_ignored_;  // the SRDF's rules per pair (lower index first): ignored?
  std::vector<bool> default_ignored_;                 // the SRDF's disable_default_collisions, by link
  std::optional<Joints> solve_from(const Eigen::Isometry3d& target, Joints q) const;
  /// One step toward the null-space objective (see ik()), for a redundant arm.
  static constexpr double kNullSpaceGain = 0.1;
  static constexpr int kNullSpaceSteps = 30;  // steps on target spent on it
  [[nodiscard]] Joints null_space_step(const Jacobian& j, const Eigen::Matrix<double, 6, 6>& jjt,
                                       const Joints& q) const;
};

}  // namespace ezs::planner
