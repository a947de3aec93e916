#include "ezskiros/runtime/scene_io.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "ezskiros/ontology/atomic_file.hpp"
#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/limits.hpp"

namespace ezs::runtime {

namespace {

const std::string kRdf = ontology::vocab::rdf;
const std::string kRdfs = ontology::vocab::rdfs;
const std::string kOwl = ontology::vocab::owl;

bool is_schema_type(const std::string& t) {
  static const std::set<std::string> schema = {kOwl + "Class",
                                               kOwl + "class",  // not OWL, but what SkiROS2 writes for skills
                                               kRdfs + "Class",
                                               kOwl + "ObjectProperty",
                                               kOwl + "DatatypeProperty",
                                               kOwl + "AnnotationProperty",
                                               kOwl + "Ontology",
                                               kOwl + "FunctionalProperty",
                                               kRdf + "Property",
                                               kOwl + "TransitiveProperty",
                                               kOwl + "SymmetricProperty",
                                               kOwl + "Restriction"};
  return schema.count(t) != 0;
}

}  // namespace

void add_scene_graph(WorldModel& world, const ontology::RdfGraph& scene) {
  // Group the triples by subject, keeping the file order of subjects and of their statements.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const ontology::Triple*>> by_subject;
  for (const auto& t : scene.triples) {
    if (!t.subject.is_iri()) continue;
    auto [it, inserted] = by_subject.try_emplace(t.subject.value);
    if (inserted) order.push_back(t.subject.value);
    it->second.push_back(&t);
  }
  if (order.size() > ontology::limits::scene_elements) {
    const auto& first_over = by_subject[order[ontology::limits::scene_elements]];
    throw ontology::InputError({scene.file, first_over.front()->line},
                               "a scene of " + std::to_string(order.size()) + " subjects; " +
                                   ontology::limits::limit_text(ontology::limits::scene_elements));
  }
  const ontology::OntologyModel& onto = world.ontology();
  std::vector<std::tuple<std::string, std::string, std::string, int>> relations;
  for (const auto& subject : order) {
    const auto& triples = by_subject[subject];
    std::vector<std::string> types;
    bool schema = false;
    for (const auto* t : triples) {
      if (t->predicate.value != kRdf + "type" || !t->object.is_iri()) continue;
      if (t->object.value == kOwl + "NamedIndividual") continue;
      if (is_schema_type(t->object.value))
        schema = true;
      else
        types.push_back(t->object.value);
    }
    if (types.empty() || (schema && types.empty())) continue;
    // The most specific type is the element's class; the others are kept.
    std::sort(types.begin(), types.end());
    types.erase(std::unique(types.begin(), types.end()), types.end());
    auto most_specific = std::find_if(types.begin(), types.end(), [&](const std::string& a) {
      return std::all_of(types.begin(), types.end(), [&](const std::string& b) { return onto.is_subclass(a, b); });
    });
    Element e;
    e.id = subject;
    e.type = most_specific != types.end() ? *most_specific : types.front();
    for (const auto& t : types)
      if (t != e.type) e.other_types.push_back(t);
    e.line = triples.front()->line;
    for (const auto* t : triples) {
      if (t->predicate.value == kRdf + "type") continue;
      // Schema statements (rdfs:subClassOf, owl:...) describe classes, not the scene: the ontology has them.
      if (ontology::is_w3c_vocabulary(t->predicate.value) && t->predicate.value != kRdfs + "label") continue;
      if (t->object.is_literal()) {
        if (t->predicate.value == kRdfs + "label")
          e.label = t->object.value;
        else
          e.data.push_back({t->predicate.value, {t->object.value, t->object.datatype}, t->line});
      } else if (t->object.is_iri()) {
        relations.emplace_back(subject, t->predicate.value, t->object.value, t->line);
      }
    }
    world.add(std::move(e));
  }
  for (const auto& [s, p, o, line] : relations) world.relate(s, p, o, line);
}

namespace {

bool pn_local_ok(const std::string& local) {
  if (local.empty() || local.back() == '.' || local.front() == '-' || local.front() == '.') return false;
  return std::all_of(local.begin(), local.end(), [](unsigned char c) {
    return std::isalnum(c) != 0 || c == '_' || c == '-' || c == '.' || c >= 0x80;
  });
}

std::string escape_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04X", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string escape_iri(const std::string& iri) {
  std::string out = "<";
  for (unsigned char c : iri) {
    if (c <= 0x20 || c == '<' || c == '>' || c == '"' || c == '{' || c == '}' || c == '|' || c == '^' || c == '`' ||
        c == '\\') {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04X", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + ">";
}

class TurtleWriter {
 public:
  explicit TurtleWriter(const ontology::OntologyModel& onto) {
    prefixes_ = {{kRdf, "rdf"}, {kRdfs, "rdfs"}, {kOwl, "owl"}, {ontology::vocab::xsd, "xsd"}};
    for (const auto& [ns, p] : onto.prefixes) prefixes_.emplace(ns, p);
  }
  std::string term(const std::string& iri) {
    const auto [ns, local] = ontology::split_iri(iri);
    auto it = prefixes_.find(ns);
    if (it != prefixes_.end() && pn_local_ok(local)) {
      used_.insert(ns);
      return it->second + ":" + local;
    }
    return escape_iri(iri);
  }
  std::string literal(const Literal& l) {
    std::string out = escape_string(l.lexical);
    if (!l.datatype.empty()) out += "^^" + term(l.datatype);
    return out;
  }
  [[nodiscard]] std::string header() const {
    std::ostringstream h;
    std::vector<std::pair<std::string, std::string>> sorted;
    for (const auto& ns : used_) sorted.emplace_back(prefixes_.at(ns), ns);
    std::sort(sorted.begin(), sorted.end());
    for (const auto& [p, ns] : sorted) h << "@prefix " << p << ": " << escape_iri(ns) << " .\n";
    return h.str() + "\n";
  }

 private:
  std::map<std::string, std::string> prefixes_;
  std::set<std::string> used_;
};

}  // namespace

std::string scene_turtle(const WorldModel& world) {
  TurtleWriter w(world.ontology());
  std::ostringstream body;
  for (const auto& [id, e] : world.elements()) {
    body << w.term(id) << " a " << w.term(e.type);
    for (const auto& t : e.other_types) body << ", " << w.term(t);
    body << ", " << w.term(kOwl + "NamedIndividual");
    if (!e.label.empty()) body << " ;\n    " << w.term(kRdfs + "label") << " " << w.literal({e.label, ""});
    std::vector<const DataValue*> data;
    for (const auto& d : e.data) data.push_back(&d);
    std::stable_sort(data.begin(), data.end(), [](auto* a, auto* b) { return a->property < b->property; });
    for (const auto* d : data) body << " ;\n    " << w.term(d->property) << " " << w.literal(d->value);
    for (const auto* r : world.relations_of(id)) body << " ;\n    " << w.term(r->property) << " " << w.term(r->object);
    body << " .\n\n";
  }
  const std::string b = body.str();
  return w.header() + b;
}

void save_scene(const WorldModel& world, const std::string& path) {
  ontology::write_atomically(path, scene_turtle(world), "the scene (the previous file is kept)");
}

}  // namespace ezs::runtime
