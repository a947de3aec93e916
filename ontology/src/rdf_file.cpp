#include "ezskiros/ontology/rdf_file.hpp"

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/input_file.hpp"
#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/ontology/owl_functional_reader.hpp"
#include "ezskiros/ontology/rdf_xml_reader.hpp"
#include "ezskiros/ontology/turtle_reader.hpp"

namespace ezs::ontology {

RdfGraph read_rdf_text(const std::string& text, const std::string& name, RdfFormat format,
                       const std::string& base_iri) {
  switch (format) {
    case RdfFormat::rdf_xml:
    case RdfFormat::owl_xml:
      return read_rdf_xml_text(text, name, base_iri);
    case RdfFormat::owl_functional:
      return read_owl_functional_text(text, name, base_iri);
    default:
      return read_turtle_family_text(text, name, format, base_iri);
  }
}

RdfGraph read_rdf_file(const std::string& path) {
  const std::string text = read_input_file(path, limits::input_bytes);
  const RdfFormat format = detect_rdf_format(text, path);
  if (format != RdfFormat::turtle) return read_rdf_text(text, path, format);
  // N-Quads cannot be told from Turtle before reading: a file that is no Turtle but is N-Quads is N-Quads.
  try {
    return read_rdf_text(text, path, format);
  } catch (const InputError& turtle_error) {
    try {
      return read_rdf_text(text, path, RdfFormat::n_quads);
    } catch (const InputError&) {
      throw turtle_error;
    }
  }
}

}  // namespace ezs::ontology
