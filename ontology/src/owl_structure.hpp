// OWL 2's structural form (the functional-syntax tree that OWL Functional Syntax writes as text and OWL/XML
// as elements), and its mapping to RDF triples (W3C "OWL 2 Mapping to RDF Graphs", section 2). Both readers
// parse into an OwlNode tree and hand it here, so one mapping serves both and the builder sees triples only.
#pragma once

#include <string>
#include <vector>

#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs::ontology {

/// A construct (`SubClassOf`, `ObjectSomeValuesFrom`, `Declaration`, `Class` inside a declaration, ...)
/// with its arguments in the order the syntax gives them, or a term (an IRI, a blank node, a literal) when
/// `construct` is empty. An entity used in an expression is a term: `SubClassOf(:A :B)` has two term
/// arguments, in both syntaxes.
struct OwlNode {
  std::string construct;
  Term term;
  std::vector<OwlNode> args;
  int line = 0;

  [[nodiscard]] bool is_term() const { return construct.empty(); }
};

/// Maps `ontology` (construct "Ontology": its IRI and version IRI as leading terms, then Import,
/// Annotation and axiom nodes) to triples appended to `graph`. Axiom annotations are not kept (they need
/// owl:Axiom reification, which nothing in ezskiros reads); SWRL rules (DLSafeRule) have no RDF mapping in
/// OWL 2 and are skipped. Throws InputError (graph.file, the node's line) for a construct OWL 2 does not
/// define or one with the wrong arguments.
void map_owl_to_rdf(const OwlNode& ontology, RdfGraph& graph);

}  // namespace ezs::ontology
