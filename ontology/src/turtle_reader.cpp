#include "ezskiros/ontology/turtle_reader.hpp"
#include "ezskiros/ontology/utf8.hpp"

#include <serd/serd.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/input_file.hpp"
#include "ezskiros/ontology/limits.hpp"

namespace ezs::ontology {

namespace {

std::string str(const SerdNode* n) {
  return n == nullptr || n->buf == nullptr ? std::string()
                                           : std::string(reinterpret_cast<const char*>(n->buf), n->n_bytes);
}

// serd reads through this source one byte at a time, so the newline count is the line of the statement
// being emitted (serd has no cursor API).
struct Source {
  const std::string* text;
  std::size_t pos = 0;
  int line = 1;
};

extern "C" size_t read_source(void* buf, size_t size, size_t nmemb, void* stream) {
  auto* s = static_cast<Source*>(stream);
  const std::size_t want = size * nmemb;
  const std::size_t n = std::min(want, s->text->size() - s->pos);
  std::memcpy(buf, s->text->data() + s->pos, n);
  for (std::size_t i = 0; i < n; ++i)
    if ((*s->text)[s->pos + i] == '\n') ++s->line;
  s->pos += n;
  return n / (size == 0 ? 1 : size);
}
extern "C" int source_error(void*) {
  return 0;
}

struct Reader {
  RdfGraph graph;
  SerdEnv* env = nullptr;
  std::string base;  // resolved here, not by serd: serd keeps "/." segments RFC 3986 removes
  Source source;
  std::string error;
  int error_line = 0;

  Term term(const SerdNode* n) {
    switch (n->type) {
      case SERD_URI:
        return {Term::Kind::iri, resolve_iri(base, str(n)), {}, {}};
      case SERD_CURIE: {
        SerdNode expanded = serd_env_expand_node(env, n);
        if (expanded.buf == nullptr) {
          if (error.empty()) {
            error =
                n->type == SERD_CURIE ? "undeclared prefix in '" + str(n) + "'" : "cannot resolve IRI <" + str(n) + ">";
            error_line = source.line;
          }
          return {Term::Kind::iri, str(n), {}, {}};
        }
        Term t{Term::Kind::iri, str(&expanded), {}, {}};
        serd_node_free(&expanded);
        return t;
      }
      case SERD_BLANK:
        return {Term::Kind::blank, "_:" + graph.file + "#" + str(n), {}, {}};
      default:
        return {Term::Kind::literal, str(n), {}, {}};
    }
  }
};

SerdNode uri_node(const std::string& s) {
  return serd_node_from_string(SERD_URI, reinterpret_cast<const uint8_t*>(s.c_str()));
}
extern "C" SerdStatus on_base(void* handle, const SerdNode* uri) {
  auto* r = static_cast<Reader*>(handle);
  r->base = resolve_iri(r->base, str(uri));
  const SerdNode node = uri_node(r->base);
  return serd_env_set_base_uri(r->env, &node);
}
extern "C" SerdStatus on_prefix(void* handle, const SerdNode* name, const SerdNode* uri) {
  auto* r = static_cast<Reader*>(handle);
  const std::string resolved = resolve_iri(r->base, str(uri));
  const SerdNode node = uri_node(resolved);
  return serd_env_set_prefix(r->env, name, &node);
}
extern "C" SerdStatus on_statement(void* handle, SerdStatementFlags, const SerdNode* graph, const SerdNode* s,
                                   const SerdNode* p, const SerdNode* o, const SerdNode* datatype,
                                   const SerdNode* lang) {
  auto* r = static_cast<Reader*>(handle);
  if (graph != nullptr && graph->type != SERD_NOTHING) {  // N-Quads/TriG: the default graph is the ontology
    ++r->graph.named_graph_triples;
    return SERD_SUCCESS;
  }
  Triple t{r->term(s), r->term(p), r->term(o), r->source.line};
  // serd decodes a surrogate escape (\uD800) into bytes that are not UTF-8, and \u0000 into a NUL that
  // would end a C string in a generated header or a message: nothing of the kind goes further.
  for (const Term* term : {&t.subject, &t.predicate, &t.object}) {
    if (!r->error.empty()) break;
    if (first_invalid_utf8(term->value) != std::string::npos)
      r->error = "a term that is not well-formed UTF-8 (a surrogate escape such as \\uD800, or invalid bytes)";
    else if (term->value.find('\0') != std::string::npos)
      r->error = "a term holding U+0000 (NUL), which ezskiros refuses (docs/hardening.md)";
    if (!r->error.empty()) r->error_line = r->source.line;
  }
  if (t.object.is_literal()) {
    if (datatype != nullptr) t.object.datatype = r->term(datatype).value;
    if (lang != nullptr) t.object.lang = str(lang);
  }
  r->graph.triples.push_back(std::move(t));
  return r->error.empty() ? SERD_SUCCESS : SERD_FAILURE;
}
extern "C" SerdStatus on_error(void* handle, const SerdError* e) {
  auto* r = static_cast<Reader*>(handle);
  if (!r->error.empty()) return SERD_SUCCESS;
  char buf[512];
  std::va_list args;
  va_copy(args, *e->args);
  std::vsnprintf(buf, sizeof buf, e->fmt, args);
  va_end(args);
  std::string msg = buf;
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
  r->error = msg;
  r->error_line = static_cast<int>(e->line);
  return SERD_SUCCESS;
}

SerdSyntax syntax_of(RdfFormat format) {
  switch (format) {
    case RdfFormat::n_triples:
      return SERD_NTRIPLES;
    case RdfFormat::n_quads:
      return SERD_NQUADS;
    case RdfFormat::trig:
      return SERD_TRIG;
    default:
      return SERD_TURTLE;
  }
}

/// serd reads nested blank nodes `[ ... ]` and collections `( ... )` by recursion, one stack frame group
/// per level: 20,000 levels overflow the stack. Real ontologies nest a few levels (OWL restrictions inside
/// unions: under 10), so the reader refuses more than limits::turtle_nesting before serd sees the text. The
/// scan skips IRIs, strings (all four quote forms, with escapes) and comments, where brackets mean nothing.
constexpr int kMaxNesting = limits::turtle_nesting;

void check_nesting(const std::string& text, const std::string& name) {
  int depth = 0, line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    } else if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '<') {
      while (i + 1 < text.size() && text[i + 1] != '>' && text[i + 1] != '\n') ++i;
      ++i;
    } else if (c == '"' || c == '\'') {
      const bool triple = i + 2 < text.size() && text[i + 1] == c && text[i + 2] == c;
      i += triple ? 3 : 1;
      for (; i < text.size(); ++i) {
        if (text[i] == '\\') {
          ++i;
          continue;
        }
        if (text[i] == '\n') ++line;
        if (text[i] != c) continue;
        if (!triple) break;
        if (i + 2 < text.size() && text[i + 1] == c && text[i + 2] == c) {
          i += 2;
          break;
        }
      }
    } else if (c == '[' || c == '(') {
      if (++depth > kMaxNesting)
        throw InputError({name, line}, "blank nodes and collections nested more than " + std::to_string(kMaxNesting) +
                                           " deep (docs/hardening.md, \"Limits\")");
    } else if (c == ']' || c == ')') {
      depth = depth > 0 ? depth - 1 : 0;
    }
  }
}

RdfGraph parse(const std::string& text, const std::string& name, RdfFormat format, const std::string& base_iri) {
  const std::string syntax = format_name(format);
  if (text.find('\0') != std::string::npos) {
    const auto at = text.find('\0');
    throw InputError({name, 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'))},
                     "not " + syntax + ": the file contains a NUL byte (binary data?)");
  }
  check_nesting(text, name);
  Reader r;
  r.graph.file = name;
  r.source.text = &text;
  r.base = base_iri.empty() ? file_base_iri(name) : base_iri;
  SerdNode base_node = uri_node(r.base);
  r.env = serd_env_new(&base_node);
  SerdReader* reader = serd_reader_new(syntax_of(format), &r, nullptr, on_base, on_prefix, on_statement, nullptr);
  serd_reader_set_error_sink(reader, on_error, &r);
  serd_reader_set_strict(reader, true);
  // The whole document at once: serd 0.30's chunked reading parses every chunk as Turtle, whatever the
  // syntax (an N-Quads graph label is then "missing ';' or '.'").
  const SerdStatus st = serd_reader_read_source(reader, read_source, source_error, &r.source,
                                                reinterpret_cast<const uint8_t*>(name.c_str()), 1);
  serd_reader_free(reader);
  serd_env_free(r.env);
  if (!r.error.empty()) throw InputError({name, r.error_line}, "not valid " + syntax + ": " + r.error);
  // SERD_FAILURE without an error is the end of input before any statement: an empty document.
  if (st != SERD_SUCCESS && st != SERD_FAILURE) throw InputError({name, r.source.line}, "not valid " + syntax);
  return std::move(r.graph);
}

}  // namespace

RdfGraph read_turtle(const std::string& path) {
  return parse(read_input_file(path, limits::input_bytes), path, RdfFormat::turtle, "");
}

RdfGraph read_turtle_text(const std::string& text, const std::string& name) {
  return parse(text, name, RdfFormat::turtle, "");
}

RdfGraph read_turtle_family_text(const std::string& text, const std::string& name, RdfFormat format,
                                 const std::string& base_iri) {
  return parse(text, name, format, base_iri);
}

}  // namespace ezs::ontology
