#include <libxml/parser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/input_file.hpp"
#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/ontology/xml_lines.hpp"
#include "ezskiros/runtime/task.hpp"

namespace ezs::runtime {

namespace {

using ontology::xml_attribute;

std::string str(const xmlChar* s) {
  return s == nullptr ? std::string() : reinterpret_cast<const char*>(s);
}

const std::map<std::string, node_kind>& processors() {
  static const std::map<std::string, node_kind> p = {
      {"sequence", node_kind::sequence},           {"sequence_star", node_kind::sequence_star},
      {"selector", node_kind::selector},           {"selector_star", node_kind::selector_star},
      {"parallel_ff", node_kind::parallel_ff},     {"parallel_fs", node_kind::parallel_fs},
      {"retry_on_fail", node_kind::retry_on_fail}, {"no_fail", node_kind::no_fail}};
  return p;
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  Task task(xmlNode* root) {
    Task t;
    t.file = file_;
    t.line = line(root);
    if (str(root->name) != "task") fail(root, "the root element is <" + str(root->name) + ">, not <task>");
    t.name = xml_attribute(root, "name");
    if (t.name.empty()) fail(root, "<task> needs a name attribute");
    std::vector<xmlNode*> body;
    for (xmlNode* c = root->children; c != nullptr; c = c->next) {
      if (c->type != XML_ELEMENT_NODE) continue;
      if (str(c->name) == "param") {
        TaskParam p{xml_attribute(c, "name"), xml_attribute(c, "type"), xml_attribute(c, "value"), line(c)};
        if (p.name.empty() || p.value.empty()) fail(c, "<param> needs name and value attributes");
        t.params.push_back(p);
      } else {
        body.push_back(c);
      }
    }
    if (body.size() != 1)
      fail(root,
           "<task> must hold exactly one tree (a processor or a <skill>), it holds " + std::to_string(body.size()));
    t.root = node(body.front(), 0);
    return t;
  }

 private:
  std::string file_;

  [[noreturn]] void fail(const xmlNode* n, const std::string& message) const {
    throw ontology::InputError({file_, line(n)}, message);
  }
  static int line(const xmlNode* n) { return ontology::xml_line(n); }

  TaskNode node(xmlNode* n, int depth) {
    if (depth > 64) fail(n, "the tree is nested more than 64 levels deep");
    TaskNode out;
    out.line = line(n);
    const std::string name = str(n->name);
    if (name == "skill") {
      out.kind = node_kind::skill;
      for (xmlAttr* a = n->properties; a != nullptr; a = a->next) {
        xmlChar* v = xmlNodeListGetString(n->doc, a->children, 1);
        const std::string key = str(a->name), value = str(v);
        xmlFree(v);
        if (key == "type")
          out.skill = value;
        else
          out.args.push_back({key, value, out.line});
      }
      if (out.skill.empty()) fail(n, "<skill> needs a type attribute (the skill's name)");
      for (xmlNode* c = n->children; c != nullptr; c = c->next)
        if (c->type == XML_ELEMENT_NODE) fail(c, "<skill> holds no elements; a compound skill's tree is its own");
      return out;
    }
    auto it = processors().find(name);
    if (it == processors().end()) {
      fail(n, "unknown element <" + name +
                  ">; expected <skill> or a processor (sequence, sequence_star, selector, selector_star, parallel_ff, "
                  "parallel_fs, retry_on_fail, no_fail)");
    }
    out.kind = it->second;
    if (out.kind == node_kind::retry_on_fail) {
      const std::string count = xml_attribute(n, "n");
      char* end = nullptr;
      const long v = std::strtol(count.c_str(), &end, 10);
      if (count.empty() || *end != '\0' || v < 0 || v > max_retries)
        fail(n, "<retry_on_fail> needs n=\"<0.." + std::to_string(max_retries) +
                    ">\" [docs/troubleshooting.md#retry-count]");
      out.retries = static_cast<int>(v);
    }
    for (xmlNode* c = n->children; c != nullptr; c = c->next)
      if (c->type == XML_ELEMENT_NODE) out.children.push_back(node(c, depth + 1));
    if ((out.kind == node_kind::retry_on_fail || out.kind == node_kind::no_fail) && out.children.size() != 1)
      fail(n, "<" + name + "> holds exactly one child");
    return out;
  }
};

}  // namespace

namespace {

constexpr std::size_t kMaxTaskBytes = ontology::limits::task_bytes;

int line_at(const std::string& text, std::size_t pos) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

}  // namespace

const char* processor_name(node_kind k) {
  // The names are the task-file spellings, so they come from the reader's own table.
  if (k == node_kind::unset) return "unset";  // ezs::unset, in expand() only
  for (const auto& [name, kind] : processors())
    if (kind == k) return name.c_str();
  return "skill";
}

Task read_task_text(const std::string& text, const std::string& name) {
  if (text.size() > kMaxTaskBytes)
    throw ontology::InputError({name, 0}, "a task file of " + std::to_string(text.size()) + " bytes; " +
                                              ontology::limits::limit_text(kMaxTaskBytes));
  // Entities expand inside attribute values however libxml2 is configured, and one 100 KB entity referenced
  // thousands of times costs minutes: a task file has no use for them, so none is read.
  if (const auto at = text.find("<!ENTITY"); at != std::string::npos)
    throw ontology::InputError({name, line_at(text, at)},
                               "task files take no entity declarations (<!ENTITY ...>): write the values out");
  const ontology::XmlDocument doc = ontology::read_xml(text, name);
  xmlNode* root = xmlDocGetRootElement(doc.get());
  if (root == nullptr) throw ontology::InputError({name, 0}, "no root element");
  return Reader(name).task(root);
}

Task read_task(const std::string& path) {
  return read_task_text(ontology::read_input_file(path, ontology::limits::task_bytes), path);
}

}  // namespace ezs::runtime
