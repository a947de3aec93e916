#include "ezskiros/planner/srdf.hpp"

#include <libxml/tree.h>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/input_file.hpp"
#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/ontology/xml_lines.hpp"

namespace ezs::planner {

namespace {

using ontology::InputError;
using ontology::xml_attribute;
using ontology::xml_is_element;
using ontology::xml_line;

/// The attribute `name` of rule element `n`, refused when it is missing or empty.
std::string required_link(const xmlNode* n, const char* name, const std::string& path) {
  std::string value = xml_attribute(n, name);
  if (value.empty())
    throw InputError({path, xml_line(n)}, "<" + std::string(reinterpret_cast<const char*>(n->name)) + "> without a " +
                                              name + " attribute: it names no link");
  return value;
}

}  // namespace

Srdf read_srdf(const std::string& path) {
  // The same size limit as the URDF it describes: an SRDF lists at most every pair of that robot's links.
  const std::string text = ontology::read_input_file(path, ontology::limits::urdf_bytes);
  const ontology::XmlDocument doc = ontology::read_xml(text, path);
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  if (root == nullptr || !xml_is_element(root, "robot"))
    throw InputError({path, root != nullptr ? xml_line(root) : 0},
                     "not an SRDF: its root element is not <robot> (MoveIt's semantic robot description)");
  Srdf srdf;
  srdf.path = path;
  srdf.robot = xml_attribute(root, "name");
  srdf.robot_line = xml_line(root);
  using Kind = SrdfCollisionRule::Kind;
  for (const xmlNode* c = root->children; c != nullptr; c = c->next) {
    if (xml_is_element(c, "disable_collisions") || xml_is_element(c, "enable_collisions")) {
      srdf.rules.push_back({xml_is_element(c, "disable_collisions") ? Kind::disable : Kind::enable,
                            required_link(c, "link1", path), required_link(c, "link2", path), xml_line(c)});
    } else if (xml_is_element(c, "disable_default_collisions")) {
      srdf.rules.push_back({Kind::disable_default, required_link(c, "link", path), {}, xml_line(c)});
    }
  }
  return srdf;
}

}  // namespace ezs::planner
