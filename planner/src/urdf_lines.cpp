#include "ezskiros/planner/urdf_lines.hpp"

#include <libxml/tree.h>

#include "ezskiros/ontology/xml_lines.hpp"

namespace ezs::planner {

namespace {

using ontology::xml_attribute;
using ontology::xml_is_element;
using ontology::xml_line;

/// The line of `n`'s first child element called `name`, else `otherwise`.
int child_line(const xmlNode* n, const char* name, int otherwise) {
  for (const xmlNode* c = n->children; c != nullptr; c = c->next)
    if (xml_is_element(c, name)) return xml_line(c);
  return otherwise;
}

void collect_meshes(const xmlNode* n, const std::string& link, bool collision, std::vector<UrdfMesh>& out) {
  for (const xmlNode* c = n; c != nullptr; c = c->next) {
    if (c->type != XML_ELEMENT_NODE) continue;
    std::string here = link;
    bool in_collision = collision;
    if (xml_is_element(c, "link")) here = xml_attribute(c, "name");
    if (xml_is_element(c, "collision")) in_collision = true;
    if (xml_is_element(c, "visual")) in_collision = false;
    if (xml_is_element(c, "mesh")) out.push_back({here, xml_attribute(c, "filename"), xml_line(c), in_collision});
    collect_meshes(c->children, here, in_collision, out);
  }
}

/// The first of xacro's elements or expressions under `n`, in document order.
void find_xacro(const xmlNode* n, UrdfLines& lines) {
  for (const xmlNode* c = n; c != nullptr && lines.xacro.empty(); c = c->next) {
    if (c->type != XML_ELEMENT_NODE) continue;
    const std::string name = reinterpret_cast<const char*>(c->name);
    if (c->ns != nullptr && ((c->ns->href != nullptr && xmlStrstr(c->ns->href, BAD_CAST "wiki/xacro") != nullptr) ||
                             (c->ns->prefix != nullptr && xmlStrcmp(c->ns->prefix, BAD_CAST "xacro") == 0))) {
      lines.xacro = "<xacro:" + name + ">";
      lines.xacro_line = xml_line(c);
      return;
    }
    for (const xmlAttr* a = c->properties; a != nullptr; a = a->next) {
      const std::string value = xml_attribute(c, reinterpret_cast<const char*>(a->name));
      if (value.find("${") != std::string::npos || value.find("$(") != std::string::npos) {
        lines.xacro = name + " " + reinterpret_cast<const char*>(a->name) + "=\"" + value + "\"";
        lines.xacro_line = xml_line(c);
        return;
      }
    }
    find_xacro(c->children, lines);
  }
}

UrdfLinkLines link_lines(const xmlNode* link) {
  UrdfLinkLines l;
  l.link = l.mass = l.inertia = l.inertial_origin = xml_line(link);
  for (const xmlNode* c = link->children; c != nullptr; c = c->next) {
    if (xml_is_element(c, "inertial")) {
      const int at = xml_line(c);
      l.mass = child_line(c, "mass", at);
      l.inertia = child_line(c, "inertia", at);
      l.inertial_origin = child_line(c, "origin", at);
    } else if (xml_is_element(c, "collision")) {
      UrdfLinkLines::Collision k{xml_line(c), xml_line(c)};
      k.origin = child_line(c, "origin", k.origin);
      for (const xmlNode* g = c->children; g != nullptr; g = g->next)
        if (xml_is_element(g, "geometry")) {
          k.shape = xml_line(g);
          for (const xmlNode* s = g->children; s != nullptr; s = s->next)
            if (s->type == XML_ELEMENT_NODE) {
              k.shape = xml_line(s);
              break;
            }
        }
      l.collisions.push_back(k);
    }
  }
  return l;
}

/// The `link` attribute of `n`'s first child element called `name`.
std::string child_link(const xmlNode* n, const char* name) {
  for (const xmlNode* c = n->children; c != nullptr; c = c->next)
    if (xml_is_element(c, name)) return xml_attribute(c, "link");
  return {};
}

UrdfJointLines joint_lines(const xmlNode* joint) {
  const int at = xml_line(joint);
  return {at,
          child_line(joint, "origin", at),
          child_line(joint, "axis", at),
          child_line(joint, "limit", at),
          child_link(joint, "parent"),
          child_link(joint, "child")};
}

/// The names quoted in `message`, in order: 'a' and [a], as urdfdom writes them.
std::vector<std::string> quoted_names(const std::string& message) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < message.size(); ++i) {
    const char close = message[i] == '\'' ? '\'' : message[i] == '[' ? ']' : '\0';
    if (close == '\0') continue;
    const std::size_t end = message.find(close, i + 1);
    if (end == std::string::npos) break;
    names.push_back(message.substr(i + 1, end - i - 1));
    i = end;
  }
  return names;
}

}  // namespace

UrdfLinkLines UrdfLines::link(const std::string& name) const {
  if (const auto it = links.find(name); it != links.end()) return it->second;
  return {robot, robot, robot, robot, {}};
}

UrdfJointLines UrdfLines::joint(const std::string& name) const {
  if (const auto it = joints.find(name); it != joints.end()) return it->second;
  return {robot, robot, robot, robot, {}, {}};
}

int UrdfLines::named_in(const std::string& message) const {
  for (const std::string& name : quoted_names(message)) {
    if (const auto it = links.find(name); it != links.end()) return it->second.link;
    if (const auto it = joints.find(name); it != joints.end()) return it->second.joint;
  }
  return 0;
}

UrdfLines read_urdf_lines(const std::string& text, const std::string& path) {
  const ontology::XmlDocument doc = ontology::read_xml(text, path);
  UrdfLines lines;
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  if (root == nullptr) return lines;
  lines.robot = xml_line(root);
  for (const xmlNode* c = root->children; c != nullptr; c = c->next) {
    if (xml_is_element(c, "link")) lines.links[xml_attribute(c, "name")] = link_lines(c);
    if (xml_is_element(c, "joint")) lines.joints[xml_attribute(c, "name")] = joint_lines(c);
  }
  collect_meshes(root, "", false, lines.meshes);
  find_xacro(root, lines);
  return lines;
}

}  // namespace ezs::planner
