// The RDF triples of one file, as both readers (RDF/XML and Turtle) produce them. The ontology builder
// interprets them; nothing downstream knows which syntax a file was written in.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ezs::ontology {

struct Term {
  enum class Kind { iri, blank, literal };
  Kind kind = Kind::iri;
  std::string value;     // the IRI, the blank node id (unique across files), or the lexical form
  std::string datatype;  // literals only; empty for a plain literal
  std::string lang;      // literals only

  [[nodiscard]] bool is_iri() const { return kind == Kind::iri; }
  [[nodiscard]] bool is_blank() const { return kind == Kind::blank; }
  [[nodiscard]] bool is_literal() const { return kind == Kind::literal; }
  friend bool operator==(const Term&, const Term&) = default;
};

struct Triple {
  Term subject, predicate, object;
  int line = 0;  // where the statement was written (RDF/XML: the element's line; Turtle: 0 if unknown)
};

struct RdfGraph {
  std::string file;  // the path it was read from, for messages
  std::vector<Triple> triples;
  std::size_t named_graph_triples = 0;  // N-Quads/TriG statements outside the default graph, not in `triples`
};

namespace vocab {
inline constexpr const char* rdf = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
inline constexpr const char* rdfs = "http://www.w3.org/2000/01/rdf-schema#";
inline constexpr const char* owl = "http://www.w3.org/2002/07/owl#";
inline constexpr const char* xsd = "http://www.w3.org/2001/XMLSchema#";
inline constexpr const char* xml = "http://www.w3.org/XML/1998/namespace";
}  // namespace vocab

/// Resolves `ref` against `base` (RFC 3986 section 5.2, with dot-segment removal).
std::string resolve_iri(const std::string& base, const std::string& ref);

/// The base IRI of a file read without one: file:// and its absolute path.
std::string file_base_iri(const std::string& path);

}  // namespace ezs::ontology
