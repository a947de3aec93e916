#include "ezskiros/ontology/rdf_format.hpp"

#include <algorithm>
#include <cctype>

#include "ezskiros/ontology/diagnostics.hpp"

namespace ezs::ontology {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

bool xml_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == ':' || c == '-' || c == '.' ||
         (static_cast<unsigned char>(c) >= 0x80);
}

/// The first byte from `from` on that is not a byte-order mark (at the start), white space or (when
/// `hash_comments`) a `#` comment.
std::size_t first_content(const std::string& text, std::size_t from, bool hash_comments) {
  std::size_t i = from == 0 && text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : from;
  while (i < text.size()) {
    if (space(text[i])) {
      ++i;
    } else if (hash_comments && text[i] == '#') {
      i = text.find('\n', i);
      if (i == std::string::npos) return text.size();
    } else {
      break;
    }
  }
  return i;
}

int line_at(const std::string& text, std::size_t at) {
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(std::min(at, text.size())), '\n'));
}

bool starts_with_word(const std::string& text, std::size_t at, const std::string& word, char then) {
  if (text.compare(at, word.size(), word) != 0) return false;
  std::size_t i = at + word.size();
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
  return i < text.size() && text[i] == then;
}

/// `<name` followed by white space, `/>` or `>` opens an XML element; `<http://...>` and `<#x>` are IRIs
/// (they hold '/' or '#' right after the name, and never white space). `<name>` alone is ambiguous: an XML
/// root element without attributes, or a relative IRI in Turtle; the extension decides.
bool looks_like_xml(const std::string& text, std::size_t at, bool turtle_extension) {
  if (at >= text.size() || text[at] != '<') return false;
  if (text.compare(at, 2, "<?") == 0 || text.compare(at, 2, "<!") == 0) return true;
  std::size_t i = at + 1;
  while (i < text.size() && xml_name_char(text[i])) ++i;
  if (i == at + 1 || i >= text.size()) return false;
  if (space(text[i])) return true;
  if (text.compare(i, 2, "/>") == 0) return true;
  return text[i] == '>' && !turtle_extension;
}

/// A `{` outside IRIs, strings and comments: a TriG graph block (Turtle has no braces).
bool has_graph_block(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '#') {
      i = text.find('\n', i);
      if (i == std::string::npos) return false;
    } else if (c == '<') {
      while (i + 1 < text.size() && text[i + 1] != '>' && text[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      for (++i; i < text.size() && text[i] != c && text[i] != '\n'; ++i)
        if (text[i] == '\\') ++i;
    } else if (c == '{') {
      return true;
    }
  }
  return false;
}

}  // namespace

const char* format_name(RdfFormat format) {
  switch (format) {
    case RdfFormat::rdf_xml:
      return "RDF/XML";
    case RdfFormat::owl_xml:
      return "OWL/XML";
    case RdfFormat::turtle:
      return "Turtle";
    case RdfFormat::trig:
      return "TriG";
    case RdfFormat::n_triples:
      return "N-Triples";
    case RdfFormat::n_quads:
      return "N-Quads";
    case RdfFormat::owl_functional:
      return "OWL Functional Syntax";
  }
  return "RDF";
}

RdfFormat detect_rdf_format(const std::string& text, const std::string& path) {
  const bool turtle_family_extension = ends_with(path, ".ttl") || ends_with(path, ".turtle") ||
                                       ends_with(path, ".nt") || ends_with(path, ".nq") || ends_with(path, ".trig");
  const std::size_t xml_start = first_content(text, 0, false);
  if (looks_like_xml(text, xml_start, turtle_family_extension)) return RdfFormat::rdf_xml;

  const std::size_t at = first_content(text, 0, true);
  const int line = line_at(text, at);
  for (const char* word : {"Prefix", "Ontology", "Import", "Declaration"})
    if (starts_with_word(text, at, word, '(')) return RdfFormat::owl_functional;
  for (const char* word : {"Prefix", "Ontology", "Class", "ObjectProperty", "DataProperty", "Import"})
    if (starts_with_word(text, at, word, ':'))
      throw InputError({path, line}, "this looks like OWL Manchester Syntax ('" + std::string(word) +
                                         ":'), which ezskiros does not read; convert it to Turtle, RDF/XML or "
                                         "OWL Functional Syntax (e.g. with ROBOT or Protege)");
  if (at < text.size() && text[at] == '{') {
    const std::size_t next = first_content(text, at + 1, false);
    if (next >= text.size() || text[next] == '"' || text[next] == '}')
      throw InputError({path, line},
                       "this looks like JSON (JSON-LD?), which ezskiros does not read; convert it "
                       "to Turtle or RDF/XML");
  }
  if (ends_with(path, ".nt")) return RdfFormat::n_triples;
  if (ends_with(path, ".nq")) return RdfFormat::n_quads;
  if (ends_with(path, ".trig") || has_graph_block(text)) return RdfFormat::trig;
  return RdfFormat::turtle;
}

}  // namespace ezs::ontology
