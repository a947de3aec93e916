// The RDF syntaxes ezskiros reads, and how a file's syntax is recognised: by its content, the extension
// only telling apart syntaxes the content cannot (N-Triples is also Turtle).
#pragma once

#include <string>

namespace ezs::ontology {

enum class RdfFormat { rdf_xml, owl_xml, turtle, trig, n_triples, n_quads, owl_functional };

/// "RDF/XML", "Turtle", ... as messages name them.
const char* format_name(RdfFormat format);

/// The syntax `text` (read from `path`) is written in. XML is RDF/XML here; read_rdf_text tells OWL/XML
/// apart by the root element. Throws InputError (path:line) for a file in a syntax ezskiros does not read,
/// naming what it looks like (JSON-LD, OWL Manchester syntax, ...).
RdfFormat detect_rdf_format(const std::string& text, const std::string& path);

}  // namespace ezs::ontology
