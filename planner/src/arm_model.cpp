#include "ezskiros/planner/arm_model.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/input_file.hpp"
#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/planner/convex_hull.hpp"
#include "ezskiros/planner/mesh_loader.hpp"
#include "ezskiros/planner/urdf_lines.hpp"
#include "ezskiros/planner/urdf_resources.hpp"
#include "number_text.hpp"
#include "urdf_as_written.hpp"
#include "urdf_values.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

namespace ezs::planner {

namespace {

Eigen::Isometry3d to_eigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return t;
}

using ontology::InputError;

/// Where a URDF's meshes are, and each mesh file read once (a URDF may name one mesh for several links).
struct MeshFiles {
  std::string urdf;  // the URDF's path, for the errors
  std::string urdf_dir;
  const std::vector<std::string>* package_paths;
  std::map<std::string, std::shared_ptr<const TriangleMesh>> loaded;
};

/// `link` and `line` (its shape element's) for the error about a mesh too large.
std::optional<Shape> to_shape(const urdf::Collision& c, MeshFiles& files, const std::string& link, int line) {
  Shape s;
  s.origin = to_eigen(c.origin);
  if (!c.geometry) return std::nullopt;
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      s.kind = Shape::Kind::box;
      s.size = {b.dim.x, b.dim.y, b.dim.z};
      return s;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cy = static_cast<const urdf::Cylinder&>(*c.geometry);
      s.kind = Shape::Kind::cylinder;
      s.size = {cy.radius, cy.length, 0};
      return s;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sp = static_cast<const urdf::Sphere&>(*c.geometry);
      s.kind = Shape::Kind::sphere;
      s.size = {sp.radius, 0, 0};
      return s;
    }
    case urdf::Geometry::MESH: {
      const auto& me = static_cast<const urdf::Mesh&>(*c.geometry);
      const auto path = resolve_resource(me.filename, files.urdf_dir, *files.package_paths);
      if (!path) return std::nullopt;  // check_meshes has reported it with its line
      const Eigen::Vector3d scale(me.scale.x, me.scale.y, me.scale.z);
      const std::string key =
          *path + " " + std::to_string(scale.x()) + " " + std::to_string(scale.y()) + " " + std::to_string(scale.z());
      auto& mesh = files.loaded[key];
      // A mesh file's error names the file; the URDF's line says which link's reference it is.
      if (!mesh) {
        try {
          mesh = std::make_shared<const TriangleMesh>(load_mesh(*path, scale));
        } catch (const std::runtime_error& e) {
          throw InputError({files.urdf, line},
                           "link '" + link + "': collision mesh '" + me.filename + "': " + e.what());
        }
      }
      s.kind = Shape::Kind::mesh;
      s.mesh = mesh;
      s.size = mesh->max - mesh->min;
      check_mesh_extent(s.size.maxCoeff(), link, me.filename, line, files.urdf);
      return s;
    }
    default:
      return std::nullopt;
  }
}

struct ChainScore {
  int revolute = 0, prismatic = 0, links = 0;
  /// A chain ezskiros can plan for first: a gripper whose fingers turn (a Robotiq's, two or three revolute joints
  /// each) made its fingertip's chain the longest, of 8 or 9 revolute joints, and the URDF was refused.
  [[nodiscard]] bool plannable() const { return (revolute == 6 || revolute == 7) && prismatic <= 1; }
  [[nodiscard]] auto key() const { return std::tuple(plannable(), revolute, -prismatic, links); }
};

/// The leaf whose chain from the root is one ezskiros plans for (6 or 7 revolute joints, at most one prismatic), then
/// has the most revolute joints, then the fewest prismatic ones (a finger is no tip), then the most links. Several
/// equally long chains: tool0, else the first by name, and a warning naming them.
std::string longest_chain_tip(const urdf::ModelInterface& model, const std::string& path, int robot_line,
                              std::vector<std::string>& warnings) {
  std::vector<std::pair<ChainScore, std::string>> leaves;
  for (const auto& [name, link] : model.links_) {
    if (!link->child_links.empty()) continue;
    ChainScore s;
    for (urdf::LinkConstSharedPtr l = link; l && l->parent_joint; l = l->getParent()) {
      const int type = l->parent_joint->type;
      s.revolute += type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS;
      s.prismatic += type == urdf::Joint::PRISMATIC;
      ++s.links;
    }
    leaves.emplace_back(s, name);
  }
  if (leaves.empty()) throw InputError({path, robot_line}, "no links");
  // Ties: ROS-Industrial's flange frame tool0 first (z out of the flange, where a gripper mounts), then by name.
  std::sort(leaves.begin(), leaves.end(), [](const auto& a, const auto& b) {
    if (a.first.key() != b.first.key()) return a.first.key() > b.first.key();
    if ((a.second == "tool0") != (b.second == "tool0")) return a.second == "tool0";
    return a.second < b.second;
  });
  std::string tied;
  for (const auto& [s, name] : leaves)
    if (s.key() == leaves.front().first.key()) tied += (tied.empty() ? "" : ", ") + name;
  if (tied != leaves.front().second)
    warnings.push_back(path + ": the longest serial chains end at " + tied + "; the tip is " + leaves.front().second +
                       " (--tip chooses another)");
  return leaves.front().second;
}

/// What urdfdom says while it parses, kept instead of printed: it logs through console_bridge to the terminal,
/// which left "Error:   link 'world' is not unique. at line 178 in ./urdf_parser/src/model.cpp" there and the
/// refusal itself without its reason. Installed for one parse; the handler before it is put back.
class UrdfParserLog final : public console_bridge::OutputHandler {
 public:
  UrdfParserLog() : previous_(console_bridge::getOutputHandler()) { console_bridge::useOutputHandler(this); }
  ~UrdfParserLog() override { console_bridge::useOutputHandler(previous_); }
  UrdfParserLog(const UrdfParserLog&) = delete;
  UrdfParserLog& operator=(const UrdfParserLog&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/, int /*line*/) override {
    std::string message = text;
    while (!message.empty() && (message.back() == '.' || message.back() == ' ' || message.back() == '\n'))
      message.pop_back();
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      errors.push_back(message);
    } else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      warnings.push_back(message);
    }
  }

  std::vector<std::string> errors;    // the first says why the description was refused, the next where
  std::vector<std::string> warnings;  // what urdfdom accepted with a warning

 private:
  console_bridge::OutputHandler* previous_;
};

/// Every mesh the URDF names must be found (a collision mesh that is not is an error, a visual one a warning).
void check_meshes(const std::string& path, const UrdfLines& lines, const std::vector<std::string>& package_paths,
                  std::vector<std::string>& warnings) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  for (const UrdfMesh& m : lines.meshes) {
    if (resolve_resource(m.filename, dir, package_paths)) continue;
    const std::string what =
        "link '" + m.link + "': " + (m.collision ? "collision" : "visual") + " mesh '" + m.filename + "' not found" +
        (m.filename.rfind("package://", 0) == 0 ? " (on the package path: --package-path DIR, ROS_PACKAGE_PATH)" : "");
    if (m.collision) throw InputError({path, m.line}, what);
    warnings.push_back(path + ":" + std::to_string(m.line) + ": " + what + "; the link is drawn without it");
  }
}

/// How far all fingers open together: the least travel (upper minus lower limit) among them, with a warning
/// when they differ (each opens only as far as the least, so that no finger is driven past its limit).
double common_finger_travel(const std::vector<JointLimits>& fingers, const std::string& path,
                            std::vector<std::string>& warnings) {
  if (fingers.empty()) return 0;
  const auto travel = [](const JointLimits& f) { return f.upper - f.lower; };
  const auto least = std::min_element(fingers.begin(), fingers.end(),
                                      [&](const auto& a, const auto& b) { return travel(a) < travel(b); });
  const auto most = std::max_element(fingers.begin(), fingers.end(),
                                     [&](const auto& a, const auto& b) { return travel(a) < travel(b); });
  if (travel(*most) - travel(*least) > 1e-9)
    warnings.push_back(path + ": finger joint '" + most->name + "' travels " + number_text(travel(*most)) + " m and '" +
                       least->name + "' " + number_text(travel(*least)) + " m; every finger opens " +
                       number_text(travel(*least)) + " m");
  return travel(*least);
}

}  // namespace

ArmModel ArmModel::from_urdf(const std::string& path, const std::string& tip_name,
                             const std::vector<std::string>& package_paths) {
  // Read once: libxml2 reads it for the lines (and refuses text that is not XML with its line), urdfdom for
  // the model.
  const std::string text = ontology::read_input_file(path, ontology::limits::urdf_bytes);
  const UrdfLines lines = read_urdf_lines(text, path);
  refuse_as_written(lines, path);
  UrdfParserLog parser_log;
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  if (!model) {
    int line = 0;
    for (const std::string& e : parser_log.errors)
      if ((line = lines.named_in(e)) > 0) break;
    throw InputError({path, line}, "not a valid URDF robot description" +
                                       (parser_log.errors.empty() ? "" : ": " + parser_log.errors.front()));
  }
  ArmModel arm;
  arm.source_ = path;
  arm.robot_name_ = model->getName();
  for (const std::string& w : parser_log.warnings) arm.warnings_.push_back(path + ": " + w);
  const std::string tip = tip_name.empty() ? longest_chain_tip(*model, path, lines.robot, arm.warnings_) : tip_name;
  urdf::LinkConstSharedPtr tip_link = model->getLink(tip);
  if (!tip_link) throw InputError({path, 0}, "no link '" + tip + "' (the tool centre point)");
  check_meshes(path, lines, package_paths, arm.warnings_);
  MeshFiles files{path, std::filesystem::path(path).parent_path().string(), &package_paths, {}};

  // The chain base -> tip, then every other link hanging off it (the fingers).
  std::vector<urdf::LinkConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr l = tip_link; l; l = l->getParent()) chain.insert(chain.begin(), l);
  std::map<std::string, int> index;
  int revolute = 0;
  // on_chain: a joint of the chain is planned. Off it, on the tool's side (carried by the chain's last moving
  // joint), a sliding joint is a finger and a turning one is held fixed; off it elsewhere (a torso, a mast),
  // every joint is held fixed.
  auto add_link = [&](const urdf::LinkConstSharedPtr& l, bool on_chain, bool on_tool) {
    Link link;
    link.name = l->name;
    const UrdfLinkLines link_lines = lines.link(l->name);
    check_link_values(*l, link_lines, path);
    for (std::size_t i = 0; i < l->collision_array.size(); ++i)
      if (auto s = to_shape(*l->collision_array[i], files, l->name,
                            i < link_lines.collisions.size() ? link_lines.collisions[i].shape : link_lines.link))
        link.shapes.push_back(*s);
    if (l->collision && l->collision_array.empty())
      if (auto s = to_shape(*l->collision, files, l->name, link_lines.link)) link.shapes.push_back(*s);
    if (l->inertial) {
      link.mass = l->inertial->mass;
      link.com = to_eigen(l->inertial->origin).translation();
      link.inertia << l->inertial->ixx, l->inertial->ixy, l->inertial->ixz, l->inertial->ixy, l->inertial->iyy,
          l->inertial->iyz, l->inertial->ixz, l->inertial->iyz, l->inertial->izz;
    }
    if (const urdf::JointConstSharedPtr j = l->parent_joint) {
      const bool turns = j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS;
      const bool slides = j->type == urdf::Joint::PRISMATIC;
      // A joint of the chain moves, and so does a sliding one on the tool's side (a finger); the others are held
      // fixed, and only their origins are read.
      check_joint_values(*j, (on_chain && (turns || slides)) || (on_tool && slides), lines.joint(j->name), path);
      link.parent = index.at(j->parent_link_name);
      link.origin = to_eigen(j->parent_to_joint_origin_transform);
      // The URDF asks for a unit axis; one that is not is read as its direction, as ROS's KDL parser does.
      link.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z).stableNormalized();
      JointLimits lim{j->name,
                      j->limits ? j->limits->lower : 0,
                      j->limits ? j->limits->upper : 0,
                      j->limits ? j->limits->velocity : 0,
                      kDefaultAcceleration,
                      j->limits ? j->limits->effort : 0};
      if (on_chain && (turns || slides)) {
        link.arm_joint = static_cast<int>(arm.limits_.size());
        link.prismatic = slides;
        if (j->type == urdf::Joint::CONTINUOUS) {
          lim.lower = -3.14159265358979;
          lim.upper = 3.14159265358979;
        }
        revolute += turns;
        arm.limits_.push_back(lim);
      } else if (slides && on_tool) {
        check_finger_travel(*j, lines.joint(j->name), path);
        if (arm.finger_limits_.size() == kMaxFingers)
          throw InputError({path, lines.joint(j->name).joint},
                           "joint '" + j->name + "': more than " + std::to_string(kMaxFingers) +
                               " finger joints (sliding joints off the chain); ezskiros drives at most " +
                               std::to_string(kMaxFingers));
        link.finger = static_cast<int>(arm.finger_limits_.size());
        arm.finger_limits_.push_back(lim);
      } else if (turns && on_tool) {
        arm.warnings_.push_back(path + ": joint '" + j->name + "' off the chain to '" + tip +
                                "' turns; it is held fixed (ezskiros drives sliding fingers)");
      } else if (turns || slides) {
        arm.warnings_.push_back(path + ": joint '" + j->name + "' off the chain to '" + tip +
                                "' does not move with the tool; it is held fixed");
      }
    }
    index[l->name] = static_cast<int>(arm.links_.size());
    arm.links_.push_back(link);
  };
  for (const auto& l : chain) add_link(l, true, false);
  arm.tip_ = index.at(tip);
  // The chain's links the last moving joint carries (the flange, what is bolted to it, the tip).
  std::size_t tool_from = 0;
  for (std::size_t i = 1; i < chain.size(); ++i)
    if (const int type = chain[i]->parent_joint->type;
        type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS || type == urdf::Joint::PRISMATIC)
      tool_from = i;
  // Side branches of the chain, breadth first, all of each: a gripper's fingers may hang off an adapter plate and
  // a gripper base (three links below the flange, they were dropped, and the gripper with them); a camera on a
  // mast beside the base is an obstacle like the rest.
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const bool on_tool = i >= tool_from;
    std::vector<urdf::LinkConstSharedPtr> branch(chain[i]->child_links.begin(), chain[i]->child_links.end());
    for (std::size_t b = 0; b < branch.size(); ++b) {
      const urdf::LinkConstSharedPtr link = branch[b];  // a copy: the insert below may move the vector
      if (index.count(link->name)) continue;
      add_link(link, false, on_tool);
      branch.insert(branch.end(), link->child_links.begin(), link->child_links.end());
    }
  }
  arm.finger_travel_ = common_finger_travel(arm.finger_limits_, path, arm.warnings_);
  const int sliding = arm.dof() - revolute;
  const int tip_line = lines.link(tip).link;
  if (revolute != 6 && revolute != 7)
    throw InputError({path, tip_line}, "the chain to '" + tip + "' has " + std::to_string(revolute) +
                                           " revolute joints; ezskiros plans for 6 or 7");
  if (sliding > 1)
    throw InputError({path, tip_line}, "the chain to '" + tip + "' has " + std::to_string(sliding) +
                                           " prismatic joints; ezskiros plans for at most one (a linear axis)");
  return arm;
}

bool ArmModel::within_limits(const Joints& q) const {
  for (int i = 0; i < dof(); ++i)
    if (q[i] < limits_[static_cast<std::size_t>(i)].lower - 1e-9 ||
        q[i] > limits_[static_cast<std::size_t>(i)].upper + 1e-9)
      return false;
  return true;
}

std::vector<Eigen::Isometry3d> ArmModel::link_frames(const Joints& q, double finger) const {
  std::vector<Eigen::Isometry3d> frames(links_.size(), Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const Link& l = links_[i];
    if (l.parent < 0) continue;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (l.arm_joint >= 0 && l.prismatic) motion.translation() = l.axis * q[l.arm_joint];
    if (l.arm_joint >= 0 && !l.prismatic)
      motion.linear() = Eigen::AngleAxisd(q[l.arm_joint], l.axis).toRotationMatrix();
    if (l.finger >= 0)
      motion.translation() = l.axis * (finger_limits_[static_cast<std::size_t>(l.finger)].lower + finger);
    frames[i] = frames[static_cast<std::size_t>(l.parent)] * l.origin * motion;
  }
  return frames;
}

Eigen::Isometry3d ArmModel::fk(const Joints& q) const {
  return link_frames(q)[static_cast<std::size_t>(tip_)];
}

Jacobian ArmModel::jacobian(const Joints& q) const {
  const auto frames = link_frames(q);
  const Eigen::Vector3d p_tip = frames[static_cast<std::size_t>(tip_)].translation();
  Jacobian jac = Jacobian::Zero(6, dof());
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const Link& l = links_[i];
    if (l.arm_joint < 0) continue;
    // The joint axis in the base frame, through the joint origin (the child link frame's origin).
    const Eigen::Vector3d z = frames[i].linear() * l.axis;
    const Eigen::Vector3d p = frames[i].translation();
    if (l.prismatic) {
      jac.block<3, 1>(0, l.arm_joint) = z;  // a linear axis moves the tip along it and turns nothing
      continue;
    }
    jac.block<3, 1>(0, l.arm_joint) = z.cross(p_tip - p);
    jac.block<3, 1>(3, l.arm_joint) = z;
  }
  return jac;
}

Eigen::Matrix3d ArmModel::flange_mounting() const {
  // The last revolute joint towards the tip turns the flange about its normal, on every serial arm ezskiros
  // plans for; out of the arm is the side of that joint the tip is on.
  int joint = tip_;
  while (joint >= 0 && !(links_[static_cast<std::size_t>(joint)].arm_joint >= 0 &&
                         !links_[static_cast<std::size_t>(joint)].prismatic))
    joint = links_[static_cast<std::size_t>(joint)].parent;
  if (joint < 0) return Eigen::Matrix3d::Identity();
  const auto frames = link_frames(zero());
  const Eigen::Isometry3d& tip = frames[static_cast<std::size_t>(tip_)];
  const Eigen::Isometry3d& at = frames[static_cast<std::size_t>(joint)];
  Eigen::Vector3d out = tip.linear().transpose() * (at.linear() * links_[static_cast<std::size_t>(joint)].axis);
  if ((at.linear() * links_[static_cast<std::size_t>(joint)].axis).dot(tip.translation() - at.translation()) < 0)
    out = -out;
  // Along one of the tip frame's axes (tool0's z, ee_link's x): that axis exactly, so tool0 mounts unturned.
  for (int i = 0; i < 3; ++i)
    if (std::abs(std::abs(out[i]) - 1) < 1e-6) out = Eigen::Vector3d::Unit(i) * (out[i] > 0 ? 1 : -1);
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), out).toRotationMatrix();
}

void ArmModel::mount_parallel_gripper() {
  const int mount = tip_;
  const Eigen::Matrix3d mounting = flange_mounting();
  auto box = [](double x, double y, double z, const Eigen::Vector3d& at) {
    Shape s;
    s.kind = Shape::Kind::box;
    s.size = {x, y, z};
    s.origin.translation() = at;
    return s;
  };
  auto add = [&](const std::string& name, const Eigen::Vector3d& at, double mass) -> Link& {
    Link l;
    l.name = name;
    l.parent = mount;
    l.origin.translation() = at;
    l.mass = mass;
    l.inertia = Eigen::Matrix3d::Identity() * 1e-5;
    links_.push_back(l);
    return links_.back();
  };
  Link& palm = add("ezs_gripper_palm", Eigen::Vector3d::Zero(), 0.3);
  palm.origin.linear() = mounting;
  palm.com = {0, 0, 0.02};
  palm.shapes.push_back(box(0.10, 0.04, 0.04, {0, 0, 0.02}));
  const int palm_index = static_cast<int>(links_.size()) - 1;
  // The fingers and the tcp hang off the palm, a body in the simulation (the tip may be a frame without mass).
  for (int side : {0, 1}) {
    const double sign = side == 0 ? 1 : -1;
    Link& f = add(side == 0 ? "ezs_finger_left" : "ezs_finger_right", {sign * 0.005, 0, 0.065}, 0.05);
    f.parent = palm_index;
    f.finger = static_cast<int>(finger_limits_.size());
    f.axis = {sign, 0, 0};
    f.shapes.push_back(box(0.01, 0.02, 0.05, {sign * 0.005, 0, 0}));
    finger_limits_.push_back({f.name + "_joint", 0, kFingerOpen, 0.1, kDefaultAcceleration, 40});
  }
  finger_travel_ = kFingerOpen;
  add("ezs_tcp", {0, 0, 0.08}, 0).parent = palm_index;  // the palm is what holds, as the demo arm's tool0
  tip_ = static_cast<int>(links_.size()) - 1;
}

void ArmModel::use_convex_hulls() {
  // Each hull about its own centre (ODE's convex geoms need their origin inside), the shape moved to match.
  std::map<const TriangleMesh*, std::pair<std::shared_ptr<const TriangleMesh>, Eigen::Vector3d>> hulls;
  for (Link& l : links_)
    for (Shape& s : l.shapes) {
      if (s.kind != Shape::Kind::mesh) continue;
      auto& [hull, centre] = hulls[s.mesh.get()];
      if (!hull) {
        TriangleMesh h = convex_hull(*s.mesh);
        centre = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < h.vertices.size(); i += 3)
          centre += Eigen::Vector3d(h.vertices[i], h.vertices[i + 1], h.vertices[i + 2]);
        centre /= static_cast<double>(h.vertices.size() / 3);
        for (std::size_t i = 0; i < h.vertices.size(); ++i) h.vertices[i] -= centre[static_cast<int>(i % 3)];
        h.min -= centre;
        h.max -= centre;
        hull = std::make_shared<const TriangleMesh>(std::move(h));
      }
      s.kind = Shape::Kind::convex;
      s.mesh = hull;
      s.origin = s.origin * Eigen::Translation3d(centre);
    }
}

Joints ArmModel::null_space_step(const Jacobian& j, const Eigen::Matrix<double, 6, 6>& jjt, const Joints& q) const {
  // The gradient step of sum ((q_i - mid_i) / range_i)^2, projected by (I - J+ J) so the tip does not move.
  Joints toward_mid(dof());
  for (int i = 0; i < dof(); ++i) {
    const auto& lim = limits_[static_cast<std::size_t>(i)];
    const double range = std::max(lim.upper - lim.lower, 1e-6);
    toward_mid[i] = kNullSpaceGain * ((lim.lower + lim.upper) / 2 - q[i]) / range;
  }
  return toward_mid - j.transpose() * jjt.ldlt().solve(j * toward_mid);
}

std::optional<Joints> ArmModel::solve_from(const Eigen::Isometry3d& target, Joints q) const {
  double lambda = 0.05;
  double last_error = 1e300;
  // A redundant arm goes on stepping once on target: the tip held, the null-space objective pursued.
  std::optional<Joints> on_target;
  int refined = 0;
  for (int iter = 0; iter < 400; ++iter) {
    const Eigen::Isometry3d now = fk(q);
    Eigen::Matrix<double, 6, 1> err;
    err.head<3>() = target.translation() - now.translation();
    const Eigen::AngleAxisd rot(target.linear() * now.linear().transpose());
    err.tail<3>() = rot.axis() * rot.angle();
    if (err.head<3>().norm() < 1e-5 && err.tail<3>().norm() < 1e-4) {
      on_target = q;
      if (dof() <= 6 || ++refined > kNullSpaceSteps) return on_target;
    }
    // Levenberg-Marquardt style damping: less near the solution (fast convergence), more when it got worse.
    const double e = err.norm();
    lambda = e < last_error ? std::max(1e-4, lambda * 0.5) : std::min(1.0, lambda * 4.0);
    last_error = e;
    const Jacobian j = jacobian(q);
    // Damped least squares: dq = J+ e, J+ = J^T (J J^T + lambda^2 I)^-1.
    const Eigen::Matrix<double, 6, 6> jjt =
        j * j.transpose() + lambda * lambda * Eigen::Matrix<double, 6, 6>::Identity();
    Joints dq = j.transpose() * jjt.ldlt().solve(err);
    if (dof() > 6) dq += null_space_step(j, jjt, q);
    const double step = dq.cwiseAbs().maxCoeff();
    if (step > 0.3) dq *= 0.3 / step;
    q += dq;
    for (int i = 0; i < dof(); ++i) {
      const auto& lim = limits_[static_cast<std::size_t>(i)];
      q[i] = std::clamp(q[i], lim.lower, lim.upper);
    }
  }
  return on_target;
}

double ArmModel::reach() const {
  double reach = 0;
  for (const auto& l : links_) reach += l.origin.translation().norm();
  return reach;
}

IkResult ArmModel::ik(const Eigen::Isometry3d& target, const Joints& seed, std::mt19937_64& rng, int attempts) const {
  IkResult r;
  // Beyond the arm's reach no seed helps: say so at once.
  if (const double distance = (target.translation() - base_position()).norm(); distance > reach())
    return {std::nullopt,
            "the target is out of reach (" + number_text(distance) + " m from the base, reach " + number_text(reach()) +
                " m)",
            0};
  Joints q = seed;
  for (r.attempts = 1; r.attempts <= attempts; ++r.attempts) {
    if (auto sol = solve_from(target, q)) {
      r.q = sol;
      return r;
    }
    for (int i = 0; i < dof(); ++i) {
      const auto& lim = limits_[static_cast<std::size_t>(i)];
      q[i] = std::uniform_real_distribution<double>(lim.lower, lim.upper)(rng);
    }
  }
  r.attempts = attempts;
  r.reason =
      "no joint configuration within the limits reaches the target (" + std::to_string(attempts) + " seeds tried)";
  return r;
}

}  // namespace ezs::planner
