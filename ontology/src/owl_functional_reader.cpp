// OWL 2 Functional-Style Syntax (W3C OWL 2 Structural Specification, section 3 and its grammar) into the
// structural tree, then triples (owl_structure.cpp). No Debian package reads it from C or C++, so this is a
// small recursive-descent parser with the readers' hardening: the input size limit, a nesting limit checked
// before each level, IRIs resolved and checked as UTF-8, errors with file and line.
#include "ezskiros/ontology/owl_functional_reader.hpp"

#include <algorithm>
#include <cctype>
#include <map>

#include "ezskiros/ontology/diagnostics.hpp"
#include "ezskiros/ontology/input_file.hpp"
#include "ezskiros/ontology/limits.hpp"
#include "ezskiros/ontology/utf8.hpp"
#include "owl_structure.hpp"

namespace ezs::ontology {

namespace {

struct Token {
  enum class Kind { open, close, equals, iri, name, literal, end } kind = Kind::end;
  std::string text;            // the IRI, the name (keyword, prefixed name, blank node, number) or the literal's form
  std::string datatype, lang;  // literals: the datatype as written (full or prefixed), the language tag
  int line = 0;
};

class Lexer {
 public:
  Lexer(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  Token next() {
    skip_space();
    Token t;
    t.line = line_;
    if (pos_ >= text_.size()) return t;
    const char c = text_[pos_];
    if (c == '(' || c == ')' || c == '=') {
      ++pos_;
      t.kind = c == '(' ? Token::Kind::open : c == ')' ? Token::Kind::close : Token::Kind::equals;
      return t;
    }
    if (c == '<') {
      const auto end = text_.find_first_of(">\n", pos_ + 1);
      if (end == std::string::npos || text_[end] != '>') fail("an IRI '<' without its closing '>'");
      t.kind = Token::Kind::iri;
      t.text = text_.substr(pos_ + 1, end - pos_ - 1);
      if (t.text.find_first_of(" \t\r<\"{}|^`\\") != std::string::npos) fail("an IRI holding a space or '<\"{}|^`\\'");
      pos_ = end + 1;
      return t;
    }
    if (c == '"') {
      t.kind = Token::Kind::literal;
      t.text = quoted();
      if (text_.compare(pos_, 2, "^^") == 0) {
        pos_ += 2;
        const Token dt = next();
        if (dt.kind != Token::Kind::iri && dt.kind != Token::Kind::name) fail("a datatype after '^^'");
        t.datatype = dt.kind == Token::Kind::iri ? "<" + dt.text + ">" : dt.text;
      } else if (pos_ < text_.size() && text_[pos_] == '@') {
        const auto start = ++pos_;
        while (pos_ < text_.size() &&
               (std::isalnum(static_cast<unsigned char>(text_[pos_])) != 0 || text_[pos_] == '-'))
          ++pos_;
        t.lang = text_.substr(start, pos_ - start);
        if (t.lang.empty()) fail("a language tag after '@'");
      }
      return t;
    }
    const auto start = pos_;
    while (pos_ < text_.size() && !is_delimiter(text_[pos_])) ++pos_;
    if (pos_ == start) fail(std::string("an unexpected '") + c + "'");
    t.kind = Token::Kind::name;
    t.text = text_.substr(start, pos_ - start);
    return t;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError({file_, line_}, "not valid OWL Functional Syntax: " + what);
  }

 private:
  const std::string& text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_ = 1;

  static bool is_delimiter(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '(' || c == ')' || c == '<' || c == '>' ||
           c == '"' || c == '=' || c == '#' || c == '^' || c == '@';
  }

  void skip_space() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++pos_;
      } else if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }

  // "..." with \" and \\ the only escapes (OWL 2 Structural Specification, section 2.3).
  std::string quoted() {
    std::string out;
    for (++pos_; pos_ < text_.size(); ++pos_) {
      const char c = text_[pos_];
      if (c == '"') {
        ++pos_;
        return out;
      }
      if (c == '\n') ++line_;
      if (c == '\\') {
        if (pos_ + 1 >= text_.size() || (text_[pos_ + 1] != '"' && text_[pos_ + 1] != '\\'))
          fail("a '\\' in a literal that escapes neither '\"' nor '\\'");
        out += text_[++pos_];
        continue;
      }
      out += c;
    }
    fail("a literal without its closing '\"'");
  }
};

class Parser {
 public:
  Parser(const std::string& text, const std::string& file, std::string base)
      : lexer_(text, file), file_(file), base_(std::move(base)) {
    // The four standard prefixes are declared in every document (Structural Specification, table 2).
    prefixes_["rdf:"] = vocab::rdf;
    prefixes_["rdfs:"] = vocab::rdfs;
    prefixes_["xsd:"] = vocab::xsd;
    prefixes_["owl:"] = vocab::owl;
    advance();
  }

  OwlNode document() {
    while (current_.kind == Token::Kind::name && current_.text == "Prefix") prefix();
    if (current_.kind != Token::Kind::name || current_.text != "Ontology")
      lexer_.fail("'Ontology(' expected after the prefix declarations");
    OwlNode ontology = construct(0);
    if (current_.kind != Token::Kind::end) lexer_.fail("text after the closing ')' of Ontology(...)");
    return ontology;
  }

 private:
  Lexer lexer_;
  const std::string& file_;
  std::string base_;
  Token current_;
  std::map<std::string, std::string> prefixes_;

  void advance() { current_ = lexer_.next(); }
  void expect(Token::Kind kind, const char* what) {
    if (current_.kind != kind) lexer_.fail(std::string(what) + " expected");
    advance();
  }

  // Prefix(p:=<iri>)
  void prefix() {
    advance();
    expect(Token::Kind::open, "'(' after Prefix");
    if (current_.kind != Token::Kind::name || current_.text.back() != ':')
      lexer_.fail("a prefix name ending in ':' expected in Prefix(...)");
    const std::string name = current_.text;
    advance();
    expect(Token::Kind::equals, "'=' after the prefix name");
    if (current_.kind != Token::Kind::iri) lexer_.fail("an IRI <...> expected in Prefix(...)");
    prefixes_[name] = checked_iri(resolve_iri(base_, current_.text));
    advance();
    expect(Token::Kind::close, "')' closing Prefix(...)");
  }

  std::string checked_iri(std::string iri) const {
    if (iri.size() > limits::iri_bytes)
      lexer_.fail("an IRI of " + std::to_string(iri.size()) + " bytes; " + limits::limit_text(limits::iri_bytes));
    if (first_invalid_utf8(iri) != std::string::npos) lexer_.fail("an IRI that is not well-formed UTF-8");
    return iri;
  }

  std::string expand(const std::string& name) const {
    const auto colon = name.find(':');
    if (colon == std::string::npos) lexer_.fail("'" + name + "' is neither a prefixed name nor followed by '('");
    const auto it = prefixes_.find(name.substr(0, colon + 1));
    if (it == prefixes_.end()) lexer_.fail("undeclared prefix in '" + name + "'");
    return checked_iri(it->second + name.substr(colon + 1));
  }

  Term term_of(const Token& t) const {
    if (t.kind == Token::Kind::iri) return {Term::Kind::iri, checked_iri(resolve_iri(base_, t.text)), {}, {}};
    if (t.kind == Token::Kind::literal) {
      if (first_invalid_utf8(t.text) != std::string::npos || t.text.find('\0') != std::string::npos)
        lexer_.fail("a literal that is not well-formed UTF-8 or holds U+0000");
      std::string dt;
      if (!t.datatype.empty())
        dt = t.datatype.front() == '<' ? checked_iri(resolve_iri(base_, t.datatype.substr(1, t.datatype.size() - 2)))
                                       : expand(t.datatype);
      return {Term::Kind::literal, t.text, dt, t.lang};
    }
    if (t.text.rfind("_:", 0) == 0) return {Term::Kind::blank, "_:" + file_ + "#" + t.text.substr(2), {}, {}};
    if (std::isdigit(static_cast<unsigned char>(t.text[0])) != 0 &&
        t.text.find_first_not_of("0123456789") == std::string::npos)
      return {Term::Kind::literal, t.text, std::string(vocab::xsd) + "nonNegativeInteger", {}};
    return {Term::Kind::iri, expand(t.text), {}, {}};
  }

  /// `Name( args )`, or a bare `( args )` group (HasKey's property lists).
  OwlNode construct(int depth) {
    if (depth > limits::owl_nesting)
      lexer_.fail("expressions nested more than " + std::to_string(limits::owl_nesting) +
                  " deep (docs/hardening.md, \"Limits\")");
    OwlNode n;
    n.line = current_.line;
    if (current_.kind == Token::Kind::open) {
      n.construct = "()";
    } else {
      n.construct = current_.text;
      advance();
    }
    expect(Token::Kind::open, ("'(' after " + n.construct).c_str());
    while (current_.kind != Token::Kind::close) {
      if (current_.kind == Token::Kind::end) lexer_.fail("the end of the file inside " + n.construct + "(...)");
      if (current_.kind == Token::Kind::equals) lexer_.fail("an unexpected '='");
      n.args.push_back(argument(depth + 1));
    }
    advance();
    return n;
  }

  OwlNode argument(int depth) {
    if (current_.kind == Token::Kind::open) return construct(depth);
    if (current_.kind == Token::Kind::name && current_.text.find(':') == std::string::npos &&
        std::isdigit(static_cast<unsigned char>(current_.text[0])) == 0)
      return construct(depth);
    OwlNode n;
    n.line = current_.line;
    n.term = term_of(current_);
    advance();
    return n;
  }
};

}  // namespace

RdfGraph read_owl_functional_text(const std::string& text, const std::string& name, const std::string& base_iri) {
  if (const auto at = text.find('\0'); at != std::string::npos)
    throw InputError({name, 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'))},
                     "not OWL Functional Syntax: the file contains a NUL byte (binary data?)");
  RdfGraph graph{name, {}};
  const OwlNode ontology = Parser(text, name, base_iri.empty() ? file_base_iri(name) : base_iri).document();
  map_owl_to_rdf(ontology, graph);
  return graph;
}

RdfGraph read_owl_functional(const std::string& path) {
  return read_owl_functional_text(read_input_file(path, limits::input_bytes), path, "");
}

}  // namespace ezs::ontology
