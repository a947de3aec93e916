// The ontology as ezskiros understands it: named classes with their super-classes, object and data
// properties with their typing axioms, individuals. Built from the triples of all files of a set; used by the
// header writer (compile time) and by the launch checker (the ontology loaded on the robot).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ezskiros/ontology/diagnostics.hpp"

namespace ezs::ontology {

/// rdfs:domain / rdfs:range: each inner list is one axiom (one class, or the members of an owl:unionOf);
/// several axioms on one property all hold (their intersection). Empty: no constraint.
using TypeConstraint = std::vector<std::vector<std::string>>;

struct ClassInfo {
  std::string iri;
  std::set<std::string> parents;  // named rdfs:subClassOf
  // owl:allValuesFrom restrictions the class is a subclass of: property -> what its values must be
  // (`skiros:Manipulatable rdfs:subClassOf [owl:onProperty skiros:hasA; owl:allValuesFrom skiros:TransformationPose]`).
  std::map<std::string, TypeConstraint> value_restrictions;
  // Every restriction the class is a subclass of that names classes (owl:someValuesFrom, owl:allValuesFrom, a
  // qualified cardinality's owl:onClass): property -> those classes (`cora:Robot ⊑ skiros:hasA some sumo:Device`).
  // What SkiROS2's abstract relations ask; not part of the generated types (nor of the fingerprint).
  std::map<std::string, std::set<std::string>> class_relations;
  std::map<std::string, SourceLoc> parent_where;  // where each subClassOf axiom was written
  std::set<std::string> equivalent;               // named owl:equivalentClass
  std::set<std::string> disjoint;                 // owl:disjointWith
  std::string comment;
  SourceLoc where;  // the declaration, or the first reference if never declared
  bool declared = false;
};

enum class PropertyKind { object, data };

struct PropertyInfo {
  std::string iri;
  PropertyKind kind = PropertyKind::object;
  std::set<std::string> supers;  // rdfs:subPropertyOf
  TypeConstraint domain;
  TypeConstraint range;  // classes for object properties, XSD datatype IRIs for data properties
  std::set<std::string> inverse;
  bool functional = false;
  std::string comment;
  SourceLoc where;
  bool declared = false;
};

struct IndividualInfo {
  std::string iri;
  std::set<std::string> types;
  SourceLoc where;
};

struct OntologyInfo {
  std::string iri;  // empty for a file without an owl:Ontology header
  std::string file;
};

class OntologyModel {
 public:
  std::map<std::string, ClassInfo> classes;
  std::map<std::string, PropertyInfo> properties;
  std::map<std::string, IndividualInfo> individuals;
  std::vector<OntologyInfo> ontologies;
  std::map<std::string, std::string> prefixes;  // namespace IRI -> SkiROS2 prefix

  /// The class that stands for `iri`'s owl:equivalentClass group (the smallest IRI of the group).
  [[nodiscard]] const std::string& canonical(const std::string& iri) const;
  /// Reflexive, transitive rdfs:subClassOf, equivalences included. Unknown IRIs are subclasses of nothing.
  [[nodiscard]] bool is_subclass(const std::string& sub, const std::string& super) const;
  /// Every class `iri` is subsumed by (itself included), canonical IRIs.
  [[nodiscard]] const std::set<std::string>& ancestors(const std::string& iri) const;
  /// Reflexive, transitive rdfs:subPropertyOf.
  [[nodiscard]] bool is_subproperty(const std::string& sub, const std::string& super) const;
  /// The domain (or range) a property's values must satisfy: its own axioms and those of every
  /// super-property (P ⊑ Q and Q's domain D: P(x, y) makes x a D), without axioms implied by others
  /// (cora:robotPart: sumo:Device, not sumo:Device and sumo:Object). For data properties, the range is
  /// the property's own datatype if it has one, else the nearest super-property's.
  [[nodiscard]] TypeConstraint effective_domain(const std::string& property) const;
  [[nodiscard]] TypeConstraint effective_range(const std::string& property) const;
  /// What the values of `property` must be for a subject of class `subject_class`: the owl:allValuesFrom
  /// restrictions of the class and its ancestors on the property or any of its super-properties (the
  /// values of P are values of every Q it is a sub-property of). Empty: no restriction.
  [[nodiscard]] TypeConstraint value_restriction(const std::string& subject_class, const std::string& property) const;
  /// SkiROS2's AbstractConditionRelation: a class `subject_class` is a subclass or a super-class of has a
  /// restriction (class_relations) on `property` or a sub-property of it, naming a class that is a subclass or a
  /// super-class of `object_class`. "Can a cora:Robot skiros:hasA a rparts:GripperEffector?" holds through
  /// `cora:Robot ⊑ skiros:hasA some sumo:Device` and `rparts:GripperEffector ⊑ sumo:Device`.
  [[nodiscard]] bool relates_classes(const std::string& subject_class, const std::string& property,
                                     const std::string& object_class) const;
  /// Classes declared disjoint (directly or through super-classes).
  [[nodiscard]] bool disjoint(const std::string& a, const std::string& b) const;

  [[nodiscard]] std::string curie(const std::string& iri) const;  // "skiros:Product"
  [[nodiscard]] std::optional<std::string> expand(const std::string& curie) const;
  /// A hash of everything the generated types depend on; equal models give equal fingerprints.
  [[nodiscard]] std::uint64_t fingerprint() const;

  /// An entity's typing as one line, for drift checks: the class's parents, or the property's kind,
  /// functional flag, super-properties, domain and range. IRIs (`curies` false) or CURIEs.
  [[nodiscard]] std::string typing(const std::string& iri, bool curies) const;

  // Filled by finish(): equivalence groups and the ancestor closure.
  void finish();

 private:
  [[nodiscard]] TypeConstraint effective_range_uncached(const std::string& property) const;
  std::map<std::string, std::string> canonical_;
  std::map<std::string, std::vector<std::string>> members_;  // canonical -> the other members of its group
  mutable std::map<std::string, TypeConstraint> domain_cache_, range_cache_;
  mutable std::map<std::pair<std::string, std::string>, TypeConstraint> restriction_cache_;  // (class, property)
  mutable std::map<std::string, std::set<std::string>> ancestors_;
};

/// Splits an IRI into namespace (up to and including the last '#' or '/') and local name.
std::pair<std::string, std::string> split_iri(const std::string& iri);

/// True for the IRIs of RDF, RDFS, OWL and XSD themselves (owl:Thing, rdfs:Literal, ...).
bool is_w3c_vocabulary(const std::string& iri);

}  // namespace ezs::ontology
