// IRI reference resolution, RFC 3986 section 5.2 (strict): what xml:base, rdf:about and relative IRIs in
// Turtle need. The W3C RDF/XML and Turtle suites exercise every case (dot segments, queries, network paths).
#include <filesystem>
#include <string>

#include "ezskiros/ontology/rdf_graph.hpp"

namespace ezs::ontology {

namespace {

struct Parts {
  std::string scheme, authority, path, query, fragment;
  bool has_scheme = false, has_authority = false, has_query = false, has_fragment = false;
};

bool is_scheme_char(char c, bool first) {
  const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
  return alpha || (!first && ((c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.'));
}

// Splits per RFC 3986 appendix B: ^(([^:/?#]+):)?(//([^/?#]*))?([^?#]*)(\?([^#]*))?(#(.*))?
Parts split(const std::string& s) {
  Parts p;
  std::size_t i = 0;
  const auto colon = s.find_first_of(":/?#");
  if (colon != std::string::npos && colon > 0 && s[colon] == ':') {
    bool ok = true;
    for (std::size_t k = 0; k < colon; ++k) ok = ok && is_scheme_char(s[k], k == 0);
    if (ok) {
      p.has_scheme = true;
      p.scheme = s.substr(0, colon);
      i = colon + 1;
    }
  }
  if (s.compare(i, 2, "//") == 0) {
    p.has_authority = true;
    const auto end = s.find_first_of("/?#", i + 2);
    p.authority = s.substr(i + 2, (end == std::string::npos ? s.size() : end) - i - 2);
    i = end == std::string::npos ? s.size() : end;
  }
  const auto path_end = s.find_first_of("?#", i);
  p.path = s.substr(i, (path_end == std::string::npos ? s.size() : path_end) - i);
  i = path_end == std::string::npos ? s.size() : path_end;
  if (i < s.size() && s[i] == '?') {
    p.has_query = true;
    const auto end = s.find('#', i);
    p.query = s.substr(i + 1, (end == std::string::npos ? s.size() : end) - i - 1);
    i = end == std::string::npos ? s.size() : end;
  }
  if (i < s.size() && s[i] == '#') {
    p.has_fragment = true;
    p.fragment = s.substr(i + 1);
  }
  return p;
}

// RFC 3986 5.2.4.
std::string remove_dot_segments(std::string in) {
  std::string out;
  while (!in.empty()) {
    if (in.rfind("../", 0) == 0) {
      in.erase(0, 3);
    } else if (in.rfind("./", 0) == 0) {
      in.erase(0, 2);
    } else if (in.rfind("/./", 0) == 0) {
      in.erase(0, 2);
    } else if (in == "/.") {
      in = "/";
    } else if (in.rfind("/../", 0) == 0 || in == "/..") {
      in = in == "/.." ? "/" : in.substr(3);
      const auto slash = out.rfind('/');
      out.erase(slash == std::string::npos ? 0 : slash);
    } else if (in == "." || in == "..") {
      in.clear();
    } else {
      const auto next = in.find('/', in[0] == '/' ? 1 : 0);
      out += in.substr(0, next);
      in.erase(0, next == std::string::npos ? in.size() : next);
    }
  }
  return out;
}

// RFC 3986 5.2.3.
std::string merge(const Parts& base, const std::string& ref_path) {
  if (base.has_authority && base.path.empty()) return "/" + ref_path;
  const auto slash = base.path.rfind('/');
  return (slash == std::string::npos ? std::string() : base.path.substr(0, slash + 1)) + ref_path;
}

std::string recompose(const Parts& t) {
  std::string s;
  if (t.has_scheme) s += t.scheme + ":";
  if (t.has_authority) s += "//" + t.authority;
  s += t.path;
  if (t.has_query) s += "?" + t.query;
  if (t.has_fragment) s += "#" + t.fragment;
  return s;
}

}  // namespace

std::string resolve_iri(const std::string& base_iri, const std::string& ref) {
  const Parts r = split(ref);
  if (r.has_scheme) {
    Parts t = r;
    t.path = remove_dot_segments(r.path);
    return recompose(t);
  }
  const Parts base = split(base_iri);
  Parts t;
  t.has_scheme = base.has_scheme;
  t.scheme = base.scheme;
  if (r.has_authority) {
    t.has_authority = true;
    t.authority = r.authority;
    t.path = remove_dot_segments(r.path);
    t.has_query = r.has_query;
    t.query = r.query;
  } else {
    t.has_authority = base.has_authority;
    t.authority = base.authority;
    if (r.path.empty()) {
      t.path = base.path;
      t.has_query = r.has_query || base.has_query;
      t.query = r.has_query ? r.query : base.query;
    } else {
      t.path = remove_dot_segments(r.path[0] == '/' ? r.path : merge(base, r.path));
      t.has_query = r.has_query;
      t.query = r.query;
    }
  }
  t.has_fragment = r.has_fragment;
  t.fragment = r.fragment;
  return recompose(t);
}

std::string file_base_iri(const std::string& path) {
  std::error_code ec;
  const auto abs = std::filesystem::absolute(path, ec);
  return "file://" + (ec ? path : abs.string());
}

}  // namespace ezs::ontology
