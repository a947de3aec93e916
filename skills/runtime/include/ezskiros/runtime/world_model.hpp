// The world model (docs/architecture.md#running-skills): typed elements with SkiROS2-style ids, labels, data properties
// and relations, indexed by class (subclass closure, through the ontology) and by property (sub-properties expanded).
// The ontology is the one loaded at launch.
#pragma once

#include <algorithm>
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "ezskiros/ontology/ontology_model.hpp"

namespace ezs::runtime {

struct Literal {
  std::string lexical;
  std::string datatype;  // an XSD IRI, or empty for a plain literal
  friend bool operator==(const Literal&, const Literal&) = default;
};

struct DataValue {
  std::string property;  // IRI
  Literal value;
  int line = 0;
  friend bool operator==(const DataValue& a, const DataValue& b) {
    return a.property == b.property && a.value == b.value;
  }
};

struct Element {
  std::string id;    // the element's IRI (shown as a CURIE: skiros:Product-3)
  std::string type;  // its class IRI (the most specific of its rdf:types)
  std::vector<std::string> other_types;
  std::string label;
  std::vector<DataValue> data;
  int line = 0;  // where it was declared in the scene file
  /// The same element: data values compare as a set (their order is not part of the model).
  friend bool operator==(const Element& a, const Element& b) {
    if (a.id != b.id || a.type != b.type || a.other_types != b.other_types || a.label != b.label ||
        a.data.size() != b.data.size())
      return false;
    for (const auto& d : a.data)
      if (std::count(a.data.begin(), a.data.end(), d) != std::count(b.data.begin(), b.data.end(), d)) return false;
    return true;
  }
};

struct Relation {
  std::string subject, property, object;  // IRIs
  int line = 0;
  friend bool operator<(const Relation& a, const Relation& b) {
    return std::tie(a.subject, a.property, a.object) < std::tie(b.subject, b.property, b.object);
  }
  friend bool operator==(const Relation& a, const Relation& b) {
    return a.subject == b.subject && a.property == b.property && a.object == b.object;
  }
};

class WorldModel {
 public:
  explicit WorldModel(const ontology::OntologyModel& ontology) : ontology_(&ontology) {}

  [[nodiscard]] const ontology::OntologyModel& ontology() const { return *ontology_; }

  // ---- elements --------------------------------------------------------------------------------------
  /// Adds an element; an empty id gets the next SkiROS2-style id of its class (skiros:Product-7).
  const Element& add(Element e);
  /// Replaces the element with the same id (its relations are kept). False if there is none.
  bool update(const Element& e);
  /// Removes the element and every relation it takes part in. False if there is none.
  bool remove(const std::string& id);
  [[nodiscard]] const Element* find(const std::string& id) const;
  [[nodiscard]] std::size_t size() const { return elements_.size(); }
  [[nodiscard]] const std::map<std::string, Element>& elements() const { return elements_; }
  /// Elements of `class_iri` or a subclass of it, in id order.
  [[nodiscard]] std::vector<const Element*> of_class(const std::string& class_iri) const;
  /// The element's class is `class_iri` or a subclass of it.
  [[nodiscard]] bool is_a(const Element& e, const std::string& class_iri) const;

  // ---- data properties -------------------------------------------------------------------------------
  /// The values of `property` (or a sub-property) on the element.
  [[nodiscard]] std::vector<const DataValue*> values(const Element& e, const std::string& property) const;
  /// Sets a functional data value (replacing the previous ones of that property).
  bool set_value(const std::string& id, const std::string& property, Literal value);

  // ---- relations -------------------------------------------------------------------------------------
  bool relate(const std::string& subject, const std::string& property, const std::string& object, int line = 0);
  bool unrelate(const std::string& subject, const std::string& property, const std::string& object);
  /// `subject property object`, or a sub-property of it, holds.
  [[nodiscard]] bool holds(const std::string& subject, const std::string& property, const std::string& object) const;
  /// Objects x with `subject property x` (sub-properties expanded), in id order.
  [[nodiscard]] std::vector<std::string> objects(const std::string& subject, const std::string& property) const;
  /// Subjects x with `x property object` (sub-properties expanded), in id order.
  [[nodiscard]] std::vector<std::string> subjects(const std::string& property, const std::string& object) const;
  [[nodiscard]] const std::set<Relation>& relations() const { return relations_; }
  /// The relations with `subject` as subject.
  [[nodiscard]] std::vector<const Relation*> relations_of(const std::string& subject) const;

  /// The element id as a CURIE of the ontology's prefixes (skiros:Product-3).
  [[nodiscard]] std::string curie(const std::string& iri) const { return ontology_->curie(iri); }
  /// An id written as a CURIE, an IRI or an IRI in angle brackets, as an IRI (empty if the prefix is unknown).
  [[nodiscard]] std::string expand(const std::string& id) const;

  friend bool operator==(const WorldModel& a, const WorldModel& b) {
    return a.elements_ == b.elements_ && a.relations_ == b.relations_;
  }

 private:
  const ontology::OntologyModel* ontology_;
  std::map<std::string, Element> elements_;
  std::set<Relation> relations_;
  std::map<std::string, std::set<std::string>> by_class_;  // exact class IRI -> element ids
  std::multimap<std::string, const Relation*> by_subject_;
  std::multimap<std::string, const Relation*> by_object_;
  std::map<std::string, int> next_index_;  // class IRI -> next SkiROS2 id number

  /// `property` and its sub-properties (the ones a query for `property` must include).
  [[nodiscard]] const std::set<std::string>& sub_properties(const std::string& property) const;
  mutable std::map<std::string, std::set<std::string>> sub_properties_;
  void index(const Element& e);
  void unindex(const Element& e);
};

}  // namespace ezs::runtime
