#include <string>

#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs::ontology {

namespace {
bool has_scheme(const std::string& ref) {
  const auto colon = ref.find(':');
  if (colon == std::string::npos || colon == 0) return false;
  for (std::size_t i = 0; i < colon; ++i) {
    const char c = ref[i];
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                    (i > 0 && ((c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.'));
    if (!ok) return false;
  }
  return true;
}
std::string strip_fragment(const std::string& iri) {
  return iri.substr(0, iri.find('#'));
}
}  // namespace

std::string resolve_iri(const std::string& base, const std::string& ref) {
  if (has_scheme(ref)) return ref;
  const std::string doc = strip_fragment(base);
  if (ref.empty()) return doc;
  if (ref[0] == '#') return doc + ref;
  if (ref[0] == '/') {
    // Keep scheme://authority of the base.
    const auto scheme_end = doc.find("://");
    if (scheme_end == std::string::npos) return ref;
    const auto path_start = doc.find('/', scheme_end + 3);
    return doc.substr(0, path_start == std::string::npos ? doc.size() : path_start) + ref;
  }
  const auto slash = doc.rfind('/');
  return (slash == std::string::npos ? std::string() : doc.substr(0, slash + 1)) + ref;
}

}  // namespace ezs::ontology
