#include "urdf_values.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/workcell_ranges.hpp"
#include "number_text.hpp"

namespace ezs::planner {

namespace {

namespace range = ontology::workcell;

[[noreturn]] void refuse(const std::string& path, int line, const std::string& message) {
  throw ontology::InputError({path, line}, message);
}

std::string xyz(const urdf::Vector3& v) {
  return number_text(v.x) + " " + number_text(v.y) + " " + number_text(v.z);
}

bool within(double v, double limit) {
  return std::isfinite(v) && std::abs(v) <= limit;
}

void check_position(const urdf::Vector3& p, const std::string& who, const char* element, int line,
                    const std::string& path) {
  if (within(p.x, range::max_position) && within(p.y, range::max_position) && within(p.z, range::max_position)) return;
  refuse(path, line,
         who + ": " + element + " xyz=\"" + xyz(p) + "\": a position is more than " + number_text(range::max_position) +
             " m from the parent's frame (what the simulation holds)");
}

void check_size(double v, const std::string& who, const std::string& written, int line, const std::string& path) {
  if (std::isfinite(v) && v >= range::min_size && v <= range::max_size) return;
  refuse(path, line,
         who + ": collision " + written + ": sizes are from " + number_text(range::min_size) + " to " +
             number_text(range::max_size) + " m (what the simulation holds)");
}

void check_geometry(const urdf::Geometry& g, const std::string& who, int line, const std::string& path) {
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      for (const double v : {b.dim.x, b.dim.y, b.dim.z})
        check_size(v, who, "box size=\"" + xyz(b.dim) + "\"", line, path);
      return;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      const std::string written =
          "cylinder radius=\"" + number_text(c.radius) + "\" length=\"" + number_text(c.length) + "\"";
      check_size(c.radius, who, written, line, path);
      check_size(c.length, who, written, line, path);
      return;
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(g);
      check_size(s.radius, who, "sphere radius=\"" + number_text(s.radius) + "\"", line, path);
      return;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      for (const double v : {m.scale.x, m.scale.y, m.scale.z})
        if (!std::isfinite(v) || v == 0)
          refuse(path, line, who + ": collision mesh scale=\"" + xyz(m.scale) + "\": a scale of 0 flattens it");
      return;
    }
    default:
      return;
  }
}

}  // namespace

void check_link_values(const urdf::Link& link, const UrdfLinkLines& lines, const std::string& path) {
  const std::string who = "link '" + link.name + "'";
  if (const auto& in = link.inertial) {
    if (!std::isfinite(in->mass) || in->mass < 0 || in->mass > range::max_weight)
      refuse(path, lines.mass,
             who + ": mass value=\"" + number_text(in->mass) + "\": a link weighs from 0 to " +
                 number_text(range::max_weight) + " kg (what the simulation holds)");
    const std::pair<const char*, double> entries[] = {{"ixx", in->ixx}, {"ixy", in->ixy}, {"ixz", in->ixz},
                                                      {"iyy", in->iyy}, {"iyz", in->iyz}, {"izz", in->izz}};
    for (const auto& [name, v] : entries)
      if (!within(v, range::max_inertia))
        refuse(path, lines.inertia,
               who + ": inertia " + name + "=\"" + number_text(v) + "\": an entry is within " +
                   number_text(range::max_inertia) + " kg m^2 (what the simulation holds)");
    check_position(in->origin.position, who, "inertial origin", lines.inertial_origin, path);
  }
  // urdfdom's collision_array is the <collision> elements in the order written, as lines.collisions.
  for (std::size_t i = 0; i < link.collision_array.size(); ++i) {
    const auto& c = link.collision_array[i];
    if (!c) continue;
    const UrdfLinkLines::Collision at =
        i < lines.collisions.size() ? lines.collisions[i] : UrdfLinkLines::Collision{lines.link, lines.link};
    check_position(c->origin.position, who, "collision origin", at.origin, path);
    if (c->geometry) check_geometry(*c->geometry, who, at.shape, path);
  }
}

void check_joint_values(const urdf::Joint& joint, bool moves, const UrdfJointLines& lines, const std::string& path) {
  const std::string who = "joint '" + joint.name + "'";
  check_position(joint.parent_to_joint_origin_transform.position, who, "origin", lines.origin, path);
  const bool turns = joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS;
  const bool slides = joint.type == urdf::Joint::PRISMATIC;
  if (!moves || (!turns && !slides)) return;
  const urdf::Vector3& a = joint.axis;
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(a.z) ||
      std::max({std::abs(a.x), std::abs(a.y), std::abs(a.z)}) < 1e-9)
    refuse(path, lines.axis,
           who + ": axis xyz=\"" + xyz(a) + "\" is no direction: the joint " +
               (turns ? "turns about" : "slides along") + " its axis");
  const auto& lim = joint.limits;
  if (!lim)
    refuse(path, lines.joint,
           who +
               " has no <limit effort=\"...\" velocity=\"...\"/>: the planner times each motion by the joints' "
               "velocity limits, and the simulated motor pushes with the effort");
  if (!std::isfinite(lim->velocity) || lim->velocity <= 0)
    refuse(path, lines.limit,
           who + ": limit velocity=\"" + number_text(lim->velocity) + "\" is not positive: the joint could never move");
  if (!std::isfinite(lim->effort) || lim->effort <= 0)
    refuse(path, lines.limit,
           who + ": limit effort=\"" + number_text(lim->effort) + "\" is not positive: its motor could not move it");
  if (joint.type == urdf::Joint::CONTINUOUS) return;  // turns without end: its lower and upper are not read
  for (const double v : {lim->lower, lim->upper})
    if (!within(v, range::max_joint_travel))
      refuse(path, lines.limit,
             who + ": limit " + number_text(v) + " is more than " + number_text(range::max_joint_travel) +
                 (turns ? " rad" : " m") + " from the joint's zero");
  if (lim->lower > lim->upper)
    refuse(
        path, lines.limit,
        who + ": limit lower=\"" + number_text(lim->lower) + "\" is above upper=\"" + number_text(lim->upper) + "\"");
}

void check_finger_travel(const urdf::Joint& joint, const UrdfJointLines& lines, const std::string& path) {
  // check_joint_values refused a finger without <limit>, and a lower limit above the upper one, already.
  const auto& lim = *joint.limits;
  if (lim.upper > lim.lower) return;
  refuse(path, lines.limit,
         "joint '" + joint.name + "': limit lower=\"" + number_text(lim.lower) + "\" upper=\"" +
             number_text(lim.upper) +
             "\": a finger that cannot open (a finger opens from its lower limit, closed, to its upper limit)");
}

void check_mesh_extent(double extent, const std::string& link, const std::string& filename, int line,
                       const std::string& path) {
  if (std::isfinite(extent) && extent <= range::max_size) return;
  refuse(path, line,
         "link '" + link + "': collision mesh '" + filename + "' is " + number_text(extent) +
             " m across as scaled: sizes are up to " + number_text(range::max_size) + " m (what the simulation holds)");
}

}  // namespace ezs::planner
