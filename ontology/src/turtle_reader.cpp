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
  Source source;
  std::string error;
  int error_line = 0;

  Term term(const SerdNode* n) {
    switch (n->type) {
      case SERD_URI:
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

extern "C" SerdStatus on_base(void* handle, const SerdNode* uri) {
  return serd_env_set_base_uri(static_cast<Reader*>(handle)->env, uri);
}
extern "C" SerdStatus on_prefix(void* handle, const SerdNode* name, const SerdNode* uri) {
  return serd_env_set_prefix(static_cast<Reader*>(handle)->env, name, uri);
}
extern "C" SerdStatus on_statement(void* handle, SerdStatementFlags, const SerdNode*, const SerdNode* s,
                                   const SerdNode* p, const SerdNode* o, const SerdNode* datatype,
                                   const SerdNode* lang) {
  auto* r = static_cast<Reader*>(handle);
  Triple t{r->term(s), r->term(p), r->term(o), r->source.line};
  // serd decodes a surrogate escape (\uD800) into bytes that are not UTF-8; nothing ill-formed goes further.
  for (const Term* term : {&t.subject, &t.predicate, &t.object})
    if (first_invalid_utf8(term->value) != std::string::npos && r->error.empty()) {
      r->error = "a term that is not well-formed UTF-8 (a surrogate escape such as \\uD800, or invalid bytes)";
      r->error_line = r->source.line;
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

std::string base_for(const std::string& name) {
  std::error_code ec;
  const auto abs = std::filesystem::absolute(name, ec);
  return "file://" + (ec ? name : abs.string());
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

RdfGraph parse(const std::string& text, const std::string& name) {
  if (text.find('\0') != std::string::npos) {
    const auto at = text.find('\0');
    throw InputError({name, 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'))},
                     "not Turtle: the file contains a NUL byte (binary data?)");
  }
  check_nesting(text, name);
  Reader r;
  r.graph.file = name;
  r.source.text = &text;
  const std::string base = base_for(name);
  SerdNode base_node = serd_node_from_string(SERD_URI, reinterpret_cast<const uint8_t*>(base.c_str()));
  r.env = serd_env_new(&base_node);
  SerdReader* reader = serd_reader_new(SERD_TURTLE, &r, nullptr, on_base, on_prefix, on_statement, nullptr);
  serd_reader_set_error_sink(reader, on_error, &r);
  serd_reader_set_strict(reader, true);
  SerdStatus st = serd_reader_start_source_stream(reader, read_source, source_error, &r.source,
                                                  reinterpret_cast<const uint8_t*>(name.c_str()), 1);
  if (st == SERD_SUCCESS) st = serd_reader_read_chunk(reader);
  while (st == SERD_SUCCESS && r.error.empty()) st = serd_reader_read_chunk(reader);
  serd_reader_end_stream(reader);
  serd_reader_free(reader);
  serd_env_free(r.env);
  if (!r.error.empty()) throw InputError({name, r.error_line}, "not valid Turtle: " + r.error);
  if (st != SERD_SUCCESS && st != SERD_FAILURE) throw InputError({name, r.source.line}, "not valid Turtle");
  return std::move(r.graph);
}

}  // namespace

RdfGraph read_turtle(const std::string& path) {
  return parse(read_input_file(path, limits::input_bytes), path);
}

RdfGraph read_turtle_text(const std::string& text, const std::string& name) {
  return parse(text, name);
}

}  // namespace ezs::ontology
